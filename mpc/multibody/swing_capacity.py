"""How hard a swing leg can accelerate its foot: the bound ``swing_max_accel_mps2`` may
not exceed.

With the base held still and the leg off the ground (no contact), the foot's
acceleration from rest is ``a = J M_ll^-1 (tau - g)``: ``J`` the foot's translation
Jacobian on the leg's joints, ``M_ll`` the leg's block of the mass matrix, ``g`` the
gravity torques, ``tau`` within the joint torque limits ``|tau_j| <= L_j``. Its horizontal
part ranges over a 2-D zonotope, centre ``c = -A_xy g`` and generators ``A_xy[:, j] L_j``
(``A = J M_ll^-1``); the vertical part is left free. The capacity is the distance from
zero acceleration to the zonotope's boundary, the least over horizontal directions of
the largest acceleration the leg can give that way: over the edge normals ``n`` (normal
to a generator) the least support ``h(n) = n . c + sum_j |n . g_j|``.

An upper bound on what the whole-body controller can ask (it shares the torques with
the posture, the base moves, and tracking needs a margin), so a robot's
``swing_max_accel_mps2`` must stay at or below it; how far below is measured per robot.
"""

from __future__ import annotations

import math

import mujoco
import numpy as np

from mpc.multibody.legs import LegLayout
from mpc.multibody.stance import standing_qpos
from mpc.robots.mjcf import joint_actuators

# Joints a leg's dofs come from (the free joint is the base's). [-]
LEG_JOINT_TYPES = (int(mujoco.mjtJoint.mjJNT_HINGE), int(mujoco.mjtJoint.mjJNT_SLIDE))
# Generators this short (relative to the longest) span no edge of the zonotope. [-]
PARALLEL_RTOL = 1e-12


def leg_joints(m: mujoco.MjModel, body_id: int) -> list[int]:
    """The hinge and slide joints from ``body_id`` up to the root (the leg that carries
    that body), in model order."""
    joints: list[int] = []
    b = body_id
    while b > 0:
        for k in range(m.body_jntnum[b]):
            joint = int(m.body_jntadr[b] + k)
            if int(m.jnt_type[joint]) in LEG_JOINT_TYPES:
                joints.append(joint)
        b = int(m.body_parentid[b])
    return sorted(joints)


def leg_dofs_and_limits(m: mujoco.MjModel, body_id: int) -> tuple[list[int], np.ndarray]:
    """The dofs of the leg that carries ``body_id`` and their torque limits [N m], from
    the torque motors the robot loader made (symmetric ``ctrlrange``, gear 1)."""
    joints = leg_joints(m, body_id)
    actuators = joint_actuators(m, [m.joint(j).name for j in joints])
    return [int(m.jnt_dofadr[j]) for j in joints], m.actuator_ctrlrange[actuators, 1]


def full_mass_matrix(m: mujoco.MjModel, d: mujoco.MjData) -> np.ndarray:
    """The dense joint-space mass matrix (nv, nv) at the pose in ``d``."""
    mass = np.zeros((m.nv, m.nv))
    if hasattr(d, "qM"):  # mujoco 3.x: mj_fullM(m, dst, qM)
        mujoco.mj_fullM(m, mass, d.qM)
    else:  # mujoco 4: mj_fullM(m, d, dst)
        mujoco.mj_fullM(m, d, mass)
    return mass


def horizontal_accel_map(
    m: mujoco.MjModel, d: mujoco.MjData, site_id: int, dofs: list[int]
) -> tuple[np.ndarray, np.ndarray]:
    """``(A_xy, c)``: the foot site's horizontal acceleration [m/s^2, world] is
    ``A_xy @ tau + c`` for leg torques ``tau`` [N m], the base held, from rest, at the
    pose in ``d`` (``mj_forward`` done)."""
    mass = full_mass_matrix(m, d)
    jac = np.zeros((3, m.nv))
    mujoco.mj_jacSite(m, d, jac, None, site_id)
    a_map = jac[:2, dofs] @ np.linalg.inv(mass[np.ix_(dofs, dofs)])
    return a_map, -a_map @ d.qfrc_bias[dofs]


def zonotope_inradius(centre: np.ndarray, generators: np.ndarray) -> float:
    """Distance from the origin to the boundary of the 2-D zonotope ``centre + sum_j
    s_j generators[:, j]``, ``|s_j| <= 1`` (negative if the origin is outside)."""
    scale = float(np.max(np.linalg.norm(generators, axis=0), initial=0.0))
    best = math.inf
    for g in generators.T:
        if np.linalg.norm(g) <= PARALLEL_RTOL * scale:
            continue
        n = np.array([-g[1], g[0]]) / np.linalg.norm(g)
        spread = float(np.sum(np.abs(n @ generators)))
        best = min(best, spread + float(n @ centre), spread - float(n @ centre))
    return best if math.isfinite(best) else 0.0


def swing_accel_capacity_mps2(m: mujoco.MjModel, layout: LegLayout) -> float:
    """The least, over the robot's feet and horizontal directions, of the acceleration
    [m/s^2] each foot's leg can give it at the standing pose (module docstring)."""
    d = mujoco.MjData(m)
    d.qpos[:] = standing_qpos(m, None, None, layout)
    mujoco.mj_forward(m, d)
    worst = math.inf
    for foot in layout.all_feet:
        site = m.site(foot.site).id
        dofs, limits = leg_dofs_and_limits(m, int(m.site_bodyid[site]))
        a_map, centre = horizontal_accel_map(m, d, site, dofs)
        generators = a_map * limits
        worst = min(worst, zonotope_inradius(centre, generators))
    return max(worst, 0.0)
