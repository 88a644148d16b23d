"""QP solvers behind one interface, shared by the footstep MPC and the whole-body QP."""

from mpc.qp.solvers import DaqpSolver, OsqpSolver, QpSolution, QpSolver, make_solver

__all__ = ["DaqpSolver", "OsqpSolver", "QpSolution", "QpSolver", "make_solver"]
