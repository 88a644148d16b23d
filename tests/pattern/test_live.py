"""The live command source (issue 16 item 1): limits as a scenario's commands have them,
clipped or refused with a warning and never an exception; stop and start; any thread."""

import contextlib
import math
import threading
import warnings

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from mpc.config.loader import load_scenario
from mpc.config.schema import MAX_TURN_PER_STEP_RAD
from mpc.errors import ConfigError, MpcError
from mpc.pattern.commands import BodyPose
from mpc.pattern.live import CommandLimits, LiveCommands, LiveCommandWarning

BODY = BodyPose((0.0, 0.0), 0.0)


def _walk():
    return load_scenario("walk", ["simulator.backend=lipm"])


def test_it_starts_from_the_gait_and_answers_every_time_with_what_is_set():
    sc = _walk()
    live = LiveCommands(sc)
    cmd = live.command(0.0, BODY)
    assert (cmd.speed_mps, cmd.lateral_speed_mps, cmd.yaw_rate_radps) == (
        sc.gait.speed_mps,
        sc.gait.lateral_speed_mps,
        sc.gait.yaw_rate_radps,
    )
    assert cmd.swing_period_s == sc.gait.swing_period_s and not cmd.stop
    live.set_velocity(0.2, lateral_mps=0.05)
    # The planner previews future times: a live source has no future, only now.
    for t in (0.0, 5.0, 1e6):
        assert live.command(t, BODY).speed_mps == 0.2
        assert live.command(t, BODY).lateral_speed_mps == 0.05
    assert live.changes == 1


def test_the_limits_are_the_scenario_checks_on_stride_step_width_and_turn():
    sc = _walk()
    lim = CommandLimits.of(sc)
    reach, gait = sc.robot.reach, sc.gait
    period = gait.swing_period_s
    assert lim.speed_mps == pytest.approx((-reach.backward_m / period, reach.forward_m / period))
    side = min(gait.step_width_m - reach.lateral_min_m, reach.lateral_max_m - gait.step_width_m)
    assert lim.lateral_speed_mps[1] == pytest.approx(side / period)
    assert lim.yaw_rate_radps[1] == pytest.approx(
        min(MAX_TURN_PER_STEP_RAD / period, gait.max_yaw_rate_radps)
    )
    # A scenario at the limit validates; a little beyond, it does not.
    top = lim.speed_mps[1]
    assert load_scenario("walk", ["simulator.backend=lipm", f"gait.speed_mps={top!r}"])
    with pytest.raises(ConfigError, match="reach"):
        load_scenario("walk", ["simulator.backend=lipm", f"gait.speed_mps={top * 1.01!r}"])


@settings(max_examples=60, deadline=None)
@given(
    st.one_of(st.floats(allow_nan=True, allow_infinity=True), st.none()),
    st.one_of(st.floats(allow_nan=True, allow_infinity=True), st.none()),
    st.one_of(st.floats(allow_nan=True, allow_infinity=True), st.none()),
)
def test_any_value_is_clipped_or_refused_never_raised(forward, lateral, yaw):
    live = LiveCommands(_walk())
    before = live.current
    with pytest.warns(LiveCommandWarning) if _warns(live, forward, lateral, yaw) else _no_warning():
        cmd = live.set_velocity(forward, lateral, yaw)
    lim = live.limits
    for value, (lo, hi), old in (
        (cmd.speed_mps, lim.speed_mps, before.speed_mps),
        (cmd.lateral_speed_mps, lim.lateral_speed_mps, before.lateral_speed_mps),
        (cmd.yaw_rate_radps, lim.yaw_rate_radps, before.yaw_rate_radps),
    ):
        assert math.isfinite(value) and (lo <= value <= hi or value == old)
    for given_v, got, old in (
        (forward, cmd.speed_mps, before.speed_mps),
        (lateral, cmd.lateral_speed_mps, before.lateral_speed_mps),
        (yaw, cmd.yaw_rate_radps, before.yaw_rate_radps),
    ):
        if given_v is None or not math.isfinite(given_v):
            assert got == old


def _warns(live, *values) -> bool:
    bounds = (live.limits.speed_mps, live.limits.lateral_speed_mps, live.limits.yaw_rate_radps)
    return any(
        v is not None and (not math.isfinite(v) or not lo <= v <= hi)
        for v, (lo, hi) in zip(values, bounds, strict=True)
    )


@contextlib.contextmanager
def _no_warning():
    """A LiveCommandWarning inside is an error."""
    with warnings.catch_warnings():
        warnings.simplefilter("error", LiveCommandWarning)
        yield


def test_an_out_of_range_value_is_clipped_with_a_warning_naming_the_limit():
    live = LiveCommands(_walk())
    hi = live.limits.speed_mps[1]
    with pytest.warns(LiveCommandWarning, match="forward_mps=9 is outside"):
        cmd = live.set_velocity(9.0)
    assert cmd.speed_mps == hi
    with pytest.warns(LiveCommandWarning, match="not a finite number"):
        cmd = live.set_velocity("fast")  # type: ignore[arg-type]
    assert cmd.speed_mps == hi


def test_stop_and_start():
    live = LiveCommands(_walk())
    live.set_velocity(0.3)
    live.stop()
    cmd = live.command(1.0, BODY)
    assert cmd.stop and cmd.speed_mps == 0.0
    live.set_velocity(0.25)  # set while stopped: taken on the restart
    assert live.command(1.0, BODY).stop
    live.start()
    cmd = live.command(1.0, BODY)
    assert not cmd.stop and cmd.speed_mps == 0.25
    assert LiveCommands(_walk(), moving=False).current.stop


def test_commands_from_another_thread():
    live = LiveCommands(_walk())
    done = threading.Event()

    def steer():
        for k in range(2000):
            live.set_velocity(0.1 + 0.0001 * k)
        done.set()

    thread = threading.Thread(target=steer)
    thread.start()
    seen = []
    while not done.is_set():
        seen.append(live.command(0.0, BODY).speed_mps)
    thread.join()
    assert all(0.1 <= v <= 0.3 or v == _walk().gait.speed_mps for v in seen)
    assert live.current.speed_mps == pytest.approx(0.1 + 0.0001 * 1999)
    assert live.changes == 2000


def test_waypoints_and_a_live_source_do_not_mix():
    sc = load_scenario("path")
    with pytest.raises(MpcError, match="waypoints"):
        LiveCommands(sc)
