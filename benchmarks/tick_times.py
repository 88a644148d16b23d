"""The controller's time per tick on shipped scenarios: the real-time figures of issue 13.

    python benchmarks/tick_times.py [SCENARIO ...] [--sim lipm|mujoco] [--repeats N]
                                    [--set FIELD=VALUE ...] [--png PATH]

For each scenario (default: every shipped one the simulator runs) and each of N runs it
prints the controller's wall time per tick (timing rule, step chooser/MPC, CoP law: the
``controller_us`` column of ``timeseries.csv``) as p50 / p99 / max, the MPC's wall time
over the QP solver's own time (p50 over p50), the deadline's hits and the real-time
factor of the loop; with N > 1 the spread over runs (min-max). The targets: max <= 1 ms,
p99 <= 200 us, p50 <= 40 us on a quiet 2-core machine. ``--png`` writes a histogram of
every tick of every run, one line per scenario, log-scaled time axis (a new file: an
existing one is refused). ``--floor`` adds a row for the machine itself: a constant
pure-Python workload as long as the median tick, timed as many times as the ticks, so
that a tail the machine adds (scheduler, interrupts, the other core's load) can be told
from one the controller causes.
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

import numpy as np

from mpc.config.loader import list_scenarios, load_scenario
from mpc.run.runner import run_scenario

# Histogram bins from 1 us to 100 ms, log-spaced. [us]
HIST_BINS_US = np.logspace(0, 5, 101)
# The issue's bounds, drawn on the histogram. [us]
TARGETS_US = {"p50": 40.0, "p99": 200.0, "max": 1000.0}
# Repeats of the constant workload that calibrate it to a tick's length.
FLOOR_CALIBRATION_RUNS = 200


def _busy(iterations: int) -> float:
    x = 0.0
    for k in range(iterations):
        x += k * 0.5
    return x


def machine_floor(work_us: float, ticks: int) -> dict:
    """p50/p99/max [us] of a constant workload about ``work_us`` long, timed ``ticks``
    times with the clock the controller's ticks are timed with."""
    iterations = 1000
    for _ in range(5):  # calibrate: scale the loop to the median it takes
        times = []
        for _ in range(FLOOR_CALIBRATION_RUNS):
            t0 = time.perf_counter()
            _busy(iterations)
            times.append(time.perf_counter() - t0)
        iterations = max(1, round(iterations * work_us * 1e-6 / float(np.median(times))))
    samples = np.empty(ticks)
    for i in range(ticks):
        t0 = time.perf_counter()
        _busy(iterations)
        samples[i] = (time.perf_counter() - t0) * 1e6
    return {
        "p50": float(np.percentile(samples, 50)),
        "p99": float(np.percentile(samples, 99)),
        "max": float(samples.max()),
    }


def measure(name: str, sim: str | None, overrides: list[str]) -> dict:
    """One run's tick-time figures."""
    sets = [f"simulator.backend={sim}"] if sim else []
    scenario = load_scenario(name, sets + overrides)
    result = run_scenario(scenario)
    ticks = result.log.column("controller_us")
    mpc, solver = result.extra.get("mpc_solve_us"), result.extra.get("qp_solver_time_us")
    return {
        "ticks_us": ticks,
        "p50": float(np.percentile(ticks, 50)),
        "p99": float(np.percentile(ticks, 99)),
        "max": float(ticks.max()),
        "mpc_over_solver": mpc["p50"] / solver["p50"] if mpc and solver else float("nan"),
        "deadline_hits": result.extra.get("deadline_hits", 0),
        "rtf": result.realtime_factor,
        "fell": result.fell,
    }


def _spread(runs: list[dict], key: str, fmt: str) -> str:
    values = [r[key] for r in runs]
    if len(values) == 1:
        return format(values[0], fmt)
    return f"{format(min(values), fmt)}-{format(max(values), fmt)}"


def plot(per_scenario: dict[str, np.ndarray], path: Path, title: str) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(9, 4.5))
    for name, ticks in per_scenario.items():
        counts, edges = np.histogram(ticks, bins=HIST_BINS_US)
        ax.step(edges[:-1], np.maximum(counts, 0.5), where="post", label=name, lw=1.2)
    for label, us in TARGETS_US.items():
        ax.axvline(us, color="k", ls=":", lw=1)
        ax.text(us, 1.0, f" {label} target", rotation=90, va="bottom", fontsize=8)
    ax.set(xscale="log", yscale="log", xlabel="controller time per tick [us]", ylabel="ticks")
    ax.set_title(title)
    ax.legend(fontsize=8, ncol=2)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("scenarios", nargs="*")
    parser.add_argument("--sim", choices=("lipm", "mujoco"))
    parser.add_argument("--repeats", type=int, default=1)
    parser.add_argument("--set", action="append", default=[], metavar="FIELD=VALUE")
    parser.add_argument("--png", type=Path, help="histogram of the tick times")
    parser.add_argument(
        "--floor", action="store_true", help="add the machine's own tail (a constant workload)"
    )
    args = parser.parse_args()
    if args.png is not None and args.png.exists():
        # Checked before the work: a file this script did not write is never replaced.
        parser.error(f"--png {args.png} exists; give a new path")
    names = args.scenarios or list_scenarios()
    print(
        f"{'scenario':18s} {'p50 [us]':>10s} {'p99 [us]':>12s} {'max [us]':>13s} "
        f"{'mpc/solver':>10s} {'deadline':>8s} {'rtf':>11s}"
    )
    all_ticks: dict[str, np.ndarray] = {}
    for name in names:
        runs = [measure(name, args.sim, args.set) for _ in range(args.repeats)]
        all_ticks[name] = np.concatenate([r["ticks_us"] for r in runs])
        fell = " FELL" if any(r["fell"] for r in runs) else ""
        print(
            f"{name:18s} {_spread(runs, 'p50', '.0f'):>10s} {_spread(runs, 'p99', '.0f'):>12s} "
            f"{_spread(runs, 'max', '.0f'):>13s} {_spread(runs, 'mpc_over_solver', '.1f'):>10s} "
            f"{_spread(runs, 'deadline_hits', 'd'):>8s} {_spread(runs, 'rtf', '.1f'):>10s}x"
            f"{fell}",
            flush=True,
        )
    if args.floor:
        ticks = np.concatenate(list(all_ticks.values()))
        floor = machine_floor(float(np.median(ticks)), len(ticks) // max(len(all_ticks), 1))
        print(
            f"{'machine floor':18s} {floor['p50']:>10.0f} {floor['p99']:>12.0f} "
            f"{floor['max']:>13.0f}   (a constant workload as long as the median tick)"
        )
    if args.png:
        sim = args.sim or "each scenario's simulator"
        plot(all_ticks, args.png, f"controller time per tick ({sim}, {args.repeats} run(s) each)")
        print(f"wrote {args.png}")


if __name__ == "__main__":
    main()
