"""Convex polygons: containment and nearest points against brute force."""

import math

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from mpc.geometry.frames import from_frame, rotate, to_frame
from mpc.geometry.polygon import ConvexPolygon, convex_hull

coord = st.floats(-1.0, 1.0)
point = st.tuples(coord, coord)


def test_rectangle_contains_and_clips():
    r = ConvexPolygon.rectangle(-0.1, 0.1, -0.05, 0.05)
    assert r.contains((0.0, 0.0))
    assert not r.contains((0.2, 0.0))
    assert r.closest_point((0.3, 0.3)) == (0.1, 0.05)
    assert r.closest_point((0.0, -1.0)) == (0.0, -0.05)


@given(st.lists(point, min_size=3, max_size=12), point)
def test_closest_point_is_nearest(points, p):
    hull = convex_hull(points)
    if len(hull) < 3:
        return
    poly = ConvexPolygon(tuple(hull))
    q = poly.closest_point(p)
    assert poly.contains(q, tol_m=1e-9)
    # Brute force over a fine sampling of the boundary and the inside.
    samples = []
    for a, b in poly.edges():
        for s in np.linspace(0, 1, 50):
            samples.append((a[0] + s * (b[0] - a[0]), a[1] + s * (b[1] - a[1])))
    best = min(math.dist(p, x) for x in samples)
    if poly.contains(p):
        assert q == (float(p[0]), float(p[1]))
    else:
        assert math.dist(p, q) <= best + 1e-9


@given(point, point, st.floats(-math.pi, math.pi))
def test_frames_round_trip(p, origin, heading):
    back = from_frame(to_frame(p, origin, heading), origin, heading)
    np.testing.assert_allclose(back, p, atol=1e-12)
    assert math.isclose(math.hypot(*rotate(p, heading)), math.hypot(*p), abs_tol=1e-12)


def test_halfspaces_describe_polygon():
    poly = ConvexPolygon.from_points([(0, 0), (1, 0), (1, 1), (0, 1), (0.5, 0.5)])
    normals, offsets = poly.halfspaces()
    for p, inside in [((0.5, 0.5), True), ((1.5, 0.5), False), ((0.0, 0.0), True)]:
        ok = all(
            n[0] * p[0] + n[1] * p[1] <= b + 1e-12 for n, b in zip(normals, offsets, strict=True)
        )
        assert ok == inside


def test_degenerate_polygons_point_and_segment():
    """Point feet: a rectangle with no size is a point, two points' hull a segment;
    distances are to the set, brute force along the segment."""
    p = ConvexPolygon.rectangle(0.2, 0.2, -0.1, -0.1)
    assert p.vertices == ((0.2, -0.1),) and p.is_degenerate and p.area() == 0.0
    assert p.closest_point((1.0, 1.0)) == (0.2, -0.1)
    assert p.signed_distance((0.2, 0.9)) == 1.0 and p.contains((0.2, -0.1))
    seg = ConvexPolygon.hull_of([(0.0, 0.1), (0.0, -0.1), (0.0, 0.0)])
    assert len(seg.vertices) == 2
    ts = np.linspace(0.0, 1.0, 20001)
    for q in [(0.3, 0.05), (-0.2, 0.4), (0.0, -0.5)]:
        along = np.stack([0.0 * ts, -0.1 + 0.2 * ts], axis=1)
        brute = np.min(np.hypot(along[:, 0] - q[0], along[:, 1] - q[1]))
        assert seg.signed_distance(q) == pytest.approx(brute, abs=1e-5)
    square = ConvexPolygon.rectangle(-0.05, 0.05, -0.05, 0.05)
    np.testing.assert_allclose(seg.intersection(square).vertices, [(0.0, -0.05), (0.0, 0.05)])
    assert seg.overlaps(square) and not p.overlaps(square)
    assert ConvexPolygon.rectangle(0.0, 0.0, 0.0, 0.0).overlaps(square)
    assert ConvexPolygon.rectangle(0.05, 0.05, 0.0, 0.0).overlaps(square) is False  # on an edge
    assert p.intersection(square) is None


def test_polygon_distance_matches_a_dense_sampling_of_the_boundaries():
    import math
    import random

    from mpc.geometry.polygon import ConvexPolygon, polygon_distance_m

    rng = random.Random(3)
    for _ in range(40):
        a = ConvexPolygon.from_points((rng.uniform(-1, 1), rng.uniform(-1, 1)) for _ in range(6))
        dx, dy = rng.uniform(-3, 3), rng.uniform(-3, 3)
        b = ConvexPolygon.from_points(
            (dx + rng.uniform(-1, 1), dy + rng.uniform(-1, 1)) for _ in range(6)
        )

        def boundary(poly, n=400):
            pts = []
            for p, q in poly.edges():
                pts += [(p[0] + (q[0] - p[0]) * k / n, p[1] + (q[1] - p[1]) * k / n)
                        for k in range(n)]  # fmt: skip
            return pts

        sampled = min(
            math.hypot(p[0] - q[0], p[1] - q[1]) for p in boundary(a, 40) for q in boundary(b, 40)
        )
        got = polygon_distance_m(a, b)
        if a.overlaps(b):
            assert got == 0.0
        else:
            assert got <= sampled + 1e-12
            assert sampled - got < 0.05  # the sampling's resolution
