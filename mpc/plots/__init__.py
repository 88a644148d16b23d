"""Plots of a run (matplotlib, PNG): the footstep view and the time series."""

from mpc.plots.footsteps import plot_footsteps
from mpc.plots.regions import plot_regions
from mpc.plots.rundata import RunData, load_run_dir
from mpc.plots.timeseries import plot_timeseries

FOOTSTEPS_PNG = "footsteps.png"
TIMESERIES_PNG = "timeseries.png"
REGIONS_PNG = "regions.png"


def plot_run_dir(run_dir) -> list:
    """Draw every plot of a run directory into it; returns the files written."""
    from pathlib import Path

    run_dir = Path(run_dir)
    data = load_run_dir(run_dir)
    out = [run_dir / FOOTSTEPS_PNG, run_dir / TIMESERIES_PNG]
    plot_footsteps(data, out[0])
    plot_timeseries(data, out[1])
    title = f"{data.summary['scenario']}: step constraint regions at disturbances (patent fig. 8)"
    if plot_regions(data.regions, run_dir / REGIONS_PNG, title):
        out.append(run_dir / REGIONS_PNG)
    return out


__all__ = [
    "RunData",
    "load_run_dir",
    "plot_footsteps",
    "plot_regions",
    "plot_run_dir",
    "plot_timeseries",
]
