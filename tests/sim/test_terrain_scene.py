"""Footholds built into the MuJoCo scene: checked with MuJoCo's own ray casts and contacts,
not with the code that placed them."""

import math

import mujoco
import numpy as np
import pytest

from mpc.geometry.polygon import ConvexPolygon
from mpc.robots.robot import load_robot
from mpc.sim.terrain_scene import (
    PIT_DEPTH_M,
    add_terrain,
    floor_height_m,
    foothold_geom_name,
    rectangle_of,
)
from mpc.terrain.foothold import Foothold

# A ray from this high finds a block's top. [m]
RAY_START_M = 5.0
# MuJoCo stores mesh vertices in single precision. [m]
MESH_TOL_M = 1e-6


def _rotated_rectangle(cx, cy, yaw, hx, hy) -> ConvexPolygon:
    c, s = math.cos(yaw), math.sin(yaw)
    return ConvexPolygon.from_points(
        (cx + c * x - s * y, cy + s * x + c * y)
        for x, y in ((-hx, -hy), (hx, -hy), (hx, hy), (-hx, hy))
    )


FOOTHOLDS = (
    Foothold(ConvexPolygon.rectangle(-0.4, 0.3, -0.3, 0.3), 0.0, "start", 0),
    Foothold(_rotated_rectangle(0.8, 0.1, 0.3, 0.2, 0.12), 0.15, "tilted stone", 1),
    Foothold(
        ConvexPolygon.from_points([(1.3, -0.2), (1.7, -0.1), (1.8, 0.2), (1.4, 0.3), (1.2, 0.05)]),
        -0.1,
        "pentagon",
        2,
    ),
)


def _ray_down(m, d, x, y) -> tuple[float, int]:
    """Height [m] and geom id of the first geom a ray straight down at (x, y) hits."""
    geomid = np.zeros(1, dtype=np.int32)
    dist = mujoco.mj_ray(
        m, d, np.array([x, y, RAY_START_M]), np.array([0.0, 0.0, -1.0]), None, 1, -1, geomid
    )
    return RAY_START_M - dist, int(geomid[0])


def test_rectangle_of_finds_rotated_rectangles_and_nothing_else():
    rect = rectangle_of(_rotated_rectangle(0.8, 0.1, 0.3, 0.2, 0.12).vertices)
    assert rect is not None
    (cx, cy), yaw, (hx, hy) = rect
    assert (cx, cy) == pytest.approx((0.8, 0.1))
    assert {round(hx, 9), round(hy, 9)} == {0.2, 0.12}
    # The box's axes are the rectangle's (yaw up to a quarter turn, the half sizes to match).
    assert math.sin(2 * (yaw - 0.3)) == pytest.approx(0.0, abs=1e-9)
    assert rectangle_of(FOOTHOLDS[2].polygon.vertices) is None
    kite = ConvexPolygon.from_points([(0, 0), (1, 0.2), (1.2, 1), (0.1, 0.9)])
    assert rectangle_of(kite.vertices) is None


@pytest.fixture(scope="module")
def scene():
    robot = load_robot("biped")
    plain = robot.mujoco_model()
    m = robot.mujoco_model(lambda spec: add_terrain(spec, FOOTHOLDS, ground=False))
    d = mujoco.MjData(m)
    d.qpos[0] = 50.0  # the robot out of the rays' way
    return robot, plain, m, d


def test_each_foothold_top_is_where_a_ray_finds_it(scene):
    _, _, m, d = scene
    mujoco.mj_forward(m, d)
    for f in FOOTHOLDS:
        gid = m.geom(foothold_geom_name(f.index)).id
        # Inside, a ray lands on the block at its height; just outside, it misses it.
        cx, cy = f.polygon.centroid()
        for p in [
            (cx, cy),
            *((0.9 * vx + 0.1 * cx, 0.9 * vy + 0.1 * cy) for vx, vy in f.polygon.vertices),
        ]:
            z, hit = _ray_down(m, d, *p)
            assert hit == gid and z == pytest.approx(f.height_m, abs=MESH_TOL_M), (f.name, p)
        for vx, vy in f.polygon.vertices:
            out = (vx + 0.05 * (vx - cx), vy + 0.05 * (vy - cy))
            _, hit = _ray_down(m, d, *out)
            assert hit != gid, (f.name, out)


def test_without_ground_the_floor_is_a_pit_below_the_lowest_top(scene):
    _, _, m, d = scene
    mujoco.mj_forward(m, d)
    z, hit = _ray_down(m, d, 1.0, 1.5)  # between the blocks
    assert hit == m.geom("floor").id
    assert z == pytest.approx(min(f.height_m for f in FOOTHOLDS) - PIT_DEPTH_M)
    assert floor_height_m(FOOTHOLDS, ground=True) == 0.0


def test_terrain_leaves_the_robots_geom_ids_and_collides_like_the_floor(scene):
    robot, plain, m, _ = scene
    # The feet's contact geoms are numbered from the model without terrain.
    for g in robot.layout.foot_geoms:
        assert mujoco.mj_id2name(m, mujoco.mjtObj.mjOBJ_GEOM, g) == mujoco.mj_id2name(
            plain, mujoco.mjtObj.mjOBJ_GEOM, g
        )
    floor = m.geom("floor").id
    for f in FOOTHOLDS:
        gid = m.geom(foothold_geom_name(f.index)).id
        assert (m.geom_contype[gid], m.geom_conaffinity[gid]) == (
            m.geom_contype[floor],
            m.geom_conaffinity[floor],
        )
        np.testing.assert_array_equal(m.geom_friction[gid], m.geom_friction[floor])
