"""Footstep patterns: footsteps, velocity commands and waypoint paths, the online planner."""

from mpc.pattern.commands import (
    BodyPose,
    CommandSource,
    VelocityCommand,
    VelocitySchedule,
    WaypointFollower,
    command_source,
)
from mpc.pattern.footstep import FootSide, Footstep, other_side, side_sign
from mpc.pattern.planner import FootstepPlanner, PlannedStep

__all__ = [
    "BodyPose",
    "CommandSource",
    "FootSide",
    "Footstep",
    "FootstepPlanner",
    "PlannedStep",
    "VelocityCommand",
    "VelocitySchedule",
    "WaypointFollower",
    "command_source",
    "other_side",
    "side_sign",
]
