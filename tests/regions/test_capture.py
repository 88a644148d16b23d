"""Capture regions against independent computations."""

import math
import random

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from mpc.config.schema import ReachConfig, RobotConfig
from mpc.geometry.polygon import ConvexPolygon
from mpc.geometry.regions import foot_polygon_world, reach_polygon_world
from mpc.lipm.model import omega, propagate_cp
from mpc.pattern.footstep import Footstep
from mpc.regions.capture import capturable_limit, capturable_offsets, one_step_capture_region

W = omega(0.85)
ROBOT = RobotConfig()
STANCE = Footstep((0.0, -0.1), 0.3, "right")
FOOT = foot_polygon_world(ROBOT, STANCE.pos_world, STANCE.heading_rad)


@given(cx=st.floats(-0.2, 0.4), cy=st.floats(-0.2, 0.3), t=st.floats(0.01, 0.5))
def test_one_step_region_is_the_mapped_foot(cx, cy, t):
    cp = (cx, cy)
    region = one_step_capture_region(FOOT, cp, W, t)
    e = math.exp(W * t)
    # The note's formula: each corner c maps to c + (cp - c) e^{w t}.
    corners = [(c[0] + (cp[0] - c[0]) * e, c[1] + (cp[1] - c[1]) * e) for c in FOOT.vertices]
    assert sorted(np.round(region.vertices, 9).tolist()) == sorted(np.round(corners, 9).tolist())
    # Independently: the CP reached from random CoPs in the foot lies in the region.
    rng = random.Random(0)
    for _ in range(20):
        a, b = rng.random(), rng.random()
        v = FOOT.vertices
        p = tuple(
            np.array(v[0])
            + a * (np.array(v[1]) - np.array(v[0]))
            + b * (np.array(v[3]) - np.array(v[0]))
        )
        xi = propagate_cp(np.array(cp), np.array(p), W, t)
        assert region.contains(tuple(xi), tol_m=1e-9)


def test_region_within_reach_is_an_intersection():
    reach = reach_polygon_world(ReachConfig(), STANCE)
    region = one_step_capture_region(FOOT, (0.15, 0.05), W, 0.2, reach)
    assert region is not None
    full = one_step_capture_region(FOOT, (0.15, 0.05), W, 0.2)
    for v in region.vertices:
        assert reach.contains(v, tol_m=1e-9) and full.contains(v, tol_m=1e-9)
    assert region.area() <= min(full.area(), reach.area()) + 1e-12
    # A CP far outside reach cannot be captured in one step.
    assert one_step_capture_region(FOOT, (3.0, 0.0), W, 0.2, reach) is None


def test_capturable_offsets_by_simulation():
    r, step, dt = 0.11, 0.45, 0.25
    d = capturable_offsets(r, step, W, dt, 3)
    assert d[0] == r
    for n in range(1, 4):
        # From offset d_n: CoP at the edge r for dt, step l; n - 1 steps remain.
        xi = float(propagate_cp(np.array([d[n]]), np.array([r]), W, dt)[0]) - step
        assert xi == pytest.approx(d[n - 1], abs=1e-12)
    assert capturable_offsets(r, step, W, dt, 60)[-1] == pytest.approx(
        capturable_limit(r, step, W, dt), abs=1e-9
    )
    # Less time before the first step: the CP diverges less first, so the bound is larger.
    assert (
        capturable_offsets(r, step, W, dt, 2, first_step_s=0.1)[-1]
        > capturable_offsets(r, step, W, dt, 2)[-1]
    )


def test_polygon_intersection_matches_sampling():
    a = ConvexPolygon.rectangle(0, 2, 0, 1)
    b = ConvexPolygon.from_points([(1, -1), (3, 0.5), (1, 2)])
    both = a.intersection(b)
    rng = random.Random(1)
    for _ in range(500):
        p = (rng.uniform(-1, 4), rng.uniform(-2, 3))
        assert both.contains(p, 1e-9) == (a.contains(p, 1e-9) and b.contains(p, 1e-9))


def test_a_point_foot_captures_at_one_point():
    """With the CoP held on a point foot the CP after t is c + (cp - c) e^{w t}: the one-step
    capture region is that point (inside reach) or empty (outside)."""
    point_robot = RobotConfig(foot_length_m=0.0, foot_width_m=0.0)
    foot = foot_polygon_world(point_robot, STANCE.pos_world, STANCE.heading_rad)
    cp, t = (0.05, -0.02), 0.3
    want = propagate_cp(np.array(cp), np.array(STANCE.pos_world), W, t)
    region = one_step_capture_region(foot, cp, W, t, reach_polygon_world(ROBOT.reach, STANCE))
    assert region is not None and len(region.vertices) == 1
    np.testing.assert_allclose(region.vertices[0], want, atol=1e-12)
    far = (1.0, -0.02)  # the CP runs out past any reachable step
    assert (
        one_step_capture_region(foot, far, W, t, reach_polygon_world(ROBOT.reach, STANCE)) is None
    )
