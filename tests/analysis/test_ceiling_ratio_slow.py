"""How close mechanical timing comes to the capturability ceiling on the LIPM (issue 15
item 5; marked slow: `pytest -m slow`): the biped's walk, 8 directions, pushes at 25 and
50% of the swing, both bisections to 0.002 m/s.

Measured 2026-12-17 against the ceiling with searched stance times: kicks (impulses)
0.994-0.996 at 25% and 0.988-0.991 at 50%; 0.1 s pushes 0.985-0.991 at 25% and
0.975-0.983 at 50%. Not knowing how long a push goes on is not most of that gap: the
same controller told each push's force and what is left of it at every tick reached
0.978-0.983 at mid-swing (forward, inward, outward; a throwaway experiment described in
the issue-15 note). The 0.99 goal for held pushes is kept as a strict expected failure,
so that a fix shows."""

import functools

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
    reason="held pushes reach 0.975-0.991 of the ceiling (2026-12-17)",
)


@functools.cache
def ratios(impulse: bool, phase: float) -> tuple[tuple[float, float, float], ...]:
    """(direction, mechanical limit, ceiling) per direction [deg, m/s, m/s]."""
    base = load_scenario("walk", ["simulator.backend=lipm"])
    rows = []
    for d in DIRECTIONS_DEG:
        trial = PushTrial(direction_deg=d, phase=phase, impulse=impulse)
        limit = max_survivable_push(base, trial, "mechanical", resolution_mps=RESOLUTION_MPS)
        ceiling = capturability_ceiling(base, trial)
        rows.append((d, limit, ceiling))
    return tuple(rows)


def show(rows, what: str, capsys) -> None:
    with capsys.disabled():
        print(f"\n{what}: direction_deg mechanical_dv_mps ceiling_dv_mps ratio")
        for d, m, c in rows:
            print(f"  {d:5.1f}  {m:6.3f}  {c:6.3f}  {m / c:.3f}")


def assert_below_the_ceiling(rows, what: str) -> None:
    for d, m, c in rows:
        assert m <= c + 1e-9, f"{what}, {d} deg: limit {m} above the ceiling {c}"


def assert_ratio_at_least(rows, least: float, what: str) -> None:
    for d, m, c in rows:
        assert m / c >= least, f"{what}, {d} deg: {m} / {c} = {m / c:.3f} < {least}"


@pytest.mark.parametrize("phase", PHASES)
def test_kicks_reach_the_ceiling(phase, capsys):
    rows, what = ratios(True, phase), f"impulse at phase {phase}"
    show(rows, what, capsys)
    assert_below_the_ceiling(rows, what)
    assert_ratio_at_least(rows, IMPULSE_RATIO_MIN, what)


# The bound stays a live check for held pushes; only the unmet 0.99 goal is expected to fail.
@pytest.mark.parametrize("phase", PHASES)
def test_held_pushes_stay_below_the_ceiling(phase, capsys):
    rows, what = ratios(False, phase), f"0.1 s push at phase {phase}"
    show(rows, what, capsys)
    assert_below_the_ceiling(rows, what)


@pytest.mark.parametrize("phase", PHASES)
@HELD_GOAL_UNMET
def test_held_pushes_reach_the_ceiling(phase):
    assert_ratio_at_least(ratios(False, phase), HELD_RATIO_GOAL, f"0.1 s push at phase {phase}")
