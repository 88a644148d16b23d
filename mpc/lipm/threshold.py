"""Touchdown thresholds: the backward recursion, time to threshold, the crossing rule.

Indexing (see ``docs/math.md``): footsteps ``F_0`` (current stance), ``F_1``, ... with
target CoPs ``p_j``. ``theta_j`` is the CP at the touchdown that ends the stance on ``F_j``
(when ``F_{j+1}`` lands). ``T_j`` is the nominal stance duration on ``F_j``. Then

    theta_j = p_{j+1} + (theta_{j+1} - p_{j+1}) exp(-omega T_{j+1})

so every threshold lies on the segment from the next CoP to the next target. Points are
``(x, y)`` in the world frame [m]; anything indexable by 0 and 1 works.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np

# Below this the CP ray or target line is treated as degenerate (no direction). [m]
DEGENERATE_LENGTH_M = 1e-9


def threshold_recursion(
    cops_next_world: np.ndarray | Sequence[Sequence[float]],
    stance_durations_next_s: Sequence[float],
    terminal_world: Sequence[float],
    w: float,
) -> np.ndarray:
    """Thresholds ``theta_0 .. theta_n`` from a plan of ``n`` upcoming footsteps.

    Args:
        cops_next_world: ``(n, 2)`` target CoPs ``p_1 .. p_n`` [m].
        stance_durations_next_s: ``T_1 .. T_n``, nominal stance durations [s].
        terminal_world: ``theta_n`` [m]; ``p_n`` for a stop, ``p_n + b_end`` for a gait that
            goes on.
        w: pendulum frequency [1/s].

    Returns:
        ``(n + 1, 2)`` array; row ``j`` is ``theta_j`` and the last row is ``terminal_world``.
    """
    cops = np.asarray(cops_next_world, dtype=float).reshape(-1, 2)
    n = cops.shape[0]
    if len(stance_durations_next_s) != n:
        raise ValueError(f"{n} CoPs but {len(stance_durations_next_s)} durations")
    thetas = np.empty((n + 1, 2))
    thetas[n] = np.asarray(terminal_world, dtype=float)
    for j in range(n - 1, -1, -1):
        p = cops[j]
        thetas[j] = p + (thetas[j + 1] - p) * math.exp(-w * stance_durations_next_s[j])
    return thetas


def progress_along(cp: Sequence[float], cop: Sequence[float], target: Sequence[float]) -> float:
    """Progress of ``cp - cop`` along ``target - cop``, as a fraction (1 at the target)."""
    dx, dy = target[0] - cop[0], target[1] - cop[1]
    den = dx * dx + dy * dy
    if den < DEGENERATE_LENGTH_M**2:
        return math.inf
    return ((cp[0] - cop[0]) * dx + (cp[1] - cop[1]) * dy) / den


def time_to_threshold(
    cp: Sequence[float], cop: Sequence[float], threshold: Sequence[float], w: float
) -> float:
    """Predicted time [s] until the CP reaches ``threshold`` along the current ray.

    ``tau = ln(|theta - p| / s) / omega`` with ``s`` the progress of ``cp - cop`` along
    ``theta - cop``. Negative once past the threshold; ``inf`` when the CP does not move
    toward it (``s <= 0``).
    """
    frac = progress_along(cp, cop, threshold)
    if math.isinf(frac):
        return -math.inf  # threshold at the CoP: already there
    if frac <= 0.0:
        return math.inf
    return -math.log(frac) / w


def time_to_line(
    cp: Sequence[float],
    cop: Sequence[float],
    line_point: Sequence[float],
    line_through: Sequence[float],
    w: float,
) -> tuple[float, tuple[float, float]] | None:
    """When and where the CP ray from ``cop`` through ``cp`` meets a line.

    The CP moves as ``cop + (cp - cop) s`` with ``s = exp(omega tau)``. Returns
    ``(tau [s], point [m])`` (``tau < 0``: crossed already), or ``None`` when the ray is
    parallel to the line, degenerate, or meets it only behind the CoP.
    """
    lx, ly = line_through[0] - line_point[0], line_through[1] - line_point[1]
    rx, ry = cp[0] - cop[0], cp[1] - cop[1]
    if math.hypot(lx, ly) < DEGENERATE_LENGTH_M or math.hypot(rx, ry) < DEGENERATE_LENGTH_M:
        return None
    # Normal of the line; the crossing solves n . (cop + r s - q) = 0.
    nx, ny = -ly, lx
    den = nx * rx + ny * ry
    if abs(den) < DEGENERATE_LENGTH_M * math.hypot(lx, ly):
        return None
    s = (nx * (line_point[0] - cop[0]) + ny * (line_point[1] - cop[1])) / den
    if s <= 0.0:
        return None
    return math.log(s) / w, (cop[0] + rx * s, cop[1] + ry * s)


def crossing_rule(
    cp: Sequence[float],
    cop: Sequence[float],
    next_cop: Sequence[float],
    next_target: Sequence[float],
    w: float,
) -> tuple[float, tuple[float, float]] | None:
    """Patent [0096]: where the current CP trajectory crosses the target trajectory.

    The target trajectory is the line through the next CoP ``p_{k+1}`` and the next
    target ``theta_{k+1}``. If the disturbed CP ray still crosses it, the crossing is the
    new threshold. Returns ``(time to it [s], crossing point [m])`` or ``None``.
    """
    return time_to_line(cp, cop, next_cop, next_target, w)
