"""Scenario files (YAML) into typed dataclasses, with errors that name file and field.

A scenario argument is a path to a ``.yaml`` file or the name of a shipped scenario in
``scenarios/``. A file may start from another with ``extends: NAME`` (a shipped name or a
path relative to the file): its mappings are merged key by key over the base's, other
values (lists included) replace the base's. ``--set FIELD=VALUE`` overrides are applied to
the raw data before it is typed and validated, so they get the same checks as the file.
"""

from __future__ import annotations

import dataclasses
import os
import types
from pathlib import Path
from typing import Any, Literal, Union, get_args, get_origin, get_type_hints

import yaml

from mpc.config.schema import Scenario
from mpc.errors import ConfigError, ScenarioNotFoundError

SCENARIO_SUFFIX = ".yaml"
# Environment variable that points at another scenario folder.
SCENARIO_DIR_ENV = "MPC_SCENARIO_DIR"
DEFAULT_SCENARIO = "walk"


def scenario_dir() -> Path:
    """Folder of the shipped scenarios (``$MPC_SCENARIO_DIR`` or the repo's ``scenarios/``)."""
    env = os.environ.get(SCENARIO_DIR_ENV)
    return Path(env) if env else Path(__file__).resolve().parents[2] / "scenarios"


def list_scenarios() -> list[str]:
    """Names of the shipped scenarios."""
    folder = scenario_dir()
    return sorted(p.stem for p in folder.glob(f"*{SCENARIO_SUFFIX}")) if folder.is_dir() else []


def resolve_scenario_path(name_or_path: str | os.PathLike[str] | None) -> Path:
    """A scenario name (``walk``) or a path to a YAML file, as a path that exists."""
    if name_or_path is None:
        name_or_path = DEFAULT_SCENARIO
    text = str(name_or_path)
    path = Path(text)
    if path.suffix in (".yaml", ".yml") or os.sep in text:
        if not path.is_file():
            raise ScenarioNotFoundError(f"no such scenario file: {text}")
        return path
    shipped = scenario_dir() / f"{text}{SCENARIO_SUFFIX}"
    if not shipped.is_file():
        names = ", ".join(list_scenarios()) or "(none found)"
        raise ScenarioNotFoundError(
            f"unknown scenario '{text}'; shipped scenarios: {names}; or give a path to a .yaml file"
        )
    return shipped


def load_scenario(
    name_or_path: str | os.PathLike[str] | None = None, overrides: list[str] | None = None
) -> Scenario:
    """Load, override (``["gait.speed_mps=0.3", ...]``), type and validate a scenario."""
    path = resolve_scenario_path(name_or_path)
    source = str(path)
    raw = _read_with_bases(path, ())
    raw.setdefault("name", path.stem)
    for item in overrides or []:
        apply_override(raw, item)
    return scenario_from_dict(raw, source=source)


def _read_raw(path: Path) -> dict[str, Any]:
    """One file's top-level mapping, unmerged."""
    source = str(path)
    try:
        raw = yaml.safe_load(path.read_text())
    except (OSError, UnicodeDecodeError) as err:
        raise ConfigError(f"cannot read file: {err}", source=source) from None
    except yaml.YAMLError as err:
        raise ConfigError(f"not valid YAML: {err}".replace("\n", " "), source=source) from None
    if raw is None:
        raw = {}
    if not isinstance(raw, dict):
        raise ConfigError(
            f"the top level must be a mapping, got {type(raw).__name__}", source=source
        )
    return raw


def _read_with_bases(path: Path, chain: tuple[Path, ...]) -> dict[str, Any]:
    """A file's data merged over the scenario it ``extends`` (recursively)."""
    raw = _read_raw(path)
    base = raw.pop("extends", None)
    if base is None:
        return raw
    if not isinstance(base, str):
        raise ConfigError(
            f"must be a scenario name or a path, got {base!r}", source=str(path), field="extends"
        )
    local = path.parent / base
    base_path = resolve_scenario_path(local if local.suffix in (".yaml", ".yml") else base)
    if base_path.resolve() in (*chain, path.resolve()):
        raise ConfigError(f"extends {base!r} in a loop", source=str(path), field="extends")
    inherited = _read_with_bases(base_path, (*chain, path.resolve()))
    inherited.pop("name", None)  # a scenario is named after its own file
    return _merged(inherited, raw)


def _merged(base: dict[str, Any], top: dict[str, Any]) -> dict[str, Any]:
    out = dict(base)
    for key, value in top.items():
        if isinstance(value, dict) and isinstance(out.get(key), dict):
            out[key] = _merged(out[key], value)
        else:
            out[key] = value
    return out


def scenario_from_dict(raw: dict[str, Any], source: str | None = None) -> Scenario:
    """Type and validate a scenario given as plain data."""
    try:
        scenario = build(Scenario, raw, "")
        scenario.validate()
    except ConfigError as err:
        raise err.with_context(source=source) from None
    return scenario


def apply_override(raw: dict[str, Any], item: str) -> None:
    """Apply ``FIELD=VALUE`` (value parsed as YAML) to raw scenario data in place."""
    if "=" not in item:
        raise ConfigError(f"expected FIELD=VALUE, got '{item}'", source="--set")
    key, _, text = item.partition("=")
    parts = [p for p in key.strip().split(".") if p]
    if not parts:
        raise ConfigError(f"empty field name in '{item}'", source="--set")
    try:
        value = yaml.safe_load(text)
    except yaml.YAMLError:
        raise ConfigError(f"cannot parse value '{text}'", source="--set", field=key) from None
    _check_path(parts)
    node: Any = raw
    for depth, part in enumerate(parts[:-1]):
        here = ".".join(parts[: depth + 1])
        if isinstance(node, list):
            node = node[_list_index(part, node, here)]
        elif isinstance(node, dict):
            if not isinstance(node.get(part), (dict, list)):
                node[part] = {}
            node = node[part]
        else:
            raise ConfigError("is not a section that has fields", source="--set", field=here)
    last = parts[-1]
    if isinstance(node, list):
        node[_list_index(last, node, key)] = value
    elif isinstance(node, dict):
        node[last] = value
    else:
        raise ConfigError("is not a section that has fields", source="--set", field=key)


def _list_index(part: str, node: list[Any], field: str) -> int:
    if not part.isdigit() or int(part) >= len(node):
        raise ConfigError(
            f"list index must be 0..{len(node) - 1}, got '{part}'", source="--set", field=field
        )
    return int(part)


def _check_path(parts: list[str]) -> None:
    """Fail early, with the allowed names, on a ``--set`` path the schema does not have."""
    cls: Any = Scenario
    for depth, part in enumerate(parts):
        here = ".".join(parts[: depth + 1])
        if part.isdigit():
            continue  # list index, checked against the data
        if not dataclasses.is_dataclass(cls):
            raise ConfigError("has no sub-fields", source="--set", field=".".join(parts[:depth]))
        hints = get_type_hints(cls)
        if part not in hints:
            allowed = ", ".join(f.name for f in dataclasses.fields(cls))
            raise ConfigError(f"unknown field; allowed: {allowed}", source="--set", field=here)
        cls = _inner_dataclass(hints[part])


def _inner_dataclass(tp: Any) -> Any:
    """The dataclass inside ``X``, ``X | None`` or ``list[X]``, else the type itself."""
    for arg in (tp, *get_args(tp)):
        if dataclasses.is_dataclass(arg):
            return arg
        if get_origin(arg) is list:
            return _inner_dataclass(get_args(arg)[0])
    return tp


def _type_name(tp: Any) -> str:
    origin = get_origin(tp)
    if origin is Literal:
        return "one of " + ", ".join(repr(a) for a in get_args(tp))
    if origin in (Union, types.UnionType):
        return " or ".join(_type_name(a) for a in get_args(tp))
    if origin is list:
        return f"a list of {_type_name(get_args(tp)[0])}"
    if tp is type(None):
        return "null"
    if dataclasses.is_dataclass(tp):
        return "a mapping"
    return {float: "a number", int: "an integer", str: "a string", bool: "true or false"}.get(
        tp, getattr(tp, "__name__", str(tp))
    )


def build(tp: Any, value: Any, path: str) -> Any:
    """Convert plain data ``value`` to type ``tp``; raise ConfigError naming ``path``."""
    origin = get_origin(tp)
    fail = ConfigError(f"must be {_type_name(tp)}, got {value!r}", field=path or None)
    if dataclasses.is_dataclass(tp):
        if not isinstance(value, dict):
            raise fail
        hints = get_type_hints(tp)
        names = [f.name for f in dataclasses.fields(tp)]
        unknown = [k for k in value if k not in names]
        if unknown:
            where = f"{path}.{unknown[0]}" if path else str(unknown[0])
            raise ConfigError(f"unknown field; allowed: {', '.join(names)}", field=where)
        kwargs = {k: build(hints[k], v, f"{path}.{k}" if path else k) for k, v in value.items()}
        try:
            return tp(**kwargs)
        except TypeError as err:  # a required field is missing
            raise ConfigError(f"missing a required field ({err})", field=path or None) from None
    if origin is Literal:
        if value not in get_args(tp):
            raise fail
        return value
    if origin in (Union, types.UnionType):
        args = get_args(tp)
        if value is None and type(None) in args:
            return None
        for arg in args:
            if arg is type(None):
                continue
            try:
                return build(arg, value, path)
            except ConfigError:
                continue
        raise fail
    if origin is list:
        if not isinstance(value, list):
            raise fail
        (item_tp,) = get_args(tp)
        return [build(item_tp, v, f"{path}[{i}]") for i, v in enumerate(value)]
    if tp is float:
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise fail
        return float(value)
    if tp is int:
        if isinstance(value, bool) or not isinstance(value, int):
            raise fail
        return value
    if tp is bool:
        if not isinstance(value, bool):
            raise fail
        return value
    if tp is str:
        if not isinstance(value, str):
            raise fail
        return value
    raise ConfigError(f"unsupported field type {tp}", field=path or None)


def scenario_to_dict(scenario: Scenario) -> dict[str, Any]:
    """Plain data of a scenario with every default filled in (for ``mpc show``)."""
    return dataclasses.asdict(scenario)


def scenario_to_yaml(scenario: Scenario) -> str:
    return yaml.safe_dump(scenario_to_dict(scenario), sort_keys=False, default_flow_style=None)


__all__ = [
    "DEFAULT_SCENARIO",
    "apply_override",
    "list_scenarios",
    "load_scenario",
    "resolve_scenario_path",
    "scenario_dir",
    "scenario_from_dict",
    "scenario_to_dict",
    "scenario_to_yaml",
]
