"""CP trajectory estimation from noisy samples ([0104])."""

import math
import random

import numpy as np
import pytest

from mpc.lipm.estimator import CpRay, CpTrajectoryEstimator, fit_cp_ray
from mpc.lipm.model import omega, propagate_cp

W = omega(0.85)
DT = 1.0 / 333.0


def true_cp(t, cop, cp0):
    return propagate_cp(np.array(cp0), np.array(cop), W, t)


def test_noise_free_estimate_is_exact_across_cop_switch():
    est = CpTrajectoryEstimator(W, window_samples=6)
    cop_a, cop_b = (0.0, -0.1), (0.25, 0.1)
    cp = np.array([0.05, -0.02])
    cop_before = cop_a
    for k in range(200):
        got = est.update(k * DT, tuple(cp), cop_before)
        np.testing.assert_allclose(got, cp, atol=1e-12)
        cop_before = cop_a if k < 100 else cop_b  # held over [k, k + 1]
        cp = propagate_cp(cp, np.array(cop_before), W, DT)


def test_window_reduces_noise():
    rng = random.Random(3)
    sigma = 0.005
    cop, cp0 = (0.0, 0.0), (0.02, 0.01)
    est = CpTrajectoryEstimator(W, window_samples=6)
    raw_err, est_err = [], []
    for k in range(150):
        t = k * DT
        cp = true_cp(t, cop, cp0)
        meas = (cp[0] + rng.gauss(0, sigma), cp[1] + rng.gauss(0, sigma))
        got = est.update(t, meas, cop)
        if k > 20:
            raw_err.append(math.dist(meas, cp))
            est_err.append(math.dist(got, cp))
    assert np.sqrt(np.mean(np.square(est_err))) < 0.75 * np.sqrt(np.mean(np.square(raw_err)))


def test_batch_fit_recovers_cop_and_cp():
    cop, cp0 = (0.1, -0.05), (0.2, 0.03)
    times = np.arange(30) * DT
    cps = np.array([true_cp(t, cop, cp0) for t in times])
    ray = fit_cp_ray(times, cps, W)
    np.testing.assert_allclose(ray.origin, cop, atol=1e-9)
    np.testing.assert_allclose(ray.cp, cps[-1], atol=1e-9)
    assert isinstance(ray, CpRay)
    np.testing.assert_allclose(ray.at(0.1, W), true_cp(times[-1] + 0.1, cop, cp0), atol=1e-9)


def test_window_one_passes_measurements_through():
    est = CpTrajectoryEstimator(W, window_samples=1)
    est.update(0.0, (0.0, 0.0), (0.0, 0.0))
    assert est.update(DT, (0.3, -0.2), (0.0, 0.0)) == pytest.approx((0.3, -0.2))


def test_non_finite_sample_is_skipped():
    est = CpTrajectoryEstimator(W, window_samples=4)
    est.update(0.0, (0.1, 0.0), (0.0, 0.0))
    got = est.update(DT, (math.nan, 0.0), (0.0, 0.0))
    assert got == pytest.approx(tuple(true_cp(DT, (0.0, 0.0), (0.1, 0.0))))


def test_push_after_contact_matches_simulation():
    """What the rest of a push adds by the end of the next stance, against integration."""
    from mpc.lipm.estimator import PushedCpRay
    from mpc.lipm.model import effective_cop

    accel, push_s, contact_s, stance_s = (0.0, 8.0), 0.06, 0.02, 0.5
    ray = PushedCpRay((0.0, 0.0), (0.05, 0.02), accel, push_s)
    d = ray.after_contact(contact_s, stance_s, W)
    # Simulate the next stance about a CoP at 0, with and without the remaining push.
    xi0 = np.array([0.02, 0.01])
    rest = push_s - contact_s
    pushed_cop = effective_cop(np.zeros(2), np.array(accel), 1.0, W)
    with_push = propagate_cp(
        propagate_cp(xi0, pushed_cop, W, rest), np.zeros(2), W, stance_s - rest
    )
    without = propagate_cp(xi0, np.zeros(2), W, stance_s)
    np.testing.assert_allclose(with_push - without, d, atol=1e-12)
    assert ray.after_contact(push_s + 0.01, stance_s, W) == (0.0, 0.0)


@pytest.mark.parametrize("contact_s", [0.02, 0.06, 0.15])
def test_pushed_ray_before_contact_matches_simulation(contact_s):
    """The CP at contact with a push on for part (or all) of the time, against stepping
    the dynamics with the push as a shifted CoP."""
    from mpc.lipm.estimator import PushedCpRay
    from mpc.lipm.model import effective_cop

    cop, cp0, accel, push_s = np.array([0.01, -0.1]), np.array([0.05, -0.02]), (3.0, 8.0), 0.08
    ray = PushedCpRay(tuple(cop), tuple(cp0), accel, push_s)
    on = min(push_s, contact_s)
    pushed_cop = effective_cop(cop, np.array(accel), 1.0, W)
    want = propagate_cp(propagate_cp(cp0, pushed_cop, W, on), cop, W, contact_s - on)
    np.testing.assert_allclose(ray.at(contact_s, W), want, atol=1e-12)
    # Without a push the ray is the plain one.
    plain = PushedCpRay(tuple(cop), tuple(cp0), (0.0, 0.0), push_s)
    assert plain.at(contact_s, W) == pytest.approx(CpRay(tuple(cop), tuple(cp0)).at(contact_s, W))


def test_a_cp_jump_is_taken_as_an_impulse_not_as_a_force():
    """A jump bigger than the gate moves the estimate at once and leaves the disturbance
    alone; the same jump with the gate off is read as a large force."""
    gate_mps2 = 60.0
    gated = CpTrajectoryEstimator(W, 4, 0.3, gate_mps2)
    plain = CpTrajectoryEstimator(W, 4, 0.3)
    cop, cp0 = (0.0, 0.0), (0.02, 0.0)
    for est in (gated, plain):
        est.update(0.0, cp0, cop)
    # An impulse of 0.3 m/s: the CP jumps by dv / w between two samples.
    jumped = (true_cp(DT, cop, cp0)[0] + 0.3 / W, 0.0)
    assert gated.update(DT, jumped, cop) == pytest.approx(jumped, abs=1e-12)
    assert gated.accel_world == (0.0, 0.0) and gated.jumps == 1
    plain.update(DT, jumped, cop)
    # Read as a force: about 30 m/s^2, six times the default push threshold (5 m/s^2).
    assert plain.accel_world[0] > 20.0 and plain.jumps == 0


@pytest.mark.parametrize("accel", [5.0, 30.0])
def test_a_held_force_below_the_gate_is_never_a_jump(accel):
    """A push of up to half the gate, held 0.1 s from a sample instant, is filtered as a
    force: the observer converges on it and no sample is a jump."""
    from mpc.lipm.model import effective_cop

    est = CpTrajectoryEstimator(W, 4, 0.3, 2.0 * accel)
    cop, xi = np.zeros(2), np.array([0.02, 0.0])
    est.update(0.0, tuple(xi), tuple(cop))
    pushed = effective_cop(cop, np.array([accel, 0.0]), 1.0, W)
    for k in range(1, round(0.1 / DT) + 1):
        xi = propagate_cp(xi, pushed, W, DT)
        est.update(k * DT, tuple(xi), tuple(cop))
    assert est.jumps == 0
    assert est.accel_world[0] == pytest.approx(accel, rel=0.05)


@pytest.mark.parametrize("window", [1, 4])
def test_the_newest_sample_alone_reads_a_held_force_at_once(window):
    """Noise-free, the first sample under a held force implies the whole force, and so
    does every later one with a one-sample window (the filtered estimate reaches only the
    gain's share after one sample; with a longer window the CP estimate lags and the
    sample reads more). The CP is integrated numerically here, ``xi' = w (xi - p) + a /
    w``, independently of the estimator's closed form."""
    from scipy.integrate import solve_ivp

    accel = np.array([7.0, -3.0])  # [m/s^2]
    cop, xi = np.zeros(2), np.array([0.02, 0.01])
    est = CpTrajectoryEstimator(W, window, 0.3, 60.0)
    est.update(0.0, tuple(xi), tuple(cop))
    for k in range(1, 6):
        sol = solve_ivp(
            lambda _t, x: W * (x - cop) + accel / W, (0.0, DT), xi, rtol=1e-12, atol=1e-14
        )
        xi = sol.y[:, -1]
        est.update(k * DT, tuple(xi), tuple(cop))
        if k == 1:
            assert est.accel_world == pytest.approx(tuple(0.3 * accel), abs=1e-5)
        if k == 1 or window == 1:
            assert est.sample_accel_world == pytest.approx(tuple(accel), abs=1e-5)
        else:  # the lagging CP estimate adds to the innovation, in the force's direction
            assert np.dot(est.sample_accel_world, accel) > np.dot(accel, accel)
    assert est.jumps == 0


def test_without_the_observer_the_sample_reads_no_force():
    est = CpTrajectoryEstimator(W, 4)
    est.update(0.0, (0.0, 0.0), (0.0, 0.0))
    est.update(DT, (0.05, 0.0), (0.0, 0.0))
    assert est.sample_accel_world == (0.0, 0.0) == est.accel_world
