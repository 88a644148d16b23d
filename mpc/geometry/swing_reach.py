"""Where the swing foot can still get to before contact.

The step constraint region of the LIPM assumes the swing foot can be put anywhere in the
reach range at any touchdown time. A real swing foot is a mass moving at some velocity:
in the time ``T`` left it reaches only a neighbourhood of where it is coasting to. With
the swing re-planned as a quintic to rest at the new point, per horizontal axis the
acceleration profile is the sum of two parts (by linearity in the end point):

- stopping from velocity ``v0`` at the point ``p0 + STOP_FRACTION v0 T`` (the end point
  that zeroes the quintic's cubic term; its peak acceleration is ``STOP_PEAK |v0| / T``);
- a rest-to-rest move of ``h`` from there, peak ``QUINTIC_PEAK_ACCEL |h| / T^2``.

So every point within ``(a_max - STOP_PEAK |v0| / T) T^2 / QUINTIC_PEAK_ACCEL`` of the
stopping point, per axis, is reached with a peak acceleration of at most ``a_max``: the
box :func:`swing_reach_box` returns (conservative; the current acceleration is ignored),
never smaller than ``MIN_HALF_M``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from mpc.geometry.frames import Vec2

# Peak acceleration of a rest-to-rest quintic over distance h in time T: this * h / T^2.
QUINTIC_PEAK_ACCEL = 10.0 / math.sqrt(3.0)
# A quintic from velocity v0 to rest, ending at p0 + STOP_FRACTION v0 T, has the
# acceleration -12 v0 (t^2 / T^3)(1 - t / T): peak STOP_PEAK |v0| / T at t = 2T/3.
STOP_FRACTION = 0.6
STOP_PEAK = 16.0 / 9.0
# Horizontal acceleration a swing foot may be asked for, by default (the robot's
# ``swing_max_accel_mps2``; a nominal 0.5 m swing needs about 24). [m/s^2]
DEFAULT_SWING_MAX_ACCEL_MPS2 = 60.0
# Least half-size of the box: a few centimetres are granted even when time is short (the
# foot lands that little off, as it does anyway), and a box of zero width is a degenerate
# constraint the MPC's first-order solver converges on badly. [m]
MIN_HALF_M = 0.02


@dataclass(frozen=True, slots=True)
class SwingReach:
    """The swing foot's measured horizontal state and the acceleration it may be asked."""

    pos_world: Vec2  # sole centre [m, world]
    vel_world: Vec2  # [m/s, world]
    max_accel_mps2: float  # [m/s^2]

    def box(self, remaining_s: float) -> tuple[Vec2, Vec2]:
        """World-aligned ``(lo, hi)`` corners of the points reachable in ``remaining_s``."""
        return swing_reach_box(self.pos_world, self.vel_world, remaining_s, self.max_accel_mps2)

    def clip(self, point: Vec2, remaining_s: float) -> Vec2:
        """``point`` moved into :meth:`box` (per axis)."""
        lo, hi = self.box(remaining_s)
        return (min(max(point[0], lo[0]), hi[0]), min(max(point[1], lo[1]), hi[1]))


def descent_time_s(height_m: float, max_accel_mps2: float) -> float:
    """Shortest time [s] to bring a swing foot ``height_m`` above the ground down to it
    with a peak vertical acceleration of ``max_accel_mps2``: a rest-to-rest quintic,
    ``sqrt(QUINTIC_PEAK_ACCEL h / a)`` (its vertical speed ignored). 0 on the ground."""
    if height_m <= 0.0:
        return 0.0
    return math.sqrt(QUINTIC_PEAK_ACCEL * height_m / max_accel_mps2)


def swing_reach_box(
    pos_world: Vec2, vel_world: Vec2, remaining_s: float, max_accel_mps2: float
) -> tuple[Vec2, Vec2]:
    """Corners ``(lo, hi)`` [m, world] of the box the swing foot reaches in ``remaining_s``
    from ``pos_world`` at ``vel_world`` with a peak acceleration of ``max_accel_mps2``.

    Shrinks to ``MIN_HALF_M`` around the stopping point when time is too short even to
    stop.
    """
    t = max(remaining_s, 0.0)
    lo, hi = [0.0, 0.0], [0.0, 0.0]
    for k in range(2):
        centre = pos_world[k] + STOP_FRACTION * vel_world[k] * t
        if t > 0.0:
            spare = max(max_accel_mps2 - STOP_PEAK * abs(vel_world[k]) / t, 0.0)
            half = max(spare * t * t / QUINTIC_PEAK_ACCEL, MIN_HALF_M)
        else:
            half = MIN_HALF_M
        lo[k], hi[k] = centre - half, centre + half
    return (lo[0], lo[1]), (hi[0], hi[1])
