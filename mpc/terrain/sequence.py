"""Footholds in walking order, for the footstep pattern and the step choosers.

With footholds and no ground the pattern puts each footstep on the foothold the previous
footstep stands on if that foothold holds the footstep the command asks for (a pad or a
landing that both feet walk on), else on the next foothold in walking order (the last
foothold, an end pad, takes every footstep after), at the point of the foothold nearest
the footstep the command asks for, kept :data:`PATTERN_MARGIN_M` inside its edges where
the foothold allows. The pattern is re-anchored on the foothold the robot actually stands on, so a
push answered on another stone carries on from there.

With ground the footholds are blocks standing on the floor and have no order to keep: a
footstep goes on the block that holds the commanded one (with the margin), on the floor
when its sole is clear of every block, and where the sole would lie over a block's edge,
onto the block or off it onto the floor, whichever is nearer.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

from mpc.geometry.frames import Vec2
from mpc.geometry.keepout import KeepOut, push_out
from mpc.geometry.polygon import ConvexPolygon
from mpc.pattern.footstep import Footstep
from mpc.terrain.foothold import Foothold, block_keepouts, foothold_under

# The pattern's footsteps stay this far inside a foothold's usable region (where it is
# that large), so a small error does not put the sole over an edge. [m]
PATTERN_MARGIN_M = 0.02
# The floor's height around blocks on the ground [m, world].
GROUND_HEIGHT_M = 0.0


@dataclass(frozen=True)
class FootholdSequence:
    """The terrain's footholds (walking order) and the sole's half-sizes [m]."""

    footholds: tuple[Foothold, ...]
    half_length_m: float
    half_width_m: float
    ground: bool = False  # a floor at GROUND_HEIGHT_M around the footholds (blocks on it)
    _cache: dict = field(default_factory=dict, compare=False, repr=False)

    def under(self, foot: Footstep) -> Foothold | None:
        """The foothold ``foot`` stands on, else the nearest one (with ground: None, the
        floor)."""
        hl, hw, heading = self.half_length_m, self.half_width_m, foot.heading_rad
        if self.ground:
            return foothold_under(self.footholds, foot.pos_world, heading, hl, hw)
        return min(
            self.footholds,
            key=lambda f: (f.distance_m(foot.pos_world, heading, hl, hw), f.index),
        )

    def after(self, foothold: Foothold) -> Foothold:
        """The next foothold in walking order (the last one stays)."""
        return self.footholds[min(foothold.index + 1, len(self.footholds) - 1)]

    def next_for(self, previous: Foothold | None, nominal: Footstep) -> Foothold | None:
        """The foothold of the footstep after one on ``previous``: ``previous`` itself
        if it holds the commanded footstep ``nominal`` (with the pattern's margin), else
        the next in walking order. With ground: the block for ``nominal``, None for the
        floor (module docstring)."""
        if self.ground:
            return self._block_for(nominal)
        assert previous is not None, "without ground every footstep is on a foothold"
        m = PATTERN_MARGIN_M
        if previous.holds(
            nominal.pos_world, nominal.heading_rad, self.half_length_m + m, self.half_width_m + m
        ):
            return previous
        return self.after(previous)

    def region(self, foothold: Foothold, heading_rad: float) -> ConvexPolygon | None:
        """Where a sole centre may go on ``foothold``: the usable region, shrunk by
        ``PATTERN_MARGIN_M`` when that leaves some (None: the sole does not fit)."""
        hl, hw = self.half_length_m, self.half_width_m
        return foothold.inner(
            heading_rad, hl + PATTERN_MARGIN_M, hw + PATTERN_MARGIN_M
        ) or foothold.inner(heading_rad, hl, hw)

    def place(self, foot: Footstep, foothold: Foothold | None) -> Footstep:
        """``foot`` moved to the nearest point of ``foothold`` that holds it (None: onto
        the floor, clear of every block by the pattern's margin)."""
        if foothold is None:
            return foot.moved_to(
                self._off_blocks(foot.pos_world, foot.heading_rad), GROUND_HEIGHT_M
            )
        region = self.region(foothold, foot.heading_rad)
        if region is None:
            return foot
        return foot.moved_to(region.closest_point(foot.pos_world), foothold.height_m)

    def _block_for(self, nominal: Footstep) -> Foothold | None:
        """With ground: the block a footstep commanded at ``nominal`` goes on (None: the
        floor)."""
        m = PATTERN_MARGIN_M
        pos, heading = nominal.pos_world, nominal.heading_rad
        hl, hw = self.half_length_m + m, self.half_width_m + m
        held = foothold_under(self.footholds, pos, heading, hl, hw)
        if held is not None:
            return held
        edges = [
            f for f, k in zip(self.footholds, self._keepouts(), strict=True)
            if k.blocks(pos, heading, hl, hw)
        ]  # fmt: skip
        if not edges:
            return None
        floor = self._off_blocks(pos, heading)
        best, best_d = None, math.hypot(floor[0] - pos[0], floor[1] - pos[1])
        for f in edges:
            region = self.region(f, heading)
            if region is None:
                continue
            q = region.closest_point(pos)
            d = math.hypot(q[0] - pos[0], q[1] - pos[1])
            if d < best_d:
                best, best_d = f, d
        return best

    def _keepouts(self) -> tuple[KeepOut, ...]:
        """The blocks as patches the floor's footsteps keep off (built once)."""
        cached = self._cache.get("keepouts")
        if cached is None:
            cached = self._cache["keepouts"] = block_keepouts(self.footholds)
        return cached

    def _off_blocks(self, pos_world: Vec2, heading_rad: float) -> Vec2:
        """The sole centre moved off every block by the pattern's margin [m, world]."""
        m = PATTERN_MARGIN_M
        out, _ = push_out(
            list(self._keepouts()), pos_world, heading_rad, self.half_length_m + m,
            self.half_width_m + m,
        )  # fmt: skip
        return out
