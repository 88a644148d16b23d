"""The floating base's configuration and velocity from a robot's sensor frames: the IMU's
orientation (:mod:`mpc.estimation.attitude`), its position and velocity from the
accelerometer and the stance feet (:mod:`mpc.estimation.leg_odometry`), the joints as
the encoders report them; pinocchio supplies the legs' kinematics.

Outputs are in pinocchio's conventions: ``q = [p_base (3, world), quat (x, y, z, w),
joints]``, ``v = [v_base (3, base frame), w_base (3, base frame), joint velocities]``.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pinocchio as pin

from mpc.errors import MpcError
from mpc.estimation.attitude import AttitudeFilter, AttitudeGains
from mpc.estimation.leg_odometry import LegOdometryFilter, LegOdometryNoise
from mpc.estimation.sensors import ImuMount, SensorFrame
from mpc.estimation.vectors import cross_rows

# A foot's velocity reading is this many times less trusted for this long after it lands
# (the impact, and a sole rolling flat). [-], [s]
LANDING_VELOCITY_SCALE = 10.0
LANDING_SETTLE_S = 0.03


# An IMU reading beyond these is not believed: a MEMS IMU's usual full scale (2000 deg/s,
# 16 g). [rad/s], [m/s^2]
GYRO_RANGE_RADPS = 35.0
ACCEL_RANGE_MPS2 = 157.0
# The IMU is taken as frozen once this many frames in a row repeat its reading bit for
# bit (noise makes a live IMU's readings differ every frame). [-]
FROZEN_IMU_FRAMES = 3
# Without an accelerometer the prediction's acceleration is this much less sure. [-]
FROZEN_ACCEL_SCALE = 20.0
# A frame this many times the usual interval after the last is counted late. [-]
LATE_FRAME_FACTOR = 2.5


@dataclass
class EstimatorStats:
    """What the estimator saw, for the run's summary."""

    updates: int = 0
    rejected_frames: int = 0  # a reading not a number: the frame skipped, the estimate held
    out_of_range_frames: int = 0  # an IMU reading past its full scale: skipped likewise
    frozen_imu_frames: int = 0  # the IMU repeating itself: its accelerometer not used
    late_frames: int = 0  # a frame after a gap (the filter predicts across it)
    slip_rejections: int = 0  # stance-foot velocity readings skipped as slipping


class BaseEstimator:
    """Floating-base state estimate for one robot.

    Args:
        model: the robot's pinocchio model (free-flyer root; foot frames by name).
        joint_names: the order of the sensor frame's joint readings.
        foot_frames: the frame of each foot that touches the ground.
        imu: where the IMU sits on the base body.
        q0: the initial configuration (pinocchio order): the robot starts knowing its pose.
        v0: the initial velocity (pinocchio order; default: at rest).
        contact_below_m: per foot, how far below its frame the foot touches the ground
            (n,) [m]: a point foot's radius (its frame is the sphere's centre, which moves
            as the foot rolls; the contact point does not), about 0 for a sole's frame.
        noise, gains: the filters' settings.
    """

    def __init__(
        self,
        model: pin.Model,
        joint_names: list[str],
        foot_frames: tuple[str, ...],
        imu: ImuMount,
        q0: np.ndarray,
        v0: np.ndarray | None = None,
        contact_below_m: np.ndarray | None = None,
        noise: LegOdometryNoise | None = None,
        gains: AttitudeGains | None = None,
    ) -> None:
        self._model = model
        self._below = (
            np.zeros(len(foot_frames))
            if contact_below_m is None
            else np.asarray(contact_below_m, dtype=float)
        )
        self._data = model.createData()
        self._imu = imu
        missing = [f for f in foot_frames if not model.existFrame(f)]
        if missing:
            raise MpcError(f"estimator: no frame {missing[0]!r} in the pinocchio model")
        self._feet = [model.getFrameId(f) for f in foot_frames]
        self._q_legs = pin.neutral(model)
        self._v_legs = np.zeros(model.nv)
        self.foot_frames = tuple(foot_frames)
        self._iq = np.array([model.joints[model.getJointId(j)].idx_q for j in joint_names])
        self._iv = np.array([model.joints[model.getJointId(j)].idx_v for j in joint_names])
        q0 = np.asarray(q0, dtype=float)
        rot_base = pin.Quaternion(q0[6], q0[3], q0[4], q0[5]).toRotationMatrix()
        self._attitude = AttitudeFilter(rot_base @ imu.rot_base, gains)
        rel, _, _ = self._legs(q0[self._iq], np.zeros(len(joint_names)), np.zeros(3), rot_base)
        p_imu = q0[0:3] + rot_base @ imu.pos_base_m
        feet = p_imu + rel @ rot_base.T
        gravity = np.asarray(model.gravity.linear, dtype=float)
        self._odometry = LegOdometryFilter(p_imu, feet, noise, gravity)
        self.v = np.zeros(model.nv) if v0 is None else np.array(v0, dtype=float)
        w_world = rot_base @ self.v[3:6]
        self._odometry.x[3:6] = rot_base @ self.v[0:3] + cross_rows(
            w_world, rot_base @ imu.pos_base_m
        )
        self._t = None
        self._stance = np.ones(len(self._feet), dtype=bool)
        self._landed_t = np.full(len(self._feet), -np.inf)
        self.q = q0.copy()
        self._dt_usual: float | None = None
        self._last_imu: np.ndarray | None = None
        self._imu_repeats = 0
        self.stats = EstimatorStats()

    def _legs(
        self,
        joint_q: np.ndarray,
        joint_v: np.ndarray,
        omega_base: np.ndarray,
        rot_base: np.ndarray,
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """From the joints and the base's rotation ``omega_base`` [rad/s, base frame] and
        orientation, per foot (n, 3), base frame: its frame's origin relative to the IMU
        [m]; the IMU velocity a still contact point implies [m/s]; and how fast the frame's
        origin rolls over the ground [m/s] (a point foot's centre, its radius above the
        contact point, moves as the foot turns; a sole's frame does not)."""
        model, data = self._model, self._data
        q, v = self._q_legs, self._v_legs  # the base at the origin, at rest
        q[self._iq] = joint_q
        v[self._iv] = joint_v
        pin.forwardKinematics(model, data, q, v)
        n = len(self._feet)
        rel = np.empty((n, 3))
        vc = np.empty((n, 3))  # each contact point's velocity from the joints
        spin = np.empty((n, 3))  # each foot's angular velocity from the joints
        for k, fid in enumerate(self._feet):
            rel[k] = pin.updateFramePlacement(model, data, fid).translation
            twist = pin.getFrameVelocity(model, data, fid, pin.LOCAL_WORLD_ALIGNED)
            vc[k] = twist.linear
            spin[k] = twist.angular
        rel -= self._imu.pos_base_m
        d = self._below[:, None] * -rot_base[2, :]  # frame to contact point: down the world
        rc = rel + d
        vc += cross_rows(spin, d)
        roll = cross_rows(omega_base + spin, -d)
        vel = -(cross_rows(omega_base, rc) + vc)
        return rel, vel, roll

    def update(
        self, frame: SensorFrame, stance: np.ndarray, ground_z_world_m: np.ndarray | None = None
    ) -> None:
        """Fold in one sensor frame; ``stance`` (n,) bool: the feet on the ground (the
        frame's contact sensors where it has them, else the controller's schedule);
        ``ground_z_world_m`` (n,): the height each stance foot's contact point stands at,
        where the ground is known [m, world]. A frame with a reading that is not a number is
        counted and skipped (the estimate holds), as is one whose IMU reads past its full
        scale; an IMU that repeats its reading is taken as frozen: its accelerometer is not
        used until it reads again (the legs carry the velocity)."""
        stats = self.stats
        if not frame.is_finite():
            stats.rejected_frames += 1
            return
        if (
            np.abs(frame.gyro_radps).max() > GYRO_RANGE_RADPS
            or np.abs(frame.accel_mps2).max() > ACCEL_RANGE_MPS2
        ):
            stats.out_of_range_frames += 1
            return
        stance = np.asarray(stance, dtype=bool)
        t = float(frame.t_s)
        dt = 0.0 if self._t is None else max(0.0, t - self._t)
        if dt > 0.0:
            if self._dt_usual is not None and dt > LATE_FRAME_FACTOR * self._dt_usual:
                stats.late_frames += 1
            else:
                self._dt_usual = dt
        self._t = t
        self._landed_t[stance & ~self._stance] = t
        self._stance = stance
        mount = self._imu
        imu = np.concatenate((frame.gyro_radps, frame.accel_mps2))
        repeats = self._last_imu is not None and np.array_equal(imu, self._last_imu)
        self._imu_repeats = self._imu_repeats + 1 if repeats else 0
        self._last_imu = imu
        frozen = self._imu_repeats >= FROZEN_IMU_FRAMES - 1
        if frozen:
            # Its last angular velocity is still the best guess of a turn (the legs'
            # velocity readings need it); its accelerometer is not used.
            stats.frozen_imu_frames += 1
            omega_imu = self._attitude.update(frame.gyro_radps, np.zeros(3), dt)
        else:
            omega_imu = self._attitude.update(frame.gyro_radps, frame.accel_mps2, dt)
        rot_imu = self._attitude.rot_world
        rot = rot_imu @ mount.rot_base.T  # the base's orientation in the world
        omega = mount.rot_base @ omega_imu  # [rad/s, base frame]
        odo = self._odometry
        rel, vel, roll = self._legs(frame.joint_pos_rad, frame.joint_vel_radps, omega, rot)
        if dt > 0.0:
            # A frozen accelerometer says nothing: the prediction is of still motion
            # (specific force = -gravity), the legs carry the velocity.
            accel = -odo.gravity_world_mps2 if frozen else rot_imu @ frame.accel_mps2
            odo.predict(accel, dt, stance, roll @ rot.T, FROZEN_ACCEL_SCALE if frozen else 1.0)
        settling = (t - self._landed_t) < LANDING_SETTLE_S
        self.stats.slip_rejections += odo.correct(
            rel @ rot.T,
            vel @ rot.T,
            stance,
            np.where(settling, LANDING_VELOCITY_SCALE, 1.0),
            None if ground_z_world_m is None else ground_z_world_m + self._below,
        )
        lever = rot @ mount.pos_base_m
        p_base = odo.p_world_m - lever
        w = rot @ omega
        v_base = odo.v_world_mps - np.array(
            [
                w[1] * lever[2] - w[2] * lever[1],
                w[2] * lever[0] - w[0] * lever[2],
                w[0] * lever[1] - w[1] * lever[0],
            ]
        )
        q, v = self.q, self.v
        q[0:3] = p_base
        q[3:7] = pin.Quaternion(rot).coeffs()
        q[self._iq] = frame.joint_pos_rad
        v[0:3] = rot.T @ v_base
        v[3:6] = omega
        v[self._iv] = frame.joint_vel_radps
        self.stats.updates += 1

    @property
    def base_rot_world(self) -> np.ndarray:
        """The base's estimated orientation (3, 3): base-frame vectors to the world."""
        return self._attitude.rot_world @ self._imu.rot_base.T

    @property
    def gyro_bias_radps(self) -> np.ndarray:
        return self._attitude.gyro_bias_radps
