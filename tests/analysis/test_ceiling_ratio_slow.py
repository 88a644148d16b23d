"""How close mechanical timing comes to the capturability ceiling on the LIPM (issue 15
item 5; marked slow: `pytest -m slow`): the default walk, 8 directions, pushes at 25 and
50% of the swing, both bisections to 0.002 m/s.

A kick (an impulse) is known whole from the first sample after it: there the controller
reaches 0.989-0.997 of the ceiling (measured 2026-12-17). A 0.1 s push is not: the ceiling
knows it will go on for 0.1 s and steps 1 ms after it starts, while a controller learns
only what it has seen so far (0.986-0.991 at 25%, 0.976-0.983 at 50%; the same controller
told the push's force and duration when it starts reached 0.985-0.996, a throwaway
experiment described in the issue-15 note). The 0.99 goal for held pushes is kept as a
strict expected failure, so that a fix shows."""

import pytest

from mpc.analysis.ceiling import capturability_ceiling
from mpc.analysis.push_limit import PushTrial, max_survivable_push
from mpc.config.loader import load_scenario

pytestmark = pytest.mark.slow

DIRECTIONS_DEG = tuple(45.0 * i for i in range(8))
PHASES = (0.25, 0.5)
# Both bisections resolve this finely (the sweeps' 0.01 m/s is 1.5% of the smallest
# ceiling here, 0.69 m/s). [m/s]
RESOLUTION_MPS = 0.002
# Least mechanical limit / ceiling for kicks. [-]
IMPULSE_RATIO_MIN = 0.985
# The goal for held pushes. [-]
HELD_RATIO_GOAL = 0.99
HELD_GOAL_UNMET = pytest.mark.xfail(
    strict=True,
    reason="held pushes: the ceiling knows the push's duration, the controller does not",
)


def ratios(impulse: bool, phase: float) -> list[tuple[float, float, float]]:
    base = load_scenario("walk", ["simulator.backend=lipm"])
    rows = []
    for d in DIRECTIONS_DEG:
        trial = PushTrial(direction_deg=d, phase=phase, impulse=impulse)
        limit = max_survivable_push(base, trial, "mechanical", resolution_mps=RESOLUTION_MPS)
        ceiling = capturability_ceiling(base, trial, resolution_mps=RESOLUTION_MPS)
        rows.append((d, limit, ceiling))
    return rows


def check(rows, least: float, what: str, capsys) -> None:
    with capsys.disabled():
        print(f"\n{what}: direction_deg mechanical_dv_mps ceiling_dv_mps ratio")
        for d, m, c in rows:
            print(f"  {d:5.1f}  {m:6.3f}  {c:6.3f}  {m / c:.3f}")
    for d, m, c in rows:
        assert m <= c + 1e-9, f"{what}, {d} deg: limit {m} above the ceiling {c}"
        assert m / c >= least, f"{what}, {d} deg: {m} / {c} = {m / c:.3f} < {least}"


@pytest.mark.parametrize("phase", PHASES)
def test_kicks_reach_the_ceiling(phase, capsys):
    check(ratios(True, phase), IMPULSE_RATIO_MIN, f"impulse at phase {phase}", capsys)


@pytest.mark.parametrize("phase", PHASES)
@HELD_GOAL_UNMET
def test_held_pushes_reach_the_ceiling(phase, capsys):
    check(ratios(False, phase), HELD_RATIO_GOAL, f"0.1 s push at phase {phase}", capsys)
