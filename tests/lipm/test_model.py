"""LIPM closed forms against numerical integration (independent reference)."""

import math

import numpy as np
import pytest

from mpc.errors import MpcError
from mpc.lipm.model import (
    GRAVITY_MPS2,
    capture_point,
    effective_cop,
    omega,
    propagate_com,
    propagate_cp,
)
from tests.helpers import rk4_lipm

CLOSED_FORM_TOL = 1e-9


def test_omega_from_height():
    assert omega(0.81, 9.81) == pytest.approx(math.sqrt(9.81 / 0.81))
    assert omega(1.0) == pytest.approx(math.sqrt(GRAVITY_MPS2))
    with pytest.raises(MpcError, match="CoM height"):
        omega(-0.1)


@pytest.mark.parametrize(
    "com, vel, cop, t",
    [((0.1, -0.05), (0.4, 0.2), (0.0, 0.0), 0.5), ((1.0, 2.0), (-0.3, 0.0), (0.9, 2.1), 0.73)],
)
def test_propagate_com_matches_integration(com, vel, cop, t):
    w = omega(0.85)
    c_ref, v_ref = rk4_lipm(com, vel, cop, w, t)
    c, v = propagate_com(np.array(com), np.array(vel), np.array(cop), w, t)
    np.testing.assert_allclose(c, c_ref, atol=CLOSED_FORM_TOL)
    np.testing.assert_allclose(v, v_ref, atol=CLOSED_FORM_TOL)


def test_cp_propagation_matches_integrated_com():
    w = omega(0.9)
    com, vel, cop, t = np.array([0.2, 0.1]), np.array([0.5, -0.2]), np.array([0.05, 0.0]), 0.6
    c_ref, v_ref = rk4_lipm(com, vel, cop, w, t)
    xi_ref = capture_point(c_ref, v_ref, w)
    xi = propagate_cp(capture_point(com, vel, w), cop, w, t)
    np.testing.assert_allclose(xi, xi_ref, atol=CLOSED_FORM_TOL)


def test_force_equals_shifted_cop():
    w, mass = omega(0.85), 60.0
    com, vel, cop, force, t = (0.0, 0.0), (0.5, 0.0), (0.02, 0.0), (300.0, -120.0), 0.1
    c_ref, v_ref = rk4_lipm(com, vel, cop, w, t, force=force, mass=mass)
    p_eff = effective_cop(np.array(cop), np.array(force), mass, w)
    c, v = propagate_com(np.array(com), np.array(vel), p_eff, w, t)
    np.testing.assert_allclose(c, c_ref, atol=CLOSED_FORM_TOL)
    np.testing.assert_allclose(v, v_ref, atol=CLOSED_FORM_TOL)


def test_push_in_cp_units_matches_note():
    """Note section 6: a force F held for dt moves the CP by F (e^{w dt} - 1) / (m w^2)."""
    w, mass, f, dt = omega(0.85), 60.0, 400.0, 0.1
    c, v = propagate_com(
        np.zeros(2), np.zeros(2), effective_cop(np.zeros(2), np.array([f, 0]), mass, w), w, dt
    )
    d_xi = capture_point(c, v, w)[0]
    assert d_xi == pytest.approx(f * (math.exp(w * dt) - 1.0) / (mass * w * w), abs=CLOSED_FORM_TOL)
