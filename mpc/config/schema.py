"""Typed scenario configuration. Units are in the field names and comments.

Each dataclass has ``validate()``, which raises :class:`~mpc.errors.ConfigError` naming the
field and what is allowed. Every numeric field has a plausible range (``bounded``, see
:mod:`mpc.config.ranges`; listed in docs/scenarios.md), checked first; then the checks
that involve several fields. Frames: "world" is the ground frame (x forward at start, y
left, z up; the robot starts standing at the origin facing +x); "stance frame" is the
stance foot's frame (x along its heading, y to its left).
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass, field
from typing import Literal, get_args

from mpc.config.ranges import REQUIRED, bounded, bounded_items, check_ranges
from mpc.config.terrain import TerrainConfig, check_convex_vertices, validate_terrain_fits
from mpc.errors import ConfigError
from mpc.geometry.swing_reach import DEFAULT_SWING_MAX_ACCEL_MPS2
from mpc.robots.registry import description_path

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
# Where the MuJoCo robot's controller gets the floating base's state: its estimator, from
# the robot's sensors, or the simulator's true state (for comparison).
StateSource = Literal["estimated", "oracle"]
STATE_SOURCES: tuple[str, ...] = get_args(StateSource)

# Control rates the patent allows: each tick the CP is measured (patent [0070]). [Hz]
MIN_CONTROL_RATE_HZ = 100.0
MAX_CONTROL_RATE_HZ = 1000.0
# The physics must run at least this fast (the requirement), and at most this
# fast (beyond it a run only gets slower). [Hz]
MIN_PHYSICS_RATE_HZ = 1000.0
MAX_PHYSICS_RATE_HZ = 20000.0
# Largest lead time the patent describes ([0092]). [s]
MAX_LEAD_S = 0.1
# Longest run: an hour of simulated time (1.2 M log rows at 333 Hz). [s]
MAX_DURATION_S = 3600.0
# The robot starts standing here, facing +x. [m], [rad]
START_POS_WORLD_M = (0.0, 0.0)
START_HEADING_RAD = 0.0
# Largest heading change a step may make (beyond it the feet cross or collide). [rad]
MAX_TURN_PER_STEP_RAD = math.pi / 4.0
# A scenario name becomes a folder name: letters, digits, '_', '-', '.', not leading '.'.
NAME_PATTERN = re.compile(r"[A-Za-z0-9_][A-Za-z0-9_.+-]{0,99}")
MAX_SEED = 2**32 - 1
# Most corners of a keep-out patch.
MAX_KEEPOUT_VERTICES = 64


def _require(cond: bool, field_name: str, reason: str, also: tuple[str, ...] = ()) -> None:
    if not cond:
        raise ConfigError(reason, field=field_name, also=also)


@dataclass
class ReachConfig:
    """Where the swing foot can land, in the stance foot's frame (patent [0109], 810)."""

    forward_m: float = bounded(0.45, 0.0, 3.0, lo_open=True)  # furthest step ahead [m]
    backward_m: float = bounded(0.30, 0.0, 3.0)  # furthest step behind (a distance) [m]
    # Least sideways distance toward the swing side; negative lets the feet cross (the
    # virtual feet of a trot, both under the body). [m]
    lateral_min_m: float = bounded(0.10, -3.0, 3.0)
    lateral_max_m: float = bounded(0.45, -3.0, 3.0)  # largest sideways distance [m]

    def validate(self) -> None:
        check_ranges(self)
        _require(
            self.lateral_max_m > self.lateral_min_m,
            "lateral_max_m",
            f"lateral_max_m ({self.lateral_max_m}) must be > lateral_min_m ({self.lateral_min_m})",
            also=("lateral_min_m",),
        )

    def farthest_m(self) -> float:
        """Distance of the box's farthest corner from the stance foot [m]."""
        ahead = max(self.forward_m, self.backward_m)
        side = max(abs(self.lateral_min_m), abs(self.lateral_max_m))
        return math.hypot(ahead, side)


@dataclass
class RobotConfig:
    """Point-mass robot with rectangular feet and reach limits."""

    mass_kg: float = bounded(60.0, 0.5, 1000.0)  # total mass [kg]
    com_height_m: float = bounded(0.85, 0.05, 5.0)  # constant CoM height z0 [m]
    leg_length_m: float = bounded(1.0, 0.05, 6.0)  # ankle-to-hip at full extension [m]
    foot_length_m: float = bounded(0.22, 0.0, 1.0)  # sole length (0: point feet) [m]
    foot_width_m: float = bounded(0.10, 0.0, 0.5)  # sole width (0: point feet) [m]
    reach: ReachConfig = field(default_factory=ReachConfig)
    # Point feet grouped into one planner foot (a trot's diagonal pair): the left foot's
    # feet as [x, y] offsets from its centre in its frame, the right's mirrored; each bears
    # a foot_length_m x foot_width_m CoP patch. [] : one sole. [m]
    contact_points_m: list[list[float]] = bounded_items(-2.0, 2.0, default=list)
    min_swing_s: float = bounded(0.25, 0.05, 2.0)  # quickest executable swing [s]
    max_swing_s: float = bounded(0.8, 0.05, 5.0)  # longest swing before it must land [s]
    touchdown_latency_s: float = bounded(0.0, 0.0, 0.5)  # touchdown command to contact [s]
    # Horizontal acceleration the swing foot may be asked for: bounds where it can still
    # land in the time left, on a simulator that measures the swing foot (MuJoCo). [m/s^2]
    swing_max_accel_mps2: float = bounded(DEFAULT_SWING_MAX_ACCEL_MPS2, 1.0, 1000.0)

    def validate(self) -> None:
        check_ranges(self)
        _require(
            self.leg_length_m > self.com_height_m,
            "leg_length_m",
            f"leg_length_m ({self.leg_length_m}) must exceed com_height_m ({self.com_height_m})",
            also=("com_height_m",),
        )
        _require(
            (self.foot_length_m == 0.0) == (self.foot_width_m == 0.0),
            "foot_width_m",
            f"a sole has a length and a width, point feet neither: got foot_length_m "
            f"{self.foot_length_m} and foot_width_m {self.foot_width_m} (both 0: point feet)",
            also=("foot_length_m",),
        )
        for name in ("foot_length_m", "foot_width_m"):
            _require(
                getattr(self, name) < self.leg_length_m,
                name,
                f"{name} ({getattr(self, name)}) must be shorter than the leg (leg_length_m "
                f"{self.leg_length_m})",
                also=("leg_length_m",),
            )
        _require(
            self.max_swing_s > self.min_swing_s,
            "max_swing_s",
            f"max_swing_s ({self.max_swing_s}) must be > min_swing_s ({self.min_swing_s})",
            also=("min_swing_s",),
        )
        _require(
            self.touchdown_latency_s < self.min_swing_s,
            "touchdown_latency_s",
            f"touchdown_latency_s ({self.touchdown_latency_s}) must be < min_swing_s "
            f"({self.min_swing_s})",
            also=("min_swing_s",),
        )
        _require(
            len(self.contact_points_m) <= 8 and all(len(p) == 2 for p in self.contact_points_m),
            "contact_points_m",
            f"must be a list of up to 8 [x, y] offsets in metres, got {self.contact_points_m}",
        )
        _wrap(self.reach.validate, "reach")
        # The leg holds the CoM within sqrt(l^2 - z0^2) of its foot; a step's far end may
        # lie twice that from the stance foot (the CoM midway at contact), no farther.
        support_m = self.max_lean_m()
        _require(
            self.reach.farthest_m() <= 2.0 * support_m,
            "reach",
            f"the reach box's farthest corner is {self.reach.farthest_m():.3f} m from the stance "
            f"foot, beyond the {2.0 * support_m:.3f} m a leg of {self.leg_length_m} m at a CoM "
            f"height of {self.com_height_m} m can step (twice sqrt(l^2 - z0^2)); shrink "
            "forward_m/backward_m/lateral_*_m",
            also=("leg_length_m", "com_height_m"),
        )

    def max_lean_m(self) -> float:
        """How far the CoM may be from a stance foot the leg still holds: sqrt(l^2 - z0^2) [m]."""
        return math.sqrt(max(self.leg_length_m**2 - self.com_height_m**2, 0.0))


@dataclass
class CommandChange:
    """A change of the velocity command at time ``t_s``; unset fields keep their value."""

    t_s: float = bounded(REQUIRED, 0.0, MAX_DURATION_S)  # when the change takes effect [s]
    speed_mps: float | None = bounded(None, -5.0, 5.0)  # forward speed [m/s]
    lateral_speed_mps: float | None = bounded(None, -5.0, 5.0)  # leftward speed [m/s]
    yaw_rate_radps: float | None = bounded(None, -2 * math.pi, 2 * math.pi)  # + left [rad/s]
    # nominal swing period (stride = speed * period) [s]
    swing_period_s: float | None = bounded(None, 0.05, 5.0)
    # true: come to rest at the next footstep; false: walk (or step in place) again
    stop: bool | None = None

    def validate(self) -> None:
        check_ranges(self)
        _require(
            self.stop is None or isinstance(self.stop, bool),
            "stop",
            f"must be true or false, got {self.stop!r}",
        )


@dataclass(frozen=True)
class CommandPoint:
    """The velocity command in force from ``t_s`` on: the base command or a change
    folded over it (unset fields keep their value); ``where`` names its fields."""

    t_s: float  # [s]
    speed_mps: float  # [m/s]
    lateral_speed_mps: float  # [m/s]
    yaw_rate_radps: float  # [rad/s]
    swing_period_s: float  # [s]
    where: str  # "gait" or "gait.commands[i]"
    stop: bool = False  # the robot comes to rest (a stop command in force)


@dataclass
class GaitConfig:
    """The footstep pattern: a velocity command (with changes) or a path of waypoints."""

    speed_mps: float = bounded(0.5, -5.0, 5.0)  # forward; stride = speed * period (claim 12) [m/s]
    lateral_speed_mps: float = bounded(0.0, -5.0, 5.0)  # leftward speed [m/s]
    yaw_rate_radps: float = bounded(0.0, -2 * math.pi, 2 * math.pi)  # turning rate, + left [rad/s]
    # lateral distance between consecutive footsteps (0: a trot) [m]
    step_width_m: float = bounded(0.20, 0.0, 2.0)
    swing_period_s: float = bounded(0.5, 0.05, 5.0)  # nominal swing period T [s]
    start_s: float = bounded(0.3, 0.0, MAX_DURATION_S)  # standing before the weight shift [s]
    initiation_s: float = bounded(0.4, 0.0, 10.0, lo_open=True)  # weight shift [s]
    first_swing: FootSide = "left"  # foot that takes the first step
    # from this time the robot comes to rest (a zero speed steps in place) [s]
    stop_s: float | None = bounded(None, 0.0, MAX_DURATION_S)
    commands: list[CommandChange] = field(default_factory=list)
    # path [[x, y], ...] world [m]
    waypoints: list[list[float]] = bounded_items(-1e4, 1e4, default=list)
    # a waypoint counts as reached this close [m]
    waypoint_tolerance_m: float = bounded(0.15, 0.0, 10.0, lo_open=True)
    # turning-rate limit when following waypoints [rad/s]
    max_yaw_rate_radps: float = bounded(0.8, 0.0, 2 * math.pi, lo_open=True)
    cop_offset_forward_m: float = bounded(0.0, -0.5, 0.5)  # target CoP ahead of the foot centre [m]
    cop_offset_inward_m: float = bounded(0.0, -0.25, 0.25)  # target CoP toward the other foot [m]
    # running (> 0): a flight of this long between stances, each stance swing_period_s;
    # the LIPM simulator only, at speed_mps with no command changes [s]
    flight_s: float = bounded(0.0, 0.0, 1.0)

    def validate(self) -> None:
        check_ranges(self)
        _require(
            self.first_swing in ("left", "right"),
            "first_swing",
            f"must be 'left' or 'right', got {self.first_swing!r}",
        )
        last_t = -math.inf
        for i, change in enumerate(self.commands):
            _wrap(change.validate, f"commands[{i}]")
            _require(
                change.t_s >= last_t,
                f"commands[{i}].t_s",
                f"command changes must be in time order, got {change.t_s} after {last_t}",
            )
            last_t = change.t_s
        _require(
            len(self.waypoints) <= 1000 and all(len(wp) == 2 for wp in self.waypoints),
            "waypoints",
            f"must be up to 1000 points [x, y] in metres, got {self.waypoints}",
        )

    def command_timeline(self) -> list[CommandPoint]:
        """The base command and each change folded over the one before, in time order."""
        cur = CommandPoint(
            0.0,
            self.speed_mps,
            self.lateral_speed_mps,
            self.yaw_rate_radps,
            self.swing_period_s,
            "gait",
        )
        out = [cur]
        for i, c in enumerate(self.commands):
            cur = CommandPoint(
                c.t_s,
                cur.speed_mps if c.speed_mps is None else c.speed_mps,
                cur.lateral_speed_mps if c.lateral_speed_mps is None else c.lateral_speed_mps,
                cur.yaw_rate_radps if c.yaw_rate_radps is None else c.yaw_rate_radps,
                cur.swing_period_s if c.swing_period_s is None else c.swing_period_s,
                f"gait.commands[{i}]",
                cur.stop if c.stop is None else c.stop,
            )
            out.append(cur)
        return out


@dataclass
class PushConfig:
    """A horizontal force on the CoM held for ``duration_s``, or an impulse.

    When: ``t_s``, or ``step`` (index of the step being swung, from 0) and ``phase``
    (fraction of its nominal swing period). What: ``force_n`` in the world frame, or a
    magnitude with ``direction`` (in the walking frame at push time: ``inward`` toward the
    swing foot's side, ``outward`` toward the stance foot's) or ``direction_deg``
    (0 forward, 90 left): ``magnitude_n``, a force held for ``duration_s``, or
    ``impulse_mps``, an instantaneous change of the CoM velocity (``duration_s`` unused).
    """

    t_s: float | None = bounded(None, 0.0, MAX_DURATION_S)  # push start [s]
    step: int | None = bounded(None, 0, 100000)  # step index the push lands in
    phase: float | None = bounded(None, 0.0, 1.0)  # fraction of the nominal swing period
    force_n: list[float] | None = bounded_items(-1e5, 1e5)  # [fx, fy] world frame [N]
    direction: PushDirection | None = None
    direction_deg: float | None = bounded(None, -360.0, 360.0)  # walking frame, 0 forward [deg]
    magnitude_n: float | None = bounded(None, 0.0, 1e5)  # force magnitude with a direction [N]
    # instead of a force: an instantaneous CoM velocity change with a direction [m/s]
    impulse_mps: float | None = bounded(None, 0.0, 100.0)
    duration_s: float = bounded(0.1, 0.0, 10.0, lo_open=True)  # how long it is held [s]

    def validate(self) -> None:
        check_ranges(self)
        by_time = self.t_s is not None
        by_step = self.step is not None or self.phase is not None
        _require(
            by_time != by_step,
            "t_s",
            "give either t_s, or step and phase (not both, not neither)",
            also=("step", "phase"),
        )
        if by_step:
            _require(self.step is not None, "step", "needed with phase")
            _require(self.phase is not None, "phase", "needed with step")
        by_vector = self.force_n is not None
        by_dir = self.direction is not None or self.direction_deg is not None
        _require(
            by_vector != by_dir,
            "force_n",
            "give either force_n [fx, fy], or magnitude_n or impulse_mps with direction or "
            "direction_deg",
            also=("direction", "direction_deg", "magnitude_n", "impulse_mps"),
        )
        _require(
            not (by_vector and self.impulse_mps is not None),
            "impulse_mps",
            "an impulse takes direction or direction_deg, not force_n",
            also=("force_n",),
        )
        if by_vector:
            _require(
                len(self.force_n) == 2,  # type: ignore[arg-type]
                "force_n",
                f"must be [fx, fy] in newtons, got {self.force_n}",
            )
        else:
            _require(
                (self.direction is None) != (self.direction_deg is None),
                "direction",
                "give direction or direction_deg, not both",
                also=("direction_deg",),
            )
            _require(
                (self.magnitude_n is None) != (self.impulse_mps is None),
                "magnitude_n",
                "give magnitude_n (a held force) or impulse_mps (a velocity change) with a "
                "direction, one of them",
                also=("impulse_mps",),
            )

    @property
    def is_impulse(self) -> bool:
        """An instantaneous velocity change, not a held force."""
        return self.impulse_mps is not None

    def nominal_time_s(self, gait: GaitConfig) -> float | None:
        """When the push should start on the nominal gait [s]; None if it never does (the
        robot has stopped, or never walks, by that step)."""
        if self.t_s is not None:
            return self.t_s
        lift = nominal_liftoffs_s(gait, (self.step or 0) + 1)
        if len(lift) <= (self.step or 0):
            return None
        t, period = lift[self.step or 0]
        return t + (self.phase or 0.0) * period


def nominal_liftoffs_s(gait: GaitConfig, count: int) -> list[tuple[float, float]]:
    """Lift-off time and swing period of the first ``count`` steps of the nominal gait
    (``[(t, T), ...]``), fewer if the command stops the robot for good (a waypoint path:
    as if it were never reached)."""
    changes = gait.command_timeline()

    def command(t: float) -> tuple[bool, float]:
        cur = [c for c in changes if c.t_s <= t][-1]
        moving = not cur.stop and (gait.stop_s is None or t < gait.stop_s)
        return moving, cur.swing_period_s

    def next_change(t: float) -> float | None:
        later = [c.t_s for c in changes if c.t_s > t]
        return later[0] if later else None

    out: list[tuple[float, float]] = []
    t = gait.start_s
    standing = True
    while len(out) < count:
        moving, period = command(t)
        if not moving:
            if not standing:  # the stop step: the feet come alongside
                out.append((t, period))
                t, standing = t + period, True
                continue
            nxt = next_change(t)
            if nxt is None:
                return out
            t = nxt
            continue
        if standing:
            t += gait.initiation_s
            standing = False
        out.append((t, period))
        t += period
    return out


@dataclass
class MpcConfig:
    """The footstep MPC: horizon, QP solver and cost weights."""

    horizon_steps: int = bounded(3, 1, 10)  # footsteps optimised each tick
    # DAQP (exact, dense active-set, warm-started from the last working set): OSQP reached
    # its iteration limit on 2% of the solves near touchdown (2 ms each) before DAQP
    # solved them as its backup; DAQP alone keeps every tick short (benchmarks/tick_times.py)
    solver: QpSolverName = "daqp"
    track_weight: float = bounded(0.1, 0.0, 1e6, lo_open=True)  # pattern tracking [1/m^2]
    cp_weight: float = bounded(100.0, 0.0, 1e6, lo_open=True)  # CP at each touchdown [1/m^2]
    cop_weight: float = bounded(10.0, 0.0, 1e6, lo_open=True)  # CoP near its target [1/m^2]
    smooth_weight: float = bounded(0.1, 0.0, 1e6, lo_open=True)  # change per tick [1/m^2]
    slack_weight: float = bounded(1000.0, 0.0, 1e9, lo_open=True)  # terminal box [1/m^2]
    # Touchdown times the MPC tries on a disturbed tick (the cheapest solve is kept);
    # 1: take the analytic chooser's time.
    time_candidates: int = bounded(9, 1, 50)
    timing_weight: float = bounded(1e-3, 0.0, 1e6)  # preference for the nominal time [1/s^2]
    # Deadline of the controller's tick: once a tick has used it up (less the last solve's
    # time) the MPC tries no more touchdown times or free regions and keeps its best answer
    # so far (``deadline_hits`` in summary.json). 0: none, so that a run repeats exactly
    # whatever the machine's load (the default until every tick fits: issue 13) [us]
    budget_us: float = bounded(0.0, 0.0, 1e6)

    def validate(self) -> None:
        check_ranges(self)
        _require(
            self.solver in QP_SOLVERS,
            "solver",
            f"must be one of {', '.join(QP_SOLVERS)}, got {self.solver!r}",
        )


@dataclass
class ObstacleConfig:
    """A keep-out patch on the ground: no part of a foot may touch it."""

    vertices: list[list[float]] = bounded_items(-1e4, 1e4, default=REQUIRED)  # convex, world [m]
    name: str = ""

    def validate(self) -> None:
        check_ranges(self)
        check_convex_vertices(self.vertices, MAX_KEEPOUT_VERTICES, "patch")


@dataclass
class ControllerConfig:
    """Capture-point controller: timing rule, rates and gains."""

    timing: TimingMode = "mechanical"  # touchdown rule: CP threshold, or the clock ([0021])
    lead_s: float = bounded(0.0, 0.0, MAX_LEAD_S)  # contact this long before the CP arrives [s]
    # control rate (patent: 100-1000 Hz, 333 Hz) [Hz]
    rate_hz: float = bounded(333.0, MIN_CONTROL_RATE_HZ, MAX_CONTROL_RATE_HZ)
    horizon_steps: int = bounded(6, 1, 20)  # footsteps planned for the threshold recursion
    cp_window_samples: int = bounded(4, 1, 100)  # effective window of the CP estimator
    # [0096]: keep the footstep if the crossing is this close [m]
    crossing_tolerance_m: float = bounded(0.03, 0.0, 1.0)
    cop_gain_1ps: float = bounded(4.0, 0.0, 100.0)  # sideways CP error decay by CoP [1/s]
    standing_gain_1ps: float = bounded(3.0, 0.0, 100.0, lo_open=True)  # standing [1/s]
    # standing: a capture step (the timing rule and the step chooser, to a stop footstep)
    # once the CP comes within standing_step_margin_m of the support polygon's edge
    standing_steps: bool = True
    standing_step_margin_m: float = bounded(0.01, 0.0, 0.5)  # [m]
    adjust_candidates: int = bounded(31, 2, 200)  # touchdown times tried by the adjuster
    disturbance_gain: float = bounded(0.3, 0.0, 1.0)  # push observer gain; 0 turns it off
    # push acceleration (F / m) that counts [m/s^2]
    disturbance_threshold_mps2: float = bounded(5.0, 0.0, 1000.0)
    push_lookahead_s: float = bounded(0.05, 0.0, 1.0)  # a push is assumed to go on this long [s]
    # while a push is on, plan with the force the newest CP sample implies (the filtered
    # estimate that detects it lags a held push by several samples); false: plan with the
    # filtered estimate
    push_from_latest_sample: bool = True
    # while walking, move the stance CoP (inside the sole) when the CoM would otherwise
    # leave the stance leg's reach before the swing foot lands (robot.leg_length_m)
    stance_lean_guard: bool = True
    # a CP jump larger than a push of this F / m could cause in one sample is an impulse:
    # the CP estimate jumps with it (0: every sample filtered) [m/s^2]
    impulse_accel_mps2: float = bounded(60.0, 0.0, 1e4)
    step_chooser: StepChooserName = "mpc"  # footstep MPC, or the analytic chooser alone
    mpc: MpcConfig = field(default_factory=MpcConfig)
    # Posture adjustment (patent [0098], claim 7): the upper body's CoM is asked to shift
    # this many metres per metre of sideways CP error, toward where the CP must return
    # (robots whose description maps the shift to arm and waist joints, e.g. g1); 0: off.
    posture_adjustment_gain: float = bounded(0.0, 0.0, 20.0)
    # The largest shift asked for [m]
    posture_adjustment_max_m: float = bounded(0.1, 0.0, 0.5)

    def validate(self) -> None:
        check_ranges(self)
        _require(
            self.timing in TIMING_MODES,
            "timing",
            f"must be one of {', '.join(TIMING_MODES)}, got {self.timing!r}",
        )
        _require(
            self.step_chooser in STEP_CHOOSERS,
            "step_chooser",
            f"must be one of {', '.join(STEP_CHOOSERS)}, got {self.step_chooser!r}",
        )
        _wrap(self.mpc.validate, "mpc")
        _require(
            self.mpc.horizon_steps <= self.horizon_steps,
            "mpc.horizon_steps",
            f"mpc.horizon_steps ({self.mpc.horizon_steps}) must be <= horizon_steps "
            f"({self.horizon_steps})",
            also=("horizon_steps",),
        )


@dataclass
class SimulatorConfig:
    """Which simulator closes the loop, and its settings."""

    backend: SimBackendName = "lipm"
    # MuJoCo backend: a registered robot (mpc/robots/NAME.yaml) or a robot description file
    model: str = "biped"
    # LIPM: least physics rate, rounded up to a multiple of the control rate; MuJoCo: the
    # physics rate, the control period a whole number of its steps [Hz]
    physics_rate_hz: float = bounded(1000.0, MIN_PHYSICS_RATE_HZ, MAX_PHYSICS_RATE_HZ)
    # std of Gaussian noise on each measured CP coordinate [m]
    cp_noise_std_m: float = bounded(0.0, 0.0, 0.1)
    # MuJoCo: the controller's state from the simulator's true state ("oracle"), or from
    # the IMU, encoders and feet through the state estimator ("estimated",
    # docs/estimation.md); the LIPM simulator has no such choice (its CP noise and bias
    # faults stand for sensing)
    state: StateSource = "oracle"

    def validate(self) -> None:
        check_ranges(self)
        _require(
            self.state in STATE_SOURCES,
            "state",
            f"must be one of {', '.join(STATE_SOURCES)}, got {self.state!r}",
        )
        _require(
            self.backend in SIM_BACKENDS,
            "backend",
            f"must be one of {', '.join(SIM_BACKENDS)}, got {self.backend!r}",
        )
        try:
            description_path(self.model)
        except ConfigError as err:
            raise ConfigError(err.reason, field="model") from None


FaultKind = Literal[
    "sensor_dropout",
    "cp_bias",
    "cp_noise",
    "actuation_latency",
    "plant_mismatch",
    "friction",
    "torque_derating",
    "imu_bias_drift",
    "stuck_encoder",
]
FAULT_KINDS: tuple[str, ...] = get_args(FaultKind)
DropoutMode = Literal["nan", "frozen"]
# The fields each fault kind takes (besides kind, t_s, duration_s), and which it needs.
FAULT_FIELDS: dict[str, tuple[str, ...]] = {
    "sensor_dropout": ("mode",),
    "cp_bias": ("bias_m",),
    "cp_noise": ("std_m",),
    "actuation_latency": ("latency_s",),
    "plant_mismatch": ("mass_scale", "com_offset_m"),
    "friction": ("friction",),
    "torque_derating": ("torque_scale",),
    "imu_bias_drift": ("gyro_drift_radps2",),
    "stuck_encoder": ("joint",),
}
# Faults that change the plant for the whole run (no t_s / duration_s).
WHOLE_RUN_FAULTS: tuple[str, ...] = ("actuation_latency", "plant_mismatch")
# Faults that only a multibody simulator can model.
MULTIBODY_FAULTS: tuple[str, ...] = ("torque_derating", "imu_bias_drift", "stuck_encoder")
# Faults of the robot's own sensors: only the state estimator reads them.
ESTIMATOR_FAULTS: tuple[str, ...] = ("imu_bias_drift", "stuck_encoder")


@dataclass
class FaultConfig:
    """A fault injected into the loop (docs/faults.md): ``kind`` names it, and each kind
    takes its own fields (``FAULT_FIELDS``). Timed faults act from ``t_s`` for
    ``duration_s`` (null: to the end)."""

    kind: FaultKind
    t_s: float = bounded(0.0, 0.0, MAX_DURATION_S)  # when it starts [s]
    duration_s: float | None = bounded(None, 0.0, MAX_DURATION_S, lo_open=True)  # [s]
    mode: DropoutMode | None = None  # sensor_dropout: the CoM state reads NaN, or freezes
    bias_m: list[float] | None = bounded_items(-1.0, 1.0)  # cp_bias: [x, y] world [m]
    std_m: float | None = bounded(None, 0.0, 0.5)  # cp_noise: std per coordinate [m]
    latency_s: float | None = bounded(None, 0.0, 0.2)  # actuation_latency [s]
    mass_scale: float | None = bounded(None, 0.5, 2.0)  # plant_mismatch: plant / model mass
    # plant_mismatch: plant CoM minus the model's, base frame [forward, left] [m]
    com_offset_m: list[float] | None = bounded_items(-0.2, 0.2)
    friction: float | None = bounded(None, 0.05, 2.0)  # friction: sliding coefficient [-]
    torque_scale: float | None = bounded(None, 0.05, 1.0)  # torque_derating: of each limit
    # imu_bias_drift: the gyro's bias grows this fast per axis (IMU frame) [rad/s^2]
    gyro_drift_radps2: list[float] | None = bounded_items(-0.1, 0.1)
    joint: str | None = None  # stuck_encoder: the joint whose encoder holds its reading

    def validate(self) -> None:
        _require(
            self.kind in FAULT_KINDS,
            "kind",
            f"must be one of {', '.join(FAULT_KINDS)}, got {self.kind!r}",
        )
        check_ranges(self)
        own = FAULT_FIELDS[self.kind]
        for name in {f for fs in FAULT_FIELDS.values() for f in fs} - set(own):
            _require(
                getattr(self, name) is None,
                name,
                f"is not a field of a {self.kind} fault (its fields: {', '.join(own)})",
            )
        given = [n for n in own if getattr(self, n) is not None]
        _require(
            bool(given),
            own[0],
            f"a {self.kind} fault needs {' or '.join(own)}",
        )
        for name in ("bias_m", "com_offset_m"):
            value = getattr(self, name)
            _require(value is None or len(value) == 2, name, f"must be [x, y], got {value}")
        drift = self.gyro_drift_radps2
        _require(
            drift is None or len(drift) == 3,
            "gyro_drift_radps2",
            f"must be [x, y, z], got {drift}",
        )
        if self.kind in WHOLE_RUN_FAULTS:
            _require(
                self.t_s == 0.0 and self.duration_s is None,
                "t_s",
                f"a {self.kind} fault lasts the whole run: drop t_s and duration_s",
                also=("duration_s",),
            )

    def active(self, t_s: float) -> bool:
        """Whether a timed fault acts at ``t_s``."""
        end = math.inf if self.duration_s is None else self.t_s + self.duration_s
        return self.t_s <= t_s < end


@dataclass
class Scenario:
    """A complete run: robot, footstep pattern, disturbances, controller, simulator."""

    name: str = "unnamed"
    description: str = ""
    duration_s: float = bounded(20.0, 0.0, MAX_DURATION_S, lo_open=True)  # simulated time [s]
    seed: int = bounded(0, 0, MAX_SEED)  # seeds the measurement noise
    robot: RobotConfig = field(default_factory=RobotConfig)
    gait: GaitConfig = field(default_factory=GaitConfig)
    pushes: list[PushConfig] = field(default_factory=list)
    obstacles: list[ObstacleConfig] = field(default_factory=list)
    terrain: TerrainConfig = field(default_factory=TerrainConfig)
    faults: list[FaultConfig] = field(default_factory=list)
    controller: ControllerConfig = field(default_factory=ControllerConfig)
    simulator: SimulatorConfig = field(default_factory=SimulatorConfig)

    def validate(self, body_pending: bool = False) -> None:
        """Raise ConfigError naming the first bad field. ``body_pending``: the robot's body
        is read from its model later (MuJoCo, :func:`mpc.multibody.body.bind_model_body`,
        which validates again), so the terrain checks that need it wait."""
        check_ranges(self)
        _require(
            isinstance(self.name, str) and NAME_PATTERN.fullmatch(self.name) is not None,
            "name",
            "must be 1-100 letters, digits, '_', '-', '+' or '.', not starting with '.' (it "
            f"names the run's folder), got {self.name!r}",
        )
        _wrap(self.robot.validate, "robot")
        _wrap(self.gait.validate, "gait")
        for i, push in enumerate(self.pushes):
            _wrap(push.validate, f"pushes[{i}]")
        for i, obstacle in enumerate(self.obstacles):
            _wrap(obstacle.validate, f"obstacles[{i}]")
        _wrap(self.terrain.validate, "terrain")
        for i, fault in enumerate(self.faults):
            _wrap(fault.validate, f"faults[{i}]")
        _wrap(self.controller.validate, "controller")
        _wrap(self.simulator.validate, "simulator")
        if not body_pending:
            self._validate_terrain_fits()
        self._validate_pattern_fits_robot()
        self._validate_cop_offsets()
        self._validate_pushes_happen()
        self._validate_soles_apart()
        self._validate_start_clear()
        self._validate_faults_fit_simulator()

    def _validate_pattern_fits_robot(self) -> None:
        """Every commanded nominal step must lie inside the reach region and swing limits."""
        robot, gait = self.robot, self.gait
        if gait.flight_s > 0.0:
            self._validate_running()
            return
        reach = robot.reach
        for point in gait.command_timeline():
            period, where = point.swing_period_s, point.where
            _require(
                robot.min_swing_s <= period <= robot.max_swing_s,
                f"{where}.swing_period_s",
                f"swing period {period} s is outside the robot's swing limits "
                f"[robot.min_swing_s, robot.max_swing_s] = [{robot.min_swing_s}, "
                f"{robot.max_swing_s}] s",
                also=("robot.min_swing_s", "robot.max_swing_s"),
            )
            stride = point.speed_mps * period
            _require(
                -reach.backward_m <= stride <= reach.forward_m,
                f"{where}.speed_mps",
                f"nominal stride {stride:.3f} m (speed x swing period) is outside the reach "
                f"region [-{reach.backward_m}, {reach.forward_m}] m (robot.reach)",
                also=("robot.reach", f"{where}.swing_period_s"),
            )
            side = abs(point.lateral_speed_mps) * period
            lo, hi = gait.step_width_m - side, gait.step_width_m + side
            blamed = f"{where}.lateral_speed_mps" if side > 0.0 else "gait.step_width_m"
            _require(
                reach.lateral_min_m <= lo and hi <= reach.lateral_max_m,
                blamed,
                f"nominal step width {lo:.3f}..{hi:.3f} m (gait.step_width_m "
                f"{gait.step_width_m} +- lateral speed x swing period) is outside the reach "
                f"region's lateral range [{reach.lateral_min_m}, {reach.lateral_max_m}] m "
                "(robot.reach)",
                also=("gait.step_width_m", "robot.reach"),
            )
            turn = abs(point.yaw_rate_radps) * period
            _require(
                turn <= MAX_TURN_PER_STEP_RAD,
                f"{where}.yaw_rate_radps",
                f"turns {turn:.3f} rad per step (yaw rate x swing period), more than the "
                f"{MAX_TURN_PER_STEP_RAD:.3f} rad a step may turn",
                also=(f"{where}.swing_period_s",),
            )
        if gait.waypoints:
            turn = gait.max_yaw_rate_radps * gait.swing_period_s
            _require(
                turn <= MAX_TURN_PER_STEP_RAD,
                "gait.max_yaw_rate_radps",
                f"turns up to {turn:.3f} rad per step (x swing period), more than the "
                f"{MAX_TURN_PER_STEP_RAD:.3f} rad a step may turn",
            )

    def _validate_running(self) -> None:
        """A run: on the LIPM, one steady command, and a leg long enough to reach the
        orbit's footsteps from the CoM."""
        from mpc.lipm.model import omega
        from mpc.lipm.running import running_orbit

        gait, robot = self.gait, self.robot
        _require(
            self.simulator.backend == "lipm",
            "gait.flight_s",
            "running (flight_s > 0) runs on the LIPM simulator only; add --sim lipm",
            also=("simulator.backend",),
        )
        for name, given in (
            ("commands", gait.commands),
            ("waypoints", gait.waypoints),
            ("stop_s", gait.stop_s),
            ("lateral_speed_mps", gait.lateral_speed_mps),
            ("yaw_rate_radps", gait.yaw_rate_radps),
        ):
            _require(
                not given,
                f"gait.{name}",
                "a run (flight_s > 0) takes one steady forward speed (speed_mps): no "
                "commands, waypoints, stop, sideways speed or turning",
                also=("gait.flight_s",),
            )
        w = omega(robot.com_height_m)
        orbit = running_orbit(
            gait.speed_mps, gait.swing_period_s, gait.flight_s, gait.step_width_m, w
        )
        com_behind = orbit.forward_touchdown_m - orbit.flight_speed_mps / w
        com_aside = orbit.lateral_touchdown_m - orbit.lateral_speed_mps / w
        lean = math.sqrt(robot.leg_length_m**2 - robot.com_height_m**2)
        _require(
            math.hypot(com_behind, com_aside) < lean,
            "gait.speed_mps",
            f"the run's footsteps land {math.hypot(com_behind, com_aside):.3f} m from the CoM, "
            f"beyond the leg's reach {lean:.3f} m: run slower, or with shorter stances",
            also=("gait.swing_period_s", "gait.flight_s", "robot.leg_length_m"),
        )
        _require(
            gait.speed_mps > 0.0,
            "gait.speed_mps",
            f"a run goes forward: must be > 0, got {gait.speed_mps}",
        )

    def _validate_cop_offsets(self) -> None:
        gait, robot = self.gait, self.robot
        for name, half in (
            ("cop_offset_forward_m", 0.5 * robot.foot_length_m),
            ("cop_offset_inward_m", 0.5 * robot.foot_width_m),
        ):
            value = getattr(gait, name)
            _require(
                abs(value) <= half,
                f"gait.{name}",
                f"{name} ({value}) must lie inside the foot: |offset| <= {half:g} m, half of "
                "robot.foot_length_m / foot_width_m",
                also=("robot.foot_length_m", "robot.foot_width_m"),
            )

    def _validate_pushes_happen(self) -> None:
        """A push must start on the nominal gait before the run ends."""
        for i, push in enumerate(self.pushes):
            when = push.nominal_time_s(self.gait)
            field_name = f"pushes[{i}].t_s" if push.t_s is not None else f"pushes[{i}].step"
            _require(
                when is not None,
                field_name,
                f"step {push.step} never comes: the robot stops (or never walks) before it",
                also=("gait.stop_s", "gait.commands"),
            )
            _require(
                when < self.duration_s,  # type: ignore[operator]
                field_name,
                f"{field_name.split('.')[0]} would start at {when:.2f} s on the nominal gait, "
                f"after the run ends (duration_s {self.duration_s:g} s): lengthen duration_s, "
                f"move the push earlier, or drop the pushes (--set pushes=[])",
                also=("duration_s",),
            )

    def _standing_soles(self):
        """The soles the robot starts on, as (side sign: +1 left, -1 right, polygon) in the
        world frame: feet +-step_width_m / 2 to the sides, each point of a grouped foot a
        foot_length_m x foot_width_m patch."""
        from mpc.geometry.polygon import ConvexPolygon

        robot = self.robot
        hl, hw = 0.5 * robot.foot_length_m, 0.5 * robot.foot_width_m
        half_width = 0.5 * self.gait.step_width_m
        soles = []
        for sign in (1.0, -1.0):
            points = [(p[0], sign * p[1]) for p in robot.contact_points_m] or [(0.0, 0.0)]
            for px, py in points:
                cx = START_POS_WORLD_M[0] + px
                cy = START_POS_WORLD_M[1] + sign * half_width + py
                soles.append((sign, ConvexPolygon.rectangle(cx - hl, cx + hl, cy - hw, cy + hw)))
        return soles

    def _validate_soles_apart(self) -> None:
        """Standing at the step width, the left and right soles must not overlap."""
        if self.robot.foot_width_m == 0.0:
            return
        soles = self._standing_soles()
        left = [sole for sign, sole in soles if sign > 0.0]
        right = [sole for sign, sole in soles if sign < 0.0]
        _require(
            not any(a.overlaps(b) for a in left for b in right),
            "robot.foot_width_m",
            f"soles {self.robot.foot_width_m:g} m wide overlap when the feet stand "
            f"gait.step_width_m {self.gait.step_width_m:g} m apart: the sole must be narrower "
            "than the step width",
            also=("gait.step_width_m",),
        )

    def _validate_start_clear(self) -> None:
        """No keep-out patch may lie under the feet the robot starts on."""
        if not self.obstacles:
            return
        from mpc.geometry.polygon import ConvexPolygon

        half_width = 0.5 * self.gait.step_width_m
        soles = [sole for _, sole in self._standing_soles()]
        for i, obstacle in enumerate(self.obstacles):
            patch = ConvexPolygon.from_points((v[0], v[1]) for v in obstacle.vertices)
            for sole in soles:
                _require(
                    not sole.overlaps(patch),
                    f"obstacles[{i}].vertices",
                    "covers a foot the robot starts on (it stands at the origin, feet "
                    f"+-{half_width:g} m to the sides); move the patch",
                )

    def _validate_terrain_fits(self) -> None:
        half_width = 0.5 * self.gait.step_width_m
        validate_terrain_fits(
            self.terrain,
            half_length_m=0.5 * self.robot.foot_length_m,
            half_width_m=0.5 * self.robot.foot_width_m,
            leg_length_m=self.robot.leg_length_m,
            com_height_m=self.robot.com_height_m,
            forward_reach_m=self.robot.reach.forward_m,
            reach_extent_m=math.hypot(
                max(self.robot.reach.forward_m, self.robot.reach.backward_m),
                self.robot.reach.lateral_max_m,
            ),
            start_feet_world=[
                (START_POS_WORLD_M[0], START_POS_WORLD_M[1] + s * half_width) for s in (1.0, -1.0)
            ],
            first_swing=self.gait.first_swing,
            running=self.gait.flight_s > 0.0,
            has_obstacles=bool(self.obstacles),
        )

    def _validate_faults_fit_simulator(self) -> None:
        sim = self.simulator
        # (kinds, whether this simulator models them, what they need, its field)
        needs = (
            (
                MULTIBODY_FAULTS,
                sim.backend == "mujoco",
                "a multibody robot (simulator.backend: mujoco); the LIPM simulator has no "
                "motors or IMU",
                "simulator.backend",
            ),
            (
                ESTIMATOR_FAULTS,
                sim.state == "estimated",
                "the state estimator, which reads the sensors it corrupts: set "
                "simulator.state: estimated",
                "simulator.state",
            ),
        )
        for i, fault in enumerate(self.faults):
            for kinds, modelled, need, where in needs:
                _require(
                    fault.kind not in kinds or modelled,
                    f"faults[{i}].kind",
                    f"a {fault.kind} fault needs {need}",
                    also=(where,),
                )


def _wrap(validate, prefix: str) -> None:
    """Run a nested ``validate`` and prefix the field path of its error."""
    try:
        validate()
    except ConfigError as err:
        raise err.with_context(field_prefix=prefix) from None
