"""Patent claims 2 and 9 in closed loop (issue 16 item 4): after a mid-swing push the
threshold in force is no longer the pattern's (the controller updated it), and within two
steps the CP is back on its target trajectory: at each touchdown it meets the pattern's
threshold (the pattern re-anchored on the feet where they landed) as closely as on an
unpushed walk."""

import numpy as np
import pytest

from mpc.config.loader import load_scenario
from mpc.run.runner import run_scenario

# The threshold moved this far from the pattern's within UPDATE_WINDOW_S of the push. [m]
THRESHOLD_UPDATE_M = 0.05
UPDATE_WINDOW_S = 0.3
# The CP at the second touchdown after the pushed step's, from the pattern's threshold [m]:
# the LIPM meets it to 0.4-1.2 cm (measured 2026-12-18); the MuJoCo biped's unpushed walk
# scatters by up to 3.4 cm, and its pushed walks come back to 0.9-2.2 cm.
RETURN_LIPM_M = 0.02
RETURN_MUJOCO_M = 0.04


def _threshold_update_and_return(result) -> tuple[float, float]:
    """The largest gap between the threshold in force and the pattern's within the window
    after the push [m], and |CP - pattern threshold| at the second touchdown after the
    pushed step's [m]."""
    log = result.log
    t = log.column("t_s")
    thr = np.c_[log.column("threshold_x_m"), log.column("threshold_y_m")]
    pattern = np.c_[log.column("pattern_threshold_x_m"), log.column("pattern_threshold_y_m")]
    push_t = result.pushes[0].t_s
    window = (t >= push_t) & (t < push_t + UPDATE_WINDOW_S)
    update = float(np.nanmax(np.linalg.norm(thr[window] - pattern[window], axis=1)))
    after = [td for td in result.touchdowns if td.t > push_t]
    second = after[2]
    tick = int(np.searchsorted(t, second.t)) - 2  # the pattern just before the contact
    back = float(np.linalg.norm(np.asarray(second.cp_xy) - pattern[tick]))
    return update, back


@pytest.mark.parametrize("name", ["push_forward", "push_backward", "push_inward", "push_outward"])
def test_lipm_pushes_update_the_threshold_and_the_cp_returns_within_two_steps(name):
    result = run_scenario(load_scenario(name, ["simulator.backend=lipm"]))
    assert not result.fell, result.fall_reason
    update, back = _threshold_update_and_return(result)
    assert update > THRESHOLD_UPDATE_M
    assert back <= RETURN_LIPM_M


@pytest.mark.parametrize(
    "direction, force_n",
    [("forward", 300.0), ("outward", 120.0), pytest.param("inward", 150.0, marks=pytest.mark.slow)],
)  # 0.5, 0.2 and 0.25 m/s on the 60 kg biped
def test_mujoco_pushes_update_the_threshold_and_the_cp_returns_within_two_steps(direction, force_n):
    push = (
        f"pushes=[{{step: 8, phase: 0.5, direction: {direction}, magnitude_n: {force_n}, "
        "duration_s: 0.1}]"
    )
    sc = load_scenario("walk", ["gait.stop_s=null", "duration_s=8.0", push])
    result = run_scenario(sc)
    assert not result.fell, result.fall_reason
    update, back = _threshold_update_and_return(result)
    assert update > THRESHOLD_UPDATE_M
    assert back <= RETURN_MUJOCO_M
