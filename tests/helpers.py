"""Shared test helpers."""

import math

import numpy as np
import pytest

from mpc.config.schema import ReachConfig, RobotConfig, Scenario
from mpc.pattern.footstep import Footstep
from mpc.run.runner import RunResult, build_simulation, run_scenario, run_simulation
from mpc.stepping.mpc_chooser import make_step_chooser
from mpc.terrain.foothold import Foothold, foothold_under
from mpc.terrain.layout import footholds_of

# A turn's end heading measured on each foot within this of the command. [rad]
TURN_TOLERANCE_RAD = 0.1
# The planned end heading within this: the scenarios' yaw rates are pi/8 to 4 digits. [rad]
PLANNED_TURN_TOLERANCE_RAD = 1e-3


# The log's leading columns (time, CoM, CP, CoP, ...) must be finite on every row.
FINITE_LOG_COLUMNS = 13


def assert_clean_run(scenario: Scenario, result: RunResult) -> None:
    """What every MuJoCo run of a shipped scenario must give: no simulator warning, a
    finite log, no footstep on a keep-out patch (the LIPM has no simulator warnings).
    No fall is each caller's check."""
    assert result.extra.get("simulator_warnings", {}) == {}
    assert np.all(np.isfinite(result.log.data[:, :FINITE_LOG_COLUMNS]))
    terrain = make_step_chooser(scenario).terrain
    for td in result.touchdowns:
        landed = Footstep(tuple(td.actual_xy), td.heading_rad, td.foot)
        assert not terrain.blocks(landed), f"{scenario.name}: on a keep-out at t={td.t:.2f}"


def touchdowns_with_stance(result: RunResult):
    """Each touchdown with the footstep the robot stood on when it was made."""
    feet = {f.side: f for f in result.initial_feet}
    for td in result.touchdowns:
        yield td, feet["right" if td.foot == "left" else "left"]
        feet[td.foot] = Footstep(
            tuple(td.actual_xy), td.heading_rad, td.foot, feet[td.foot].cop_offset_foot
        )


def assert_walks_steadily(
    scenario: Scenario, min_steps: int, speed_mps: float, base_band_m: float
) -> RunResult:
    """Run a MuJoCo walk or trot and check it: no fall, at least ``min_steps`` steps,
    the commanded speed within 10% (from the third touchdown to the one before the
    last), the base within ``base_band_m`` of its initial height, no MuJoCo warning and
    no failed whole-body solve."""
    result = run_scenario(scenario)
    assert not result.fell, result.fall_reason
    assert len(result.touchdowns) >= min_steps
    first, last = result.touchdowns[2], result.touchdowns[-2]
    speed = (last.actual_xy[0] - first.actual_xy[0]) / (last.t - first.t)
    assert speed == pytest.approx(speed_mps, rel=0.1)
    z0 = float(build_simulation(scenario).backend.data.qpos[2])
    band = result.extra["pelvis_height_m"]
    assert z0 - base_band_m <= band["min"] and band["max"] <= z0 + base_band_m
    assert result.extra["simulator_warnings"] == {}
    assert result.extra["wbc_failures"] == 0
    return result


def assert_turns_90_degrees(scenario: Scenario) -> RunResult:
    """Run a MuJoCo turn of pi/2 and check it: no fall, the last footstep planned at
    pi/2, and both feet as measured by the simulator at the end turned as far (the
    planned heading follows the command exactly; slipping feet would not)."""
    sim = build_simulation(scenario)
    result = run_simulation(sim)
    assert not result.fell, result.fall_reason
    assert_clean_run(scenario, result)
    assert result.touchdowns[-1].heading_rad == pytest.approx(
        math.pi / 2, abs=PLANNED_TURN_TOLERANCE_RAD
    )
    end = sim.backend.measure()
    for foot in (end.left, end.right):
        assert foot.heading_rad == pytest.approx(math.pi / 2, abs=TURN_TOLERANCE_RAD)
    return result


def speed_between(result: RunResult, t0: float, t1: float) -> float:
    """Forward speed over the touchdowns between ``t0`` and ``t1`` [m/s]."""
    tds = [td for td in result.touchdowns if t0 <= td.t <= t1]
    return (tds[-1].actual_xy[0] - tds[0].actual_xy[0]) / (tds[-1].t - tds[0].t)


def rk4_step(f, x: np.ndarray, h: float) -> np.ndarray:
    """One classic Runge-Kutta step of x' = f(x) over ``h``."""
    k1 = f(x)
    k2 = f(x + 0.5 * h * k1)
    k3 = f(x + 0.5 * h * k2)
    k4 = f(x + h * k3)
    return x + h / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4)


def rk4_lipm(com, vel, cop, w, t, force=(0.0, 0.0), mass=1.0, steps=20000):
    """Classic RK4 on c'' = w^2 (c - p) + F/m; an independent reference."""
    com, vel, cop, force = (np.asarray(x, dtype=float) for x in (com, vel, cop, force))
    h = t / steps

    def f(state):
        c, v = state[:2], state[2:]
        return np.concatenate([v, w * w * (c - cop) + force / mass])

    s = np.concatenate([com, vel])
    for _ in range(steps):
        s = rk4_step(f, s, h)
    return s[:2], s[2:]


def short_robot_scenario() -> Scenario:
    """A random robot from the ceiling's test ranges (seeded numpy draw): short legs
    (0.35 m, CoM 0.32 m: 0.14 m of lean), wide soles, slow quickest step (0.35 s), walking
    at 0.09 m/s with 0.5 s swings."""
    robot = RobotConfig(
        com_height_m=0.3198237698018241,
        leg_length_m=0.35415439550892086,
        foot_length_m=0.1759758778272973,
        foot_width_m=0.07902755657606898,
        reach=ReachConfig(
            forward_m=0.15351563309479294,
            backward_m=0.09033090594801382,
            lateral_min_m=0.11706244146936302,
            lateral_max_m=0.21307617088702402,
        ),
        min_swing_s=0.3494419871578422,
        max_swing_s=0.8559760063291242,
    )
    sc = Scenario(name="short-robot", duration_s=10.0, robot=robot)
    sc.gait.swing_period_s = 0.5
    sc.gait.speed_mps = 0.09210937985687576
    sc.gait.step_width_m = 0.14106587382377828
    sc.validate()
    return sc


def scenario_footholds(sc: Scenario) -> tuple[Foothold, ...]:
    return footholds_of(sc.terrain, sc.gait.first_swing)


def half_sole(sc: Scenario) -> tuple[float, float]:
    """Half the sole's length and width [m]."""
    return 0.5 * sc.robot.foot_length_m, 0.5 * sc.robot.foot_width_m


def foothold_of(sc: Scenario, holds, xy, heading: float) -> Foothold | None:
    """The foothold a sole centred at ``xy`` stands on, all of it, or None."""
    return foothold_under(holds, tuple(xy), heading, *half_sole(sc))


def assert_every_footstep_on_a_foothold(sc: Scenario, result: RunResult) -> None:
    holds = scenario_footholds(sc)
    for td in result.touchdowns:
        hold = foothold_of(sc, holds, td.actual_xy, td.heading_rad)
        assert hold is not None, td
        assert td.height_m == pytest.approx(hold.height_m, abs=1e-9), td  # on its top
    assert np.all(np.isfinite(result.log.column("cp_x_m")))
    assert np.all(np.isfinite(result.log.column("cop_x_m")))


def assert_every_footstep_on_a_block_or_the_floor(sc: Scenario, result: RunResult) -> list:
    """Blocks on the floor: each footstep wholly on a block at its top, or wholly off every
    block at height 0 (its sole clear of them); no NaN. Returns per touchdown its block (None:
    the floor)."""
    from mpc.geometry.polygon import ConvexPolygon

    holds = scenario_footholds(sc)
    hl, hw = half_sole(sc)
    on = []
    for td in result.touchdowns:
        hold = foothold_of(sc, holds, td.actual_xy, td.heading_rad)
        if hold is not None:
            assert td.height_m == pytest.approx(hold.height_m, abs=1e-9), td
        else:
            tol = 1e-6  # a sole that grazes an edge (OSQP's accuracy) is not over it
            sole = ConvexPolygon.rectangle(-hl + tol, hl - tol, -hw + tol, hw - tol)
            sole = sole.transformed(tuple(td.actual_xy), td.heading_rad)
            assert not any(sole.overlaps(f.polygon) for f in holds), td  # not over an edge
            assert td.height_m == 0.0, td
        on.append(hold)
    assert np.all(np.isfinite(result.log.column("cp_x_m")))
    assert np.all(np.isfinite(result.log.column("cop_x_m")))
    return on
