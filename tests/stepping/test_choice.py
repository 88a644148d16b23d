"""The step choosers' terrain queries (:class:`mpc.stepping.choice.Terrain`) against a
brute-force search: a dense grid over the reach range, every foothold."""

import math

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from mpc.config.schema import ReachConfig
from mpc.geometry.frames import from_frame
from mpc.geometry.polygon import ConvexPolygon
from mpc.geometry.regions import clip_to_reach, reach_polygon_stance
from mpc.pattern.footstep import Footstep
from mpc.stepping.choice import Terrain
from mpc.terrain.foothold import Foothold

HALF_L, HALF_W = 0.11, 0.05
REACH = ReachConfig()
GRID_STEP_M = 0.004
# Held and reachable: within this of the usable region and the reach range. [m]
FEASIBLE_TOL_M = 1e-7


def _grid_nearest(terrain: Terrain, foot, heading, stance) -> float | None:
    """The distance from ``foot`` to the nearest grid point of the reach range (stance
    frame, ``GRID_STEP_M`` apart) where a foothold holds a sole of ``heading``."""
    (x_lo, y_lo), (x_hi, y_hi) = reach_polygon_stance(REACH, stance.side).vertices[0::2]
    xs = np.arange(x_lo, x_hi + 1e-12, GRID_STEP_M)
    ys = np.arange(y_lo, y_hi + 1e-12, GRID_STEP_M)
    gx, gy = np.meshgrid(xs, ys)
    c, s = math.cos(stance.heading_rad), math.sin(stance.heading_rad)
    px = stance.pos_world[0] + c * gx - s * gy
    py = stance.pos_world[1] + s * gx + c * gy
    held = np.zeros(px.shape, dtype=bool)
    for f in terrain.footholds:
        inner = f.inner(heading, HALF_L, HALF_W)
        if inner is None:
            continue
        normals, offsets = inner.halfspaces()
        inside = np.ones(px.shape, dtype=bool)
        for (nx, ny), b in zip(normals, offsets, strict=True):
            inside &= nx * px + ny * py <= b
        held |= inside
    if not held.any():
        return None
    return float(np.min(np.hypot(px[held] - foot[0], py[held] - foot[1])))


@settings(max_examples=120, deadline=None)
@given(
    st.lists(
        st.tuples(st.floats(-0.8, 1.2), st.floats(-0.8, 0.8), st.floats(0.25, 0.4)),
        min_size=1,
        max_size=8,
    ),
    st.tuples(st.floats(-0.5, 1.0), st.floats(-0.6, 0.6)),
    st.sampled_from(["left", "right"]),
    st.floats(-0.6, 0.6),
)
def test_the_foothold_search_finds_the_nearest_held_reachable_point(blocks, foot, side, heading):
    footholds = tuple(
        Foothold(ConvexPolygon.rectangle(x, x + size, y, y + 0.8 * size), 0.0, f"b{i}", i)
        for i, (x, y, size) in enumerate(blocks)
    )
    terrain = Terrain(half_length_m=HALF_L, half_width_m=HALF_W, footholds=footholds)
    stance_side = "right" if side == "left" else "left"
    stance_pos = from_frame((0.0, 0.1 if side == "right" else -0.1), (0.0, 0.0), heading)
    stance = Footstep(stance_pos, heading, stance_side)
    found, ok = terrain.free(foot, heading, REACH, stance)
    grid = _grid_nearest(terrain, foot, heading, stance)
    if not ok:
        assert grid is None  # no grid point is held and reachable either
        return
    # Feasible: on a foothold and in reach.
    assert any(f.holds(found, heading, HALF_L, HALF_W, FEASIBLE_TOL_M) for f in footholds)
    clipped, _ = clip_to_reach(REACH, stance, found)
    assert math.hypot(clipped[0] - found[0], clipped[1] - found[1]) <= FEASIBLE_TOL_M
    # Optimal: no held, reachable grid point is nearer (a usable region thinner than the
    # grid's step may hold none, so the grid bounds the distance from above only).
    d = math.hypot(found[0] - foot[0], found[1] - foot[1])
    if grid is not None:
        assert d <= grid + 1e-9
