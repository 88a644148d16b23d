"""The run directory's format, written and read in one place: ``summary.json``,
``timeseries.csv``, ``scenario.yaml``, ``feet.json`` and ``regions.json`` (the plots
beside them are :mod:`mpc.plots`'; :mod:`mpc.output` writes both)."""

from __future__ import annotations

import dataclasses
import json
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from mpc.config.loader import scenario_to_yaml
from mpc.errors import MpcError
from mpc.run.log import read_csv
from mpc.run.runner import RunResult
from mpc.run.summary import build_summary

SUMMARY_FILE = "summary.json"
TIMESERIES_FILE = "timeseries.csv"
SCENARIO_FILE = "scenario.yaml"
FEET_FILE = "feet.json"
REGIONS_FILE = "regions.json"
RUN_KIND = "run"


def write_run_data(result: RunResult, folder: Path) -> None:
    """Write a run's data files (not its plots) into ``folder`` (a staging folder)."""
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


@dataclass
class RunData:
    summary: dict[str, Any]
    series: dict[str, np.ndarray]
    scenario: dict[str, Any]
    initial_feet: dict[str, Any]
    regions: list[dict[str, Any]]


def load_run_dir(run_dir: Path) -> RunData:
    """Read ``summary.json``, ``timeseries.csv``, ``scenario.yaml`` and ``feet.json``;
    :class:`MpcError` naming the file for a missing or damaged one."""
    run_dir = Path(run_dir)
    missing = [
        f
        for f in (SUMMARY_FILE, TIMESERIES_FILE, SCENARIO_FILE, FEET_FILE)
        if not (run_dir / f).is_file()
    ]
    if missing:
        raise MpcError(f"{run_dir}: not a run directory (missing {', '.join(missing)})")

    def read(name: str, parse: Callable[[Path], Any]) -> Any:
        try:
            return parse(run_dir / name)
        except (OSError, ValueError, TypeError, KeyError, IndexError, yaml.YAMLError) as err:
            detail = str(err).splitlines()[0] if str(err) else type(err).__name__
            raise MpcError(f"{run_dir / name}: damaged or unreadable ({detail})") from None

    regions = run_dir / REGIONS_FILE
    data = RunData(
        summary=read(SUMMARY_FILE, lambda p: json.loads(p.read_text())),
        series=read(TIMESERIES_FILE, read_csv),
        scenario=read(SCENARIO_FILE, lambda p: yaml.safe_load(p.read_text())),
        initial_feet=read(FEET_FILE, lambda p: json.loads(p.read_text())["initial"]),
        regions=read(REGIONS_FILE, lambda p: json.loads(p.read_text()))
        if regions.is_file()
        else [],
    )
    for name, value, kind in (
        (SUMMARY_FILE, data.summary, dict),
        (SCENARIO_FILE, data.scenario, dict),
        (FEET_FILE, data.initial_feet, dict),
        (REGIONS_FILE, data.regions, list),
    ):
        if not isinstance(value, kind):
            raise MpcError(f"{run_dir / name}: damaged (not a {kind.__name__})")
    return data
