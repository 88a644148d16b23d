"""The IMU's position and velocity in the world from its accelerometer and the stance
feet's kinematics: the linear Kalman filter of MIT Cheetah 3 (Bledt et al., IROS 2018),
with the feet's positions in its state.

State ``x = [p (3), v (3), f_1 (3), ..., f_n (3)]`` [m, m/s, world]: the IMU's position
and velocity and each foot's position. Prediction: ``p += v dt + a dt^2/2``, ``v += a
dt`` with ``a = R a_imu + g``; a foot stays where it is (a stance foot nearly, a swing
foot with a large variance, so the first stance reading sets it). Each stance foot gives
two readings: its position relative to the IMU, ``f_i - p = R r_i`` (kinematics), and,
the foot being still, the IMU's velocity ``v = -R (w x r_i + J_i qd)``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from mpc.errors import ConfigError


@dataclass(frozen=True)
class LegOdometryNoise:
    """Standard deviations of the filter's process and readings.

    Attributes:
        accel_mps2: the accelerometer's error as the filter integrates it [m/s^2].
        position_mps: the IMU position's own random walk [m/s^0.5].
        stance_foot_mps: a stance foot's slip allowance [m/s^0.5].
        swing_foot_mps: a swing foot's random walk [m/s^0.5] (large: it moves).
        kinematics_m: error of a foot's position from the joint encoders [m].
        foot_velocity_mps: error of the velocity a stance foot gives [m/s] (encoder
            velocity noise, impacts, rolling soles).
    """

    # 0.2: on 10 s unpushed walks (`mpc run NAME --set duration_s=10 --set pushes=[]
    # --set simulator.state=estimated`) 0.5 gave the biped 3.3 cm/s of velocity error
    # (its soles pivot on their edges, so a "still" foot's origin moves), 0.2 2.1, 0.1 1.6;
    # the quadruped 0.8 -> 0.5, G1 0.6 -> 0.55 cm/s at 0.2.
    accel_mps2: float = 0.2
    position_mps: float = 0.002
    stance_foot_mps: float = 0.002
    swing_foot_mps: float = 10.0
    kinematics_m: float = 0.003
    foot_velocity_mps: float = 0.05
    # Error of a stance foot's height where the ground's height is known (footholds known
    # in the world; a soft contact's sinking) [m]
    ground_height_m: float = 0.003
    # A stance foot whose velocity reading is this many standard deviations from the
    # estimate is taken to slip and skipped for the tick [-].
    slip_gate_sigma: float = 5.0

    def validate(self) -> None:
        for name, value in vars(self).items():
            if not (math.isfinite(value) and value > 0.0):
                raise ConfigError(f"must be a finite number > 0, got {value}", field=name)


class LegOdometryFilter:
    """A linear Kalman filter on the IMU's position and velocity and the feet's positions.

    Args:
        p_world_m: the IMU's initial position (3,) [m].
        feet_world_m: each foot's initial position (n, 3) [m].
        noise: the filter's noise model.
        gravity_world_mps2: gravity (3,) [m/s^2, world] (default: 9.81 down).
    """

    def __init__(
        self,
        p_world_m: np.ndarray,
        feet_world_m: np.ndarray,
        noise: LegOdometryNoise | None = None,
        gravity_world_mps2: np.ndarray | None = None,
    ) -> None:
        self.noise = noise or LegOdometryNoise()
        self.noise.validate()
        feet = np.asarray(feet_world_m, dtype=float).reshape(-1, 3)
        self.n_feet = len(feet)
        self.x = np.concatenate([np.asarray(p_world_m, float), np.zeros(3), feet.ravel()])
        n = self.x.size
        self.P = np.eye(n) * 1e-6
        self._g = (
            np.array([0.0, 0.0, -9.81])
            if gravity_world_mps2 is None
            else np.asarray(gravity_world_mps2, dtype=float)
        )
        self._eye = np.eye(n)
        self._h_cache: dict[tuple[tuple[int, ...], bool], np.ndarray] = {}
        self._q_cache: dict[tuple[float, float, bytes], np.ndarray] = {}

    @property
    def gravity_world_mps2(self) -> np.ndarray:
        return self._g

    @property
    def p_world_m(self) -> np.ndarray:
        return self.x[0:3]

    @property
    def v_world_mps(self) -> np.ndarray:
        return self.x[3:6]

    def foot_world_m(self, i: int) -> np.ndarray:
        return self.x[6 + 3 * i : 9 + 3 * i]

    def _readings(self, feet: tuple[int, ...], heights: bool) -> np.ndarray:
        """The reading matrix for these stance feet (kept per set of feet)."""
        H = self._h_cache.get((feet, heights))
        if H is None:
            n = len(feet)
            H = np.zeros((6 * n + (n if heights else 0), self.x.size))
            for k, i in enumerate(feet):
                H[6 * k : 6 * k + 3, 0:3] = -np.eye(3)
                H[6 * k : 6 * k + 3, 6 + 3 * i : 9 + 3 * i] = np.eye(3)
                H[6 * k + 3 : 6 * k + 6, 3:6] = np.eye(3)
                if heights:
                    H[6 * n + k, 8 + 3 * i] = 1.0
            self._h_cache[(feet, heights)] = H
        return H

    def predict(
        self,
        accel_world_mps2: np.ndarray,
        dt_s: float,
        stance: np.ndarray,
        roll_world_mps: np.ndarray | None = None,
        accel_scale: float = 1.0,
    ) -> None:
        """Advance by ``dt_s`` [s] with the IMU's specific force rotated to the world
        (``R a_imu``, (3,) [m/s^2]); ``stance`` (n,) bool marks the feet on the ground;
        ``roll_world_mps`` (n, 3), where given, is how fast each stance foot's point rolls
        over the ground [m/s, world] (a point foot's centre as the foot turns);
        ``accel_scale`` widens the acceleration's deviation (no accelerometer: the legs'
        velocity readings then carry the velocity)."""
        nz = self.noise
        a = np.asarray(accel_world_mps2, dtype=float) + self._g
        x = self.x
        x[0:3] += x[3:6] * dt_s + 0.5 * a * dt_s * dt_s
        x[3:6] += a * dt_s
        if roll_world_mps is not None:
            moving = np.asarray(stance, dtype=bool)
            feet = x[6:].reshape(-1, 3)
            feet[moving] += roll_world_mps[moving] * dt_s
        P = self.P
        # F = I with F[p, v] = dt I: P <- F P F^T, written out (the filter runs every tick).
        P[0:3, :] += dt_s * P[3:6, :]
        P[:, 0:3] += dt_s * P[:, 3:6]
        key = (dt_s, accel_scale, stance.tobytes())
        q = self._q_cache.get(key)
        if q is None:
            q = np.empty(self.x.size)
            q[0:3] = nz.position_mps**2 * dt_s
            q[3:6] = (accel_scale * nz.accel_mps2 * dt_s) ** 2
            for i in range(self.n_feet):
                sd = nz.stance_foot_mps if stance[i] else nz.swing_foot_mps
                q[6 + 3 * i : 9 + 3 * i] = sd * sd * dt_s
            if len(self._q_cache) < 64:  # a fixed tick gives a few keys; jitter, many
                self._q_cache[key] = q
        P.flat[:: self.x.size + 1] += q

    def correct(
        self,
        rel_world_m: np.ndarray,
        vel_world_mps: np.ndarray,
        stance: np.ndarray,
        velocity_scale: np.ndarray | None = None,
        ground_z_world_m: np.ndarray | None = None,
    ) -> int:
        """Readings of the stance feet: ``rel_world_m`` (n, 3) each foot's position
        relative to the IMU [m, world], ``vel_world_mps`` (n, 3) the IMU velocity each
        implies [m/s, world]; feet not in ``stance`` are skipped. ``velocity_scale`` (n,)
        widens a foot's velocity reading's deviation (a landing foot's is not yet still).

        A foot whose velocity reading is further than ``slip_gate_sigma`` deviations from
        the estimate (the filter's own velocity variance and the reading's) slips: it is
        skipped this tick. Returns how many feet were skipped so.

        ``ground_z_world_m`` (n,), where given, is the height [m, world] each stance foot's
        frame stands at (the ground's known height): a third reading per foot, which keeps
        the height from drifting as the feet sink into the ground step after step."""
        nz = self.noise
        scale = np.ones(self.n_feet) if velocity_scale is None else np.asarray(velocity_scale)
        # The slip gate: each stance foot's velocity reading against the estimate.
        var_v = self.P[[3, 4, 5], [3, 4, 5]]
        sd = np.sqrt(var_v[None, :] + (scale[:, None] * nz.foot_velocity_mps) ** 2)
        off = np.abs(vel_world_mps - self.x[3:6]) > nz.slip_gate_sigma * sd
        slips = stance & off.any(axis=1)
        for i in np.flatnonzero(slips):
            # Where a slipping foot ends up is new: its next reading sets it.
            block = np.arange(6 + 3 * i, 9 + 3 * i)
            self.P[block, block] += nz.kinematics_m**2 * 1e4
        feet = tuple(int(i) for i in np.flatnonzero(stance & ~slips))
        slipped = int(slips.sum())
        if not feet:
            return slipped
        heights = ground_z_world_m is not None
        H = self._readings(feet, heights)
        idx = list(feet)
        # Per foot: [position relative to the IMU (3), IMU velocity (3)], then the heights.
        y = np.concatenate((rel_world_m[idx], vel_world_mps[idx]), axis=1).ravel()
        var_vel = (scale[idx] * nz.foot_velocity_mps) ** 2
        r = np.concatenate(
            (np.full((len(idx), 3), nz.kinematics_m**2), np.repeat(var_vel[:, None], 3, axis=1)),
            axis=1,
        ).ravel()
        if heights:
            y = np.concatenate((y, np.asarray(ground_z_world_m)[idx]))
            r = np.concatenate((r, np.full(len(idx), nz.ground_height_m**2)))
        P = self.P
        PHt = P @ H.T
        S = H @ PHt
        S.flat[:: S.shape[0] + 1] += r
        K = np.linalg.solve(S, PHt.T).T
        self.x = self.x + K @ (y - H @ self.x)
        # P - K H P, symmetrised (the Joseph form's two more products cost more than its
        # rounding saves at this size and precision).
        P = P - K @ PHt.T
        self.P = 0.5 * (P + P.T)
        return slipped
