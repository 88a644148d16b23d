"""A foothold's usable region (the Minkowski difference with the sole) against the
definition: a sole centre is in it exactly when all four sole corners lie in the polygon."""

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from mpc.geometry.polygon import ConvexPolygon
from mpc.terrain.foothold import PASS_OVER_M, Foothold, foothold_under, highest_top_along

HALF_L, HALF_W = 0.11, 0.05


def _sole_inside(polygon: ConvexPolygon, centre, heading: float) -> bool:
    c, s = math.cos(heading), math.sin(heading)
    for lx, ly in ((HALF_L, HALF_W), (HALF_L, -HALF_W), (-HALF_L, HALF_W), (-HALF_L, -HALF_W)):
        corner = (centre[0] + c * lx - s * ly, centre[1] + s * lx + c * ly)
        if polygon.signed_distance(corner) > 1e-9:
            return False
    return True


polygons = st.builds(
    lambda n, r, phase, sx, sy: ConvexPolygon.from_points(
        (
            sx * r * math.cos(phase + 2 * math.pi * k / n),
            sy * r * math.sin(phase + 2 * math.pi * k / n),
        )
        for k in range(n)
    ),
    st.integers(3, 6),
    st.floats(0.1, 0.6),
    st.floats(0.0, 2 * math.pi),
    st.floats(0.5, 1.5),
    st.floats(0.5, 1.5),
)


@settings(max_examples=60, deadline=None)
@given(polygons, st.floats(-math.pi, math.pi), st.integers(0, 2**31))
def test_the_usable_region_is_where_the_whole_sole_fits(polygon, heading, seed):
    hold = Foothold(polygon)
    rng = np.random.default_rng(seed)
    inner = hold.inner(heading, HALF_L, HALF_W)
    pts = rng.uniform(-0.7, 0.7, size=(300, 2))
    for p in pts:
        p = (float(p[0]), float(p[1]))
        fits = _sole_inside(polygon, p, heading)
        if inner is None:
            assert not fits
            continue
        d = inner.signed_distance(p)
        if abs(d) > 1e-7:  # away from the boundary, where rounding decides
            assert (d < 0) == fits, (p, d, fits)
            assert hold.holds(p, heading, HALF_L, HALF_W) == fits


@settings(max_examples=40, deadline=None)
@given(polygons, st.floats(-math.pi, math.pi), st.floats(0.0, 0.05))
def test_the_qp_rows_describe_the_usable_region_tightened_by_the_margin(polygon, heading, margin):
    hold = Foothold(polygon)
    inner = hold.inner(heading, HALF_L, HALF_W)
    rows = hold.halfplanes(heading, HALF_L, HALF_W, margin)
    assert len(rows) == len(polygon.vertices)
    if inner is None:
        return
    for v in inner.vertices:
        # Without the margin each corner of the region satisfies every row and lies on one.
        slack = [b + margin - (a[0] * v[0] + a[1] * v[1]) for a, b in rows]
        assert min(slack) >= -1e-9
        assert min(slack) <= 1e-7


def test_a_sole_larger_than_the_foothold_has_no_region_and_is_never_held():
    small = Foothold(ConvexPolygon.rectangle(0.0, 0.2, 0.0, 0.2))
    assert small.inner(0.0, HALF_L, HALF_W) is None
    assert not small.holds((0.1, 0.1), 0.0, HALF_L, HALF_W)
    assert math.isinf(small.distance_m((0.1, 0.1), 0.0, HALF_L, HALF_W))
    # Turned by 90 degrees the long sole still does not fit (0.22 > 0.2).
    assert small.inner(math.pi / 2, HALF_L, HALF_W) is None


def test_foothold_under_names_the_stone_a_sole_stands_on():
    a = Foothold(ConvexPolygon.rectangle(0.0, 0.3, -0.1, 0.1), name="a", index=0)
    b = Foothold(ConvexPolygon.rectangle(0.5, 0.8, -0.1, 0.1), name="b", index=1)
    assert foothold_under((a, b), (0.15, 0.0), 0.0, HALF_L, HALF_W) is a
    assert foothold_under((a, b), (0.65, 0.02), 0.0, HALF_L, HALF_W) is b
    assert foothold_under((a, b), (0.40, 0.0), 0.0, HALF_L, HALF_W) is None  # the gap
    assert foothold_under((a, b), (0.25, 0.0), 0.0, HALF_L, HALF_W) is None  # over a's edge


# -- the highest block under a swinging sole ----------------------------------------------


def _stairs(n: int = 4, rise: float = 0.1, run: float = 0.3) -> list[Foothold]:
    """An approach (x < 0) and ``n`` treads, each ``rise`` higher, ``run`` deep."""
    out = [Foothold(ConvexPolygon.rectangle(-1.0, 0.0, -0.4, 0.4), 0.0, "approach", 0)]
    for k in range(n):
        box = ConvexPolygon.rectangle(k * run, (k + 1) * run, -0.4, 0.4)
        out.append(Foothold(box, (k + 1) * rise, f"tread {k + 1}", k + 1))
    return out


def test_a_stride_over_a_tread_rises_to_the_landing_tread():
    stairs = _stairs()
    # From the middle of tread 1 to the middle of tread 3: the highest is tread 3.
    top = highest_top_along(stairs, (0.15, 0.1), 0.0, (0.75, 0.1), 0.0, HALF_L, HALF_W)
    assert top == pytest.approx(0.3)
    # Down the same way: the highest is where it starts.
    top = highest_top_along(stairs, (0.75, 0.1), 0.0, (0.15, 0.1), 0.0, HALF_L, HALF_W)
    assert top == pytest.approx(0.3)
    # On the approach, the toe stopping 1 cm short of the first riser passes over nothing
    # higher than the approach.
    end = (-HALF_L - 0.01, 0.0)
    assert highest_top_along(stairs, (-0.6, 0.0), 0.0, end, 0.0, HALF_L, HALF_W) == 0.0
    # Over the pit between two blocks: nothing.
    assert highest_top_along(stairs, (0.2, 1.0), 0.0, (0.6, 1.0), 0.0, HALF_L, HALF_W) is None


@settings(max_examples=150, deadline=None)
@given(
    st.lists(
        st.tuples(
            st.floats(-1.0, 1.0), st.floats(-1.0, 1.0), st.floats(0.05, 0.4), st.floats(-0.3, 0.3)
        ),
        min_size=1,
        max_size=6,
    ),
    st.tuples(st.floats(-1.0, 1.0), st.floats(-1.0, 1.0)),
    st.tuples(st.floats(-1.0, 1.0), st.floats(-1.0, 1.0)),
    st.floats(-math.pi, math.pi),
)
def test_the_highest_top_is_never_below_any_block_the_sole_passes_over(blocks, a, b, heading):
    """Dense samples of the sole along its straight path (the same heading throughout):
    every block a sample point lies on (deeper than the pass-over tolerance) is at most as
    high as the computed top."""
    footholds = [
        Foothold(ConvexPolygon.rectangle(x, x + size, y, y + size), h, f"b{i}", i)
        for i, (x, y, size, h) in enumerate(blocks)
    ]
    top = highest_top_along(footholds, a, heading, b, heading, HALF_L, HALF_W)
    c, s = math.cos(heading), math.sin(heading)
    inner_l, inner_w = HALF_L - 2 * PASS_OVER_M, HALF_W - 2 * PASS_OVER_M
    for t in np.linspace(0.0, 1.0, 25):
        cx, cy = a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])
        for lx in np.linspace(-inner_l, inner_l, 9):
            for ly in np.linspace(-inner_w, inner_w, 5):
                p = (cx + c * lx - s * ly, cy + s * lx + c * ly)
                for f in footholds:
                    if f.polygon.signed_distance(p) < -PASS_OVER_M:
                        assert top is not None and f.height_m <= top + 1e-12, (f.name, p)
