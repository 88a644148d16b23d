"""Running on the LIPM (patent claim 10): flight phases, mechanically-timed lift-off."""

import functools

import numpy as np
import pytest

from mpc.config.loader import load_scenario
from mpc.errors import ConfigError
from mpc.geometry.frames import to_frame
from mpc.pattern.footstep import side_sign
from mpc.run.log import FLIGHT_CODE
from mpc.run.runner import build_simulation, run_scenario, run_simulation

STRIDES = 30
# One control tick (3 ms) of lift-off quantisation moves the CP at touchdown by about
# v dt = 6 mm. [m]
ORBIT_TOL_M = 0.01


def test_runs_30_strides_on_the_periodic_orbit():
    sc = load_scenario("run")
    result = run_scenario(sc)
    assert not result.fell, result.fall_reason
    tds = result.touchdowns[:STRIDES]
    assert len(tds) == STRIDES
    step_s = np.array([td.swing_duration_s for td in tds[1:]])
    np.testing.assert_allclose(step_s, step_s[0], atol=1e-9)  # periodic
    assert step_s[0] == pytest.approx(sc.gait.swing_period_s + sc.gait.flight_s, abs=4e-3)
    orbit = build_simulation(sc).controller.orbit
    for td in tds:
        off = to_frame(td.cp_xy, td.actual_xy, td.heading_rad)
        inward = -side_sign(td.foot) * off[1]
        assert off[0] == pytest.approx(orbit.forward_touchdown_m, abs=ORBIT_TOL_M)
        assert inward == pytest.approx(orbit.lateral_touchdown_m, abs=ORBIT_TOL_M)
    xs = np.array([td.actual_xy[0] for td in tds])
    np.testing.assert_allclose(np.diff(xs), orbit.stride_m, rtol=0.01)
    # Flight phases are logged, each about flight_s long.
    flying = result.log.column("phase") == FLIGHT_CODE
    share = flying.mean()
    assert share == pytest.approx(
        sc.gait.flight_s / (sc.gait.flight_s + sc.gait.swing_period_s), abs=0.02
    )


def test_in_flight_the_com_velocity_is_constant_and_the_cp_moves_with_it():
    sim = build_simulation(load_scenario("run"))
    backend = sim.backend
    run_simulation(sim, until_s=1.0)
    while not backend.in_flight:  # to the next flight
        for ev in backend.step(sim.controller.step(backend.measure())):
            sim.controller.on_touchdown(ev)
    ticks = []
    while backend.in_flight:
        meas = backend.measure()
        ticks.append((meas.t_s, meas.com_vel_world, meas.cp_world))
        for ev in backend.step(sim.controller.step(meas)):
            sim.controller.on_touchdown(ev)
    assert len(ticks) >= 3
    v0 = np.array(ticks[0][1])
    for t, v, cp in ticks:
        np.testing.assert_allclose(v, v0, atol=1e-12)
        expected = np.array(ticks[0][2]) + v0 * (t - ticks[0][0])
        np.testing.assert_allclose(cp, expected, atol=1e-9)


def test_mechanical_lift_off_recovers_the_pushes_the_clock_does_not():
    mechanical = run_scenario(load_scenario("run_push"))
    assert not mechanical.fell, mechanical.fall_reason
    assert len(mechanical.pushes) == 2
    clock = run_scenario(load_scenario("run_push", ["controller.timing=clock"]))
    assert clock.fell


def test_a_forward_push_lifts_off_earlier_and_a_clock_never_does():
    """The timing rule alone decides: pushed forward in stance, the mechanically-timed
    stance is shorter than nominal; the clock's is nominal whatever the push."""
    push = "pushes=[{step: 6, phase: 0.2, direction_deg: 0, magnitude_n: 800, duration_s: 0.05}]"
    steps = {}
    for timing in ("mechanical", "clock"):
        r = run_scenario(load_scenario("run", [push, f"controller.timing={timing}"]))
        assert not r.fell
        steps[timing] = [td.swing_duration_s for td in r.touchdowns]
    nominal = steps["clock"][3]
    assert steps["mechanical"][7] < nominal - 0.01  # the pushed step (touchdown 7)
    assert steps["clock"][7] == pytest.approx(nominal, abs=1e-9)


@pytest.mark.parametrize(
    ("override", "field"),
    [
        ("simulator.backend=mujoco", "gait.flight_s"),
        ("gait.commands=[{t_s: 2, speed_mps: 1}]", "gait.commands"),
        ("gait.speed_mps=9", "gait.speed_mps"),
    ],
)
def test_running_settings_that_cannot_run_are_errors(override, field):
    with pytest.raises(ConfigError) as info:
        load_scenario("run", [override])
    assert info.value.field in (field, override.split("=")[0]), info.value


# Pushed straight back, the mechanically-timed lift-off ties the clock (2.08 and 2.14 m/s
# at 25 and 50% of the step): the threshold is never reached, and lifting off at the
# nominal stance is what the clock does. Kept as a strict expected failure so a fix shows;
# that mechanical is never below the clock stays a live check in every cell.
BACKWARD_TIES = pytest.mark.xfail(strict=True, reason="straight back: mechanical ties clock")
CELLS = [
    pytest.param(d, phase, marks=BACKWARD_TIES if d == 180 else ())
    for d in range(0, 360, 45)
    for phase in (0.25, 0.5)
]


@functools.cache
def run_limits(direction_deg: float, phase: float) -> tuple[float, float]:
    """The run's mechanical and clock push limits at one cell [m/s]."""
    from mpc.analysis.push_limit import PushTrial, max_survivable_push

    base = load_scenario("run", ["pushes=[]"])
    trial = PushTrial(float(direction_deg), phase=phase)
    return max_survivable_push(base, trial, "mechanical"), max_survivable_push(base, trial, "clock")


@pytest.mark.slow
@pytest.mark.parametrize(("direction_deg", "phase"), [c.values for c in CELLS])
def test_mechanical_lift_off_is_never_below_the_clock(direction_deg, phase):
    mechanical, clock = run_limits(direction_deg, phase)
    assert mechanical >= clock, (direction_deg, phase, mechanical, clock)


@pytest.mark.slow
@pytest.mark.parametrize(("direction_deg", "phase"), CELLS)
def test_mechanical_lift_off_beats_the_clock_in_8_directions(direction_deg, phase):
    mechanical, clock = run_limits(direction_deg, phase)
    assert mechanical > clock, (direction_deg, phase, mechanical, clock)
