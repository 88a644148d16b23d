"""The robot's planar regions: its foot sole and the reach range of its swing leg."""

from __future__ import annotations

import math

from mpc.config.schema import ReachConfig, RobotConfig
from mpc.geometry.frames import Vec2, from_frame
from mpc.geometry.polygon import ConvexPolygon, convex_hull
from mpc.pattern.footstep import FootSide, Footstep, side_sign

# A point moved less than this by clipping counts as already inside (round-off). [m]
CLIP_TOLERANCE_M = 1e-9


def foot_polygon_foot(robot: RobotConfig) -> ConvexPolygon:
    """The sole as a rectangle centred on the foot [m, foot frame]."""
    hl, hw = 0.5 * robot.foot_length_m, 0.5 * robot.foot_width_m
    return ConvexPolygon.rectangle(-hl, hl, -hw, hw)


def foot_polygon_world(robot: RobotConfig, pos_world: Vec2, heading_rad: float) -> ConvexPolygon:
    return foot_polygon_foot(robot).transformed(pos_world, heading_rad)


def contact_points_world(
    points_left_m: list[list[float]], side: FootSide, pos_world: Vec2, heading_rad: float
) -> list[Vec2]:
    """A planner foot's point feet in the world [m]: ``points_left_m`` are the left foot's
    offsets in its frame (``robot.contact_points_m``); the right foot's are mirrored."""
    s = side_sign(side)
    return [from_frame((x, s * y), pos_world, heading_rad) for x, y in points_left_m]


def support_polygon_world(robot: RobotConfig, foot: Footstep) -> ConvexPolygon:
    """Where the planner foot can bear its CoP [m, world]: its sole, or for a group of point
    feet (``robot.contact_points_m``, the left foot's; mirrored for the right) the hull of
    a foot-sized square at each."""
    if not robot.contact_points_m:
        return foot_polygon_world(robot, foot.pos_world, foot.heading_rad)
    square = foot_polygon_foot(robot)
    pts = []
    for centre in contact_points_world(
        robot.contact_points_m, foot.side, foot.pos_world, foot.heading_rad
    ):
        pts.extend(square.transformed(centre, foot.heading_rad).vertices)
    return ConvexPolygon(tuple(convex_hull(pts)))


def reach_polygon_stance(reach: ReachConfig, stance_side: FootSide) -> ConvexPolygon:
    """Reach range (patent 810) of the swing foot [m, stance frame].

    Forward/backward limits along the stance heading; a minimum and maximum lateral
    distance toward the swing side so the legs neither cross nor over-stretch.
    """
    y_lo, y_hi = _lateral_range(reach, stance_side)
    return ConvexPolygon.rectangle(-reach.backward_m, reach.forward_m, y_lo, y_hi)


def _lateral_range(reach: ReachConfig, stance_side: FootSide) -> tuple[float, float]:
    """The swing foot's lateral range in the stance frame, on the other side [m]."""
    s = -side_sign(stance_side)
    y_lo, y_hi = sorted((s * reach.lateral_min_m, s * reach.lateral_max_m))
    return y_lo, y_hi


def reach_polygon_world(reach: ReachConfig, stance: Footstep) -> ConvexPolygon:
    return reach_polygon_stance(reach, stance.side).transformed(
        stance.pos_world, stance.heading_rad
    )


class FrameBox:
    """A rectangle ``[x_lo, x_hi] x [y_lo, y_hi]`` in the frame at ``origin_world`` with yaw
    ``heading_rad`` [m]; the frame's rotation is computed once, for clipping many points
    (the same arithmetic as :func:`~mpc.geometry.frames.to_frame` and ``from_frame``)."""

    __slots__ = ("_box", "_c_in", "_c_out", "_ox", "_oy", "_s_in", "_s_out")

    def __init__(
        self,
        origin_world: Vec2,
        heading_rad: float,
        x_lo: float,
        x_hi: float,
        y_lo: float,
        y_hi: float,
    ) -> None:
        self._ox, self._oy = origin_world
        self._c_in, self._s_in = math.cos(-heading_rad), math.sin(-heading_rad)
        self._c_out, self._s_out = math.cos(heading_rad), math.sin(heading_rad)
        self._box = (x_lo, x_hi, y_lo, y_hi)

    def clip(self, p_world: Vec2) -> tuple[Vec2, bool]:
        """Nearest point of the rectangle to ``p_world`` [m, world]; and whether it moved."""
        dx, dy = p_world[0] - self._ox, p_world[1] - self._oy
        c, s = self._c_in, self._s_in
        x, y = c * dx - s * dy, s * dx + c * dy
        x_lo, x_hi, y_lo, y_hi = self._box
        cx, cy = min(x_hi, max(x_lo, x)), min(y_hi, max(y_lo, y))
        if cx == x and cy == y:
            return (float(p_world[0]), float(p_world[1])), False
        moved = abs(cx - x) > CLIP_TOLERANCE_M or abs(cy - y) > CLIP_TOLERANCE_M
        c, s = self._c_out, self._s_out
        return (self._ox + (c * cx - s * cy), self._oy + (s * cx + c * cy)), moved


def reach_box(reach: ReachConfig, stance: Footstep) -> FrameBox:
    """The reach range (patent 810) of the swing foot as a box in the stance frame."""
    y_lo, y_hi = _lateral_range(reach, stance.side)
    return FrameBox(
        stance.pos_world, stance.heading_rad, -reach.backward_m, reach.forward_m, y_lo, y_hi
    )


def clip_to_reach(reach: ReachConfig, stance: Footstep, foot_world: Vec2) -> tuple[Vec2, bool]:
    """The reachable foot position nearest ``foot_world``; and whether it was clipped."""
    return reach_box(reach, stance).clip(foot_world)


def sole_box(robot: RobotConfig, foot_pos_world: Vec2, heading_rad: float) -> FrameBox:
    """The sole as a box in the foot's frame (where a CoP can be) [m]."""
    hl, hw = 0.5 * robot.foot_length_m, 0.5 * robot.foot_width_m
    return FrameBox(foot_pos_world, heading_rad, -hl, hl, -hw, hw)


def clip_to_foot(
    robot: RobotConfig, foot_pos_world: Vec2, heading_rad: float, p_world: Vec2
) -> Vec2:
    """Nearest point of the sole to ``p_world`` (a CoP kept inside the foot) [m, world]."""
    return sole_box(robot, foot_pos_world, heading_rad).clip(p_world)[0]
