"""A command source a program (or a person at the viewer) steers while the robot walks
(patent claim 12: the forward velocity a user gives).

:class:`LiveCommands` holds the current body velocity command; any thread may change it
at any time, and the footstep pattern follows it from the next footstep on (the planner
asks the source at every re-plan, and a live source answers with what is set now, for
every future time). Values are held to the scenario's limits, the same ones a scenario's
commands are validated against: a value out of range is clipped with a
:class:`LiveCommandWarning`, a value that is not a finite number is refused with one and
the old value kept; nothing raises.
"""

from __future__ import annotations

import math
import threading
import warnings
from dataclasses import dataclass

from mpc.config.schema import MAX_TURN_PER_STEP_RAD, Scenario
from mpc.errors import MpcError
from mpc.pattern.commands import BodyPose, VelocityCommand


class LiveCommandWarning(UserWarning):
    """A live command was clipped to the robot's limits or refused."""


@dataclass(frozen=True, slots=True)
class CommandLimits:
    """Where a live command may go, from the robot's reach and the gait (as the checks of
    a scenario's commands): the stride, the sideways step and the turn per step."""

    speed_mps: tuple[float, float]  # forward [m/s]
    lateral_speed_mps: tuple[float, float]  # leftward [m/s]
    yaw_rate_radps: tuple[float, float]  # + left [rad/s]

    @staticmethod
    def of(scenario: Scenario) -> CommandLimits:
        gait, reach = scenario.gait, scenario.robot.reach
        period = gait.swing_period_s
        side = min(gait.step_width_m - reach.lateral_min_m, reach.lateral_max_m - gait.step_width_m)
        side = max(side, 0.0)
        turn = min(MAX_TURN_PER_STEP_RAD / period, gait.max_yaw_rate_radps)
        return CommandLimits(
            (-reach.backward_m / period, reach.forward_m / period),
            (-side / period, side / period),
            (-turn, turn),
        )


class LiveCommands:
    """The robot's velocity command, set while it runs (body frame; thread-safe).

    Starts from the scenario's gait (its speed, lateral speed and yaw rate; moving unless
    ``moving=False``). Pass it to :func:`mpc.run.runner.build_simulation` or
    :func:`~mpc.run.runner.run_scenario` as ``commands=``.
    """

    def __init__(self, scenario: Scenario, moving: bool = True) -> None:
        if scenario.gait.waypoints:
            raise MpcError("a live command source replaces gait.waypoints: give no waypoints")
        gait = scenario.gait
        self.limits = CommandLimits.of(scenario)
        self._period_s = gait.swing_period_s
        self._lock = threading.Lock()
        lim = self.limits
        self._speed = _held(gait.speed_mps, 0.0, lim.speed_mps, "forward_mps")
        self._lateral = _held(gait.lateral_speed_mps, 0.0, lim.lateral_speed_mps, "lateral_mps")
        self._yaw = _held(gait.yaw_rate_radps, 0.0, lim.yaw_rate_radps, "yaw_rate_radps")
        self._moving = moving
        self.changes = 0  # how many times the command was set (stops and starts too)

    # -- what a program calls --------------------------------------------------------------
    def set_velocity(
        self,
        forward_mps: float | None = None,
        lateral_mps: float | None = None,
        yaw_rate_radps: float | None = None,
    ) -> VelocityCommand:
        """Set any of the body velocity's parts (None: unchanged); returns the command now
        in force, after clipping."""
        lim = self.limits
        with self._lock:
            self._speed = _held(forward_mps, self._speed, lim.speed_mps, "forward_mps")
            self._lateral = _held(lateral_mps, self._lateral, lim.lateral_speed_mps, "lateral_mps")
            self._yaw = _held(yaw_rate_radps, self._yaw, lim.yaw_rate_radps, "yaw_rate_radps")
            self.changes += 1
            return self._current()

    def stop(self) -> None:
        """Come to rest at the next footstep (the robot then stands)."""
        with self._lock:
            self._moving = False
            self.changes += 1

    def start(self) -> None:
        """Walk again at the velocity set (from standing: after the weight shift)."""
        with self._lock:
            self._moving = True
            self.changes += 1

    @property
    def moving(self) -> bool:
        """False after :meth:`stop` until :meth:`start`."""
        with self._lock:
            return self._moving

    @property
    def current_velocity(self) -> tuple[float, float, float]:
        """The velocity set (forward [m/s], lateral [m/s], yaw rate [rad/s]), also while
        stopped."""
        with self._lock:
            return (self._speed, self._lateral, self._yaw)

    @property
    def current(self) -> VelocityCommand:
        with self._lock:
            return self._current()

    # -- CommandSource ------------------------------------------------------------------
    def command(self, t_s: float, body: BodyPose) -> VelocityCommand:
        """What is set now, for any time the planner asks about."""
        return self.current

    def _current(self) -> VelocityCommand:
        if not self._moving:
            return VelocityCommand(0.0, 0.0, 0.0, self._period_s, stop=True)
        return VelocityCommand(self._speed, self._lateral, self._yaw, self._period_s)


def _held(value: float | None, old: float, bounds: tuple[float, float], name: str) -> float:
    """``value`` within ``bounds`` (clipped with a warning); ``old`` if None or not a
    finite number (with a warning)."""
    if value is None:
        return old
    try:
        v = float(value)
    except (TypeError, ValueError):
        v = math.nan
    if not math.isfinite(v):
        warnings.warn(
            f"live command {name}={value!r} is not a finite number: kept {old:g}",
            LiveCommandWarning,
            stacklevel=3,
        )
        return old
    lo, hi = bounds
    if v < lo or v > hi:
        clipped = min(max(v, lo), hi)
        warnings.warn(
            f"live command {name}={v:g} is outside [{lo:g}, {hi:g}] (the robot's reach and "
            f"the gait's turn limit): clipped to {clipped:g}",
            LiveCommandWarning,
            stacklevel=3,
        )
        return clipped
    return v
