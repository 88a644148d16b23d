"""The leg's reach at contact, against a numerically integrated CoM."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from mpc.config.schema import RobotConfig
from mpc.control.leg_reach import LEG_REACH_MARGIN_M, max_lean_m, within_leg_reach
from mpc.geometry.leg_reach import LegReach
from mpc.pattern.footstep import Footstep


def com_after(com, vel, cop, w, t):
    """The LIPM CoM after ``t`` with the CoP held, integrated numerically."""

    def f(_t, y):
        return [y[2], y[3], w * w * (y[0] - cop[0]), w * w * (y[1] - cop[1])]

    sol = solve_ivp(f, (0.0, t), [*com, *vel], rtol=1e-11, atol=1e-12)
    return sol.y[:2, -1]


def test_max_lean_is_the_legs_horizontal_reach_less_the_margin():
    robot = RobotConfig(leg_length_m=1.0, com_height_m=0.8)
    assert max_lean_m(robot) == pytest.approx(0.6 - LEG_REACH_MARGIN_M)


def test_a_footstep_too_far_is_pulled_to_the_legs_reach_of_the_com_at_contact():
    robot = RobotConfig()
    w = math.sqrt(9.81 / robot.com_height_m)
    stance = Footstep((0.0, -0.1), 0.0, "right")
    target = Footstep((0.4, 0.35), 0.0, "left")  # diagonal, inside the reach box
    com, vel, cop = (0.05, 0.0), (0.6, 0.3), (0.0, -0.1)
    lean = 0.3
    leg = LegReach(com, vel, cop, w, lean)
    got = within_leg_reach(target, stance, robot.reach, leg, 0.1)
    c = com_after(com, vel, cop, w, 0.1)
    assert math.dist(target.pos_world, c) > lean
    assert math.dist(got.pos_world, c) == pytest.approx(lean, abs=1e-6)
    # Pulled straight toward the CoM.
    d0 = np.subtract(target.pos_world, c)
    d1 = np.subtract(got.pos_world, c)
    assert d0[0] * d1[1] - d0[1] * d1[0] == pytest.approx(0.0, abs=1e-9)
    near = Footstep((0.2, 0.05), 0.0, "left")
    assert within_leg_reach(near, stance, robot.reach, leg, 0.1) == near
    # The predicted CoM is the integrated one.
    assert leg.com_at(0.1) == pytest.approx(tuple(c), abs=1e-9)


def test_a_pulled_footstep_stays_in_the_reach_box():
    robot = RobotConfig()
    w = math.sqrt(9.81 / robot.com_height_m)
    stance = Footstep((0.0, -0.1), 0.0, "right")
    # The CoM runs far behind: pulling toward it would leave the reach box backward.
    leg = LegReach((-0.2, -0.1), (-1.5, 0.0), (0.0, -0.1), w, 0.3)
    got = within_leg_reach(Footstep((0.4, 0.2), 0.0, "left"), stance, robot.reach, leg, 0.3)
    rel = np.subtract(got.pos_world, stance.pos_world)
    assert -robot.reach.backward_m - 1e-9 <= rel[0] <= robot.reach.forward_m + 1e-9
    assert robot.reach.lateral_min_m - 1e-9 <= rel[1] <= robot.reach.lateral_max_m + 1e-9
