"""A robot's sensors as its description gives them (``sensors:`` in the robot's YAML):
where the IMU sits and how noisy it and the joint encoders are. The MuJoCo robot makes
its readings with these; the estimator is told the IMU's place."""

from __future__ import annotations

from dataclasses import dataclass

from mpc.config.ranges import bounded, bounded_items, check_ranges
from mpc.errors import ConfigError


@dataclass
class SensorsDescription:
    """The IMU and the joint encoders (per reading: the MuJoCo robot reads them at the
    whole-body control rate).

    The defaults are a mid-range MEMS IMU and 14-bit-class encoders; the registered robots
    give their own (the robot YAMLs say where the values come from).
    """

    # The IMU is fixed to the base body at this point of the base frame [m] (its axes the
    # base's)
    imu_pos_base_m: list[float] = bounded_items(-1.0, 1.0, default=lambda: [0.0, 0.0, 0.0])
    # White noise on each gyro axis per reading [rad/s]
    gyro_noise_std_radps: float = bounded(5e-4, 0.0, 0.1)
    # A constant gyro bias on each axis, the same every run (what calibration left) [rad/s]
    gyro_bias_radps: list[float] = bounded_items(-0.1, 0.1, default=lambda: [0.0, 0.0, 0.0])
    # White noise on each accelerometer axis per reading [m/s^2]
    accel_noise_std_mps2: float = bounded(0.01, 0.0, 2.0)
    # An encoder's step [rad] (0: continuous)
    encoder_resolution_rad: float = bounded(4e-4, 0.0, 0.01)
    # White noise on each joint velocity reading [rad/s] (a differentiated encoder's)
    joint_vel_noise_std_radps: float = bounded(0.02, 0.0, 2.0)

    def validate(self) -> None:
        check_ranges(self)
        for name in ("imu_pos_base_m", "gyro_bias_radps"):
            if len(getattr(self, name)) != 3:
                raise ConfigError(
                    f"must be 3 numbers (x, y, z), got {getattr(self, name)}", field=name
                )
