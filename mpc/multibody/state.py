"""The robot's CoM state from its measured joint state (pinocchio), not from the simulator."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pinocchio as pin

from mpc.multibody.model import MultibodyRobot


@dataclass(frozen=True)
class ComState:
    """Centre of mass of the whole robot, world frame."""

    pos_world: np.ndarray  # (3,) [m]
    vel_world: np.ndarray  # (3,) [m/s]

    def capture_point(self, w: float) -> np.ndarray:
        """Horizontal capture point ``c + c' / w`` (2,) [m] for a pendulum frequency ``w``
        [1/s]."""
        return self.pos_world[:2] + self.vel_world[:2] / w


def com_state(robot: MultibodyRobot, qpos: np.ndarray, qvel: np.ndarray) -> ComState:
    """CoM position and velocity from MuJoCo-ordered joint positions and velocities."""
    q = robot.pin_q(qpos)
    v = robot.pin_v(qpos, qvel)
    data = robot.pin_data
    pin.centerOfMass(robot.pin_model, data, q, v)
    return ComState(data.com[0].copy(), data.vcom[0].copy())
