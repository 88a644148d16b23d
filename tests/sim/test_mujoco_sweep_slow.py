"""Push sweeps on the multibody robots (marked slow: `pytest -m slow`, about 10 minutes
for the biped and 9 for the quadruped on 2 cores): mechanical timing survives larger
mid-swing pushes than clock timing. Asserted as the exact set of directions where it does
not (none), so a new loss shows.
"""

import pytest

from mpc.analysis.sweep import run_sweep
from mpc.config.loader import load_scenario

pytestmark = pytest.mark.slow

ROBOTS: dict[str, set[float]] = {
    # scenario: directions [deg] where mechanical timing does not beat the clock
    "walk": set(),
    "trot": set(),
}


@pytest.mark.parametrize("scenario", sorted(ROBOTS))
def test_mechanical_beats_clock_in_every_direction(scenario, capsys):
    base = load_scenario(scenario, ["simulator.backend=mujoco", "pushes=[]", "gait.stop_s=null"])
    records = run_sweep(base, 8, ["mechanical", "clock"], phases=(0.5,), jobs=2)
    limits: dict[float, dict[str, float]] = {}
    for r in records:
        limits.setdefault(r.direction_deg, {})[r.timing] = r.max_dv_mps
    with capsys.disabled():
        print(f"\n{scenario}, phase 0.5: direction_deg mechanical_dv_mps clock_dv_mps")
        for d, by in sorted(limits.items()):
            print(f"  {d:5.1f}  {by['mechanical']:5.2f}  {by['clock']:5.2f}")
    losing = {d for d, by in limits.items() if not by["mechanical"] > by["clock"]}
    assert losing == ROBOTS[scenario], limits
