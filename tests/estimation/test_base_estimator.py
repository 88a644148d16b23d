"""The floating-base estimator against a known motion (tests/estimation/synthetic.py):
noise-free readings give back the motion; noisy ones within bounds that follow from the
noise; a gyro bias on roll and pitch is learnt; a slipping stance foot is detected and
does not carry the estimate with it; readings that are not numbers are skipped."""

from __future__ import annotations

import math

import numpy as np
import pinocchio as pin
import pytest

from mpc.estimation.base_estimator import BaseEstimator
from tests.estimation.synthetic import FOOT_FRAMES, IMU, JOINTS, Motion, model

RATE_HZ = 500.0


def run(
    motion: Motion,
    duration_s: float,
    rng=None,
    gyro_bias=None,
    gyro_sd=0.0,
    accel_sd=0.0,
    enc_sd=0.0,
    vel_sd=0.0,
    corrupt=None,
    gains=None,
):
    est = BaseEstimator(model(), JOINTS, FOOT_FRAMES, IMU, motion.q0(), motion.v0(), gains=gains)
    errs = {"v": [], "p": [], "rot": [], "tilt": []}
    n = round(duration_s * RATE_HZ)
    for k in range(1, n + 1):
        t = k / RATE_HZ
        f = motion.frame(t)
        if gyro_bias is not None:
            f.gyro_radps = f.gyro_radps + gyro_bias
        if rng is not None:
            f.gyro_radps = f.gyro_radps + rng.normal(0, gyro_sd, 3)
            f.accel_mps2 = f.accel_mps2 + rng.normal(0, accel_sd, 3)
            f.joint_pos_rad = f.joint_pos_rad + rng.normal(0, enc_sd, 6)
            f.joint_vel_radps = f.joint_vel_radps + rng.normal(0, vel_sd, 6)
        if corrupt is not None:
            corrupt(k, f)
        est.update(f, motion.stance(t))
        p, v, rot = motion.truth(t)
        rot_est = pin.Quaternion(est.q[6], *est.q[3:6]).toRotationMatrix()
        errs["v"].append(np.linalg.norm(rot_est @ est.v[0:3] - v))
        errs["p"].append(np.linalg.norm(est.q[0:3] - p))
        errs["rot"].append(np.linalg.norm(pin.log3(rot.T @ rot_est)))
        up, up_est = rot[2, :], rot_est[2, :]  # the world's z axis in the base frame
        errs["tilt"].append(math.acos(min(1.0, float(up @ up_est))))
    return est, {k: np.array(e) for k, e in errs.items()}


def test_noise_free_readings_give_back_the_motion() -> None:
    _, e = run(Motion(), 4.0)
    # The walk's own accelerations tilt the accelerometer's "up" (gain 0.1 rad/s): 2.5 mrad
    # of tilt; with that gain at 0 the errors are 0.4 mm/s, 0.7 mm, 0.6 mrad.
    assert e["v"].max() < 4e-3  # [m/s]
    assert e["p"].max() < 2e-3  # [m]
    assert e["rot"].max() < 4e-3  # [rad]


def test_noisy_readings_stay_within_bounds() -> None:
    rng = np.random.default_rng(0)
    # Menagerie G1's gyro and accelerometer noise; 12-bit-class encoders.
    _, e = run(Motion(), 8.0, rng, gyro_sd=5e-4, accel_sd=0.01, enc_sd=2e-4, vel_sd=0.02)
    assert math.sqrt(np.mean(e["v"] ** 2)) < 0.02
    assert e["v"].max() < 0.06
    assert e["p"][-1] < 0.02  # drift after 8 s of walking [m]
    assert e["rot"].max() < 0.01
    assert e["tilt"].max() < 0.005


def test_roll_and_pitch_gyro_bias_is_learnt() -> None:
    """Faster gains than the default (the default learns it in minutes); the part of the bias along
    gravity, yaw's, is not observable and is not asked for."""
    from mpc.estimation.attitude import AttitudeGains

    bias = np.array([0.01, -0.008, 0.0])  # [rad/s, IMU frame]
    # A still base's readings repeat bit for bit without noise (read as a frozen IMU).
    est, e = run(
        Motion(stepping=False, sway=0.0),
        12.0,
        np.random.default_rng(1),
        gyro_bias=bias,
        gyro_sd=1e-5,
        accel_sd=1e-4,
        gains=AttitudeGains(kp_radps=1.0, ki_radps2=0.5),
    )
    assert np.allclose(est.gyro_bias_radps[:2], bias[:2], atol=1e-3)
    assert e["tilt"][-1] < 2e-3  # roll and pitch held by gravity


def test_unlearnt_bias_fails_without_gravity_correction() -> None:
    """The check above can fail: with the accelerometer ignored the bias tilts the base."""
    from mpc.estimation.attitude import AttitudeGains

    motion = Motion(stepping=False, sway=0.0)
    est = BaseEstimator(
        model(),
        JOINTS,
        FOOT_FRAMES,
        IMU,
        motion.q0(),
        motion.v0(),
        gains=AttitudeGains(kp_radps=0.0, ki_radps2=0.0),
    )
    for k in range(1, 5001):
        f = motion.frame(k / RATE_HZ)
        f.gyro_radps = f.gyro_radps + np.array([0.01, 0.0, 0.0]) + 1e-9 * k  # not frozen
        est.update(f, motion.stance(k / RATE_HZ))
    _, _, rot = motion.truth(10.0)
    rot_est = pin.Quaternion(est.q[6], *est.q[3:6]).toRotationMatrix()
    assert np.linalg.norm(pin.log3(rot.T @ rot_est)) > 0.05


def test_a_slipping_stance_foot_is_detected_and_tolerated() -> None:
    slip = (1, np.array([0.4, 0.0, 0.0]), 2.0, 2.3)  # right foot slides 12 cm in double support
    est, e = run(Motion(stepping=False, slip=slip), 4.0)
    assert est.stats.slip_rejections > 0
    assert e["v"].max() < 0.1  # against the 0.4 m/s slip (a blind mean would give 0.2)
    assert e["p"][-1] < 0.02


@pytest.mark.parametrize("bad", [np.nan, np.inf])
def test_frames_that_are_not_numbers_are_skipped(bad: float) -> None:
    def corrupt(k, f):
        if 500 <= k < 520:
            f.gyro_radps = np.full(3, bad)

    est, e = run(Motion(), 2.0, corrupt=corrupt)
    assert est.stats.rejected_frames == 20
    assert np.isfinite(est.q).all() and np.isfinite(est.v).all()
    assert e["v"].max() < 0.02


def test_out_of_range_imu_readings_are_skipped() -> None:
    def corrupt(k, f):
        if 500 <= k < 510:
            f.accel_mps2 = np.array([0.0, 0.0, 400.0])  # past a 16 g full scale

    est, e = run(Motion(), 2.0, corrupt=corrupt)
    assert est.stats.out_of_range_frames == 10
    assert e["v"].max() < 0.02


def frozen_imu(k: int, f, held: dict, live: bool) -> None:
    """The IMU's reading of frame 500 repeated for 1 s (``live``: with a change of 1e-9
    per frame, so it is not seen as a repeat)."""
    if k == 500:
        held["gyro"], held["accel"] = f.gyro_radps.copy(), f.accel_mps2.copy()
    if 500 <= k < 1000:
        f.gyro_radps = held["gyro"] + (1e-9 * k if live else 0.0)
        f.accel_mps2 = held["accel"] + (1e-9 * k if live else 0.0)


def test_a_frozen_imu_is_noticed_and_the_legs_carry_the_estimate() -> None:
    est, e = run(Motion(), 3.0, corrupt=lambda k, f, h={}: frozen_imu(k, f, h, live=False))
    assert est.stats.frozen_imu_frames == 498  # from the third repeat on
    # Measured: 0.17 m/s and 0.088 rad (the last angular velocity integrated for 1 s of a
    # swaying, turning base: the legs' readings are turned by that error); taken as live,
    # 0.25 m/s and the same rotation.
    assert e["v"].max() < 0.2
    assert e["rot"].max() < 0.1
    # The same readings taken as live: the held acceleration is integrated.
    live_est, live = run(Motion(), 3.0, corrupt=lambda k, f, h={}: frozen_imu(k, f, h, live=True))
    assert live_est.stats.frozen_imu_frames == 0
    assert e["v"].max() < 0.8 * live["v"].max()


def test_a_gap_in_the_frames_is_counted_and_predicted_across() -> None:
    motion = Motion()
    est = BaseEstimator(model(), JOINTS, FOOT_FRAMES, IMU, motion.q0(), motion.v0())
    for k in range(1, 1001):
        if 400 <= k < 420:  # 40 ms of frames never arrive
            continue
        t = k / RATE_HZ
        est.update(motion.frame(t), motion.stance(t))
    assert est.stats.late_frames == 1
    _, v, _ = motion.truth(1000 / RATE_HZ)
    rot_est = pin.Quaternion(est.q[6], *est.q[3:6]).toRotationMatrix()
    assert np.linalg.norm(rot_est @ est.v[0:3] - v) < 0.02
