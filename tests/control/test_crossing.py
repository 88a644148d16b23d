"""The crossing rule ([0096]) against an independent construction of the crossing."""

from __future__ import annotations

import math

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from mpc.config.schema import ControllerConfig, RobotConfig
from mpc.control.crossing import crossing_of_target, swing_arrives
from mpc.control.timing import make_timing
from mpc.geometry.swing_reach import SwingReach
from mpc.pattern.footstep import Footstep

W = math.sqrt(9.81 / 0.85)  # [1/s]
TOL_M = 0.03


@settings(max_examples=100, deadline=None)
@given(
    frac=st.floats(0.2, 0.9),
    tx=st.floats(0.1, 0.4),
    ty=st.floats(-0.15, 0.15),
    nx=st.floats(0.2, 0.5),
)
def test_a_cp_on_its_way_to_the_threshold_crosses_there(frac, tx, ty, nx):
    cop = (0.0, 0.0)
    theta0 = (tx, ty)
    # The CP part of the way along the ray to theta0; the target trajectory through theta0.
    cp = (frac * tx, frac * ty)
    next_cop = (tx + nx, -0.1)
    theta1 = (2 * theta0[0] - next_cop[0], 2 * theta0[1] - next_cop[1])  # theta0 on the line
    got = crossing_of_target(cp, cop, next_cop, theta0, theta1, W, TOL_M)
    assert got is not None
    pt, tau = got
    assert pt == pytest.approx(theta0, abs=1e-9)
    # The CP's distance from the CoP grows as e^{w t}.
    assert tau == pytest.approx(math.log(1.0 / frac) / W, rel=1e-9)


def test_a_ray_that_misses_the_threshold_keeps_nothing():
    cop, theta0 = (0.0, 0.0), (0.3, 0.0)
    next_cop = (0.6, 0.2)
    theta1 = (0.0, -0.2)  # the target line through theta0
    cp = (0.1, 0.03)  # heading 9 cm wide of theta0 where it meets the line
    assert crossing_of_target(cp, cop, next_cop, theta0, theta1, W, TOL_M) is None
    assert crossing_of_target(cp, cop, next_cop, theta0, theta1, W, 1.0) is not None


def test_the_swing_foot_must_get_there_in_time():
    robot = RobotConfig()
    timing = make_timing(ControllerConfig(), robot)
    planned = Footstep((0.5, 0.1), 0.0, "right")
    assert swing_arrives(None, timing, planned, 0.2, 0.1, TOL_M)  # not measured: assumed
    at_rest_far = SwingReach((0.0, 0.1), (0.0, 0.0), robot.swing_max_accel_mps2)
    assert not swing_arrives(at_rest_far, timing, planned, 0.2, 0.0, TOL_M)
    at_rest_near = SwingReach((0.49, 0.1), (0.0, 0.0), robot.swing_max_accel_mps2)
    assert swing_arrives(at_rest_near, timing, planned, 0.2, 0.0, TOL_M)
