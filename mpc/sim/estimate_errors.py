"""How far the controller's state estimate is from the simulator's true state, gathered
over a run (the truth is the simulator's; the controller never sees it)."""

from __future__ import annotations

import math

import mujoco
import numpy as np
import pinocchio as pin

from mpc.multibody.model import MultibodyRobot
from mpc.multibody.state import com_state


class EstimateErrors:
    """RMS and largest errors of the CP [m], the base's velocity [m/s, world] and
    orientation [rad], and the base position's error at the end (its drift) [m].

    The CP's error is given twice: in the world (it includes the position's drift), and
    relative to the feet (the CP minus the feet's mean, estimated against true), which is
    what the controller acts on: the feet are estimated in the same drifting frame.

    Args:
        robot: the multibody robot (pinocchio gives the true CoM from the true state).
        base_body: the MuJoCo id of the floating base's body.
        omega: the pendulum frequency the CP is taken with [1/s].
    """

    def __init__(self, robot: MultibodyRobot, base_body: int, omega: float) -> None:
        self._robot, self._base, self._w = robot, base_body, omega
        self.n = 0
        self._sq = {
            "cp_m": 0.0,
            "cp_to_feet_m": 0.0,
            "base_vel_mps": 0.0,
            "orientation_rad": 0.0,
        }
        self._max = dict.fromkeys(self._sq, 0.0)
        self.position_error_m = 0.0

    def add(
        self,
        data: mujoco.MjData,
        q_est: np.ndarray,
        v_est: np.ndarray,
        com_est: np.ndarray,
        vcom_est: np.ndarray,
        feet_est_m: np.ndarray,
        feet_true_m: np.ndarray,
    ) -> None:
        """One sample: the estimate (pinocchio order, CoM, feet (n, 3) [m, world]) against
        ``data``'s true state and the feet's true positions."""
        true = com_state(self._robot, data.qpos, data.qvel)
        cp_true = true.capture_point(self._w)
        cp_est = com_est[:2] + vcom_est[:2] / self._w
        rot_est = pin.Quaternion(q_est[6], q_est[3], q_est[4], q_est[5]).toRotationMatrix()
        rot_true = data.xmat[self._base].reshape(3, 3)
        b = self._robot.free_vadr
        errors = {
            "cp_m": float(np.linalg.norm(cp_est - cp_true)),
            "cp_to_feet_m": float(
                np.linalg.norm(
                    (cp_est - feet_est_m[:, :2].mean(axis=0))
                    - (cp_true - feet_true_m[:, :2].mean(axis=0))
                )
            ),
            "base_vel_mps": float(np.linalg.norm(rot_est @ v_est[0:3] - data.qvel[b : b + 3])),
            # The rotation angle between them, from the trace of R_true^T R_est.
            "orientation_rad": math.acos(
                max(-1.0, min(1.0, 0.5 * (float(np.sum(rot_true * rot_est)) - 1.0)))
            ),
        }
        if not all(math.isfinite(e) for e in errors.values()):
            return
        for key, e in errors.items():
            self._sq[key] += e * e
            self._max[key] = max(self._max[key], e)
        self.position_error_m = float(np.linalg.norm(q_est[0:3] - data.qpos[0:3]))
        self.n += 1

    def summary(self) -> dict:
        out: dict = {"samples": self.n}
        for key, sq in self._sq.items():
            what, unit = key.rsplit("_", 1)
            out[f"{what}_rms_{unit}"] = math.sqrt(sq / self.n) if self.n else 0.0
            out[f"{what}_max_{unit}"] = self._max[key]
        out["position_drift_m"] = self.position_error_m
        return out
