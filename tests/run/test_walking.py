"""Closed-loop walking on the LIPM simulator: periodicity, timing under pushes, recovery."""

import copy
import math

import numpy as np
import pytest

from mpc.analysis.push_limit import (
    SCAN_STEP_LIPM_MPS,
    PushTrial,
    largest_survived,
    survives_push,
)
from mpc.config.loader import load_scenario
from mpc.config.schema import PushConfig, Scenario
from mpc.geometry.frames import to_frame
from mpc.lipm.model import omega
from mpc.lipm.nominal import nominal_offsets
from mpc.run.runner import run_scenario
from tests.helpers import touchdowns_with_stance

PERIODIC_STEPS = 30
PERIOD_TOLERANCE = 0.01  # 1% of the nominal swing period
CP_OFFSET_DRIFT_TOL_M = 1e-3


def plain_walk(duration_s=18.0, **gait) -> Scenario:
    sc = Scenario(name="plain", duration_s=duration_s)
    for k, v in gait.items():
        setattr(sc.gait, k, v)
    sc.validate()
    return sc


def cp_offsets_stance(result):
    """CP at each touchdown from the stance CoP, in its frame (y toward the swing side)."""
    out = []
    for td, stance in touchdowns_with_stance(result):
        off = to_frame(td.cp_xy, stance.cop_world, stance.heading_rad)
        out.append((off[0], off[1] if td.foot == "left" else -off[1]))
    return np.array(out)


def test_nominal_walking_is_periodic():
    sc = plain_walk()
    result = run_scenario(sc)
    assert not result.fell
    assert len(result.touchdowns) >= PERIODIC_STEPS
    tds = result.touchdowns[:PERIODIC_STEPS]
    durations = np.array([td.swing_duration_s for td in tds])
    np.testing.assert_allclose(durations, sc.gait.swing_period_s, rtol=PERIOD_TOLERANCE)
    assert not any(td.adjusted for td in tds)
    # No drift: the CP offset from the stance CoP at touchdown is the closed form, every step.
    offsets = cp_offsets_stance(result)[:PERIODIC_STEPS]
    w = omega(sc.robot.com_height_m)
    off = nominal_offsets(
        sc.gait.speed_mps * sc.gait.swing_period_s, sc.gait.step_width_m, sc.gait.swing_period_s, w
    )
    np.testing.assert_allclose(offsets[:, 0], off.forward_end_m, atol=CP_OFFSET_DRIFT_TOL_M)
    np.testing.assert_allclose(offsets[:, 1], off.lateral_end_m, atol=CP_OFFSET_DRIFT_TOL_M)
    slope = np.polyfit(np.arange(PERIODIC_STEPS), offsets[:, 0], 1)[0]
    assert abs(slope) < 1e-5


def test_stepping_in_place_is_periodic():
    """A zero velocity steps on the spot (it is not a stop): every touchdown at the swing
    period, the CP offset the closed form for a zero stride, the feet where they began."""
    sc = plain_walk(speed_mps=0.0)
    result = run_scenario(sc)
    assert not result.fell
    tds = result.touchdowns[:PERIODIC_STEPS]
    assert len(tds) == PERIODIC_STEPS
    durations = np.array([td.swing_duration_s for td in tds])
    np.testing.assert_allclose(durations, sc.gait.swing_period_s, rtol=PERIOD_TOLERANCE)
    assert not any(td.adjusted for td in tds)
    offsets = cp_offsets_stance(result)[:PERIODIC_STEPS]
    w = omega(sc.robot.com_height_m)
    off = nominal_offsets(0.0, sc.gait.step_width_m, sc.gait.swing_period_s, w)
    np.testing.assert_allclose(offsets[:, 0], off.forward_end_m, atol=CP_OFFSET_DRIFT_TOL_M)
    np.testing.assert_allclose(offsets[:, 1], off.lateral_end_m, atol=CP_OFFSET_DRIFT_TOL_M)
    xs = np.array([td.actual_xy[0] for td in tds])
    assert np.max(np.abs(xs)) < CP_OFFSET_DRIFT_TOL_M


@pytest.mark.parametrize(("speed", "lateral"), [(-0.2, 0.0), (0.0, 0.2), (0.0, -0.2)])
def test_walks_backward_and_sideways_at_the_commanded_speed(speed, lateral):
    sc = plain_walk(duration_s=10.0, speed_mps=speed, lateral_speed_mps=lateral)
    result = run_scenario(sc)
    assert not result.fell, result.fall_reason
    t = result.log.column("t_s")
    walking = (t > 3.0) & (t < 9.0)
    vx = np.polyfit(t[walking], result.log.column("com_x_m")[walking], 1)[0]
    vy = np.polyfit(t[walking], result.log.column("com_y_m")[walking], 1)[0]
    assert (vx, vy) == pytest.approx((speed, lateral), abs=0.01)


def test_step_in_place_recovers_each_push_and_keeps_stepping():
    result = run_scenario(load_scenario("step_in_place", ["simulator.backend=lipm"]))
    assert not result.fell, result.fall_reason
    assert len(result.pushes) == 4 and not result.missed_pushes
    assert sum(td.adjusted for td in result.touchdowns) >= 4
    # A few steps after the last push (step 32), up to the stop, the swings are nominal.
    late = result.touchdowns[36:-1]
    assert late and all(abs(td.swing_duration_s - 0.5) < 0.01 for td in late)


IMPULSES = (
    "pushes=[{step: 8, phase: 0.5, direction: forward, impulse_mps: 0.35},"
    " {step: 16, phase: 0.5, direction: outward, impulse_mps: 0.35}]"
)


def test_impulses_are_recovered_because_the_cp_jump_is_not_read_as_a_force():
    """Kicks (instantaneous velocity changes) while stepping in place. Read as a force,
    the CP jump leaves the observer predicting a push that is over, and the robot runs
    off backward and falls; taken as a jump, both kicks are recovered."""
    overrides = ["simulator.backend=lipm", IMPULSES, "duration_s=12", "gait.stop_s=null"]
    result = run_scenario(load_scenario("step_in_place", overrides))
    assert not result.fell, result.fall_reason
    assert result.extra["cp_jumps"] == 2
    as_force = run_scenario(
        load_scenario("step_in_place", [*overrides, "controller.impulse_accel_mps2=0"])
    )
    assert as_force.fell and as_force.extra["cp_jumps"] == 0


def test_walks_with_measurement_noise():
    sc = plain_walk()
    sc.simulator.cp_noise_std_m = 0.003
    result = run_scenario(sc)
    assert not result.fell
    durations = np.array([td.swing_duration_s for td in result.touchdowns])
    np.testing.assert_allclose(durations, sc.gait.swing_period_s, rtol=0.1)
    assert np.all(np.isfinite(result.log.data[:, :13]))


def with_push(sc: Scenario, push: PushConfig) -> Scenario:
    sc = copy.deepcopy(sc)
    sc.pushes = [push]
    sc.validate()
    return sc


def touchdown_times(sc):
    return np.array([td.t for td in run_scenario(sc).touchdowns])


@pytest.mark.parametrize("timing", ["mechanical", "clock"])
def test_forward_push_moves_touchdown_only_under_mechanical_timing(timing):
    base = plain_walk(duration_s=8.0)
    base.controller.timing = timing
    push = PushConfig(step=6, phase=0.4, direction="forward", magnitude_n=200.0, duration_s=0.1)
    t_nominal = touchdown_times(base)
    t_pushed = touchdown_times(with_push(base, push))
    k = 6  # touchdown that ends step 6
    if timing == "mechanical":
        assert t_pushed[k] < t_nominal[k] - 0.02
        np.testing.assert_allclose(t_pushed[:k], t_nominal[:k], atol=1e-12)
    else:
        n = min(len(t_pushed), len(t_nominal))
        np.testing.assert_allclose(t_pushed[:n], t_nominal[:n], atol=1e-9)


def test_mechanical_survives_larger_pushes_than_clock_in_4_directions(capsys):
    # In each direction: the clock's limit, then the smallest push the clock's search saw
    # fell it; mechanical timing survives that push and the limit. The diagonals, and the
    # full limits of both rules, are the slow suite's sweeps
    # (tests/run/test_push_sweep_slow.py) and docs/results.md's.
    base = plain_walk(duration_s=10.0)
    rows = []
    for direction in range(0, 360, 90):
        trial = PushTrial(direction_deg=float(direction))
        clock_fell: list[float] = []

        def clock_survives(dv: float, trial: PushTrial = trial, fell=clock_fell) -> bool:
            ok = survives_push(base, trial, dv, "clock")
            if not ok:
                fell.append(dv)
            return ok

        clock = largest_survived(clock_survives, SCAN_STEP_LIPM_MPS, resolution_mps=0.05)
        fell_at = min(clock_fell)
        mech = [survives_push(base, trial, dv, "mechanical") for dv in (clock, fell_at)]
        rows.append((direction, clock, fell_at, mech))
    with capsys.disabled():
        print("\ndirection_deg  clock_limit_mps  clock_fell_at_mps  mechanical_survives_both")
        for d, c, f, m in rows:
            print(f"{d:13d}  {c:15.2f}  {f:17.2f}  {all(m)}")
    for d, c, f, m in rows:
        assert all(m), f"direction {d} deg: mechanical fell at the clock's {c} or {f} m/s"


def test_push_scenarios_survive_mechanical_and_fall_clock():
    for name in ("push_forward", "push_backward", "push_inward", "push_outward"):
        mech = run_scenario(load_scenario(name))
        clock = run_scenario(load_scenario(name, ["controller.timing=clock"]))
        assert not mech.fell, name
        assert any(td.adjusted for td in mech.touchdowns), name
        assert clock.fell, name


def test_stop_and_go_stands_still_then_walks_again():
    result = run_scenario(load_scenario("stop_and_go"))
    assert not result.fell
    t = result.log.column("t_s")
    vx = result.log.column("com_vx_mps")
    standing = (t > 6.0) & (t < 7.0)  # stopped by 4 s + a step, restarts at 7 s
    assert np.max(np.abs(vx[standing])) < 0.02
    walking_again = (t > 9.0) & (t < 11.0)
    assert np.mean(vx[walking_again]) > 0.4
    phase = result.log.column("phase")
    assert np.any(phase[standing] == 0)


def test_turn_reaches_ninety_degrees():
    result = run_scenario(load_scenario("turn"))
    assert not result.fell
    assert result.touchdowns[-1].heading_rad == pytest.approx(math.pi / 2, abs=0.05)


def test_path_reaches_last_waypoint():
    sc = load_scenario("path")
    result = run_scenario(sc)
    assert not result.fell
    end = (result.log.column("com_x_m")[-1], result.log.column("com_y_m")[-1])
    assert math.dist(end, sc.gait.waypoints[-1]) < sc.gait.waypoint_tolerance_m + 0.15


def test_sidestepping_follows_lateral_speed():
    sc = plain_walk(duration_s=10.0, speed_mps=0.2, lateral_speed_mps=0.1)
    result = run_scenario(sc)
    assert not result.fell
    t, y = result.log.column("t_s"), result.log.column("com_y_m")
    walking = (t > 3.0) & (t < 9.0)
    vy = np.polyfit(t[walking], y[walking], 1)[0]
    assert vy == pytest.approx(0.1, abs=0.01)


def test_latency_is_compensated_by_prediction():
    """The touchdown is commanded ahead by the contact latency: periods stay nominal."""
    sc = plain_walk(duration_s=10.0)
    sc.robot.touchdown_latency_s = 0.05
    result = run_scenario(sc)
    assert not result.fell
    durations = np.array([td.swing_duration_s for td in result.touchdowns])
    np.testing.assert_allclose(durations, sc.gait.swing_period_s, rtol=PERIOD_TOLERANCE)


def test_lead_time_brings_contact_forward():
    """[0092]: contact a lead time before the CP reaches the threshold."""
    lead = 0.05
    sc = plain_walk(duration_s=10.0)
    sc.controller.lead_s = lead
    sc.controller.step_chooser = "analytic"  # the timing rule alone: no CoP optimisation
    result = run_scenario(sc)
    assert not result.fell
    durations = np.array([td.swing_duration_s for td in result.touchdowns])
    # The first step starts exactly on the pattern, so it is one lead short of nominal.
    assert durations[0] == pytest.approx(sc.gait.swing_period_s - lead, abs=2e-3)
    # Touching down early every step gives a steady, slower gait: the CP starts each step
    # short of the pattern and takes longer to reach the threshold.
    assert np.ptp(durations[-6:]) < 5e-3
    assert durations[-1] > sc.gait.swing_period_s
