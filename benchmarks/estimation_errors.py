"""The state estimator's errors against the simulator's truth (docs/estimation.md).

    python benchmarks/estimation_errors.py [--duration S] [--jobs J] [--json OUT]
                                           [--only NAME ...]

Runs each scenario below in MuJoCo with ``simulator.state=estimated`` (its pushes as the
scenario has them, for ``--duration`` seconds of simulated time, default the scenario's
own; over 30 s a drift measure: no pushes and no stop, the walk goes on to the end) and
prints a Markdown table of summary.json's ``estimate_error``: the CP's error in
the world and relative to the feet (RMS, max), the base's velocity (RMS, max), its
orientation (RMS) and its position's drift at the end, with the run's outcome and wall
time beside the same run on the oracle (the loop's cost of estimating).
"""

from __future__ import annotations

import argparse
import json
import time
from pathlib import Path

from mpc.analysis.engines import run_tasks
from mpc.config.loader import load_scenario
from mpc.run.outdir import atomic_write_text
from mpc.run.runner import run_scenario

SCENARIOS = ("g1_walk", "g1_push", "walk", "spot_trot", "trot")
# A run longer than this is a drift measure: unpushed, walking to its end [s].
LONG_S = 30.0


def measure(name: str, state: str, duration: float | None) -> dict:
    overrides = [f"simulator.state={state}"]
    if duration is not None:
        overrides.append(f"duration_s={duration}")
        if duration > LONG_S:  # the drift of a long walk: no pushes, no stop
            overrides += ["pushes=[]", "gait.stop_s=null"]
    scenario = load_scenario(name, overrides)
    t0 = time.perf_counter()
    result = run_scenario(scenario)
    wall = time.perf_counter() - t0
    return {
        "scenario": name,
        "state": state,
        "sim_s": result.sim_time_s,
        "wall_s": wall,
        "fell": result.fell,
        "steps": len(result.touchdowns),
        "estimate_error": result.extra.get("estimate_error"),
        "estimator": result.extra.get("estimator"),
    }


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument(
        "--duration",
        type=float,
        default=None,
        help="simulated seconds (over 30: unpushed and not stopping, for the drift; "
        "default: the scenario's own)",
    )
    ap.add_argument("--jobs", type=int, default=1)
    ap.add_argument("--json", default=None)
    ap.add_argument("--only", nargs="*", default=None)
    args = ap.parse_args()
    names = [n for n in SCENARIOS if not args.only or n in args.only]
    if args.duration is not None and args.duration > LONG_S:  # g1_push unpushed is g1_walk
        names = [n for n in names if n != "g1_push"]
    tasks = [(n, s, args.duration) for n in names for s in ("estimated", "oracle")]
    rows = [row for _, row in run_tasks(measure, tasks, jobs=args.jobs)]
    by = {(r["scenario"], r["state"]): r for r in rows}
    print(
        "| scenario | sim [s] | CP world RMS / max [mm] | CP to feet RMS / max [mm] | "
        "base vel RMS / max [mm/s] | orientation RMS [mrad] | drift [mm] | fell "
        "(est / oracle) | wall est / oracle [s] |"
    )
    print("|---|---|---|---|---|---|---|---|---|")
    for n in names:
        e, o = by[(n, "estimated")], by[(n, "oracle")]
        err = e["estimate_error"]
        print(
            f"| {n} | {e['sim_s']:.0f} | {1e3 * err['cp_rms_m']:.1f} / {1e3 * err['cp_max_m']:.1f}"
            f" | {1e3 * err['cp_to_feet_rms_m']:.1f} / {1e3 * err['cp_to_feet_max_m']:.1f}"
            f" | {1e3 * err['base_vel_rms_mps']:.1f} / {1e3 * err['base_vel_max_mps']:.1f}"
            f" | {1e3 * err['orientation_rms_rad']:.1f} | {1e3 * err['position_drift_m']:.0f}"
            f" | {e['fell']} / {o['fell']} | {e['wall_s']:.1f} / {o['wall_s']:.1f} |"
        )
    if args.json:
        atomic_write_text(Path(args.json), json.dumps(rows, indent=1) + "\n")


if __name__ == "__main__":
    main()
