"""A foothold: a convex block top the feet may stand on, and where a sole's centre may go
on it.

A sole of half-sizes ``(hl, hw)`` and heading ``theta`` centred at ``f`` lies inside a
convex polygon ``P = {p : n_i . p <= b_i}`` exactly when ``f`` lies in the Minkowski
difference ``P - S``: every edge moved inward by the sole's support along its normal,
``n_i . f <= b_i - (hl |n_i . u| + hw |n_i . v|)`` (``u, v`` the sole's axes). That region
has one half-plane per edge of ``P`` (a point foot: ``P`` itself); the footstep MPC holds a
footstep in it with those rows (docs/math.md, "Footholds").
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

from mpc.geometry.frames import Vec2
from mpc.geometry.keepout import KeepOut
from mpc.geometry.polygon import ConvexPolygon, rectangle_support_m

# A sole centre this close to the inner region counts as on the foothold (OSQP's
# approximate solutions, rounding). [m]
HOLD_TOLERANCE_M = 1e-6
# A swinging sole passes over a foothold when its swept area overlaps it by more than this
# (a toe that stops short of a riser's edge does not). [m]
PASS_OVER_M = 0.002


@dataclass(frozen=True)
class Foothold:
    """A block top at ``height_m`` (world frame [m]); ``index``: its place in the walking
    order (the order of the scenario's list, or the generator's)."""

    polygon: ConvexPolygon
    height_m: float = 0.0
    name: str = ""
    index: int = 0
    _inner: dict = field(default_factory=dict, compare=False, repr=False)
    _rows: dict = field(default_factory=dict, compare=False, repr=False)
    _disc: tuple[float, float, float] = field(init=False, compare=False, repr=False)

    def __post_init__(self) -> None:
        # A disc around the polygon: a cheap first test of how far it is.
        cx, cy = self.polygon.centroid()
        radius = max(math.hypot(v[0] - cx, v[1] - cy) for v in self.polygon.vertices)
        object.__setattr__(self, "_disc", (cx, cy, radius))

    def distance_lower_bound_m(self, pos_world: Vec2) -> float:
        """A lower bound on the distance from ``pos_world`` to the foothold (its bounding
        disc's) [m]."""
        cx, cy, radius = self._disc
        return max(0.0, math.hypot(pos_world[0] - cx, pos_world[1] - cy) - radius)

    def inner(self, heading_rad: float, half_length_m: float, half_width_m: float):
        """Where a sole of this heading may be centred, all of it on the foothold; None
        if the sole does not fit (cached per heading and size)."""
        key = (heading_rad, half_length_m, half_width_m)
        if key not in self._inner:
            self._inner[key] = self.polygon.shrunk(
                sole_margins(self.polygon, heading_rad, half_length_m, half_width_m)
            )
        return self._inner[key]

    def holds(
        self,
        pos_world: Vec2,
        heading_rad: float,
        half_length_m: float,
        half_width_m: float,
        tol_m: float = HOLD_TOLERANCE_M,
    ) -> bool:
        """Whether a sole centred at ``pos_world`` lies on the foothold."""
        inner = self.inner(heading_rad, half_length_m, half_width_m)
        return inner is not None and inner.signed_distance(pos_world) <= tol_m

    def halfplanes(
        self, heading_rad: float, half_length_m: float, half_width_m: float, margin_m: float
    ) -> list[tuple[Vec2, float]]:
        """``a . f <= b`` rows of the inner region, each tightened by ``margin_m``."""
        normals, offsets = self.polygon.halfspaces()
        margins = sole_margins(self.polygon, heading_rad, half_length_m, half_width_m)
        return [(n, b - m - margin_m) for n, b, m in zip(normals, offsets, margins, strict=True)]

    def distance_m(
        self, pos_world: Vec2, heading_rad: float, half_length_m: float, half_width_m: float
    ) -> float:
        """How far a sole centre at ``pos_world`` is from the inner region (0 inside) [m]."""
        inner = self.inner(heading_rad, half_length_m, half_width_m)
        if inner is None:
            return math.inf
        q = inner.closest_point(pos_world)
        return math.hypot(q[0] - pos_world[0], q[1] - pos_world[1])


def sole_margins(
    polygon: ConvexPolygon, heading_rad: float, half_length_m: float, half_width_m: float
) -> list[float]:
    """Per edge of ``polygon``: the sole's support along its outward normal [m]."""
    normals, _ = polygon.halfspaces()
    return [rectangle_support_m(n, heading_rad, half_length_m, half_width_m) for n in normals]


def block_keepouts(footholds: tuple[Foothold, ...] | list[Foothold]) -> tuple[KeepOut, ...]:
    """The footholds as keep-out patches: blocks on the floor that a footstep on the floor
    keeps its whole sole off."""
    return tuple(KeepOut(f.polygon, f.name) for f in footholds)


def foothold_under(
    footholds: tuple[Foothold, ...] | list[Foothold],
    pos_world: Vec2,
    heading_rad: float,
    half_length_m: float,
    half_width_m: float,
) -> Foothold | None:
    """The foothold a sole centred at ``pos_world`` stands on, or None."""
    for f in footholds:
        if f.holds(pos_world, heading_rad, half_length_m, half_width_m):
            return f
    return None


def highest_top_along(
    footholds: tuple[Foothold, ...] | list[Foothold],
    start_world: Vec2,
    start_heading_rad: float,
    end_world: Vec2,
    end_heading_rad: float,
    half_length_m: float,
    half_width_m: float,
) -> float | None:
    """The highest foothold top under a sole moving straight from ``start_world`` to
    ``end_world`` (centres [m, world]) while turning between the two headings [rad]: the
    footholds its swept area (the hull of the sole at both ends) overlaps by more than
    ``PASS_OVER_M``; None if it passes over none."""
    hl, hw = half_length_m - PASS_OVER_M, half_width_m - PASS_OVER_M
    sole = ConvexPolygon.rectangle(-hl, hl, -hw, hw)
    path = ConvexPolygon.hull_of(
        v
        for pos, heading in ((start_world, start_heading_rad), (end_world, end_heading_rad))
        for v in sole.transformed(pos, heading).vertices
    )
    (ax, ay), (bx, by) = start_world, end_world
    mid = (0.5 * (ax + bx), 0.5 * (ay + by))
    reach = 0.5 * math.hypot(bx - ax, by - ay) + math.hypot(half_length_m, half_width_m)
    top = None
    for f in footholds:
        if f.distance_lower_bound_m(mid) > reach:
            continue
        if path.overlaps(f.polygon) and (top is None or f.height_m > top):
            top = f.height_m
    return top
