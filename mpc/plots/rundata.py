"""A run directory read back for plotting."""

from __future__ import annotations

import json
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
    """Read ``summary.json``, ``timeseries.csv``, ``scenario.yaml`` and ``feet.json``."""
    run_dir = Path(run_dir)
    missing = [
        f
        for f in (SUMMARY_FILE, TIMESERIES_FILE, SCENARIO_FILE, FEET_FILE)
        if not (run_dir / f).is_file()
    ]
    if missing:
        raise MpcError(f"{run_dir}: not a run directory (missing {', '.join(missing)})")
    regions = run_dir / REGIONS_FILE
    return RunData(
        summary=json.loads((run_dir / SUMMARY_FILE).read_text()),
        series=read_csv(run_dir / TIMESERIES_FILE),
        scenario=yaml.safe_load((run_dir / SCENARIO_FILE).read_text()),
        initial_feet=json.loads((run_dir / FEET_FILE).read_text())["initial"],
        regions=json.loads(regions.read_text()) if regions.is_file() else [],
    )
