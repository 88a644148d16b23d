"""The leg's reach at contact: a footstep the new stance leg can hold the CoM over.

The reach box allows diagonal steps that the leg, of length ``l`` with the CoM at height
``z0``, cannot support at once: the CoM must be within ``sqrt(l^2 - z0^2)`` of the foot
(the LIPM simulator's fall rule). The footstep is pulled toward the CoM predicted at
contact until it is, less a margin.
"""

from __future__ import annotations

import math

import numpy as np

from mpc.config.schema import ReachConfig, RobotConfig
from mpc.geometry.frames import Vec2
from mpc.geometry.regions import clip_to_reach
from mpc.lipm.model import propagate_com
from mpc.pattern.footstep import Footstep

# A footstep is kept this much inside the leg's reach of the CoM at contact. [m]
LEG_REACH_MARGIN_M = 0.01


def max_lean_m(robot: RobotConfig) -> float:
    """How far from the stance foot the CoM may be, less the margin [m]."""
    return math.sqrt(robot.leg_length_m**2 - robot.com_height_m**2) - LEG_REACH_MARGIN_M


def within_leg_reach(
    target: Footstep,
    stance: Footstep,
    reach: ReachConfig,
    com_world: Vec2,
    com_vel_world: Vec2,
    cop_world: Vec2,
    w: float,
    delay_s: float,
    max_lean: float,
) -> Footstep:
    """``target``, or pulled toward the CoM predicted ``delay_s`` [s] ahead (CoP held at
    ``cop_world``) to within ``max_lean`` [m] of it, then into ``stance``'s reach box."""
    com, _ = propagate_com(
        np.array(com_world), np.array(com_vel_world), np.array(cop_world), w, delay_s
    )
    cx, cy = float(com[0]), float(com[1])
    dx, dy = target.pos_world[0] - cx, target.pos_world[1] - cy
    dist = math.hypot(dx, dy)
    if not math.isfinite(dist) or dist <= max_lean:
        return target
    k = max_lean / dist
    pos, _ = clip_to_reach(reach, stance, (cx + dx * k, cy + dy * k))
    return target.moved_to(pos)
