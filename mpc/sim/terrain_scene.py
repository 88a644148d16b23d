"""Footholds built into a MuJoCo scene (``mujoco.MjSpec``), as blocks the feet stand on.

Each foothold becomes one solid block from its top (``height_m``) down to the floor: a box
when its polygon is a rectangle (MuJoCo's box-box collision gives a sole the full set of
corner contacts), else a convex prism mesh. Blocks collide with the robot exactly as the
floor does (contype 1, conaffinity 0; the robot's geoms have conaffinity 1 and contype 0),
so the feet-only contact rule and the fall check treat them as ground.

With no ground between the footholds (``terrain.ground: false``) the floor stays, as the
bottom of a pit ``PIT_DEPTH_M`` below the lowest top: whatever touches it has fallen.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import mujoco
import numpy as np

from mpc.robots.mjcf import FLOOR_GEOM
from mpc.terrain.foothold import Foothold

# With no ground, the floor lies this far below the lowest foothold top. [m]
PIT_DEPTH_M = 0.5
# Name prefix of the foothold geoms mpc adds (their index in the walking order follows).
FOOTHOLD_GEOM_PREFIX = "mpc_foothold_"
# Two edges this close to perpendicular make a rectangle's corner (|cos|). [-]
RIGHT_ANGLE_TOL = 1e-9
# Drawn colours of the blocks, alternating in walking order so that neighbouring treads
# and stones stand apart without shadows (sandstone, light and dark).
FOOTHOLD_RGBA = ((0.70, 0.62, 0.50, 1.0), (0.52, 0.45, 0.36, 1.0))
TERRAIN_BODY = "mpc_terrain"  # the static body that carries the blocks


def foothold_geom_name(index: int) -> str:
    return f"{FOOTHOLD_GEOM_PREFIX}{index}"


def rectangle_of(
    vertices: Sequence[tuple[float, float]],
) -> tuple[tuple[float, float], float, tuple[float, float]] | None:
    """``(centre, yaw, half sizes)`` [m, rad, m] of a four-cornered polygon whose corners
    are right angles, else None."""
    if len(vertices) != 4:
        return None
    v = np.asarray(vertices, dtype=float)
    edges = np.roll(v, -1, axis=0) - v
    lengths = np.linalg.norm(edges, axis=1)
    if np.any(lengths <= 0.0):
        return None
    unit = edges / lengths[:, None]
    for i in range(4):
        if abs(float(unit[i] @ unit[(i + 1) % 4])) > RIGHT_ANGLE_TOL:
            return None
    centre = v.mean(axis=0)
    yaw = math.atan2(unit[0, 1], unit[0, 0])
    return (float(centre[0]), float(centre[1])), yaw, (0.5 * lengths[0], 0.5 * lengths[1])


def floor_height_m(footholds: Sequence[Foothold], ground: bool) -> float:
    """Height of the floor plane [m, world]: 0 with ground, else the pit's bottom."""
    if ground or not footholds:
        return 0.0
    return min(f.height_m for f in footholds) - PIT_DEPTH_M


def add_terrain(spec: mujoco.MjSpec, footholds: Sequence[Foothold], ground: bool) -> None:
    """Add a block per foothold to ``spec`` (before it is compiled) and, with no ground,
    lower the floor to the pit's bottom. The blocks take the floor's friction and
    contact settings."""
    if not footholds:
        return
    floor = spec.geom(FLOOR_GEOM)
    floor_z = floor_height_m(footholds, ground)
    floor.pos[2] = floor_z
    # A static body of its own, added last: its geoms come after the robot's in the compiled
    # model, so the robot's geom ids (the feet's, read from the model without terrain)
    # stay what they were.
    world = spec.worldbody.add_body(name=TERRAIN_BODY)
    for f in footholds:
        depth = f.height_m - floor_z
        verts = f.polygon.vertices
        rect = rectangle_of(verts)
        common = dict(
            name=foothold_geom_name(f.index),
            contype=floor.contype,
            conaffinity=floor.conaffinity,
            friction=list(floor.friction),
            rgba=list(FOOTHOLD_RGBA[f.index % len(FOOTHOLD_RGBA)]),
        )
        if rect is not None:
            (cx, cy), yaw, (hx, hy) = rect
            world.add_geom(
                type=mujoco.mjtGeom.mjGEOM_BOX,
                pos=[cx, cy, f.height_m - 0.5 * depth],
                quat=[math.cos(0.5 * yaw), 0.0, 0.0, math.sin(0.5 * yaw)],
                size=[hx, hy, 0.5 * depth],
                **common,
            )
        else:
            mesh = f"{foothold_geom_name(f.index)}_mesh"
            spec.add_mesh(
                name=mesh,
                uservert=[c for x, y in verts for z in (f.height_m, floor_z) for c in (x, y, z)],
            )
            world.add_geom(type=mujoco.mjtGeom.mjGEOM_MESH, meshname=mesh, **common)
