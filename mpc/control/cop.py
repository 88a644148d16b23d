"""CoP laws: sideways CP correction inside the stance foot, and CP regulation in stance.

``xi' = omega (xi - p)``: moving the CoP ``p`` steers the CP (patent [0097]).
"""

from __future__ import annotations

import math

from mpc.geometry.frames import Vec2


def sideways_correction_cop(
    cp: Vec2, cop_nominal: Vec2, threshold: Vec2, w: float, gain_1ps: float
) -> Vec2:
    """CoP that pulls the CP back onto the nominal ray from ``cop_nominal`` to ``threshold``.

    Only the error across the ray is corrected; progress along it is the timing rule's
    business. With ``p = p_nom + n (1 + k / omega) e`` the sideways error ``e`` decays as
    ``e' = -k e``. The caller clips the result into the support polygon.
    """
    err, (nx, ny) = sideways_error(cp, cop_nominal, threshold)
    if gain_1ps == 0.0:
        return cop_nominal
    g = (1.0 + gain_1ps / w) * err
    return (cop_nominal[0] + g * nx, cop_nominal[1] + g * ny)


def sideways_error(cp: Vec2, cop_nominal: Vec2, threshold: Vec2) -> tuple[float, Vec2]:
    """The CP's distance to the left of the nominal ray from ``cop_nominal`` to
    ``threshold`` [m], and the ray's left normal (world); ``(0, (0, 0))`` for no ray."""
    dx, dy = threshold[0] - cop_nominal[0], threshold[1] - cop_nominal[1]
    norm = math.hypot(dx, dy)
    if norm == 0.0:
        return 0.0, (0.0, 0.0)
    nx, ny = -dy / norm, dx / norm
    return nx * (cp[0] - cop_nominal[0]) + ny * (cp[1] - cop_nominal[1]), (nx, ny)


def posture_shift(cp: Vec2, cop_nominal: Vec2, threshold: Vec2, gain: float, max_m: float) -> Vec2:
    """Where the upper body's mass is asked to move (posture adjustment, patent [0098])
    [m, world]: across the nominal CP ray, toward the side the CP must return to,
    ``gain`` times the CP's sideways error, at most ``max_m`` long."""
    err, (nx, ny) = sideways_error(cp, cop_nominal, threshold)
    size = max(-max_m, min(max_m, -gain * err))
    return (size * nx, size * ny)


def regulation_cop(cp: Vec2, cp_target: Vec2, w: float, gain_1ps: float) -> Vec2:
    """CoP that makes the CP error decay as ``e' = -k e``: ``p = xi + (k / omega)(xi - xi_ref)``."""
    g = gain_1ps / w
    return (cp[0] + g * (cp[0] - cp_target[0]), cp[1] + g * (cp[1] - cp_target[1]))


def reaching_cop(cp: Vec2, cp_target: Vec2, w: float, remaining_s: float) -> Vec2:
    """Constant CoP that takes the CP to ``cp_target`` in ``remaining_s`` exactly."""
    e = math.exp(w * remaining_s)
    return (
        (cp_target[0] - cp[0] * e) / (1.0 - e),
        (cp_target[1] - cp[1] * e) / (1.0 - e),
    )
