"""A run directory read back for plotting."""

from __future__ import annotations

import json
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from mpc.errors import MpcError
from mpc.run.log import read_csv
from mpc.run.output import FEET_FILE, REGIONS_FILE, SCENARIO_FILE, SUMMARY_FILE, TIMESERIES_FILE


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
