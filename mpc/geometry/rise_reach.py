"""The reach range of a step up or down (docs/math.md, "Steps up and down").

With the CoM kept ``z0`` above the stance foot, the leg that spans a height change
``dh`` (the lower foot's, once the CoM stands ``z0`` above the higher one) reaches down
``z0 + |dh|`` from the hip; a leg of length ``L`` then reaches ``sqrt(L^2 - (z0 + |dh|)^2)``
sideways, against ``sqrt(L^2 - z0^2)`` on the flat. The horizontal reach limits (forward,
backward, largest lateral) shrink by that ratio, up or down alike; the least lateral
distance (feet apart) stays.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, replace
from typing import TYPE_CHECKING

if TYPE_CHECKING:  # only types: the config validates stairs with this module's formula
    from mpc.config.schema import ReachConfig, RobotConfig


def horizontal_reach_scale(rise_m: float, leg_length_m: float, com_height_m: float) -> float:
    """The fraction of the flat reach left for a height change ``rise_m`` [m]; 0 where the
    leg cannot span it."""
    flat = leg_length_m**2 - com_height_m**2
    if flat <= 0.0:
        return 0.0 if rise_m != 0.0 else 1.0
    spanned = leg_length_m**2 - (com_height_m + abs(rise_m)) ** 2
    return math.sqrt(max(spanned, 0.0) / flat)


@dataclass(frozen=True)
class RiseReach:
    """A robot's reach range by the height change of the step (cached per rise)."""

    reach: ReachConfig
    leg_length_m: float
    com_height_m: float
    _cache: dict = field(default_factory=dict, compare=False, repr=False)

    @staticmethod
    def of(robot: RobotConfig) -> RiseReach:
        return RiseReach(robot.reach, robot.leg_length_m, robot.com_height_m)

    def at(self, rise_m: float) -> ReachConfig:
        """The reach range for a step that changes the sole's height by ``rise_m`` [m]."""
        if rise_m == 0.0:
            return self.reach
        cached = self._cache.get(rise_m)
        if cached is None:
            k = horizontal_reach_scale(rise_m, self.leg_length_m, self.com_height_m)
            r = self.reach
            lateral_max = max(r.lateral_min_m, k * r.lateral_max_m)
            cached = replace(
                r, forward_m=k * r.forward_m, backward_m=k * r.backward_m, lateral_max_m=lateral_max
            )
            self._cache[rise_m] = cached
        return cached
