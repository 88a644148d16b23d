"""The standing pose of a multibody robot: its layout's joint angles, feet on the ground."""

from __future__ import annotations

import math

import mujoco
import numpy as np

from mpc.multibody.legs import LegLayout
from mpc.pattern.footstep import Footstep


def geom_bottom_z(m: mujoco.MjModel, d: mujoco.MjData, gid: int) -> float:
    """Lowest point of a sphere or box geom [m, world]."""
    size = m.geom_size[gid]
    if m.geom_type[gid] == mujoco.mjtGeom.mjGEOM_SPHERE:
        return float(d.geom_xpos[gid][2] - size[0])
    rot = d.geom_xmat[gid].reshape(3, 3)
    return float(d.geom_xpos[gid][2] - np.abs(rot[2]) @ size)


def lowest_foot_z(m: mujoco.MjModel, d: mujoco.MjData, layout: LegLayout) -> float:
    """Height of the lowest point of any foot [m, world]."""
    return min(geom_bottom_z(m, d, g) for g in layout.foot_geoms)


def standing_qpos(
    m: mujoco.MjModel,
    left: Footstep | None,
    right: Footstep | None,
    layout: LegLayout,
) -> np.ndarray:
    """The initial pose (the layout's joint angles), feet on the ground, the feet's
    centre at the footsteps' centre if they are given."""
    d = mujoco.MjData(m)
    qpos = m.qpos0.copy()
    for name, angle in layout.standing_joints_rad.items():
        qpos[m.joint(name).qposadr[0]] = angle
    d.qpos[:] = qpos
    mujoco.mj_forward(m, d)
    mid_feet_model = np.mean([d.site_xpos[m.site(f.site).id] for f in layout.all_feet], axis=0)
    if left is not None and right is not None:
        mid_feet = 0.5 * (np.array(left.pos_world) + np.array(right.pos_world))
        heading = 0.5 * (left.heading_rad + right.heading_rad)
        qpos[0:2] += mid_feet - mid_feet_model[:2]
        qpos[3:7] = (math.cos(0.5 * heading), 0.0, 0.0, math.sin(0.5 * heading))
    qpos[2] -= lowest_foot_z(m, d, layout)
    return qpos
