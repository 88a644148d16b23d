"""A robot from one MJCF file, as a MuJoCo model and a pinocchio model.

Joints are matched by name, never by index. The free joint's conventions differ
(capture-point note, mujoco-loop note):

- quaternion: MuJoCo ``qpos[3:7]`` is (w, x, y, z), pinocchio ``q[3:7]`` is (x, y, z, w);
- velocity: MuJoCo ``qvel[0:3]`` is the base's linear velocity in the world frame and
  ``qvel[3:6]`` its angular velocity in the base frame; pinocchio's free-flyer ``v`` has
  both in the base frame, so ``v[0:3] = R^T qvel[0:3]``.
"""

from __future__ import annotations

import mujoco
import numpy as np
import pinocchio as pin

from mpc.errors import MpcError


class MultibodyRobot:
    """The MuJoCo and pinocchio models of one robot and the maps between their states.

    Args:
        mj_model: the MuJoCo model, one free joint (the floating base) and hinge joints.
        pin_model: the pinocchio model of the same MJCF file (free-flyer root).
        name: the robot's name, for messages.
    """

    def __init__(self, mj_model: mujoco.MjModel, pin_model: pin.Model, name: str) -> None:
        self.name = name
        self.mj_model = mj_model
        self.pin_model = pin_model
        self.pin_data = self.pin_model.createData()
        mj, pm = self.mj_model, self.pin_model
        free = [j for j in range(mj.njnt) if mj.jnt_type[j] == mujoco.mjtJoint.mjJNT_FREE]
        if len(free) != 1:
            raise MpcError(f"{name}: expected one free joint, found {len(free)}")
        self._free_qadr = int(mj.jnt_qposadr[free[0]])
        self._free_vadr = int(mj.jnt_dofadr[free[0]])
        self.joint_names: list[str] = []
        q_mj, q_pin, v_mj, v_pin = [], [], [], []
        for j in range(mj.njnt):
            if j == free[0]:
                continue
            jname = mujoco.mj_id2name(mj, mujoco.mjtObj.mjOBJ_JOINT, j)
            if not pm.existJointName(jname):
                raise MpcError(f"{name}: joint {jname!r} is not in the pinocchio model")
            pj = pm.joints[pm.getJointId(jname)]
            if pj.nq != 1 or pj.nv != 1:
                raise MpcError(f"{name}: joint {jname!r} is not a single hinge in pinocchio")
            self.joint_names.append(jname)
            q_mj.append(int(mj.jnt_qposadr[j]))
            q_pin.append(pj.idx_q)
            v_mj.append(int(mj.jnt_dofadr[j]))
            v_pin.append(pj.idx_v)
        self._q_mj, self._q_pin = np.array(q_mj), np.array(q_pin)
        self._v_mj, self._v_pin = np.array(v_mj), np.array(v_pin)
        self.total_mass_kg = float(sum(i.mass for i in pm.inertias))

    @property
    def free_vadr(self) -> int:
        """Where MuJoCo's ``qvel`` holds the free joint's world-frame linear velocity."""
        return self._free_vadr

    # -- state conversion ---------------------------------------------------------------
    def pin_q(self, qpos: np.ndarray) -> np.ndarray:
        """pinocchio configuration from MuJoCo ``qpos``."""
        q = np.empty(self.pin_model.nq)
        a = self._free_qadr
        q[0:3] = qpos[a : a + 3]
        w, x, y, z = qpos[a + 3 : a + 7]
        q[3:7] = (x, y, z, w)
        q[self._q_pin] = qpos[self._q_mj]
        return q

    def pin_v(self, qpos: np.ndarray, qvel: np.ndarray) -> np.ndarray:
        """pinocchio velocity from MuJoCo ``qpos, qvel`` (base linear velocity to the base
        frame)."""
        v = np.empty(self.pin_model.nv)
        a, b = self._free_qadr, self._free_vadr
        rot = np.empty(9)
        mujoco.mju_quat2Mat(rot, qpos[a + 3 : a + 7])
        v[0:3] = rot.reshape(3, 3).T @ qvel[b : b + 3]
        v[3:6] = qvel[b + 3 : b + 6]
        v[self._v_pin] = qvel[self._v_mj]
        return v

    def frame_pose(self, q_pin: np.ndarray, frame: str) -> pin.SE3:
        """World pose of a pinocchio frame (a MuJoCo body or site name) at ``q_pin``."""
        pm = self.pin_model
        if not pm.existFrame(frame):
            raise MpcError(f"{self.name}: no frame {frame!r}")
        fid = pm.getFrameId(frame)
        pin.framesForwardKinematics(pm, self.pin_data, q_pin)
        return self.pin_data.oMf[fid]
