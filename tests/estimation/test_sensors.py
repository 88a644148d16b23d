"""The messages: a joint command's torque against the PD law written out, and a sensor
frame's finiteness check."""

import math

import numpy as np
import pytest

from mpc.estimation.sensors import JointCommand, SensorFrame


def test_a_torque_only_command_gives_its_torque() -> None:
    cmd = JointCommand(np.array([1.0, -2.0]))
    np.testing.assert_array_equal(cmd.torque_nm(np.zeros(2), np.zeros(2)), [1.0, -2.0])


def test_targets_with_gains_add_the_pd_terms() -> None:
    cmd = JointCommand(
        tau_ff_nm=np.array([0.5, 0.0]),
        q_des_rad=np.array([0.2, -0.1]),
        qd_des_radps=np.array([0.0, 1.0]),
        kp_nm_per_rad=np.array([100.0, 50.0]),
        kd_nm_s_per_rad=np.array([2.0, 1.0]),
    )
    q, qd = np.array([0.1, 0.0]), np.array([0.5, 0.5])
    # joint 0: 0.5 + 100 (0.2 - 0.1) + 2 (0 - 0.5) = 9.5; joint 1: 50 (-0.1) + 1 (0.5) = -4.5
    np.testing.assert_allclose(cmd.torque_nm(q, qd), [9.5, -4.5])


@pytest.mark.parametrize("field", ["gyro_radps", "accel_mps2", "joint_pos_rad", "joint_vel_radps"])
def test_a_frame_with_a_non_number_is_not_finite(field: str) -> None:
    frame = SensorFrame(0.0, np.zeros(3), np.array([0, 0, 9.81]), np.zeros(2), np.zeros(2))
    assert frame.is_finite()
    getattr(frame, field)[0] = math.nan
    assert not frame.is_finite()
