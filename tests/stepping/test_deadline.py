"""The controller's tick deadline (``controller.mpc.budget_us``)."""

from __future__ import annotations

import time

import numpy as np

from mpc.config.loader import load_scenario
from mpc.qp.solvers import make_solver
from mpc.run.runner import build_simulation, run_simulation
from mpc.stepping import MpcStepChooser, QpSolver
from mpc.stepping.deadline import TickDeadline

# What the artificially slow solver adds to every solve. [s]
SLOW_SOLVE_S = 0.002
# The deadline under test: room for two slow solves, not for three. [us]
BUDGET_US = 5000.0


def test_no_budget_always_allows():
    deadline = TickDeadline(0.0)
    deadline.start()
    assert deadline.allows(1e3)


def test_budget_allows_what_ends_in_time_and_counts_a_tick_once():
    deadline = TickDeadline(BUDGET_US)
    deadline.start()
    assert deadline.allows(0.0)
    assert not deadline.allows(2 * BUDGET_US * 1e-6)
    deadline.hit()
    deadline.hit()
    assert deadline.hits == 1
    deadline.start()
    deadline.hit()
    assert deadline.hits == 2


class SlowSolver(QpSolver):
    """DAQP, SLOW_SOLVE_S slower per solve (busy-waiting: a slow solver holds the core);
    counts the solves of each tick."""

    name = "slow-daqp"

    def __init__(self) -> None:
        self._inner = make_solver("daqp")
        self.solves_this_tick = 0
        self.most_solves_in_a_tick = 0

    def start_tick(self) -> None:
        self.solves_this_tick = 0

    def setup(self, *problem) -> None:
        self._inner.setup(*problem)

    def update(self, *vectors) -> None:
        self._inner.update(*vectors)

    def solve(self):
        end = time.perf_counter() + SLOW_SOLVE_S
        while time.perf_counter() < end:
            pass
        self.solves_this_tick += 1
        self.most_solves_in_a_tick = max(self.most_solves_in_a_tick, self.solves_this_tick)
        return self._inner.solve()


def run_slow(budget_us: float):
    """``push_outward`` on the LIPM (a push toward the swing side: the MPC tries several
    touchdown times) with every QP solve SLOW_SOLVE_S slower."""
    sc = load_scenario(
        "push_outward",
        ["simulator.backend=lipm", "duration_s=6", f"controller.mpc.budget_us={budget_us}"],
    )
    sim = build_simulation(sc)
    chooser = sim.controller.chooser
    assert isinstance(chooser, MpcStepChooser)
    slow = SlowSolver()
    chooser.mpc.use_solver(slow)
    start = chooser.start_tick

    def start_tick() -> None:
        slow.start_tick()
        start()

    chooser.start_tick = start_tick  # type: ignore[method-assign]
    return run_simulation(sim), slow


def test_slow_solver_is_cut_at_the_budget_and_the_robot_walks_on():
    unlimited, slow_unlimited = run_slow(0.0)
    result, slow = run_slow(BUDGET_US)
    # Without a deadline a pushed tick solves once per candidate touchdown time.
    assert slow_unlimited.most_solves_in_a_tick >= 5
    assert unlimited.extra["deadline_hits"] == 0
    # With it: at most the solves that fit the budget, the best answer so far kept.
    most = int(BUDGET_US * 1e-6 / SLOW_SOLVE_S)
    assert 1 <= slow.most_solves_in_a_tick <= most
    assert result.extra["deadline_hits"] > 0
    assert result.extra["fallbacks"] == 0
    assert not result.fell
    assert len(result.touchdowns) >= len(unlimited.touchdowns) - 1
    # The tick's time itself is the solves' (2 ms each) plus the rest's (well under
    # 1 ms), logged; not compared here, as a loaded machine stretches any tick.
    assert np.all(np.isfinite(result.log.column("controller_us")))
