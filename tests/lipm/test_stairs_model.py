"""The CoM-height model on stairs (docs/math.md, "Steps up and down"): the CoM stays
``z0`` above the stance foot, so each stance is the flat LIPM in the stance foot's plane.
Checked against a numerical integration of the 3-D point mass in absolute coordinates
(RK4, the ground force through the CoP on each tread's top), and the thresholds of a
uniform staircase are periodic."""

import math

import numpy as np
import pytest

from mpc.lipm.model import GRAVITY_MPS2, omega
from mpc.lipm.threshold import progress_along, threshold_recursion, time_to_threshold
from tests.helpers import rk4_step

Z0, RISE, RUN, WIDTH, T = 0.75, 0.10, 0.30, 0.20, 0.7
# Steps integrated: the pendulum is unstable and fixed footsteps do not correct it, so
# the integration's own error grows about e^(w T) (12x) a step; six steps keep it far
# below the tolerances (each crossing found to 1e-12 s by bisection on the RK4 step).
N_STEPS = 6


def _staircase(rise_m: float):
    """Footsteps (x, y, z) one per tread, alternating sides, and their thresholds."""
    feet = np.array(
        [[k * RUN, (0.5 if k % 2 == 0 else -0.5) * WIDTH, k * rise_m] for k in range(N_STEPS + 8)]
    )
    w = omega(Z0)
    # The horizontal recursion over the coming footsteps (a long plan, so the ones checked
    # are far from its end), terminal: the CP at the last footstep's CoP.
    thetas = threshold_recursion(feet[1:, :2], [T] * (len(feet) - 1), feet[-1, :2], w)
    return feet, thetas, w


def _accel(state, cop_xyz):
    """The 3-D point mass with its height held: the ground force along CoM - CoP, its
    vertical part m g (so the CoM neither rises nor falls within the stance)."""
    x, y, z = state[:3]
    k = GRAVITY_MPS2 / (z - cop_xyz[2])
    return np.array([k * (x - cop_xyz[0]), k * (y - cop_xyz[1]), 0.0])


def _rk4(state, cop, dt):
    def f(s):
        return np.concatenate([s[3:], _accel(s, cop)])

    return rk4_step(f, state, dt)


@pytest.mark.parametrize("rise_m", [RISE, -RISE, 0.0])
def test_the_integrated_point_mass_reaches_each_threshold_after_the_nominal_stance(rise_m):
    feet, thetas, w = _staircase(rise_m)
    dt = 1e-4
    # Start on stance 0 with the CP on the orbit: at theta_{-1} (the CP when footstep 0
    # landed), at rest vertically, CoM z0 above the stance.
    p0 = feet[0]
    theta_prev = p0[:2] + (thetas[0] - p0[:2]) * math.exp(-w * T)
    com = np.array([p0[0], p0[1], p0[2] + Z0])
    vel = np.zeros(3)
    vel[:2] = w * (theta_prev - com[:2])  # CP = com + v / w
    state = np.concatenate([com, vel])
    t, stance, touchdowns, cps = 0.0, 0, [], []

    def progress(st):
        return progress_along(st[:2] + st[3:5] / w, feet[stance, :2], thetas[stance])

    while stance < N_STEPS:
        assert t < 2 * N_STEPS * T, f"no touchdown after stance {stance}"
        nxt = _rk4(state, feet[stance], dt)
        if progress(nxt) < 1.0:
            state, t = nxt, t + dt
            continue
        lo, hi = 0.0, dt  # the crossing inside this step, by bisection
        for _ in range(60):
            mid = 0.5 * (lo + hi)
            lo, hi = (mid, hi) if progress(_rk4(state, feet[stance], mid)) < 1.0 else (lo, mid)
        state, t = _rk4(state, feet[stance], hi), t + hi
        touchdowns.append(t)
        cps.append(state[:2] + state[3:5] / w)
        stance += 1
        state[2] = feet[stance, 2] + Z0  # the height changes in double support
    durations = np.diff([0.0, *touchdowns])
    np.testing.assert_allclose(durations, T, atol=1e-6)
    np.testing.assert_allclose(np.array(cps), thetas[:N_STEPS], atol=1e-6)
    # The closed form agrees tick by tick: time to threshold from the start state.
    assert time_to_threshold(theta_prev, p0[:2], thetas[0], w) == pytest.approx(T, rel=1e-9)


def test_on_a_uniform_staircase_the_thresholds_are_periodic():
    feet, thetas, _ = _staircase(RISE)
    offsets = thetas[:N_STEPS] - feet[:N_STEPS, :2]  # threshold from the stance foot
    sides = np.where(feet[:N_STEPS, 1] > 0, 1.0, -1.0)
    mirrored = offsets * np.column_stack([np.ones(N_STEPS), sides])
    np.testing.assert_allclose(mirrored - mirrored[0], 0.0, atol=1e-9)
    # In 3-D the threshold (the CP, at the CoM's height) sits z0 above each stance foot.
    heights = feet[:N_STEPS, 2] + Z0
    np.testing.assert_allclose(np.diff(heights), RISE)
