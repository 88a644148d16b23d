"""Scenario files (YAML) into typed dataclasses, with errors that name their true source.

A scenario argument is a path to a ``.yaml`` file or the name of a shipped scenario in
``scenarios/``. A file may start from another with ``extends: NAME`` (a shipped name or a
path relative to the file): its mappings are merged key by key over the base's, other
values (lists included) replace the base's. ``--set FIELD=VALUE`` overrides are applied to
the raw data before it is typed and validated, so they get the same checks as the file.

Every value remembers where it came from (a file, a parent file, a ``--set``), so an
error names the file or flag that gave the offending value. On the MuJoCo simulator the
robot's body is read from its model (:mod:`mpc.multibody.body`): a scenario value for
one of those fields that disagrees with the model is an error, not silently replaced.
"""

from __future__ import annotations

import dataclasses
import math
import os
import re
import types
from pathlib import Path
from typing import Any, Literal, Union, get_args, get_origin, get_type_hints

import yaml

from mpc.config.schema import Scenario
from mpc.config.yaml_io import load_yaml, read_yaml_file
from mpc.errors import ConfigError, ScenarioNotFoundError

SCENARIO_SUFFIX = ".yaml"
# Environment variable that points at another scenario folder.
SCENARIO_DIR_ENV = "MPC_SCENARIO_DIR"
# The main job (README quick start): Unitree G1 walks and takes its pushes in MuJoCo.
DEFAULT_SCENARIO = "g1_push"
SET_FLAG = "--set"

# A dotted field path as parts: ("pushes", 0, "magnitude_n").
FieldPath = tuple[Any, ...]


@dataclasses.dataclass(frozen=True)
class Origin:
    """Where a raw value came from; a higher ``rank`` was applied later (wins)."""

    source: str
    rank: int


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


def default_name(path: Path) -> str:
    """A scenario's default name: its file's stem, as a folder-safe name."""
    name = re.sub(r"[^A-Za-z0-9_.+-]", "_", path.stem).lstrip(".")
    return name[:100] or "scenario"


def load_scenario(
    name_or_path: str | os.PathLike[str] | None = None, overrides: list[str] | None = None
) -> Scenario:
    """Load, override (``["gait.speed_mps=0.3", ...]``), type and validate a scenario."""
    path = resolve_scenario_path(name_or_path)
    raw, origins = _read_with_bases(path, ())
    raw.setdefault("name", default_name(path))
    rank = max((o.rank for o in origins.values()), default=0) + 1
    for item in overrides or []:
        rank += 1
        apply_override(raw, item, origins, rank)
    _resolve_model_path(raw, origins)
    return scenario_from_dict(raw, source=str(path), origins=origins)


def scenario_description(name_or_path: str | os.PathLike[str]) -> str:
    """A scenario's ``description`` (from its file or the one it extends), read without
    building or checking the scenario: what ``mpc list`` prints. ConfigError when the
    file cannot be read."""
    raw, _ = _read_with_bases(resolve_scenario_path(name_or_path), ())
    description = raw.get("description", "")
    return description if isinstance(description, str) else repr(description)


def _resolve_model_path(raw: dict[str, Any], origins: dict[FieldPath, Origin]) -> None:
    """A relative robot description path in a scenario file is relative to that file
    (given with ``--set``, to the working directory)."""
    sim = raw.get("simulator")
    model = sim.get("model") if isinstance(sim, dict) else None
    if not isinstance(model, str) or Path(model).suffix not in (".yaml", ".yml"):
        return
    origin = _origin_of(("simulator", "model"), origins)
    if origin is None or Path(model).is_absolute() or not Path(origin.source).is_file():
        return
    beside = Path(origin.source).parent / model
    if beside.is_file():
        sim["model"] = str(beside.resolve())


def _read_raw(path: Path) -> dict[str, Any]:
    """One file's top-level mapping, unmerged."""
    source = str(path)
    raw = read_yaml_file(path)
    if raw is None:
        raise ConfigError(
            "the file is empty; a scenario is a YAML mapping (write {} for every default)",
            source=source,
        )
    if not isinstance(raw, dict):
        raise ConfigError(
            f"the top level must be a mapping, got {type(raw).__name__}", source=source
        )
    return raw


def _origins_of(data: Any, origin: Origin, prefix: FieldPath = ()) -> dict[FieldPath, Origin]:
    out: dict[FieldPath, Origin] = {prefix: origin} if prefix else {}
    if isinstance(data, dict):
        for k, v in data.items():
            out.update(_origins_of(v, origin, (*prefix, k)))
    elif isinstance(data, list):
        for i, v in enumerate(data):
            out.update(_origins_of(v, origin, (*prefix, i)))
    return out


def _replaces(top: dict[str, Any], path: FieldPath) -> bool:
    """Whether merging ``top`` over a base replaces the base's value at ``path``."""
    node: Any = top
    for part in path:
        if not isinstance(node, dict) or part not in node:
            return False
        node = node[part]
        if not isinstance(node, dict):
            return True
    return False


def _read_with_bases(
    path: Path, chain: tuple[Path, ...], depth: int = 0
) -> tuple[dict[str, Any], dict[FieldPath, Origin]]:
    """A file's data merged over the scenario it ``extends`` (recursively), and where each
    value came from (a base ranks below the files that extend it)."""
    raw = _read_raw(path)
    source = str(path)
    base = raw.pop("extends", None)
    if base is None:
        return raw, _origins_of(raw, Origin(source, 0))
    if not isinstance(base, str):
        raise ConfigError(
            f"must be a scenario name or a path, got {base!r}", source=source, field="extends"
        )
    local = path.parent / base
    try:
        base_path = resolve_scenario_path(local if local.suffix in (".yaml", ".yml") else base)
    except ScenarioNotFoundError as err:
        raise ConfigError(err.reason, source=source, field="extends") from None
    if base_path.resolve() in (*chain, path.resolve()):
        raise ConfigError(f"extends {base!r} in a loop", source=source, field="extends")
    inherited, origins = _read_with_bases(base_path, (*chain, path.resolve()), depth + 1)
    inherited.pop("name", None)  # a scenario is named after its own file
    origins.pop(("name",), None)
    # Ranks: the deepest base 0, each file above it one more.
    top_rank = max((o.rank for o in origins.values()), default=0) + 1
    kept = {p: o for p, o in origins.items() if not _replaces(raw, p)}
    kept.update(_origins_of(raw, Origin(source, top_rank)))
    return _merged(inherited, raw), kept


def _merged(base: dict[str, Any], top: dict[str, Any]) -> dict[str, Any]:
    out = dict(base)
    for key, value in top.items():
        if isinstance(value, dict) and isinstance(out.get(key), dict):
            out[key] = _merged(out[key], value)
        else:
            out[key] = value
    return out


def parse_field_path(field: str) -> FieldPath:
    """``pushes[0].force_n`` or ``pushes.0.force_n`` as ``("pushes", 0, "force_n")``."""
    parts: list[Any] = []
    for piece in field.replace("[", ".").replace("]", "").split("."):
        if piece:
            parts.append(int(piece) if piece.isdigit() else piece)
    return tuple(parts)


def _origin_of(path: FieldPath, origins: dict[FieldPath, Origin]) -> Origin | None:
    """Where the value at ``path`` came from: the latest of its own origin, its sections'
    above it and (for a section) the values inside it."""
    found = [origins[path[:k]] for k in range(len(path), 0, -1) if path[:k] in origins]
    found += [o for p, o in origins.items() if len(p) > len(path) and p[: len(path)] == path]
    return max(found, key=lambda o: o.rank, default=None)


def blame(
    err: ConfigError, source: str | None, origins: dict[FieldPath, Origin] | None
) -> ConfigError:
    """``err`` attributed to the file or flag that gave the offending value: of the
    fields the error involves, the one given last (a ``--set`` over a file, a file over
    the one it extends); the scenario file when none was given explicitly."""
    if not origins or err.field is None:
        return err.with_context(source=source)
    best: tuple[Origin, str] | None = None
    for name in (err.field, *err.also):
        origin = _origin_of(parse_field_path(name), origins)
        if origin is not None and (best is None or origin.rank > best[0].rank):
            best = (origin, name)
    if best is None:
        return err.with_context(source=source)
    return err.blamed_on(best[0].source, best[1])


def scenario_from_dict(
    raw: dict[str, Any],
    source: str | None = None,
    origins: dict[FieldPath, Origin] | None = None,
) -> Scenario:
    """Type and validate a scenario given as plain data (on MuJoCo, with the robot's
    body bound to its model)."""
    try:
        scenario = build(Scenario, raw, "")
        on_mujoco = scenario.simulator.backend == "mujoco"
        scenario.validate(body_pending=on_mujoco)
        if on_mujoco:
            from mpc.multibody.body import bind_model_body  # loads the model

            given = set(raw.get("robot", {}) if isinstance(raw.get("robot"), dict) else ())
            scenario = bind_model_body(scenario, given)
    except ConfigError as err:
        raise blame(err, source, origins) from None
    return scenario


def apply_override(
    raw: dict[str, Any],
    item: str,
    origins: dict[FieldPath, Origin] | None = None,
    rank: int = 0,
) -> None:
    """Apply ``FIELD=VALUE`` (value parsed as YAML) to raw scenario data in place, and
    record it in ``origins`` as the source of that field."""
    source = f"{SET_FLAG} {item}"
    if "=" not in item:
        raise ConfigError(f"expected FIELD=VALUE, got '{item}'", source=SET_FLAG)
    key, _, text = item.partition("=")
    key = key.strip()
    parts = [p for p in key.split(".") if p]
    if not parts:
        raise ConfigError(f"empty field name in '{item}'", source=SET_FLAG)
    try:
        value = load_yaml(text)
    except yaml.YAMLError:
        raise ConfigError(f"cannot parse value '{text}'", source=source, field=key) from None
    except ConfigError as err:
        raise err.with_context(source=source).blamed_on(source, key) from None
    _check_path(parts, source)
    node: Any = raw
    for depth, part in enumerate(parts[:-1]):
        here = ".".join(parts[: depth + 1])
        if isinstance(node, list):
            node = node[_list_index(part, node, here, source)]
        elif isinstance(node, dict):
            if not isinstance(node.get(part), (dict, list)):
                node[part] = {}
            node = node[part]
        else:
            raise ConfigError("is not a section that has fields", source=source, field=here)
    last = parts[-1]
    if isinstance(node, list):
        node[_list_index(last, node, key, source)] = value
    elif isinstance(node, dict):
        node[last] = value
    else:
        raise ConfigError("is not a section that has fields", source=source, field=key)
    if origins is not None:
        path = parse_field_path(key)
        for p in [p for p in origins if p[: len(path)] == path]:
            del origins[p]
        origins.update(_origins_of(value, Origin(source, rank), path))
        origins[path] = Origin(source, rank)


def _list_index(part: str, node: list[Any], field: str, source: str) -> int:
    if not part.isdigit() or int(part) >= len(node):
        raise ConfigError(
            f"list index must be 0..{len(node) - 1}, got '{part}'", source=source, field=field
        )
    return int(part)


def _check_path(parts: list[str], source: str) -> None:
    """Fail early, with the allowed names, on a ``--set`` path the schema does not have."""
    cls: Any = Scenario
    for depth, part in enumerate(parts):
        here = ".".join(parts[: depth + 1])
        if part.isdigit():
            continue  # list index, checked against the data
        if not dataclasses.is_dataclass(cls):
            raise ConfigError("has no sub-fields", source=source, field=".".join(parts[:depth]))
        hints = get_type_hints(cls)
        if part not in hints:
            allowed = ", ".join(f.name for f in dataclasses.fields(cls))
            raise ConfigError(f"unknown field; allowed: {allowed}", source=source, field=here)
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
    if origin is dict:
        return f"a mapping from names to {_type_name(get_args(tp)[1])} each"
    if tp is type(None):
        return "null"
    if dataclasses.is_dataclass(tp):
        return "a mapping"
    return {float: "a number", int: "an integer", str: "a string", bool: "true or false"}.get(
        tp, getattr(tp, "__name__", str(tp))
    )


def _short(value: Any) -> str:
    text = repr(value)
    return text if len(text) <= 80 else text[:77] + "..."


def build(tp: Any, value: Any, path: str) -> Any:
    """Convert plain data ``value`` to type ``tp``; raise ConfigError naming ``path``."""
    origin = get_origin(tp)
    fail = ConfigError(f"must be {_type_name(tp)}, got {_short(value)}", field=path or None)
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
        missing = [
            f.name
            for f in dataclasses.fields(tp)
            if f.name not in kwargs
            and f.default is dataclasses.MISSING
            and f.default_factory is dataclasses.MISSING
        ]
        if missing:
            where = f"{path}.{missing[0]}" if path else missing[0]
            raise ConfigError("is required here", field=where)
        return tp(**kwargs)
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
    if origin is dict:
        if not isinstance(value, dict):
            raise fail
        key_tp, item_tp = get_args(tp)
        return {
            build(key_tp, k, f"{path}.{k}"): build(item_tp, v, f"{path}.{k}")
            for k, v in value.items()
        }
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
        if isinstance(value, float) and math.isfinite(value) and value.is_integer():
            return int(value)  # 1e3 or 8.0 for a count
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
    "blame",
    "list_scenarios",
    "load_scenario",
    "parse_field_path",
    "resolve_scenario_path",
    "scenario_dir",
    "scenario_from_dict",
    "scenario_to_dict",
    "scenario_to_yaml",
]
