"""Patent claims 2 and 9 in closed loop (issue 16 item 4): after a mid-swing push the
threshold in force is no longer the pattern's (the controller updated it), and within two
steps the CP is back on its target trajectory: at each touchdown it meets the pattern's
threshold (the pattern re-anchored on the feet where they landed) as closely as on an
unpushed walk."""

import numpy as np
import pytest

from mpc.analysis.cp_return import threshold_update_and_return
from mpc.config.loader import load_scenario
from mpc.run.runner import run_scenario

# The threshold moved this far from the pattern's within 0.3 s of the push
# (mpc.analysis.cp_return.UPDATE_WINDOW_S). [m]
THRESHOLD_UPDATE_M = 0.05
# The CP at the second touchdown after the pushed step's, from the pattern's threshold [m]:
# the LIPM meets it to 0.4-1.2 cm (measured 2026-12-18). On MuJoCo the bound is the same
# run's own scatter before the push (touchdowns after the first two, the start): 3.3 cm on
# the biped, whose pushed walks come back to 1.8-1.9 cm (measured 2026-12-22).
RETURN_LIPM_M = 0.02


@pytest.mark.parametrize("name", ["push_forward", "push_backward", "push_inward", "push_outward"])
def test_lipm_pushes_update_the_threshold_and_the_cp_returns_within_two_steps(name):
    result = run_scenario(load_scenario(name, ["simulator.backend=lipm"]))
    assert not result.fell, result.fall_reason
    update, back, _ = threshold_update_and_return(result)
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
    update, back, unpushed_scatter = threshold_update_and_return(result)
    assert update > THRESHOLD_UPDATE_M
    assert back <= unpushed_scatter  # as close as the same walk came before the push


# Claim 18: touchdown comes when the CP reaches the threshold. On MuJoCo the foot is
# commanded down a descent ahead of the CP's predicted arrival, so on the walk's unpushed
# steps the CP at contact is within this of the threshold in force (1-4 mm, measured
# 2026-12-22; clock timing 1.4-3.3 cm). [m]
CP_AT_THRESHOLD_M = 0.01


def _cp_gaps(result) -> tuple[np.ndarray, float, float]:
    """|CP - threshold in force| at each unpushed touchdown after the first [m]; at the
    pushed step's touchdown [m]; and how far the CP ran during the foot's descent there
    (its speed at contact times the touchdown latency) [m]."""
    log, t = result.log, result.log.column("t_s")
    cp = np.c_[log.column("cp_x_m"), log.column("cp_y_m")]
    speed = np.linalg.norm(np.gradient(cp, t, axis=0), axis=1)
    push_t = result.pushes[0].t_s
    pushed = next(td for td in result.touchdowns if td.t > push_t)

    def gap(td) -> float:
        return float(np.linalg.norm(np.subtract(td.cp_xy, td.threshold_xy)))

    unpushed = np.array([gap(td) for td in result.touchdowns[1:] if td is not pushed])
    ran = float(speed[int(np.searchsorted(t, pushed.t)) - 1])
    return unpushed, gap(pushed), ran * result.scenario.robot.touchdown_latency_s


@pytest.mark.parametrize("timing", ["mechanical", "clock"])
def test_mujoco_touchdown_comes_when_the_cp_reaches_the_threshold(timing):
    push = "pushes=[{step: 8, phase: 0.5, direction: forward, magnitude_n: 300.0, duration_s: 0.1}]"
    sc = load_scenario(
        "walk", ["gait.stop_s=null", "duration_s=6.0", push, f"controller.timing={timing}"]
    )
    result = run_scenario(sc)
    unpushed, pushed, descent_run = _cp_gaps(result)
    if timing == "mechanical":
        assert not result.fell, result.fall_reason
        assert unpushed.max() <= CP_AT_THRESHOLD_M, unpushed.round(3)
        # Pushed, the CP runs on while the foot descends: no further than that.
        assert pushed <= descent_run, (pushed, descent_run)
    else:  # the clock sets the foot down on time, wherever the CP is: the check bites
        assert np.median(unpushed) > CP_AT_THRESHOLD_M, unpushed.round(3)
        assert pushed > 5 * CP_AT_THRESHOLD_M, pushed
