"""Capture regions (capture-point note section 6).

All polygons are in the world frame [m].
"""

from __future__ import annotations

import math

from mpc.geometry.polygon import ConvexPolygon

# Below this scale of the mapped foot (e^{w t} - 1) the region is a point.
DEGENERATE_SCALE = 1e-6


def one_step_capture_region(
    foot_world: ConvexPolygon,
    cp_world: tuple[float, float],
    w: float,
    remaining_s: float,
    reach_world: ConvexPolygon | None = None,
) -> ConvexPolygon | None:
    """Where a step after ``remaining_s`` can put the CoP onto the CP and stop.

    Holding the CoP at ``c`` in the stance foot for ``remaining_s`` takes the CP to
    ``c + (cp - c) e^{w t}``; over the foot polygon that is the foot mapped by an affine
    map (a point reflection scaled by ``e^{w t} - 1``), so the region is the convex
    polygon of the mapped corners, intersected with the reach range when given.
    ``None`` when the intersection is empty.
    """
    e = math.exp(w * max(remaining_s, 0.0))
    if e - 1.0 < DEGENERATE_SCALE:
        return None  # touchdown now: the region shrinks to the CP itself
    mapped = ConvexPolygon.hull_of(
        (c[0] + (cp_world[0] - c[0]) * e, c[1] + (cp_world[1] - c[1]) * e)
        for c in foot_world.vertices
    )
    return mapped if reach_world is None else mapped.intersection(reach_world)


def capturable_offsets(
    cop_reach_m: float,
    step_reach_m: float,
    w: float,
    min_step_s: float,
    n_steps: int,
    first_step_s: float | None = None,
) -> list[float]:
    """N-step capturable CP offsets ``d_0 .. d_N`` from the stance foot [m].

    ``d_0 = r``, ``d_N = (d_{N-1} - r + l) e^{-w dt} + r`` with CoP reach ``r``, step
    reach ``l``, step time ``dt`` (``first_step_s``, e.g. the remaining swing time, for the
    first step; the recursion runs from the last step back, so the first step is the
    outermost).
    """
    dts = [min_step_s] * n_steps
    if n_steps and first_step_s is not None:
        dts[0] = first_step_s
    out = [cop_reach_m]
    for k in range(1, n_steps + 1):
        # The k-step bound: the first of k steps uses dts[0], the rest min_step_s.
        d = cop_reach_m
        for dt in reversed(dts[:k]):
            d = (d - cop_reach_m + step_reach_m) * math.exp(-w * dt) + cop_reach_m
        out.append(d)
    return out


def capturable_limit(cop_reach_m: float, step_reach_m: float, w: float, min_step_s: float) -> float:
    """``d_inf = r + l / (e^{w dt} - 1)`` [m]."""
    return cop_reach_m + step_reach_m / (math.exp(w * min_step_s) - 1.0)
