"""Swing-foot trajectory: quintic boundary conditions, smooth re-planning, landing."""

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from mpc.wbc.swing import SwingSettings, SwingTrajectory, evaluate, quintic


def test_quintic_meets_both_ends_and_its_derivatives_match_finite_differences():
    c = quintic(0.1, -0.4, 2.0, 0.7, 0.3, -1.0, 0.35)
    p, v, a = evaluate(c, 0.0)
    assert (p, v, a) == pytest.approx((0.1, -0.4, 2.0))
    p, v, a = evaluate(c, 0.35)
    assert (p, v, a) == pytest.approx((0.7, 0.3, -1.0))
    h = 1e-6
    for t in (0.05, 0.2, 0.3):
        fd_v = (evaluate(c, t + h)[0] - evaluate(c, t - h)[0]) / (2 * h)
        fd_a = (evaluate(c, t + h)[1] - evaluate(c, t - h)[1]) / (2 * h)
        assert evaluate(c, t)[1] == pytest.approx(fd_v, abs=1e-6)
        assert evaluate(c, t)[2] == pytest.approx(fd_a, abs=1e-4)


def test_replanning_to_the_same_target_changes_nothing():
    a = SwingTrajectory(0.0, np.array([0.0, 0.1, 0.0]), 0.5)
    b = SwingTrajectory(0.0, np.array([0.0, 0.1, 0.0]), 0.5)
    a.set_target(0.0, np.array([0.3, 0.1]))
    b.set_target(0.0, np.array([0.3, 0.1]))
    for t in np.arange(0.0, 0.4, 0.01):
        b.set_target(t, np.array([0.3, 0.1]))  # same target: no re-plan
        np.testing.assert_allclose(a.reference(t)[0], b.reference(t)[0], atol=1e-12)


def test_touchdown_lands_at_the_commanded_time_with_the_landing_speed():
    s = SwingSettings()
    traj = SwingTrajectory(0.0, np.array([0.0, 0.1, 0.0]), 0.5, s)
    traj.set_target(0.0, np.array([0.25, 0.12]))
    z_top = max(traj.reference(t)[0][2] for t in np.arange(0.0, 0.3, 0.01))
    assert z_top == pytest.approx(s.clearance_m, abs=1e-3)
    traj.touch_down(0.3, 0.06)  # an early touchdown
    p, v, _ = traj.reference(0.36)
    assert p[2] == pytest.approx(0.0, abs=1e-9)
    assert v[2] == pytest.approx(-s.landing_speed_mps)
    np.testing.assert_allclose(p[:2], (0.25, 0.12), atol=1e-9)


def _descent_speed_at_contact(settings: SwingSettings, t_down: float, measured_z_m=None):
    """Downward speed [m/s] of a swing's reference when it reaches the ground, touchdown
    commanded at ``t_down`` [s] of a 0.5 s swing with contact 0.05 s later."""
    traj = SwingTrajectory(0.0, np.array([0.0, 0.1, 0.0]), 0.5, settings)
    traj.set_target(0.0, np.array([0.2, 0.1]))
    for t in np.arange(0.0, t_down, 0.005):  # followed tick by tick, as in a run
        traj.reference(t)
    traj.touch_down(t_down, 0.05, measured_z_m)
    p, v, _ = traj.reference(t_down + 0.05)
    assert p[2] == pytest.approx(0.0, abs=1e-9)
    return -v[2]


def test_an_early_touchdown_from_high_up_lands_at_the_early_landing_speed():
    s = SwingSettings(early_landing_speed_mps=0.8)
    # Commanded at the clearance (t = 0.2 s of a 0.5 s swing): the early speed.
    assert _descent_speed_at_contact(s, 0.2) == pytest.approx(0.8)
    # Hovering (after 85% of the swing): the usual speed, unless the measured foot is
    # still high (it lags its reference).
    assert _descent_speed_at_contact(s, 0.45) == pytest.approx(s.landing_speed_mps)
    assert _descent_speed_at_contact(s, 0.45, measured_z_m=0.04) == pytest.approx(0.8)
    # Off (the default): every landing at the usual speed.
    assert _descent_speed_at_contact(SwingSettings(), 0.2) == pytest.approx(
        SwingSettings().landing_speed_mps
    )


@settings(max_examples=40, deadline=None)
@given(
    tx=st.floats(-0.4, 0.5),
    ty=st.floats(-0.5, 0.5),
    t_move=st.floats(0.0, 0.45),
    t_down=st.floats(0.05, 0.8),
    delay=st.floats(0.0, 0.2),
)
def test_no_nan_and_the_foot_never_goes_below_ground_before_touchdown(
    tx, ty, t_move, t_down, delay
):
    traj = SwingTrajectory(0.0, np.array([0.0, 0.1, 0.0]), 0.5)
    traj.set_target(0.0, np.array([0.2, 0.1]))
    touched = False
    for t in np.arange(0.0, 1.0, 0.005):
        if not touched and t >= t_move:
            traj.set_target(t, np.array([tx, ty]))
        if not touched and t >= t_down:
            traj.touch_down(t, delay)
            touched = True
        p, v, a = traj.reference(t)
        assert np.all(np.isfinite(p)) and np.all(np.isfinite(v)) and np.all(np.isfinite(a))
        if not touched:
            assert p[2] >= -1e-9


def _peak_horizontal_accel(traj, t0, t1):
    return max(np.linalg.norm(traj.reference(t)[2][:2]) for t in np.arange(t0, t1, 1e-4))


def test_a_late_target_move_is_spread_over_the_time_left_to_contact():
    # Past the arrival time (70% of 0.5 s) the target moves 2 cm, then touchdown is
    # commanded 40 ms out: the foot is at the new target at contact, not 30 ms after the
    # move with a jerk.
    s = SwingSettings()
    traj = SwingTrajectory(0.0, np.array([0.0, 0.1, 0.0]), 0.5, s)
    traj.set_target(0.0, np.array([0.25, 0.1]))
    traj.set_target(0.40, np.array([0.27, 0.1]))
    traj.touch_down(0.40, 0.08)
    p, _, _ = traj.reference(0.48)
    np.testing.assert_allclose(p[:2], (0.27, 0.1), atol=1e-9)
    # The quintic over the 80 ms left asks for 5.77 * 0.02 / 0.08^2 = 18 m/s^2 at most.
    assert _peak_horizontal_accel(traj, 0.40, 0.48) == pytest.approx(18.04, rel=0.02)


@settings(max_examples=30, deadline=None)
@given(jump=st.floats(0.005, 0.3), t_move=st.floats(0.36, 0.6))
def test_a_late_target_move_asks_no_more_than_the_acceleration_limit(jump, t_move):
    s = SwingSettings()
    traj = SwingTrajectory(0.0, np.array([0.0, 0.1, 0.0]), 0.5, s)
    traj.set_target(0.0, np.array([0.25, 0.1]))
    traj.set_target(t_move, np.array([0.25 + jump, 0.1]))
    traj.touch_down(t_move, 0.04)
    # The foot is at rest when the target moves, so the rest-to-rest bound holds exactly.
    assert _peak_horizontal_accel(traj, t_move, t_move + 0.5) <= s.max_accel_mps2 * 1.001


@pytest.mark.parametrize("land_z", [0.0, -0.1])
def test_a_target_that_creeps_as_the_foot_arrives_does_not_take_the_foot_back(land_z):
    """Re-aimed every 3 ms tick at a target creeping back 10 um a tick (as the footstep
    MPC's answer moves), flat and over a step down: once past its arrival time the foot
    stays within 1 mm of the target. (Stretching the braking move to the contact once
    took it 2.6 cm back.)"""
    nominal_s, tick_s, creep_m = 0.7, 0.003, 1e-5
    traj = SwingTrajectory(0.0, np.array([0.0, 0.0, 0.0]), nominal_s, SwingSettings())
    arrive_s = SwingSettings().arrive_fraction * nominal_s
    for k in range(round(nominal_s / tick_s)):
        t = k * tick_s
        target_x = 0.57 - creep_m * k
        traj.set_target(t, np.array([target_x, 0.0]), land_z)
        p, _, _ = traj.reference(t)
        if t >= arrive_s:
            assert abs(p[0] - target_x) <= 1e-3, t


# -- over terrain ----------------------------------------------------------------------------

# Treads 0.30 m deep, 0.10 m apart in height: tread k spans x in [0.3 k, 0.3 (k + 1)].
TREAD_RUN_M, TREAD_RISE_M, SOLE_HALF_M = 0.30, 0.10, 0.11


def _ground_under_sole(x: float, rise: float) -> float:
    """The highest tread top under a sole centred at ``x`` (a flight of treads ``rise``
    apart) [m]."""
    lo, hi = x - SOLE_HALF_M, x + SOLE_HALF_M
    first, last = math.floor(lo / TREAD_RUN_M), math.floor(hi / TREAD_RUN_M)
    return max(k * rise for k in range(first, last + 1))


@pytest.mark.parametrize("rise", [TREAD_RISE_M, -TREAD_RISE_M])
@pytest.mark.parametrize("touchdown_at", [0.45, 0.62])
def test_over_a_flight_the_sole_never_goes_into_a_tread_and_lands_at_its_height(rise, touchdown_at):
    """A stride from tread 0 to tread 2 (up or down), the touchdown early or on time: at
    every millisecond the reference sole is above every tread it is over, and it reaches
    the landing tread's height at the contact time."""
    start = np.array([0.5 * TREAD_RUN_M, 0.1, 0.0])
    target = (2.5 * TREAD_RUN_M, 0.1)
    land, top = 2 * rise, max(0.0, rise, 2 * rise)
    traj = SwingTrajectory(0.0, start, 0.7)
    contact_t = touchdown_at + 0.08
    for t in np.arange(0.0, contact_t + 1e-9, 0.001):
        traj.set_target(t, np.array(target), land, top)
        if abs(t - touchdown_at) < 5e-4:
            traj.touch_down(t, contact_t - t)
        p, _, _ = traj.reference(t)
        assert np.all(np.isfinite(p))
        assert p[2] >= _ground_under_sole(p[0], rise) - 1e-9, (t, p)
    p, _, _ = traj.reference(contact_t)
    assert p[2] == pytest.approx(land, abs=1e-9)
    assert p[0] == pytest.approx(target[0], abs=1e-3)


def test_a_step_up_rises_before_it_moves():
    traj = SwingTrajectory(0.0, np.array([0.15, 0.1, 0.0]), 0.7)
    settings = traj.s
    for t in np.arange(0.0, 0.3, 0.001):
        traj.set_target(t, np.array([0.75, 0.1]), 0.2, 0.2)
        p, v, _ = traj.reference(t)
        if p[2] < 0.2 + settings.edge_clearance_m - 1e-6:
            assert p[0] == pytest.approx(0.15, abs=1e-12) and v[0] == 0.0, t
