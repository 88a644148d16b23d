"""The MuJoCo backend: the same controller walks the multibody biped."""

import numpy as np
import pytest

from mpc.config.loader import list_scenarios, load_scenario
from mpc.run.runner import build_simulation, run_scenario, run_simulation
from tests.helpers import assert_clean_run, assert_turns_90_degrees, assert_walks_steadily

MUJOCO = ["simulator.backend=mujoco"]
# The pelvis stays within this band around its initial height while walking. [m]
PELVIS_BAND_M = 0.06


def test_measured_cp_is_pinocchio_on_the_joint_state_and_matches_mujoco():
    """With the oracle, the measurement is pinocchio on MuJoCo's true state."""
    sim = build_simulation(load_scenario("walk", [*MUJOCO, "pushes=[]", "simulator.state=oracle"]))
    run_simulation(sim, until_s=1.5)  # mid-stride, the base moving and turning slightly
    meas = sim.backend.measure()
    np.testing.assert_allclose(meas.cp_world, sim.backend.true_cp_world, atol=1e-9)


def test_with_the_estimator_the_measured_cp_is_the_estimate():
    """With the estimator the controller's CP is its estimate: near the truth, not it."""
    sim = build_simulation(
        load_scenario("walk", [*MUJOCO, "pushes=[]", "simulator.state=estimated"])
    )
    assert sim.backend.state_source == "estimated"
    run_simulation(sim, until_s=1.5)
    meas = sim.backend.measure()
    error = float(np.hypot(*np.subtract(meas.cp_world, sim.backend.true_cp_world)))
    assert 1e-6 < error < 0.03
    stats = sim.backend.stats()
    assert stats["estimator"]["updates"] > 700  # 500 Hz for 1.5 s
    assert stats["estimate_error"]["cp_rms_m"] < 0.03


def test_impulse_changes_the_measured_com_velocity_by_dv_and_spins_nothing():
    sim = build_simulation(load_scenario("walk", [*MUJOCO, "pushes=[]", "simulator.state=oracle"]))
    run_simulation(sim, until_s=1.5)
    backend = sim.backend
    before = backend.measure()
    angular = backend.data.qvel[3:6].copy()
    backend.apply_impulse((0.25, -0.1))
    after = backend.measure()
    dv = np.subtract(after.com_vel_world, before.com_vel_world)
    np.testing.assert_allclose(dv, (0.25, -0.1), atol=1e-9)
    np.testing.assert_allclose(backend.data.qvel[3:6], angular, atol=0.0)


def test_impulses_while_stepping_in_place_are_recovered_and_logged():
    pushes = (
        "pushes=[{step: 8, phase: 0.5, direction: forward, impulse_mps: 0.35},"
        " {step: 16, phase: 0.5, direction: inward, impulse_mps: 0.2}]"
    )
    sc = load_scenario("step_in_place", [*MUJOCO, pushes, "duration_s=14", "gait.stop_s=null"])
    result = run_scenario(sc)
    assert not result.fell, result.fall_reason
    assert [p.impulse for p in result.pushes] == [True, True]
    assert [round(p.dv_mps, 9) for p in result.pushes] == [0.35, 0.2]
    assert result.extra["cp_jumps"] >= 1  # the 0.35 m/s kick, read as a jump


def test_walks_30_steps_at_half_a_metre_per_second():
    sc = load_scenario("walk", [*MUJOCO, "pushes=[]", "gait.stop_s=null", "duration_s=17.0"])
    assert_walks_steadily(sc, 30, 0.5, PELVIS_BAND_M)


def test_turns_90_degrees_on_an_arc():
    assert_turns_90_degrees(load_scenario("turn", MUJOCO))


def test_stops_and_starts_again():
    sc = load_scenario("stop_and_go", MUJOCO)
    result = run_scenario(sc)
    assert not result.fell, result.fall_reason
    assert_clean_run(sc, result)
    times = [td.t for td in result.touchdowns]
    gaps = np.diff(times)
    assert np.max(gaps) > 1.5  # standing still between the two walks
    pause = int(np.argmax(gaps))
    assert len(times) - pause - 1 >= 6  # walked on after the stop


# Scenarios run in full by their own tests, which make the same checks of a clean run
# (tests.helpers.assert_clean_run), so not again here: the quadruped's and the public
# robots' (test_mujoco_quadruped.py, test_public_robots.py; g1_push, the default, there
# from the command line), the terrain's (test_mujoco_terrain.py, with every footstep on
# its block), turn and stop_and_go (above), stand_push (tests/run/test_standing.py) and
# walk (tests/run/test_touchdown_reference.py, touchdown for touchdown).
RUN_ELSEWHERE = {
    "trot", "trot_turn", "trot_speed_change", "g1_walk", "g1_turn", "g1_speed_change",
    "g1_push", "spot_trot", "spot_turn", "spot_speed_change",
    "biped_blocks", "biped_stairs_up", "biped_stairs_down", "biped_stepping_stones",
    "biped_stones_push", "turn", "stop_and_go", "stand_push", "walk",
}  # fmt: skip


# Running has no MuJoCo backend (docs/math.md): its scenarios run on the LIPM only
# (tests/run/test_running.py). The LIPM terrain scenarios set a body the MuJoCo models do
# not have; their MuJoCo counterparts are the biped_* ones (tests/sim/test_mujoco_terrain.py).
LIPM_ONLY = {
    "run", "run_push", "stepping_stones", "stones_push", "stairs_up", "stairs_down", "blocks",
}  # fmt: skip

# Pushed scenarios sized for the LIPM's comparison of the two timing rules: their pushes
# are past what the MuJoCo biped survives (push_backward, push_inward and push_outward
# fall there), so in MuJoCo only a clean run is checked, not survival. Every other pushed
# scenario (trot_push, spot_push, step_in_place) must not fall.
SIZED_FOR_THE_LIPM = {"push_forward", "push_backward", "push_inward", "push_outward"}


# Three of the four fall the biped within a second of their push: one (push_forward,
# which it survives) stays in the default suite, the others' clean falls in the slow one.
FALLS_IN_MUJOCO = {"push_backward", "push_inward", "push_outward"}


@pytest.mark.parametrize(
    "name",
    [
        pytest.param(n, marks=pytest.mark.slow) if n in FALLS_IN_MUJOCO else n
        for n in list_scenarios()
        if n not in RUN_ELSEWHERE | LIPM_ONLY
    ],
)
def test_every_shipped_scenario_runs_without_nan_or_simulator_warnings(name):
    sc = load_scenario(name, MUJOCO)
    result = run_scenario(sc)
    assert_clean_run(sc, result)
    if name not in SIZED_FOR_THE_LIPM:
        assert not result.fell, result.fall_reason


# 0.1 s pushes on the torso in mid-swing [m/s]: the targets, the levels of the
# best published humanoid push-recovery tests. `mpc sweep walk --sim mujoco` measures every
# push survived up to 1.05 forward, 0.98 backward, 0.58 inward, 0.48 m/s outward
# (docs/mujoco.md).
PUSHES_DV_MPS = {"forward": 0.8, "backward": 0.5, "inward": 0.25, "outward": 0.3}


@pytest.mark.parametrize("direction", sorted(PUSHES_DV_MPS))
def test_survives_mid_swing_pushes_on_the_torso(direction):
    from mpc.analysis.push_limit import PushTrial, survives_push

    base = load_scenario("walk", [*MUJOCO, "pushes=[]", "gait.stop_s=null"])
    # Step 8 is a left swing: inward is +y (90 deg), outward -y (270 deg).
    angle = {"forward": 0.0, "inward": 90.0, "backward": 180.0, "outward": 270.0}[direction]
    assert survives_push(base, PushTrial(angle, phase=0.5), PUSHES_DV_MPS[direction], "mechanical")
