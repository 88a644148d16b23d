"""The footstep MPC: fills the QP's parameters from a step request, solves, checks.

Per tick the time to touchdown ``r`` is given (by the CP-triggered timing); the QP then
places the next ``N`` footsteps and the CoPs, and the CP it predicts at touchdown is the
threshold mechanical timing fires on.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass

import numpy as np

from mpc.config.schema import MpcConfig, RobotConfig
from mpc.config.terrain import MAX_FOOTHOLD_VERTICES
from mpc.errors import SolverError
from mpc.geometry.frames import Vec2, rotate
from mpc.geometry.polygon import ConvexPolygon
from mpc.geometry.regions import FrameBox, reach_box, sole_box
from mpc.geometry.rise_reach import RiseReach
from mpc.lipm.estimator import PushedCpRay
from mpc.lipm.model import omega
from mpc.pattern.footstep import Footstep, side_sign
from mpc.qp.solvers import BackedUpSolver, QpSolver, make_solver
from mpc.stepping.choice import StepRequest, reachable_footstep
from mpc.stepping.formulation import (
    INFINITE_BOUND,
    QpStructure,
    build_structure,
    leg_polygon_radius,
)

# Free-region half-planes per footstep in the QP (unused rows are inactive): a foothold's
# edges (mpc.config.terrain.MAX_FOOTHOLD_VERTICES), or keep-outs' free sides.
FREE_HALFSPACES = MAX_FOOTHOLD_VERTICES
# An inactive half-plane row: 0 . f <= 1.
INACTIVE_B = 1.0
# Below this ``E_0 - 1`` (about 0.3 ms to touchdown) the stance CoP has no lever on the CP.
MIN_COP_LEVER = 1e-3
# Solves the same QP when the primary solver fails, before the analytic fallback.
BACKUP_SOLVER = {"osqp": "daqp", "daqp": "osqp"}


# Read-only by convention, not frozen: built every tick, and a frozen dataclass's
# __init__ takes about 6x as long (1.1 vs 0.17 us measured).
@dataclass(slots=True)
class MpcSolution:
    """The optimised first footstep, stance CoP and predicted CPs."""

    footstep: Footstep
    cop_world: Vec2  # stance CoP until touchdown [m]
    threshold_world: Vec2  # CP predicted at touchdown [m]
    feet_world: np.ndarray  # (N, 2) optimised footsteps [m]
    x: np.ndarray  # the QP's primal solution
    solver_time_s: float  # the QP solver's own time [s]
    wall_time_s: float  # whole call: parameters, evaluation, solve, checks [s]
    objective: float = 0.0  # QP cost (comparable between free regions)


@dataclass(slots=True)
class RegionOption:
    """One choice of free regions for the horizon's footsteps (the QP's ``free_a``,
    ``free_b``); on footholds also where the first footstep must lie (a foothold's usable
    region: the solution is put exactly into it, as into the reach range), and, for
    footholds at other heights than the pattern's, the reach rows and the first footstep's
    reach range and height that go with them (None: the pattern's)."""

    free_a: np.ndarray
    free_b: np.ndarray
    reach_lo: np.ndarray | None = None
    reach_hi: np.ndarray | None = None
    first_reach: FrameBox | None = None
    first_height_m: float | None = None
    first_region: ConvexPolygon | None = None


class FootstepMpc:
    """A footstep MPC for one robot, set up once and updated every tick."""

    def __init__(self, robot: RobotConfig, config: MpcConfig, solver: QpSolver | None = None):
        self._robot = robot
        self._cfg = config
        self._rise = RiseReach.of(robot)
        self._option: RegionOption | None = None
        self._w = omega(robot.com_height_m)
        self.n_steps = config.horizon_steps
        self.qp: QpStructure = build_structure(self.n_steps, FREE_HALFSPACES)
        qp = self.qp
        self.params = np.zeros(qp.params.size)
        self._p = qp.params.views(self.params)
        # q, l and u in one buffer: one sum tells whether all of them are finite.
        self._qlu = np.zeros(qp.n + 2 * qp.m)
        self._q = self._qlu[: qp.n]
        self._l = self._qlu[qp.n : qp.n + qp.m]
        self._u = self._qlu[qp.n + qp.m :]
        self._Px = np.zeros(qp.P_pattern.nnz)
        self._Ax = np.zeros(qp.A_pattern.nnz)
        buf, self._eval = qp.evaluate.buffer()
        buf.set_arg(0, memoryview(self.params))
        for i, out in enumerate((self._q, self._Px, self._Ax, self._l, self._u)):
            buf.set_res(i, memoryview(out))
        self._buf = buf  # keep the buffer alive
        primary = solver or make_solver(config.solver)
        # The other solver on the same data when one fails: DAQP behind OSQP, which does not
        # converge near touchdown (the stance-CoP rows scale with 1 - E_0 and the QP turns
        # ill-conditioned for a first-order method), OSQP behind DAQP (a degenerate active
        # set); none behind a test's own.
        backup = BACKUP_SOLVER.get(primary.name)
        make_backup = (lambda: make_solver(backup)) if backup is not None else None
        self._solver = BackedUpSolver(primary, make_backup, eager=True)
        self._is_setup = False
        self._f_view = qp.variables.blocks["f"]
        self._xi_view = qp.variables.blocks["xi"]
        self._plan_key: tuple | None = None
        self._regions_changed = False
        self._prev_feet: np.ndarray | None = None
        self._fill_constants()
        self._plan_reach = (self._p["reach_lo"].copy(), self._p["reach_hi"].copy())
        self._reach_box = self._first_reach = reach_box(
            robot.reach, Footstep((0.0, 0.0), 0.0, "left")
        )
        self._setup_solver()

    def _setup_solver(self) -> None:
        """Set the solvers up now, on the constants alone (``E = 1``: touchdown now), so
        that their setup does not land on the first timed tick; the first solve hands over
        its plan's matrices. Where that problem does not set up, the first solve does it."""
        self._p["E"][:] = 1.0
        self._eval()
        try:
            self._setup(self.qp.P_pattern.copy(), self.qp.A_pattern.copy())
        except SolverError:
            self._is_setup = False

    def _setup(self, P, A) -> None:
        P.data[:] = self._Px
        A.data[:] = self._Ax
        self._solver.setup(P, self._q, A, self._l, self._u)
        self._is_setup = True

    def use_solver(self, solver: QpSolver) -> None:
        """Solve with ``solver`` (a backed-up one, or a test's own) from now on; it is set up
        on the next solve."""
        self._solver = (
            solver if isinstance(solver, BackedUpSolver) else BackedUpSolver(solver, None)
        )
        self._is_setup = False

    @property
    def config(self) -> MpcConfig:
        return self._cfg

    @property
    def solver_name(self) -> str:
        return self._solver.name

    def _fill_constants(self) -> None:
        p, cfg = self._p, self._cfg
        p["weights"][0, :] = (
            cfg.track_weight,
            cfg.cp_weight,
            cfg.cop_weight,
            cfg.smooth_weight,
            cfg.slack_weight,
        )
        p["free_a"][:] = 0.0
        p["free_b"][:] = INACTIVE_B
        p["leg_radius"][:] = INFINITE_BOUND
        reach = self._robot.reach
        exp_min = math.exp(self._w * self._robot.min_swing_s) - 1.0
        half_l, half_w = 0.5 * self._robot.foot_length_m, 0.5 * self._robot.foot_width_m
        # N-step capturable offsets (capture-point note section 6), as a box.
        p["term_half"][0, :] = (
            half_l + reach.forward_m / exp_min,
            half_w + reach.lateral_max_m / exp_min,
        )

    def set_free_regions(self, regions: list[tuple[list[Vec2], list[float]]]) -> None:
        """Half-planes ``a . f <= b`` per footstep (``[]`` for none); at most FREE_HALFSPACES."""
        self.set_option(self.region_option(regions))

    def region_option(
        self,
        regions: list[tuple[list[Vec2], list[float]]],
        plan: list[Footstep] | None = None,
        stance: Footstep | None = None,
        heights_m: list[float] | None = None,
        first_region: ConvexPolygon | None = None,
    ) -> RegionOption:
        """The QP parameters for these regions (build once, set often); with ``plan``,
        ``stance`` and per-footstep ``heights_m`` also the reach rows for those heights;
        ``first_region``: where the first footstep must lie (None: anywhere)."""
        free_a = np.zeros_like(self._p["free_a"])
        free_b = np.full_like(self._p["free_b"], INACTIVE_B)
        for j, (normals, offsets) in enumerate(regions[: self.n_steps]):
            for k, (a, b) in enumerate(zip(normals[:FREE_HALFSPACES], offsets, strict=False)):
                free_a[j, 2 * k : 2 * k + 2] = a
                free_b[j, k] = b
        if plan is None or stance is None or heights_m is None:
            return RegionOption(free_a, free_b, first_region=first_region)
        moved = [f.moved_to(f.pos_world, h) for f, h in zip(plan, heights_m, strict=False)]
        lo, hi = self._reach_rows(moved, stance)
        first_reach = reach_box(self._rise.at(heights_m[0] - stance.height_m), stance)
        return RegionOption(free_a, free_b, lo, hi, first_reach, heights_m[0], first_region)

    def set_option(self, option: RegionOption | None) -> None:
        """Solve with these regions (None: none) from now on; P and A are refactorised
        only when the regions change (the reach rows are bounds only)."""
        self._option = option
        if option is None:
            free_a = np.zeros_like(self._p["free_a"])
            free_b = np.full_like(self._p["free_b"], INACTIVE_B)
        else:
            free_a, free_b = option.free_a, option.free_b
        if not (
            np.array_equal(free_a, self._p["free_a"]) and np.array_equal(free_b, self._p["free_b"])
        ):
            self._p["free_a"][:] = free_a
            self._p["free_b"][:] = free_b
            self._regions_changed = True

    def predicted_cps(self, x: np.ndarray) -> np.ndarray:
        """``(N + 1, 2)`` CP at each touchdown and at the horizon's end for a solution ``x``
        and the current parameters (for plots and tests; not on the hot path) [m]."""
        return np.asarray(self.qp.xi_of_x(x, self.params)).T

    def solve(self, request: StepRequest, remaining_s: float) -> MpcSolution:
        """Optimise for contact after ``remaining_s``; raises SolverError on failure."""
        t0 = time.perf_counter()
        new_plan = self._fill(request, remaining_s)
        self._eval()
        # Bounds are at most INFINITE_BOUND, so the sum is finite exactly when the data are.
        if not math.isfinite(float(self._qlu.sum())):
            raise SolverError("QP data is not finite")
        if not self._is_setup:
            self._setup(self.qp.P_pattern.copy(), self.qp.A_pattern.copy())
        elif new_plan or self._regions_changed:
            # P and A depend on the plan and free regions only: refactorise then.
            self._solver.update(self._q, self._Px, self._Ax, self._l, self._u)
            self._regions_changed = False
        else:
            self._solver.update(self._q, None, None, self._l, self._u)
        sol = self._solver.solve()
        if not sol.usable:
            raise SolverError(f"QP not solved: {sol.status}")
        return self._extract(request, remaining_s, sol, t0)

    @property
    def backup_solves(self) -> int:
        """Solves the backup solver took over."""
        return self._solver.backup_solves

    def _fill(self, request: StepRequest, remaining_s: float) -> bool:
        """Fill the parameters; True when the plan (hence ``P`` and ``A``) changed."""
        p = self._p
        # What changes only with the plan first (new tuples at every replan).
        key = (id(request.plan), id(request.stance), request.planned.pos_world)
        new_plan = key != self._plan_key
        if new_plan:
            self._plan_key = key
            self._fill_plan(request)
        elif self._prev_feet is not None:
            p["f_prev"][:] = self._prev_feet
        option = self._option
        if option is not None and option.reach_lo is not None:
            p["reach_lo"][:], p["reach_hi"][:] = option.reach_lo, option.reach_hi
            self._first_reach = option.first_reach
        else:
            p["reach_lo"][:], p["reach_hi"][:] = self._plan_reach
            self._first_reach = self._reach_box
        # Kept for _extract: the CP now (a push folded in) and E_0.
        self._xi_now = _pushed_cp_now(request.ray, remaining_s, self._w)
        self._e0 = math.exp(self._w * max(remaining_s, 0.0))
        p["xi_now"][0, :] = self._xi_now
        p["E"][0, 0] = self._e0
        ray = request.ray
        if isinstance(ray, PushedCpRay):  # what a push still on after contact adds
            first = request.plan[0] if request.plan else request.planned
            p["push_d"][0, :] = ray.after_contact(remaining_s, first.stance_s, self._w)
        else:
            p["push_d"][0, :] = (0.0, 0.0)
        self._fill_leg(request, remaining_s)
        if request.swing is not None:
            lo, hi = request.swing.box(remaining_s)
            # Widened to the reachable point nearest its centre if it misses the reach
            # range (a fast swing foot's box can), so the QP stays feasible.
            centre = (0.5 * (lo[0] + hi[0]), 0.5 * (lo[1] + hi[1]))
            near, _ = self._first_reach.clip(centre)
            lo = (min(lo[0], near[0]), min(lo[1], near[1]))
            hi = (max(hi[0], near[0]), max(hi[1], near[1]))
            p["swing_lo"][0, :], p["swing_hi"][0, :] = lo, hi
        else:
            p["swing_lo"][0, :] = (-INFINITE_BOUND, -INFINITE_BOUND)
            p["swing_hi"][0, :] = (INFINITE_BOUND, INFINITE_BOUND)
        return new_plan

    def _fill_leg(self, request: StepRequest, remaining_s: float) -> None:
        """The first footstep within its leg's reach of the CoM at contact; no such bound
        where the reach box has no point there (the robot is past saving by this step: the
        controller's own pull toward the CoM at touchdown stands, and the QP stays
        feasible)."""
        p = self._p
        leg = request.leg
        if leg is not None:
            com = leg.com_at(remaining_s)
            radius = leg_polygon_radius(leg.max_lean_m)
            nearest, _ = self._first_reach.clip(com)
            if math.dist(nearest, com) < radius:
                p["leg_com"][0, :] = com
                p["leg_radius"][0, 0] = radius
                return
        p["leg_com"][0, :] = (0.0, 0.0)
        p["leg_radius"][0, 0] = INFINITE_BOUND

    def _fill_plan(self, request: StepRequest) -> None:
        p, n = self._p, self.n_steps
        robot = self._robot
        plan = list(request.plan) or [request.planned]
        b_world = list(request.b_world) or [request.b_start_world]
        stance = request.stance
        # The stance foot's reach range (for the first footstep's height change) and sole,
        # for _extract (they change with the plan).
        self._reach_box = reach_box(self._rise.at(plan[0].height_m - stance.height_m), stance)
        self._plan_reach = self._reach_rows(plan, stance)
        self._sole_box = sole_box(robot, stance.pos_world, stance.heading_rad)
        p["f0"][0, :] = stance.pos_world
        E = p["E"][0]
        p["heading"][0, :] = (math.cos(stance.heading_rad), math.sin(stance.heading_rad))
        p["d_ref"][0, :] = rotate(stance.cop_offset_foot, stance.heading_rad)
        half_l, half_w = 0.5 * robot.foot_length_m, 0.5 * robot.foot_width_m
        p["foot_half"][0, :] = (half_l, half_w)
        self._prev_feet = None
        for j in range(n):
            real = j < len(plan)
            foot = plan[j] if real else plan[-1]
            E[j + 1] = math.exp(self._w * foot.stance_s)
            p["heading"][j + 1, :] = (math.cos(foot.heading_rad), math.sin(foot.heading_rad))
            p["f_ref"][j, :] = foot.pos_world
            p["f_prev"][j, :] = foot.pos_world
            p["d_ref"][j + 1, :] = rotate(foot.cop_offset_foot, foot.heading_rad)
            p["b"][j, :] = b_world[j] if real and j < len(b_world) else (0.0, 0.0)
            # A stop's CoP lies between the feet: the double-support box in its frame.
            wide = foot.is_stop or not real
            extra = abs(foot.cop_offset_foot[1]) if wide else 0.0
            p["foot_half"][j + 1, :] = (half_l, half_w + extra)

    def _reach_rows(self, plan: list[Footstep], stance: Footstep) -> tuple[np.ndarray, np.ndarray]:
        """Each footstep's reach box in the previous footstep's frame, for its height
        change; unbounded past the plan's end (a stop)."""
        lo = np.full_like(self._p["reach_lo"], -INFINITE_BOUND)
        hi = np.full_like(self._p["reach_hi"], INFINITE_BOUND)
        prev = stance
        for j, foot in enumerate(plan[: self.n_steps]):
            reach = self._rise.at(foot.height_m - prev.height_m)
            s = -side_sign(prev.side)
            y_lo, y_hi = sorted((s * reach.lateral_min_m, s * reach.lateral_max_m))
            lo[j, :] = (-reach.backward_m, y_lo)
            hi[j, :] = (reach.forward_m, y_hi)
            prev = foot
        return lo, hi

    def _extract(self, request, remaining_s, sol, t0) -> MpcSolution:
        x = sol.x
        off, rows, cols = self._f_view
        feet = x[off : off + rows * cols].reshape(cols, rows)  # x is the solve's own
        stance = request.stance
        self._prev_feet = feet
        # OSQP is approximate: put the first footstep and the CoP exactly inside their sets
        # (reach last: the hard limit, as in the analytic chooser).
        first = (float(feet[0, 0]), float(feet[0, 1]))
        region = None if self._option is None else self._option.first_region
        if region is not None:
            first = region.closest_point(first)
        first = reachable_footstep(self._first_reach, request, first, remaining_s)
        e0, xi = self._e0, self._xi_now
        off_xi = self._xi_view[0]
        xi1 = (float(x[off_xi]), float(x[off_xi + 1]))
        if e0 - 1.0 > MIN_COP_LEVER:
            # c_0 = (xi_1 - E_0 xi_now) / (1 - E_0)
            raw = ((xi1[0] - e0 * xi[0]) / (1.0 - e0), (xi1[1] - e0 * xi[1]) / (1.0 - e0))
        else:  # touchdown is now: the CoP no longer matters; keep it on target
            raw = stance.cop_world
        cop = self._sole_box.clip(raw)[0]
        threshold = (cop[0] + (xi[0] - cop[0]) * e0, cop[1] + (xi[1] - cop[1]) * e0)
        planned = request.plan[0] if request.plan else request.planned
        return MpcSolution(
            footstep=planned.moved_to(
                first, None if self._option is None else self._option.first_height_m
            ),
            cop_world=cop,
            threshold_world=threshold,
            feet_world=feet,
            x=x,
            solver_time_s=sol.solve_time_s,
            wall_time_s=time.perf_counter() - t0,
            objective=sol.objective,
        )


def _pushed_cp_now(ray, remaining_s: float, w: float) -> Vec2:
    """The CP now, with what a push on until contact adds folded in (divided by ``E_0``),
    so that ``c + (xi - c) E_0`` is the pushed CP at contact for any stance CoP ``c``."""
    if not isinstance(ray, PushedCpRay):
        return ray.cp
    dx, dy = ray.before_contact(remaining_s, w)
    e0 = math.exp(w * max(remaining_s, 0.0))
    return (ray.cp[0] + dx / e0, ray.cp[1] + dy / e0)
