"""CoP laws and the posture-adjustment request (mpc/control/cop.py), against direct
geometry and the LIPM's own dynamics."""

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from mpc.control.cop import posture_shift, sideways_correction_cop, sideways_error
from mpc.lipm.model import omega
from tests.helpers import rk4_step

coord = st.floats(-2.0, 2.0)


@given(cx=coord, cy=coord, px=coord, py=coord, tx=coord, ty=coord)
def test_sideways_error_is_the_signed_distance_to_the_ray(cx, cy, px, py, tx, ty):
    """Against the cross product: (t - p) x (c - p) / |t - p| is the distance to the left."""
    err, (nx, ny) = sideways_error((cx, cy), (px, py), (tx, ty))
    length = math.hypot(tx - px, ty - py)
    if length == 0.0:
        assert err == 0.0 and (nx, ny) == (0.0, 0.0)
        return
    cross = (tx - px) * (cy - py) - (ty - py) * (cx - px)
    assert err == pytest.approx(cross / length, abs=1e-9)
    assert math.hypot(nx, ny) == pytest.approx(1.0)
    assert nx * (tx - px) + ny * (ty - py) == pytest.approx(0.0, abs=1e-9)


def test_sideways_correction_makes_the_error_decay_at_its_rate():
    """Integrate the LIPM's CP (xi' = w (xi - p)) under the law: the sideways error decays
    as exp(-k t); the progress along the ray is left alone."""
    w, k = omega(0.8), 4.0
    p_nom, threshold = (0.0, 0.0), (0.3, 0.0)
    xi = np.array([0.05, 0.02])
    dt, t_end = 1e-4, 0.2
    for _ in range(round(t_end / dt)):
        p = np.array(sideways_correction_cop(tuple(xi), p_nom, threshold, w, k))
        xi = xi + dt * w * (xi - p)
    assert xi[1] == pytest.approx(0.02 * math.exp(-k * t_end), rel=1e-2)
    assert xi[0] == pytest.approx(0.05 * math.exp(w * t_end), rel=1e-2)


@given(err=st.floats(-0.5, 0.5), gain=st.floats(0.0, 20.0), max_m=st.floats(0.0, 0.5))
def test_posture_shift_points_back_across_the_ray_and_is_bounded(err, gain, max_m):
    """A CP left of the ray (err > 0) asks for a shift to the right, gain times the error,
    never longer than max_m."""
    shift = posture_shift((0.1, err), (0.0, 0.0), (0.3, 0.0), gain, max_m)
    assert shift[0] == pytest.approx(0.0, abs=1e-12)
    assert abs(shift[1]) <= max_m + 1e-12
    assert shift[1] == pytest.approx(max(-max_m, min(max_m, -gain * err)), abs=1e-12)


def _rk4_cp(cp0, cop, w: float, t_s: float, steps: int = 500) -> np.ndarray:
    """The CP under a CoP law ``cop(cp)`` by RK4: xi' = w (xi - p(xi))."""
    xi = np.array(cp0, dtype=float)
    h = t_s / steps

    def f(x):
        return w * (x - np.array(cop(tuple(x))))

    for _ in range(steps):
        xi = rk4_step(f, xi, h)
    return xi


@settings(max_examples=40, deadline=None)
@given(
    cp=st.tuples(coord, coord),
    target=st.tuples(coord, coord),
    gain=st.floats(0.5, 10.0),
    z=st.floats(0.3, 1.0),
    t=st.floats(0.05, 1.0),
)
def test_regulation_cop_makes_the_cp_error_decay_at_its_rate(cp, target, gain, z, t):
    """Integrated with the CoP re-evaluated along the way (RK4), the error is e0 exp(-k t)."""
    from mpc.control.cop import regulation_cop

    w = omega(z)
    xi = _rk4_cp(cp, lambda c: regulation_cop(c, target, w, gain), w, t)
    expected = np.array(target) + (np.array(cp) - np.array(target)) * math.exp(-gain * t)
    np.testing.assert_allclose(xi, expected, atol=1e-8)


@settings(max_examples=40, deadline=None)
@given(
    cp=st.tuples(coord, coord),
    target=st.tuples(coord, coord),
    z=st.floats(0.3, 1.0),
    t=st.floats(0.05, 1.0),
)
def test_reaching_cop_held_constant_takes_the_cp_to_the_target_on_time(cp, target, z, t):
    from mpc.control.cop import reaching_cop

    w = omega(z)
    p = reaching_cop(cp, target, w, t)
    xi = _rk4_cp(cp, lambda c: p, w, t)  # held from the start, not re-evaluated
    np.testing.assert_allclose(xi, target, atol=1e-7 * (1.0 + float(np.max(np.abs(p)))))
