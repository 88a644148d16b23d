"""Survival over a grid of push sizes: a push-recovery measure that a single fall does not
decide.

The sweep's limit (:func:`~mpc.analysis.push_limit.max_survivable_push`) is the first
push on an upward scan that fells the robot, refined by bisection. Near its limit a
multibody robot can survive a push and fall at a slightly smaller one (a touchdown one
tick earlier or later changes what follows), so that figure moves with any change to
the controller's rounding. Trying every push on a grid and counting the survivals
compares two controllers on the same trials instead.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass

from mpc.analysis.engines import run_local
from mpc.analysis.push_limit import PushTrial, survives_push
from mpc.config.schema import Scenario


@dataclass(frozen=True)
class GridCell:
    """One push direction and swing phase, tried at every grid size."""

    trial: PushTrial
    timing: str  # "mechanical" or "clock"
    dv_mps: tuple[float, ...]  # the pushes tried, ascending [m/s]
    survived: tuple[bool, ...]  # per push

    @property
    def survived_fraction(self) -> float:
        """Share of the grid's pushes survived [-]."""
        return sum(self.survived) / len(self.survived) if self.survived else 0.0

    @property
    def all_survived_to_mps(self) -> float:
        """The largest push on the grid with every push up to it survived (0 if the
        smallest fell) [m/s]."""
        best = 0.0
        for dv, ok in zip(self.dv_mps, self.survived, strict=True):
            if not ok:
                break
            best = dv
        return best

    @property
    def largest_survived_mps(self) -> float:
        """The largest push on the grid survived (0 if none) [m/s]."""
        return max(
            (dv for dv, ok in zip(self.dv_mps, self.survived, strict=True) if ok), default=0.0
        )


def push_sizes(lo_mps: float, hi_mps: float, step_mps: float) -> tuple[float, ...]:
    """``lo, lo + step, ...`` up to ``hi`` (included within round-off) [m/s]."""
    if step_mps <= 0.0 or hi_mps < lo_mps or lo_mps < 0.0:
        raise ValueError(
            f"push grid needs 0 <= lo <= hi and step > 0, got {lo_mps}, {hi_mps}, {step_mps}"
        )
    n = int((hi_mps - lo_mps) / step_mps + 1e-9) + 1
    return tuple(round(lo_mps + i * step_mps, 9) for i in range(n))


def survival_grid(
    base: Scenario,
    trials: Sequence[PushTrial],
    dv_mps: Sequence[float],
    timing: str = "mechanical",
    jobs: int | None = None,
    progress: Callable[[int, int], None] | None = None,
) -> list[GridCell]:
    """Every trial at every push size (``jobs`` processes); one cell per trial.
    ``progress(done, total)`` after each run."""
    sizes = tuple(sorted(dv_mps))
    tasks = [(base, trial, dv, timing) for trial in trials for dv in sizes]
    results: list[bool] = [False] * len(tasks)
    for done, (i, ok) in enumerate(run_local(survives_push, tasks, jobs), start=1):
        results[i] = bool(ok)
        if progress is not None:
            progress(done, len(tasks))
    n = len(sizes)
    return [
        GridCell(trial, timing, sizes, tuple(results[k * n : (k + 1) * n]))
        for k, trial in enumerate(trials)
    ]
