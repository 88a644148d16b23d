"""Plots of a run (matplotlib, PNG): the footstep view and the time series."""

from mpc.plots.footsteps import plot_footsteps
from mpc.plots.regions import plot_regions
from mpc.plots.terrain import has_heights, plot_terrain
from mpc.plots.timeseries import plot_timeseries
from mpc.run.rundir import RunData, load_run_dir

FOOTSTEPS_PNG = "footsteps.png"
TIMESERIES_PNG = "timeseries.png"
REGIONS_PNG = "regions.png"
TERRAIN_PNG = "terrain.png"


def plot_run_dir(run_dir) -> list:
    """Draw every plot of a run directory (one ``mpc`` wrote) into it; returns the files
    written. A missing or damaged run file is an :class:`~mpc.errors.MpcError`."""
    from pathlib import Path

    from mpc.errors import MpcError
    from mpc.run.outdir import is_marked

    run_dir = Path(run_dir)
    if not run_dir.is_dir():
        raise MpcError(f"{run_dir}: no such run directory")
    if not is_marked(run_dir):
        raise MpcError(
            f"{run_dir}: not a run directory written by mpc (no .mpc-output in it); mpc plot "
            "only draws into its own run directories"
        )
    data = load_run_dir(run_dir)
    out = [run_dir / FOOTSTEPS_PNG, run_dir / TIMESERIES_PNG]
    try:
        plot_footsteps(data, out[0])
        plot_timeseries(data, out[1])
        title = (
            f"{data.summary['scenario']}: step constraint regions (patent fig. 8) of steps "
            "the controller re-planned"
        )
        pushed = [p["step_index"] for p in data.summary.get("pushes", [])]
        adjusted = [i for i, td in enumerate(data.summary["touchdowns"]) if td["adjusted"]]
        if plot_regions(data.regions, run_dir / REGIONS_PNG, title, pushed, adjusted):
            out.append(run_dir / REGIONS_PNG)
        if has_heights(data):
            plot_terrain(data, run_dir / TERRAIN_PNG)
            out.append(run_dir / TERRAIN_PNG)
    except (KeyError, ValueError, TypeError, IndexError) as err:
        raise MpcError(f"{run_dir}: a run file is damaged ({type(err).__name__}: {err})") from None
    return out


__all__ = [
    "RunData",
    "load_run_dir",
    "plot_footsteps",
    "plot_regions",
    "plot_run_dir",
    "plot_terrain",
    "plot_timeseries",
]
