"""A point-foot biped on the LIPM: the CoP cannot move within a foot, so stepping and
touchdown timing do all the work."""

import itertools

import numpy as np
import pytest

from mpc.config.loader import load_scenario
from mpc.geometry.regions import reach_polygon_world
from mpc.run.runner import run_scenario
from tests.helpers import touchdowns_with_stance

POINT_FEET = ["robot.foot_length_m=0", "robot.foot_width_m=0", "simulator.backend=lipm"]
STEPS = 30


def test_walks_30_steps_with_the_cop_on_the_stance_point():
    sc = load_scenario("walk", [*POINT_FEET, "pushes=[]", "gait.stop_s=null", "duration_s=18"])
    result = run_scenario(sc)
    assert not result.fell, result.fall_reason
    tds = result.touchdowns[:STEPS]
    assert len(tds) == STEPS
    durations = np.array([td.swing_duration_s for td in tds])
    np.testing.assert_allclose(durations[2:], sc.gait.swing_period_s, rtol=0.01)
    # Between two touchdowns (single support) the CoP is the stance foot itself.
    t = result.log.column("t_s")
    cop = np.stack([result.log.column("cop_x_m"), result.log.column("cop_y_m")], axis=1)
    for (td, _), nxt in zip(touchdowns_with_stance(result), result.touchdowns[1:], strict=False):
        single = (t > td.t + 0.01) & (t < nxt.t - 0.01)
        np.testing.assert_allclose(cop[single], np.broadcast_to(td.actual_xy, cop[single].shape))


@pytest.mark.parametrize("name", ["push_forward", "push_backward", "push_inward", "push_outward"])
def test_recovers_the_push_scenarios_by_stepping(name):
    result = run_scenario(load_scenario(name, [*POINT_FEET, "gait.stop_s=null"]))
    assert not result.fell, result.fall_reason
    assert any(td.adjusted for td in result.touchdowns)
    reach = load_scenario(name, POINT_FEET).robot.reach
    for td, stance in touchdowns_with_stance(result):
        assert not td.reach_clipped
        assert reach_polygon_world(reach, stance).contains(tuple(td.actual_xy), tol_m=1e-9)


def test_half_a_sole_is_an_error_naming_the_field():
    from mpc.errors import ConfigError

    with pytest.raises(ConfigError) as info:
        load_scenario("walk", ["robot.foot_length_m=0", "simulator.backend=lipm"])
    assert info.value.field == "robot.foot_length_m" and "point feet" in info.value.reason


@pytest.mark.parametrize("sole_m", [0.002, 0.01])
def test_soles_smaller_than_the_standing_step_margin_walk_like_point_feet(sole_m):
    """Soles whose middle is nearer their edge than the standing-step margin (1 cm): the
    robot waits for the gait's start and alternates its feet, as point feet do (it took a
    capture step at once and landed each foot twice in a row)."""
    soles = [f"robot.foot_length_m={sole_m}", f"robot.foot_width_m={sole_m}"]
    sc = load_scenario("walk", ["simulator.backend=lipm", "pushes=[]", *soles])
    assert sc.controller.standing_step_margin_m > sole_m / 2
    result = run_scenario(sc)
    assert not result.fell, result.fall_reason
    feet = [td.foot for td in result.touchdowns]
    assert len(feet) > 20
    assert all(a != b for a, b in itertools.pairwise(feet)), feet
    point = run_scenario(load_scenario("walk", [*POINT_FEET, "pushes=[]"]))
    assert result.touchdowns[0].t == pytest.approx(point.touchdowns[0].t, abs=0.2)
    # What mpc sweep asks of such a robot: step 8 comes, at mid-swing, on the nominal gait.
    from mpc.analysis.push_limit import PushTrial, survives_push

    assert survives_push(sc, PushTrial(0.0, phase=0.5), 0.1, "mechanical")
