"""The leg's reach at contact (:mod:`mpc.geometry.leg_reach`) for a robot: the lean
allowed, less a margin, and the commanded footstep pulled within it."""

from __future__ import annotations

import math

from mpc.config.schema import ReachConfig, RobotConfig
from mpc.geometry.leg_reach import LegReach
from mpc.geometry.regions import clip_to_reach
from mpc.pattern.footstep import Footstep

# A footstep is kept this much inside the leg's reach of the CoM at contact. [m]
LEG_REACH_MARGIN_M = 0.01
# The stance CoP is moved only when the CoM would come this close to the stance leg's
# reach by the earliest touchdown: a fall then is certain unless the CoP moves, so the
# margin covers only the CoM's prediction error over a tick. [m]
STANCE_LEAN_MARGIN_M = 0.002


def max_lean_m(robot: RobotConfig, margin_m: float = LEG_REACH_MARGIN_M) -> float:
    """How far from the stance foot the CoM may be, less ``margin_m`` [m]."""
    return math.sqrt(robot.leg_length_m**2 - robot.com_height_m**2) - margin_m


def within_leg_reach(
    target: Footstep, stance: Footstep, reach: ReachConfig, leg: LegReach, delay_s: float
) -> Footstep:
    """``target``, or pulled toward the CoM predicted ``delay_s`` [s] ahead to within the
    leg's reach of it (:meth:`LegReach.clip`), then into ``stance``'s reach box."""
    pos = leg.clip(target.pos_world, delay_s)
    if pos == target.pos_world:
        return target
    pos, _ = clip_to_reach(reach, stance, pos)
    return target.moved_to(pos)
