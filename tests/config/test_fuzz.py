"""Fuzzed scenario files and ``--set`` strings: exit 0 or 2, never a traceback, each
rejection under a second; scenarios that load run without raising or NaN (issue 11)."""

import dataclasses
import math
import tempfile
import time
import types
import typing
from pathlib import Path
from typing import Any, Literal, get_args, get_origin

import numpy as np
import yaml
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from mpc.cli import main
from mpc.config.ranges import ITEM_RANGE_KEY, RANGE_KEY
from mpc.config.schema import ControllerConfig, GaitConfig, RobotConfig, Scenario

# A rejection (or acceptance) of a scenario must take less than this. [s]
REJECTION_BUDGET_S = 1.0
JUNK = st.sampled_from(["1e-3", "1e30", ".inf", "-.inf", ".nan", "abc", "", "[1, 2]", "{a: 1}"])
SCALAR = st.one_of(
    st.none(),
    st.booleans(),
    st.integers(-(10**9), 10**9),
    st.floats(allow_nan=True, allow_infinity=True, width=64),
    st.text(max_size=8),
    JUNK,
)


def _near(lo: float, hi: float) -> st.SearchStrategy[float]:
    """Numbers in and a little beyond a range (the edges matter most)."""
    span = max(hi - lo, 1e-3)
    a, b = lo - 0.2 * span, hi + 0.2 * span
    return st.one_of(st.floats(a, b), st.sampled_from([lo, hi, a, b, 0.0]))


def value_for(tp: Any, meta: dict, depth: int) -> st.SearchStrategy[Any]:
    """Values for a field of type ``tp``: mostly plausible, sometimes anything."""
    origin = get_origin(tp)
    if dataclasses.is_dataclass(tp):
        return mapping_for(tp, depth + 1)
    if origin in (typing.Union, types.UnionType):
        return st.one_of(*(value_for(a, meta, depth) for a in get_args(tp)))
    if tp is type(None):
        return st.none()
    if origin is Literal:
        return st.one_of(st.sampled_from(get_args(tp)), SCALAR)
    if origin is list:
        (item,) = get_args(tp)
        if depth > 3:
            return st.just([])
        rng = meta.get(ITEM_RANGE_KEY)
        if rng is not None and item is float:
            inner = _near(rng.lo, rng.hi)
        elif rng is not None:
            inner = st.lists(_near(rng.lo, rng.hi), min_size=0, max_size=3)
        else:
            inner = value_for(item, {}, depth + 1)
        return st.lists(inner, max_size=3)
    rng = meta.get(RANGE_KEY)
    if tp in (float, int) and rng is not None:
        plausible = _near(rng.lo, rng.hi)
        if tp is int:
            plausible = plausible.map(lambda x: int(x) if math.isfinite(x) else 0)
        return st.one_of(plausible, plausible, SCALAR)
    if tp is str:
        return st.one_of(st.text(max_size=12), SCALAR)
    return SCALAR


def mapping_for(cls: Any, depth: int = 0) -> st.SearchStrategy[dict]:
    """A mapping with some of ``cls``'s fields (and now and then an unknown key)."""
    hints = typing.get_type_hints(cls)
    fields = {
        f.name: value_for(hints[f.name], dict(f.metadata), depth) for f in dataclasses.fields(cls)
    }
    known = st.fixed_dictionaries({}, optional=fields)
    junk = st.dictionaries(st.sampled_from(["sped_mps", "x", "extends"]), SCALAR, max_size=1)
    return st.one_of(known, known, known, st.tuples(known, junk).map(lambda kv: {**kv[0], **kv[1]}))


SCENARIOS = mapping_for(Scenario)
FIELD_PATHS = st.sampled_from(
    [
        "gait.speed_mps",
        "robot.com_height_m",
        "robot.reach.forward_m",
        "controller.rate_hz",
        "controller.mpc.horizon_steps",
        "pushes.0.magnitude_n",
        "pushes.5.t_s",
        "pushes",
        "faults",
        "faults.0.kind",
        "simulator.backend",
        "duration_s",
        "name",
        "gait.commands",
        "robot",
        "nope.x",
        "gait..speed_mps",
        "",
    ]
)
SET_VALUES = st.one_of(
    JUNK,
    st.text(max_size=20),
    st.floats(allow_nan=True, allow_infinity=True).map(repr),
    st.integers(-(10**12), 10**12).map(str),
    st.sampled_from(["[{t_s: 1.0}]", "[{kind: friction, friction: 0.3}]", "{}", "null", "mujoco"]),
)


def _exit_code(argv: list[str]) -> int:
    try:
        return main(argv)
    except SystemExit as err:  # argparse's usage errors
        return int(err.code or 0)


@settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(data=SCENARIOS)
def test_fuzzed_scenario_files_exit_0_or_2(data):
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "fuzz.yaml"
        path.write_text(yaml.safe_dump(data))
        start = time.perf_counter()
        code = _exit_code(["show", str(path)])
        assert code in (0, 2)
        assert time.perf_counter() - start < REJECTION_BUDGET_S


@settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(key=FIELD_PATHS, value=SET_VALUES, sep=st.sampled_from(["=", "", "=="]))
def test_fuzzed_set_strings_exit_0_or_2(key, value, sep):
    start = time.perf_counter()
    code = _exit_code(["show", "push_forward", "--set", f"{key}{sep}{value}"])
    assert code in (0, 2)
    assert time.perf_counter() - start < REJECTION_BUDGET_S


# Runs: plausible values only (a rejection is fine, a traceback or NaN is not), short
# runs on the LIPM simulator.
RUNNABLE = st.fixed_dictionaries(
    {
        "duration_s": st.floats(0.2, 2.5),
        "simulator": st.fixed_dictionaries(
            {"backend": st.just("lipm")},
            optional={
                "cp_noise_std_m": st.floats(0.0, 0.1),
                "physics_rate_hz": st.floats(1000, 3000),
            },
        ),
    },
    optional={
        "robot": mapping_for(RobotConfig),
        "gait": mapping_for(GaitConfig),
        "controller": mapping_for(ControllerConfig),
        "faults": value_for(typing.get_type_hints(Scenario)["faults"], {}, 0),
        "pushes": value_for(typing.get_type_hints(Scenario)["pushes"], {}, 0),
    },
)
# Log columns that always hold a number: time, CoM, its velocity, true CP, the CP the
# controller plans with, the CoP (the measured CP may be a dropout's NaN).
ALWAYS_FINITE = [0, 1, 2, 3, 4, 5, 6, 9, 10, 11, 12]


@settings(max_examples=120, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(data=RUNNABLE)
def test_scenarios_that_load_run_without_raising(data):
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "fuzz.yaml"
        path.write_text(yaml.safe_dump(data))
        out = Path(tmp) / "out"
        code = _exit_code(["run", str(path), "--no-plots", "--out", str(out)])
        assert code in (0, 2)
        if code == 0:
            import csv

            with (out / "timeseries.csv").open() as f:
                rows = list(csv.reader(f))
            state = np.array([[float(r[i]) for i in ALWAYS_FINITE] for r in rows[1:]])
            assert np.all(np.isfinite(state))
