"""The MuJoCo robots walk on the state estimator (``simulator.state=estimated``): the
controller sees only the IMU, the joint encoders and the feet's contact, and the
estimate's errors against the simulator's truth stay within bounds (docs/estimation.md
gives the measured figures; these bounds leave room above them)."""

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


@pytest.mark.parametrize("name", ["walk", "g1_walk", "spot_trot", "trot"])
def test_each_robot_walks_on_its_estimator(name: str) -> None:
    scenario = load_scenario(name, ESTIMATED)
    result = run_scenario(scenario)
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
    assert err["cp_rms_m"] > 0.0  # the estimate is not the truth


def test_the_oracle_records_no_estimate() -> None:
    scenario = load_scenario("walk", ["pushes=[]", "duration_s=2"])
    result = run_scenario(scenario)
    assert result.extra["state_source"] == "oracle"
    assert "estimate_error" not in result.extra
