"""The stance-lean guard: its CoM forecast against integration, its best CoP against a
search of the sole, its last-moment rule, and a short robot it keeps from falling."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from mpc.analysis.push_limit import PushTrial, trial_scenario
from mpc.control.stance_lean import best_lean_m, lean_keeping_cop
from mpc.lipm.model import omega
from mpc.run.runner import run_scenario
from tests.helpers import rk4_lipm, short_robot_scenario

W = omega(0.8)
FOOT = (0.0, 0.0)
HALF_LENGTH_M, HALF_WIDTH_M = 0.11, 0.05
PERIOD_S = 1.0 / 333.0
# Points per side of the sole for the brute-force search. [-]
SOLE_GRID = 41
# RK4 steps of the reference integration (times up to 0.4 s). [-]
RK4_STEPS = 500


def clip_to_sole(p):
    return (
        min(max(p[0], -HALF_LENGTH_M), HALF_LENGTH_M),
        min(max(p[1], -HALF_WIDTH_M), HALF_WIDTH_M),
    )


def com_state_after(com, vel, cop, t):
    """The LIPM CoM and its velocity after ``t`` with the CoP held, integrated numerically
    (RK4; 500 steps of at most 0.8 ms)."""
    c, v = rk4_lipm(com, vel, cop, W, t, steps=RK4_STEPS)
    return (c[0], c[1]), (v[0], v[1])


def com_after(com, vel, cop, t):
    return com_state_after(com, vel, cop, t)[0]


states = st.tuples(
    st.tuples(st.floats(-0.3, 0.3), st.floats(-0.3, 0.3)),
    st.tuples(st.floats(-1.5, 1.5), st.floats(-1.5, 1.5)),
    st.floats(0.02, 0.4),
)


@settings(max_examples=40, deadline=None)
@given(state=states)
def test_best_lean_is_the_least_over_the_sole(state):
    """The projection's lean equals the integrated CoM's distance for that CoP, and no
    CoP on a grid over the sole does better."""
    com, vel, t = state
    lean, cop = best_lean_m(com, vel, FOOT, W, t, clip_to_sole)
    assert clip_to_sole(cop) == pytest.approx(cop)
    assert lean == pytest.approx(float(np.hypot(*com_after(com, vel, cop, t))), abs=1e-9)
    xs = np.linspace(-HALF_LENGTH_M, HALF_LENGTH_M, SOLE_GRID)
    ys = np.linspace(-HALF_WIDTH_M, HALF_WIDTH_M, SOLE_GRID)
    ch, sh = math.cosh(W * t), math.sinh(W * t)
    grid = min(
        math.hypot(
            px + (com[0] - px) * ch + vel[0] * sh / W, py + (com[1] - py) * ch + vel[1] * sh / W
        )
        for px in xs
        for py in ys
    )
    assert lean <= grid + 1e-12


@settings(max_examples=60, deadline=None)
@given(
    state=states,
    cop=st.tuples(st.floats(-HALF_LENGTH_M, HALF_LENGTH_M), st.floats(-HALF_WIDTH_M, HALF_WIDTH_M)),
    max_lean=st.floats(0.05, 0.6),
)
def test_the_guard_moves_the_cop_only_at_the_last_moment(state, cop, max_lean):
    """Unchanged while a period on the chosen CoP still leaves a CoP that keeps the CoM
    inside; otherwise a CoP in the sole that keeps it inside if any does (the best
    otherwise), never NaN."""
    com, vel, t = state
    out = lean_keeping_cop(com, vel, cop, FOOT, W, t, max_lean, clip_to_sole, PERIOD_S)
    assert all(math.isfinite(c) for c in out)
    assert clip_to_sole(out) == pytest.approx(out, abs=1e-12)
    if t > PERIOD_S:
        com_1, vel_1 = com_state_after(com, vel, cop, PERIOD_S)
        still, _ = best_lean_m(com_1, vel_1, FOOT, W, t - PERIOD_S, clip_to_sole)
        if still < max_lean - 1e-4:
            assert out == cop
            return
    if out == cop:
        return  # the chosen CoP keeps the CoM inside by itself
    held = float(np.hypot(*com_after(com, vel, out, t)))
    best, _ = best_lean_m(com, vel, FOOT, W, t, clip_to_sole)
    if best <= max_lean - 1e-6:
        assert held <= max_lean + 1e-6
    else:
        assert held == pytest.approx(best, abs=1e-6)


# A forward push the short robot survives only with the guard. [m/s]
SHORT_ROBOT_PUSH_MPS = 1.15


@pytest.mark.parametrize("guard", [False, True])
def test_the_guard_keeps_a_short_robot_up_after_a_forward_push(guard):
    sc = short_robot_scenario()
    sc.controller.stance_lean_guard = guard
    trial = trial_scenario(sc, PushTrial(0.0, phase=0.5), SHORT_ROBOT_PUSH_MPS, "mechanical")
    result = run_scenario(trial)
    assert result.fell is not guard, result.fall_reason
    if not guard:
        assert "leg's reach" in (result.fall_reason or "")
