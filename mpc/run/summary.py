"""``summary.json``: the figures of a run, documented in ``docs/cli.md``."""

from __future__ import annotations

import dataclasses
import math
from typing import Any

import numpy as np

from mpc.run.runner import RunResult
from mpc.terrain.layout import footholds_of

# Fields that depend on the machine, not the scenario (excluded when comparing runs).
WALL_CLOCK_FIELDS = (
    "wall_time_s",
    "realtime_factor",
    "mpc_solve_us",
    "qp_solver_time_us",
    "wbc_qp_solve_us",
    "controller_tick_us",
    "ticks_over_budget",
    "deadline_hits",
)


# Figures a backend adds (MuJoCo: whole-body QP timing and failures, simulator warnings).
BACKEND_STATS = (
    "pelvis_height_m",
    "wbc_qp_solve_us",
    "wbc_failures",
    "wbc_backup_solves",
    "wbc_torque_relaxed_solves",
    "simulator_warnings",
    "state_source",
    "estimator",
    "estimate_error",
)


def _finite_or_none(v: float) -> float | None:
    return float(v) if math.isfinite(v) else None


def _clean(obj: Any) -> Any:
    """JSON-safe: NaN/inf become null, tuples lists."""
    if isinstance(obj, float):
        return _finite_or_none(obj)
    if isinstance(obj, dict):
        return {k: _clean(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [_clean(v) for v in obj]
    return obj


def build_summary(result: RunResult) -> dict[str, Any]:
    """The summary of a run as plain data."""
    sc = result.scenario
    log = result.log
    com_x, com_y = log.column("com_x_m"), log.column("com_y_m")
    distance = float(np.hypot(com_x[-1] - com_x[0], com_y[-1] - com_y[0])) if len(com_x) else 0.0
    durations = [td.swing_duration_s for td in result.touchdowns]
    summary: dict[str, Any] = {
        "scenario": sc.name,
        "sim": sc.simulator.backend,
        "timing": sc.controller.timing,
        "seed": sc.seed,
        "sim_time_s": result.sim_time_s,
        "wall_time_s": result.wall_time_s,
        "realtime_factor": result.realtime_factor,
        "control_rate_hz": sc.controller.rate_hz,
        "fell": result.fell,
        "fall_reason": result.fall_reason,
        "steps": len(result.touchdowns),
        "distance_m": distance,
        "adjusted_steps": sum(td.adjusted for td in result.touchdowns),
        "reach_clipped_steps": sum(td.reach_clipped for td in result.touchdowns),
        "swing_duration_s": {
            "min": min(durations) if durations else None,
            "mean": float(np.mean(durations)) if durations else None,
            "max": max(durations) if durations else None,
        },
        "step_chooser": sc.controller.step_chooser,
        "region_snapshots": len(result.extra.get("region_snapshots", [])),
        "fallbacks": result.extra.get("fallbacks", 0),
        "mpc_solve_us": result.extra.get("mpc_solve_us"),
        "qp_solver": result.extra.get("qp_solver"),
        "qp_solver_time_us": result.extra.get("qp_solver_time_us"),
        "mpc_backup_solves": result.extra.get("mpc_backup_solves", 0),
        "controller_tick_us": result.extra.get("controller_tick_us"),
        "tick_budget_us": result.extra.get("tick_budget_us"),
        "ticks_over_budget": result.extra.get("ticks_over_budget", 0),
        "deadline_hits": result.extra.get("deadline_hits", 0),
        "faults": [f.kind for f in sc.faults],
        "sensor_dropout_ticks": result.extra.get("sensor_dropout_ticks", 0),
        "blind_ticks": result.extra.get("blind_ticks", 0),
        "nan_guards": result.extra.get("nan_guards", 0),
        "cp_jumps": result.extra.get("cp_jumps", 0),
        **{k: result.extra[k] for k in BACKEND_STATS if k in result.extra},
        "pushes": [dataclasses.asdict(p) for p in result.pushes],
        "pushes_not_applied": list(result.missed_pushes),
        "touchdowns": [dataclasses.asdict(td) for td in result.touchdowns],
        # The terrain's footholds in walking order (world frame), for plots and checks.
        "footholds": [
            {
                "name": f.name,
                "index": f.index,
                "height_m": f.height_m,
                "vertices": [list(v) for v in f.polygon.vertices],
            }
            for f in footholds_of(sc.terrain, sc.gait.first_swing)
        ],
    }
    return _clean(summary)
