"""Keep-out patches and the free regions around them, for a foot of a given heading.

A foot centre ``f`` keeps the whole sole off a convex patch ``O`` exactly when ``f`` lies
outside the Minkowski sum of ``O`` and the (rotated) sole. That sum is convex; its edge
normals are those of ``O`` and of the sole, and each of its outer half-planes
``n . f >= b`` is a convex free region.
"""

from __future__ import annotations

from dataclasses import dataclass

from mpc.config.schema import ObstacleConfig, RobotConfig
from mpc.geometry.frames import Vec2, rotate
from mpc.geometry.polygon import ConvexPolygon, rectangle_support_m
from mpc.geometry.regions import foot_polygon_world

# Two unit normals closer than this are one facet of the grown patch.
SAME_NORMAL_TOL = 1e-9
# A pushed-out foot clears the patch by this much. [m]
PUSH_OUT_MARGIN_M = 1e-6


@dataclass(frozen=True)
class HalfPlane:
    """``normal . f >= offset`` (``normal`` a unit vector) [m]."""

    normal: Vec2
    offset: float

    def margin(self, p: Vec2) -> float:
        """Signed distance inside the half-plane (>= 0: satisfied) [m]."""
        return self.normal[0] * p[0] + self.normal[1] * p[1] - self.offset

    def as_leq(self) -> tuple[Vec2, float]:
        """The same as ``a . f <= b`` (the QP's form)."""
        return (-self.normal[0], -self.normal[1]), -self.offset


class KeepOut:
    """A convex keep-out patch."""

    def __init__(self, polygon: ConvexPolygon, name: str = "") -> None:
        self.polygon = polygon
        self.name = name
        self._planes: dict[tuple[float, float, float], list[HalfPlane]] = {}

    @staticmethod
    def of(config: ObstacleConfig) -> KeepOut:
        return KeepOut(
            ConvexPolygon.from_points((v[0], v[1]) for v in config.vertices), config.name
        )

    def free_halfplanes(
        self, heading_rad: float, half_length_m: float, half_width_m: float
    ) -> list[HalfPlane]:
        """Outer half-planes of the patch grown by a sole of this heading (cached)."""
        key = (heading_rad, half_length_m, half_width_m)
        cached = self._planes.get(key)
        if cached is None:
            cached = self._planes[key] = self._grown(heading_rad, half_length_m, half_width_m)
        return cached

    def _grown(
        self, heading_rad: float, half_length_m: float, half_width_m: float
    ) -> list[HalfPlane]:
        normals, _ = self.polygon.halfspaces()  # outward unit normals of the patch
        for local in ((1.0, 0.0), (-1.0, 0.0), (0.0, 1.0), (0.0, -1.0)):
            n = rotate(local, heading_rad)
            if all(abs(n[0] - m[0]) + abs(n[1] - m[1]) > SAME_NORMAL_TOL for m in normals):
                normals.append(n)
        out = []
        for n in normals:
            support_sole = rectangle_support_m(n, heading_rad, half_length_m, half_width_m)
            support_patch = max(n[0] * v[0] + n[1] * v[1] for v in self.polygon.vertices)
            out.append(HalfPlane(n, support_patch + support_sole))
        return out

    def blocks(
        self, pos_world: Vec2, heading_rad: float, half_length_m: float, half_width_m: float
    ) -> bool:
        """Whether a foot centred at ``pos_world`` would touch the patch."""
        return all(
            h.margin(pos_world) < 0.0
            for h in self.free_halfplanes(heading_rad, half_length_m, half_width_m)
        )

    def overlaps_foot(self, robot: RobotConfig, pos_world: Vec2, heading_rad: float) -> bool:
        """Exact test on the sole polygon (the simulator's rule)."""
        return foot_polygon_world(robot, pos_world, heading_rad).overlaps(self.polygon)


def keepouts_of(configs: list[ObstacleConfig]) -> list[KeepOut]:
    return [KeepOut.of(c) for c in configs]


def push_out(
    keepouts: list[KeepOut],
    pos_world: Vec2,
    heading_rad: float,
    half_length_m: float,
    half_width_m: float,
) -> tuple[Vec2, bool]:
    """Move a blocked foot onto the nearest free half-plane of each patch it touches;
    whether it was moved."""
    moved = False
    for k in keepouts:
        planes = k.free_halfplanes(heading_rad, half_length_m, half_width_m)
        if all(h.margin(pos_world) < 0.0 for h in planes):
            best = max(planes, key=lambda h: h.margin(pos_world))
            depth = -best.margin(pos_world) + PUSH_OUT_MARGIN_M
            pos_world = (
                pos_world[0] + depth * best.normal[0],
                pos_world[1] + depth * best.normal[1],
            )
            moved = True
    return pos_world, moved
