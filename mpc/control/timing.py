"""Touchdown timing rules behind one interface: mechanical (CP threshold) or clock.

Both rules see the same quantities and feed the same step adjuster; only *when* the
foot comes down differs, so a comparison between them is fair.
"""

from __future__ import annotations

import math
from abc import ABC, abstractmethod
from dataclasses import dataclass
from enum import Enum

from mpc.config.schema import ControllerConfig, RobotConfig
from mpc.geometry.frames import Vec2
from mpc.lipm.threshold import time_to_threshold


class Rule(Enum):
    """How this tick's threshold was found."""

    NONE = "none"
    CROSSING = "crossing"  # [0096]: current ray meets the target trajectory
    ADJUST = "adjust"  # step constraint region: footstep moved, threshold chosen
    CLOCK = "clock"  # clock timing: no threshold, footstep from the chooser


@dataclass(frozen=True, slots=True)
class SwingLimits:
    """Executable swing times and the command-to-contact delay. [s]"""

    min_swing_s: float
    max_swing_s: float
    latency_s: float  # touchdown command to contact

    @staticmethod
    def of(robot: RobotConfig) -> SwingLimits:
        return SwingLimits(robot.min_swing_s, robot.max_swing_s, robot.touchdown_latency_s)


class TimingRule(ABC):
    """Decides when the swing foot is commanded down, and how soon it makes contact.

    A decision at one tick can place contact anywhere from ``latency_s`` on; the next
    tick could only do so from one control period later. So a rule commands touchdown
    at the last tick before its wanted contact time, with the exact delay, and the
    touchdown time is not quantised to the control period.
    """

    name: str
    # Whether a crossing of the target trajectory ([0096]) may fix the touchdown time and
    # keep the planned footstep (a rule that fires on the CP's threshold); the clock's
    # time is its own.
    follows_crossing: bool

    def __init__(self, limits: SwingLimits, control_period_s: float) -> None:
        self.limits = limits
        self.control_period_s = control_period_s
        # This tick's time for the swing foot to come down from where it is (the
        # controller sets it from the measured sole height); 0 where not measured. [s]
        self.descent_s = 0.0

    @property
    def latency_s(self) -> float:
        """Touchdown command to contact this tick [s]: the robot's latency, or longer
        while the swing foot is too high to come down in it."""
        return max(self.limits.latency_s, self.descent_s)

    @abstractmethod
    def threshold_in_force(self, chosen_world: Vec2, pattern_world: Vec2) -> Vec2:
        """The threshold this rule fires on (the clock: the pattern's, for reference) [m]."""

    @abstractmethod
    def rule_in_force(self, kept_crossing: bool) -> Rule:
        """How this tick's threshold was found (for the log)."""

    @abstractmethod
    def time_to_threshold(
        self, cp: Vec2, ray_origin: Vec2, threshold: Vec2, w: float, chosen_s: float | None
    ) -> float:
        """When the CP reaches the threshold, from now [s]: along the CP ray from
        ``ray_origin``, or ``chosen_s`` where the step chooser placed the threshold on a
        pushed trajectory it reaches then; ``inf`` for a rule that ignores it."""

    @abstractmethod
    def landing_times(self, elapsed_s: float, nominal_s: float, count: int) -> list[float]:
        """Candidate times from now to contact [s] that this rule can produce."""

    @abstractmethod
    def wanted_contact_s(
        self, elapsed_s: float, nominal_s: float, time_to_threshold_s: float
    ) -> float:
        """When this rule wants contact, from now [s] (before the swing limits)."""

    def touchdown_delay(
        self, elapsed_s: float, nominal_s: float, time_to_threshold_s: float
    ) -> float | None:
        """Command touchdown now with contact after the returned delay [s]; ``None``: wait.

        ``time_to_threshold_s`` is the CP's predicted time to its threshold.
        """
        wanted = self.wanted_contact_s(elapsed_s, nominal_s, time_to_threshold_s)
        delay = min(
            max(wanted, self.earliest_remaining(elapsed_s)), self._latest_remaining(elapsed_s)
        )
        if delay < self.latency_s + self.control_period_s:
            return max(delay, self.latency_s)
        return None

    def clip_remaining(self, elapsed_s: float, remaining_s: float) -> float:
        """A time to contact [s] limited to what the swing limits allow."""
        return min(
            max(remaining_s, self.earliest_remaining(elapsed_s)), self._latest_remaining(elapsed_s)
        )

    def earliest_remaining(self, elapsed_s: float) -> float:
        return max(self.limits.min_swing_s - elapsed_s, self.latency_s)

    def _latest_remaining(self, elapsed_s: float) -> float:
        return max(self.limits.max_swing_s - elapsed_s, self.earliest_remaining(elapsed_s))


class MechanicalTiming(TimingRule):
    """Contact when the CP reaches its threshold, less the lead (patent [0070]-[0095]).

    Never sooner than the minimum swing time allows and always by the maximum.
    """

    name = "mechanical"
    follows_crossing = True

    def __init__(self, limits: SwingLimits, control_period_s: float, lead_s: float) -> None:
        super().__init__(limits, control_period_s)
        self.lead_s = lead_s

    def threshold_in_force(self, chosen_world: Vec2, pattern_world: Vec2) -> Vec2:
        return chosen_world

    def rule_in_force(self, kept_crossing: bool) -> Rule:
        return Rule.CROSSING if kept_crossing else Rule.ADJUST

    def time_to_threshold(
        self, cp: Vec2, ray_origin: Vec2, threshold: Vec2, w: float, chosen_s: float | None
    ) -> float:
        if chosen_s is not None:
            return chosen_s
        return time_to_threshold(cp, ray_origin, threshold, w)

    def landing_times(self, elapsed_s: float, nominal_s: float, count: int) -> list[float]:
        lo, hi = self.earliest_remaining(elapsed_s), self._latest_remaining(elapsed_s)
        if hi - lo <= 0.0 or count < 2:
            return [lo]
        step = (hi - lo) / (count - 1)
        return [lo + i * step for i in range(count)]

    def wanted_contact_s(
        self, elapsed_s: float, nominal_s: float, time_to_threshold_s: float
    ) -> float:
        return time_to_threshold_s - self.lead_s


class ClockTiming(TimingRule):
    """Contact at the nominal swing period, whatever the CP does (patent [0021])."""

    name = "clock"
    follows_crossing = False

    def threshold_in_force(self, chosen_world: Vec2, pattern_world: Vec2) -> Vec2:
        return pattern_world

    def rule_in_force(self, kept_crossing: bool) -> Rule:
        return Rule.CLOCK

    def time_to_threshold(
        self, cp: Vec2, ray_origin: Vec2, threshold: Vec2, w: float, chosen_s: float | None
    ) -> float:
        return math.inf

    def landing_times(self, elapsed_s: float, nominal_s: float, count: int) -> list[float]:
        wanted = self.wanted_contact_s(elapsed_s, nominal_s, math.inf)
        return [
            min(max(wanted, self.earliest_remaining(elapsed_s)), self._latest_remaining(elapsed_s))
        ]

    def wanted_contact_s(
        self, elapsed_s: float, nominal_s: float, time_to_threshold_s: float
    ) -> float:
        return nominal_s - elapsed_s


def make_timing(controller: ControllerConfig, robot: RobotConfig) -> TimingRule:
    """The timing rule a controller configuration asks for."""
    limits = SwingLimits.of(robot)
    period = 1.0 / controller.rate_hz
    if controller.timing == "mechanical":
        return MechanicalTiming(limits, period, controller.lead_s)
    return ClockTiming(limits, period)
