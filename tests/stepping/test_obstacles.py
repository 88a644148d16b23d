"""Keep-out patches: no footstep lands on one; the robot walks past the strip."""

import copy

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from mpc.config.loader import load_scenario
from mpc.config.schema import PushConfig
from mpc.errors import ConfigError
from mpc.geometry.keepout import KeepOut, keepouts_of
from mpc.geometry.polygon import ConvexPolygon
from mpc.run.runner import run_scenario


def landed_on_keepout(sc, result) -> bool:
    keepouts = keepouts_of(sc.obstacles)
    return any(
        k.overlaps_foot(sc.robot, tuple(td.actual_xy), td.heading_rad)
        for td in result.touchdowns
        for k in keepouts
    )


@pytest.mark.parametrize("chooser", ["mpc", "analytic"])
def test_obstacle_scenario_walks_past_the_strip(chooser):
    sc = load_scenario("obstacle", [f"controller.step_chooser={chooser}"])
    result = run_scenario(sc)
    assert not result.fell, result.fall_reason
    assert not landed_on_keepout(sc, result)
    strip_far_edge = max(v[0] for v in sc.obstacles[0].vertices)
    assert max(td.actual_xy[0] for td in result.touchdowns) > strip_far_edge + 1.0
    # The pattern put a footstep on the strip; the chooser moved it.
    assert any(td.adjusted for td in result.touchdowns)


@settings(max_examples=8, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(dv=st.floats(0.0, 0.8), direction=st.floats(0.0, 360.0), step=st.integers(2, 5))
def test_no_footstep_on_keepout_under_pushes(dv, direction, step):
    sc = copy.deepcopy(load_scenario("obstacle"))
    sc.pushes = [
        PushConfig(
            step=step, phase=0.5, direction_deg=direction, magnitude_n=dv * 600.0, duration_s=0.1
        )
    ]
    sc.duration_s = 7.0
    sc.validate()
    result = run_scenario(sc)
    assert not landed_on_keepout(sc, result)
    # Up to 0.8 m/s, under the walk's smallest mid-swing limit (0.91 m/s outward): survived
    # (30 random pushes of the kind drawn here all were, 2026-12-22).
    assert not result.fell, result.fall_reason


def test_blocks_matches_exact_overlap():
    from mpc.config.schema import RobotConfig

    robot = RobotConfig()
    k = KeepOut(ConvexPolygon.from_points([(0.0, 0.0), (0.3, -0.1), (0.4, 0.2), (0.1, 0.3)]))
    hl, hw = robot.foot_length_m / 2, robot.foot_width_m / 2
    import random

    rng = random.Random(4)
    for _ in range(400):
        p = (rng.uniform(-0.4, 0.8), rng.uniform(-0.4, 0.7))
        h = rng.uniform(-3.1, 3.1)
        assert k.blocks(p, h, hl, hw) == k.overlaps_foot(robot, p, h)


def test_concave_obstacle_is_rejected(tmp_path):
    path = tmp_path / "concave.yaml"
    path.write_text("obstacles:\n  - vertices: [[0, 0], [1, 0], [0.2, 0.2], [0, 1]]\n")
    with pytest.raises(ConfigError, match=r"obstacles\[0\]\.vertices.*convex"):
        load_scenario(str(path))
