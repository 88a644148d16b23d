"""The base's orientation from an IMU: gyro integration with the accelerometer's gravity
direction pulling roll and pitch back (a Mahony complementary filter: Mahony, Hamel and
Pflimlin, IEEE TAC 2008), and the gyro's bias on roll and pitch learnt by its integral
term. Yaw has no reference here: its drift is the gyro's yaw bias over time.

Frames: ``rot_world`` maps IMU-frame vectors to the world frame (z up).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from mpc.errors import ConfigError

# Gravity's magnitude that the accelerometer's reading is compared with [m/s^2].
STANDARD_GRAVITY_MPS2 = 9.80665


def exp_so3(phi: np.ndarray) -> np.ndarray:
    """The rotation matrix of rotation vector ``phi`` (3,) [rad] (Rodrigues' formula),
    written out in floats (it runs every tick)."""
    x, y, z = float(phi[0]), float(phi[1]), float(phi[2])
    angle2 = x * x + y * y + z * z
    if angle2 < 1e-18:
        a, b = 1.0, 0.5
    else:
        angle = math.sqrt(angle2)
        a, b = math.sin(angle) / angle, (1.0 - math.cos(angle)) / angle2
    # I + a K + b K^2, K the skew matrix of phi (K^2 = phi phi^T - |phi|^2 I).
    return np.array(
        [
            [1.0 - b * (y * y + z * z), -a * z + b * x * y, a * y + b * x * z],
            [a * z + b * x * y, 1.0 - b * (x * x + z * z), -a * x + b * y * z],
            [-a * y + b * x * z, a * x + b * y * z, 1.0 - b * (x * x + y * y)],
        ]
    )


def orthonormalize(rot: np.ndarray) -> np.ndarray:
    """The rotation nearest ``rot`` (integration's rounding drifts it off the group)."""
    u, _, vt = np.linalg.svd(rot)
    out = u @ vt
    if np.linalg.det(out) < 0.0:
        u[:, -1] *= -1.0
        out = u @ vt
    return out


@dataclass(frozen=True)
class AttitudeGains:
    """The filter's gains.

    Attributes:
        kp_radps: how fast the gravity direction corrects roll and pitch [rad/s per unit
            error] (time constant about 1/kp).
        ki_radps2: how fast the gyro's roll and pitch bias is learnt [rad/s^2 per unit
            error].
        accel_trust_mps2: the accelerometer corrects only while its reading is this close
            to gravity's magnitude [m/s^2] (a footfall's jolt says nothing of the tilt).
    """

    # Slow: a walking body's own acceleration tilts the accelerometer's "up" too. On the
    # MuJoCo biped's 60 s walk (`mpc run walk --set duration_s=60 --set pushes=[] --set
    # gait.stop_s=null --set simulator.state=estimated`) the orientation's error was 18.7
    # mrad RMS at kp = 0.02, 6.7 at 0.005, 0.6 with the gyro alone (MuJoCo's gyro has no
    # bias). A bias left by calibration, over kp, is the tilt held until the integral
    # learns it (in about kp/ki = 100 s).
    kp_radps: float = 0.005
    ki_radps2: float = 5e-5
    # Wide: a narrow gate rectifies the walk's accelerations (it drops the footfalls'
    # jolts but keeps the dips between them): on G1's walk a 2 m/s^2 gate left 11 mrad of
    # pitch error after 9 s, none (100) 2.3 mrad.
    accel_trust_mps2: float = 10.0

    def validate(self) -> None:
        for name in ("kp_radps", "ki_radps2", "accel_trust_mps2"):
            value = getattr(self, name)
            if not (math.isfinite(value) and value >= 0.0):
                raise ConfigError(f"must be a finite number >= 0, got {value}", field=name)


class AttitudeFilter:
    """Orientation of the IMU frame in the world from gyro and accelerometer readings.

    Args:
        rot_world: the initial orientation (3, 3) (the robot starts knowing its pose).
        gains: the filter's gains.
    """

    def __init__(self, rot_world: np.ndarray, gains: AttitudeGains | None = None) -> None:
        self.gains = gains or AttitudeGains()
        self.gains.validate()
        self.rot_world = orthonormalize(np.asarray(rot_world, dtype=float))
        self.gyro_bias_radps = np.zeros(3)
        self._steps = 0

    def update(self, gyro_radps: np.ndarray, accel_mps2: np.ndarray, dt_s: float) -> np.ndarray:
        """Advance by ``dt_s`` [s] with one gyro [rad/s] and accelerometer [m/s^2] reading
        (IMU frame); returns the bias-corrected angular velocity [rad/s, IMU frame]."""
        g = self.gains
        omega = np.asarray(gyro_radps, dtype=float) - self.gyro_bias_radps
        ax, ay, az = float(accel_mps2[0]), float(accel_mps2[1]), float(accel_mps2[2])
        norm = math.sqrt(ax * ax + ay * ay + az * az)
        turn = omega
        if abs(norm - STANDARD_GRAVITY_MPS2) < g.accel_trust_mps2 and norm > 0.0:
            ax, ay, az = ax / norm, ay / norm, az / norm
            ux, uy, uz = self.rot_world[2]  # the world's z axis in the IMU frame
            # measured up x believed up
            error = np.array([ay * uz - az * uy, az * ux - ax * uz, ax * uy - ay * ux])
            turn = omega + g.kp_radps * error
            self.gyro_bias_radps -= (g.ki_radps2 * dt_s) * error
        self.rot_world = self.rot_world @ exp_so3(turn * dt_s)
        self._steps += 1
        if self._steps % 100 == 0:
            self.rot_world = orthonormalize(self.rot_world)
        return omega
