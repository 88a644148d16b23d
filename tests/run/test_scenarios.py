"""Every shipped scenario runs under both timings without NaN; mechanical never falls."""

import numpy as np
import pytest

from mpc.config.loader import list_scenarios, load_scenario
from mpc.run.runner import run_scenario

STATE_COLUMNS = slice(0, 13)  # time, CoM, CP, CoP: always defined


@pytest.mark.parametrize("name", list_scenarios())
@pytest.mark.parametrize("timing", ["mechanical", "clock"])
def test_scenario_runs_clean(name, timing):
    """Every scenario with both timing rules on the LIPM simulator (their MuJoCo runs:
    tests/sim/test_mujoco_sim.py runs each shipped scenario there, and the robots' own
    tests run theirs)."""
    overrides = [f"controller.timing={timing}", "simulator.backend=lipm"]
    result = run_scenario(load_scenario(name, overrides))
    assert np.all(np.isfinite(result.log.data[:, STATE_COLUMNS]))
    assert result.touchdowns
    if timing == "mechanical":
        assert not result.fell, result.fall_reason
