"""``mpc view``: the closed loop in MuJoCo's interactive viewer, paced to real time.

A person steers it (keys: :mod:`mpc.viz.keys`, the command a :class:`LiveCommands`) and
pushes it with the viewer's mouse perturbation (Ctrl + right-drag on a body): the force,
as MuJoCo computes it, is applied by the backend and recorded as a push (time, mean force,
velocity change), so it is in the run's pushes like a scripted one.
"""

from __future__ import annotations

import contextlib
import time

from mpc.config.schema import Scenario
from mpc.errors import MpcError
from mpc.viz.display import window_error


def view_scenario(scenario: Scenario) -> None:
    """Run ``scenario`` in MuJoCo and show it; raises MpcError when no window can open."""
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
    from mpc.viz.keys import apply_key, status_lines
    from mpc.viz.markers import draw_plan
    from mpc.viz.perturb import perturbation_wrench

    steerable = not scenario.gait.waypoints and scenario.gait.flight_s == 0.0
    live = LiveCommands(scenario) if steerable else None
    sim = build_simulation(scenario, commands=live)
    backend = sim.backend
    on_key = None if live is None else (lambda keycode: apply_key(keycode, live))
    pushes = [0]
    with mujoco.viewer.launch_passive(backend.model, backend.data, key_callback=on_key) as viewer:
        wall0 = time.perf_counter()

        def show(t_s: float) -> None:
            with viewer.lock():
                viewer.user_scn.ngeom = 0
                draw_plan(viewer.user_scn, sim.controller, sim.region_snapshots)
                body, wrench = perturbation_wrench(backend.model, backend.data, viewer.perturb)
                pushing = wrench is not None and float(np.hypot(wrench[0], wrench[1])) > 1.0
                if pushing and backend.user_force_world_n == (0.0, 0.0):
                    pushes[0] += 1
                backend.set_user_force(body, wrench)
                if live is not None:
                    left, right = status_lines(live, sim.controller.status, pushes[0])
                    viewer.set_texts((None, None, left, right))
            viewer.sync()
            lag = t_s - (time.perf_counter() - wall0)
            if lag > 0:
                time.sleep(lag)
            if not viewer.is_running():
                raise KeyboardInterrupt

        with contextlib.suppress(KeyboardInterrupt):  # the window was closed
            run_simulation(sim, observer=show)
