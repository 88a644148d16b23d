"""The QP solvers and the one backup policy (BackedUpSolver), against scipy's solver."""

from __future__ import annotations

import numpy as np
import pytest
import scipy.sparse as sp
from scipy.optimize import minimize

from mpc.qp.solvers import BackedUpSolver, QpSolution, QpSolver, make_solver

# Agreement with an independent solve of a well-conditioned QP. [-]
X_TOL = 1e-5


class Unsolved(QpSolver):
    """Never solves; counts its calls."""

    name = "unsolved"

    def __init__(self) -> None:
        self.solves = 0

    def setup(self, *problem) -> None:
        pass

    def update(self, *vectors) -> None:
        pass

    def solve(self) -> QpSolution:
        self.solves += 1
        return QpSolution(None, False, "injected", 0.0, 0)


def small_qp(shift: float):
    """min 1/2 |x - (1 + shift, 2)|^2  s.t.  x0 + x1 <= 2,  -5 <= x <= 5."""
    P = sp.csc_matrix(np.eye(2))
    q = -np.array([1.0 + shift, 2.0])
    A = sp.csc_matrix(np.array([[1.0, 1.0], [1.0, 0.0], [0.0, 1.0]]))
    l, u = np.array([-np.inf, -5.0, -5.0]), np.array([2.0, 5.0, 5.0])
    return P, q, A, l, u


def reference(P, q, A, l, u) -> np.ndarray:
    Pd, Ad = P.toarray(), A.toarray()
    cons = [{"type": "ineq", "fun": lambda x: u - Ad @ x}]
    cons.append({"type": "ineq", "fun": lambda x: (Ad @ x - l)[1:]})
    res = minimize(
        lambda x: 0.5 * x @ Pd @ x + q @ x,
        np.zeros(2),
        jac=lambda x: Pd @ x + q,
        constraints=cons,
        method="SLSQP",
        options={"ftol": 1e-12},
    )
    return res.x


@pytest.mark.parametrize("backup", ["daqp", "osqp"])
def test_backup_takes_over_with_the_latest_data(backup):
    primary = Unsolved()
    solver = BackedUpSolver(primary, lambda: make_solver(backup))
    for k, shift in enumerate((0.0, 0.5, -1.0)):
        P, q, A, l, u = small_qp(shift)
        if k == 0:
            solver.setup(P, q, A, l, u)
        else:
            solver.update(q, P.data, A.data, l, u)
        sol = solver.solve()
        assert sol.usable
        np.testing.assert_allclose(sol.x, reference(P, q, A, l, u), atol=X_TOL)
    assert solver.backup_solves == 3 and primary.solves == 3


def test_primary_alone_when_asked_or_without_a_backup():
    P, q, A, l, u = small_qp(0.0)
    for solver, kwargs in (
        (BackedUpSolver(Unsolved(), lambda: make_solver("daqp")), {"allow_backup": False}),
        (BackedUpSolver(Unsolved(), None), {}),
    ):
        solver.setup(P, q, A, l, u)
        sol = solver.solve(**kwargs)
        assert not sol.usable and sol.status == "injected"
        assert solver.backup_solves == 0


def test_a_failing_backup_reports_both():
    P, q, A, l, u = small_qp(0.0)
    solver = BackedUpSolver(Unsolved(), Unsolved)
    solver.setup(P, q, A, l, u)
    sol = solver.solve()
    assert not sol.usable
    assert sol.status == "injected; backup: injected"
    assert solver.backup_solves == 0


def test_a_working_primary_needs_no_backup():
    P, q, A, l, u = small_qp(0.3)
    made = []
    solver = BackedUpSolver(make_solver("daqp"), lambda: made.append(1) or make_solver("osqp"))
    solver.setup(P, q, A, l, u)
    sol = solver.solve()
    np.testing.assert_allclose(sol.x, reference(P, q, A, l, u), atol=X_TOL)
    assert not made and solver.backup_solves == 0


def test_osqp_direct_path_equals_the_public_interface():
    """OsqpSolver hands vector updates straight to OSQP's compiled solver; the same sequence
    of problems through osqp's public update and solve gives the same iterates bit for bit
    (and both agree with scipy)."""
    from mpc.qp.solvers import OsqpSolver

    direct, public = OsqpSolver(), OsqpSolver()
    for k, shift in enumerate((0.0, 0.5, -1.0, 0.25)):
        P, q, A, l, u = small_qp(shift)
        for solver in (direct, public):
            if k == 0:
                solver.setup(P, q, A, l, u)
            else:
                solver.update(q, None, None, l, u)
        public._ext = None  # the public osqp interface only
        a, b = direct.solve(), public.solve()
        assert direct._ext is not None, "this osqp has no compiled solver where 1.x keeps it"
        assert a.usable and b.usable
        np.testing.assert_array_equal(a.x, b.x)
        assert (a.iterations, a.objective) == (b.iterations, b.objective)
        np.testing.assert_allclose(a.x, reference(P, q, A, l, u), atol=X_TOL)


def infeasible_qp():
    """x0 + x1 <= 2 and x0 + x1 >= 3: no solution."""
    P = sp.csc_matrix(np.eye(2))
    q = np.zeros(2)
    A = sp.csc_matrix(np.array([[1.0, 1.0], [1.0, 1.0]]))
    return P, q, A, np.array([-np.inf, 3.0]), np.array([2.0, np.inf])


def test_daqp_proves_infeasibility_and_the_backup_is_not_tried():
    """DAQP is exact: its infeasible verdict is final, so an infeasible candidate (a free
    region that cannot hold the footstep) costs one active-set solve, not an OSQP solve
    run until its own infeasibility test (~1600 iterations on the MPC's QP)."""
    P, q, A, l, u = infeasible_qp()
    backup = Unsolved()
    solver = BackedUpSolver(make_solver("daqp"), lambda: backup)
    solver.setup(P, q, A, l, u)
    sol = solver.solve()
    assert sol.infeasible and not sol.usable
    assert backup.solves == 0 and solver.backup_solves == 0
    # OSQP's verdict is by tolerance: not marked, so a backup would be tried.
    osqp = make_solver("osqp")
    osqp.setup(P, q, A, l, u)
    assert not osqp.solve().infeasible


def test_an_eager_backup_is_set_up_with_the_primary_and_takes_over():
    made = []
    solver = BackedUpSolver(Unsolved(), lambda: made.append(1) or make_solver("daqp"), eager=True)
    P, q, A, l, u = small_qp(0.0)
    solver.setup(P, q, A, l, u)
    assert made == [1] and solver.backup is not None  # made and set up before any solve
    P, q, A, l, u = small_qp(0.5)
    solver.update(q, P.data, A.data, l, u)
    sol = solver.solve()
    np.testing.assert_allclose(sol.x, reference(P, q, A, l, u), atol=X_TOL)
    assert made == [1] and solver.backup_solves == 1


@pytest.mark.parametrize("name", ["daqp", "osqp"])
def test_a_dense_update_equals_the_sparse_one(name):
    """``update_dense`` (the whole-body QP's matrices as they are built) gives what
    ``update`` with the same values at the setup's sparsity gives: bit for bit."""
    P0, q0, A0, l0, u0 = small_qp(0.0)
    dense, sparse_ = make_solver(name), make_solver(name)
    for solver in (dense, sparse_):
        solver.setup(P0, q0, A0, l0, u0)
    P, q, A, l, u = small_qp(0.7)
    P_full = P.toarray() * 2.0 + np.array([[0.0, 0.0], [0.3, 0.0]])  # lower part not read
    A_full = A.toarray() * 1.5
    dense.update_dense(q, P_full, A_full, l, u)
    sparse_.update(q, sp.csc_matrix(np.triu(P_full)).data, sp.csc_matrix(A_full).data, l, u)
    a, b = dense.solve(), sparse_.solve()
    np.testing.assert_array_equal(a.x, b.x)
    Pd = np.triu(P_full) + np.triu(P_full, 1).T
    ref = reference(sp.csc_matrix(Pd), q, sp.csc_matrix(A_full), l, u)
    np.testing.assert_allclose(a.x, ref, atol=X_TOL)


def test_the_backup_takes_a_dense_update():
    primary = Unsolved()
    solver = BackedUpSolver(primary, lambda: make_solver("daqp"))
    solver.setup(*small_qp(0.0))
    P, q, A, l, u = small_qp(-0.5)
    solver.update_dense(q, P.toarray(), A.toarray(), l, u)
    sol = solver.solve()
    assert solver.backup_solves == 1
    np.testing.assert_allclose(sol.x, reference(P, q, A, l, u), atol=X_TOL)
    # A vector update after it keeps the dense update's matrices.
    q2 = q + 0.25
    solver.update(q2, None, None, l, u)
    np.testing.assert_allclose(solver.solve().x, reference(P, q2, A, l, u), atol=X_TOL)


def test_the_backup_of_a_dense_primary_gets_the_latest_dense_data():
    """A primary with its own dense path (DAQP) that fails: the backup is handed the CSC
    data of the latest dense update, read only then."""
    from mpc.qp.solvers import DaqpSolver

    class FailingDaqp(DaqpSolver):
        def solve(self):
            super().solve()
            return QpSolution(None, False, "injected", 0.0, 0)

    solver = BackedUpSolver(FailingDaqp(), lambda: make_solver("osqp"))
    solver.setup(*small_qp(0.0))
    for shift in (0.4, -0.8):
        P, q, A, l, u = small_qp(shift)
        solver.update_dense(q, 3.0 * P.toarray(), A.toarray(), l, u)
        sol = solver.solve()
        ref = reference(3.0 * P, q, A, l, u)
        np.testing.assert_allclose(sol.x, ref, atol=X_TOL)
    assert solver.backup_solves == 2
    # A vector update after a dense one: the backup keeps the dense update's matrices.
    q2 = q - 0.5
    solver.update(q2, None, None, l, u)
    np.testing.assert_allclose(solver.solve().x, reference(3.0 * P, q2, A, l, u), atol=X_TOL)
    assert solver.backup_solves == 3
