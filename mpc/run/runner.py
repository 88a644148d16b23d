"""Run a scenario: build the simulator and controller, close the loop, collect results."""

from __future__ import annotations

import copy
import math
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from mpc.config.schema import START_HEADING_RAD, START_POS_WORLD_M, Scenario
from mpc.control.controller import Phase, WalkingController, initial_feet
from mpc.control.timing import Rule
from mpc.errors import MpcError
from mpc.geometry.frames import NAN2
from mpc.geometry.keepout import keepouts_of
from mpc.pattern.commands import BodyPose, CommandSource, command_source
from mpc.pattern.footstep import Footstep, side_sign
from mpc.pattern.planner import FootstepPlanner
from mpc.run.log import (
    FLIGHT_CODE,
    INITIATING_CODE,
    STANDING_CODE,
    WALKING_CODE,
    TimeSeriesLog,
)
from mpc.run.perturbations import PerturbationRecorder
from mpc.run.pushes import AppliedPush, PushSchedule, push_when, start_push
from mpc.sim.backend import SimulatorBackend, TouchdownEvent, percentiles_us
from mpc.sim.faults import SensorFaults, plant_faults
from mpc.sim.lipm_sim import LipmSimulator
from mpc.stepping.choice import adjusted_tolerance_m
from mpc.stepping.mpc_chooser import MpcStepChooser, make_step_chooser
from mpc.stepping.region import RegionRecorder, RegionSnapshot
from mpc.terrain.layout import footholds_of
from mpc.terrain.sequence import FootholdSequence

# The robot starts standing here, facing +x. [m], [rad]
START_POSE = BodyPose(START_POS_WORLD_M, START_HEADING_RAD)
# Progress callbacks every this many ticks (keeps the loop cheap).
PROGRESS_EVERY_TICKS = 500
# The foot a run starts on.
RUNNING_START_SIDE = "right"
PHASE_CODE = {
    Phase.STANDING: STANDING_CODE,
    Phase.INITIATING: INITIATING_CODE,
    Phase.WALKING: WALKING_CODE,
    Phase.FLIGHT: FLIGHT_CODE,
}
STANCE_CODE = {None: -1.0, "left": 0.0, "right": 1.0}
RULE_CODE = {Rule.NONE: 0.0, Rule.CROSSING: 1.0, Rule.ADJUST: 2.0, Rule.CLOCK: 3.0}
NS_TO_US = 1e-3
US_TO_S = 1e-6


@dataclass
class Touchdown:
    """One touchdown as it happened, with what the controller intended."""

    t: float  # contact time [s]
    foot: str
    swing_duration_s: float
    nominal_swing_s: float  # the pattern's swing period for this step [s]
    planned_xy: list[float]  # pattern footstep [m]
    commanded_xy: list[float]  # footstep the controller commanded [m]
    actual_xy: list[float]  # where it landed [m]
    threshold_xy: list[float]  # threshold in force when touchdown was commanded [m]
    cp_xy: list[float]  # measured CP at contact [m]
    adjusted: bool  # commanded beyond adjusted_tolerance_m from the pattern
    adjustment_m: float  # |commanded - planned| [m]
    landing_error_m: float  # |actual - commanded|: how well the foot went there [m]
    reach_clipped: bool
    early_clipped: bool
    heading_rad: float
    # Contact after the time the controller commanded it for (NaN: not commanded, e.g.
    # a swing that ran to its maximum); late when the foot was too high to come down. [s]
    contact_lag_s: float = math.nan
    height_m: float = 0.0  # the sole's height where it landed (the foothold's top) [m]


@dataclass
class RunResult:
    """Everything a run produced."""

    scenario: Scenario
    log: TimeSeriesLog
    touchdowns: list[Touchdown]
    pushes: list[AppliedPush]
    fell: bool
    fall_reason: str | None
    sim_time_s: float
    wall_time_s: float
    initial_feet: tuple[Footstep, Footstep]
    extra: dict[str, Any] = field(default_factory=dict)
    # Scheduled pushes that never started (the run ended or the robot fell first).
    missed_pushes: list[str] = field(default_factory=list)

    @property
    def realtime_factor(self) -> float:
        return self.sim_time_s / self.wall_time_s if self.wall_time_s > 0 else math.inf


@dataclass
class Simulation:
    """A ready-to-run closed loop: controller, backend, the sensor faults between them."""

    scenario: Scenario
    controller: WalkingController
    backend: SimulatorBackend
    feet: tuple[Footstep, Footstep]
    sensors: SensorFaults = field(default_factory=lambda: SensorFaults([]))
    regions: RegionRecorder | None = None  # step constraint regions at disturbed steps

    @property
    def region_snapshots(self) -> list[RegionSnapshot]:
        """The step constraint regions recorded so far (none without a recorder)."""
        return self.regions.snapshots if self.regions is not None else []


def make_backend(
    scenario: Scenario, left: Footstep, right: Footstep, com_world: tuple[float, float]
) -> SimulatorBackend:
    """The simulator backend the scenario names."""
    sim = scenario.simulator
    plant = plant_faults(scenario.faults)
    if sim.backend == "lipm":
        return LipmSimulator(
            scenario.robot,
            sim,
            scenario.controller.rate_hz,
            left,
            right,
            com_world,
            scenario.seed,
            keepouts_of(scenario.obstacles),
            plant,
            footholds_of(scenario.terrain, scenario.gait.first_swing),
            ground=scenario.terrain.ground,
        )
    if sim.backend == "mujoco":
        from mpc.sim.mujoco_sim import MujocoSimulator  # imports MuJoCo and pinocchio

        return MujocoSimulator(
            scenario.robot,
            sim,
            scenario.controller.rate_hz,
            left,
            right,
            scenario.seed,
            plant,
            footholds_of(scenario.terrain, scenario.gait.first_swing),
            scenario.terrain.ground,
            scenario.faults,
        )
    raise ValueError(f"unknown simulator backend {sim.backend!r}")  # validate() prevents this


def build_simulation(scenario: Scenario, commands: CommandSource | None = None) -> Simulation:
    """Controller and backend for a validated scenario, the robot standing at the origin.

    In MuJoCo the robot's body (mass, CoM height, leg length, feet, least touchdown
    latency) is the model's (:func:`~mpc.multibody.body.bind_model_body`; a scenario value
    that disagrees with the model is a ConfigError). ``commands``: where the velocity
    command comes from (default: the scenario's schedule or waypoints); a
    :class:`~mpc.pattern.live.LiveCommands` lets a program steer the robot as it walks.
    """
    if scenario.gait.flight_s > 0.0:
        if commands is not None:
            raise MpcError("a run (gait.flight_s > 0) follows its orbit: no command source")
        return _build_running(scenario)
    if scenario.simulator.backend == "mujoco":
        from mpc.multibody.body import bind_model_body

        scenario = bind_model_body(copy.deepcopy(scenario))
    footholds = footholds_of(scenario.terrain, scenario.gait.first_swing)
    robot = scenario.robot
    sequence = (
        FootholdSequence(
            footholds,
            0.5 * robot.foot_length_m,
            0.5 * robot.foot_width_m,
            scenario.terrain.ground,
        )
        if footholds
        else None
    )
    source = command_source(scenario.gait, START_POSE) if commands is None else commands
    planner = FootstepPlanner(scenario.gait, source, sequence)
    left, right = initial_feet(planner, START_POSE, scenario.gait.swing_period_s)
    controller = WalkingController(
        scenario, planner, left, right, chooser=make_step_chooser(scenario)
    )
    backend = make_backend(scenario, left, right, START_POSE.pos_world)
    sensors = SensorFaults(scenario.faults, scenario.seed)
    regions = RegionRecorder(scenario.robot, controller.timing)
    return Simulation(scenario, controller, backend, (left, right), sensors, regions)


def _build_running(scenario: Scenario) -> Simulation:
    """A run on the LIPM running simulator, started on its periodic orbit: touchdown of
    the right foot at the origin, the left foot a step behind."""
    from mpc.control.running import RunningController
    from mpc.sim.running_sim import RunningLipmSimulator

    left, right = _running_start_feet(scenario)
    controller = RunningController(scenario, left, right, stance=RUNNING_START_SIDE)
    orbit, w = controller.orbit, controller.w
    stance = controller.stance
    inward = -side_sign(RUNNING_START_SIDE)  # toward the other foot's side
    com = (
        stance.pos_world[0] + orbit.forward_touchdown_m - orbit.flight_speed_mps / w,
        stance.pos_world[1] + inward * (orbit.lateral_touchdown_m - orbit.lateral_speed_mps / w),
    )
    vel = (orbit.flight_speed_mps, inward * orbit.lateral_speed_mps)
    backend = RunningLipmSimulator(
        scenario.robot,
        scenario.simulator,
        scenario.controller.rate_hz,
        left,
        right,
        RUNNING_START_SIDE,
        com,
        vel,
        scenario.gait.flight_s,
        scenario.seed,
    )
    sensors = SensorFaults(scenario.faults, scenario.seed)
    return Simulation(scenario, controller, backend, (left, right), sensors, None)


def _running_start_feet(scenario: Scenario) -> tuple[Footstep, Footstep]:
    """The run's first stance foot (right) at the origin, the left one step behind."""
    gait = scenario.gait
    stride = gait.speed_mps * (gait.swing_period_s + gait.flight_s)
    right = Footstep((0.0, 0.0), 0.0, "right", (0.0, 0.0), gait.swing_period_s)
    left = Footstep((-stride, gait.step_width_m), 0.0, "left", (0.0, 0.0), gait.swing_period_s)
    return left, right


def run_simulation(
    simulation: Simulation,
    progress: Callable[[float], None] | None = None,
    until_s: float | None = None,
    observer: Callable[[float], None] | None = None,
) -> RunResult:
    """Close the loop for ``scenario.duration_s`` (or to ``until_s`` [s], leaving the
    simulation there to inspect) or until the robot falls. ``observer(t)`` is called after
    every tick (e.g. a video recorder)."""
    scenario = simulation.scenario
    ctrl, sim = simulation.controller, simulation.backend
    dt = sim.control_period_s
    end_s = scenario.duration_s if until_s is None else min(until_s, scenario.duration_s)
    n_ticks = round(end_s / dt)
    log = TimeSeriesLog(n_ticks + 1)
    schedule = PushSchedule(scenario.pushes, 0.5 * dt)
    touchdowns: list[Touchdown] = []
    applied: list[AppliedPush] = []
    status = ctrl.status
    mass = scenario.robot.mass_kg
    adjusted_tol = adjusted_tolerance_m(scenario.robot.reach)
    wall0 = time.perf_counter()
    t = 0.0
    sensors = simulation.sensors
    regions = simulation.regions
    person = PerturbationRecorder(mass)
    for tick in range(n_ticks):
        raw = sim.measure()
        meas = sensors.apply(raw)
        t = meas.t_s
        tick_start_ns = time.perf_counter_ns()
        command = ctrl.step(meas)
        controller_us = (time.perf_counter_ns() - tick_start_ns) * NS_TO_US
        if regions is not None:
            regions.observe(ctrl.disturbed_tick)
        for push in schedule.due(t, status):
            applied.append(start_push(push, status, sim, t, mass))
        pushed_by_person = person.observe(t, sim.user_force_world_n, dt, status.step_index)
        if pushed_by_person is not None:
            applied.append(pushed_by_person)
        _log_tick(log, raw, meas.cp_world, status, sim, controller_us)
        for event in sim.step(command):
            touchdowns.append(_touchdown_record(event, ctrl, adjusted_tol))
            ctrl.on_touchdown(event)
        if observer is not None:
            observer(t)
        if sim.fell:
            break
        if progress is not None and tick % PROGRESS_EVERY_TICKS == 0:
            progress(t)
    wall = time.perf_counter() - wall0
    sim_time = sim.measure().t_s
    still_pushed = person.finish(sim_time)
    if still_pushed is not None:
        applied.append(still_pushed)
    return RunResult(
        scenario=scenario,
        log=log,
        touchdowns=touchdowns,
        pushes=applied,
        fell=sim.fell,
        fall_reason=sim.fall_reason,
        sim_time_s=sim_time,
        wall_time_s=wall,
        initial_feet=simulation.feet,
        extra={
            **_chooser_stats(ctrl),
            "region_snapshots": simulation.region_snapshots,
            **tick_time_stats(log.column("controller_us"), _tick_budget_us(scenario)),
            **sim.stats(),
            "sensor_dropout_ticks": sensors.dropout_ticks,
            "blind_ticks": ctrl.status.blind_ticks,
            "nan_guards": ctrl.status.nan_guards,
            "cp_jumps": ctrl.cp_jumps,
        },
        missed_pushes=[push_when(p) for p in schedule.pending],
    )


def _chooser_stats(ctrl: WalkingController) -> dict[str, Any]:
    """Step-chooser figures for the summary: fallbacks and MPC timing."""
    chooser = ctrl.chooser
    if chooser is None:  # running: the landing place is the orbit's
        return {"fallbacks": 0, "deadline_hits": 0}
    stats: dict[str, Any] = {
        "fallbacks": ctrl.status.fallbacks,
        "deadline_hits": chooser.deadline_hits,
    }
    if isinstance(chooser, MpcStepChooser):
        stats["qp_solver"] = chooser.mpc.solver_name
        stats["mpc_solve_us"] = percentiles_us(chooser.solve_wall_s)
        stats["qp_solver_time_us"] = percentiles_us(chooser.solver_time_s)
        stats["mpc_last_error"] = chooser.last_error
        stats["mpc_backup_solves"] = chooser.mpc.backup_solves
    return stats


def run_scenario(
    scenario: Scenario,
    progress: Callable[[float], None] | None = None,
    commands: CommandSource | None = None,
    observer: Callable[[float], None] | None = None,
) -> RunResult:
    """Build and run a validated scenario (``commands``: as :func:`build_simulation`;
    ``observer(t)`` after every tick, as :func:`run_simulation`)."""
    return run_simulation(build_simulation(scenario, commands), progress, observer=observer)


def _tick_budget_us(scenario: Scenario) -> float:
    """The time a controller tick may take: the MPC's deadline, else the control period
    (a tick must end before the next begins) [us]."""
    budget = scenario.controller.mpc.budget_us
    return budget if budget > 0.0 else 1.0 / (scenario.controller.rate_hz * US_TO_S)


def tick_time_stats(controller_us: np.ndarray, budget_us: float) -> dict[str, Any]:
    """The controller's time per tick against its budget, for the summary: percentiles
    [us] and how many ticks took longer than ``budget_us`` [us]."""
    over = int(np.count_nonzero(controller_us > budget_us))
    return {
        "controller_tick_us": percentiles_us(controller_us * US_TO_S),
        "tick_budget_us": budget_us,
        "ticks_over_budget": over,
    }


def _log_tick(
    log: TimeSeriesLog, meas, cp_measured, status, sim: SimulatorBackend, controller_us: float
) -> None:
    """One row: the backend's state ``meas``, the CP the controller was given (after any
    sensor fault), the controller's status and its time this tick [us]."""
    cp = sim.true_cp_world
    cop = sim.cop_world
    ground_cop, cmp_ = sim.measured_pivots_world()  # one pass over the contacts
    ground_cop = NAN2 if ground_cop is None else ground_cop  # nothing bears weight
    cmp_ = NAN2 if cmp_ is None else cmp_
    scripted, by_person = sim.push_force_world_n, sim.user_force_world_n
    push = (scripted[0] + by_person[0], scripted[1] + by_person[1])
    th, pth, tgt = status.threshold_world, status.pattern_threshold_world, status.swing_target_world
    walking = status.phase is Phase.WALKING
    log.append(
        (
            meas.t_s,
            meas.com_world[0],
            meas.com_world[1],
            meas.com_vel_world[0],
            meas.com_vel_world[1],
            cp[0],
            cp[1],
            cp_measured[0],
            cp_measured[1],
            status.cp_est_world[0],
            status.cp_est_world[1],
            cop[0],
            cop[1],
            th[0],
            th[1],
            pth[0] if walking else math.nan,
            pth[1] if walking else math.nan,
            tgt[0],
            tgt[1],
            status.time_to_threshold_s if walking else math.nan,
            PHASE_CODE[status.phase],
            STANCE_CODE[status.stance_side] if walking else -1.0,
            float(status.step_index),
            status.swing_elapsed_s if walking else math.nan,
            push[0],
            push[1],
            RULE_CODE[status.rule],
            controller_us,
            ground_cop[0],
            ground_cop[1],
            cmp_[0],
            cmp_[1],
        )
    )


def _touchdown_record(
    event: TouchdownEvent, ctrl: WalkingController, tolerance_m: float
) -> Touchdown:
    intent = ctrl.pop_intent()
    planned = ctrl.plan[0].footstep.pos_world if ctrl.plan else event.commanded_world
    commanded = event.commanded_world
    if intent is not None:
        planned, commanded = intent.planned_world, intent.target_world
    actual = event.footstep.pos_world
    threshold = intent.threshold_world if intent else ctrl.status.threshold_world
    cp = event.cp_world
    adjustment = math.hypot(commanded[0] - planned[0], commanded[1] - planned[1])
    return Touchdown(
        t=event.t_s,
        foot=event.side,
        swing_duration_s=event.swing_duration_s,
        nominal_swing_s=ctrl.status.nominal_swing_s,
        planned_xy=[planned[0], planned[1]],
        commanded_xy=[commanded[0], commanded[1]],
        actual_xy=[actual[0], actual[1]],
        threshold_xy=[threshold[0], threshold[1]],
        cp_xy=[cp[0], cp[1]],
        adjusted=adjustment > tolerance_m,
        adjustment_m=adjustment,
        landing_error_m=math.hypot(actual[0] - commanded[0], actual[1] - commanded[1]),
        reach_clipped=event.reach_clipped,
        early_clipped=event.early_clipped,
        heading_rad=event.footstep.heading_rad,
        contact_lag_s=event.t_s - intent.contact_due_s if intent else math.nan,
        height_m=event.footstep.height_m,
    )
