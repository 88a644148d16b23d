"""Keep the CoM within the stance leg's reach until touchdown by moving the CoP.

The stance leg (length ``l``, CoM at height ``z0``) holds the CoM only within
``sqrt(l^2 - z0^2)`` of its foot (the LIPM simulator's fall rule). After a hard push
the CoM can run out of that disc before the swing foot may land (the minimum swing
time), whatever the footstep. With the CoP ``p`` held for ``r`` seconds the CoM is
``c(r) = a + (1 - cosh(w r)) p`` with ``a = c0 cosh(w r) + v0 sinh(w r) / w``: affine in
``p``, so the CoP in the sole that keeps ``c(r)`` nearest the foot is a projection, and
the smallest move from the chosen CoP that keeps the CoM inside is a root of a
quadratic.

The guard acts at the last moment: only when, after one more control period on the
chosen CoP, even the best CoP could no longer keep the CoM inside. Until then the step
chooser's CoP stands (its own CoP plan may well keep the CoM inside; a CoP held from now
is a pessimistic forecast of it), and the chooser replans from what the guard did.
"""

from __future__ import annotations

import math
from collections.abc import Callable

from mpc.geometry.frames import Vec2
from mpc.lipm.model import propagate_com

SoleClip = Callable[[Vec2], Vec2]


def _lean_terms(com: Vec2, com_vel: Vec2, foot: Vec2, w: float, t_s: float):
    """``(a - foot, beta)``: the CoM after ``t_s`` less the foot is ``a - foot + beta p``."""
    ch, sh = math.cosh(w * t_s), math.sinh(w * t_s)
    ax = com[0] * ch + com_vel[0] * sh / w - foot[0]
    ay = com[1] * ch + com_vel[1] * sh / w - foot[1]
    return ax, ay, 1.0 - ch


def best_lean_m(
    com: Vec2, com_vel: Vec2, foot: Vec2, w: float, t_s: float, clip_to_sole: SoleClip
) -> tuple[float, Vec2]:
    """The least CoM distance from ``foot`` after ``t_s`` [s] any CoP held in the sole
    achieves [m], and that CoP [m, world]."""
    ax, ay, beta = _lean_terms(com, com_vel, foot, w, t_s)
    if beta == 0.0:
        return math.hypot(ax, ay), foot
    best = clip_to_sole((-ax / beta, -ay / beta))
    return math.hypot(ax + beta * best[0], ay + beta * best[1]), best


def lean_keeping_cop(
    com: Vec2,
    com_vel: Vec2,
    cop: Vec2,
    foot: Vec2,
    w: float,
    until_s: float,
    max_lean_m: float,
    clip_to_sole: SoleClip,
    period_s: float,
) -> Vec2:
    """``cop``, or, if one more control period ``period_s`` [s] on it would leave no CoP
    that keeps the CoM within ``max_lean_m`` [m] of ``foot`` at ``until_s`` [s] from now,
    moved toward the best CoP just far enough to keep it inside (all the way if none
    does) [m, world]. ``clip_to_sole`` maps a point to the nearest point of the sole."""
    if until_s <= 0.0:
        return cop
    ax, ay, beta = _lean_terms(com, com_vel, foot, w, until_s)
    dx, dy = ax + beta * cop[0], ay + beta * cop[1]  # lean with ``cop`` held
    # Also the common case, and cheap: if holding ``cop`` keeps the CoM inside, so does
    # the best CoP after a period on it. (NaN compares false: returned as it came.)
    if not dx * dx + dy * dy > max_lean_m * max_lean_m or beta == 0.0:
        return cop
    if until_s > period_s:
        (cx, vx), (cy, vy) = (
            propagate_com(com[i], com_vel[i], cop[i], w, period_s) for i in range(2)
        )
        com_1, vel_1 = (cx, cy), (vx, vy)
        if best_lean_m(com_1, vel_1, foot, w, until_s - period_s, clip_to_sole)[0] <= max_lean_m:
            return cop
    best = clip_to_sole((-ax / beta, -ay / beta))
    ex, ey = beta * (best[0] - cop[0]), beta * (best[1] - cop[1])
    # |d + s e| = max_lean on the way from ``cop`` (s = 0) to ``best`` (s = 1): the
    # smaller root, else the whole way.
    qa = ex * ex + ey * ey
    qb = 2.0 * (dx * ex + dy * ey)
    qc = dx * dx + dy * dy - max_lean_m * max_lean_m
    disc = qb * qb - 4.0 * qa * qc
    if qa == 0.0 or disc < 0.0:
        return best
    s = (-qb - math.sqrt(disc)) / (2.0 * qa)
    if not 0.0 <= s <= 1.0:
        return best
    return (cop[0] + s * (best[0] - cop[0]), cop[1] + s * (best[1] - cop[1]))
