"""Push sweeps on the multibody robots (marked slow: `pytest -m slow`; on 2 cores about 31
minutes for the biped, 32 for Spot and 30 for G1 at three swing phases, 9 for the
quadruped at mid-swing): mechanical timing survives larger pushes than clock timing.
Asserted as the exact set of (direction, phase) cells where it does not, so a new loss
shows (and a fixed one too).
"""

import pytest

from mpc.analysis.sweep import run_sweep
from mpc.config.loader import load_scenario

pytestmark = pytest.mark.slow

MID_SWING = (0.5,)
THREE_PHASES = (0.25, 0.5, 0.75)
# scenario: (swing phases swept, the (direction [deg], phase) cells where mechanical
# timing does not beat the clock)
ROBOTS: dict[str, tuple[tuple[float, ...], set[tuple[float, float]]]] = {
    "walk": (THREE_PHASES, set()),
    "trot": (MID_SWING, set()),
    "spot_trot": (THREE_PHASES, set()),
    "g1_walk": (THREE_PHASES, set()),
}


@pytest.mark.parametrize("scenario", sorted(ROBOTS))
def test_mechanical_beats_clock_in_every_direction(scenario, capsys):
    phases, expected_losses = ROBOTS[scenario]
    base = load_scenario(scenario, ["simulator.backend=mujoco", "pushes=[]", "gait.stop_s=null"])
    records = run_sweep(base, 8, ["mechanical", "clock"], phases=phases, jobs=2)
    limits: dict[tuple[float, float], dict[str, float]] = {}
    for r in records:
        limits.setdefault((r.direction_deg, r.phase), {})[r.timing] = r.max_dv_mps
    with capsys.disabled():
        print(f"\n{scenario}: direction_deg phase mechanical_dv_mps clock_dv_mps")
        for (d, ph), by in sorted(limits.items()):
            print(f"  {d:5.1f}  {ph:4.2f}  {by['mechanical']:5.2f}  {by['clock']:5.2f}")
    losing = {cell for cell, by in limits.items() if not by["mechanical"] > by["clock"]}
    assert losing == expected_losses, limits
