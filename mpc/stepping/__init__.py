"""Step choosing: where the next footstep goes and its threshold, inside the step
constraint region. The interface (:mod:`~mpc.stepping.choice`), the analytic chooser
(:mod:`~mpc.stepping.analytic`), the footstep MPC (a CasADi-formulated parametric QP,
:mod:`~mpc.stepping.formulation`, solved every tick by :mod:`~mpc.stepping.footstep_mpc`
behind :mod:`~mpc.stepping.mpc_chooser`) and the step constraint region drawn for
patent figure 8 (:mod:`~mpc.stepping.region`)."""

from mpc.qp.solvers import (
    SOLVERS,
    DaqpSolver,
    OsqpSolver,
    QpSolution,
    QpSolver,
    make_solver,
)
from mpc.stepping.analytic import AnalyticStepChooser, StepCandidate, step_candidates
from mpc.stepping.choice import (
    DisturbedTick,
    StepChoice,
    StepChooser,
    StepRequest,
    Terrain,
    adjusted_tolerance_m,
)
from mpc.stepping.footstep_mpc import FootstepMpc, MpcSolution
from mpc.stepping.formulation import QpStructure, build_structure
from mpc.stepping.mpc_chooser import MpcStepChooser, make_step_chooser
from mpc.stepping.region import RegionRecorder, RegionSnapshot, region_snapshot

__all__ = [
    "SOLVERS",
    "AnalyticStepChooser",
    "DaqpSolver",
    "DisturbedTick",
    "FootstepMpc",
    "MpcSolution",
    "MpcStepChooser",
    "OsqpSolver",
    "QpSolution",
    "QpSolver",
    "QpStructure",
    "RegionRecorder",
    "RegionSnapshot",
    "StepCandidate",
    "StepChoice",
    "StepChooser",
    "StepRequest",
    "Terrain",
    "adjusted_tolerance_m",
    "build_structure",
    "make_solver",
    "make_step_chooser",
    "region_snapshot",
    "step_candidates",
]
