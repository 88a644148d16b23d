"""Footstep MPC: a CasADi-formulated parametric QP solved with OSQP (or DAQP) every tick."""

from mpc.footstep_mpc.chooser import MpcStepChooser, make_step_chooser
from mpc.footstep_mpc.formulation import QpStructure, build_structure
from mpc.footstep_mpc.mpc import FootstepMpc, MpcSolution
from mpc.qp.solvers import (
    SOLVERS,
    DaqpSolver,
    OsqpSolver,
    QpSolution,
    QpSolver,
    make_solver,
)

__all__ = [
    "SOLVERS",
    "DaqpSolver",
    "FootstepMpc",
    "MpcSolution",
    "MpcStepChooser",
    "OsqpSolver",
    "QpSolution",
    "QpSolver",
    "QpStructure",
    "build_structure",
    "make_solver",
    "make_step_chooser",
]
