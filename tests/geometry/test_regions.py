"""Support polygons: where a planner foot can bear its CoP."""

import math
from dataclasses import replace

from hypothesis import given
from hypothesis import strategies as st

from mpc.config.schema import RobotConfig
from mpc.geometry.regions import foot_polygon_world, support_polygon_world
from mpc.pattern.footstep import Footstep

PAIR = [[0.19, 0.11], [-0.19, -0.11]]  # the quadruped's left pair (front-left, rear-right)
ROBOT = replace(RobotConfig(), foot_length_m=0.02, foot_width_m=0.02, contact_points_m=PAIR)


@given(
    x=st.floats(-3, 3),
    y=st.floats(-3, 3),
    heading=st.floats(-math.pi, math.pi),
    side=st.sampled_from(["left", "right"]),
)
def test_a_pair_supports_its_feet_and_the_planner_cop_box(x, y, heading, side):
    """The hull holds each foot (the right pair mirrored) and the small CoP box the
    planner uses around the pair's centre, so a planned CoP is one the pair can bear."""
    foot = Footstep((x, y), heading, side)
    hull = support_polygon_world(ROBOT, foot)
    s = 1.0 if side == "left" else -1.0
    c, n = math.cos(heading), math.sin(heading)
    for px, py in PAIR:
        py *= s
        p = (x + c * px - n * py, y + n * px + c * py)
        assert hull.contains(p)
    for v in foot_polygon_world(ROBOT, (x, y), heading).vertices:
        assert hull.contains(v)


def test_a_sole_is_its_own_support():
    robot = RobotConfig()
    foot = Footstep((0.3, -0.1), 0.4, "right")
    a = support_polygon_world(robot, foot).vertices
    b = foot_polygon_world(robot, foot.pos_world, foot.heading_rad).vertices
    assert a == b
