"""Push-recovery sweep: the largest survivable push per direction, swing phase and
timing rule, beside the capturability ceiling.

Each task (a ceiling, or one timing's push limit, for a direction and phase) runs on an
engine (:mod:`mpc.analysis.engines`: local processes or Ray); with a journal
(:mod:`mpc.analysis.journal`) every result is on disk as soon as it is known, and a
resumed sweep runs only the tasks it lacks.
"""

from __future__ import annotations

import csv
import io
import json
import math
from collections.abc import Callable, Sequence
from dataclasses import asdict, dataclass
from pathlib import Path

from mpc.analysis.ceiling import capturability_ceiling
from mpc.analysis.engines import run_tasks
from mpc.analysis.journal import SweepJournal, TaskKey
from mpc.analysis.push_limit import (
    DEFAULT_PHASES,
    DEFAULT_PUSH_DURATION_S,
    PushTrial,
    equivalent_impulse_mps,
    max_survivable_push,
)
from mpc.config.schema import Scenario
from mpc.lipm.model import omega
from mpc.run.outdir import atomic_write_text

SWEEP_JSON = "sweep.json"
SWEEP_CSV = "sweep.csv"
SWEEP_PNG = "sweep.png"
CEILING = "ceiling"
LIMIT = "limit"


@dataclass
class SweepRecord:
    direction_deg: float  # walking frame, 0 forward, 90 left [deg]
    phase: float  # fraction of the nominal swing period
    timing: str
    max_dv_mps: float  # largest survived push, dv = F dt / m or the impulse [m/s]
    ceiling_dv_mps: float  # capturability ceiling for the same state and push [m/s]
    ratio: float  # max_dv / ceiling
    push_duration_s: float = DEFAULT_PUSH_DURATION_S  # how long it was held; 0: impulse [s]
    # max_dv as the instantaneous velocity change at the push's start that moves the CP
    # as far (push_limit.equivalent_impulse_mps) [m/s]
    equivalent_impulse_mps: float = 0.0


def evenly_spaced_deg(directions: int) -> list[float]:
    """``directions`` push directions around the circle, from 0 (forward) [deg]."""
    return [360.0 * i / directions for i in range(directions)]


def _task(
    kind: str, scenario: Scenario, trial: PushTrial, timing: str, scan_step_mps: float | None
) -> float:
    if kind == CEILING:
        return capturability_ceiling(scenario, trial)
    return max_survivable_push(scenario, trial, timing, scan_step_mps=scan_step_mps)


def sweep_tasks(
    angles_deg: list[float],
    timings: list[str],
    phases: tuple[float, ...],
    step: int,
    duration_s: float = DEFAULT_PUSH_DURATION_S,
    impulse: bool = False,
) -> list[tuple[TaskKey, PushTrial]]:
    """Every task of a sweep: a ceiling per trial, a limit per trial and timing."""
    trials = [
        PushTrial(float(a), step, float(ph), duration_s, impulse)
        for ph in phases
        for a in angles_deg
    ]
    out = [((CEILING, t.direction_deg, t.phase, ""), t) for t in trials]
    out += [((LIMIT, t.direction_deg, t.phase, tm), t) for t in trials for tm in timings]
    return out


def run_sweep(
    scenario: Scenario,
    directions: int | Sequence[float],
    timings: list[str],
    phases: tuple[float, ...] = DEFAULT_PHASES,
    step: int = 8,
    jobs: int | None = None,
    progress: Callable[[int, int], None] | None = None,
    scan_step_mps: float | None = None,
    journal: SweepJournal | None = None,
    engine: str = "local",
    address: str | None = None,
    duration_s: float = DEFAULT_PUSH_DURATION_S,
    impulse: bool = False,
) -> list[SweepRecord]:
    """All trials of the sweep, the tasks on ``engine`` (``jobs`` workers; default: the
    machine's cores); results recorded in ``journal`` as they finish, and tasks it holds
    already skipped. ``directions``: a count (evenly from 0 deg) or the push angles [deg,
    walking frame]. ``scan_step_mps``: grid of the upward push scan
    (see :func:`max_survivable_push`). The pushes are held ``duration_s`` [s], or with
    ``impulse`` are instantaneous velocity changes."""
    if isinstance(directions, int):
        angles_deg = evenly_spaced_deg(directions)
    else:
        angles_deg = [float(a) for a in directions]
    tasks = sweep_tasks(angles_deg, timings, phases, step, duration_s, impulse)
    results: dict[TaskKey, float] = journal.done() if journal is not None else {}
    todo = [(key, trial) for key, trial in tasks if key not in results]
    done = len(tasks) - len(todo)
    if progress:
        progress(done, len(tasks))
    args = [(key[0], scenario, trial, key[3], scan_step_mps) for key, trial in todo]
    for i, value in run_tasks(_task, args, engine=engine, jobs=jobs, address=address):
        key = todo[i][0]
        results[key] = value
        if journal is not None:
            journal.record(key, value)
        done += 1
        if progress:
            progress(done, len(tasks))
    w = omega(scenario.robot.com_height_m)
    records = []
    for key, trial in tasks:
        if key[0] != LIMIT:
            continue
        ceiling = results[(CEILING, trial.direction_deg, trial.phase, "")]
        dv = results[key]
        records.append(
            SweepRecord(
                trial.direction_deg,
                trial.phase,
                key[3],
                dv,
                ceiling,
                dv / ceiling if ceiling > 0 else (math.nan if math.isnan(ceiling) else 0.0),
                trial.push_s,
                equivalent_impulse_mps(dv, trial.push_s, w),
            )
        )
    return records


def write_sweep(records: list[SweepRecord], out_dir: Path, title: str = "") -> list[Path]:
    """``sweep.json``, ``sweep.csv`` and the polar plot ``sweep.png`` (each written whole)."""
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    rows = [asdict(r) for r in records]
    atomic_write_text(out_dir / SWEEP_JSON, json.dumps(rows, indent=2) + "\n")
    text = io.StringIO(newline="")
    writer = csv.DictWriter(
        text, fieldnames=list(rows[0]) if rows else list(SweepRecord.__annotations__)
    )
    writer.writeheader()
    writer.writerows(rows)
    atomic_write_text(out_dir / SWEEP_CSV, text.getvalue())
    from mpc.plots.sweep import plot_sweep

    plot_sweep(rows, out_dir / SWEEP_PNG, title)
    return [out_dir / SWEEP_JSON, out_dir / SWEEP_CSV, out_dir / SWEEP_PNG]
