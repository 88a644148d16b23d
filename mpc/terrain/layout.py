"""The footholds a scenario's terrain section describes, in walking order.

Explicit footholds keep the order of the scenario's list; generated stairs come as the
approach, the treads and the landing. Generated stepping stones
(:class:`~mpc.config.terrain.SteppingStonesConfig`) come as: the start pad under the
standing robot, then the stones alternating between the two files (the first swing foot's
file first), then the end pad.
"""

from __future__ import annotations

import random
from typing import TYPE_CHECKING

from mpc.geometry.polygon import ConvexPolygon
from mpc.pattern.footstep import FootSide, other_side, side_sign
from mpc.terrain.foothold import Foothold

if TYPE_CHECKING:  # only types: the config's checks lay the footholds out with this module
    from mpc.config.terrain import StairsConfig, SteppingStonesConfig, TerrainConfig


def footholds_of(terrain: TerrainConfig, first_swing: FootSide) -> tuple[Foothold, ...]:
    """Every foothold of the terrain, ``index`` its place in the walking order (with
    ground, the blocks above it)."""
    shapes: list[tuple[ConvexPolygon, float, str]] = [
        (ConvexPolygon.from_points((v[0], v[1]) for v in f.vertices), f.height_m, f.name)
        for f in terrain.footholds
    ]
    if terrain.stepping_stones is not None:
        shapes += stepping_stones(terrain.stepping_stones, first_swing)
    if terrain.stairs is not None:
        shapes += stairs(terrain.stairs)
    if terrain.ground:
        # Blocks on the floor: the generated pads and approach (height 0) are the floor.
        shapes = [shape for shape in shapes if shape[1] > 0.0]
    return tuple(
        Foothold(polygon, height, name or f"foothold {i}", i)
        for i, (polygon, height, name) in enumerate(shapes)
    )


def stepping_stones(
    cfg: SteppingStonesConfig, first_swing: FootSide
) -> list[tuple[ConvexPolygon, float, str]]:
    """Start pad, stones in walking order, end pad (world frame; the pads at height 0)."""
    rng = random.Random(cfg.seed)
    # A stream of its own for the heights: the same seed keeps its layout with them.
    heights = random.Random(f"{cfg.seed}:heights")
    half_w = 0.5 * cfg.width_m
    pad_half_w = cfg.file_offset_m + half_w
    out = [
        (
            ConvexPolygon.rectangle(
                cfg.start_pad_end_m - cfg.pad_length_m, cfg.start_pad_end_m, -pad_half_w, pad_half_w
            ),
            0.0,
            "start pad",
        )
    ]
    # Each file's stones: the gap before a stone is to the previous stone of its file (the
    # pad for the first); the second file starts half a mean pitch later, so the footsteps
    # alternate between the files.
    mean_pitch = 0.5 * (sum(cfg.length_m) + sum(cfg.gap_m))
    file_start = {
        first_swing: cfg.start_pad_end_m,
        other_side(first_swing): cfg.start_pad_end_m + 0.5 * mean_pitch,
    }
    side: FootSide = first_swing
    for k in range(cfg.count):
        length = rng.uniform(*cfg.length_m)
        gap = rng.uniform(*cfg.gap_m)
        if k < 2:  # the first stone of each file: the least gap (the first steps start
            gap = cfg.gap_m[0]  # from standing)
        jitter = rng.uniform(-cfg.lateral_jitter_m, cfg.lateral_jitter_m)
        x0 = file_start[side] + gap
        y = side_sign(side) * cfg.file_offset_m + jitter
        top = heights.uniform(*cfg.height_m)
        out.append(
            (ConvexPolygon.rectangle(x0, x0 + length, y - half_w, y + half_w), top, f"stone {k}")
        )
        file_start[side] = x0 + length
        side = other_side(side)
    end = max(file_start.values()) + cfg.gap_m[0]
    out.append(
        (
            ConvexPolygon.rectangle(end, end + cfg.pad_length_m, -pad_half_w, pad_half_w),
            0.0,
            "end pad",
        )
    )
    return out


def stairs(cfg: StairsConfig) -> list[tuple[ConvexPolygon, float, str]]:
    """Approach (height 0), the treads, the landing (world frame), in walking order."""
    half_w = 0.5 * cfg.width_m
    x = cfg.start_x_m
    out = [(ConvexPolygon.rectangle(x - cfg.approach_m, x, -half_w, half_w), 0.0, "approach")]
    for k in range(1, cfg.count):
        out.append(
            (
                ConvexPolygon.rectangle(x, x + cfg.run_m, -half_w, half_w),
                k * cfg.rise_m,
                f"tread {k}",
            )
        )
        x += cfg.run_m
    out.append(
        (
            ConvexPolygon.rectangle(x, x + cfg.landing_m, -half_w, half_w),
            cfg.count * cfg.rise_m,
            "landing",
        )
    )
    return out
