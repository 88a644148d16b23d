"""The analytic step chooser: footsteps stay reachable, one-step recovery holds."""

import math
from dataclasses import replace

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from mpc.config.schema import ReachConfig
from mpc.geometry.regions import reach_polygon_world
from mpc.lipm.estimator import CpRay
from mpc.lipm.model import omega
from mpc.lipm.nominal import nominal_offsets
from mpc.pattern.footstep import Footstep
from mpc.stepping.analytic import AnalyticStepChooser, parabola_vertex, step_candidates
from mpc.stepping.choice import StepRequest
from tests.helpers import rk4_step

W = omega(0.85)
T = 0.5
REACH = ReachConfig()
STANCE = Footstep((0.0, -0.1), 0.0, "right", stance_s=T)
PLANNED = Footstep((0.25, 0.1), 0.0, "left", stance_s=T)
OFF = nominal_offsets(0.25, 0.2, T, W)
B_START = (OFF.forward_start_m, -OFF.lateral_start_m)  # threshold minus next CoP
THETA0 = (PLANNED.pos_world[0] + B_START[0], PLANNED.pos_world[1] + B_START[1])


def request(cp, elapsed=0.2, times=None):
    remaining = times or list(np.linspace(max(0.25 - elapsed, 0.0), 0.8 - elapsed, 31))
    return StepRequest(
        ray=CpRay(STANCE.cop_world, cp),
        w=W,
        stance=STANCE,
        planned=PLANNED,
        b_start_world=B_START,
        remaining_s=remaining,
        nominal_remaining_s=T - elapsed,
    )


def nominal_cp(elapsed):
    p = np.array(STANCE.cop_world)
    return tuple(p + (np.array(THETA0) - p) * math.exp(-W * (T - elapsed)))


def test_nominal_state_keeps_planned_footstep():
    elapsed = 0.2
    choice = AnalyticStepChooser(REACH).choose(request(nominal_cp(elapsed), elapsed, [T - elapsed]))
    assert not choice.adjusted
    assert choice.footstep.pos_world == pytest.approx(PLANNED.pos_world, abs=1e-9)
    assert choice.threshold_world == pytest.approx(THETA0, abs=1e-9)


@given(dx=st.floats(-0.3, 0.6), dy=st.floats(-0.4, 0.4), elapsed=st.floats(0.0, 0.79))
def test_chosen_footstep_is_reachable_and_finite(dx, dy, elapsed):
    cp0 = nominal_cp(min(elapsed, T))
    cp = (cp0[0] + dx, cp0[1] + dy)
    choice = AnalyticStepChooser(REACH).choose(request(cp, elapsed))
    assert all(math.isfinite(v) for v in (*choice.footstep.pos_world, *choice.threshold_world))
    assert reach_polygon_world(REACH, STANCE).contains(choice.footstep.pos_world, tol_m=1e-9)


@given(dx=st.floats(-0.05, 0.15), dy=st.floats(-0.05, 0.1))
def test_candidates_in_region_return_cp_in_one_step(dx, dy):
    cp0 = nominal_cp(0.2)
    req = request((cp0[0] + dx, cp0[1] + dy))
    for cand in step_candidates(req, REACH):
        if not cand.in_region:
            continue
        # Land at the candidate at its threshold; hold the CoP there for one nominal step,
        # integrating the CP's dynamics xi' = w (xi - cop) numerically (not the closed
        # form the chooser uses): the CP ends where the pattern has it, B_START grown
        # over the step, ahead of that CoP.
        cop = np.array(cand.foot_world)  # PLANNED has a zero CoP offset
        xi = np.array(cand.threshold_world)
        n = 100  # RK4's error here: about 1e-11 m
        for _ in range(n):
            xi = rk4_step(lambda x, c=cop: W * (x - c), xi, T / n)
        b_end = np.array(B_START) * math.exp(W * T)
        np.testing.assert_allclose(xi - cop, b_end, atol=1e-7)


def test_forward_push_chooses_earlier_touchdown():
    cp0 = nominal_cp(0.2)
    choice = AnalyticStepChooser(REACH).choose(request((cp0[0] + 0.08, cp0[1])))
    assert choice.remaining_s < T - 0.2


@given(
    x0=st.floats(-1.0, 1.0),
    d0=st.floats(0.01, 0.5),
    d2=st.floats(0.01, 0.5),
    vertex=st.floats(-0.99, 0.99),
    curvature=st.floats(0.1, 100.0),
)
def test_parabola_vertex_recovers_the_minimum_of_a_quadratic(x0, d0, d2, vertex, curvature):
    x1, x2 = x0 + d0, x0 + d0 + d2
    xv = x0 + (0.5 + 0.5 * vertex) * (x2 - x0)  # somewhere inside the bracket
    f = lambda x: curvature * (x - xv) ** 2 + 3.0  # noqa: E731
    got = parabola_vertex(x0, f(x0), x1, f(x1), x2, f(x2))
    assert got == pytest.approx(xv, abs=1e-9 * (1.0 + abs(xv)))


def test_parabola_vertex_of_collinear_points_is_none():
    assert parabola_vertex(0.0, 1.0, 1.0, 2.0, 2.0, 3.0) is None


@given(dx=st.floats(0.0, 0.1), dy=st.floats(-0.03, 0.03))
def test_refined_touchdown_time_costs_no_more_than_the_best_grid_time(dx, dy):
    cp0 = nominal_cp(0.2)
    req = request((cp0[0] + dx, cp0[1] + dy))
    grid_best = min(c.cost for c in step_candidates(req, REACH))
    choice = AnalyticStepChooser(REACH).choose(req)
    chosen = step_candidates(replace(req, remaining_s=(choice.remaining_s,)), REACH)[0]
    assert chosen.cost <= grid_best + 1e-12


def test_chosen_touchdown_time_moves_continuously_with_the_cp():
    # On the 31-time grid (18.3 ms apart) the cheapest time jumps by whole grid steps;
    # refined, each 1 mm of CP moves the chosen time by about 2 ms, steadily.
    cp0 = nominal_cp(0.2)
    chooser = AnalyticStepChooser(REACH)
    times = [
        chooser.choose(request((cp0[0] + 0.05 + 0.001 * k, cp0[1]))).remaining_s for k in range(20)
    ]
    steps = np.diff(times)
    assert np.all(steps < 0.0)  # a CP further ahead lands sooner, every time
    assert np.abs(steps).max() < 0.25 * (0.8 - 0.25) / 30
