"""A run directory: ``summary.json``, ``timeseries.csv``, ``scenario.yaml``, plots.

Written into a temporary folder beside the target and renamed into place at the end, so
a failed run leaves nothing behind.
"""

from __future__ import annotations

import dataclasses
import json
import shutil
import tempfile
from pathlib import Path

from mpc.config.loader import scenario_to_yaml
from mpc.run.runner import RunResult
from mpc.run.summary import build_summary

SUMMARY_FILE = "summary.json"
TIMESERIES_FILE = "timeseries.csv"
SCENARIO_FILE = "scenario.yaml"
FEET_FILE = "feet.json"
REGIONS_FILE = "regions.json"


def write_run(result: RunResult, out_dir: Path, plots: bool = True) -> Path:
    """Write a run's files (and plots) to ``out_dir``, replacing what was there."""
    out_dir = Path(out_dir)
    out_dir.parent.mkdir(parents=True, exist_ok=True)
    tmp = Path(tempfile.mkdtemp(prefix=f".{out_dir.name}.", dir=out_dir.parent))
    try:
        summary = build_summary(result)
        (tmp / SUMMARY_FILE).write_text(json.dumps(summary, indent=2) + "\n")
        result.log.write_csv(tmp / TIMESERIES_FILE)
        (tmp / SCENARIO_FILE).write_text(scenario_to_yaml(result.scenario))
        left, right = result.initial_feet
        feet = {
            f.side: {"pos_world": list(f.pos_world), "heading_rad": f.heading_rad}
            for f in (left, right)
        }
        (tmp / FEET_FILE).write_text(json.dumps({"initial": feet}, indent=2) + "\n")
        regions = [dataclasses.asdict(r) for r in result.extra.get("region_snapshots", [])]
        (tmp / REGIONS_FILE).write_text(json.dumps(regions) + "\n")
        if plots:
            from mpc.plots import plot_run_dir

            plot_run_dir(tmp)
        if out_dir.exists():
            shutil.rmtree(out_dir)
        tmp.rename(out_dir)
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        raise
    return out_dir
