"""Registered robots (``mpc/robots/NAME.yaml``) and robot descriptions from files.

``simulator.model`` is a registered name or a path to a description file; this module
resolves and reads it without importing MuJoCo or pinocchio (the scenario checks use it).
"""

from __future__ import annotations

import functools
from pathlib import Path

from mpc.config.yaml_io import read_yaml_file
from mpc.errors import ConfigError
from mpc.robots.description import RobotDescription

DESCRIPTION_DIR = Path(__file__).resolve().parent
DESCRIPTION_SUFFIXES = (".yaml", ".yml")


def registered_robots() -> tuple[str, ...]:
    """Names of the robots that ship with mpc, sorted."""
    return tuple(sorted(p.stem for p in DESCRIPTION_DIR.glob("*.yaml")))


def is_robot_reference(name_or_path: str) -> bool:
    """Whether ``name_or_path`` names a registered robot or an existing description file."""
    try:
        description_path(name_or_path)
    except ConfigError:
        return False
    return True


def description_path(name_or_path: str) -> Path:
    """The description file of a registered name, or the given description file."""
    if name_or_path in registered_robots():
        return DESCRIPTION_DIR / f"{name_or_path}.yaml"
    path = Path(name_or_path).expanduser()
    if path.suffix in DESCRIPTION_SUFFIXES:
        if path.is_file():
            return path.resolve()
        where = "" if path.is_absolute() else f" (a relative path, from {Path.cwd()})"
        raise ConfigError(
            f"robot description file {name_or_path!r} does not exist{where}; in a scenario "
            "file a relative path is taken from the scenario's folder, with --set from the "
            "working directory"
        )
    raise ConfigError(
        f"must be a registered robot ({', '.join(registered_robots())}) or the path of a "
        f"robot description file (.yaml, see docs/robots.md), got {name_or_path!r}"
    )


@functools.cache
def _load(path: Path) -> RobotDescription:
    from mpc.config.loader import build  # the scenario loader's typed reader

    source = str(path)
    raw = read_yaml_file(path)
    if not isinstance(raw, dict):
        raise ConfigError("a robot description is a YAML mapping", source=source)
    try:
        description = build(RobotDescription, raw, "")
        description.validate()
    except ConfigError as err:
        raise err.with_context(source=source) from None
    return description


def load_description(name_or_path: str) -> tuple[RobotDescription, Path]:
    """The description and its file (model paths are relative to its folder)."""
    path = description_path(name_or_path)
    return _load(path), path
