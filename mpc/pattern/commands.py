"""Velocity commands over time: a schedule of changes, or a path of waypoints."""

from __future__ import annotations

import bisect
import math
from dataclasses import dataclass, replace
from typing import Protocol

from mpc.config.schema import MAX_TURN_PER_STEP_RAD, GaitConfig
from mpc.geometry.frames import Vec2, wrap_angle

# Pure-pursuit look-ahead along the path, in strides.
LOOKAHEAD_STRIDES = 2.0
# Time over which a heading error is turned out when following a path. [s]
HEADING_TIME_CONSTANT_S = 1.0


@dataclass(frozen=True, slots=True)
class VelocityCommand:
    """Body velocity command in the body frame."""

    speed_mps: float  # forward [m/s]
    lateral_speed_mps: float  # leftward [m/s]
    yaw_rate_radps: float  # + left [rad/s]
    swing_period_s: float  # nominal swing period [s]
    # Come to rest at the next footstep. A zero velocity without it steps in place.
    stop: bool = False


@dataclass(frozen=True, slots=True)
class BodyPose:
    """Midpoint between the feet and the walking heading. [m, rad, world]"""

    pos_world: Vec2
    heading_rad: float


class CommandSource(Protocol):
    """What the robot is asked to do at a time and pose."""

    def command(self, t_s: float, body: BodyPose) -> VelocityCommand: ...


@dataclass(frozen=True, slots=True)
class TurnSegment:
    """A time span over which the nominal gait walks and turns at one yaw rate."""

    t0_s: float  # [s]
    t1_s: float  # [s], may be inf
    yaw_rate_radps: float  # + left [rad/s]


def turn_segments(gait: GaitConfig) -> list[TurnSegment]:
    """Where the nominal gait turns: from the end of each weight shift (``start_s`` or a
    restart after a stop, plus ``initiation_s``) to the next stop command or ``stop_s``,
    split at each yaw-rate change. Standing and the weight shift do not turn."""
    timeline = gait.command_timeline()
    stop_s = math.inf if gait.stop_s is None else gait.stop_s
    out: list[TurnSegment] = []
    walk_from: float | None = None  # when the current walking run's first swing starts
    for i, point in enumerate(timeline):
        t0 = max(point.t_s, gait.start_s)
        t1 = min(timeline[i + 1].t_s if i + 1 < len(timeline) else math.inf, stop_s)
        if point.stop or t0 >= t1:
            if point.stop or point.t_s >= stop_s:
                walk_from = None
            continue
        if walk_from is None:
            walk_from = t0 + gait.initiation_s
        lo = max(t0, walk_from)
        if lo < t1 and point.yaw_rate_radps != 0.0:
            out.append(TurnSegment(lo, t1, point.yaw_rate_radps))
    return out


class VelocitySchedule:
    """The gait's base velocity, its timed changes (stop commands among them), and an
    optional stop time. A zero velocity that is not a stop steps in place.

    Turning follows the commanded heading, the integral of the yaw rate over the time
    the nominal gait walks: each step turns the body to the heading due when it lands
    (its swing's start plus the nominal period), at most ``MAX_TURN_PER_STEP_RAD``. The
    angle turned therefore does not depend on the cadence the CP-timed touchdowns give,
    which ``yaw rate x period`` per step would count in whole steps.
    """

    def __init__(self, gait: GaitConfig, start_heading_rad: float = 0.0) -> None:
        timeline = gait.command_timeline()
        self._times = [p.t_s for p in timeline]
        self._commands = [
            VelocityCommand(
                p.speed_mps, p.lateral_speed_mps, p.yaw_rate_radps, p.swing_period_s, p.stop
            )
            for p in timeline
        ]
        self._stop_s = gait.stop_s
        self._start_heading_rad = start_heading_rad
        self._turns = turn_segments(gait)

    def heading_rad(self, t_s: float) -> float:
        """The commanded heading at ``t_s``: the start heading plus the turns so far.
        [rad, world, not wrapped]"""
        turned = sum(
            seg.yaw_rate_radps * (min(t_s, seg.t1_s) - seg.t0_s)
            for seg in self._turns
            if t_s > seg.t0_s
        )
        return self._start_heading_rad + turned

    def command(self, t_s: float, body: BodyPose) -> VelocityCommand:
        cmd = self._commands[bisect.bisect_right(self._times, t_s) - 1]
        if self._stop_s is not None and t_s >= self._stop_s:
            return VelocityCommand(0.0, 0.0, 0.0, cmd.swing_period_s, stop=True)
        if cmd.stop:
            return cmd
        period = cmd.swing_period_s
        turn = wrap_angle(self.heading_rad(t_s + period) - body.heading_rad)
        turn = max(-MAX_TURN_PER_STEP_RAD, min(MAX_TURN_PER_STEP_RAD, turn))
        return replace(cmd, yaw_rate_radps=turn / period)


class WaypointFollower:
    """Pure pursuit along the polyline from the start position through the waypoints.

    Stateless in the robot's pose, so previewing future steps cannot disturb it: the
    target is a look-ahead point past the pose's projection on the path; the robot
    stops once within ``waypoint_tolerance_m`` of the last waypoint.
    """

    def __init__(self, gait: GaitConfig, start_world: Vec2) -> None:
        self._path = [(float(start_world[0]), float(start_world[1]))] + [
            (float(p[0]), float(p[1])) for p in gait.waypoints
        ]
        self._gait = gait
        self._lookahead_m = max(LOOKAHEAD_STRIDES * abs(gait.speed_mps) * gait.swing_period_s, 0.1)

    def _project(self, p: Vec2) -> tuple[int, float]:
        """Segment index and its parameter of the path point nearest ``p``."""
        best = (0, 0.0, math.inf)
        for i in range(len(self._path) - 1):
            a, b = self._path[i], self._path[i + 1]
            ex, ey = b[0] - a[0], b[1] - a[1]
            den = ex * ex + ey * ey
            s = 0.0 if den == 0.0 else ((p[0] - a[0]) * ex + (p[1] - a[1]) * ey) / den
            s = min(1.0, max(0.0, s))
            d = math.hypot(a[0] + s * ex - p[0], a[1] + s * ey - p[1])
            if d < best[2]:
                best = (i, s, d)
        return best[0], best[1]

    def _lookahead_point(self, p: Vec2) -> Vec2:
        i, s = self._project(p)
        remaining = self._lookahead_m
        a, b = self._path[i], self._path[i + 1]
        point = (a[0] + s * (b[0] - a[0]), a[1] + s * (b[1] - a[1]))
        while True:
            seg_len = math.hypot(b[0] - point[0], b[1] - point[1])
            if seg_len >= remaining or i + 2 >= len(self._path):
                if seg_len <= 0.0:
                    return b
                f = min(1.0, remaining / seg_len)
                return (point[0] + f * (b[0] - point[0]), point[1] + f * (b[1] - point[1]))
            remaining -= seg_len
            i += 1
            point, b = self._path[i], self._path[i + 1]

    def command(self, t_s: float, body: BodyPose) -> VelocityCommand:
        gait = self._gait
        goal = self._path[-1]
        if (
            len(self._path) < 2
            or math.hypot(goal[0] - body.pos_world[0], goal[1] - body.pos_world[1])
            <= gait.waypoint_tolerance_m
        ):
            return VelocityCommand(0.0, 0.0, 0.0, gait.swing_period_s, stop=True)
        target = self._lookahead_point(body.pos_world)
        bearing = math.atan2(target[1] - body.pos_world[1], target[0] - body.pos_world[0])
        err = wrap_angle(bearing - body.heading_rad)
        yaw_rate = max(
            -gait.max_yaw_rate_radps,
            min(gait.max_yaw_rate_radps, err / HEADING_TIME_CONSTANT_S),
        )
        speed = gait.speed_mps * max(0.0, math.cos(err))
        return VelocityCommand(speed, 0.0, yaw_rate, gait.swing_period_s)


def command_source(gait: GaitConfig, start: BodyPose) -> CommandSource:
    """Waypoint following when the gait has waypoints, else the velocity schedule."""
    if gait.waypoints:
        return WaypointFollower(gait, start.pos_world)
    return VelocitySchedule(gait, start.heading_rad)
