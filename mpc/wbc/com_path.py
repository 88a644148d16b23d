"""The CoM height the whole-body controller holds over terrain: a path of two planes.

The LIPM model keeps the CoM ``z0`` above the stance foot (docs/math.md, "Steps up and
down"). A multibody CoM cannot jump at touchdown, and lifting it 0.10 m within a stance
against a CoP behind it brakes the robot. A CoM held on a plane through the point ``z0``
above the CoP keeps the horizontal dynamics exactly those of the LIPM, ``c'' = (g / z0)
(c - p)``, whatever the plane's slope (Kajita et al., IROS 2001, the 3-D LIPM under a
constraint plane: with the leg force along the leg, ``m c'' = lambda (c - p)`` and
``m z'' = lambda z - m g``; the constraint ``z'' = k . c''`` gives ``lambda = m g / z0``).

So in each stance the CoM follows two planes that meet above the stance foot, along the
walking direction ``u``: behind it the slope from the previous footstep (``k_rear``), ahead
of it the slope to the swing foot's target (``k_front``), both through ``z0`` above the
foot (level across ``u``: the lateral sway must not move the CoM up and down). The CoM
starts down (or up) a flight once it passes over the last foot before it, and at touchdown
the new stance's rear plane is the old front one: the path is continuous. On a uniform
flight both slopes are the flight's, one straight line. The kink is rounded over
``KINK_HALF_M`` either side of the foot (a parabola), so the vertical speed changes
smoothly; when the target moves to a block of another height mid-swing the difference
between the two paths at the CoM is blended away along a quintic (``blend_s``).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np

from mpc.wbc.swing import evaluate, quintic

# Footsteps closer than this along the walking direction give no slope. [m]
MIN_SLOPE_RUN_M = 0.05
# The kink above the stance foot is a parabola from this far behind it to this far ahead. [m]
KINK_HALF_M = 0.05


@dataclass(frozen=True)
class ComPath:
    """The CoM height [m, world] as a function of the CoM's horizontal position, plus a
    blend that decays to 0 (its height, rate and acceleration at ``t`` from
    :meth:`blend_at`)."""

    origin_world: tuple[float, float, float] = (0.0, 0.0, 0.0)  # z0 above the stance foot [m]
    heading_rad: float = 0.0  # the walking direction u [rad]
    slope_rear: float = 0.0  # dz/du behind the foot [-]
    slope_front: float = 0.0  # dz/du ahead of the foot [-]
    blend_t0_s: float = 0.0
    blend_s: float = 0.0  # [s]; 0: no blend
    blend: tuple[float, ...] = (0.0,) * 6  # quintic of the offset [m] from blend_t0_s

    def _along(self, com_xy: np.ndarray) -> float:
        """The CoM's distance ahead of the stance foot along u [m]."""
        ox, oy, _ = self.origin_world
        return (float(com_xy[0]) - ox) * math.cos(self.heading_rad) + (
            float(com_xy[1]) - oy
        ) * math.sin(self.heading_rad)

    def profile(self, along_m: float) -> tuple[float, float, float]:
        """Height above the origin [m], dz/du [-] and d2z/du2 [1/m] at ``along_m``: the
        lines ``k_rear u`` and ``k_front u``, joined over ``|u| < KINK_HALF_M`` by the
        parabola whose slope goes linearly from one to the other (it meets both lines at
        its ends; ``(k_front - k_rear) KINK_HALF_M / 4`` above the foot)."""
        k1, k2, d = self.slope_rear, self.slope_front, KINK_HALF_M
        if along_m <= -d:
            return k1 * along_m, k1, 0.0
        if along_m >= d:
            return k2 * along_m, k2, 0.0
        curve = (k2 - k1) / (2.0 * d)
        return k1 * along_m + 0.5 * curve * (along_m + d) ** 2, k1 + curve * (along_m + d), curve

    def height_m(self, com_xy: np.ndarray) -> float:
        return self.origin_world[2] + self.profile(self._along(com_xy))[0]

    def blend_at(self, t_s: float) -> tuple[float, float, float]:
        """The blend's offset [m], its rate [m/s] and acceleration [m/s^2] at ``t_s``."""
        tau = t_s - self.blend_t0_s
        if self.blend_s <= 0.0 or tau >= self.blend_s:
            return 0.0, 0.0, 0.0
        return evaluate(self.blend, max(tau, 0.0))  # type: ignore[arg-type]

    def reference(
        self, t_s: float, com_xy: np.ndarray, vel_xy: np.ndarray, acc_xy: np.ndarray
    ) -> tuple[float, float, float]:
        """CoM height [m, world], its rate [m/s] and acceleration [m/s^2] for a CoM at
        ``com_xy`` moving at ``vel_xy`` [m/s] and accelerating at ``acc_xy`` [m/s^2]."""
        ux, uy = math.cos(self.heading_rad), math.sin(self.heading_rad)
        z, dz, ddz = self.profile(self._along(com_xy))
        speed = ux * float(vel_xy[0]) + uy * float(vel_xy[1])
        accel = ux * float(acc_xy[0]) + uy * float(acc_xy[1])
        bz, bv, ba = self.blend_at(t_s)
        return (
            self.origin_world[2] + z + bz,
            dz * speed + bv,
            ddz * speed * speed + dz * accel + ba,
        )


def level_path(height_m: float) -> ComPath:
    """A level path at ``height_m`` [m, world]."""
    return ComPath(origin_world=(0.0, 0.0, float(height_m)))


def slope_between(
    a_world: tuple[float, float, float], b_world: tuple[float, float, float], heading_rad: float
) -> float:
    """The grade from footstep ``a`` to ``b`` (x, y, height [m, world]) along the walking
    direction [-]; 0 when they are closer than ``MIN_SLOPE_RUN_M`` along it."""
    run = (b_world[0] - a_world[0]) * math.cos(heading_rad) + (b_world[1] - a_world[1]) * math.sin(
        heading_rad
    )
    return (b_world[2] - a_world[2]) / run if abs(run) >= MIN_SLOPE_RUN_M else 0.0


def landed_path(
    old: ComPath, stance_world: tuple[float, float, float], heading_rad: float, com_height_m: float
) -> ComPath:
    """The path of the stance that starts on ``stance_world`` (x, y, height [m, world],
    walking toward ``heading_rad``), the foot ``old``'s front plane sloped to: its rear
    plane is that front plane, and so is its front one until the next target aims it;
    the blend carries on."""
    sx, sy, sh = stance_world
    return replace(
        old,
        origin_world=(sx, sy, sh + com_height_m),
        heading_rad=heading_rad,
        slope_rear=old.slope_front,
        slope_front=old.slope_front,
    )


def aimed_path(
    old: ComPath, t_s: float, com_xy: np.ndarray, slope_front: float, blend_s: float
) -> ComPath:
    """``old`` with the front plane's slope ``slope_front`` [-] from ``t_s``; the
    difference between the two paths at the CoM ``com_xy`` is blended away over
    ``blend_s`` [s]."""
    return _blended_from(old, replace(old, slope_front=slope_front), t_s, com_xy, blend_s)


def stopped_path(
    old: ComPath,
    t_s: float,
    com_xy: np.ndarray,
    centre_world: tuple[float, float, float],
    heading_rad: float,
    com_height_m: float,
    blend_s: float,
) -> ComPath:
    """Level at ``com_height_m`` above ``centre_world`` (the feet's centre, at their mean
    height), the difference from ``old`` at the CoM blended away over ``blend_s`` [s]."""
    cx, cy, ch = centre_world
    new = ComPath(origin_world=(cx, cy, ch + com_height_m), heading_rad=heading_rad)
    return _blended_from(old, new, t_s, com_xy, blend_s)


def _blended_from(
    old: ComPath, new: ComPath, t_s: float, com_xy: np.ndarray, blend_s: float
) -> ComPath:
    """``new`` plus a blend from ``t_s`` that starts at ``old``'s height at the CoM
    ``com_xy`` (with the rate and acceleration of ``old``'s own blend) and decays to 0
    over ``blend_s`` [s]."""
    bz, bv, ba = old.blend_at(t_s)
    offset = old.height_m(com_xy) + bz - new.height_m(com_xy)
    return replace(
        new,
        blend_t0_s=t_s,
        blend_s=blend_s,
        blend=quintic(offset, bv, ba, 0.0, 0.0, 0.0, blend_s),
    )
