"""The MuJoCo backend on the quadrupeds (ours and Boston Dynamics Spot): the same planner
and controller trot them, the diagonal leg pairs acting as the planner's two feet."""

import dataclasses
import math

import pytest

from mpc.config.loader import load_scenario
from mpc.run.runner import build_simulation, run_scenario, run_simulation
from tests.helpers import assert_turns_90_degrees, assert_walks_steadily, speed_between

# The trunk (Spot's body) stays within this band around its initial height. [m]
TRUNK_BAND_M = 0.03


# Scenario prefix of each trotting robot: PREFIX (trot at 0.5 m/s), PREFIX_turn,
# PREFIX_speed_change.
TROTTERS = {"quadruped": "trot", "spot": "spot_trot"}
TURN = {"quadruped": "trot_turn", "spot": "spot_turn"}
SPEED_CHANGE = {"quadruped": "trot_speed_change", "spot": "spot_speed_change"}


@pytest.mark.parametrize("robot", sorted(TROTTERS))
def test_trots_30_steps_at_half_a_metre_per_second(robot):
    result = assert_walks_steadily(load_scenario(TROTTERS[robot]), 30, 0.5, TRUNK_BAND_M)
    # Touchdown is CP-triggered: swing durations vary around the nominal period.
    swings = [td.swing_duration_s for td in result.touchdowns[2:-1]]
    assert max(swings) - min(swings) > 0.005


@pytest.mark.parametrize("robot", sorted(TURN))
def test_trot_turns_90_degrees(robot):
    # The turn ends at 7 s; the run stops at 10 s, walking straight.
    assert_turns_90_degrees(load_scenario(TURN[robot], ["duration_s=10.0", "gait.stop_s=null"]))


@pytest.mark.parametrize("robot", sorted(SPEED_CHANGE))
def test_trot_changes_speed(robot):
    # Checked up to 7 s: the run stops at 8 s.
    result = run_scenario(
        load_scenario(SPEED_CHANGE[robot], ["duration_s=8.0", "gait.stop_s=null"])
    )
    assert not result.fell, result.fall_reason
    assert speed_between(result, 2.0, 4.0) == pytest.approx(0.3, rel=0.15)
    assert speed_between(result, 5.0, 7.0) == pytest.approx(0.6, rel=0.15)


# 0.1 s pushes on the trunk in mid-swing, dv = F dt / m [m/s]: forward and both sides.
PUSHES_DV_MPS = {0.0: 0.3, 90.0: 0.25, 270.0: 0.25}


@pytest.mark.parametrize("direction_deg", sorted(PUSHES_DV_MPS))
def test_survives_forward_and_lateral_pushes_in_mid_swing(direction_deg):
    from mpc.analysis.push_limit import PushTrial, survives_push

    base = load_scenario("trot", ["pushes=[]", "gait.stop_s=null"])
    trial = PushTrial(direction_deg, phase=0.5)
    assert survives_push(base, trial, PUSHES_DV_MPS[direction_deg], "mechanical")


def test_pair_reach_comes_from_the_legs():
    """The trot's reach box fits the step the legs can make; a larger one is an error
    that names the field. Independent check of the radius: the leg's geometry by hand
    (thigh and calf 0.20 m, knee at its straightest -0.4 rad, stance hip pitch 0.8 rad)."""
    from mpc.errors import ConfigError
    from mpc.multibody.body import check_pair_reach, model_robot, pair_reach_radius_m
    from mpc.robots.robot import load_robot

    quadruped = load_robot("quadruped")
    radius = pair_reach_radius_m(quadruped.mujoco_model(), quadruped.layout)
    thigh = calf = 0.20
    height = (thigh + calf) * math.cos(0.8)  # hip pitch a, knee -2a: both links at angle a
    length = math.sqrt(thigh**2 + calf**2 + 2 * thigh * calf * math.cos(0.4))
    assert radius == pytest.approx(2 * math.sqrt(length**2 - height**2), abs=1e-6)
    sc = load_scenario("trot")
    model_robot(sc.robot, "quadruped")  # fits
    too_far = dataclasses.replace(sc.robot.reach, forward_m=0.6)
    with pytest.raises(ConfigError, match=r"robot\.reach"):
        check_pair_reach(too_far, radius, "quadruped")
    with pytest.raises(ConfigError, match=r"robot\.reach"):  # and at load time
        load_scenario("trot", ["robot.reach.forward_m=0.6"])


@pytest.mark.parametrize(("scenario", "solves_per_tick"), [("trot", 1.5), ("spot_trot", 1.0)])
def test_the_whole_body_qp_runs_at_the_descriptions_rate(scenario, solves_per_tick):
    # The quadruped at the default 500 Hz (3 solves per two 3 ms ticks), Spot at 333 Hz.
    sim = build_simulation(load_scenario(scenario, ["duration_s=0.6"]))
    result = run_simulation(sim)
    ticks = len(result.log.column("t_s"))
    assert len(sim.backend.wbc_solve_s) == pytest.approx(solves_per_tick * ticks, abs=1)
