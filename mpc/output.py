"""A run directory with its plots: staged beside the target and renamed into place when
complete (:mod:`mpc.run.outdir`), so a failed or interrupted run leaves nothing behind and
nothing ``mpc`` did not write is ever replaced."""

from __future__ import annotations

from pathlib import Path

from mpc.plots import plot_run_dir
from mpc.run.outdir import StagedDir
from mpc.run.rundir import RUN_KIND, write_run_data
from mpc.run.runner import RunResult


def write_run_files(result: RunResult, folder: Path, plots: bool = True) -> None:
    """Write a run's files (and plots) into ``folder`` (a staging folder)."""
    write_run_data(result, Path(folder))
    if plots:
        plot_run_dir(folder)


def write_run(result: RunResult, out_dir: Path, plots: bool = True, force: bool = False) -> Path:
    """Write a run directory at ``out_dir``: a new or empty directory, or (with
    ``force``) one ``mpc`` wrote earlier; raises :class:`~mpc.errors.OutputError`
    before writing anything otherwise."""
    with StagedDir(Path(out_dir), RUN_KIND, force=force, flag="out_dir") as staged:
        write_run_files(result, staged.path, plots)
        return staged.commit()
