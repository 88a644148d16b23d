"""What a robot's sensors report each tick, and what its motors take: the two messages
between a robot (simulated or real) and the controller stack.

Frames: the IMU's readings are in the IMU's own frame, which is fixed to the base body
(``ImuMount``); joint readings follow the robot's joint order (the multibody model's
``joint_names``).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class ImuMount:
    """Where the IMU sits on the base body.

    Attributes:
        pos_base_m: the IMU's origin in the base frame (3,) [m].
        rot_base: the IMU frame's axes in the base frame (3, 3) (columns), identity when
            it is aligned with the base.
    """

    pos_base_m: np.ndarray
    rot_base: np.ndarray


# Read-only by convention, not frozen: built every tick (as the backend's FootState).
@dataclass(slots=True)
class SensorFrame:
    """One tick of sensor readings.

    Attributes:
        t_s: when the readings were taken [s, the robot's clock].
        gyro_radps: angular velocity (3,) [rad/s, IMU frame].
        accel_mps2: specific force (3,) [m/s^2, IMU frame]: acceleration minus gravity, so
            about (0, 0, +9.81) at rest and upright.
        joint_pos_rad: joint positions (n,) [rad], as the encoders report them.
        joint_vel_radps: joint velocities (n,) [rad/s].
        foot_contact: per foot site, whether its contact sensor reports weight; None when
            the robot has no contact sensors (the estimator then takes the controller's
            stance schedule).
        joint_torque_nm: measured joint torques (n,) [N m], None where not measured.
    """

    t_s: float
    gyro_radps: np.ndarray
    accel_mps2: np.ndarray
    joint_pos_rad: np.ndarray
    joint_vel_radps: np.ndarray
    foot_contact: dict[str, bool] | None = None
    joint_torque_nm: np.ndarray | None = None

    def is_finite(self) -> bool:
        """Whether every reading is a number (a NaN or inf reading is not used)."""
        return bool(
            np.isfinite(self.t_s)
            and np.isfinite(self.gyro_radps).all()
            and np.isfinite(self.accel_mps2).all()
            and np.isfinite(self.joint_pos_rad).all()
            and np.isfinite(self.joint_vel_radps).all()
        )


# Read-only by convention (as SensorFrame).
@dataclass(slots=True)
class JointCommand:
    """What the motors take until the next command: a feed-forward torque, and optionally
    position and velocity targets with gains (Unitree's and most robots' low-level
    interface), ``tau = tau_ff + kp (q_des - q) + kd (qd_des - qd)``.

    Attributes:
        tau_ff_nm: feed-forward torque per joint (n,) [N m].
        q_des_rad, qd_des_radps: targets (n,) [rad, rad/s]; None: torque only.
        kp_nm_per_rad, kd_nm_s_per_rad: gains (n,) [N m/rad, N m s/rad].
    """

    tau_ff_nm: np.ndarray
    q_des_rad: np.ndarray | None = None
    qd_des_radps: np.ndarray | None = None
    kp_nm_per_rad: np.ndarray | None = None
    kd_nm_s_per_rad: np.ndarray | None = None

    def torque_nm(self, q_rad: np.ndarray, qd_radps: np.ndarray) -> np.ndarray:
        """The torque the motors apply at joint state ``q_rad, qd_radps`` [N m]."""
        tau = np.array(self.tau_ff_nm, dtype=float)
        if self.q_des_rad is not None and self.kp_nm_per_rad is not None:
            tau += self.kp_nm_per_rad * (self.q_des_rad - q_rad)
        if self.qd_des_radps is not None and self.kd_nm_s_per_rad is not None:
            tau += self.kd_nm_s_per_rad * (self.qd_des_radps - qd_radps)
        return tau
