"""The biped's push sweep (marked slow: `pytest -m slow`, about 10 minutes on 2 cores):
mechanical timing survives larger mid-swing pushes than clock timing in 7 of 8 directions.

Backward (180 deg) it does not yet (measured 0.75 vs 0.79 m/s): after the long stance
mechanical timing waits for, the backward reach limit leaves the CP outside the new foot
sideways. Asserted as the exact set of losing directions, so a fix (or a new loss) shows.
"""

import pytest

from mpc.analysis.sweep import run_sweep
from mpc.config.loader import load_scenario

pytestmark = pytest.mark.slow

KNOWN_LOSSES_DEG = {180.0}


def test_mechanical_beats_clock_in_8_directions_on_the_biped(capsys):
    base = load_scenario("walk", ["simulator.backend=mujoco", "pushes=[]", "gait.stop_s=null"])
    records = run_sweep(base, 8, ["mechanical", "clock"], phases=(0.5,), jobs=2)
    limits: dict[float, dict[str, float]] = {}
    for r in records:
        limits.setdefault(r.direction_deg, {})[r.timing] = r.max_dv_mps
    with capsys.disabled():
        print("\nbiped, phase 0.5: direction_deg mechanical_dv_mps clock_dv_mps")
        for d, by in sorted(limits.items()):
            print(f"  {d:5.1f}  {by['mechanical']:5.2f}  {by['clock']:5.2f}")
    losing = {d for d, by in limits.items() if not by["mechanical"] > by["clock"]}
    assert losing == KNOWN_LOSSES_DEG, limits
