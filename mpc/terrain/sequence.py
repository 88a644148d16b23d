"""Footholds in walking order, for the footstep pattern and the step choosers.

With footholds and no ground the pattern puts each footstep on the foothold the previous
footstep stands on if that foothold holds the footstep the command asks for (a pad or a
landing that both feet walk on), else on the next foothold in walking order (the last
foothold, an end pad, takes every footstep after), at the point of the foothold nearest
the footstep the command asks for, kept :data:`PATTERN_MARGIN_M` inside its edges where
the foothold allows. The pattern is re-anchored on the foothold the robot actually stands on, so a
push answered on another stone carries on from there.
"""

from __future__ import annotations

from dataclasses import dataclass

from mpc.geometry.polygon import ConvexPolygon
from mpc.pattern.footstep import Footstep
from mpc.terrain.foothold import Foothold

# The pattern's footsteps stay this far inside a foothold's usable region (where it is
# that large), so a small error does not put the sole over an edge. [m]
PATTERN_MARGIN_M = 0.02


@dataclass(frozen=True)
class FootholdSequence:
    """The terrain's footholds (walking order) and the sole's half-sizes [m]."""

    footholds: tuple[Foothold, ...]
    half_length_m: float
    half_width_m: float

    def under(self, foot: Footstep) -> Foothold:
        """The foothold ``foot`` stands on, else the nearest one."""
        hl, hw, heading = self.half_length_m, self.half_width_m, foot.heading_rad
        return min(
            self.footholds,
            key=lambda f: (f.distance_m(foot.pos_world, heading, hl, hw), f.index),
        )

    def after(self, foothold: Foothold) -> Foothold:
        """The next foothold in walking order (the last one stays)."""
        return self.footholds[min(foothold.index + 1, len(self.footholds) - 1)]

    def next_for(self, previous: Foothold, nominal: Footstep) -> Foothold:
        """The foothold of the footstep after one on ``previous``: ``previous`` itself
        if it holds the commanded footstep ``nominal`` (with the pattern's margin), else
        the next in walking order."""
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

    def place(self, foot: Footstep, foothold: Foothold) -> Footstep:
        """``foot`` moved to the nearest point of ``foothold`` that holds it."""
        region = self.region(foothold, foot.heading_rad)
        if region is None:
            return foot
        return foot.moved_to(region.closest_point(foot.pos_world), foothold.height_m)
