"""Offscreen MP4 of a MuJoCo run (``MUJOCO_GL=egl`` on a headless machine, which
``import mpc`` sets by default before MuJoCo is loaded).

A :class:`VideoRecorder` is called by the run loop every tick and renders a frame every
``1 / fps`` seconds of simulated time with a camera that follows the CoM, the plan drawn
in (:mod:`mpc.viz.markers`).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from mpc.errors import MpcError

VIDEO_FPS = 30
VIDEO_SIZE_PX = (640, 480)  # width, height
# The camera scales with the robot: distance and look-at height per metre of CoM height
# (the biped's CoM at 0.8 m: 3.2 m away, looking at 0.6 m). [-]
CAMERA_DISTANCE_PER_COM_HEIGHT = 4.0
CAMERA_LOOKAT_PER_COM_HEIGHT = 0.75
CAMERA_AZIMUTH_DEG = 135.0
CAMERA_ELEVATION_DEG = -20.0
# Extra scene geoms for the markers.
MAX_MARKER_GEOMS = 400


class VideoRecorder:
    """Renders the simulation into an MP4 at ``path``.

    Args:
        path: output file (``.mp4``).
        simulation: a :class:`~mpc.run.runner.Simulation` whose backend is MuJoCo.
    """

    def __init__(self, path: Path, simulation) -> None:
        import imageio.v2 as imageio
        import mujoco

        backend = simulation.backend
        if not hasattr(backend, "model"):
            raise MpcError("--video needs the MuJoCo simulator (--sim mujoco)")
        self._mj = mujoco
        self._sim = simulation
        width, height = VIDEO_SIZE_PX
        model = backend.model
        model.vis.global_.offwidth = max(model.vis.global_.offwidth, width)
        model.vis.global_.offheight = max(model.vis.global_.offheight, height)
        try:
            self._renderer = mujoco.Renderer(model, height, width, max_geom=10000)
        except Exception as err:
            raise MpcError(
                f"offscreen rendering failed ({err}); set MUJOCO_GL=egl or osmesa"
            ) from err
        self._cam = mujoco.MjvCamera()
        self._cam.type = mujoco.mjtCamera.mjCAMERA_FREE
        com_height_m = simulation.scenario.robot.com_height_m
        self._cam.distance = CAMERA_DISTANCE_PER_COM_HEIGHT * com_height_m
        self._lookat_z_m = CAMERA_LOOKAT_PER_COM_HEIGHT * com_height_m
        self._cam.azimuth = CAMERA_AZIMUTH_DEG
        self._cam.elevation = CAMERA_ELEVATION_DEG
        self._opt = mujoco.MjvOption()
        self._next_t = 0.0
        self._period = 1.0 / VIDEO_FPS
        self.path = Path(path)
        self.path.parent.mkdir(parents=True, exist_ok=True)
        self._writer = imageio.get_writer(
            str(self.path), fps=VIDEO_FPS, codec="libx264", quality=7, macro_block_size=8
        )
        self.frames = 0

    def __call__(self, t_s: float) -> None:
        if t_s + 1e-9 < self._next_t:
            return
        self._next_t += self._period
        from mpc.viz.markers import draw_plan

        backend = self._sim.backend
        data = backend.data
        com = data.subtree_com[0]
        self._cam.lookat[:] = (com[0], com[1], self._lookat_z_m)
        self._renderer.update_scene(data, self._cam, self._opt)
        draw_plan(self._renderer.scene, self._sim.controller)
        frame = self._renderer.render()
        self._writer.append_data(np.asarray(frame))
        self.frames += 1

    def close(self) -> None:
        self._writer.close()
        self._renderer.close()
