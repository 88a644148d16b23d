"""The swing leg's acceleration capacity: the zonotope geometry against dense sampling of
its support function, and the leg's acceleration map against MuJoCo's forward dynamics
with the base fixed."""

from __future__ import annotations

import math

import mujoco
import numpy as np
import pytest
from hypothesis import example, given, settings
from hypothesis import strategies as st

from mpc.geometry.swing_reach import DEFAULT_SWING_MAX_ACCEL_MPS2
from mpc.multibody.stance import standing_qpos
from mpc.multibody.swing_capacity import (
    horizontal_accel_map,
    leg_dofs_and_limits,
    swing_accel_capacity_mps2,
    zonotope_inradius,
)
from mpc.robots.robot import load_robot

# Directions sampled for the brute-force inradius: the support function has a kink at
# each edge normal, so its sampled minimum is high by up to (zonotope size) x (angle step).
SAMPLED_DIRECTIONS = 20000


def sampled_inradius(centre: np.ndarray, generators: np.ndarray) -> float:
    """min over sampled unit directions u of the support ``u . c + sum |u . g_j|``."""
    angles = np.linspace(0.0, 2.0 * math.pi, SAMPLED_DIRECTIONS, endpoint=False)
    u = np.stack([np.cos(angles), np.sin(angles)], axis=1)
    return float(np.min(u @ centre + np.sum(np.abs(u @ generators), axis=1)))


@settings(max_examples=200, deadline=None)
@given(
    centre=st.lists(st.floats(-5.0, 5.0), min_size=2, max_size=2),
    gens=st.lists(st.lists(st.floats(-10.0, 10.0), min_size=2, max_size=2), min_size=1, max_size=7),
)
@example(centre=[2.0, 2.0], gens=[[0.0, 1.0], [1.0, 0.0]])  # the origin off a corner
def test_zonotope_inradius_is_the_least_support(centre: list[float], gens: list[list[float]]):
    c = np.array(centre)
    g = np.array(gens).T
    exact = zonotope_inradius(c, g)
    sampled = sampled_inradius(c, g)
    assert math.isfinite(exact)
    # Inside, the sampled minimum can only be above the true one, by at most the
    # sampling error.
    scale = float(np.linalg.norm(c) + np.sum(np.linalg.norm(g, axis=0)))
    tol = 1e-9 + scale * 2.0 * math.pi / SAMPLED_DIRECTIONS
    if np.linalg.matrix_rank(g, tol=1e-9) < 2:  # a segment or a point: no interior
        assert exact <= max(sampled, 0.0) + tol
    elif sampled > tol:  # the origin inside: the least support is at an edge normal
        assert sampled - tol <= exact <= sampled + 1e-9
    else:  # outside (or on the boundary): only the sign is promised
        assert exact <= tol


def test_a_square_zonotope():
    # The square [-1, 3] x [-2, 2]: the origin is 1 from its left edge.
    assert zonotope_inradius(np.array([1.0, 0.0]), np.diag([2.0, 2.0])) == pytest.approx(1.0)
    # Shifted so the origin lies outside: negative.
    assert zonotope_inradius(np.array([4.0, 0.0]), np.diag([2.0, 2.0])) == pytest.approx(-2.0)


def fixed_base_model(name: str) -> tuple[mujoco.MjModel, np.ndarray]:
    """The robot with its free joint removed (the base welded where it stands), without
    contacts, joint limits or dry friction, and the standing pose of that model."""
    robot = load_robot(name)
    full = robot.mujoco_model()
    qpos = standing_qpos(full, None, None, robot.layout)
    free = [j for j in range(full.njnt) if full.jnt_type[j] == mujoco.mjtJoint.mjJNT_FREE]
    assert len(free) == 1 and full.jnt_qposadr[free[0]] == 0
    spec = robot._spec.copy()
    spec.delete(spec.joint(full.joint(free[0]).name))
    base = spec.body(full.body(full.jnt_bodyid[free[0]]).name)
    base.pos = qpos[0:3]
    base.quat = qpos[3:7]
    m = spec.compile()
    m.opt.disableflags |= (
        mujoco.mjtDisableBit.mjDSBL_CONTACT
        | mujoco.mjtDisableBit.mjDSBL_LIMIT
        | mujoco.mjtDisableBit.mjDSBL_FRICTIONLOSS
    )
    return m, qpos[7:]


@pytest.mark.parametrize("name", ["biped", "spot", "g1"])
def test_the_leg_map_matches_forward_dynamics_with_the_base_fixed(name: str):
    robot = load_robot(name)
    m = robot.mujoco_model()
    d = mujoco.MjData(m)
    d.qpos[:] = standing_qpos(m, None, None, robot.layout)
    mujoco.mj_forward(m, d)
    fixed, qpos_fixed = fixed_base_model(name)
    df = mujoco.MjData(fixed)
    rng = np.random.default_rng(0)
    for foot in robot.layout.all_feet:
        site = m.site(foot.site).id
        dofs, limits = leg_dofs_and_limits(m, int(m.site_bodyid[site]))
        assert len(dofs) >= 2 and np.all(limits > 0.0)
        a_map, centre = horizontal_accel_map(m, d, site, dofs)
        for _ in range(5):
            tau = rng.uniform(-1.0, 1.0, len(dofs)) * limits
            df.qpos[:] = qpos_fixed
            df.qvel[:] = 0.0
            df.ctrl[:] = 0.0
            for a in range(fixed.nu):  # the same joint in the fixed model: one dof less base
                joint_dof = int(fixed.jnt_dofadr[fixed.actuator_trnid[a, 0]]) + 6
                if joint_dof in dofs:
                    df.ctrl[a] = tau[dofs.index(joint_dof)]
            mujoco.mj_forward(fixed, df)
            jac = np.zeros((3, fixed.nv))
            mujoco.mj_jacSite(fixed, df, jac, None, fixed.site(foot.site).id)
            accel_xy = (jac @ df.qacc)[:2]
            np.testing.assert_allclose(a_map @ tau + centre, accel_xy, rtol=1e-6, atol=1e-6)


@pytest.mark.parametrize("name", ["biped", "quadruped", "spot", "g1"])
def test_every_robot_can_give_the_default_swing_acceleration(name: str):
    robot = load_robot(name)
    capacity = swing_accel_capacity_mps2(robot.mujoco_model(), robot.layout)
    assert math.isfinite(capacity) and capacity > DEFAULT_SWING_MAX_ACCEL_MPS2
