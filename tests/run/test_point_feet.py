"""A point-foot biped on the LIPM: the CoP cannot move within a foot, so stepping and
touchdown timing do all the work."""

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
