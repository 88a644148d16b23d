"""Push sweeps on the multibody robots (marked slow: `pytest -m slow`, about 10 minutes
for the biped and 8 for the quadruped on 2 cores): mechanical timing survives larger
mid-swing pushes than clock timing in 7 of 8 directions on each.

Backward (180 deg) it does not yet on either. The biped (measured 0.75 vs 0.79 m/s):
after the long stance mechanical timing waits for, the backward reach limit leaves the
CP outside the new foot sideways. The quadruped (0.74 vs 0.96 m/s): every backward push
of 0.80-1.05 m/s is survived, but at 0.75 m/s the trot is left in a slow sideways
oscillation whose swings run 20% over the nominal period, which the sweep counts as not
recovered. Asserted as the exact set of losing directions, so a fix (or a new loss) shows.
"""

import pytest

from mpc.analysis.sweep import run_sweep
from mpc.config.loader import load_scenario

pytestmark = pytest.mark.slow

ROBOTS = {
    # scenario: directions [deg] where mechanical timing does not beat the clock
    "walk": {180.0},
    "trot": {180.0},
}


@pytest.mark.parametrize("scenario", sorted(ROBOTS))
def test_mechanical_beats_clock_in_7_of_8_directions(scenario, capsys):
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
