"""Survival over a push grid, against the sweep's scan-and-bisection limit."""

import pytest

from mpc.analysis.push_grid import GridCell, push_sizes, survival_grid
from mpc.analysis.push_limit import (
    SCAN_STEP_LIPM_MPS,
    PushTrial,
    max_survivable_push,
)
from mpc.config.schema import Scenario

BASE = Scenario(name="grid-test", duration_s=10.0)
BASE.validate()


def test_the_grid_on_the_scan_points_agrees_with_the_sweeps_limit():
    """On the scan's own grid, every push up to the last one the scan survived is survived
    and the next one is not: the same trials, so the same answer (LIPM, outward push)."""
    trial = PushTrial(direction_deg=270.0)
    limit = max_survivable_push(BASE, trial, "mechanical")
    step = SCAN_STEP_LIPM_MPS
    sizes = push_sizes(step, 5 * step, step)
    (cell,) = survival_grid(BASE, [trial], sizes, "mechanical", jobs=1)
    last_scan_survived = int(limit / step + 1e-9) * step
    assert cell.all_survived_to_mps == pytest.approx(last_scan_survived)
    assert cell.largest_survived_mps >= cell.all_survived_to_mps
    assert 0.0 < cell.survived_fraction < 1.0


def test_cell_figures_from_a_non_monotone_row():
    cell = GridCell(
        PushTrial(180.0), "mechanical", (0.1, 0.2, 0.3, 0.4), (True, False, True, False)
    )
    assert cell.all_survived_to_mps == 0.1
    assert cell.largest_survived_mps == 0.3
    assert cell.survived_fraction == 0.5
    none = GridCell(PushTrial(0.0), "clock", (0.1, 0.2), (False, False))
    assert none.all_survived_to_mps == 0.0 and none.largest_survived_mps == 0.0


def test_push_sizes():
    assert push_sizes(0.5, 0.6, 0.025) == (0.5, 0.525, 0.55, 0.575, 0.6)
    with pytest.raises(ValueError, match="step > 0"):
        push_sizes(0.5, 0.4, 0.1)
