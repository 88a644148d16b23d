"""The crossing rule ([0096]): keep the planned footstep when the CP ray still meets the
target trajectory close to the threshold, and touch down at the crossing, if the swing
foot can get there by then."""

from __future__ import annotations

import math

from mpc.control.timing import TimingRule
from mpc.geometry.frames import Vec2
from mpc.geometry.swing_reach import SwingReach
from mpc.lipm.threshold import crossing_rule, time_to_threshold
from mpc.pattern.footstep import Footstep


def crossing_of_target(
    cp: Vec2,
    cop: Vec2,
    next_cop: Vec2,
    theta0: Vec2,
    theta1: Vec2,
    w: float,
    tolerance_m: float,
) -> tuple[Vec2, float] | None:
    """The crossing of the CP ray from ``cop`` through ``cp`` with the target trajectory
    (from ``next_cop`` through ``theta1``), if within ``tolerance_m`` of the threshold
    ``theta0`` [m, world]: the crossing (the threshold to fire on) and the time until the
    CP gets there [s]; ``None`` otherwise."""
    th = theta0
    hit = crossing_rule(cp, cop, next_cop, theta1, w)
    if hit is not None:
        tau, pt = hit
        return (pt, tau) if math.hypot(pt[0] - th[0], pt[1] - th[1]) <= tolerance_m else None
    # Degenerate target trajectory (a stop: the next target is the next CoP): keep the
    # footstep when the ray passes within tolerance of the threshold, ahead of the CoP.
    rx, ry = cp[0] - cop[0], cp[1] - cop[1]
    norm = math.hypot(rx, ry)
    if norm == 0.0:
        return None
    tx, ty = th[0] - cop[0], th[1] - cop[1]
    along = (tx * rx + ty * ry) / norm
    across = abs(tx * ry - ty * rx) / norm
    if along > 0.0 and across <= tolerance_m:
        return th, time_to_threshold(cp, cop, th, w)
    return None


def swing_arrives(
    swing: SwingReach | None,
    timing: TimingRule,
    planned: Footstep,
    elapsed_s: float,
    remaining_s: float,
    tolerance_m: float,
) -> bool:
    """Whether the swing foot can reach ``planned`` (within ``tolerance_m``) by contact
    after ``remaining_s`` [s] (always, where the backend does not measure the swing foot).
    A push along the walking direction keeps the CP on its target trajectory but brings
    the crossing forward; a touchdown there before the foot can arrive lands it short, the
    CP ahead again, and so on, step after quicker step (measured on Spot pushed forward
    late in the swing)."""
    if swing is None:
        return True
    r = timing.clip_remaining(elapsed_s, remaining_s)
    q = swing.clip(planned.pos_world, r)
    p = planned.pos_world
    return math.hypot(q[0] - p[0], q[1] - p[1]) <= tolerance_m
