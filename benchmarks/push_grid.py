"""Push survival on a grid of sizes, per direction and phase: compare two settings on the
same trials (the sweep's first-fall limit can move with any rounding change).

    python benchmarks/push_grid.py [SCENARIO] --sim mujoco --angles 135 180 --phases 0.25
        --dv 0.5 0.9 0.025 [--timing mechanical] [--set FIELD=VALUE ...] [--jobs 2]
        [--json FILE]

Prints, per cell, the pushes survived (``#``) and fallen (``.``) from the smallest up,
the share survived, the largest push with all below it survived, and the largest
survived [m/s]. ``--json`` writes them (refuses a path that exists).
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from mpc.analysis.push_grid import push_sizes, survival_grid
from mpc.analysis.push_limit import PushTrial
from mpc.config.loader import load_scenario
from mpc.run.outdir import write_atomically


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("scenario", nargs="?", default="walk")
    parser.add_argument("--sim", choices=("lipm", "mujoco"), default="lipm")
    parser.add_argument("--angles", type=float, nargs="+", default=[0.0, 90.0, 180.0, 270.0])
    parser.add_argument("--phases", type=float, nargs="+", default=[0.5])
    parser.add_argument("--step", type=int, default=8, help="index of the pushed step")
    parser.add_argument(
        "--dv", type=float, nargs=3, metavar=("LO", "HI", "STEP"), required=True, help="[m/s]"
    )
    parser.add_argument("--timing", choices=("mechanical", "clock"), default="mechanical")
    parser.add_argument("--set", action="append", default=[], metavar="FIELD=VALUE")
    parser.add_argument("--jobs", type=int, default=None, help="processes (default: all cores)")
    parser.add_argument("--json", type=Path, help="write the cells here (a new file)")
    args = parser.parse_args()
    if args.json is not None and args.json.exists():
        sys.exit(f"push_grid: {args.json} exists; give a new path")
    try:
        sizes = push_sizes(*args.dv)
    except ValueError as err:
        sys.exit(f"push_grid: --dv: {err}")
    base = load_scenario(args.scenario, [f"simulator.backend={args.sim}", *args.set])
    trials = [PushTrial(a, step=args.step, phase=p) for p in args.phases for a in args.angles]

    def progress(done: int, total: int) -> None:
        print(f"\r{done}/{total} runs", end="", file=sys.stderr, flush=True)

    cells = survival_grid(base, trials, sizes, args.timing, args.jobs, progress)
    print(file=sys.stderr)
    print(f"{base.name} on {args.sim}, {args.timing} timing, pushes {sizes[0]}-{sizes[-1]} m/s")
    print("angle  phase  survived (smallest first)  share  all-to  largest")
    for c in cells:
        row = "".join("#" if ok else "." for ok in c.survived)
        share, all_to, top = c.survived_fraction, c.all_survived_to_mps, c.largest_survived_mps
        print(
            f"{c.trial.direction_deg:5.0f}  {c.trial.phase:5.2f}  {row:24s}  "
            f"{share:5.2f}  {all_to:6.3f}  {top:7.3f}"
        )
    if args.json is not None:
        out = {
            "scenario": base.name,
            "sim": args.sim,
            "timing": args.timing,
            "set": args.set,
            "dv_mps": list(sizes),
            "cells": [
                {
                    "direction_deg": c.trial.direction_deg,
                    "phase": c.trial.phase,
                    "survived": list(c.survived),
                    "survived_fraction": c.survived_fraction,
                    "all_survived_to_mps": c.all_survived_to_mps,
                    "largest_survived_mps": c.largest_survived_mps,
                }
                for c in cells
            ],
        }
        write_atomically(
            args.json, lambda tmp: Path(tmp).write_text(json.dumps(out, indent=1) + "\n")
        )


if __name__ == "__main__":
    main()
