"""QP solvers behind one small interface: OSQP and DAQP.

A solver is set up once with the problem's sparsity and then updated with new vectors
and matrix values every tick. Solver exceptions are wrapped in
:class:`~mpc.errors.SolverError`; a failed solve is a status, not an exception.
"""

from __future__ import annotations

import math
import time
from abc import ABC, abstractmethod
from collections.abc import Callable
from dataclasses import dataclass, replace

import numpy as np
import scipy.sparse as sp

from mpc.errors import ConfigError, SolverError

# OSQP settings: tight enough that weakly weighted footsteps are exact to 0.1 mm (with
# 1e-5 and 1e-6 nominal footsteps drifted by up to 4 mm); warm-started it stays fast.
OSQP_EPS_ABS = 1e-7
OSQP_EPS_REL = 1e-7
OSQP_MAX_ITER = 4000
# OSQP's status value for a solved problem.
OSQP_SOLVED = 1
# DAQP constraint sense for an equality (active and immutable).
DAQP_EQUALITY = 5
# DAQP's exit flag for an optimal solution, and its status (formatted once, not per solve).
DAQP_OPTIMAL = 1
DAQP_OPTIMAL_STATUS = f"exitflag {DAQP_OPTIMAL}"
# DAQP's exit flag for a problem it proved primal infeasible.
DAQP_INFEASIBLE = -1


# Read-only by convention, not frozen: built every tick, and a frozen dataclass's
# __init__ takes about 6x as long (1.1 vs 0.17 us measured).
@dataclass(slots=True)
class QpSolution:
    """What a solve returned."""

    x: np.ndarray | None  # primal solution, None on failure
    ok: bool
    status: str
    solve_time_s: float  # the solver's own time (wall clock where it reports none)
    iterations: int
    objective: float = 0.0  # 1/2 x'Px + q'x at the solution
    # Proved infeasible by an exact method: another solver cannot do better, so a backup
    # is not tried (OSQP's verdict is by tolerance and leaves this False).
    infeasible: bool = False

    @property
    def usable(self) -> bool:
        """Solved, with a finite primal solution (tested by its sum, one reduction on every
        solve: a NaN or inf makes it non-finite, and finite values overflow only beyond
        1e300, far from any QP here)."""
        return self.ok and self.x is not None and math.isfinite(float(self.x.sum()))


class QpSolver(ABC):
    """``min 1/2 x'Px + q'x  s.t.  l <= Ax <= u`` with a fixed sparsity."""

    name: str

    @abstractmethod
    def setup(
        self, P_upper: sp.csc_matrix, q: np.ndarray, A: sp.csc_matrix, l: np.ndarray, u: np.ndarray
    ) -> None:
        """Set the problem up; ``P_upper`` is the upper triangle of ``P``."""

    @abstractmethod
    def update(
        self,
        q: np.ndarray,
        Px: np.ndarray | None,
        Ax: np.ndarray | None,
        l: np.ndarray,
        u: np.ndarray,
    ) -> None:
        """New vectors, and new matrix values when given (same sparsity as at setup)."""

    @abstractmethod
    def solve(self) -> QpSolution: ...

    # (rows, cols) of P's upper triangle and of A in CSC data order, kept at setup.
    _pattern: tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray] | None = None

    def _keep_pattern(self, P_upper: sp.csc_matrix, A: sp.csc_matrix) -> None:
        # A CSC matrix's COO form lists its entries in data order.
        p, a = P_upper.tocsc().tocoo(), A.tocsc().tocoo()
        self._pattern = (p.row, p.col, a.row, a.col)

    def _values(self, P: np.ndarray, A: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """The CSC data of dense ``P`` (upper triangle) and ``A`` at the setup's sparsity."""
        if self._pattern is None:
            raise SolverError(f"{self.name}: a dense update before setup")
        p_rows, p_cols, a_rows, a_cols = self._pattern
        return P[p_rows, p_cols], A[a_rows, a_cols]

    def update_dense(
        self, q: np.ndarray, P: np.ndarray, A: np.ndarray, l: np.ndarray, u: np.ndarray
    ) -> None:
        """New vectors and both matrices as dense arrays: ``P``'s upper triangle is read,
        and both are zero outside the setup's sparsity. Here their values at the sparsity
        go to :meth:`update`; a solver on dense matrices takes them as they are."""
        Px, Ax = self._values(P, A)
        self.update(q, Px, Ax, l, u)


class OsqpSolver(QpSolver):
    """OSQP with warm starting (the previous tick's solution starts the next)."""

    name = "osqp"

    def __init__(
        self,
        eps_abs: float = OSQP_EPS_ABS,
        eps_rel: float = OSQP_EPS_REL,
        max_iter: int = OSQP_MAX_ITER,
    ) -> None:
        import osqp

        self._osqp = osqp
        self._solver = osqp.OSQP()
        self._eps = (eps_abs, eps_rel)
        self._max_iter = max_iter
        # OSQP's compiled solver, when this osqp has one where 1.x keeps it: the public
        # update and solve spend ~2x the solve itself in Python (clip, derivative cache,
        # a namespace of the info per solve) that a vector update does not need.
        self._ext = None
        self._infty = math.inf
        self._bounds: tuple[np.ndarray, np.ndarray] | None = None

    def setup(self, P_upper, q, A, l, u) -> None:
        try:
            self._solver.setup(
                P=P_upper,
                q=q,
                A=A,
                l=l,
                u=u,
                verbose=False,
                warm_starting=True,
                polishing=False,
                eps_abs=self._eps[0],
                eps_rel=self._eps[1],
                max_iter=self._max_iter,
            )
        except Exception as err:  # OSQPException, ValueError: wrap, never leak
            raise SolverError(f"OSQP setup failed: {err}") from err
        self._keep_pattern(P_upper, A)
        ext = getattr(self._solver, "_solver", None)
        if all(hasattr(ext, a) for a in ("update_data_vec", "solve", "info", "solution")):
            self._ext = ext
            self._infty = float(self._solver.constant("OSQP_INFTY"))

    def update(self, q, Px, Ax, l, u) -> None:
        try:
            if Px is None and Ax is None and self._ext is not None:
                # What the public update does with the vectors: bounds clipped to OSQP's
                # infinity, then handed over.
                l_clip, u_clip = self._bounds_buffers(l)
                self._ext.update_data_vec(
                    q=q,
                    l=np.maximum(l, -self._infty, out=l_clip),
                    u=np.minimum(u, self._infty, out=u_clip),
                )
            elif Px is None:
                self._solver.update(q=q, l=l, u=u)
            else:
                self._solver.update(q=q, Px=Px, Ax=Ax, l=l, u=u)
        except Exception as err:
            raise SolverError(f"OSQP update failed: {err}") from err

    def _bounds_buffers(self, l: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Two arrays like ``l`` for the clipped bounds, allocated once."""
        if self._bounds is None or self._bounds[0].shape != l.shape:
            self._bounds = (np.empty_like(l, dtype=float), np.empty_like(l, dtype=float))
        return self._bounds

    def solve(self) -> QpSolution:
        try:
            if self._ext is not None:
                self._ext.solve()
                info, x = self._ext.info, self._ext.solution.x
            else:
                res = self._solver.solve(raise_error=False)
                info, x = res.info, res.x
        except Exception as err:
            raise SolverError(f"OSQP solve failed: {err}") from err
        ok = info.status_val == OSQP_SOLVED
        return QpSolution(
            x=np.asarray(x) if ok else None,  # OSQP hands out a new array per access
            ok=ok,
            status=str(info.status),
            solve_time_s=float(info.solve_time),
            iterations=int(info.iter),
            objective=float(info.obj_val) if ok else 0.0,
        )


class DaqpSolver(QpSolver):
    """DAQP, a dual active-set solver, on the dense problem (``pip install daqp``), in one
    workspace (``daqp.Model``): memory is allocated at setup, an update hands over only
    what changed, and each solve starts from the previous working set. Its own time is
    the wall time of the ``solve`` call (DAQP's reported times are not comparable).
    """

    name = "daqp"

    def __init__(self) -> None:
        try:
            import daqp
        except ImportError as err:
            raise ConfigError(
                "the daqp solver is not installed (pip install daqp); available: osqp",
                field="controller.mpc.solver",
            ) from err
        self._daqp = daqp
        self._model = None
        self._H = np.zeros((0, 0))
        self._A = np.zeros((0, 0))
        self._equality = np.zeros(0, dtype=bool)
        self._equality_bytes = b""

    def setup(self, P_upper, q, A, l, u) -> None:
        self._keep_pattern(P_upper, A)
        self._upper = np.triu(np.ones(P_upper.shape, dtype=bool))
        self._H = np.zeros(P_upper.shape)
        self._A = np.zeros(A.shape)
        self._fill(P_upper.tocsc().data, A.tocsc().data)
        self._equality = l == u
        self._equality_bytes = self._equality.tobytes()
        self._model = self._daqp.Model()
        try:
            self._model.setup(
                self._H,
                np.ascontiguousarray(q, dtype=float),
                self._A,
                np.ascontiguousarray(u, dtype=float),
                np.ascontiguousarray(l, dtype=float),
                self._sense(),
            )
        except Exception as err:
            raise SolverError(f"DAQP setup failed: {err}") from err

    def _fill(self, Px, Ax) -> None:
        assert self._pattern is not None
        p_rows, p_cols, a_rows, a_cols = self._pattern
        if Px is not None:
            self._H[p_rows, p_cols] = Px
            self._H[p_cols, p_rows] = Px
        if Ax is not None:
            self._A[a_rows, a_cols] = Ax

    def _sense(self) -> np.ndarray:
        return np.where(self._equality, DAQP_EQUALITY, 0).astype(np.int32)

    def update(self, q, Px, Ax, l, u) -> None:
        matrices = {}
        if Px is not None or Ax is not None:
            self._fill(Px, Ax)
            if Px is not None:
                matrices["H"] = self._H
            if Ax is not None:
                matrices["A"] = self._A
        self._send(q, l, u, matrices)

    def update_dense(self, q, P, A, l, u) -> None:
        self._set_up_model("updated")
        # What _fill makes of P's upper triangle and of A, copied without indexing.
        np.copyto(self._H, P.T)
        np.copyto(self._H, P, where=self._upper)
        np.copyto(self._A, A)
        self._send(q, l, u, {"H": self._H, "A": self._A})

    def _set_up_model(self, action: str):
        """The workspace, or SolverError when ``action`` comes before setup."""
        if self._model is None:
            raise SolverError(f"DAQP {action} before setup")
        return self._model

    def _send(self, q, l, u, matrices: dict) -> None:
        model = self._set_up_model("updated")
        equality = l == u
        if equality.tobytes() != self._equality_bytes:
            # Rows whose bounds meet (or part) change kind: a new working set from them.
            self._equality = equality
            self._equality_bytes = equality.tobytes()
            matrices["sense"] = self._sense()
        try:
            # DAQP keeps references to contiguous float arrays (others it copies) and
            # derives its workspace from them here; they are rewritten only before the
            # next update.
            flag = model.update(f=q, bupper=u, blower=l, **matrices)
        except Exception as err:
            raise SolverError(f"DAQP update failed: {err}") from err
        if flag < 0:
            raise SolverError(f"DAQP update failed: exitflag {flag}")

    def solve(self) -> QpSolution:
        model = self._set_up_model("solved")
        t0 = time.perf_counter()
        try:
            x, fval, exitflag, info = model.solve()
        except Exception as err:
            raise SolverError(f"DAQP solve failed: {err}") from err
        elapsed = time.perf_counter() - t0
        ok = exitflag >= 1
        # ``x`` is a new array on every solve: kept as it is.
        return QpSolution(
            x if ok else None,
            ok,
            DAQP_OPTIMAL_STATUS if exitflag == DAQP_OPTIMAL else f"exitflag {exitflag}",
            elapsed,
            info["iterations"],
            fval if ok else 0.0,
            exitflag == DAQP_INFEASIBLE,
        )


class BackedUpSolver(QpSolver):
    """A primary solver, and a backup that takes over a solve the primary leaves unsolved:
    the one backup policy of the footstep MPC and the whole-body QP.

    The backup is made and set up on first use with the problem's latest data (so it
    costs nothing while the primary copes), or with ``eager`` at setup, so that its setup
    (a factorisation, ~1-20 ms) never lands on a timed tick; ``backup_solves`` counts the
    solves it took over. A solution the primary proved infeasible is final.
    ``solve(allow_backup=False)`` tries the primary alone (the whole-body QP first drops
    its torque limits before it calls on the backup).
    """

    def __init__(
        self,
        primary: QpSolver,
        make_backup: Callable[[], QpSolver] | None,
        eager: bool = False,
    ) -> None:
        self.primary = primary
        self._eager = eager
        self.name = primary.name
        self._make_backup = make_backup
        self.backup: QpSolver | None = None
        self._backup_is_setup = False
        self.backup_solves = 0
        # The sparsity from setup, and the latest data handed over (kept by reference:
        # copied into the matrices only if the backup is ever needed, not every tick).
        self._P: sp.csc_matrix | None = None
        self._A: sp.csc_matrix | None = None
        self._latest: tuple[np.ndarray, ...] | None = None  # q, Px, Ax, l, u
        self._latest_dense: tuple[np.ndarray, ...] | None = None  # q, P, A, l, u

    def setup(self, P_upper, q, A, l, u) -> None:
        self.primary.setup(P_upper, q, A, l, u)
        self._keep_pattern(P_upper, A)
        self._latest_dense = None
        self._P, self._A = P_upper.copy(), A.copy()
        self._latest = (q, self._P.data, self._A.data, l, u)
        self._backup_is_setup = False
        if self._eager and self._make_backup is not None:
            self._loaded_backup()

    def update(self, q, Px, Ax, l, u) -> None:
        self.primary.update(q, Px, Ax, l, u)
        if Px is None or Ax is None:
            self._materialise_dense()  # the matrices not given are the dense update's
        self._latest_dense = None
        if self._latest is not None:
            _, last_Px, last_Ax, _, _ = self._latest
            px = last_Px if Px is None else Px
            ax = last_Ax if Ax is None else Ax
            self._latest = (q, px, ax, l, u)

    def solve(self, allow_backup: bool = True) -> QpSolution:
        sol = self.primary.solve()
        if sol.usable or sol.infeasible or not allow_backup or self._make_backup is None:
            return sol
        backup = self._loaded_backup()
        second = backup.solve()
        if not second.usable:
            return replace(second, status=f"{sol.status}; backup: {second.status}")
        self.backup_solves += 1
        return second

    def update_dense(self, q, P, A, l, u) -> None:
        if type(self.primary).update_dense is QpSolver.update_dense:
            # No dense path of its own: the CSC data, read here at the setup's sparsity.
            self.update(q, *self._values(P, A), l, u)
            return
        self.primary.update_dense(q, P, A, l, u)
        # Kept by reference; their CSC data are read only if the backup is needed.
        self._latest_dense = (q, P, A, l, u)

    def _materialise_dense(self) -> None:
        """The latest dense data as the CSC data the backup is handed."""
        if self._latest_dense is not None:
            q, P, A, l, u = self._latest_dense
            self._latest = (q, *self._values(P, A), l, u)
            self._latest_dense = None

    def _loaded_backup(self) -> QpSolver:
        self._materialise_dense()
        assert self._P is not None and self._A is not None and self._latest is not None
        q, Px, Ax, l, u = self._latest
        if self.backup is None:
            assert self._make_backup is not None
            self.backup = self._make_backup()
        if not self._backup_is_setup:
            self._P.data[:] = Px
            self._A.data[:] = Ax
            self.backup.setup(self._P, q, self._A, l, u)
            self._backup_is_setup = True
        else:
            self.backup.update(q, Px, Ax, l, u)
        return self.backup


SOLVERS: dict[str, type[QpSolver]] = {"osqp": OsqpSolver, "daqp": DaqpSolver}


def make_solver(name: str) -> QpSolver:
    """A solver by name; the error lists the names there are."""
    if name not in SOLVERS:
        raise ConfigError(
            f"unknown QP solver {name!r}; available: {', '.join(SOLVERS)}",
            field="controller.mpc.solver",
        )
    return SOLVERS[name]()
