"""How far a MuJoCo walk's ground CoP and CMP are from the CoP the controller commands, at
every single-support tick (patent claim 6; docs/mujoco.md)."""

from __future__ import annotations

import math

from mpc.run.runner import RunResult, Simulation, run_simulation

# Ticks before this are the start's, not the steady walk's. [s]
STEADY_AFTER_S = 2.0


def single_support_pivot_errors(
    sim: Simulation, after_s: float = STEADY_AFTER_S
) -> tuple[list[float], list[float], RunResult]:
    """Run ``sim`` (a MuJoCo simulation) to its end; |ground CoP - commanded CoP| and
    |CMP - commanded CoP| [m] at each single-support tick from ``after_s`` on, and the
    run's result."""
    backend = sim.backend
    cop_errors: list[float] = []
    cmp_errors: list[float] = []

    def observe(t_s: float) -> None:
        m = backend.measure()
        if t_s < after_s or m.left.in_contact == m.right.in_contact:
            return
        cop, cmp_ = backend.measured_cop_world(), backend.measured_cmp_world()
        if cop is not None and cmp_ is not None:
            cop_errors.append(math.dist(cop, backend.cop_world))
            cmp_errors.append(math.dist(cmp_, backend.cop_world))

    result = run_simulation(sim, observer=observe)
    return cop_errors, cmp_errors, result
