"""The force a person applies with the MuJoCo viewer's mouse (Ctrl + right-drag: pull a
body toward the cursor), read out of the viewer's perturbation state as MuJoCo itself
turns it into a force (``mjv_applyPerturbForce``)."""

from __future__ import annotations

import mujoco
import numpy as np


def perturbation_wrench(
    model: mujoco.MjModel, data: mujoco.MjData, perturb: mujoco.MjvPerturb
) -> tuple[int, np.ndarray | None]:
    """The body a translating perturbation pulls and the force and torque MuJoCo gives it
    ``(fx, fy, fz, tx, ty, tz)`` [N, N m, world]; ``(-1, None)`` when none is active.
    ``data.xfrc_applied`` is left as it was."""
    body = int(perturb.select)
    if body <= 0 or not (int(perturb.active) & int(mujoco.mjtPertBit.mjPERT_TRANSLATE)):
        return -1, None
    saved = data.xfrc_applied[body].copy()
    data.xfrc_applied[body] = 0.0
    mujoco.mjv_applyPerturbForce(model, data, perturb)
    wrench = data.xfrc_applied[body].copy()
    data.xfrc_applied[body] = saved
    return body, wrench


def pull_toward(
    model: mujoco.MjModel, data: mujoco.MjData, body: int, offset_world: np.ndarray
) -> mujoco.MjvPerturb:
    """A translating perturbation of ``body`` toward a point ``offset_world`` [m] from its
    frame origin, as a mouse drag sets it up (for tests and scripted demonstrations)."""
    pert = mujoco.MjvPerturb()
    mujoco.mjv_defaultPerturb(pert)
    pert.select = body
    pert.active = int(mujoco.mjtPertBit.mjPERT_TRANSLATE)
    pert.localpos[:] = 0.0
    pert.localmass = float(model.body_subtreemass[body])
    pert.scale = 1.0
    target = data.xpos[body] + np.asarray(offset_world, dtype=float)
    pert.refpos[:] = target  # where the cursor is
    pert.refselpos[:] = target  # where the grabbed point is pulled (MuJoCo's spring end)
    return pert
