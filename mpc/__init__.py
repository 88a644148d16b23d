"""mpc: mechanically-timed footsteps for legged robots.

Touchdown comes when the measured capture point reaches a threshold derived from the
footstep pattern, not when a clock says so; on a disturbance the next footstep moves
inside a reach-limited step constraint region. See README.md and docs/.
"""

import os

from mpc.viz.display import display_available

# MuJoCo picks its OpenGL backend when first imported: without a display, render
# offscreen with EGL (software on a CPU-only machine) unless the user chose.
if not display_available():
    os.environ.setdefault("MUJOCO_GL", "egl")

from mpc.analysis.push_limit import PushTrial, max_survivable_push
from mpc.config.loader import list_scenarios, load_scenario, scenario_from_dict
from mpc.config.schema import Scenario
from mpc.control.controller import WalkingController
from mpc.errors import ConfigError, MpcError, OutputError, SolverError
from mpc.output import write_run
from mpc.run.runner import RunResult, Simulation, build_simulation, run_scenario, run_simulation
from mpc.run.summary import build_summary
from mpc.sim.backend import SimulatorBackend
from mpc.sim.lipm_sim import LipmSimulator

__version__ = "0.1.0"

__all__ = [
    "ConfigError",
    "LipmSimulator",
    "MpcError",
    "OutputError",
    "PushTrial",
    "RunResult",
    "Scenario",
    "Simulation",
    "SimulatorBackend",
    "SolverError",
    "WalkingController",
    "build_simulation",
    "build_summary",
    "list_scenarios",
    "load_scenario",
    "max_survivable_push",
    "run_scenario",
    "run_simulation",
    "scenario_from_dict",
    "write_run",
]
