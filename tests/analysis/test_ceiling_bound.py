"""The capturability ceiling is an upper bound: the closed form for a point foot, and no
controller's measured push limit above it on random robots (hypothesis)."""

import dataclasses
import math

import numpy as np
import pytest
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st
from scipy.integrate import solve_ivp

from mpc.analysis.ceiling import (
    LEAN_NORMALS,
    LEAN_SAMPLE_FRACTIONS,
    _com_after,
    capturability_ceiling,
    capture_plan,
    infinite_step_box,
    state_at_push,
)
from mpc.analysis.push_limit import DV_RESOLUTION_MPS, PushTrial, max_survivable_push
from mpc.config.schema import ReachConfig, RobotConfig, Scenario
from mpc.errors import ConfigError
from mpc.geometry.frames import to_frame
from mpc.lipm.model import omega
from tests.helpers import short_robot_scenario

# The bisections' resolutions, both ways. [m/s]
BOUND_TOL_MPS = 2 * DV_RESOLUTION_MPS
# HiGHS's optimum against the closed form. [m/s]
CLOSED_FORM_TOL_MPS = 1e-6


def point_foot_scenario(leg_length_m: float = 3.0) -> Scenario:
    """A point-foot biped whose leg is so long that the fall rule never binds."""
    sc = Scenario(name="point", duration_s=10.0)
    sc.robot.foot_length_m = sc.robot.foot_width_m = 0.0
    sc.robot.leg_length_m = leg_length_m
    sc.validate()
    return sc


def test_point_foot_ceiling_is_the_closed_form_infinite_step_bound():
    """Forward impulse on a point foot: the CoP is the stance foot, so the CP at the first
    touchdown (after what is left of the quickest swing) is ``p + (xi + dv / w - p) E_1``;
    the next foot lands at most ``l`` ahead, and from there the quickest steps capture
    at most ``l / (E - 1)`` ahead: ``dv <= w (l E / ((E - 1) E_1) - x_0)``."""
    sc = point_foot_scenario()
    trial = PushTrial(0.0, impulse=True)
    state = state_at_push(sc, trial)
    robot, w = sc.robot, omega(sc.robot.com_height_m)
    x0 = to_frame(state.cp_world, state.stance.pos_world, state.heading_rad)[0]
    e = math.exp(w * robot.min_swing_s)
    e1 = math.exp(w * max(robot.min_swing_s - state.swing_elapsed_s, 0.0))
    l_fwd = robot.reach.forward_m
    closed_form = w * (l_fwd * e / ((e - 1.0) * e1) - x0)
    # The LP's optimum is exact (no bisection) and the quickest times are seeds.
    assert capturability_ceiling(sc, trial) == pytest.approx(closed_form, abs=CLOSED_FORM_TOL_MPS)


# Integration and LP tolerances on positions. [m]
PLAN_TOL_M = 1e-6


@pytest.mark.parametrize(
    ("direction_deg", "push_s", "stance_s"),
    [
        (90.0, 0.1, [0.2, 0.8, 0.35, 0.5]),
        (0.0, 0.1, [0.15, 0.3, 0.3, 0.3, 0.3, 0.3]),
        (225.0, 0.0, [0.4, 0.3, 0.6, 0.3, 0.45]),
    ],
)
def test_capture_plan_holds_when_integrated(direction_deg, push_s, stance_s):
    """The LP's plan for fixed stance times, integrated (solve_ivp, the push as a force):
    the CoM stays inside the fall rule's polygon at the sampled times, the CoPs in the
    soles, each foot in the previous one's reach, and the CP at the last touchdown in the
    infinite-step box, so the LP's affine model of the pendulum is the pendulum's."""
    sc = Scenario(name="plan", duration_s=10.0)
    sc.validate()
    robot, w = sc.robot, omega(sc.robot.com_height_m)
    state = state_at_push(sc, PushTrial(direction_deg))
    plan = capture_plan(robot, state, direction_deg, push_s, stance_s)
    assert plan.dv_mps > 0.1
    ang = math.radians(direction_deg) + state.heading_rad
    unit = np.array([math.cos(ang), math.sin(ang)])
    com = np.array(state.com_world)
    vel = w * (np.array(state.cp_world) - com)
    if push_s == 0.0:
        vel = vel + plan.dv_mps * unit
    accel_push = (plan.dv_mps / push_s if push_s > 0.0 else 0.0) * unit

    def rhs(t, y, cop):
        on = 1.0 if t < push_s else 0.0
        return np.concatenate((y[2:], w * w * (y[:2] - cop) + on * accel_push))

    lean = math.sqrt(robot.leg_length_m**2 - robot.com_height_m**2)
    hl, hw = 0.5 * robot.foot_length_m, 0.5 * robot.foot_width_m
    reach, side = robot.reach, state.stance.side
    foot, t, y = np.array(state.stance.pos_world), 0.0, np.concatenate((com, vel))
    for j, dur in enumerate(stance_s):
        cop = plan.cops_world[j]
        cop_foot = to_frame(cop, foot, state.heading_rad)
        assert abs(cop_foot[0]) <= hl + PLAN_TOL_M and abs(cop_foot[1]) <= hw + PLAN_TOL_M
        times = [t + f * dur for f in LEAN_SAMPLE_FRACTIONS]
        sol = solve_ivp(
            rhs,
            (t, t + dur),
            y,
            args=(cop,),
            t_eval=times,
            rtol=1e-11,
            atol=1e-12,
            max_step=0.01,
        )
        for c in sol.y[:2].T:
            assert np.max(LEAN_NORMALS @ (c - foot)) <= lean + PLAN_TOL_M
        t, y = t + dur, sol.y[:, -1]
        nxt = plan.feet_world[j]
        off = to_frame(nxt, foot, state.heading_rad)
        inward = 1.0 if side == "right" else -1.0  # the next foot is on the other side
        assert -reach.backward_m - PLAN_TOL_M <= off[0] <= reach.forward_m + PLAN_TOL_M
        assert (
            reach.lateral_min_m - PLAN_TOL_M <= inward * off[1] <= reach.lateral_max_m + PLAN_TOL_M
        )
        foot, side = nxt, ("left" if side == "right" else "right")
    cp_off = to_frame(y[:2] + y[2:] / w, foot, state.heading_rad)
    (x_lo, y_lo), (x_hi, y_hi) = infinite_step_box(robot, w, side)
    assert x_lo - PLAN_TOL_M <= cp_off[0] <= x_hi + PLAN_TOL_M
    assert y_lo - PLAN_TOL_M <= cp_off[1] <= y_hi + PLAN_TOL_M


@pytest.mark.parametrize(
    ("t0", "tau", "push_s"),
    [(0.0, 0.3, 0.1), (0.05, 0.3, 0.1), (0.0, 0.07, 0.1), (0.2, 0.3, 0.1), (0.0, 0.3, 0.0)],
)
def test_com_after_a_stance_matches_integration(t0, tau, push_s):
    """The CoM ``tau`` into a stance from ``t0`` (the push, of ``dv`` over ``push_s``,
    starting at 0: before, across or after the stance's start and end), as the affine map
    of (CoP, dv) the ceiling's LP uses, against integrating ``c'' = w^2 (c - p) + a``."""
    w = omega(0.9)
    p, dv, unit = np.array([0.03, -0.02]), 0.7, np.array([0.6, 0.8])
    xi0, c0 = np.array([0.10, 0.05]), np.array([0.02, 0.01])
    n_var = 3  # x = (p_x, p_y, dv)
    pick_cop = np.eye(2, n_var)
    shift = np.zeros((2, n_var))
    if push_s > 0.0:
        shift[:, 2] = unit / (push_s * w * w)
    zero = np.zeros((2, n_var))
    com_map, com_const = _com_after(w, tau, zero, xi0, zero, c0, pick_cop, t0, push_s, shift)
    got = com_map @ np.array([*p, dv]) + com_const
    accel = dv / push_s * unit if push_s > 0.0 else np.zeros(2)

    def rhs(t, y):
        a = accel if t0 + t < push_s else 0.0
        return np.concatenate((y[2:], w * w * (y[:2] - p) + a))

    v0 = w * (xi0 - c0)
    sol = solve_ivp(rhs, (0.0, tau), np.concatenate((c0, v0)), rtol=1e-11, atol=1e-13,
                    max_step=1e-3)  # fmt: skip
    np.testing.assert_allclose(got, sol.y[:2, -1], atol=1e-8)


def test_infinite_step_box_is_the_fixed_point_of_one_quickest_step():
    """From each edge of the box, the best next step and CoP just reach the next foot's
    box (its far edge: the inward offsets flip sign with the foot), so the box maps onto
    itself; forward and backward likewise."""
    robot = RobotConfig()
    w = omega(robot.com_height_m)
    e = math.exp(w * robot.min_swing_s)
    (_, y_lo), (_, y_hi) = infinite_step_box(robot, w, "right")  # +y inward for a right foot
    reach, hw = robot.reach, 0.5 * robot.foot_width_m
    # Inward offsets map as eta' = u + c (E - 1) - eta E, u in [l_min, l_max], |c| <= hw.
    from_hi = reach.lateral_max_m + hw * (e - 1.0) - y_hi * e  # the largest eta' from y_hi
    from_lo = reach.lateral_min_m - hw * (e - 1.0) - y_lo * e  # the least eta' from y_lo
    assert from_hi == pytest.approx(y_lo, abs=1e-12)  # the best from the inner edge ...
    assert from_lo == pytest.approx(y_hi, abs=1e-12)  # ... and from the outer one
    (x_lo, _), (x_hi, _) = infinite_step_box(robot, w, "left")
    hl = 0.5 * robot.foot_length_m
    assert x_hi * e - hl * (e - 1.0) - reach.forward_m == pytest.approx(x_hi, abs=1e-12)
    assert x_lo * e + hl * (e - 1.0) + reach.backward_m == pytest.approx(x_lo, abs=1e-12)


@st.composite
def robots(draw):
    """Robot settings across the range the issue names: CoM height, reach boxes, swing
    limits, soles and point feet."""
    z = draw(st.floats(0.3, 1.0))
    leg = z * draw(st.floats(1.08, 1.3))
    l_min = draw(st.floats(0.05, 0.15))
    reach = ReachConfig(
        forward_m=draw(st.floats(0.25, 0.5)) * leg / 0.95,
        backward_m=draw(st.floats(0.15, 0.3)) * leg / 0.95,
        lateral_min_m=l_min,
        lateral_max_m=l_min + draw(st.floats(0.2, 0.35)) * leg / 0.95,
    )
    t_min = draw(st.floats(0.15, 0.35))
    point = draw(st.booleans())
    return RobotConfig(
        com_height_m=z,
        leg_length_m=leg,
        foot_length_m=0.0 if point else draw(st.floats(0.08, 0.22)),
        foot_width_m=0.0 if point else draw(st.floats(0.04, 0.1)),
        reach=reach,
        min_swing_s=t_min,
        max_swing_s=t_min + draw(st.floats(0.3, 0.6)),
    )


@pytest.mark.slow
@settings(max_examples=12, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(
    robot=robots(),
    direction_deg=st.sampled_from([0.0, 90.0, 180.0, 270.0, 45.0, 225.0]),
    phase=st.sampled_from([0.25, 0.5]),
    chooser=st.sampled_from(["mpc", "analytic"]),
)
def test_no_controller_beats_the_ceiling_on_random_robots(robot, direction_deg, phase, chooser):
    sc = Scenario(name="random-robot", duration_s=10.0, robot=robot)
    sc.gait.swing_period_s = min(max(0.5, robot.min_swing_s + 0.05), robot.max_swing_s - 0.05)
    sc.gait.speed_mps = 0.3 * robot.reach.forward_m / sc.gait.swing_period_s
    sc.gait.step_width_m = robot.reach.lateral_min_m + 0.25 * (
        robot.reach.lateral_max_m - robot.reach.lateral_min_m
    )
    sc.controller.step_chooser = chooser
    try:
        sc.validate()
    except ConfigError:
        assume(False)
    trial = PushTrial(direction_deg, phase=phase)
    ceiling = capturability_ceiling(sc, trial)
    for timing in ("mechanical", "clock"):
        limit = max_survivable_push(sc, trial, timing)
        assert limit <= ceiling + BOUND_TOL_MPS, (timing, limit, ceiling)


# The fine bisection for the controller below. [m/s]
FINE_RESOLUTION_MPS = 0.002


@pytest.mark.slow
def test_ceiling_bounds_a_short_robot_pushed_inward():
    """A robot from the ranges above (``short_robot_scenario``: a seeded numpy draw, not
    hypothesis; 0.14 m of lean, a 0.35 s quickest step). The
    controller survives a 0.1 s inward push at mid-swing of 0.914 m/s by a quickest step
    out, then a 0.8 s stance on it while the CP swings back: more than the ceiling's
    former 0.908 m/s, whose grid held later stances no longer than nominal (0.5 s). The
    searched stance times find such plans (0.934 m/s)."""
    sc = short_robot_scenario()
    trial = PushTrial(90.0, phase=0.5)
    ceiling = capturability_ceiling(sc, trial)
    limit = max_survivable_push(sc, trial, "mechanical", resolution_mps=FINE_RESOLUTION_MPS)
    assert limit <= ceiling + FINE_RESOLUTION_MPS, (limit, ceiling)


@pytest.mark.parametrize("vel_world", [(0.0, 0.0), (1.5, -0.3)])
def test_the_first_foot_is_one_the_swing_foot_can_get_to(vel_world):
    """With the swing foot's measured motion, the plan's first foot lies within
    ``v0 T +- a T^2 / 2`` of the swing foot per axis (T the first stance), which binds
    when the foot hovers far from the best landing point and the time is short (a lower
    bound than without it), and not at all once the time covers the reach range."""
    sc = Scenario(name="plan", duration_s=10.0)
    sc.validate()
    robot = sc.robot
    free = state_at_push(sc, PushTrial(180.0))  # the LIPM: no swing foot motion
    assert free.swing_pos_world is None
    # The swing foot hovering 0.3 m ahead of the stance foot, a backward push.
    swing_pos = (free.stance.pos_world[0] + 0.3, free.stance.pos_world[1] + 0.2)
    held = dataclasses.replace(free, swing_pos_world=swing_pos, swing_vel_world=vel_world)
    a = robot.swing_max_accel_mps2
    for t0, binds in ((0.05, True), (0.6, False)):
        stance_s = [t0, 0.3, 0.3, 0.3, 0.3]
        plan = capture_plan(robot, held, 180.0, 0.1, stance_s)
        first = plan.feet_world[0]
        for i in range(2):
            coast = swing_pos[i] + vel_world[i] * t0
            assert abs(first[i] - coast) <= 0.5 * a * t0 * t0 + PLAN_TOL_M
        unconstrained = capture_plan(robot, free, 180.0, 0.1, stance_s).dv_mps
        if binds:
            assert plan.dv_mps < unconstrained - 0.05
        else:
            assert plan.dv_mps == pytest.approx(unconstrained, abs=1e-6)
