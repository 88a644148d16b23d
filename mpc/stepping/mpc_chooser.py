"""The footstep MPC behind the step-chooser interface, with the analytic fallback.

Every tick the MPC places the footsteps and the stance CoP for a touchdown time: the one
the timing rule allows when the CP follows its target trajectory or under clock timing,
else the analytic chooser's pick among those it allows. While a push toward the
swing side is modelled the MPC picks the time itself among a few candidates (the one-step
analytic choice misjudges it then: docs/math.md). A failed solve falls back to the
analytic choice, is counted, and the loop goes on.
"""

from __future__ import annotations

import math
from array import array
from dataclasses import replace

from mpc.config.schema import MpcConfig, RobotConfig, Scenario
from mpc.errors import SolverError
from mpc.geometry.keepout import keepouts_of
from mpc.geometry.regions import reach_polygon_world
from mpc.geometry.rise_reach import RiseReach
from mpc.lipm.estimator import PushedCpRay
from mpc.qp.solvers import QpSolver
from mpc.stepping.analytic import AnalyticStepChooser
from mpc.stepping.choice import (
    NO_TERRAIN,
    StepChoice,
    StepChooser,
    StepRequest,
    Terrain,
    adjusted_tolerance_m,
)
from mpc.stepping.deadline import TickDeadline
from mpc.stepping.footstep_mpc import FootstepMpc
from mpc.terrain.layout import footholds_of
from mpc.terrain.sequence import GROUND_HEIGHT_M

# Keep-outs closer than this to a pattern footstep constrain it. [m]
NEAR_KEEPOUT_M = 0.6
# Most free-region combinations solved for the first footstep in one tick.
MAX_REGION_SOLVES = 16
# Most footholds tried for the first footstep in one tick: its own, the stones before and
# after it in its file and in the other file.
MAX_FOOTHOLD_SOLVES = 5
# Free regions (off keep-outs, on footholds) are tightened by this, so an approximate QP
# solution stays inside. [m]
REGION_CLEARANCE_M = 0.01


class MpcStepChooser(StepChooser):
    """Footstep MPC every tick; ``fallback`` when it fails."""

    every_tick = True

    def __init__(
        self,
        robot: RobotConfig,
        config: MpcConfig,
        fallback: StepChooser,
        solver: QpSolver | None = None,
        terrain: Terrain = NO_TERRAIN,
    ) -> None:
        self.mpc = FootstepMpc(robot, config, solver)
        self._reach = robot.reach
        self._adjusted_tol_m = adjusted_tolerance_m(robot.reach)
        self.fallback = fallback
        self.terrain = terrain
        self.fallbacks = 0  # failed solves replaced by the analytic choice
        # Per-tick timing samples, 8 bytes each (a long run keeps them all). [s]
        self.solve_wall_s = array("d")  # whole MPC call per tick
        self.solver_time_s = array("d")  # the QP solver's own time per tick
        self.last_error: str | None = None
        self.deadline = TickDeadline(config.budget_us)
        self._foothold_key: tuple | None = None
        self._only_option: int | None = None  # the time search's foothold (an option's index)
        self._best_index = 0  # the option the last region search kept
        self._foothold_options: tuple[list, list] = ([], [])

    def start_tick(self) -> None:
        self.deadline.start()

    @property
    def deadline_hits(self) -> int:
        return self.deadline.hits

    def _in_time(self, expected_s: float) -> bool:
        """Whether one more solve of ``expected_s`` [s] fits the tick (else counted)."""
        if self.deadline.allows(expected_s):
            return True
        self.deadline.hit()
        return False

    def blocked(self, footstep) -> bool:
        return self.terrain.blocks(footstep)

    def choose(self, request: StepRequest) -> StepChoice:
        # One time allowed (the CP on its target trajectory, clock timing): that is the
        # analytic time, and the analytic footstep is needed only if the MPC fails.
        single = len(request.remaining_s) == 1
        analytic = None if single else self.fallback.choose(request)
        analytic_s = request.remaining_s[0] if analytic is None else analytic.remaining_s
        try:
            sol, remaining_s = self._solve_over_times(request, analytic_s)
        except SolverError as err:
            return self._fell_back(request, analytic, str(err))
        if sol is None:  # every free region infeasible
            return self._fell_back(request, analytic, "no free region admits a solution")
        self.solve_wall_s.append(sol.wall_time_s)
        self.solver_time_s.append(sol.solver_time_s)
        planned = request.planned.pos_world
        moved = math.hypot(
            sol.footstep.pos_world[0] - planned[0], sol.footstep.pos_world[1] - planned[1]
        )
        return StepChoice(
            footstep=sol.footstep,
            threshold_world=sol.threshold_world,
            remaining_s=remaining_s,
            adjusted=moved > self._adjusted_tol_m,
            cop_world=sol.cop_world,
        )

    def _fell_back(self, request: StepRequest, analytic: StepChoice | None, error: str):
        """The analytic choice for a failed solve, counted and its error kept."""
        self.fallbacks += 1
        self.last_error = error
        choice = self.fallback.choose(request) if analytic is None else analytic
        return replace(choice, fallback=True)

    def _solve_over_times(self, request: StepRequest, analytic_s: float):
        """The analytic chooser's time alone; while a push toward the swing side is modelled
        (a ``PushedCpRay``), ``time_candidates`` times spread over the timing rule's
        candidates plus the analytic one, keeping the cheapest solve (QP objective plus
        ``timing_weight (r - r_nom)^2``). Returns the solution and its time to contact."""
        times = list(request.remaining_s)
        k = self.mpc.config.time_candidates
        ray = request.ray
        modelled_push = isinstance(ray, PushedCpRay) and ray.accel != (0.0, 0.0)
        if k <= 1 or len(times) <= 1 or not modelled_push:
            return self._solve_over_free_regions(request, analytic_s), analytic_s
        picks = {analytic_s}
        for i in range(k):
            picks.add(times[round(i * (len(times) - 1) / max(k - 1, 1))])
        best, best_s, best_cost, total_s = None, analytic_s, math.inf, 0.0
        w_t = self.mpc.config.timing_weight
        # On footholds: the foothold is chosen at the analytic time, and the other times
        # are tried on it alone (times x footholds solves would not fit a tick).
        self._only_option = None
        if self.terrain.footholds:
            first = self._solve_over_free_regions(request, analytic_s)
            if first is not None:
                self._only_option = self._best_index
                picks.discard(analytic_s)
                best, best_s, total_s = first, analytic_s, first.wall_time_s
                best_cost = first.objective + w_t * (analytic_s - request.nominal_remaining_s) ** 2
        try:
            return self._search_times(request, sorted(picks), best, best_s, best_cost, total_s)
        finally:
            self._only_option = None

    def _search_times(self, request, picks, best, best_s, best_cost, total_s):
        """The cheapest of ``picks`` (times to contact) and the best so far."""
        w_t = self.mpc.config.timing_weight
        last_s = 0.0
        for r in picks:
            if best is not None and not self._in_time(last_s):
                break
            try:
                sol = self._solve_over_free_regions(request, r)
            except SolverError:
                continue
            if sol is None:
                continue
            last_s = sol.wall_time_s
            total_s += sol.wall_time_s
            cost = sol.objective + w_t * (r - request.nominal_remaining_s) ** 2
            if cost < best_cost:
                best, best_s, best_cost = sol, r, cost
        if best is None:
            raise SolverError("no candidate touchdown time admits a solution")
        return replace(best, wall_time_s=total_s), best_s

    def _solve_over_free_regions(self, request: StepRequest, remaining_s: float):
        """One solve without keep-outs nearby; else one per free region of the first
        footstep (later footsteps take the region their pattern footstep is in), the
        cheapest kept (method documented in docs/math.md)."""
        terrain = self.terrain
        plan = list(request.plan) or [request.planned]
        if terrain.footholds:
            return self._solve_over_footholds(request, remaining_s, plan)
        if not terrain.keepouts:
            return self.mpc.solve(request, remaining_s)
        near = [
            [k for k in terrain.keepouts if _near(k, f.pos_world)] for f in plan[: self.mpc.n_steps]
        ]
        if not any(near):
            self.mpc.set_free_regions([])
            return self.mpc.solve(request, remaining_s)
        half = (terrain.half_length_m, terrain.half_width_m)
        later = [
            [_leq(_best_plane(k, f, half)) for k in ks]
            for f, ks in zip(plan[1:], near[1:], strict=False)
        ]
        first_options: list[list] = [[]]
        for k in near[0]:
            planes = [_leq(h) for h in k.free_halfplanes(plan[0].heading_rad, *half)]
            first_options = [[*opt, pl] for opt in first_options for pl in planes]
            first_options = first_options[:MAX_REGION_SOLVES]
        options = [
            self.mpc.region_option([_split(option)] + [_split(r) for r in later])
            for option in first_options
        ]
        return self._cheapest(request, remaining_s, options)

    def _solve_over_footholds(self, request: StepRequest, remaining_s: float, plan: list):
        """One solve per foothold near the first footstep (at most MAX_FOOTHOLD_SOLVES,
        nearest first); footstep ``j`` of the horizon goes on the ``j``-th foothold after
        the first's in walking order, as the pattern would put it. The cheapest is kept."""
        key = (id(request.plan), plan[0].pos_world)
        if key != self._foothold_key:  # the options change with the plan only
            self._foothold_key = key
            self._foothold_options = self._foothold_regions(plan, request.stance)
        options, loose = self._foothold_options
        only = self._only_option
        if only is not None and only < len(options):
            solution = self._cheapest(request, remaining_s, [options[only]])
            if solution is None:
                solution = self._cheapest(request, remaining_s, [loose[only]])
            self._best_index = only
            return solution
        solution = self._cheapest(request, remaining_s, options)
        if solution is None:
            # No option holds the whole horizon in walking order (the first footstep on a
            # pad that holds both feet, say): the first footstep on its foothold alone.
            solution = self._cheapest(request, remaining_s, loose)
        return solution

    def _foothold_regions(self, plan: list, stance) -> tuple[list, list]:
        """Per candidate foothold of the first footstep: the QP's regions and reach rows
        for the horizon (the footholds' heights), and the same for the first footstep
        alone; both hold the first footstep in the foothold's usable region."""
        terrain = self.terrain
        half = (terrain.half_length_m, terrain.half_width_m)
        last = len(terrain.footholds) - 1
        n = min(self.mpc.n_steps, len(plan))
        first = plan[0]
        options, loose = [], []
        # Only footholds whose usable region meets the stance foot's reach range (the flat
        # one: a superset of a height change's): a solve for any other is infeasible.
        near = terrain.within_reach(
            terrain.near_footholds(first.pos_world, first.heading_rad),
            first.heading_rad,
            self._reach,
            stance,
        )
        for hold in near[:MAX_FOOTHOLD_SOLVES]:
            regions, heights = [], []
            for j in range(n):
                f = terrain.footholds[min(hold.index + j, last)]
                regions.append(_split(f.halfplanes(plan[j].heading_rad, *half, REGION_CLEARANCE_M)))
                heights.append(f.height_m)
            inner = hold.inner(first.heading_rad, *half)
            options.append(self.mpc.region_option(regions, plan, stance, heights, inner))
            # The same with only the first footstep held (later ones keep the pattern's
            # heights): tried when no option holds the whole horizon.
            rest = [p.height_m for p in plan[1:n]]
            loose.append(
                self.mpc.region_option(regions[:1], plan, stance, heights[:1] + rest, inner)
            )
        if terrain.ground:
            # Blocks on the floor, in no order: the first footstep on a block or on the
            # floor off them, later ones where the pattern has them.
            both = loose + self._floor_options(plan, stance, n)
            return both, both
        return options, loose

    def _floor_options(self, plan: list, stance, n: int) -> list:
        """The first footstep on the floor: one option per free region off the blocks
        near it (a free half-plane of each; at most MAX_REGION_SOLVES), later footsteps
        at the pattern's heights."""
        terrain = self.terrain
        half = (terrain.half_length_m, terrain.half_width_m)
        first = plan[0]
        heights = [GROUND_HEIGHT_M] + [p.height_m for p in plan[1:n]]
        # Only half-planes that meet the reach range: a solve in any other is infeasible.
        reach = reach_polygon_world(self._reach, stance).vertices
        combos: list[list] = [[]]
        for k in terrain.block_keepouts:
            if not _near(k, first.pos_world):
                continue
            planes = [
                _leq(h)
                for h in k.free_halfplanes(first.heading_rad, *half)
                if max(h.margin(v) for v in reach) > 0.0
            ]
            combos = [[*c, pl] for c in combos for pl in planes][:MAX_REGION_SOLVES]
        return [self.mpc.region_option([_split(c)], plan, stance, heights) for c in combos]

    def _cheapest(self, request, remaining_s, options):
        """The cheapest solve over region options (:class:`RegionOption`); None if every
        option fails."""
        best = None
        total_s = 0.0
        last_s = 0.0
        for i, regions in enumerate(options):
            if best is not None and not self._in_time(last_s):
                break
            self.mpc.set_option(regions)
            try:
                sol = self.mpc.solve(request, remaining_s)
            except SolverError:
                continue
            last_s = sol.wall_time_s
            total_s += sol.wall_time_s
            if best is None or sol.objective < best.objective:
                best, self._best_index = sol, i
        if best is not None:
            best = replace(best, wall_time_s=total_s)
        return best


def _leq(plane) -> tuple[tuple[float, float], float]:
    """``a . f <= b`` of a free half-plane, tightened by the clearance."""
    a, b = plane.as_leq()
    return a, b - REGION_CLEARANCE_M


def _split(planes: list[tuple[tuple[float, float], float]]) -> tuple[list, list]:
    return [a for a, _ in planes], [b for _, b in planes]


def _near(keepout, pos) -> bool:
    q = keepout.polygon.closest_point(pos)
    return math.hypot(q[0] - pos[0], q[1] - pos[1]) <= NEAR_KEEPOUT_M


def _best_plane(keepout, footstep, half):
    planes = keepout.free_halfplanes(footstep.heading_rad, *half)
    return max(planes, key=lambda h: h.margin(footstep.pos_world))


def make_step_chooser(scenario: Scenario) -> StepChooser:
    """The step chooser a scenario asks for (the MPC keeps the analytic one as fallback)."""
    robot = scenario.robot
    terrain = Terrain(
        tuple(keepouts_of(scenario.obstacles)),
        0.5 * robot.foot_length_m,
        0.5 * robot.foot_width_m,
        footholds_of(scenario.terrain, scenario.gait.first_swing),
        scenario.terrain.ground,
    )
    analytic = AnalyticStepChooser(robot.reach, terrain, RiseReach.of(robot))
    if scenario.controller.step_chooser == "mpc":
        return MpcStepChooser(robot, scenario.controller.mpc, analytic, terrain=terrain)
    return analytic
