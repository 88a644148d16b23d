"""The MuJoCo robots walk on the state estimator (``simulator.state=estimated``): the
controller sees only the IMU, the joint encoders and the feet's contact, and the
estimate's errors against the simulator's truth stay within bounds (docs/estimation.md
gives the measured figures; these bounds leave room above them)."""

import functools

import pytest

from mpc.config.loader import load_scenario
from mpc.run.runner import run_scenario
from tests.helpers import assert_clean_run

ESTIMATED = ["simulator.state=estimated", "pushes=[]", "duration_s=6"]
# Measured over 10 s (docs/estimation.md): CP to the feet RMS 2-10 mm, base velocity
# RMS 0.9-3.3 cm/s, orientation RMS 2.3-8.4 mrad.
CP_TO_FEET_RMS_M = 0.015
CP_TO_FEET_MAX_M = 0.04
BASE_VEL_RMS_MPS = 0.05
ORIENTATION_RMS_RAD = 0.02
# The base position's error after 6 s [m]: 0.3-2 cm measured; the quadrupeds drifted 9 cm
# in 6 s before a point foot's rolling was modelled (docs/estimation.md).
DRIFT_M = 0.05


@functools.cache
def unpushed_run(name: str):
    """The scenario unpushed for 6 s on the estimator (shared by the tests of a process)."""
    return run_scenario(load_scenario(name, ESTIMATED))


# The biped's unpushed run is shared with the fault tests: one worker runs them all.
SHARED_WALK = pytest.mark.xdist_group("estimated-walk")


@pytest.mark.parametrize(
    "name", [pytest.param("walk", marks=SHARED_WALK), "g1_walk", "spot_trot", "trot"]
)
def test_each_robot_walks_on_its_estimator(name: str) -> None:
    scenario = load_scenario(name, ESTIMATED)
    result = unpushed_run(name)
    assert not result.fell, result.fall_reason
    assert_clean_run(scenario, result)
    assert result.extra["state_source"] == "estimated"
    est = result.extra["estimator"]
    assert est["rejected_frames"] == 0
    assert est["updates"] >= 1990  # the whole-body rate (333 Hz on Spot, else 500) for 6 s
    err = result.extra["estimate_error"]
    assert err["cp_to_feet_rms_m"] < CP_TO_FEET_RMS_M
    assert err["cp_to_feet_max_m"] < CP_TO_FEET_MAX_M
    assert err["base_vel_rms_mps"] < BASE_VEL_RMS_MPS
    assert err["orientation_rms_rad"] < ORIENTATION_RMS_RAD
    assert err["position_drift_m"] < DRIFT_M
    assert err["cp_rms_m"] > 0.0  # the estimate is not the truth


def test_the_oracle_records_no_estimate() -> None:
    scenario = load_scenario("walk", ["pushes=[]", "duration_s=2"])
    result = run_scenario(scenario)
    assert result.extra["state_source"] == "oracle"
    assert "estimate_error" not in result.extra


def test_sensor_faults_need_the_estimator() -> None:
    from mpc.errors import ConfigError

    fault = "faults=[{kind: stuck_encoder, t_s: 1.0, joint: l_knee}]"
    with pytest.raises(ConfigError, match=r"simulator\.state: estimated"):
        load_scenario("walk", [fault])


def test_an_unknown_joint_for_a_stuck_encoder_names_the_joints() -> None:
    from mpc.errors import ConfigError

    fault = "faults=[{kind: stuck_encoder, t_s: 1.0, joint: elbow}]"
    with pytest.raises(ConfigError, match=r"faults\[0\]\.joint.*no joint 'elbow'"):
        run_scenario(load_scenario("walk", [*ESTIMATED, fault]))


@SHARED_WALK
@pytest.mark.parametrize(
    "fault",
    [
        "{kind: stuck_encoder, t_s: 2.0, duration_s: 1.0, joint: l_hip_roll}",
        "{kind: imu_bias_drift, t_s: 1.0, gyro_drift_radps2: [0.02, 0.02, 0.0]}",
    ],
)
def test_a_sensor_fault_is_read_by_the_estimator_and_the_loop_goes_on(fault: str) -> None:
    """The fault reaches the estimate (its error grows against the same run without it)
    and the loop neither raises nor writes a non-finite value (the run may fall, and
    records it)."""
    clean = unpushed_run("walk")
    faulty_scenario = load_scenario("walk", [*ESTIMATED, f"faults=[{fault}]"])
    faulty = run_scenario(faulty_scenario)
    assert_clean_run(faulty_scenario, faulty)
    assert (
        faulty.extra["estimate_error"]["base_vel_max_mps"]
        > 1.5 * clean.extra["estimate_error"]["base_vel_max_mps"]
        or faulty.extra["estimate_error"]["orientation_max_rad"]
        > 3.0 * clean.extra["estimate_error"]["orientation_max_rad"]
    )
