"""Largest push a standing robot survives per direction: with capture steps and by the
CoP alone (``controller.standing_steps``).

    python benchmarks/stand_push_limits.py [SCENARIO] [--directions 8] [--sim lipm|mujoco]

The scenario's robot stands still (stopped from the start) and takes one 0.1 s push at
1 s; survived: no fall, and standing again at the end with the CoM slower than 0.05 m/s
(mpc.analysis.stand_limit). Upward scan, then bisection on dv = F dt / m [m/s].
"""

from __future__ import annotations

import argparse

from mpc.analysis.stand_limit import max_standing_push
from mpc.config.loader import load_scenario


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("scenario", nargs="?", default="walk")
    parser.add_argument("--directions", type=int, default=8)
    parser.add_argument("--sim", choices=("lipm", "mujoco"))
    args = parser.parse_args()
    sim = [f"simulator.backend={args.sim}"] if args.sim else []
    angles = [360.0 * i / args.directions for i in range(args.directions)]
    print(f"{args.scenario}: standing, a 0.1 s push at 1 s; largest survived dv [m/s]")
    print("direction_deg  capture_steps  cop_only")
    limits = {}
    for steps in (True, False):
        base = load_scenario(
            args.scenario, ["pushes=[]", f"controller.standing_steps={str(steps).lower()}", *sim]
        )
        limits[steps] = [max_standing_push(base, a) for a in angles]
    for a, with_steps, cop_only in zip(angles, limits[True], limits[False], strict=True):
        print(f"{a:13.1f}  {with_steps:13.2f}  {cop_only:8.2f}")


if __name__ == "__main__":
    main()
