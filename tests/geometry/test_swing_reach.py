"""Swing reach: every point of the box is reached within the acceleration limit."""

import itertools

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from mpc.geometry.swing_reach import MIN_HALF_M, SwingReach, descent_time_s, swing_reach_box
from mpc.wbc.swing import evaluate, quintic

A_MAX = 30.0


def peak_accel(p0, v0, p1, t_s):
    """Peak |acceleration| of the swing planner's quintic to rest at ``p1`` (sampled)."""
    c = quintic(p0, v0, 0.0, p1, 0.0, 0.0, t_s)
    return max(abs(float(evaluate(c, t)[2])) for t in np.linspace(0.0, t_s, 601))


@settings(max_examples=60, deadline=None)
@given(
    p0=st.floats(-1.0, 1.0),
    v0=st.floats(-3.0, 3.0),
    t_s=st.floats(0.03, 0.6),
    where=st.floats(0.0, 1.0),
)
def test_every_point_of_the_box_is_reached_within_the_acceleration_limit(p0, v0, t_s, where):
    (lo, _), (hi, _) = swing_reach_box((p0, 0.0), (v0, 0.0), t_s, A_MAX)
    if 0.5 * (hi - lo) > MIN_HALF_M + 1e-12:
        p1 = lo + where * (hi - lo)
        assert peak_accel(p0, v0, p1, t_s) <= A_MAX * (1.0 + 1e-6)
    else:  # little time: the least box, around the stopping point, which needs (16/9)|v|/T
        assert 0.5 * (hi - lo) == pytest.approx(MIN_HALF_M)
        stop_peak = 16.0 / 9.0 * abs(v0) / t_s
        assert peak_accel(p0, v0, 0.5 * (lo + hi), t_s) == pytest.approx(stop_peak, rel=1e-4)


def test_box_edges_are_tight_from_rest():
    # From rest the bound is exact: the edge point needs exactly the limit.
    (lo, _), (hi, _) = swing_reach_box((0.2, 0.0), (0.0, 0.0), 0.25, A_MAX)
    assert hi - 0.2 == pytest.approx(0.2 - lo)
    assert peak_accel(0.2, 0.0, hi, 0.25) == pytest.approx(A_MAX, rel=1e-4)


def test_box_shrinks_to_the_stopping_point_when_time_runs_out():
    reach = SwingReach((0.1, -0.2), (2.0, -0.5), A_MAX)
    lo, hi = reach.box(0.0)
    assert lo == pytest.approx((0.1 - MIN_HALF_M, -0.2 - MIN_HALF_M))
    assert hi == pytest.approx((0.1 + MIN_HALF_M, -0.2 + MIN_HALF_M))
    lo, hi = reach.box(0.05)  # too short to stop from 2 m/s within 30 m/s^2
    assert 0.5 * (lo[0] + hi[0]) == pytest.approx(0.1 + 0.6 * 2.0 * 0.05)
    assert hi[0] - lo[0] == pytest.approx(2 * MIN_HALF_M)
    widths = [reach.box(t)[1][0] - reach.box(t)[0][0] for t in (0.15, 0.2, 0.3, 0.5)]
    assert all(b > a for a, b in itertools.pairwise(widths))


def test_clip_moves_a_point_into_the_box():
    reach = SwingReach((0.0, 0.0), (0.0, 0.0), A_MAX)
    lo, hi = reach.box(0.1)
    assert reach.clip((1.0, -1.0), 0.1) == pytest.approx((hi[0], lo[1]))
    assert reach.clip((0.0, 0.0), 0.1) == (0.0, 0.0)


@settings(max_examples=40, deadline=None)
@given(height_m=st.floats(0.001, 0.2), a_max=st.floats(5.0, 200.0))
def test_descent_time_is_the_quickest_rest_to_rest_drop_within_the_acceleration(height_m, a_max):
    """The quintic from rest at the height to rest on the ground over the descent time
    peaks at the limit (sampled): any shorter time would exceed it."""
    t_s = descent_time_s(height_m, a_max)
    assert peak_accel(height_m, 0.0, 0.0, t_s) == pytest.approx(a_max, rel=1e-3)


def test_a_foot_on_the_ground_needs_no_descent():
    assert descent_time_s(0.0, A_MAX) == 0.0 and descent_time_s(-0.01, A_MAX) == 0.0
