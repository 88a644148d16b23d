"""What the controller derives from an estimated configuration: each foot's pose and
velocity and the whole robot's CoM, by pinocchio (world frame)."""

from __future__ import annotations

import numpy as np
import pinocchio as pin


class BodyState:
    """Feet and CoM at a configuration ``q`` and velocity ``v`` (pinocchio order).

    Args:
        model: the robot's pinocchio model.
        foot_frames: the feet's frame names.
    """

    def __init__(self, model: pin.Model, foot_frames: tuple[str, ...]) -> None:
        self._model = model
        self._data = model.createData()
        self._ids = [model.getFrameId(f) for f in foot_frames]
        n = len(foot_frames)
        self.foot_pos_world_m = np.zeros((n, 3))
        self.foot_rot_world = np.tile(np.eye(3), (n, 1, 1))
        self.foot_vel_world_mps = np.zeros((n, 3))
        self.com_world_m = np.zeros(3)
        self.com_vel_world_mps = np.zeros(3)

    def update(self, q: np.ndarray, v: np.ndarray) -> None:
        model, data = self._model, self._data
        pin.forwardKinematics(model, data, q, v)
        for k, fid in enumerate(self._ids):
            pose = pin.updateFramePlacement(model, data, fid)
            self.foot_pos_world_m[k] = pose.translation
            self.foot_rot_world[k] = pose.rotation
            self.foot_vel_world_mps[k] = pin.getFrameVelocity(
                model, data, fid, pin.LOCAL_WORLD_ALIGNED
            ).linear
        # centerOfMass after forwardKinematics with the same q, v reuses its placements.
        pin.centerOfMass(model, data, q, v, False)
        self.com_world_m[:] = data.com[0]
        self.com_vel_world_mps[:] = data.vcom[0]
