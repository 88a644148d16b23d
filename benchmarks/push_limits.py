"""Largest survivable 0.1 s push per direction, mechanical vs clock timing.

    python benchmarks/push_limits.py [SCENARIO] [--directions 8] [--phase 0.5] [--step 8]
                                     [--sim lipm|mujoco]

Bisection on dv = F dt / m (mpc.analysis.push_limit); prints one row per direction.
"""

from __future__ import annotations

import argparse

from mpc.analysis.push_limit import PushTrial, max_survivable_push
from mpc.config.loader import load_scenario


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("scenario", nargs="?", default="walk")
    parser.add_argument("--directions", type=int, default=8)
    parser.add_argument("--phase", type=float, default=0.5)
    parser.add_argument("--step", type=int, default=8)
    parser.add_argument("--sim", choices=("lipm", "mujoco"), default="lipm")
    args = parser.parse_args()
    # The scenario's own pushes and stop are replaced by the trial's push.
    overrides = ["pushes=[]", "gait.stop_s=null", f"simulator.backend={args.sim}"]
    base = load_scenario(args.scenario, overrides)
    print(f"{base.name}: push at step {args.step}, phase {args.phase}, 0.1 s; dv [m/s]")
    print("direction_deg  mechanical  clock  mechanical/clock")
    for i in range(args.directions):
        d = 360.0 * i / args.directions
        trial = PushTrial(direction_deg=d, step=args.step, phase=args.phase)
        mech = max_survivable_push(base, trial, "mechanical")
        clock = max_survivable_push(base, trial, "clock")
        ratio = mech / clock if clock > 0 else float("inf")
        print(f"{d:13.1f}  {mech:10.2f}  {clock:5.2f}  {ratio:16.2f}")


if __name__ == "__main__":
    main()
