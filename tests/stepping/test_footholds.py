"""Footholds without ground: every footstep lands, sole and all, on a stone; a push the
planned stone cannot absorb is answered on another stone (issue 14)."""

import copy
import math

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from mpc.config.loader import load_scenario
from mpc.run.runner import run_scenario
from tests.helpers import (
    assert_every_footstep_on_a_foothold,
    foothold_of,
    half_sole,
    scenario_footholds,
)


@pytest.mark.parametrize("chooser", ["mpc", "analytic"])
def test_the_biped_crosses_the_stones_at_0_3_mps(chooser):
    sc = load_scenario("stepping_stones", [f"controller.step_chooser={chooser}"])
    result = run_scenario(sc)
    assert not result.fell, result.fall_reason
    assert_every_footstep_on_a_foothold(sc, result)
    holds = scenario_footholds(sc)
    on = [foothold_of(sc, holds, td.actual_xy, td.heading_rad).index for td in result.touchdowns]
    # Every stone is stepped on, in walking order, and the robot stops on the end pad.
    assert on[: len(holds) - 1] == list(range(1, len(holds)))
    assert on[-1] == len(holds) - 1
    if chooser == "mpc":
        assert result.extra["fallbacks"] == 0


@settings(max_examples=6, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(
    seed=st.integers(0, 2**16),
    gap_hi=st.floats(0.12, 0.25),  # the range of gaps: 0.10-0.25 m
    length_lo=st.floats(0.25, 0.30),
    jitter=st.floats(0.0, 0.01),
    height=st.floats(0.0, 0.04),
)
def test_no_footstep_off_a_stone_over_random_layouts(seed, gap_hi, length_lo, jitter, height):
    """Random layouts (stone tops up to +-4 cm apart from the pads): every footstep on a
    stone at its top, every swing clear of the stones (the simulator's check), no fall."""
    sc = copy.deepcopy(load_scenario("stepping_stones"))
    stones = sc.terrain.stepping_stones
    stones.seed, stones.gap_m, stones.length_m = seed, [0.10, gap_hi], [length_lo, 0.35]
    stones.lateral_jitter_m = jitter
    stones.height_m = [-height, height]
    sc.duration_s = 8.0
    sc.validate()
    result = run_scenario(sc)
    assert not result.fell, result.fall_reason
    assert_every_footstep_on_a_foothold(sc, result)
    assert len(result.touchdowns) >= 8


def test_a_push_the_planned_stone_cannot_absorb_is_answered_on_another_stone():
    sc = load_scenario("stones_push")
    result = run_scenario(sc)
    assert not result.fell, result.fall_reason
    assert_every_footstep_on_a_foothold(sc, result)
    holds = scenario_footholds(sc)
    push_t = result.pushes[0].t_s
    after = [td for td in result.touchdowns if td.t >= push_t]
    pushed = after[0]
    planned = foothold_of(sc, holds, pushed.planned_xy, pushed.heading_rad)
    actual = foothold_of(sc, holds, pushed.actual_xy, pushed.heading_rad)
    assert planned is not None and actual is not None
    assert actual.index != planned.index  # backward push: back onto the stone it left
    assert actual.index < planned.index
    # It walks on to the end pad.
    last = foothold_of(sc, holds, result.touchdowns[-1].actual_xy, 0.0)
    assert last.index == len(holds) - 1
    assert len(after) >= 6


def test_the_same_push_on_flat_ground_needs_no_other_stone():
    """Control: the footstep the push calls for lies off the planned stone (the reason
    another stone is needed), measured as the distance from the stone on flat ground."""
    sc = copy.deepcopy(load_scenario("stones_push"))
    holds = scenario_footholds(sc)
    sc.terrain.stepping_stones, sc.terrain.ground = None, True
    result = run_scenario(sc)
    assert not result.fell
    push_t = result.pushes[0].t_s
    pushed = next(td for td in result.touchdowns if td.t >= push_t)
    planned = min(holds, key=lambda f: f.distance_m(tuple(pushed.planned_xy), 0.0, *half_sole(sc)))
    assert planned.distance_m(tuple(pushed.actual_xy), 0.0, *half_sole(sc)) > 0.05


def test_a_push_on_the_stones_is_in_the_summary_footholds(tmp_path):
    from mpc.cli import main

    out = tmp_path / "run"
    assert main(["run", "stones_push", "--out", str(out), "--no-plots"]) == 0
    import json

    summary = json.loads((out / "summary.json").read_text())
    assert len(summary["footholds"]) == 16
    assert summary["footholds"][0]["name"] == "start pad"
    assert all(math.isfinite(v) for f in summary["footholds"] for p in f["vertices"] for v in p)


def _osqp_reference(P, q, A, l, u):
    """The same QP by OSQP itself at tight tolerances, polished (independent of DAQP, the
    MPC's solver); None if OSQP finds it infeasible."""
    import osqp
    import scipy.sparse as sp

    solver = osqp.OSQP()
    solver.setup(
        sp.csc_matrix(np.triu(P)), q, sp.csc_matrix(A), l, u,
        eps_abs=1e-10, eps_rel=1e-10, max_iter=200000, polishing=True, verbose=False,
    )  # fmt: skip
    res = solver.solve(raise_error=False)
    status = str(res.info.status).lower()
    if "infeasible" in status:
        return None
    assert "solved" in status, status
    return res.x


def test_each_foothold_solve_matches_an_independent_solver_and_keeps_the_stone():
    """At the pushed tick, the QP of every candidate stone: DAQP against OSQP at tight
    tolerances (footsteps, cost), the constraint rows separately, and the stone's rows
    hold."""
    from tests.stepping.test_footstep_mpc import dense_qp, walk_until

    sc = load_scenario("stones_push")
    push_t = run_scenario(sc).pushes[0].t_s
    sim = walk_until(sc, push_t + 0.05)
    chooser = sim.controller.chooser
    mpc = chooser.mpc
    options, _ = chooser._foothold_options
    # The stones of its file within reach (the one it left and the planned one); those
    # whose usable region misses the reach range get no solve.
    assert len(options) >= 2
    n_f = 2 * mpc.n_steps
    solved = 0
    for option in options:
        region = option.first_region
        mpc.set_option(option)  # flat stones: the reach rows are the pattern's
        mpc._eval()
        mpc._solver.update(mpc._q, mpc._Px, mpc._Ax, mpc._l, mpc._u)
        sol = mpc._solver.solve()
        P, q, A, l, u = dense_qp(mpc)
        x_ref = _osqp_reference(P, q, A, l, u)
        if not sol.usable:  # DAQP proved this stone infeasible: so must OSQP
            assert x_ref is None
            continue
        assert x_ref is not None
        solved += 1
        np.testing.assert_allclose(sol.x[:n_f], x_ref[:n_f], atol=1e-5)
        cost, cost_ref = (0.5 * x @ P @ x + q @ x for x in (sol.x, x_ref))
        assert cost <= cost_ref + 1e-6 * (1 + abs(cost_ref))
        ax = A @ sol.x
        assert np.max(np.maximum(ax - u, 0) + np.maximum(l - ax, 0)) <= 1e-6
        first = (float(sol.x[0]), float(sol.x[1]))
        assert region.signed_distance(first) <= 1e-6  # the sole on the stone
    assert solved >= 2


@pytest.mark.parametrize("name, rise", [("stairs_up", 0.1), ("stairs_down", -0.1)])
def test_the_biped_climbs_and_descends_the_stairs(name, rise):
    sc = load_scenario(name)
    result = run_scenario(sc)
    assert not result.fell, result.fall_reason
    assert_every_footstep_on_a_foothold(sc, result)
    holds = scenario_footholds(sc)
    for td in result.touchdowns:  # each foot lands on the top of the tread under it
        hold = foothold_of(sc, holds, td.actual_xy, td.heading_rad)
        assert td.height_m == pytest.approx(hold.height_m)
    on = [foothold_of(sc, holds, td.actual_xy, 0.0).index for td in result.touchdowns]
    assert on == sorted(on)  # never a step back down (or up)
    assert on[-1] == len(holds) - 1  # stops on the landing
    assert result.touchdowns[-1].height_m == pytest.approx(6 * rise)
    # One footstep per tread: every tread stepped on.
    assert set(range(1, len(holds) - 1)) <= set(on)
