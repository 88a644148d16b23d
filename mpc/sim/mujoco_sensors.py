"""The MuJoCo robot's sensors: an IMU (MuJoCo ``gyro`` and ``accelerometer`` sensors at a
site on the base body, added to the scene) and joint encoders (the hinge joints' state,
quantised), each with the noise and bias its description gives
(:class:`~mpc.robots.sensors.SensorsDescription`). What it reads is a
:class:`~mpc.estimation.sensors.SensorFrame`: all the controller side gets of the robot's
state.

MuJoCo computes sensors inside ``mj_step`` before it integrates, so a reading is of the
state one physics step before the joints' (at most 1 ms, as a real IMU's lag)."""

from __future__ import annotations

import mujoco
import numpy as np

from mpc.config.schema import FaultConfig
from mpc.errors import ConfigError
from mpc.estimation.sensors import ImuMount, SensorFrame
from mpc.multibody.model import MultibodyRobot
from mpc.robots.sensors import SensorsDescription

IMU_SITE = "mpc_imu"
GYRO_SENSOR = "mpc_imu_gyro"
ACCEL_SENSOR = "mpc_imu_accel"


def add_imu(spec: mujoco.MjSpec, base_body: str, sensors: SensorsDescription) -> None:
    """Put the IMU's site and its gyro and accelerometer on ``base_body`` of ``spec``."""
    spec.body(base_body).add_site(
        name=IMU_SITE, pos=list(sensors.imu_pos_base_m), size=[0.01] * 3, group=5
    )
    for name, kind in (
        (GYRO_SENSOR, mujoco.mjtSensor.mjSENS_GYRO),
        (ACCEL_SENSOR, mujoco.mjtSensor.mjSENS_ACCELEROMETER),
    ):
        spec.add_sensor(name=name, type=kind, objtype=mujoco.mjtObj.mjOBJ_SITE, objname=IMU_SITE)


def imu_mount(sensors: SensorsDescription) -> ImuMount:
    """Where the estimator is told the IMU sits (its axes the base's)."""
    return ImuMount(np.array(sensors.imu_pos_base_m, dtype=float), np.eye(3))


class MujocoSensors:
    """Reads a sensor frame from a MuJoCo robot whose scene has :func:`add_imu`'s IMU.

    Args:
        model: the compiled MuJoCo model.
        robot: the multibody robot (its joint order is the frame's).
        sensors: the noise and bias of each reading.
        seed: seeds the noise.
        faults: the scenario's faults; this reads its ``imu_bias_drift`` and
            ``stuck_encoder`` ones (a stuck encoder holds the reading it had when the
            fault began).
    """

    def __init__(
        self,
        model: mujoco.MjModel,
        robot: MultibodyRobot,
        sensors: SensorsDescription,
        seed: int = 0,
        faults: list[FaultConfig] | None = None,
    ) -> None:
        self._cfg = sensors
        faults = faults or []
        self._drift = [f for f in faults if f.kind == "imu_bias_drift"]
        self._stuck: list[tuple[FaultConfig, int]] = []
        for i, f in enumerate(faults):
            if f.kind != "stuck_encoder":
                continue
            if f.joint not in robot.joint_names:
                raise ConfigError(
                    f"no joint {f.joint!r} in {robot.name} (its joints: "
                    f"{', '.join(robot.joint_names)})",
                    field=f"faults[{i}].joint",
                )
            self._stuck.append((f, robot.joint_names.index(f.joint)))
        self._held: dict[int, float] = {}  # a stuck encoder's reading [rad]
        gyro = int(model.sensor_adr[model.sensor(GYRO_SENSOR).id])
        self._gyro = slice(gyro, gyro + 3)
        accel = int(model.sensor_adr[model.sensor(ACCEL_SENSOR).id])
        self._accel = slice(accel, accel + 3)
        self._qadr = np.array([model.jnt_qposadr[model.joint(j).id] for j in robot.joint_names])
        self._vadr = np.array([model.jnt_dofadr[model.joint(j).id] for j in robot.joint_names])
        self._rng = np.random.default_rng(seed)
        self._bias = np.array(sensors.gyro_bias_radps, dtype=float)

    def read(self, data: mujoco.MjData) -> SensorFrame:
        """This tick's readings, noise and bias added."""
        cfg, rng = self._cfg, self._rng
        gyro = data.sensordata[self._gyro] + self._bias
        accel = data.sensordata[self._accel].copy()
        q = data.qpos[self._qadr].copy()
        qd = data.qvel[self._vadr].copy()
        if cfg.gyro_noise_std_radps > 0.0:
            gyro = gyro + rng.normal(0.0, cfg.gyro_noise_std_radps, 3)
        if cfg.accel_noise_std_mps2 > 0.0:
            accel += rng.normal(0.0, cfg.accel_noise_std_mps2, 3)
        if cfg.encoder_resolution_rad > 0.0:
            q = np.round(q / cfg.encoder_resolution_rad) * cfg.encoder_resolution_rad
        if cfg.joint_vel_noise_std_radps > 0.0:
            qd += rng.normal(0.0, cfg.joint_vel_noise_std_radps, qd.size)
        t = float(data.time)
        for f in self._drift:
            if f.active(t):
                gyro = gyro + np.asarray(f.gyro_drift_radps2) * (t - f.t_s)
        for f, j in self._stuck:
            if f.active(t):
                q[j] = self._held.setdefault(j, float(q[j]))
                qd[j] = 0.0
            else:
                self._held.pop(j, None)
        return SensorFrame(t, gyro, accel, q, qd)
