"""Offscreen MP4 of a MuJoCo run (``MUJOCO_GL=egl`` on a headless machine, which
``import mpc`` sets by default before MuJoCo is loaded).

A :class:`VideoRecorder` is called by the run loop every tick and renders a frame every
``1 / fps`` seconds of simulated time with a camera that follows the CoM, the plan drawn
in (:mod:`mpc.viz.markers`).
"""

from __future__ import annotations

import contextlib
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
# The colour legend drawn into each frame's top-left corner. [px], [-]
LEGEND_MARGIN_PX = 6
LEGEND_DPI = 100
LEGEND_FONT_PT = 8
LEGEND_BACKGROUND_ALPHA = 0.75


def frame_robot(cam, com_height_m: float) -> None:
    """Point MuJoCo camera ``cam`` (an MjvCamera) at a robot whose CoM stands
    ``com_height_m`` [m] high, from a distance that shows it whole."""
    import mujoco

    cam.type = mujoco.mjtCamera.mjCAMERA_FREE
    cam.distance = CAMERA_DISTANCE_PER_COM_HEIGHT * com_height_m
    cam.azimuth = CAMERA_AZIMUTH_DEG
    cam.elevation = CAMERA_ELEVATION_DEG


def follow_robot(cam, simulation) -> None:
    """Move ``cam``'s look-at point with the robot's CoM (world frame); on terrain it rises
    and falls with the ground the robot stands on. Distance and angles stay as they are
    (a person may have zoomed or turned the view)."""
    com = simulation.backend.data.subtree_com[0]
    ground = simulation.controller.stance.height_m
    lookat_z_m = CAMERA_LOOKAT_PER_COM_HEIGHT * simulation.scenario.robot.com_height_m
    cam.lookat[:] = (com[0], com[1], ground + lookat_z_m)


def legend_overlay() -> np.ndarray:
    """An RGBA image [0, 1] of the markers' colours and what they mean."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure
    from matplotlib.patches import Patch

    from mpc.viz import markers as mk

    entries = [
        (mk.RGBA_CP, "capture point (estimate)"),
        (mk.RGBA_THRESHOLD, "touchdown threshold"),
        (mk.RGBA_TARGET, "swing target"),
        (mk.RGBA_PLAN, "planned footsteps"),
        (mk.RGBA_REACH, "reach range"),
        (mk.RGBA_REGION, "step constraint region"),
    ]
    fig = Figure(figsize=(2.1, 1.25), dpi=LEGEND_DPI)
    canvas = FigureCanvasAgg(fig)
    fig.patch.set_alpha(0.0)
    handles = [Patch(facecolor=(*rgba[:3], 1.0), label=label) for rgba, label in entries]
    leg = fig.legend(handles=handles, loc="center", fontsize=LEGEND_FONT_PT, frameon=True)
    leg.get_frame().set_alpha(LEGEND_BACKGROUND_ALPHA)
    canvas.draw()
    image = np.asarray(canvas.buffer_rgba(), dtype=np.float32) / 255.0
    bbox = leg.get_window_extent()
    h = image.shape[0]
    x0, x1 = int(bbox.x0), int(np.ceil(bbox.x1))
    y0, y1 = h - int(np.ceil(bbox.y1)), h - int(bbox.y0)
    return image[max(y0, 0) : y1, max(x0, 0) : x1]


def blend_overlay(frame: np.ndarray, overlay: np.ndarray, margin_px: int) -> np.ndarray:
    """``frame`` (RGB uint8) with the RGBA ``overlay`` alpha-blended at its top left."""
    h = min(overlay.shape[0], frame.shape[0] - margin_px)
    w = min(overlay.shape[1], frame.shape[1] - margin_px)
    if h <= 0 or w <= 0:
        return frame
    out = frame.copy()
    region = out[margin_px : margin_px + h, margin_px : margin_px + w].astype(np.float32)
    rgb, alpha = overlay[:h, :w, :3] * 255.0, overlay[:h, :w, 3:4]
    region = region * (1.0 - alpha) + rgb * alpha
    out[margin_px : margin_px + h, margin_px : margin_px + w] = region.astype(np.uint8)
    return out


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
        frame_robot(self._cam, simulation.scenario.robot.com_height_m)
        self._opt = mujoco.MjvOption()
        self._next_t = 0.0
        self._period = 1.0 / VIDEO_FPS
        self.path = Path(path)
        self.path.parent.mkdir(parents=True, exist_ok=True)
        self._writer = imageio.get_writer(
            str(self.path), fps=VIDEO_FPS, codec="libx264", quality=7, macro_block_size=8
        )
        self.frames = 0
        self._legend = legend_overlay()

    def __call__(self, t_s: float) -> None:
        if t_s + 1e-9 < self._next_t:
            return
        self._next_t += self._period
        from mpc.viz.markers import draw_plan

        follow_robot(self._cam, self._sim)
        self._renderer.update_scene(self._sim.backend.data, self._cam, self._opt)
        # Software rendering: shadows and reflections cost most of the frame time (about
        # 16 fps with them, 100 fps without at 640x480; G1's meshes 4x slower still).
        flags = self._renderer.scene.flags
        flags[self._mj.mjtRndFlag.mjRND_SHADOW] = False
        flags[self._mj.mjtRndFlag.mjRND_REFLECTION] = False
        draw_plan(self._renderer.scene, self._sim.controller, self._sim.region_snapshots)
        frame = blend_overlay(np.asarray(self._renderer.render()), self._legend, LEGEND_MARGIN_PX)
        self._writer.append_data(frame)
        self.frames += 1

    def close(self) -> None:
        """Finish the MP4."""
        self._writer.close()
        self._renderer.close()

    def abort(self) -> None:
        """Stop after an error or Ctrl-C: close what is open, ignoring the errors of an
        encoder that may already be gone (the caller discards the file)."""
        with contextlib.suppress(Exception):
            self._writer.close()
        with contextlib.suppress(Exception):
            self._renderer.close()
