"""A run directory: ``summary.json``, ``timeseries.csv``, ``scenario.yaml``, plots.

Staged beside the target and renamed into place when complete (:mod:`mpc.run.outdir`):
a failed or interrupted run leaves nothing behind, and nothing ``mpc`` did not write is
ever replaced.
"""

from __future__ import annotations

import dataclasses
import json
from pathlib import Path

from mpc.config.loader import scenario_to_yaml
from mpc.run.outdir import StagedDir
from mpc.run.runner import RunResult
from mpc.run.summary import build_summary

SUMMARY_FILE = "summary.json"
TIMESERIES_FILE = "timeseries.csv"
SCENARIO_FILE = "scenario.yaml"
FEET_FILE = "feet.json"
REGIONS_FILE = "regions.json"
RUN_KIND = "run"


def write_run_files(result: RunResult, folder: Path, plots: bool = True) -> None:
    """Write a run's files (and plots) into ``folder`` (a staging folder)."""
    folder = Path(folder)
    summary = build_summary(result)
    (folder / SUMMARY_FILE).write_text(json.dumps(summary, indent=2) + "\n")
    result.log.write_csv(folder / TIMESERIES_FILE)
    (folder / SCENARIO_FILE).write_text(scenario_to_yaml(result.scenario))
    left, right = result.initial_feet
    feet = {
        f.side: {"pos_world": list(f.pos_world), "heading_rad": f.heading_rad}
        for f in (left, right)
    }
    (folder / FEET_FILE).write_text(json.dumps({"initial": feet}, indent=2) + "\n")
    regions = [dataclasses.asdict(r) for r in result.extra.get("region_snapshots", [])]
    (folder / REGIONS_FILE).write_text(json.dumps(regions) + "\n")
    if plots:
        from mpc.plots import plot_run_dir

        plot_run_dir(folder)


def write_run(result: RunResult, out_dir: Path, plots: bool = True, force: bool = False) -> Path:
    """Write a run directory at ``out_dir``: a new or empty directory, or (with
    ``force``) one ``mpc`` wrote earlier; raises :class:`~mpc.errors.OutputError`
    before writing anything otherwise."""
    with StagedDir(Path(out_dir), RUN_KIND, force=force, flag="out_dir") as staged:
        write_run_files(result, staged.path, plots)
        return staged.commit()
