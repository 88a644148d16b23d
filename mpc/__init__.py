"""mpc: mechanically-timed footsteps for legged robots.

Touchdown comes when the measured capture point reaches a threshold derived from the
footstep pattern, not when a clock says so; on a disturbance the next footstep moves
inside a reach-limited step constraint region. See README.md and docs/.
"""

import os

from mpc.lazy import lazy_exports
from mpc.viz.display import display_available

# MuJoCo picks its OpenGL backend when first imported: without a display, render
# offscreen with EGL (software on a CPU-only machine) unless the user chose.
if not display_available():
    os.environ.setdefault("MUJOCO_GL", "egl")

# What ``from mpc import NAME`` gives, and the module it comes from. Imported on first
# use, so that ``import mpc`` (and ``mpc --help``) does not load MuJoCo, CasADi and
# matplotlib before they are needed.
_EXPORTS = {
    "PushTrial": "mpc.analysis.push_limit",
    "max_survivable_push": "mpc.analysis.push_limit",
    "list_scenarios": "mpc.config.loader",
    "load_scenario": "mpc.config.loader",
    "scenario_from_dict": "mpc.config.loader",
    "Scenario": "mpc.config.schema",
    "WalkingController": "mpc.control.controller",
    "ConfigError": "mpc.errors",
    "MpcError": "mpc.errors",
    "OutputError": "mpc.errors",
    "SolverError": "mpc.errors",
    "write_run": "mpc.output",
    "RunResult": "mpc.run.runner",
    "Simulation": "mpc.run.runner",
    "build_simulation": "mpc.run.runner",
    "run_scenario": "mpc.run.runner",
    "run_simulation": "mpc.run.runner",
    "build_summary": "mpc.run.summary",
    "SimulatorBackend": "mpc.sim.backend",
    "LipmSimulator": "mpc.sim.lipm_sim",
}


__getattr__, __dir__ = lazy_exports(__name__, globals(), _EXPORTS)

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
