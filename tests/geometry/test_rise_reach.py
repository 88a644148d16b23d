"""The reach of a step up or down against the leg's geometry, solved independently."""

import math

import pytest
from hypothesis import given
from hypothesis import strategies as st

from mpc.config.schema import ReachConfig
from mpc.geometry.rise_reach import RiseReach, horizontal_reach_scale


def _horizontal_reach_by_bisection(leg_m: float, drop_m: float) -> float:
    """Largest x with the foot at (x, -drop) within ``leg_m`` of the hip at the origin."""
    lo, hi = 0.0, leg_m
    if drop_m >= leg_m:
        return 0.0
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if math.hypot(mid, drop_m) <= leg_m else (lo, mid)
    return lo


@given(st.floats(0.3, 2.0), st.floats(0.2, 0.95), st.floats(-0.5, 0.5))
def test_the_scale_is_the_spanning_legs_reach_over_the_flat_one(leg, z_frac, rise):
    z0 = z_frac * leg
    want = _horizontal_reach_by_bisection(leg, z0 + abs(rise)) / _horizontal_reach_by_bisection(
        leg, z0
    )
    assert horizontal_reach_scale(rise, leg, z0) == pytest.approx(want, abs=1e-9)


def test_up_and_down_shorten_alike_and_the_flat_keeps_the_reach():
    assert horizontal_reach_scale(0.0, 1.0, 0.85) == 1.0
    up, down = horizontal_reach_scale(0.1, 1.0, 0.85), horizontal_reach_scale(-0.1, 1.0, 0.85)
    assert up == down < 1.0
    assert horizontal_reach_scale(0.2, 1.0, 0.85) < up
    assert horizontal_reach_scale(0.2, 1.0, 0.85) == 0.0


def test_the_reach_range_shrinks_but_the_feet_stay_apart():
    reach = ReachConfig(forward_m=0.45, backward_m=0.3, lateral_min_m=0.1, lateral_max_m=0.45)
    rise = RiseReach(reach, 1.0, 0.75)
    k = horizontal_reach_scale(0.1, 1.0, 0.75)
    got = rise.at(0.1)
    assert got.forward_m == pytest.approx(0.45 * k)
    assert got.backward_m == pytest.approx(0.3 * k)
    assert got.lateral_max_m == pytest.approx(0.45 * k)
    assert got.lateral_min_m == 0.1
    assert rise.at(0.0) is reach
    assert rise.at(0.1) is got  # cached
