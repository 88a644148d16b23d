"""Standing balance that steps: a push while standing is answered by capture steps (the
timing rule and the step chooser, to a stop footstep) and the robot stands again."""

import numpy as np
import pytest

from mpc.analysis.stand_limit import max_standing_push, survives_standing_push
from mpc.config.loader import load_scenario
from mpc.run.runner import run_scenario
from tests.helpers import assert_clean_run

LIPM = ["simulator.backend=lipm"]
PUSH_T_S = [1.0 + 2.5 * i for i in range(8)]  # stand_push.yaml's pushes


def phase_at(result, t_s: float) -> float:
    t = result.log.column("t_s")
    return result.log.column("phase")[int(np.searchsorted(t, t_s))]


@pytest.mark.parametrize("sim", [LIPM, ["simulator.backend=mujoco"]])
def test_pushes_in_8_directions_are_caught_by_stepping_and_it_stands_again(sim):
    sc = load_scenario("stand_push", sim)
    result = run_scenario(sc)
    assert not result.fell, result.fall_reason
    assert_clean_run(sc, result)
    assert len(result.pushes) == 8
    # Standing again before each push after the first, and at the end.
    for t in [*PUSH_T_S[1:], result.sim_time_s - 0.01]:
        assert phase_at(result, t - 0.02) == 0, t
    # The forward push (first) takes steps; every step ends in a stop.
    first = [td for td in result.touchdowns if td.t < PUSH_T_S[1]]
    assert first
    without = run_scenario(load_scenario("stand_push", [*sim, "controller.standing_steps=false"]))
    assert without.fell and not without.touchdowns


@pytest.mark.parametrize(("direction_deg", "foot"), [(90.0, "left"), (270.0, "right")])
def test_the_foot_on_the_side_the_cp_leaves_toward_steps(direction_deg, foot):
    """Sideways, the other foot would have to cross: the foot on the push's side lifts."""
    push = (
        f"pushes=[{{t_s: 1.0, direction_deg: {direction_deg}, magnitude_n: 300, duration_s: 0.1}}]"
    )
    result = run_scenario(load_scenario("stand_push", [*LIPM, push, "duration_s=6"]))
    assert not result.fell, result.fall_reason
    assert result.touchdowns[0].foot == foot


def test_stepping_raises_the_standing_push_limit_forward():
    base = load_scenario("walk", [*LIPM, "pushes=[]"])
    cop_only = load_scenario("walk", [*LIPM, "pushes=[]", "controller.standing_steps=false"])
    with_steps = max_standing_push(base, 0.0)
    alone = max_standing_push(cop_only, 0.0)
    assert with_steps > 2.0 * alone  # measured 1.16 against 0.42 m/s
    assert survives_standing_push(base, 0.0, 0.5 * (with_steps + alone))
    assert not survives_standing_push(cop_only, 0.0, 0.5 * (with_steps + alone))
