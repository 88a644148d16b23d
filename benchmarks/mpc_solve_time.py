"""Footstep-MPC wall time per tick (parameters, evaluation, solve, checks) per QP solver.

    python benchmarks/mpc_solve_time.py [SCENARIO] [--duration 20] [--solvers osqp daqp]
                                        [--sim lipm|mujoco]

Runs the scenario (default: walk, with its pushes, on the LIPM simulator) for
``--duration`` seconds with each solver and prints p50 / p99 / max of the MPC's wall time
per tick and of the solver's own time, plus the fallbacks.
"""

from __future__ import annotations

import argparse

from mpc.config.loader import load_scenario
from mpc.qp.solvers import SOLVERS
from mpc.run.runner import run_scenario


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("scenario", nargs="?", default="walk")
    parser.add_argument("--duration", type=float, default=20.0)
    parser.add_argument("--solvers", nargs="+", default=list(SOLVERS))
    parser.add_argument("--sim", choices=("lipm", "mujoco"), default="lipm")
    args = parser.parse_args()
    for solver in args.solvers:
        sc = load_scenario(
            args.scenario,
            [
                f"duration_s={args.duration}",
                "gait.stop_s=null",
                f"controller.mpc.solver={solver}",
                f"simulator.backend={args.sim}",
            ],
        )
        result = run_scenario(sc)
        wall, own = result.extra["mpc_solve_us"], result.extra["qp_solver_time_us"]
        print(
            f"{solver:5s} {sc.name} {args.duration:g} s: MPC per tick p50 {wall['p50']:.1f} us, "
            f"p99 {wall['p99']:.1f} us, max {wall['max']:.0f} us; solver's own time p50 "
            f"{own['p50']:.1f} us, p99 {own['p99']:.1f} us; fallbacks {result.extra['fallbacks']}; "
            f"real-time factor {result.realtime_factor:.0f}x"
        )


if __name__ == "__main__":
    main()
