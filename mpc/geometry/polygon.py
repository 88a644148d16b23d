"""Convex polygons in the ground plane: support polygons, reach regions, keep-out patches."""

from __future__ import annotations

import math
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field

from mpc.errors import MpcError
from mpc.geometry.frames import Vec2, from_frame

# Points closer than this to an edge count as on it. [m]
EDGE_TOLERANCE_M = 1e-12


def _cross(o: Vec2, a: Vec2, b: Vec2) -> float:
    return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])


def convex_hull(points: Iterable[Vec2]) -> list[Vec2]:
    """Counter-clockwise convex hull (Andrew's monotone chain); collinear points dropped."""
    pts = sorted({(float(p[0]), float(p[1])) for p in points})
    if len(pts) <= 2:
        return pts
    lower: list[Vec2] = []
    for p in pts:
        while len(lower) >= 2 and _cross(lower[-2], lower[-1], p) <= 0.0:
            lower.pop()
        lower.append(p)
    upper: list[Vec2] = []
    for p in reversed(pts):
        while len(upper) >= 2 and _cross(upper[-2], upper[-1], p) <= 0.0:
            upper.pop()
        upper.append(p)
    return lower[:-1] + upper[:-1]


def _line_cut(p: Vec2, q: Vec2, a: Vec2, b: Vec2) -> Vec2:
    """Where segment ``p q`` crosses the line through ``a`` and ``b``."""
    dp, dq = _cross(a, b, p), _cross(a, b, q)
    s = dp / (dp - dq)
    return (p[0] + s * (q[0] - p[0]), p[1] + s * (q[1] - p[1]))


def _closest_on_segment(p: Vec2, a: Vec2, b: Vec2) -> Vec2:
    ex, ey = b[0] - a[0], b[1] - a[1]
    den = ex * ex + ey * ey
    s = 0.0 if den == 0.0 else ((p[0] - a[0]) * ex + (p[1] - a[1]) * ey) / den
    s = min(1.0, max(0.0, s))
    return (a[0] + s * ex, a[1] + s * ey)


def _clip_by_line(pts: list[Vec2], a: Vec2, b: Vec2) -> list[Vec2]:
    """The part of the polygon ``pts`` left of the directed line ``a -> b``
    (one Sutherland-Hodgman pass)."""
    out: list[Vec2] = []
    for i, cur in enumerate(pts):
        prev = pts[i - 1]
        cur_in = _cross(a, b, cur) >= -EDGE_TOLERANCE_M
        prev_in = _cross(a, b, prev) >= -EDGE_TOLERANCE_M
        if cur_in != prev_in:
            out.append(_line_cut(prev, cur, a, b))
        if cur_in:
            out.append(cur)
    return out


def rectangle_support_m(
    normal: Vec2, heading_rad: float, half_length_m: float, half_width_m: float
) -> float:
    """How far a rectangle of half-sizes ``(half_length_m, half_width_m)`` rotated by
    ``heading_rad`` about its centre reaches along the unit ``normal`` [m]."""
    c, s = math.cos(heading_rad), math.sin(heading_rad)
    return (
        abs(normal[0] * c + normal[1] * s) * half_length_m
        + abs(-normal[0] * s + normal[1] * c) * half_width_m
    )


@dataclass(frozen=True, slots=True)
class ConvexPolygon:
    """A convex polygon given by its vertices in counter-clockwise order. [m]

    It may be degenerate, one vertex (a point foot) or two (the segment between two point
    feet): it then has no area and no edges of its own, and distances are to the set.
    """

    vertices: tuple[Vec2, ...]
    # Per edge: its unit outward normal and offset ``(nx, ny, n . a)``, computed once (the
    # terrain searches ask a polygon for distances thousands of times a second).
    _rows: tuple[tuple[float, float, float], ...] | None = field(
        default=None, init=False, repr=False, compare=False
    )

    @staticmethod
    def from_points(points: Iterable[Vec2]) -> ConvexPolygon:
        """The convex hull of ``points`` (at least three non-collinear points)."""
        hull = convex_hull(points)
        if len(hull) < 3:
            raise MpcError(f"a polygon needs 3 non-collinear points, got hull {hull}")
        return ConvexPolygon(tuple(hull))

    @staticmethod
    def hull_of(points: Iterable[Vec2]) -> ConvexPolygon:
        """The convex hull of ``points``, degenerate (a point, a segment) if they are."""
        hull = convex_hull(points)
        if not hull:
            raise MpcError("the hull of no points")
        return ConvexPolygon(tuple(hull))

    @staticmethod
    def rectangle(x_min: float, x_max: float, y_min: float, y_max: float) -> ConvexPolygon:
        """Axis-aligned rectangle ``[x_min, x_max] x [y_min, y_max]``; a point or a segment
        when a side is 0."""
        if not (x_max >= x_min and y_max >= y_min):
            raise MpcError(f"empty rectangle x[{x_min}, {x_max}] y[{y_min}, {y_max}]")
        corners = ((x_min, y_min), (x_max, y_min), (x_max, y_max), (x_min, y_max))
        if x_max > x_min and y_max > y_min:
            return ConvexPolygon(corners)
        return ConvexPolygon.hull_of(corners)

    @property
    def is_degenerate(self) -> bool:
        """A point or a segment: no area."""
        return len(self.vertices) < 3

    def transformed(self, origin_world: Vec2, heading_rad: float) -> ConvexPolygon:
        """This polygon, given in a frame at ``origin_world`` with yaw ``heading_rad``, in world."""
        return ConvexPolygon(tuple(from_frame(v, origin_world, heading_rad) for v in self.vertices))

    def edges(self) -> Iterable[tuple[Vec2, Vec2]]:
        n = len(self.vertices)
        for i in range(n):
            yield self.vertices[i], self.vertices[(i + 1) % n]

    def signed_distance(self, p: Vec2) -> float:
        """Largest signed distance of ``p`` beyond an edge line: <= 0 inside, > 0 outside
        (a degenerate polygon: the distance to it, >= 0). [m]"""
        if self.is_degenerate:
            q = self._closest_of_degenerate(p)
            return math.hypot(q[0] - p[0], q[1] - p[1])
        px, py = p[0], p[1]
        return max(nx * px + ny * py - c for nx, ny, c in self._edge_rows())

    def _edge_rows(self) -> tuple[tuple[float, float, float], ...]:
        rows = self._rows
        if rows is None:
            out = []
            for a, b in self.edges():
                ex, ey = b[0] - a[0], b[1] - a[1]
                length = math.hypot(ex, ey)
                # Outward normal of a CCW edge is (ey, -ex) / length.
                nx, ny = ey / length, -ex / length
                out.append((nx, ny, nx * a[0] + ny * a[1]))
            rows = tuple(out)
            object.__setattr__(self, "_rows", rows)
        return rows

    def contains(self, p: Vec2, tol_m: float = EDGE_TOLERANCE_M) -> bool:
        """True when ``p`` is inside or within ``tol_m`` of the polygon."""
        return self.signed_distance(p) <= tol_m

    def _closest_of_degenerate(self, p: Vec2) -> Vec2:
        v = self.vertices
        return v[0] if len(v) == 1 else _closest_on_segment(p, v[0], v[1])

    def closest_point(self, p: Vec2) -> Vec2:
        """The point of the polygon nearest to ``p`` (``p`` itself when inside)."""
        if self.is_degenerate:
            return self._closest_of_degenerate(p)
        if self.contains(p):
            return (float(p[0]), float(p[1]))
        best, best_d2 = p, math.inf
        for a, b in self.edges():
            q = _closest_on_segment(p, a, b)
            d2 = (q[0] - p[0]) ** 2 + (q[1] - p[1]) ** 2
            if d2 < best_d2:
                best, best_d2 = q, d2
        return best

    def halfspaces(self) -> tuple[list[Vec2], list[float]]:
        """``(A, b)`` with ``A @ p <= b`` exactly on the polygon (unit outward normals)."""
        normals: list[Vec2] = []
        offsets: list[float] = []
        for a, b in self.edges():
            ex, ey = b[0] - a[0], b[1] - a[1]
            length = math.hypot(ex, ey)
            n = (ey / length, -ex / length)
            normals.append(n)
            offsets.append(n[0] * a[0] + n[1] * a[1])
        return normals, offsets

    def intersection(self, other: ConvexPolygon) -> ConvexPolygon | None:
        """The intersection with another convex polygon (Sutherland-Hodgman); ``None`` if
        it has no area (this polygon degenerate: ``None`` if it is empty)."""
        if self.is_degenerate:
            inside = [v for v in self.vertices if other.contains(v)]
            if len(inside) == len(self.vertices):
                return self
            if len(self.vertices) == 1:
                return None
            # A segment partly inside: its part within every edge's half-plane.
            return self._clipped_segment(other)
        pts = list(self.vertices)
        for a, b in other.edges():
            if not pts:
                break
            pts = _clip_by_line(pts, a, b)
        hull = convex_hull(pts)
        return ConvexPolygon(tuple(hull)) if len(hull) >= 3 else None

    def shrunk(self, margins_m: Sequence[float]) -> ConvexPolygon | None:
        """Each edge moved inward by its margin (edge ``i`` from vertex ``i`` to ``i + 1``):
        the polygon ``n_i . p <= b_i - margin_i``; ``None`` if that has no area. [m]"""
        pts = list(self.vertices)
        for (a, b), margin in zip(self.edges(), margins_m, strict=True):
            if not pts:
                break
            ex, ey = b[0] - a[0], b[1] - a[1]
            length = math.hypot(ex, ey)
            # Inward normal of a CCW edge: (-ey, ex) / length.
            sx, sy = -ey / length * margin, ex / length * margin
            pts = _clip_by_line(pts, (a[0] + sx, a[1] + sy), (b[0] + sx, b[1] + sy))
        hull = convex_hull(pts)
        return ConvexPolygon(tuple(hull)) if len(hull) >= 3 else None

    def _clipped_segment(self, other: ConvexPolygon) -> ConvexPolygon | None:
        (ax, ay), (bx, by) = self.vertices
        lo, hi = 0.0, 1.0
        for a, b in other.edges():
            # Inside an edge: cross(a, b, p) >= 0, affine in the segment parameter.
            f0, f1 = _cross(a, b, (ax, ay)), _cross(a, b, (bx, by))
            if f1 == f0:
                if f0 < -EDGE_TOLERANCE_M:
                    return None
                continue
            s = -f0 / (f1 - f0)
            lo, hi = (max(lo, s), hi) if f1 > f0 else (lo, min(hi, s))
        if lo > hi:
            return None
        ends = (
            (ax + lo * (bx - ax), ay + lo * (by - ay)),
            (ax + hi * (bx - ax), ay + hi * (by - ay)),
        )
        return ConvexPolygon.hull_of(ends)

    def overlaps(self, other: ConvexPolygon) -> bool:
        """Whether the two share interior: an intersection with area; for a point or a
        segment, a point strictly inside ``other``."""
        if self.is_degenerate:
            part = self.intersection(other)
            if part is None:
                return False
            mid = part.centroid()
            return other.signed_distance(mid) < 0.0
        both = self.intersection(other)
        return both is not None and both.area() > 0.0

    def area(self) -> float:
        """[m^2]"""
        v = self.vertices
        return 0.5 * sum(
            v[i][0] * v[(i + 1) % len(v)][1] - v[(i + 1) % len(v)][0] * v[i][1]
            for i in range(len(v))
        )

    def centroid(self) -> Vec2:
        """Vertex average (inside for a convex polygon). [m]"""
        n = len(self.vertices)
        return (sum(v[0] for v in self.vertices) / n, sum(v[1] for v in self.vertices) / n)


def polygon_union_hull(polygons: Sequence[ConvexPolygon]) -> ConvexPolygon:
    """Convex hull of several polygons, e.g. the double-support polygon of two feet (the
    segment between two point feet)."""
    return ConvexPolygon.hull_of(v for poly in polygons for v in poly.vertices)


def polygon_distance_m(a: ConvexPolygon, b: ConvexPolygon) -> float:
    """The distance between two convex polygons (0 where they meet): for disjoint convex
    sets it is attained at a vertex of one of them. [m]"""
    if a.overlaps(b) or any(b.contains(v) for v in a.vertices):
        return 0.0
    best = math.inf
    for p, poly in [(v, b) for v in a.vertices] + [(v, a) for v in b.vertices]:
        q = poly.closest_point(p)
        best = min(best, math.hypot(q[0] - p[0], q[1] - p[1]))
    return best
