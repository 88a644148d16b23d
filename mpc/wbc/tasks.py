"""The whole-body QP's tasks, one small class each (as in mink's ``Task``): each gives, for
this tick, rows ``J a + drift ~= acc_des`` on the generalised accelerations ``a`` and their
weight; the QP minimises ``w |J a + drift - acc_des|^2`` summed over the tasks.

A task reads the tick's kinematics from :class:`WbcTick` (pinocchio's data after one pass
with zero acceleration, so ``drift`` is ``Jdot v``) and what to track from
:class:`~mpc.wbc.tsid.TsidTargets`. Frames: world-aligned at the frame's origin (``LWA``).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import pinocchio as pin

from mpc.lipm.model import omega
from mpc.wbc.gains import TsidGains

LWA = pin.ReferenceFrame.LOCAL_WORLD_ALIGNED


@dataclass(frozen=True)
class WbcTick:
    """One tick's state and kinematics, shared by every task."""

    model: pin.Model
    data: pin.Data  # kinematics, frame placements and drifts of this tick
    q: np.ndarray
    v: np.ndarray
    targets: object  # TsidTargets (typed loosely: tsid imports this module)
    com: np.ndarray  # (3,) [m, world]
    vcom: np.ndarray  # (3,) [m/s]
    com_drift: np.ndarray  # (3,) CoM acceleration at a = 0 [m/s^2]
    Jcom: np.ndarray  # (3, nv)


@dataclass(frozen=True)
class TaskRows:
    """``weight |J a + drift - acc_des|^2``."""

    J: np.ndarray
    drift: np.ndarray
    acc_des: np.ndarray
    weight: float


def yaw_rotation(yaw: float) -> np.ndarray:
    c, s = math.cos(yaw), math.sin(yaw)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


class ComTask:
    """CoM acceleration: horizontal from the LIPM with the commanded CoP
    (``w^2 (c - p)``), vertical a PD to the commanded height: ``com_height_m``, or over
    terrain the stance's path (:mod:`mpc.wbc.com_path`, with feed-forward)."""

    def __init__(self, gains: TsidGains) -> None:
        self.g = gains

    def rows(self, tick: WbcTick) -> TaskRows | None:
        g, tg = self.g, tick.targets
        w0 = omega(tg.com_height_m)
        acc = np.zeros(3)
        acc[:2] = w0 * w0 * (tick.com[:2] - tg.cop_world)
        if tg.com_path is None:
            z, vz, az = tg.com_height_m, 0.0, 0.0
        else:
            z, vz, az = tg.com_path.reference(tg.t_s, tick.com[:2], tick.vcom[:2], acc[:2])
        acc[2] = az + g.com_kp * (z - tick.com[2]) + g.com_kd * (vz - tick.vcom[2])
        return TaskRows(tick.Jcom, tick.com_drift, acc, g.w_com)


class OrientationTask:
    """A frame (the torso) upright at the commanded yaw: a PD on its rotation error."""

    def __init__(self, frame_id: int, gains: TsidGains) -> None:
        self.frame_id, self.g = frame_id, gains

    def rows(self, tick: WbcTick) -> TaskRows | None:
        g, pm, data = self.g, tick.model, tick.data
        J = pin.getFrameJacobian(pm, data, self.frame_id, LWA)[3:]
        drift = pin.getFrameClassicalAcceleration(pm, data, self.frame_id, LWA).angular
        R = data.oMf[self.frame_id].rotation
        err = pin.log3(yaw_rotation(tick.targets.torso_yaw_rad) @ R.T)
        acc = g.torso_kp * err - g.torso_kd * (J @ tick.v)
        return TaskRows(J, drift, acc, g.w_torso)


class SwingFootTask:
    """A swinging foot follows its trajectory (position; a sole also holds its heading,
    flat). None while the foot bears weight (then it is a contact constraint)."""

    def __init__(self, name: str, frame_id: int, dof: int, gains: TsidGains) -> None:
        self.name, self.frame_id, self.dof, self.g = name, frame_id, dof, gains

    def rows(self, tick: WbcTick) -> TaskRows | None:
        tg, g = tick.targets, self.g
        if tg.stance[self.name]:
            return None
        pm, data, fid = tick.model, tick.data, self.frame_id
        J = pin.getFrameJacobian(pm, data, fid, LWA)[: self.dof]
        acc = pin.getFrameClassicalAcceleration(pm, data, fid, LWA)
        drift = np.concatenate([acc.linear, acc.angular])[: self.dof]
        vel = J @ tick.v
        pos = data.oMf[fid].translation
        a_des = (
            tg.swing_acc[self.name]
            + g.swing_kp * (tg.swing_pos[self.name] - pos)
            + g.swing_kd * (tg.swing_vel[self.name] - vel[:3])
        )
        if self.dof == 6:
            e_rot = pin.log3(yaw_rotation(tg.swing_yaw_rad[self.name]) @ data.oMf[fid].rotation.T)
            a_des = np.concatenate([a_des, g.swing_kp * e_rot - g.swing_kd * vel[3:]])
        weight = g.w_swing * (g.landing_weight_factor if tg.landing.get(self.name) else 1.0)
        return TaskRows(J, drift, a_des, weight)


class PostureTask:
    """Every actuated joint toward its posture, each with its own weight: a PD on the joint
    angles (rows scaled by the square roots of the weights, so the task's weight is 1).

    ``offset_rad``: added to the posture this tick (the posture adjustment of patent
    [0098]: arms and torso moved to shift the CoM), zero otherwise.
    """

    def __init__(self, q_posture: np.ndarray, weights: np.ndarray, nv: int, gains: TsidGains):
        self.q_posture = np.asarray(q_posture, dtype=float)
        self.scale = np.sqrt(np.asarray(weights, dtype=float))
        na = nv - 6
        self.J = np.zeros((na, nv))
        self.J[:, 6:] = np.diag(self.scale)
        self.offset_rad = np.zeros(na)
        self.g = gains

    def rows(self, tick: WbcTick) -> TaskRows | None:
        g = self.g
        dq = pin.difference(tick.model, tick.q, self.q_posture)[6:] + self.offset_rad
        acc = g.posture_kp * dq - g.posture_kd * tick.v[6:]
        return TaskRows(self.J, np.zeros(len(dq)), self.scale * acc, 1.0)
