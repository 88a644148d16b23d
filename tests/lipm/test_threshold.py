"""Threshold recursion, time to threshold and the crossing rule."""

import math

import numpy as np
import pytest
from hypothesis import assume, given
from hypothesis import strategies as st

from mpc.lipm.model import omega, propagate_cp
from mpc.lipm.nominal import nominal_offsets
from mpc.lipm.threshold import crossing_rule, threshold_recursion, time_to_line, time_to_threshold

TOL = 1e-9
W = omega(0.85)
coord = st.floats(-2.0, 2.0)
point = st.tuples(coord, coord)


def straight_pattern(n, stride, width):
    """CoPs p_1..p_n of a straight walk from a right stance foot at (0, -W/2)."""
    return np.array([[j * stride, width / 2 if j % 2 else -width / 2] for j in range(1, n + 1)])


@pytest.mark.parametrize(
    "stride, width, period", [(0.25, 0.2, 0.5), (0.4, 0.25, 0.35), (0.0, 0.2, 0.6)]
)
def test_recursion_equals_closed_forms(stride, width, period):
    n = 40
    cops = straight_pattern(n, stride, width)
    off = nominal_offsets(stride, width, period, W)
    # Periodic terminal: every threshold has the end-of-step offset from its stance CoP.
    lateral_sign_n = -1.0 if n % 2 else 1.0  # foot n is left when n is odd: next swing is right
    terminal = cops[-1] + [off.forward_end_m, lateral_sign_n * off.lateral_end_m]
    thetas = threshold_recursion(cops, [period] * n, terminal, W)
    p0 = np.array([0.0, -width / 2])
    all_cops = np.vstack([p0, cops])
    for j in range(n + 1):
        sign = 1.0 if j % 2 == 0 else -1.0  # from a right stance the swing side is +y
        expected = all_cops[j] + [off.forward_end_m, sign * off.lateral_end_m]
        np.testing.assert_allclose(thetas[j], expected, atol=TOL)
    # A stop at the end changes the early thresholds by less than e^{-w T n}.
    stopped = threshold_recursion(cops, [period] * n, cops[-1], W)
    early = n - math.ceil(-math.log(TOL) / (W * period)) - 1
    np.testing.assert_allclose(stopped[:early], thetas[:early], atol=TOL)
    # Start-of-step offset: threshold minus next CoP (math note section 3, special case).
    np.testing.assert_allclose(
        thetas[0] - cops[0], [off.forward_start_m, -off.lateral_start_m], atol=TOL
    )


@given(
    cops=st.lists(point, min_size=1, max_size=8),
    periods=st.lists(st.floats(0.2, 1.0), min_size=8, max_size=8),
    terminal=point,
)
def test_thresholds_lie_on_segment_to_next_target(cops, periods, terminal):
    n = len(cops)
    thetas = threshold_recursion(cops, periods[:n], terminal, W)
    assert np.all(np.isfinite(thetas))
    for j in range(n):
        p, target, theta = np.array(cops[j]), thetas[j + 1], thetas[j]
        seg = target - p
        rel = theta - p
        assert abs(seg[0] * rel[1] - seg[1] * rel[0]) <= 1e-9 * (1 + np.dot(seg, seg))
        if np.dot(seg, seg) > 1e-18:
            frac = np.dot(rel, seg) / np.dot(seg, seg)
            assert -1e-12 <= frac <= 1 + 1e-12
            assert frac == pytest.approx(math.exp(-W * periods[j]), rel=1e-9)


@given(cop=point, theta=point, tau=st.floats(0.0, 1.0))
def test_time_to_threshold_inverts_propagation(cop, theta, tau):
    assume(math.dist(cop, theta) > 1e-3)
    cp = propagate_cp(np.array(theta), np.array(cop), W, -tau)
    assert time_to_threshold(cp, cop, theta, W) == pytest.approx(tau, abs=1e-9)


def test_time_to_threshold_is_inf_when_moving_away():
    assert time_to_threshold((-0.1, 0.0), (0.0, 0.0), (0.3, 0.0), W) == math.inf


@given(cp=point, cop=point, q=point, r=point)
def test_crossing_lies_on_ray_and_line(cp, cop, q, r):
    assume(math.dist(cp, cop) > 1e-2 and math.dist(q, r) > 1e-2)
    hit = crossing_rule(cp, cop, q, r, W)
    if hit is None:
        return
    tau, pt = hit
    assume(abs(tau) < 3.0)
    # On the ray: the CP reaches it after tau.
    np.testing.assert_allclose(propagate_cp(np.array(cp), np.array(cop), W, tau), pt, atol=1e-7)
    # On the line through q and r.
    d = np.subtract(r, q)
    rel = np.subtract(pt, q)
    assert abs(d[0] * rel[1] - d[1] * rel[0]) <= 1e-7 * np.linalg.norm(d) * (
        1 + np.linalg.norm(rel)
    )


def test_crossing_at_nominal_threshold():
    """On a nominal pattern the CP ray meets the target trajectory exactly at theta_0."""
    stride, width, period = 0.25, 0.2, 0.5
    cops = straight_pattern(10, stride, width)
    off = nominal_offsets(stride, width, period, W)
    thetas = threshold_recursion(cops, [period] * 10, cops[-1], W)
    p0 = np.array([0.0, -width / 2])
    cp_now = p0 + (thetas[0] - p0) * math.exp(-W * 0.3)
    tau, pt = crossing_rule(cp_now, p0, cops[0], thetas[1], W)
    np.testing.assert_allclose(pt, thetas[0], atol=1e-6)
    assert tau == pytest.approx(0.3, abs=1e-6)
    assert off.forward_end_m > 0


def test_parallel_ray_has_no_crossing():
    assert time_to_line((1.0, 0.0), (0.0, 0.0), (0.0, 1.0), (1.0, 1.0), W) is None
