"""A known motion and the sensor readings it makes: a floating base with two 3-DoF
prismatic legs (a foot's position in the base frame is its joints' values plus the hip
offset, so any foot path is exactly reachable), its base swaying and turning while the
feet step. Readings are computed from the trajectory itself (central differences of
closed forms), independent of the estimator's kinematics."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import pinocchio as pin

from mpc.estimation.attitude import STANDARD_GRAVITY_MPS2, exp_so3
from mpc.estimation.sensors import ImuMount, SensorFrame

HIPS = (np.array([0.0, 0.1, -0.1]), np.array([0.0, -0.1, -0.1]))
FOOT_FRAMES = ("foot_left", "foot_right")
JOINTS = [f"{leg}_{axis}" for leg in ("left", "right") for axis in ("x", "y", "z")]
IMU = ImuMount(np.array([0.05, 0.01, -0.08]), exp_so3(np.array([0.0, 0.02, 0.01])))
GRAVITY = np.array([0.0, 0.0, -STANDARD_GRAVITY_MPS2])
STEP_S = 0.4  # each foot's stance; a swing takes the other half
SPEED_MPS = 0.3
H = 1e-5  # central-difference step [s]


def model() -> pin.Model:
    m = pin.Model()
    m.gravity.linear = GRAVITY
    root = m.addJoint(0, pin.JointModelFreeFlyer(), pin.SE3.Identity(), "root_joint")
    m.appendBodyToJoint(root, pin.Inertia.FromBox(10.0, 0.2, 0.3, 0.3), pin.SE3.Identity())
    for hip, leg in zip(HIPS, ("left", "right"), strict=True):
        parent, place = root, pin.SE3(np.eye(3), hip)
        for axis, joint in (
            ("x", pin.JointModelPX()),
            ("y", pin.JointModelPY()),
            ("z", pin.JointModelPZ()),
        ):
            parent = m.addJoint(parent, joint, place, f"{leg}_{axis}")
            m.appendBodyToJoint(parent, pin.Inertia.FromSphere(0.5, 0.05), pin.SE3.Identity())
            place = pin.SE3.Identity()
        m.addFrame(pin.Frame(f"foot_{leg}", parent, 0, pin.SE3.Identity(), pin.FrameType.OP_FRAME))
    return m


def base_pos(t: float, sway: float = 1.0) -> np.ndarray:
    return np.array(
        [
            sway * (SPEED_MPS * t + 0.02 * math.sin(3 * t)),
            sway * 0.05 * math.sin(2 * t),
            0.7 + sway * 0.01 * math.sin(5 * t),
        ]
    )


def base_rot(t: float, sway: float = 1.0) -> np.ndarray:
    tilt = np.array([0.05 * math.sin(2 * t), 0.03 * math.sin(3 * t), 0.2 * math.sin(0.5 * t)])
    return exp_so3(sway * tilt + np.array([0.02, -0.01, 0.0]))


@dataclass
class Motion:
    """Which feet stand when, and the slip of a stance foot (world velocity, start, end)."""

    stepping: bool = True
    sway: float = 1.0  # 0: the base stands still (tilted a little)
    slip: tuple[int, np.ndarray, float, float] | None = None

    def stance(self, t: float) -> np.ndarray:
        if not self.stepping:
            return np.array([True, True])
        phase = (t % (2 * STEP_S)) / STEP_S  # left swings in [0, 0.5), right in [1, 1.5)
        return np.array([not phase < 0.5, not 1.0 <= phase < 1.5])

    def foot(self, i: int, t: float) -> np.ndarray:
        """Foot i's world position: under its hip's path, stepping ahead in its swing."""
        y = HIPS[i][1]
        if not self.stepping:
            pos = np.array([0.0, y, 0.0])
        else:
            period = 2 * STEP_S
            start = i * STEP_S  # this foot's swing starts at start + k period
            k = math.floor((t - start) / period)
            into = t - start - k * period
            # landed at the swing's end, a step of the walk's advance per period
            x0 = SPEED_MPS * (start + k * period + 0.5 * STEP_S)
            if into < 0.5 * STEP_S:  # swinging from the last place to the next
                s = into / (0.5 * STEP_S)
                blend = 0.5 - 0.5 * math.cos(math.pi * s)
                x = x0 - SPEED_MPS * period + blend * SPEED_MPS * period
                pos = np.array([x, y, 0.05 * math.sin(math.pi * s)])
            else:
                pos = np.array([x0, y, 0.0])
        if self.slip is not None and self.slip[0] == i:
            _, vel, t0, t1 = self.slip
            pos = pos + vel * (min(max(t, t0), t1) - t0)
        return pos

    def joints(self, t: float) -> np.ndarray:
        p, rot = base_pos(t, self.sway), base_rot(t, self.sway)
        return np.concatenate([rot.T @ (self.foot(i, t) - p) - HIPS[i] for i in (0, 1)])

    def truth(self, t: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Base position [m, world], velocity [m/s, world], orientation (3, 3)."""
        return (
            base_pos(t, self.sway),
            (base_pos(t + H, self.sway) - base_pos(t - H, self.sway)) / (2 * H),
            base_rot(t, self.sway),
        )

    def frame(self, t: float) -> SensorFrame:
        rot = base_rot(t, self.sway)
        omega = _vee(
            rot.T @ (base_rot(t + H, self.sway) - base_rot(t - H, self.sway)) / (2 * H)
        )  # base frame

        def imu_pos(s: float) -> np.ndarray:
            return base_pos(s, self.sway) + base_rot(s, self.sway) @ IMU.pos_base_m

        acc = (imu_pos(t + 1e-3) - 2 * imu_pos(t) + imu_pos(t - 1e-3)) / 1e-6
        rot_imu = rot @ IMU.rot_base
        return SensorFrame(
            t_s=t,
            gyro_radps=IMU.rot_base.T @ omega,
            accel_mps2=rot_imu.T @ (acc - GRAVITY),
            joint_pos_rad=self.joints(t),
            joint_vel_radps=(self.joints(t + H) - self.joints(t - H)) / (2 * H),
        )

    def v0(self) -> np.ndarray:
        _, v, rot = self.truth(0.0)
        omega = _vee(rot.T @ (base_rot(H, self.sway) - base_rot(-H, self.sway)) / (2 * H))
        qd = (self.joints(H) - self.joints(-H)) / (2 * H)
        return np.concatenate([rot.T @ v, omega, qd])

    def q0(self) -> np.ndarray:
        q = np.empty(7 + 6)
        q[0:3] = base_pos(0.0, self.sway)
        q[3:7] = pin.Quaternion(base_rot(0.0, self.sway)).coeffs()
        q[7:] = self.joints(0.0)
        return q


def _vee(skew: np.ndarray) -> np.ndarray:
    return 0.5 * np.array(
        [skew[2, 1] - skew[1, 2], skew[0, 2] - skew[2, 0], skew[1, 0] - skew[0, 1]]
    )
