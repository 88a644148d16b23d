"""Typed scenario configuration. Units are in the field names and comments.

Each dataclass has ``validate()``, which raises :class:`~mpc.errors.ConfigError` naming the
field and what is allowed. Frames: "world" is the ground frame (x forward at start, y left,
z up); "stance frame" is the stance foot's frame (x along its heading, y to its left).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Literal

from mpc.errors import ConfigError
from mpc.geometry.swing_reach import DEFAULT_SWING_MAX_ACCEL_MPS2

TimingMode = Literal["mechanical", "clock"]
SimBackendName = Literal["lipm", "mujoco"]
FootSide = Literal["left", "right"]
PushDirection = Literal["forward", "backward", "inward", "outward"]

StepChooserName = Literal["mpc", "analytic"]
QpSolverName = Literal["osqp", "daqp"]

TIMING_MODES: tuple[str, ...] = ("mechanical", "clock")
STEP_CHOOSERS: tuple[str, ...] = ("mpc", "analytic")
QP_SOLVERS: tuple[str, ...] = ("osqp", "daqp")
SIM_BACKENDS: tuple[str, ...] = ("lipm", "mujoco")
# Multibody robots in models/ the MuJoCo backend can run (their leg layouts: mpc/multibody/legs.py).
ROBOT_MODELS: tuple[str, ...] = ("biped", "quadruped")

# Control rates the patent allows: each tick the CP is measured (patent [0070]). [Hz]
MIN_CONTROL_RATE_HZ = 100.0
MAX_CONTROL_RATE_HZ = 1000.0
# The physics must run at least this fast (the requirement). [Hz]
MIN_PHYSICS_RATE_HZ = 1000.0
# Largest lead time the patent describes ([0092]). [s]
MAX_LEAD_S = 0.1


def _require(cond: bool, field_name: str, reason: str) -> None:
    if not cond:
        raise ConfigError(reason, field=field_name)


def _positive(value: float, field_name: str) -> None:
    _require(math.isfinite(value) and value > 0.0, field_name, f"must be > 0, got {value}")


def _non_negative(value: float, field_name: str) -> None:
    _require(math.isfinite(value) and value >= 0.0, field_name, f"must be >= 0, got {value}")


def _finite(value: float, field_name: str) -> None:
    _require(math.isfinite(value), field_name, f"must be a finite number, got {value}")


@dataclass
class ReachConfig:
    """Where the swing foot can land, in the stance foot's frame (patent [0109], 810)."""

    forward_m: float = 0.45  # furthest step ahead of the stance foot [m]
    backward_m: float = 0.30  # furthest step behind it (a distance, >= 0) [m]
    # Least sideways distance toward the swing side; negative lets the feet cross (the
    # virtual feet of a trot, both under the body). [m]
    lateral_min_m: float = 0.10
    lateral_max_m: float = 0.45  # largest sideways distance toward the swing side [m]

    def validate(self) -> None:
        _positive(self.forward_m, "forward_m")
        _non_negative(self.backward_m, "backward_m")
        _require(
            math.isfinite(self.lateral_min_m),
            "lateral_min_m",
            f"must be a finite distance, got {self.lateral_min_m}",
        )
        _require(
            self.lateral_max_m > self.lateral_min_m,
            "lateral_max_m",
            f"must be > lateral_min_m ({self.lateral_min_m}), got {self.lateral_max_m}",
        )


@dataclass
class RobotConfig:
    """Point-mass robot with rectangular feet and reach limits."""

    mass_kg: float = 60.0  # total mass [kg]
    com_height_m: float = 0.85  # constant CoM height z0 [m]
    leg_length_m: float = 1.0  # ankle-to-hip length at full extension [m]
    foot_length_m: float = 0.22  # sole length along the foot heading [m]
    foot_width_m: float = 0.10  # sole width [m]
    reach: ReachConfig = field(default_factory=ReachConfig)
    # Point feet grouped into one planner foot (a trot's diagonal pair): the left foot's
    # feet as [x, y] offsets from its centre in its frame, the right's mirrored; each bears
    # a foot_length_m x foot_width_m CoP patch. [] : one sole. [m]
    contact_points_m: list[list[float]] = field(default_factory=list)
    min_swing_s: float = 0.25  # quickest executable swing [s]
    max_swing_s: float = 0.8  # longest swing before the foot must come down [s]
    touchdown_latency_s: float = 0.0  # from touchdown command to contact [s]
    # Horizontal acceleration the swing foot may be asked for: bounds where it can still
    # land in the time left, on a simulator that measures the swing foot (MuJoCo). [m/s^2]
    swing_max_accel_mps2: float = DEFAULT_SWING_MAX_ACCEL_MPS2

    def validate(self) -> None:
        for name in ("mass_kg", "com_height_m", "leg_length_m", "foot_length_m", "foot_width_m"):
            _positive(getattr(self, name), name)
        _require(
            self.leg_length_m > self.com_height_m,
            "leg_length_m",
            f"must exceed com_height_m ({self.com_height_m}), got {self.leg_length_m}",
        )
        _positive(self.min_swing_s, "min_swing_s")
        _require(
            self.max_swing_s > self.min_swing_s,
            "max_swing_s",
            f"must be > min_swing_s ({self.min_swing_s}), got {self.max_swing_s}",
        )
        _non_negative(self.touchdown_latency_s, "touchdown_latency_s")
        _positive(self.swing_max_accel_mps2, "swing_max_accel_mps2")
        _require(
            self.touchdown_latency_s < self.min_swing_s,
            "touchdown_latency_s",
            f"must be < min_swing_s ({self.min_swing_s}), got {self.touchdown_latency_s}",
        )
        _require(
            all(len(p) == 2 and all(math.isfinite(c) for c in p) for p in self.contact_points_m),
            "contact_points_m",
            f"must be a list of [x, y] offsets in metres, got {self.contact_points_m}",
        )
        _wrap(self.reach.validate, "reach")


@dataclass
class CommandChange:
    """A change of the velocity command at time ``t_s``; unset fields keep their value."""

    t_s: float  # when the change takes effect [s]
    speed_mps: float | None = None  # forward speed [m/s]
    lateral_speed_mps: float | None = None  # leftward speed [m/s]
    yaw_rate_radps: float | None = None  # turning rate, + left [rad/s]
    swing_period_s: float | None = None  # nominal swing period (stride = speed * period) [s]

    def validate(self) -> None:
        _non_negative(self.t_s, "t_s")
        for name in ("speed_mps", "lateral_speed_mps", "yaw_rate_radps"):
            v = getattr(self, name)
            if v is not None:
                _finite(v, name)
        if self.swing_period_s is not None:
            _positive(self.swing_period_s, "swing_period_s")


@dataclass
class GaitConfig:
    """The footstep pattern: a velocity command (with changes) or a path of waypoints."""

    speed_mps: float = 0.5  # forward speed; stride = speed * swing period (claim 12) [m/s]
    lateral_speed_mps: float = 0.0  # leftward speed [m/s]
    yaw_rate_radps: float = 0.0  # turning rate, + left [rad/s]
    step_width_m: float = 0.20  # lateral distance between consecutive footsteps (0: a trot) [m]
    swing_period_s: float = 0.5  # nominal swing period T [s]
    start_s: float = 0.3  # standing still before the weight shift begins [s]
    initiation_s: float = 0.4  # weight shift onto the first stance foot [s]
    first_swing: FootSide = "left"  # foot that takes the first step
    stop_s: float | None = None  # from this time the command is zero: the robot stops [s]
    commands: list[CommandChange] = field(default_factory=list)
    waypoints: list[list[float]] = field(default_factory=list)  # path [[x, y], ...] world [m]
    waypoint_tolerance_m: float = 0.15  # a waypoint counts as reached this close [m]
    max_yaw_rate_radps: float = 0.8  # turning-rate limit when following waypoints [rad/s]
    cop_offset_forward_m: float = 0.0  # target CoP ahead of the foot centre [m]
    cop_offset_inward_m: float = 0.0  # target CoP toward the other foot [m]

    def validate(self) -> None:
        for name in ("speed_mps", "lateral_speed_mps", "yaw_rate_radps"):
            _finite(getattr(self, name), name)
        _non_negative(self.step_width_m, "step_width_m")
        _positive(self.swing_period_s, "swing_period_s")
        _non_negative(self.start_s, "start_s")
        _positive(self.initiation_s, "initiation_s")
        if self.stop_s is not None:
            _non_negative(self.stop_s, "stop_s")
        last_t = -math.inf
        for i, change in enumerate(self.commands):
            _wrap(change.validate, f"commands[{i}]")
            _require(
                change.t_s >= last_t,
                f"commands[{i}].t_s",
                f"command changes must be in time order, got {change.t_s} after {last_t}",
            )
            last_t = change.t_s
        for i, wp in enumerate(self.waypoints):
            _require(
                len(wp) == 2 and all(math.isfinite(v) for v in wp),
                f"waypoints[{i}]",
                f"must be [x, y] in metres, got {wp}",
            )
        _positive(self.waypoint_tolerance_m, "waypoint_tolerance_m")
        _positive(self.max_yaw_rate_radps, "max_yaw_rate_radps")
        _finite(self.cop_offset_forward_m, "cop_offset_forward_m")
        _finite(self.cop_offset_inward_m, "cop_offset_inward_m")


@dataclass
class PushConfig:
    """A horizontal force on the CoM held for ``duration_s``.

    When: ``t_s``, or ``step`` (index of the step being swung, from 0) and ``phase``
    (fraction of its nominal swing period). What: ``force_n`` in the world frame, or a
    magnitude with ``direction`` (in the walking frame at push time: ``inward`` toward the
    swing foot's side, ``outward`` toward the stance foot's) or ``direction_deg``
    (0 forward, 90 left).
    """

    t_s: float | None = None  # push start [s]
    step: int | None = None  # step index the push lands in
    phase: float | None = None  # fraction of the nominal swing period, [0, 1]
    force_n: list[float] | None = None  # [fx, fy] world frame [N]
    direction: PushDirection | None = None
    direction_deg: float | None = None  # walking-frame angle, 0 forward, 90 left [deg]
    magnitude_n: float | None = None  # force magnitude with a direction [N]
    duration_s: float = 0.1  # how long the force is held [s]

    def validate(self) -> None:
        by_time = self.t_s is not None
        by_step = self.step is not None or self.phase is not None
        _require(
            by_time != by_step,
            "t_s",
            "give either t_s, or step and phase (not both, not neither)",
        )
        if by_time:
            _non_negative(self.t_s, "t_s")  # type: ignore[arg-type]
        else:
            _require(
                self.step is not None and self.step >= 0, "step", f"must be >= 0, got {self.step}"
            )
            _require(
                self.phase is not None and 0.0 <= self.phase <= 1.0,
                "phase",
                f"must be in [0, 1], got {self.phase}",
            )
        by_vector = self.force_n is not None
        by_dir = self.direction is not None or self.direction_deg is not None
        _require(
            by_vector != by_dir,
            "force_n",
            "give either force_n [fx, fy], or magnitude_n with direction or direction_deg",
        )
        if by_vector:
            _require(
                len(self.force_n) == 2 and all(math.isfinite(v) for v in self.force_n),  # type: ignore[arg-type]
                "force_n",
                f"must be [fx, fy] in newtons, got {self.force_n}",
            )
        else:
            _require(
                (self.direction is None) != (self.direction_deg is None),
                "direction",
                "give direction or direction_deg, not both",
            )
            _require(self.magnitude_n is not None, "magnitude_n", "needed with a direction")
            _non_negative(self.magnitude_n, "magnitude_n")  # type: ignore[arg-type]
        _positive(self.duration_s, "duration_s")


@dataclass
class MpcConfig:
    """The footstep MPC: horizon, QP solver and cost weights."""

    horizon_steps: int = 3  # footsteps optimised each tick
    solver: QpSolverName = "osqp"
    track_weight: float = 0.1  # pattern footstep tracking [1/m^2]
    cp_weight: float = 100.0  # CP on its target trajectory at each touchdown [1/m^2]
    cop_weight: float = 10.0  # CoP near its target in the foot [1/m^2]
    smooth_weight: float = 0.1  # footstep change from the previous tick [1/m^2]
    slack_weight: float = 1000.0  # violation of the terminal capturability box [1/m^2]
    # Touchdown times the MPC tries on a disturbed tick (the cheapest solve is kept);
    # 1: take the analytic chooser's time.
    time_candidates: int = 9
    timing_weight: float = 1e-3  # preference for the nominal touchdown time [1/s^2]

    def validate(self) -> None:
        _require(
            self.horizon_steps >= 1, "horizon_steps", f"must be >= 1, got {self.horizon_steps}"
        )
        _require(
            self.solver in QP_SOLVERS,
            "solver",
            f"must be one of {', '.join(QP_SOLVERS)}, got {self.solver!r}",
        )
        for name in ("track_weight", "cp_weight", "smooth_weight", "slack_weight"):
            _positive(getattr(self, name), name)
        _positive(self.cop_weight, "cop_weight")
        _require(
            self.time_candidates >= 1,
            "time_candidates",
            f"must be >= 1, got {self.time_candidates}",
        )
        _require(
            self.timing_weight >= 0.0, "timing_weight", f"must be >= 0, got {self.timing_weight}"
        )


@dataclass
class ObstacleConfig:
    """A keep-out patch on the ground: no part of a foot may touch it."""

    vertices: list[list[float]]  # convex polygon [[x, y], ...] world [m]
    name: str = ""

    def validate(self) -> None:
        _require(
            len(self.vertices) >= 3
            and all(len(v) == 2 and all(math.isfinite(c) for c in v) for v in self.vertices),
            "vertices",
            f"must be at least 3 points [x, y] in metres, got {self.vertices}",
        )
        from mpc.geometry.polygon import convex_hull

        hull = convex_hull((v[0], v[1]) for v in self.vertices)
        _require(
            len(hull) == len(self.vertices),
            "vertices",
            "must be the corners of a convex polygon with area (no repeated, collinear or "
            "inner points); split a concave patch into convex ones",
        )


@dataclass
class ControllerConfig:
    """Capture-point controller: timing rule, rates and gains."""

    timing: TimingMode = "mechanical"  # touchdown rule: CP threshold, or the clock ([0021])
    lead_s: float = 0.0  # contact this long before the CP reaches the threshold [s]
    rate_hz: float = 333.0  # control rate (patent: 100-1000 Hz, 333 Hz) [Hz]
    horizon_steps: int = 6  # footsteps planned ahead for the threshold recursion
    cp_window_samples: int = 4  # effective window of the CP trajectory estimator
    crossing_tolerance_m: float = (
        0.03  # [0096]: keep the footstep if the crossing is this close [m]
    )
    cop_gain_1ps: float = 4.0  # decay rate of the CP's sideways error by CoP shift [1/s]
    standing_gain_1ps: float = 3.0  # decay rate of the CP error while standing [1/s]
    adjust_candidates: int = 31  # candidate touchdown times tried by the step adjuster
    disturbance_gain: float = 0.3  # push observer gain in [0, 1]; 0 turns it off
    disturbance_threshold_mps2: float = 5.0  # push acceleration (F / m) that counts [m/s^2]
    push_lookahead_s: float = 0.05  # a detected push is assumed to go on this long [s]
    step_chooser: StepChooserName = "mpc"  # footstep MPC, or the analytic chooser alone
    mpc: MpcConfig = field(default_factory=MpcConfig)

    def validate(self) -> None:
        _require(
            self.timing in TIMING_MODES,
            "timing",
            f"must be one of {', '.join(TIMING_MODES)}, got {self.timing!r}",
        )
        _require(
            0.0 <= self.lead_s <= MAX_LEAD_S,
            "lead_s",
            f"must be in [0, {MAX_LEAD_S}] s, got {self.lead_s}",
        )
        _require(
            MIN_CONTROL_RATE_HZ <= self.rate_hz <= MAX_CONTROL_RATE_HZ,
            "rate_hz",
            f"must be in [{MIN_CONTROL_RATE_HZ:g}, {MAX_CONTROL_RATE_HZ:g}] Hz, got {self.rate_hz}",
        )
        _require(
            self.horizon_steps >= 1, "horizon_steps", f"must be >= 1, got {self.horizon_steps}"
        )
        _require(
            self.cp_window_samples >= 1,
            "cp_window_samples",
            f"must be >= 1, got {self.cp_window_samples}",
        )
        _non_negative(self.crossing_tolerance_m, "crossing_tolerance_m")
        _non_negative(self.cop_gain_1ps, "cop_gain_1ps")
        _positive(self.standing_gain_1ps, "standing_gain_1ps")
        _require(
            self.adjust_candidates >= 2,
            "adjust_candidates",
            f"must be >= 2, got {self.adjust_candidates}",
        )
        _require(
            0.0 <= self.disturbance_gain <= 1.0,
            "disturbance_gain",
            f"must be in [0, 1], got {self.disturbance_gain}",
        )
        _non_negative(self.disturbance_threshold_mps2, "disturbance_threshold_mps2")
        _non_negative(self.push_lookahead_s, "push_lookahead_s")
        _require(
            self.step_chooser in STEP_CHOOSERS,
            "step_chooser",
            f"must be one of {', '.join(STEP_CHOOSERS)}, got {self.step_chooser!r}",
        )
        _wrap(self.mpc.validate, "mpc")
        _require(
            self.mpc.horizon_steps <= self.horizon_steps,
            "mpc.horizon_steps",
            f"must be <= controller.horizon_steps ({self.horizon_steps}), "
            f"got {self.mpc.horizon_steps}",
        )


@dataclass
class SimulatorConfig:
    """Which simulator closes the loop, and its settings."""

    backend: SimBackendName = "lipm"
    model: str = "biped"  # robot model in models/ (MuJoCo backend)
    physics_rate_hz: float = (
        1000.0  # least physics rate; rounded up to a multiple of the control rate [Hz]
    )
    cp_noise_std_m: float = 0.0  # std of Gaussian noise on each measured CP coordinate [m]

    def validate(self) -> None:
        _require(
            self.backend in SIM_BACKENDS,
            "backend",
            f"must be one of {', '.join(SIM_BACKENDS)}, got {self.backend!r}",
        )
        _require(
            self.model in ROBOT_MODELS,
            "model",
            f"must be one of {', '.join(ROBOT_MODELS)}, got {self.model!r}",
        )
        _require(
            self.physics_rate_hz >= MIN_PHYSICS_RATE_HZ,
            "physics_rate_hz",
            f"must be >= {MIN_PHYSICS_RATE_HZ:g} Hz, got {self.physics_rate_hz}",
        )
        _non_negative(self.cp_noise_std_m, "cp_noise_std_m")


@dataclass
class Scenario:
    """A complete run: robot, footstep pattern, disturbances, controller, simulator."""

    name: str = "unnamed"
    description: str = ""
    duration_s: float = 20.0  # simulated time [s]
    seed: int = 0  # seeds the measurement noise
    robot: RobotConfig = field(default_factory=RobotConfig)
    gait: GaitConfig = field(default_factory=GaitConfig)
    pushes: list[PushConfig] = field(default_factory=list)
    obstacles: list[ObstacleConfig] = field(default_factory=list)
    controller: ControllerConfig = field(default_factory=ControllerConfig)
    simulator: SimulatorConfig = field(default_factory=SimulatorConfig)

    def validate(self) -> None:
        _positive(self.duration_s, "duration_s")
        _wrap(self.robot.validate, "robot")
        _wrap(self.gait.validate, "gait")
        for i, push in enumerate(self.pushes):
            _wrap(push.validate, f"pushes[{i}]")
        for i, obstacle in enumerate(self.obstacles):
            _wrap(obstacle.validate, f"obstacles[{i}]")
        _wrap(self.controller.validate, "controller")
        _wrap(self.simulator.validate, "simulator")
        self._validate_pattern_fits_robot()

    def _validate_pattern_fits_robot(self) -> None:
        """Every commanded nominal step must lie inside the reach region and swing limits."""
        robot, gait = self.robot, self.gait
        reach = robot.reach
        speeds = [(gait.speed_mps, gait.lateral_speed_mps, gait.swing_period_s, "gait")]
        cur = speeds[0]
        for i, c in enumerate(gait.commands):
            cur = (
                cur[0] if c.speed_mps is None else c.speed_mps,
                cur[1] if c.lateral_speed_mps is None else c.lateral_speed_mps,
                cur[2] if c.swing_period_s is None else c.swing_period_s,
                f"gait.commands[{i}]",
            )
            speeds.append(cur)
        for speed, lateral, period, where in speeds:
            _require(
                robot.min_swing_s <= period <= robot.max_swing_s,
                f"{where}.swing_period_s" if where != "gait" else "gait.swing_period_s",
                f"must be within the robot's swing limits [{robot.min_swing_s}, "
                f"{robot.max_swing_s}] s, got {period}",
            )
            stride = speed * period
            _require(
                -reach.backward_m <= stride <= reach.forward_m,
                f"{where}.speed_mps" if where != "gait" else "gait.speed_mps",
                f"nominal stride {stride:.3f} m (speed x swing period) is outside the reach "
                f"region [-{reach.backward_m}, {reach.forward_m}] m (robot.reach)",
            )
            side = abs(lateral) * period
            lo, hi = gait.step_width_m - side, gait.step_width_m + side
            _require(
                reach.lateral_min_m <= lo and hi <= reach.lateral_max_m,
                "gait.step_width_m",
                f"nominal step width {lo:.3f}..{hi:.3f} m is outside the reach region's lateral "
                f"range [{reach.lateral_min_m}, {reach.lateral_max_m}] m (robot.reach)",
            )


def _wrap(validate, prefix: str) -> None:
    """Run a nested ``validate`` and prefix the field path of its error."""
    try:
        validate()
    except ConfigError as err:
        raise err.with_context(field_prefix=prefix) from None
