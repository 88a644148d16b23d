"""On the stepping stones (LIPM), mechanical timing survives a larger mid-swing push than
clock timing in 8 directions (marked slow: `pytest -m slow`; about 7 min in one process)."""

import pytest

from mpc.analysis.push_limit import PushTrial, max_survivable_push
from mpc.config.loader import load_scenario

pytestmark = pytest.mark.slow

DIRECTIONS_DEG = tuple(45.0 * i for i in range(8))


@pytest.mark.parametrize("direction_deg", DIRECTIONS_DEG)
def test_mechanical_beats_clock_on_the_stones(direction_deg, capsys):
    base = load_scenario("stepping_stones", ["pushes=[]", "gait.stop_s=null", "duration_s=9"])
    trial = PushTrial(direction_deg=direction_deg, phase=0.5)
    mech = max_survivable_push(base, trial, "mechanical")
    clock = max_survivable_push(base, trial, "clock")
    with capsys.disabled():
        print(f"\nstones {direction_deg:5.1f} deg: mechanical {mech:.3f}, clock {clock:.3f} m/s")
    assert mech > clock
