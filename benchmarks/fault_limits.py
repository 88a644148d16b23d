"""The effect of each fault on the forward and inward push limits (docs/faults.md).

    python benchmarks/fault_limits.py [--sim lipm|mujoco] [--jobs J] [--json OUT]
                                      [--only TEXT ...]

For each fault below (and none), the largest survivable 0.1 s push at mid-swing of step 8
(a left swing: 0 deg forward, 90 deg inward) with mechanical timing, found as `mpc sweep`
finds it (an upward scan, then bisection; mpc.analysis.push_limit). Timed faults act
around the push (it starts at 4.95 s on the nominal gait of `walk`). Prints a Markdown
table; ``--json`` also writes the figures.
"""

from __future__ import annotations

import argparse
import json
import os
import time

from mpc.analysis.engines import run_tasks
from mpc.analysis.push_limit import PushTrial, max_survivable_push
from mpc.config.loader import load_scenario

# When the push starts on the nominal gait of `walk`: 0.3 + 0.4 + 8.5 x 0.5. [s]
PUSH_T_S = 4.95
DIRECTIONS_DEG = {"forward": 0.0, "inward": 90.0}
FAULTS: dict[str, str] = {
    "none": "",
    "sensor dropout, NaN, 0.1 s from the push": (
        f"{{kind: sensor_dropout, t_s: {PUSH_T_S}, duration_s: 0.1, mode: nan}}"
    ),
    "sensor dropout, frozen, 0.1 s from the push": (
        f"{{kind: sensor_dropout, t_s: {PUSH_T_S}, duration_s: 0.1, mode: frozen}}"
    ),
    "CP bias 2 cm forward, whole run": "{kind: cp_bias, bias_m: [0.02, 0.0]}",
    "CP bias 2 cm left, whole run": "{kind: cp_bias, bias_m: [0.0, 0.02]}",
    "CP noise burst 1 cm, 0.5 s around the push": (
        f"{{kind: cp_noise, t_s: {PUSH_T_S - 0.25}, duration_s: 0.5, std_m: 0.01}}"
    ),
    "actuation latency 5 ms": "{kind: actuation_latency, latency_s: 0.005}",
    "actuation latency 20 ms": "{kind: actuation_latency, latency_s: 0.02}",
    "plant mass +15%": "{kind: plant_mismatch, mass_scale: 1.15}",
    "plant CoM 2 cm forward": "{kind: plant_mismatch, com_offset_m: [0.02, 0.0]}",
    "ground friction 0.7": "{kind: friction, friction: 0.7}",
    "ground friction 0.4": "{kind: friction, friction: 0.4}",
    "motor torque derated to 60%": "{kind: torque_derating, torque_scale: 0.6}",
}
MULTIBODY_ONLY = ("motor torque derated to 60%",)


def limit(sim: str, fault: str, direction_deg: float) -> float:
    overrides = ["pushes=[]", "gait.stop_s=null", f"simulator.backend={sim}"]
    overrides.append(f"faults=[{fault}]" if fault else "faults=[]")
    base = load_scenario("walk", overrides)
    return max_survivable_push(base, PushTrial(direction_deg, step=8, phase=0.5), "mechanical")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sim", choices=("lipm", "mujoco"), default="lipm")
    parser.add_argument("--jobs", type=int, default=os.cpu_count() or 1)
    parser.add_argument("--json", help="also write the figures to this JSON file")
    parser.add_argument("--only", nargs="+", help="just the faults whose names contain these")
    args = parser.parse_args()
    names = [n for n in FAULTS if args.sim == "mujoco" or n not in MULTIBODY_ONLY]
    if args.only:
        names = ["none"] + [n for n in names if any(o in n for o in args.only) and n != "none"]
    tasks = [(args.sim, FAULTS[n], d) for n in names for d in DIRECTIONS_DEG.values()]
    start = time.perf_counter()
    results = dict(run_tasks(limit, tasks, jobs=args.jobs))
    wall = time.perf_counter() - start
    table = {}
    for k, (_sim, fault, d) in enumerate(tasks):
        name = next(n for n in names if FAULTS[n] == fault)
        table.setdefault(name, {})[d] = results[k]
    none = table["none"]
    print(f"walk on {args.sim}, mechanical timing, 0.1 s push at mid-swing of step 8 [m/s]")
    print("| fault | forward | inward |")
    print("|---|---|---|")
    for name in names:
        cells = []
        for d in DIRECTIONS_DEG.values():
            v = table[name][d]
            cells.append(f"{v:.2f}" if name == "none" else f"{v:.2f} ({v - none[d]:+.2f})")
        print(f"| {name} | {' | '.join(cells)} |")
    print(f"({len(tasks)} push limits in {wall / 60:.1f} min on {args.jobs} processes)")
    if args.json:
        rows = {n: {str(d): v for d, v in table[n].items()} for n in names}
        with open(args.json, "w") as f:
            json.dump({"sim": args.sim, "limits_mps": rows, "faults": FAULTS}, f, indent=2)


if __name__ == "__main__":
    main()
