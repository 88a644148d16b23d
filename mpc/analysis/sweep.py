"""Push-recovery sweep: the largest survivable push per direction, swing phase and
timing rule, beside the capturability ceiling, in parallel over processes."""

from __future__ import annotations

import csv
import json
import os
from collections.abc import Callable
from concurrent.futures import ProcessPoolExecutor, as_completed
from dataclasses import asdict, dataclass
from pathlib import Path

from mpc.analysis.ceiling import capturability_ceiling
from mpc.analysis.push_limit import PushTrial, max_survivable_push
from mpc.config.schema import Scenario

DEFAULT_PHASES = (0.25, 0.5, 0.75)
SWEEP_JSON = "sweep.json"
SWEEP_CSV = "sweep.csv"
SWEEP_PNG = "sweep.png"


@dataclass
class SweepRecord:
    direction_deg: float  # walking frame, 0 forward, 90 left [deg]
    phase: float  # fraction of the nominal swing period
    timing: str
    max_dv_mps: float  # largest survived 0.1 s push, dv = F dt / m [m/s]
    ceiling_dv_mps: float  # capturability ceiling for the same state and push [m/s]
    ratio: float  # max_dv / ceiling


def _job(
    kind: str, scenario: Scenario, trial: PushTrial, timing: str, scan_step_mps: float | None
) -> tuple[str, PushTrial, str, float]:
    if kind == "ceiling":
        return kind, trial, timing, capturability_ceiling(scenario, trial)
    limit = max_survivable_push(scenario, trial, timing, scan_step_mps=scan_step_mps)
    return kind, trial, timing, limit


def run_sweep(
    scenario: Scenario,
    directions: int,
    timings: list[str],
    phases: tuple[float, ...] = DEFAULT_PHASES,
    step: int = 8,
    jobs: int | None = None,
    progress: Callable[[int, int], None] | None = None,
    scan_step_mps: float | None = None,
) -> list[SweepRecord]:
    """All trials of the sweep (``jobs`` processes; default: the machine's cores).

    ``scan_step_mps``: grid of the upward push scan (see :func:`max_survivable_push`)."""
    trials = [
        PushTrial(direction_deg=360.0 * i / directions, step=step, phase=ph)
        for ph in phases
        for i in range(directions)
    ]
    tasks = [("ceiling", t, "") for t in trials] + [
        ("limit", t, tm) for t in trials for tm in timings
    ]
    results: dict[tuple, float] = {}
    workers = jobs or os.cpu_count() or 1
    done = 0
    if workers == 1:
        for kind, t, tm in tasks:
            results[(kind, t, tm)] = _job(kind, scenario, t, tm, scan_step_mps)[3]
            done += 1
            if progress:
                progress(done, len(tasks))
    else:
        with ProcessPoolExecutor(max_workers=workers) as pool:
            futures = [
                pool.submit(_job, kind, scenario, t, tm, scan_step_mps) for kind, t, tm in tasks
            ]
            for fut in as_completed(futures):
                kind, t, tm, value = fut.result()
                results[(kind, t, tm)] = value
                done += 1
                if progress:
                    progress(done, len(tasks))
    records = []
    for t in trials:
        ceiling = results[("ceiling", t, "")]
        for tm in timings:
            dv = results[("limit", t, tm)]
            records.append(
                SweepRecord(
                    t.direction_deg, t.phase, tm, dv, ceiling, dv / ceiling if ceiling > 0 else 0.0
                )
            )
    return records


def write_sweep(records: list[SweepRecord], out_dir: Path, title: str = "") -> list[Path]:
    """``sweep.json``, ``sweep.csv`` and the polar plot ``sweep.png``."""
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    rows = [asdict(r) for r in records]
    (out_dir / SWEEP_JSON).write_text(json.dumps(rows, indent=2) + "\n")
    with (out_dir / SWEEP_CSV).open("w", newline="") as f:
        writer = csv.DictWriter(
            f, fieldnames=list(rows[0]) if rows else list(SweepRecord.__annotations__)
        )
        writer.writeheader()
        writer.writerows(rows)
    from mpc.plots.sweep import plot_sweep

    plot_sweep(rows, out_dir / SWEEP_PNG, title)
    return [out_dir / SWEEP_JSON, out_dir / SWEEP_CSV, out_dir / SWEEP_PNG]
