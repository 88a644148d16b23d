"""LIPM dynamics with exact propagation under a piecewise-constant CoP.

``c'' = omega^2 (c - p) + F / m``, ``omega = sqrt(g / z0)``. All functions work per axis
on floats or elementwise on numpy arrays (positions in the world frame, [m]; velocities
[m/s]; times [s]).
"""

from __future__ import annotations

import math
from typing import TypeVar

from mpc.errors import MpcError

GRAVITY_MPS2 = 9.81  # standard gravity [m/s^2]

T = TypeVar("T")


def omega(com_height_m: float, gravity_mps2: float = GRAVITY_MPS2) -> float:
    """Pendulum frequency ``omega = sqrt(g / z0)`` [1/s] for a CoM height ``z0`` [m]."""
    if not (com_height_m > 0.0 and math.isfinite(com_height_m)):
        raise MpcError(f"CoM height must be a positive finite number of metres, got {com_height_m}")
    return math.sqrt(gravity_mps2 / com_height_m)


def capture_point(com: T, com_vel: T, w: float) -> T:
    """Capture point ``xi = c + c' / omega`` [m]."""
    return com + com_vel / w  # type: ignore[operator]


def effective_cop(cop: T, force_n: T, mass_kg: float, w: float) -> T:
    """CoP that is equivalent to ``cop`` plus a horizontal force ``force_n`` on the CoM.

    ``c'' = w^2 (c - p) + F/m = w^2 (c - (p - F / (m w^2)))``.
    """
    return cop - force_n / (mass_kg * w * w)  # type: ignore[operator]


def propagate_com(com: T, com_vel: T, cop: T, w: float, dt_s: float) -> tuple[T, T]:
    """Exact CoM position and velocity after ``dt_s`` with the CoP held at ``cop``."""
    ch, sh = math.cosh(w * dt_s), math.sinh(w * dt_s)
    rel = com - cop  # type: ignore[operator]
    new_com = cop + rel * ch + com_vel * (sh / w)  # type: ignore[operator]
    new_vel = rel * (w * sh) + com_vel * ch  # type: ignore[operator]
    return new_com, new_vel


def propagate_cp(cp: T, cop: T, w: float, dt_s: float) -> T:
    """Exact capture point after ``dt_s``: ``xi(t) = p + (xi(0) - p) e^{omega t}``."""
    return cop + (cp - cop) * math.exp(w * dt_s)  # type: ignore[operator]
