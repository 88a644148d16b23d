"""The estimate's error bookkeeping against known offsets: the truth gives zero; a base
shifted by d gives a CP and position error of |d| and none relative to the feet when the
feet shift with it; a turned estimate gives its angle."""

import math

import mujoco
import numpy as np
import pinocchio as pin
import pytest

from mpc.robots.robot import load_robot
from mpc.sim.estimate_errors import EstimateErrors

OMEGA = 3.5  # [1/s]


@pytest.fixture(scope="module")
def biped():
    mb = load_robot("biped").multibody()
    d = mujoco.MjData(mb.mj_model)
    d.qpos[2] = 0.9
    d.qvel[0] = 0.3  # walking forward
    mujoco.mj_forward(mb.mj_model, d)
    q, v = mb.pin_q(d.qpos), mb.pin_v(d.qpos, d.qvel)
    pin.centerOfMass(mb.pin_model, mb.pin_data, q, v)
    com, vcom = mb.pin_data.com[0].copy(), mb.pin_data.vcom[0].copy()
    feet = np.array([[0.0, 0.1, 0.0], [0.0, -0.1, 0.0]])
    return mb, d, q, v, com, vcom, feet


def test_the_truth_has_no_error(biped) -> None:
    mb, d, q, v, com, vcom, feet = biped
    err = EstimateErrors(mb, mb.mj_model.body("pelvis").id, OMEGA)
    err.add(d, q, v, com, vcom, feet, feet)
    out = err.summary()
    assert out["samples"] == 1
    for key in ("cp_rms_m", "cp_to_feet_rms_m", "base_vel_rms_mps", "orientation_rms_rad"):
        assert out[key] == pytest.approx(0.0, abs=1e-9), key


def test_a_shifted_estimate_drifts_in_the_world_not_against_its_feet(biped) -> None:
    mb, d, q, v, com, vcom, feet = biped
    shift = np.array([0.03, -0.04, 0.0])
    q_est = q.copy()
    q_est[0:3] += shift
    err = EstimateErrors(mb, mb.mj_model.body("pelvis").id, OMEGA)
    err.add(d, q_est, v, com + shift, vcom, feet + shift, feet)
    out = err.summary()
    assert out["cp_rms_m"] == pytest.approx(0.05)
    assert out["position_drift_m"] == pytest.approx(0.05)
    assert out["cp_to_feet_rms_m"] == pytest.approx(0.0, abs=1e-12)


def test_a_turned_estimate_reports_its_angle(biped) -> None:
    mb, d, q, v, com, vcom, feet = biped
    q_est = q.copy()
    turn = pin.Quaternion(pin.exp3(np.array([0.0, 0.02, 0.0])))  # 20 mrad of pitch
    base = pin.Quaternion(q[6], q[3], q[4], q[5])
    q_est[3:7] = (base * turn).coeffs()
    err = EstimateErrors(mb, mb.mj_model.body("pelvis").id, OMEGA)
    err.add(d, q_est, v, com, vcom, feet, feet)
    assert err.summary()["orientation_rms_rad"] == pytest.approx(0.02, rel=1e-6)
    assert math.isfinite(err.summary()["base_vel_rms_mps"])
