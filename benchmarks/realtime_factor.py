"""Real-time factor of the closed loop (controller + simulator) on a scenario.

    python benchmarks/realtime_factor.py [SCENARIO] [--repeats N] [--timing mechanical|clock]
                                         [--sim lipm|mujoco]

With ``--sim mujoco`` the loop is physics, whole-body control and the MPC.

Runs the scenario N times (the loop only: no plots or file writing, as in
``summary.json``'s ``realtime_factor``) and prints the median and p99 of the real-time
factor and of the wall time per control tick, and of the controller's time per tick over
every tick of every run (median, p99, max; the ``controller_us`` column).
"""

from __future__ import annotations

import argparse

import numpy as np

from mpc.config.loader import DEFAULT_SCENARIO, load_scenario
from mpc.run.runner import run_scenario


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("scenario", nargs="?", default=DEFAULT_SCENARIO)
    parser.add_argument("--repeats", type=int, default=20)
    parser.add_argument("--timing", choices=("mechanical", "clock"))
    parser.add_argument("--sim", choices=("lipm", "mujoco"))
    parser.add_argument("--set", action="append", default=[])
    args = parser.parse_args()
    overrides = [f"controller.timing={args.timing}"] if args.timing else []
    if args.sim:
        overrides.append(f"simulator.backend={args.sim}")
    overrides += args.set
    scenario = load_scenario(args.scenario, overrides)
    run_scenario(scenario)  # warm up imports and caches
    factors, tick_us, controller_us = [], [], []
    for _ in range(args.repeats):
        result = run_scenario(scenario)
        controller_us.append(result.log.column("controller_us"))
        factors.append(result.realtime_factor)
        ticks = result.sim_time_s * scenario.controller.rate_hz
        tick_us.append(1e6 * result.wall_time_s / ticks)
    f, t = np.array(factors), np.array(tick_us)
    print(
        f"{scenario.name} ({scenario.controller.timing}, {scenario.simulator.backend}, "
        f"{scenario.duration_s:g} s at {scenario.controller.rate_hz:g} Hz), {args.repeats} runs"
    )
    # The p99 of the real-time factor is its slow tail: the 1st percentile.
    print(
        f"  real-time factor: median {np.median(f):.1f}x, p99 (slowest) {np.percentile(f, 1):.1f}x"
    )
    print(f"  wall time per tick: median {np.median(t):.1f} us, p99 {np.percentile(t, 99):.1f} us")
    c = np.concatenate(controller_us)  # each tick's controller time, as the loop logs it
    print(
        f"  controller step alone: median {np.median(c):.1f} us, "
        f"p99 {np.percentile(c, 99):.1f} us, max {c.max():.1f} us"
    )


if __name__ == "__main__":
    main()
