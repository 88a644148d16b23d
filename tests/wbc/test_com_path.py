"""The CoM path over terrain (:mod:`mpc.wbc.com_path`) against independent computations:
finite differences, the LIPM's closed form, and the force a point-foot leg can give."""

import math

import numpy as np
import pytest
from hypothesis import example, given, settings
from hypothesis import strategies as st

from mpc.wbc.com_path import (
    KINK_HALF_M,
    ComPath,
    aimed_path,
    landed_path,
    level_path,
    slope_between,
    stopped_path,
)

G = 9.81
Z0 = 0.73
W = math.sqrt(G / Z0)
FD_H = 1e-6

slopes = st.floats(-0.6, 0.6)


@settings(max_examples=200, deadline=None)
@given(slopes, slopes, st.floats(-0.3, 0.3))
@example(0.0, 0.5, KINK_HALF_M)  # on the kink's end (found by hypothesis in CI)
def test_the_profile_is_continuous_and_its_derivatives_match_finite_differences(k1, k2, u):
    path = ComPath(slope_rear=k1, slope_front=k2)
    z, dz, ddz = path.profile(u)
    zp, dzp, _ = path.profile(u + FD_H)
    zm, dzm, _ = path.profile(u - FD_H)
    # d2z/du2 jumps at the kink's ends: a difference across one is off by O(FD_H) there.
    if abs(abs(u) - KINK_HALF_M) > FD_H:
        assert dz == pytest.approx((zp - zm) / (2 * FD_H), abs=1e-6)
    if abs(abs(u) - KINK_HALF_M) > 2 * FD_H:
        assert ddz == pytest.approx((dzp - dzm) / (2 * FD_H), abs=1e-5)
    # Outside the kink each side is its line through the origin.
    if u <= -KINK_HALF_M:
        assert z == pytest.approx(k1 * u)
    if u >= KINK_HALF_M:
        assert z == pytest.approx(k2 * u)
    for end in (-KINK_HALF_M, KINK_HALF_M):  # the parabola meets both lines
        inside = path.profile(end * (1 - 1e-12))[0]
        assert inside == pytest.approx(path.profile(end * (1 + 1e-12))[0], abs=1e-12)


def _lipm(t, x0, v0, p):
    """The LIPM's closed form: position and velocity along u [m, m/s]."""
    c, s = math.cosh(W * t), math.sinh(W * t)
    return p + (x0 - p) * c + v0 / W * s, (x0 - p) * W * s + v0 * c


@pytest.mark.parametrize(
    "k_rear,k_front", [(1 / 3, 1 / 3), (-1 / 3, -1 / 3), (0.0, 1 / 3), (0.0, -1 / 3)]
)
def test_on_either_plane_the_lipm_force_points_along_the_leg(k_rear, k_front):
    """Horizontal motion by the LIPM (c'' = w^2 (c - p)), height by the path: the force
    that makes it, m (c'', z'' + g), points from the CoP (the foot, at height h) to the CoM
    wherever the CoM is on one of the planes: a point-foot leg gives it, and the plane
    costs the LIPM nothing (Kajita et al. 2001). z'' from finite differences in time of
    z(c(t)); the reference's rate and acceleration against the same differences."""
    h, heading = 0.2, 0.4
    ux, uy = math.cos(heading), math.sin(heading)
    foot = np.array([1.0, -0.5])
    path = ComPath(
        origin_world=(foot[0], foot[1], h + Z0),
        heading_rad=heading,
        slope_rear=k_rear,
        slope_front=k_front,
    )
    x0, v0 = -0.15, 0.55  # along u, from behind the foot to ahead of it

    def com(t):
        x, v = _lipm(t, x0, v0, 0.0)
        return foot + x * np.array([ux, uy]), v * np.array([ux, uy]), W * W * x * np.array([ux, uy])

    dt = 1e-4
    for t in np.linspace(0.02, 0.5, 40):
        c, v, a = com(t)
        along = float((c - foot) @ np.array([ux, uy]))
        z, vz, az = path.reference(t, c, v, a)
        zs = [path.reference(t + k * dt, *com(t + k * dt))[0] for k in (-1, 0, 1)]
        assert vz == pytest.approx((zs[2] - zs[0]) / (2 * dt), abs=1e-6)
        if abs(abs(along) - KINK_HALF_M) > 0.01:
            assert az == pytest.approx((zs[2] - 2 * zs[1] + zs[0]) / dt**2, abs=1e-3)
        if abs(along) > KINK_HALF_M:
            # Force direction (a_u, az + g) parallel to the leg (along, z - h).
            cross = float(a @ np.array([ux, uy])) * (z - h) - along * (az + G)
            assert cross == pytest.approx(0.0, abs=1e-9)


def test_at_touchdown_the_new_rear_plane_is_the_old_front_plane():
    old = ComPath(origin_world=(0.0, 0.0, 0.0 + Z0), slope_rear=0.0, slope_front=1 / 3)
    landed = landed_path(old, (0.3, 0.0, 0.1), 0.0, Z0)
    for x in np.linspace(KINK_HALF_M, 0.3 - KINK_HALF_M, 7):  # between the two feet
        com = np.array([x, 0.05])
        assert landed.height_m(com) == pytest.approx(old.height_m(com), abs=1e-12)
    assert landed.slope_rear == landed.slope_front == pytest.approx(1 / 3)


def test_a_new_slope_or_a_stop_is_blended_from_the_old_height():
    old = ComPath(origin_world=(0.3, 0.0, 0.1 + Z0), slope_rear=1 / 3, slope_front=1 / 3)
    com = np.array([0.42, 0.0])
    t = 2.0
    for new in (
        aimed_path(old, t, com, 0.0, 0.6),
        stopped_path(old, t, com, (0.3, 0.0, 0.1), 0.0, Z0, 0.6),
    ):
        # The same height and rate at the switch; the new path's own height after the blend.
        zero = np.zeros(2)
        assert new.reference(t, com, zero, zero)[0] == pytest.approx(old.height_m(com))
        assert new.reference(t, com, zero, zero)[1] == pytest.approx(0.0, abs=1e-12)
        assert new.blend_at(t + 0.6) == (0.0, 0.0, 0.0)
        assert new.reference(t + 0.6, com, zero, zero)[0] == pytest.approx(0.1 + Z0)


def test_slopes_count_only_the_run_along_the_walking_direction():
    assert slope_between((0.0, 0.1, 0.0), (0.3, -0.1, 0.1), 0.0) == pytest.approx(1 / 3)
    assert slope_between((0.0, 0.1, 0.0), (0.01, -0.1, 0.1), 0.0) == 0.0  # beside: no run
    assert level_path(0.8).height_m(np.array([3.0, -2.0])) == 0.8
