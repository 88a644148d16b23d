"""Long push sweep (marked slow: `pytest -m slow`): 16 directions x 3 swing phases."""

import pytest

from mpc.analysis.push_limit import PushTrial, max_survivable_push
from mpc.config.schema import Scenario

pytestmark = pytest.mark.slow

# A push in the last tenth of a swing, inward or backward: the clock-timed baseline, which
# steps at about that time anyway, survives as much as mechanical timing (measured ties at
# 67.5, 112.5, 135 and 180 deg; see the issue-3 note). Kept as a strict expected failure
# so a fix shows.
LATE_INWARD = pytest.mark.xfail(
    strict=True,
    reason="late inward/backward pushes: clock timing ties mechanical (known limitation)",
)
PHASES = (0.1, 0.5, pytest.param(0.9, marks=LATE_INWARD))
DIRECTIONS_DEG = tuple(22.5 * i for i in range(16))


@pytest.mark.parametrize("phase", PHASES)
def test_mechanical_beats_clock_at_every_direction_and_phase(phase, capsys):
    base = Scenario(name="sweep", duration_s=10.0)
    base.validate()
    rows = []
    for d in DIRECTIONS_DEG:
        trial = PushTrial(direction_deg=float(d), phase=phase)
        rows.append(
            (
                d,
                max_survivable_push(base, trial, "mechanical"),
                max_survivable_push(base, trial, "clock"),
            )
        )
    with capsys.disabled():
        print(f"\nphase {phase}: direction_deg mechanical_dv_mps clock_dv_mps")
        for d, m, c in rows:
            print(f"  {d:5.1f}  {m:5.2f}  {c:5.2f}")
    for d, m, c in rows:
        assert m > c, f"phase {phase}, direction {d} deg: mechanical {m} <= clock {c}"
