"""Long push sweep (marked slow: `pytest -m slow`): 16 directions x 3 swing phases."""

import functools

import pytest

from mpc.analysis.push_limit import PushTrial, max_survivable_push
from mpc.config.schema import Scenario

pytestmark = pytest.mark.slow

# A push in the last tenth of a swing, inward or backward: the clock-timed baseline, which
# steps at about that time anyway, survives as much as mechanical timing (measured ties at
# 67.5, 112.5, 135 and 180 deg; see the issue-3 note). Only those cells are strict expected
# failures, so a fix shows; every other cell, and mechanical never below the clock in any,
# stays a live check.
LATE_TIES = pytest.mark.xfail(
    strict=True,
    reason="late inward/backward pushes: clock timing ties mechanical (known limitation)",
)
TIED_AT_0_9_DEG = (67.5, 112.5, 135.0, 180.0)
DIRECTIONS_DEG = tuple(22.5 * i for i in range(16))
CELLS = [
    pytest.param(phase, d, marks=LATE_TIES if phase == 0.9 and d in TIED_AT_0_9_DEG else ())
    for phase in (0.1, 0.5, 0.9)
    for d in DIRECTIONS_DEG
]


@functools.cache
def limits(phase: float, direction_deg: float) -> tuple[float, float]:
    """Mechanical and clock push limits of the default walk at one cell [m/s]."""
    base = Scenario(name="sweep", duration_s=10.0)
    base.validate()
    trial = PushTrial(direction_deg=direction_deg, phase=phase)
    return (
        max_survivable_push(base, trial, "mechanical"),
        max_survivable_push(base, trial, "clock"),
    )


@pytest.mark.parametrize(("phase", "direction_deg"), [c.values for c in CELLS])
def test_mechanical_is_never_below_clock(phase, direction_deg):
    mechanical, clock = limits(phase, direction_deg)
    assert mechanical >= clock, f"mechanical {mechanical} below clock {clock}"


@pytest.mark.parametrize(("phase", "direction_deg"), CELLS)
def test_mechanical_beats_clock_at_every_direction_and_phase(phase, direction_deg):
    mechanical, clock = limits(phase, direction_deg)
    assert mechanical > clock, f"mechanical {mechanical} only ties clock {clock}"
