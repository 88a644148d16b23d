"""Footstep patterns: footsteps, velocity commands and waypoint paths, the online planner."""

from mpc.lazy import lazy_exports

# Imported on first use: geometry and terrain need mpc.pattern.footstep, and the planner
# needs them, so an eager import of the planner here would close an import cycle.
_EXPORTS = {
    **{
        name: "mpc.pattern.commands"
        for name in (
            "BodyPose", "CommandSource", "VelocityCommand", "VelocitySchedule",
            "WaypointFollower", "command_source",
        )
    },
    **{
        name: "mpc.pattern.footstep"
        for name in ("FootSide", "Footstep", "other_side", "side_sign")
    },
    **{name: "mpc.pattern.planner" for name in ("FootstepPlanner", "PlannedStep")},
}  # fmt: skip
__getattr__, __dir__ = lazy_exports(__name__, globals(), _EXPORTS)
__all__ = sorted(_EXPORTS)
