"""The footstep MPC against independent solves, its invariants, and its fallback."""

import copy
import math
from dataclasses import replace

import numpy as np
import pytest
import scipy.optimize as so
from hypothesis import given, settings
from hypothesis import strategies as st

from mpc.config.loader import load_scenario
from mpc.config.schema import PushConfig, Scenario
from mpc.errors import SolverError
from mpc.geometry.regions import reach_polygon_world
from mpc.geometry.swing_reach import SwingReach
from mpc.pattern.footstep import Footstep
from mpc.qp.solvers import BackedUpSolver
from mpc.run.runner import build_simulation, run_scenario, run_simulation
from mpc.stepping import FootstepMpc, MpcStepChooser, QpSolution, QpSolver
from mpc.stepping.analytic import AnalyticStepChooser

# OSQP is approximate (eps 1e-5): footsteps agree with an exact solve to 1 mm; constraint
# violation is checked on its own.
FOOTSTEP_TOL_M = 1e-3
VIOLATION_TOL = 1e-4


def dense_qp(mpc: FootstepMpc):
    qp = mpc.qp
    P = qp.P_pattern.copy()
    P.data[:] = mpc._Px
    P = P.toarray()
    P = P + P.T - np.diag(np.diag(P))
    A = qp.A_pattern.copy()
    A.data[:] = mpc._Ax
    return P, mpc._q.copy(), A.toarray(), mpc._l.copy(), mpc._u.copy()


def slsqp(P, q, A, l, u, x0):
    """An independent solve of the same QP (scipy's SLSQP, exact active set)."""
    # Rows with l == u are equalities: as two opposed inequalities they leave SLSQP's
    # line search no interior direction ("positive directional derivative").
    eq = np.abs(u - l) <= 1e-12
    finite_u, finite_l = (u < 1e19) & ~eq, (l > -1e19) & ~eq
    cons = [
        {"type": "eq", "fun": lambda x: (A @ x - l)[eq], "jac": lambda x: A[eq]},
        {"type": "ineq", "fun": lambda x: (u - A @ x)[finite_u], "jac": lambda x: -A[finite_u]},
        {"type": "ineq", "fun": lambda x: (A @ x - l)[finite_l], "jac": lambda x: A[finite_l]},
    ]
    res = so.minimize(
        lambda x: 0.5 * x @ P @ x + q @ x,
        x0,
        jac=lambda x: P @ x + q,
        constraints=cons,
        method="SLSQP",
        options={"ftol": 1e-14, "maxiter": 1000},
    )
    assert res.success, res.message
    return res.x


def walk_until(sc: Scenario, t_s: float):
    """A simulation advanced to ``t_s``, its MPC holding that tick's problem."""
    sim = build_simulation(sc)
    run_simulation(sim, until_s=t_s)
    return sim


def last_request(sc: Scenario, t_s: float):
    """A simulation advanced to ``t_s`` and the last request its step chooser saw."""
    sim = build_simulation(sc)
    chooser = sim.controller.chooser
    seen = []
    choose = chooser.choose
    chooser.choose = lambda req: (seen.append(req), choose(req))[1]
    run_simulation(sim, until_s=t_s)
    return sim, seen[-1]


def pushed(dv_mps, direction_deg, phase=0.5, step=3, duration_s=5.0):
    sc = Scenario(name="mpc-test", duration_s=duration_s)
    sc.pushes = [
        PushConfig(
            step=step,
            phase=phase,
            direction_deg=direction_deg,
            magnitude_n=dv_mps * 600.0,
            duration_s=0.1,
        )
    ]
    sc.validate()
    return sc


@pytest.mark.parametrize("solver", ["daqp", "osqp"])
@pytest.mark.parametrize(
    "t_s, dv, direction", [(2.0, 0.0, 0.0), (2.62, 0.6, 0.0), (2.62, 0.5, 90.0), (2.62, 0.4, 250.0)]
)
def test_matches_independent_solver(t_s, dv, direction, solver):
    sc = pushed(dv, direction)
    sc.controller.mpc.solver = solver
    sim = walk_until(sc, t_s)
    mpc = sim.controller.chooser.mpc
    assert mpc.solver_name == solver
    sol = mpc._solver.solve()  # the tick's problem, warm
    P, q, A, l, u = dense_qp(mpc)
    x_ref = slsqp(P, q, A, l, u, np.zeros(mpc.qp.n))
    n_f = 2 * mpc.n_steps
    np.testing.assert_allclose(sol.x[:n_f], x_ref[:n_f], atol=FOOTSTEP_TOL_M)
    # Optimality: the cost is no worse than the exact one beyond OSQP's tolerance.
    cost = lambda x: 0.5 * x @ P @ x + q @ x  # noqa: E731
    assert cost(sol.x) <= cost(x_ref) + 1e-3 * (1 + abs(cost(x_ref)))
    # Feasibility, separately.
    ax = A @ sol.x
    assert np.max(np.maximum(ax - u, 0) + np.maximum(l - ax, 0)) <= VIOLATION_TOL


def test_daqp_matches_osqp():
    from mpc.qp.solvers import OsqpSolver

    sim = walk_until(pushed(0.6, 30.0), 2.62)
    mpc = sim.controller.chooser.mpc
    assert mpc.solver_name == "daqp"
    _, q, _, l, u = dense_qp(mpc)
    osqp = OsqpSolver()
    osqp.setup(mpc.qp.P_pattern.copy(), q, mpc.qp.A_pattern.copy(), l, u)
    osqp.update(q, mpc._Px, mpc._Ax, l, u)
    got = osqp.solve()
    assert got.ok
    ref = mpc._solver.solve()
    np.testing.assert_allclose(
        got.x[: 2 * mpc.n_steps], ref.x[: 2 * mpc.n_steps], atol=FOOTSTEP_TOL_M
    )


def test_reproduces_nominal_pattern_without_disturbance():
    sc = Scenario(name="nominal", duration_s=12.0)
    sc.validate()
    result = run_scenario(sc)
    assert result.extra["fallbacks"] == 0
    for td in result.touchdowns:
        assert math.dist(td.actual_xy, td.planned_xy) < FOOTSTEP_TOL_M
        assert td.swing_duration_s == pytest.approx(sc.gait.swing_period_s, rel=0.01)


def test_turn_reach_regions_rotate_with_heading():
    sc = load_scenario("turn")
    result = run_scenario(sc)
    assert not result.fell
    feet = {f.side: f for f in result.initial_feet}
    rotated_needed = False
    for td in result.touchdowns:
        stance = feet["right" if td.foot == "left" else "left"]
        assert reach_polygon_world(sc.robot.reach, stance).contains(tuple(td.actual_xy), tol_m=1e-9)
        unrotated = reach_polygon_world(
            sc.robot.reach, Footstep(stance.pos_world, 0.0, stance.side)
        )
        rotated_needed |= not unrotated.contains(tuple(td.actual_xy), tol_m=1e-9)
        feet[td.foot] = Footstep(tuple(td.actual_xy), td.heading_rad, td.foot)
    # After the turn the footsteps lie where an unrotated reach box would not allow them.
    assert rotated_needed


class FailingSolver(QpSolver):
    """Fails every other solve: raises, or reports an unsolved status."""

    name = "failing"

    def __init__(self):
        self.calls = 0

    def setup(self, P_upper, q, A, l, u):
        pass

    def update(self, q, Px, Ax, l, u):
        pass

    def solve(self):
        self.calls += 1
        if self.calls % 2:
            raise SolverError("injected failure")
        return QpSolution(None, False, "injected infeasible", 0.0, 0)


def test_injected_failure_falls_back_and_keeps_walking():
    sc = pushed(0.5, 0.0, duration_s=8.0)
    sim = build_simulation(sc)
    chooser = sim.controller.chooser
    assert isinstance(chooser, MpcStepChooser)
    # The backup solver fails as well.
    chooser.mpc.use_solver(BackedUpSolver(FailingSolver(), FailingSolver))
    result = run_simulation(sim)
    assert not result.fell
    assert result.extra["fallbacks"] > 100
    assert len(result.touchdowns) >= 12
    assert np.all(np.isfinite(result.log.data[:, :13]))


def test_solver_names_are_checked():
    from mpc.errors import ConfigError
    from mpc.qp.solvers import make_solver

    with pytest.raises(ConfigError, match="available: osqp, daqp"):
        make_solver("gurobi")
    sc = copy.deepcopy(Scenario())
    sc.controller.mpc.solver = "cvx"  # type: ignore[assignment]
    with pytest.raises(ConfigError, match=r"controller\.mpc\.solver"):
        sc.validate()


@settings(max_examples=50, deadline=None)
@given(
    cop=st.tuples(st.floats(-0.2, 0.2), st.floats(-0.2, 0.2)),
    c=st.tuples(st.floats(-0.2, 0.2), st.floats(-0.2, 0.2)),
    r=st.floats(0.0, 0.4),
    push_s=st.floats(0.0, 0.1),
)
def test_pushed_cp_now_gives_the_pushed_cp_at_contact_for_any_cop(cop, c, r, push_s):
    """The QP's ``xi_1 = c + (xi_now - c) E_0`` with the push folded into ``xi_now`` is the
    pushed ray's CP at contact, whatever stance CoP ``c`` the QP picks."""
    from mpc.lipm.estimator import PushedCpRay
    from mpc.lipm.model import omega
    from mpc.stepping.footstep_mpc import _pushed_cp_now

    w = omega(0.85)
    cp = (0.05, 0.03)
    xi_now = _pushed_cp_now(PushedCpRay(cop, cp, (2.0, 9.0), push_s), r, w)
    e0 = math.exp(w * r)
    got = (c[0] + (xi_now[0] - c[0]) * e0, c[1] + (xi_now[1] - c[1]) * e0)
    want = PushedCpRay(c, cp, (2.0, 9.0), push_s).at(r, w)
    np.testing.assert_allclose(got, want, atol=1e-12)


def test_touchdown_time_search_keeps_the_cheapest_candidate():
    """During a sideways push toward the swing side the MPC tries several touchdown times;
    the time it returns is the one with the lowest cost (QP objective + timing term)."""
    sc = pushed(1.2, 270.0)
    sim = build_simulation(sc)
    chooser = sim.controller.chooser
    tried: list[tuple[float, float]] = []
    inner = chooser.mpc.solve

    def recording_solve(request, remaining_s):
        sol = inner(request, remaining_s)
        tried.append((remaining_s, sol.objective, request.nominal_remaining_s))
        return sol

    chooser.mpc.solve = recording_solve
    outer = chooser.choose
    searched = 0
    w_t = sc.controller.mpc.timing_weight

    def checking_choose(request):
        tried.clear()
        choice = outer(request)
        if len(tried) > 1:
            nonlocal searched
            searched += 1
            costs = {r: obj + w_t * (r - nom) ** 2 for r, obj, nom in tried}
            assert choice.remaining_s == min(costs, key=costs.get)
            assert len(costs) <= sc.controller.mpc.time_candidates + 1
        return choice

    chooser.choose = checking_choose
    result = run_simulation(sim)
    assert searched > 0
    assert not result.fell


def test_first_footstep_stays_where_the_swing_foot_can_get_to():
    sim, req = last_request(pushed(0.6, 0.0), 2.62)
    chooser = sim.controller.chooser
    r = 0.12
    # A swing foot 15 cm short of the pattern's footstep, moving at 1 m/s: in 0.12 s it
    # reaches only 4-12 cm short of it.
    px, py = req.planned.pos_world
    swing = SwingReach((px - 0.15, py), (1.0, 0.0), 30.0)
    lo, hi = swing.box(r)
    assert hi[0] < px  # the constraint binds
    request = replace(req, swing=swing, remaining_s=(r,))
    sol = chooser.mpc.solve(request, r)
    analytic = AnalyticStepChooser(sim.scenario.robot.reach).choose(request)
    reach = reach_polygon_world(sim.scenario.robot.reach, req.stance)
    for foot in (sol.footstep.pos_world, analytic.footstep.pos_world):
        assert lo[0] - 1e-9 <= foot[0] <= hi[0] + 1e-9
        assert lo[1] - 1e-9 <= foot[1] <= hi[1] + 1e-9
        assert reach.contains(foot, tol_m=1e-9)
    # The QP itself honours it, not only the clip after it.
    assert lo[0] - VIOLATION_TOL <= sol.feet_world[0, 0] <= hi[0] + VIOLATION_TOL


class UnsolvedOsqp(QpSolver):
    """OSQP that never reports a solution (as on an ill-conditioned QP near touchdown)."""

    name = "osqp"

    def setup(self, P_upper, q, A, l, u):
        pass

    def update(self, q, Px, Ax, l, u):
        pass

    def solve(self):
        return QpSolution(None, False, "maximum iterations reached", 0.0, 4000)


def test_backup_solver_takes_over_when_osqp_does_not_converge():
    sc = pushed(0.5, 0.0, duration_s=6.0)
    sc.controller.mpc.solver = "osqp"
    reference = run_scenario(sc)
    sim = build_simulation(sc)
    mpc = sim.controller.chooser.mpc
    mpc._solver.primary = UnsolvedOsqp()  # the MPC's own backup policy stays
    result = run_simulation(sim)
    assert result.extra["fallbacks"] == 0  # no analytic fallback: DAQP solved every QP
    assert result.extra["mpc_backup_solves"] > 100
    assert not result.fell
    # The same QPs solved exactly: the same footsteps as with OSQP, to OSQP's accuracy.
    assert len(result.touchdowns) == len(reference.touchdowns)
    for got, ref in zip(result.touchdowns, reference.touchdowns, strict=True):
        assert math.dist(got.actual_xy, ref.actual_xy) < FOOTSTEP_TOL_M


@pytest.mark.parametrize("solver", ["daqp", "osqp"])
def test_solvers_are_set_up_before_the_first_tick(solver, monkeypatch):
    """The MPC sets its solver and the backup up when it is built (their setup took ~1 ms,
    the first tick's whole cost); the first solve then hands over the plan's matrices. With
    DAQP (exact) the run is the same to the last bit as with the setup on the first tick;
    with OSQP to its tolerance (its scaling comes from the setup's matrices)."""
    sc = pushed(0.5, 0.0)
    sc.controller.mpc.solver = solver
    eager = build_simulation(sc)
    mpc = eager.controller.chooser.mpc
    assert mpc._is_setup and mpc._solver._backup_is_setup
    run_simulation(eager, until_s=2.62)
    monkeypatch.setattr(FootstepMpc, "_setup_solver", lambda self: None)
    lazy = walk_until(sc, 2.62)
    a, b = mpc._solver.solve(), lazy.controller.chooser.mpc._solver.solve()
    if solver == "daqp":
        np.testing.assert_array_equal(a.x, b.x)
    else:
        np.testing.assert_allclose(a.x, b.x, atol=FOOTSTEP_TOL_M)


def test_first_footstep_stays_within_its_legs_reach_of_the_com_at_contact():
    from mpc.geometry.leg_reach import LegReach
    from mpc.stepping.formulation import LEG_POLYGON_SIDES, leg_polygon_radius

    sim, req = last_request(pushed(0.6, 45.0), 2.62)
    chooser = sim.controller.chooser
    r = 0.05
    # The CoM 0.35 m behind the stance foot, a leg that reaches 0.3 m: the footstep the QP
    # takes without the constraint is out of reach at contact.
    lean = 0.3
    sx, sy = req.stance.pos_world
    leg = LegReach((sx - 0.35, sy), (0.0, 0.0), req.stance.cop_world, req.w, lean)
    com = leg.com_at(r)
    free = chooser.mpc.solve(replace(req, leg=None, remaining_s=(r,)), r)
    assert math.dist(free.feet_world[0], com) > lean + 0.05
    request = replace(req, leg=leg, remaining_s=(r,))
    sol = chooser.mpc.solve(request, r)
    # The QP's own footstep lies in the polygon (inside the disc), not only after a clip.
    circumradius = leg_polygon_radius(lean) / math.cos(math.pi / LEG_POLYGON_SIDES)
    assert math.dist(sol.feet_world[0], com) <= circumradius + VIOLATION_TOL
    analytic = AnalyticStepChooser(sim.scenario.robot.reach).choose(request)
    reach = reach_polygon_world(sim.scenario.robot.reach, req.stance)
    for foot in (sol.footstep.pos_world, analytic.footstep.pos_world):
        assert math.dist(foot, com) <= lean + VIOLATION_TOL
        assert reach.contains(foot, tol_m=1e-9)
    # Same problem, a second solver (scipy's SLSQP) agrees.
    P, q, A, l, u = dense_qp(chooser.mpc)
    x_ref = slsqp(P, q, A, l, u, np.zeros(chooser.mpc.qp.n))
    np.testing.assert_allclose(sol.x[:2], x_ref[:2], atol=FOOTSTEP_TOL_M)
