"""A program steers the robot while it walks (issue 16 item 1, patent claim 12): a
scripted live source changes the velocity at chosen times, stops and restarts the robot;
the walk follows it, on the LIPM and the MuJoCo biped."""

import pytest

from mpc.config.loader import load_scenario
from mpc.pattern.live import LiveCommands
from mpc.run.runner import run_scenario

# (time [s], forward speed [m/s] set then; None: stop, "start": walk again)
SCRIPT = ((4.0, 0.3), (8.0, 0.2), (12.0, None), (15.0, "start"), (19.0, 0.4))
END_S = 24.0
SPEED_TOLERANCE = 0.10  # of the command, from the second step after a change on


def _scripted_run(sim: str):
    sc = load_scenario(
        "walk", [f"simulator.backend={sim}", "gait.stop_s=null", f"duration_s={END_S}", "pushes=[]"]
    )
    live = LiveCommands(sc)
    pending = list(SCRIPT)

    def observer(t: float) -> None:
        while pending and t >= pending[0][0]:
            _, what = pending.pop(0)
            if what is None:
                live.stop()
            elif what == "start":
                live.start()
            else:
                live.set_velocity(what)

    result = run_scenario(sc, commands=live, observer=observer)
    assert not result.fell, result.fall_reason
    return sc, result


def _speed_after(result, t0: float, t1: float) -> float:
    """Mean forward speed from the second touchdown after ``t0`` to the last before
    ``t1`` [m/s]."""
    steps = [td for td in result.touchdowns if t0 <= td.t < t1]
    assert len(steps) >= 5, (t0, t1, len(steps))
    a, b = steps[2], steps[-1]
    return (b.actual_xy[0] - a.actual_xy[0]) / (b.t - a.t)


@pytest.mark.parametrize(
    "sim", ["lipm", pytest.param("mujoco", marks=pytest.mark.slow)]
)  # the MuJoCo run is 24 s of walking: the slow suite
def test_the_walk_follows_a_live_source_through_changes_a_stop_and_a_restart(sim):
    sc, result = _scripted_run(sim)
    spans = [(0.0, 4.0, sc.gait.speed_mps), (4.0, 8.0, 0.3), (8.0, 12.0, 0.2)]
    spans += [(15.0, 19.0, 0.2), (19.0, END_S, 0.4)]  # the restart walks at the speed set
    for t0, t1, speed in spans:
        assert _speed_after(result, t0, t1) == pytest.approx(speed, rel=SPEED_TOLERANCE)
    # Stopped at 12 s: the stop step, then standing until the restart at 15 s.
    stopped = [td for td in result.touchdowns if 12.0 <= td.t < 15.0]
    assert 1 <= len(stopped) <= 2
    assert all(td.t < 13.5 for td in stopped)
    assert any(15.0 <= td.t < 17.0 for td in result.touchdowns)  # walking again
