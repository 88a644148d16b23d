"""A lost CoM state is predicted with the LIPM (checked against numerical integration),
a frozen one is recognised, and the return of sensing is signalled."""

import math

import pytest
from scipy.integrate import solve_ivp

from mpc.control.state_guard import StateGuard
from mpc.sim.backend import FootState, Measurement

W = math.sqrt(9.81 / 0.85)
FOOT = FootState((0.0, 0.0), 0.0, True)
NAN = (math.nan, math.nan)


def meas(t, com, vel):
    cp = (com[0] + vel[0] / W, com[1] + vel[1] / W)
    return Measurement(t, cp, com, vel, FOOT, FOOT)


def test_a_lost_state_follows_the_lipm():
    guard = StateGuard(W)
    m, resumed = guard.check(meas(0.0, (0.02, 0.01), (0.3, -0.1)), (0.0, 0.0), (0, 0), False)
    assert not resumed and not guard.blind
    cop = (-0.01, 0.03)
    for k in range(1, 11):
        lost = Measurement(0.003 * k, NAN, NAN, NAN, FOOT, FOOT)
        m, resumed = guard.check(lost, cop, (0.0, 0.0), has_cp_estimate=False)
    assert guard.blind and guard.blind_ticks == 10

    def lipm(t, s):  # c'' = w^2 (c - p)
        return [s[2], s[3], W * W * (s[0] - cop[0]), W * W * (s[1] - cop[1])]

    ref = solve_ivp(lipm, (0.0, 0.03), [0.02, 0.01, 0.3, -0.1], rtol=1e-11, atol=1e-13).y[:, -1]
    assert m.com_world == pytest.approx(ref[:2], abs=1e-9)
    assert m.com_vel_world == pytest.approx(ref[2:], abs=1e-8)
    assert m.cp_world == pytest.approx((ref[0] + ref[2] / W, ref[1] + ref[3] / W), abs=1e-8)
    _, resumed = guard.check(meas(0.033, (0.03, 0.0), (0.3, 0.0)), cop, (0, 0), True)
    assert resumed and not guard.blind


def test_a_nan_first_sample_is_at_rest_over_the_feet():
    guard = StateGuard(W)
    lost = Measurement(0.0, NAN, NAN, NAN, FOOT, FOOT)
    m, _ = guard.check(lost, (0.0, 0.0), (0.05, -0.02), has_cp_estimate=False)
    assert m.com_world == (0.05, -0.02) and m.com_vel_world == (0.0, 0.0)
    assert m.cp_world == (0.05, -0.02)
    m, _ = guard.check(lost, (0.05, -0.02), (0.05, -0.02), has_cp_estimate=True)
    assert all(math.isnan(v) for v in m.cp_world)  # the estimator carries its own


def test_frozen_while_moving_is_lost_but_rest_is_not():
    guard = StateGuard(W)
    moving = meas(0.0, (0.1, 0.0), (0.4, 0.0))
    guard.check(moving, (0.0, 0.0), (0, 0), True)
    m, _ = guard.check(meas(0.003, (0.1, 0.0), (0.4, 0.0)), (0.0, 0.0), (0, 0), True)
    assert guard.blind and m.com_world[0] > 0.1  # predicted on, not frozen
    still = StateGuard(W)  # at rest the state repeats exactly and is real
    for k in range(5):
        m, _ = still.check(meas(0.003 * k, (0.0, 0.0), (0.0, 0.0)), (0.0, 0.0), (0, 0), True)
    assert not still.blind and m == meas(0.012, (0.0, 0.0), (0.0, 0.0))
