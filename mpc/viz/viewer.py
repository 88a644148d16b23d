"""``mpc view``: the closed loop in MuJoCo's interactive viewer, paced to real time.

A person steers it (keys: :mod:`mpc.viz.keys`, the command a :class:`LiveCommands`) and
pushes it with the viewer's mouse perturbation (Ctrl + right-drag on a body): the force,
as MuJoCo computes it, is applied by the backend and recorded as a push (time, mean force,
velocity change), so it is in the run's pushes like a scripted one.

The camera follows the robot's CoM. When the window closes or the scenario's
``duration_s`` ends, one line reports what happened; Ctrl-C (or SIGTERM) ends it too.
"""

from __future__ import annotations

import contextlib
import math
import signal
import threading
import time
from dataclasses import dataclass

from mpc.config.schema import Scenario
from mpc.errors import MpcError
from mpc.viz.display import window_error

# How often the window is redrawn and the mouse's push read, in simulated time. [s]
FRAME_PERIOD_S = 1.0 / 60.0
# How long to wait for the viewer's render thread to close its window. [s]
RENDER_THREAD_JOIN_S = 5.0


class WindowClosedError(Exception):
    """The person closed the viewer's window."""


@dataclass
class ViewReport:
    """What a viewer session did, for the line printed at its end."""

    t_s: float  # simulated time reached [s]
    steps: int  # footsteps started (the one in swing included)
    travelled_m: float  # CoM displacement from its start, horizontal, world frame [m]
    command: tuple[float, float, float] | None  # velocity command at the end [m/s, m/s, rad/s]
    pushes_by_person: int
    fell: bool
    window_closed: bool

    def line(self) -> str:
        """One line for the terminal."""
        how = "window closed" if self.window_closed else "scenario ended (duration_s)"
        parts = [
            f"{how} at {self.t_s:.1f} s",
            f"{self.steps} steps started",
            f"CoM moved {self.travelled_m:.2f} m",
            f"pushes by you {self.pushes_by_person}",
        ]
        if self.command is not None:
            forward, lateral, yaw = self.command
            parts.append(f"command {forward:+.2f} m/s, {lateral:+.2f} m/s, {yaw:+.2f} rad/s")
        if self.fell:
            parts.append("fell")
        return "view: " + "; ".join(parts)


class _StopRequests:
    """Ctrl-C and SIGTERM as a flag the loop reads between ticks, not an exception raised
    wherever the main thread happens to be: one raised inside the viewer's lock, or in
    MuJoCo's code, could leave the lock held and the process hung at exit."""

    SIGNALS = (signal.SIGINT, signal.SIGTERM)

    def __init__(self) -> None:
        self.requested = False
        self._previous: dict[int, object] = {}

    def _request(self, signum, frame) -> None:
        self.requested = True

    def __enter__(self) -> _StopRequests:
        if threading.current_thread() is threading.main_thread():
            for sig in self.SIGNALS:
                self._previous[sig] = signal.signal(sig, self._request)
        return self

    def __exit__(self, *exc) -> None:
        for sig, handler in self._previous.items():
            signal.signal(sig, handler)


class _Frames:
    """The run loop's observer: every FRAME_PERIOD_S of simulated time it draws the plan,
    moves the camera, reads the mouse's push, refreshes the overlay and hands the state to
    the viewer; it paces the loop to real time."""

    def __init__(self, viewer, sim, live, stop: _StopRequests) -> None:
        import mujoco

        self.viewer, self.sim, self.live, self.stop = viewer, sim, live, stop
        self.pushes_by_person = 0
        self._next_frame_s = 0.0
        self._wall0 = time.perf_counter()
        small = mujoco.mjtFontScale.mjFONTSCALE_100
        self._status_at = (small, mujoco.mjtGridPos.mjGRID_TOPLEFT)
        self._help_at = (small, mujoco.mjtGridPos.mjGRID_BOTTOMLEFT)

    def __call__(self, t_s: float) -> None:
        import numpy as np

        from mpc.viz.keys import HELP, status_lines
        from mpc.viz.markers import draw_plan
        from mpc.viz.perturb import perturbation_wrench
        from mpc.viz.video import follow_robot

        if self.stop.requested:  # Ctrl-C, here between ticks and outside the lock
            raise KeyboardInterrupt
        # Not every control tick: sync hands the state to the render thread, which costs
        # more than the tick itself.
        if t_s + 1e-9 < self._next_frame_s:
            return
        self._next_frame_s = t_s + FRAME_PERIOD_S
        viewer, sim, backend = self.viewer, self.sim, self.sim.backend
        if not viewer.is_running():
            raise WindowClosedError
        with viewer.lock():
            viewer.user_scn.ngeom = 0
            draw_plan(viewer.user_scn, sim.controller, sim.region_snapshots)
            follow_robot(viewer.cam, sim)
            body, wrench = perturbation_wrench(backend.model, backend.data, viewer.perturb)
            pushing = wrench is not None and float(np.hypot(wrench[0], wrench[1])) > 1.0
            if pushing and backend.user_force_world_n == (0.0, 0.0):
                self.pushes_by_person += 1
            backend.set_user_force(body, wrench)
        # set_texts takes the viewer's lock itself: called inside it, it never returns. It
        # does not check that the window is still open (sync does): a closed window's
        # viewer crashes in it, so ask first.
        if self.live is not None and viewer.is_running():
            left, right = status_lines(self.live, sim.controller.status, self.pushes_by_person)
            viewer.set_texts([(*self._status_at, left, right), (*self._help_at, HELP, "")])
        viewer.sync()
        lag = t_s - (time.perf_counter() - self._wall0)
        if lag > 0:
            time.sleep(lag)


def view_scenario(scenario: Scenario) -> ViewReport:
    """Run ``scenario`` in MuJoCo and show it until the window closes or the run ends;
    raises MpcError when no window can open."""
    reason = window_error()
    if reason is not None:
        raise MpcError(
            f"{reason}, so the interactive viewer cannot open; record a video instead: "
            f"mpc run {scenario.name} --sim mujoco --video"
        )
    import mujoco.viewer
    import numpy as np

    from mpc.pattern.live import LiveCommands
    from mpc.run.runner import build_simulation, run_simulation
    from mpc.viz.keys import apply_key
    from mpc.viz.video import frame_robot

    steerable = not scenario.gait.waypoints and scenario.gait.flight_s == 0.0
    live = LiveCommands(scenario) if steerable else None
    sim = build_simulation(scenario, commands=live)
    backend = sim.backend
    on_key = None if live is None else (lambda keycode: apply_key(keycode, live))
    start_xy = np.array(backend.data.subtree_com[0][:2])
    window_closed = False
    before = set(threading.enumerate())
    with contextlib.ExitStack() as stack:
        stop = stack.enter_context(_StopRequests())
        stack.callback(_join_new_threads, before)
        with mujoco.viewer.launch_passive(
            backend.model, backend.data, key_callback=on_key,
            show_left_ui=False, show_right_ui=False,
        ) as viewer:  # fmt: skip
            with viewer.lock():
                frame_robot(viewer.cam, scenario.robot.com_height_m)
            frames = _Frames(viewer, sim, live, stop)
            try:
                run_simulation(sim, observer=frames)
            except WindowClosedError:
                window_closed = True
    com_xy = np.array(backend.data.subtree_com[0][:2])
    return ViewReport(
        t_s=backend.measure().t_s,
        steps=sim.controller.status.step_index + 1,
        travelled_m=float(math.hypot(*(com_xy - start_xy))),
        command=None if live is None else tuple(live.current_velocity),
        pushes_by_person=frames.pushes_by_person,
        fell=backend.fell,
        window_closed=window_closed,
    )


def _join_new_threads(before: set[threading.Thread]) -> None:
    """The viewer renders in a thread of its own; exiting while it still draws the closing
    window crashes in GLX (X_GLXSwapBuffers). Wait for it to end."""
    for thread in set(threading.enumerate()) - before:
        thread.join(timeout=RENDER_THREAD_JOIN_S)
