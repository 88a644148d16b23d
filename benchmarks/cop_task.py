"""The whole-body QP's CoP task against the CP's return and standing balance
(docs/mujoco.md's table).

    python benchmarks/cop_task.py [--jobs J] [--json OUT]

For each (``wbc.w_cop``, ``wbc.cop_fade_m``) below, on the MuJoCo biped with
``MujocoSimulator.set_wbc_gains``: the ground CoP's and the CMP's distance from the
commanded CoP in single support of a steady 6 s walk (median / 95th percentile, cm;
mpc.analysis.pivot_errors); |CP - pattern threshold| at the second touchdown after a
300 N, 0.1 s forward push at mid-swing of step 8 (cm; mpc.analysis.cp_return); and
whether `stand_push` (8 pushes) stands, with its number of capture steps.
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import numpy as np

from mpc.analysis.cp_return import threshold_update_and_return
from mpc.analysis.engines import run_tasks
from mpc.analysis.pivot_errors import single_support_pivot_errors
from mpc.config.loader import load_scenario
from mpc.run.outdir import atomic_write_text
from mpc.run.runner import build_simulation, run_simulation

# (w_cop, cop_fade_m): the shipped biped (0), and the settings of docs/mujoco.md's table.
SETTINGS = (
    (0.0, 0.02),
    (3e5, 0.02),
    (5e5, 0.04),
    (7e5, 0.03),
    (7e5, 0.04),
    (1e6, 0.02),
    (1e6, 0.03),
    (1e6, 0.04),
)
FORWARD_PUSH = (
    "pushes=[{step: 8, phase: 0.5, direction: forward, magnitude_n: 300.0, duration_s: 0.1}]"
)


def _with_gains(scenario_name: str, overrides: list[str], w_cop: float, fade_m: float):
    sim = build_simulation(load_scenario(scenario_name, overrides))
    sim.backend.set_wbc_gains(w_cop=w_cop, cop_fade_m=fade_m)
    return sim


def measure(w_cop: float, fade_m: float) -> dict:
    walk = ["simulator.backend=mujoco", "gait.stop_s=null"]
    cop, cmp_, steady = single_support_pivot_errors(
        _with_gains("walk", [*walk, "duration_s=6.0", "pushes=[]"], w_cop, fade_m)
    )
    pushed = run_simulation(
        _with_gains("walk", [*walk, "duration_s=8.0", FORWARD_PUSH], w_cop, fade_m)
    )
    back = None if pushed.fell else threshold_update_and_return(pushed)[1]
    stand = run_simulation(_with_gains("stand_push", ["simulator.backend=mujoco"], w_cop, fade_m))
    return {
        "w_cop": w_cop,
        "cop_fade_m": fade_m,
        "cop_median_m": float(np.median(cop)),
        "cop_p95_m": float(np.percentile(cop, 95)),
        "cmp_median_m": float(np.median(cmp_)),
        "cmp_p95_m": float(np.percentile(cmp_, 95)),
        "steady_fell": steady.fell,
        "cp_return_m": back,
        "stand_push_fell_at_s": stand.sim_time_s if stand.fell else None,
        "stand_push_steps": len(stand.touchdowns),
    }


def _weight(w: float) -> str:
    """A weight as the docs write it: 0, 3e5, 1e6."""
    return "0" if w == 0.0 else f"{w:.0e}".replace("e+0", "e").replace("e+", "e")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--jobs", type=int, default=None)
    ap.add_argument("--json", default=None)
    args = ap.parse_args()
    rows = sorted(
        (row for _, row in run_tasks(measure, SETTINGS, jobs=args.jobs)),
        key=lambda r: (r["w_cop"], r["cop_fade_m"]),
    )
    print("| `w_cop`, `cop_fade_m` | ground CoP | CMP | CP return | `stand_push` |")
    print("|---|---|---|---|---|")
    for r in rows:
        back = "fell" if r["cp_return_m"] is None else f"{100 * r['cp_return_m']:.1f}"
        fell = r["stand_push_fell_at_s"]
        stand = f"falls at {fell:.1f} s" if fell else f"stands, {r['stand_push_steps']} steps"
        print(
            f"| {_weight(r['w_cop'])}, {r['cop_fade_m']:g} m | {100 * r['cop_median_m']:.1f} / "
            f"{100 * r['cop_p95_m']:.1f} | {100 * r['cmp_median_m']:.1f} / "
            f"{100 * r['cmp_p95_m']:.1f} | {back} | {stand} |"
        )
    if args.json:
        atomic_write_text(Path(args.json), json.dumps(rows, indent=1) + "\n")


if __name__ == "__main__":
    main()
