"""The plan drawn into a MuJoCo scene: CP, threshold, footsteps, step constraint region.

Markers are extra geoms appended to an ``mjvScene`` after ``update_scene``; they are
drawn, not simulated.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import mujoco
import numpy as np

from mpc.control.controller import Phase, WalkingController
from mpc.geometry.frames import Vec2
from mpc.geometry.regions import reach_polygon_world
from mpc.stepping.region import RegionSnapshot

# Heights above the floor so markers are not hidden in it. [m]
MARKER_Z_M = 0.004
POINT_RADIUS_M = 0.025
LINE_WIDTH_M = 0.006
FOOT_THICKNESS_M = 0.002

RGBA_CP = (0.1, 0.75, 0.2, 1.0)
RGBA_THRESHOLD = (0.6, 0.3, 0.8, 1.0)
RGBA_TARGET = (0.95, 0.55, 0.1, 0.6)
RGBA_PLAN = (0.2, 0.4, 0.9, 0.35)
RGBA_REACH = (0.5, 0.5, 0.5, 1.0)
RGBA_REGION = (0.9, 0.2, 0.2, 1.0)


def _add(scene: mujoco.MjvScene) -> mujoco.MjvGeom | None:
    if scene.ngeom >= scene.maxgeom:
        return None
    g = scene.geoms[scene.ngeom]
    scene.ngeom += 1
    return g


def add_point(
    scene: mujoco.MjvScene,
    xy: Vec2,
    rgba,
    radius_m: float = POINT_RADIUS_M,
    ground_z_m: float = 0.0,
) -> None:
    """A sphere resting on the ground at ``ground_z_m`` [m, world] (a block's top)."""
    if not all(math.isfinite(c) for c in xy):
        return
    g = _add(scene)
    if g is None:
        return
    mujoco.mjv_initGeom(
        g,
        mujoco.mjtGeom.mjGEOM_SPHERE,
        np.array([radius_m, 0.0, 0.0]),
        np.array([xy[0], xy[1], ground_z_m + MARKER_Z_M + radius_m]),
        np.eye(3).ravel(),
        np.array(rgba, dtype=np.float32),
    )


def add_polyline(
    scene: mujoco.MjvScene,
    points: Sequence[Vec2],
    rgba,
    closed: bool = True,
    ground_z_m: float = 0.0,
) -> None:
    """Lines just above the ground at ``ground_z_m`` [m, world]."""
    z = ground_z_m + MARKER_Z_M
    pts = [p for p in points if all(math.isfinite(c) for c in p)]
    pairs = list(zip(pts, pts[1:] + pts[:1] if closed else pts[1:], strict=False))
    for a, b in pairs:
        g = _add(scene)
        if g is None:
            return
        mujoco.mjv_initGeom(
            g,
            mujoco.mjtGeom.mjGEOM_CAPSULE,
            np.zeros(3),
            np.zeros(3),
            np.eye(3).ravel(),
            np.array(rgba, dtype=np.float32),
        )
        mujoco.mjv_connector(
            g,
            mujoco.mjtGeom.mjGEOM_CAPSULE,
            LINE_WIDTH_M,
            np.array([a[0], a[1], z]),
            np.array([b[0], b[1], z]),
        )


def add_footprint(
    scene: mujoco.MjvScene,
    xy: Vec2,
    heading_rad: float,
    half: tuple[float, float],
    rgba,
    ground_z_m: float = 0.0,
) -> None:
    """A sole's outline on the ground at ``ground_z_m`` [m, world] (its foothold's top)."""
    if not all(math.isfinite(c) for c in xy):
        return
    g = _add(scene)
    if g is None:
        return
    c, s = math.cos(heading_rad), math.sin(heading_rad)
    rot = np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])
    mujoco.mjv_initGeom(
        g,
        mujoco.mjtGeom.mjGEOM_BOX,
        np.array([half[0], half[1], FOOT_THICKNESS_M]),
        np.array([xy[0], xy[1], ground_z_m + MARKER_Z_M]),
        rot.ravel(),
        np.array(rgba, dtype=np.float32),
    )


def draw_plan(
    scene: mujoco.MjvScene, controller: WalkingController, snaps: list[RegionSnapshot]
) -> None:
    """CP, threshold, swing target, planned footsteps, reach range and the step constraint
    region of the current step (when the step was adjusted: its snapshot in ``snaps``)."""
    st = controller.status
    robot = controller._robot
    half = (0.5 * robot.foot_length_m, 0.5 * robot.foot_width_m)
    ground = controller.stance.height_m  # CP, threshold and regions: on the stance's block
    add_point(scene, st.cp_est_world, RGBA_CP, ground_z_m=ground)
    if st.phase is not Phase.WALKING:
        return
    add_point(scene, st.threshold_world, RGBA_THRESHOLD, 0.7 * POINT_RADIUS_M, ground)
    for ps in controller.plan[:3]:
        f = ps.footstep
        add_footprint(scene, f.pos_world, f.heading_rad, half, RGBA_PLAN, f.height_m)
    heading = controller.plan[0].footstep.heading_rad if controller.plan else 0.0
    add_footprint(
        scene, st.swing_target_world, heading, half, RGBA_TARGET, st.swing_target_height_m
    )
    add_polyline(
        scene,
        [tuple(v) for v in reach_polygon_world(robot.reach, controller.stance).vertices],
        RGBA_REACH,
        ground_z_m=ground,
    )
    if snaps and snaps[-1].step_index == st.step_index and snaps[-1].region_polygon:
        region = [tuple(p) for p in snaps[-1].region_polygon]
        add_polyline(scene, region, RGBA_REGION, ground_z_m=ground)
