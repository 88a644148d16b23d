"""``mpc view``: the closed loop in MuJoCo's interactive viewer, paced to real time."""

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

    from mpc.run.runner import build_simulation, run_simulation
    from mpc.viz.markers import draw_plan

    sim = build_simulation(scenario)
    backend = sim.backend
    with mujoco.viewer.launch_passive(backend.model, backend.data) as viewer:
        wall0 = time.perf_counter()

        def show(t_s: float) -> None:
            with viewer.lock():
                viewer.user_scn.ngeom = 0
                draw_plan(viewer.user_scn, sim.controller, sim.region_snapshots)
            viewer.sync()
            lag = t_s - (time.perf_counter() - wall0)
            if lag > 0:
                time.sleep(lag)
            if not viewer.is_running():
                raise KeyboardInterrupt

        with contextlib.suppress(KeyboardInterrupt):  # the window was closed
            run_simulation(sim, observer=show)
