"""Where the new stance leg can hold the CoM at contact: a disc around the CoM.

The reach box allows diagonal steps that the leg, of length ``l`` with the CoM at height
``z0``, cannot support at once: at contact the CoM must be within ``sqrt(l^2 - z0^2)``
of the new foot (the LIPM simulator's fall rule), less a margin. With the CoP held where
it is, the CoM at contact is known in closed form, so for each candidate touchdown time
the footsteps the leg can take are a disc the step chooser can respect: the analytic
chooser by pulling a footstep into it, the MPC as a polygon inscribed in it.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from mpc.geometry.frames import Vec2


# Read-only by convention, not frozen: built every disturbed tick (as CpRay).
@dataclass(slots=True)
class LegReach:
    """The CoM's state now, the CoP held until contact, and the lean the leg allows."""

    com_world: Vec2  # [m, world]
    com_vel_world: Vec2  # [m/s, world]
    cop_world: Vec2  # CoP held until contact [m, world]
    w: float  # pendulum frequency [1/s]
    max_lean_m: float  # largest CoM distance from the new foot at contact [m]

    def com_at(self, remaining_s: float) -> Vec2:
        """The CoM at contact after ``remaining_s`` [m, world] (LIPM, CoP held)."""
        t = max(remaining_s, 0.0)
        ch, sh = math.cosh(self.w * t), math.sinh(self.w * t)
        k = sh / self.w
        px, py = self.cop_world
        return (
            px + (self.com_world[0] - px) * ch + self.com_vel_world[0] * k,
            py + (self.com_world[1] - py) * ch + self.com_vel_world[1] * k,
        )

    def clip(self, foot_world: Vec2, remaining_s: float) -> Vec2:
        """``foot_world`` pulled straight toward the CoM at contact until it is within
        ``max_lean_m`` of it [m, world]; unchanged if it already is (or the state is not
        finite: nothing to pull toward)."""
        cx, cy = self.com_at(remaining_s)
        dx, dy = foot_world[0] - cx, foot_world[1] - cy
        dist = math.hypot(dx, dy)
        if not math.isfinite(dist) or dist <= self.max_lean_m:
            return foot_world
        k = self.max_lean_m / dist
        return (cx + dx * k, cy + dy * k)
