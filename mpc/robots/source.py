"""Where a robot description's model files are: inside an installed package (found with
importlib, nothing is downloaded) or on disk beside the description."""

from __future__ import annotations

import importlib.util
from pathlib import Path

from mpc.errors import ConfigError
from mpc.robots.description import ModelSource


def _package_dir(package: str) -> Path:
    try:
        spec = importlib.util.find_spec(package)
    except (ImportError, ValueError):
        spec = None
    if spec is None or not spec.submodule_search_locations:
        raise ConfigError(
            f"package {package!r} is not installed; install it with pip (the registered "
            "robots' packages are dependencies of mpc: pip install -e .)",
            field="model.package",
        )
    return Path(next(iter(spec.submodule_search_locations)))


def model_files(source: ModelSource, description_file: Path) -> tuple[Path, Path]:
    """The robot's MJCF file (pinocchio reads it) and the MuJoCo scene file (the same file
    unless ``scene`` is given)."""
    root = _package_dir(source.package) if source.package else description_file.parent
    mjcf = root / source.file
    where = f"in package {source.package!r}" if source.package else f"beside {description_file}"
    if not mjcf.is_file():
        raise ConfigError(f"no file {source.file!r} {where}", field="model.file")
    scene = mjcf.parent / source.scene if source.scene else mjcf
    if not scene.is_file():
        raise ConfigError(f"no file {source.scene!r} beside {mjcf}", field="model.scene")
    return mjcf, scene
