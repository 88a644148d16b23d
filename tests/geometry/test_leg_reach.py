"""The leg's reach disc around the CoM at contact, against a numerically integrated CoM."""

from __future__ import annotations

import math

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.integrate import solve_ivp

from mpc.geometry.leg_reach import LegReach

W = math.sqrt(9.81 / 0.85)
coord = st.floats(-1.0, 1.0)
speed = st.floats(-2.0, 2.0)


def integrated_com(com, vel, cop, w, t):
    def f(_t, y):
        return [y[2], y[3], w * w * (y[0] - cop[0]), w * w * (y[1] - cop[1])]

    return solve_ivp(f, (0.0, t), [*com, *vel], rtol=1e-11, atol=1e-12).y[:2, -1]


@settings(max_examples=30, deadline=None)
@given(
    st.tuples(coord, coord), st.tuples(speed, speed), st.tuples(coord, coord), st.floats(0.0, 0.6)
)
def test_com_at_contact_matches_integration(com, vel, cop, t):
    got = LegReach(com, vel, cop, W, 0.5).com_at(t)
    assert got == pytest.approx(tuple(integrated_com(com, vel, cop, W, t)), abs=1e-7)


@settings(max_examples=50, deadline=None)
@given(
    st.tuples(coord, coord), st.tuples(speed, speed), st.tuples(coord, coord), st.floats(0.0, 0.5)
)
def test_clip_lands_in_the_disc_on_the_line_to_the_com(foot, vel, com, t):
    leg = LegReach(com, vel, (0.0, 0.0), W, 0.4)
    c = leg.com_at(t)
    got = leg.clip(foot, t)
    assert math.dist(got, c) <= 0.4 + 1e-9
    if math.dist(foot, c) <= 0.4:
        assert got == foot
    else:  # on the segment from the CoM to the foot, at the disc's edge
        assert math.dist(got, c) == pytest.approx(0.4)
        assert math.dist(c, got) + math.dist(got, foot) == pytest.approx(math.dist(c, foot))


def test_a_state_that_is_not_finite_leaves_the_foot_alone():
    leg = LegReach((math.nan, 0.0), (0.0, 0.0), (0.0, 0.0), W, 0.4)
    assert leg.clip((1.0, 2.0), 0.1) == (1.0, 2.0)
