"""Touchdown timing rules behind one interface: mechanical (CP threshold) or clock.

Both rules see the same quantities and feed the same step adjuster; only *when* the
foot comes down differs, so a comparison between them is fair.
"""

from __future__ import annotations

import math
from abc import ABC, abstractmethod
from dataclasses import dataclass

from mpc.config.schema import ControllerConfig, RobotConfig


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

    def __init__(self, limits: SwingLimits, control_period_s: float) -> None:
        self.limits = limits
        self.control_period_s = control_period_s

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
        if delay < self.limits.latency_s + self.control_period_s:
            return max(delay, self.limits.latency_s)
        return None

    def clip_remaining(self, elapsed_s: float, remaining_s: float) -> float:
        """A time to contact [s] limited to what the swing limits allow."""
        return min(
            max(remaining_s, self.earliest_remaining(elapsed_s)), self._latest_remaining(elapsed_s)
        )

    def earliest_remaining(self, elapsed_s: float) -> float:
        lim = self.limits
        return max(lim.min_swing_s - elapsed_s, lim.latency_s)

    def _latest_remaining(self, elapsed_s: float) -> float:
        return max(self.limits.max_swing_s - elapsed_s, self.earliest_remaining(elapsed_s))


class MechanicalTiming(TimingRule):
    """Contact when the CP reaches its threshold, less the lead (patent [0070]-[0095]).

    Never sooner than the minimum swing time allows and always by the maximum.
    """

    name = "mechanical"

    def __init__(self, limits: SwingLimits, control_period_s: float, lead_s: float) -> None:
        super().__init__(limits, control_period_s)
        self.lead_s = lead_s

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
