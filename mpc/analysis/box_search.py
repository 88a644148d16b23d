"""Maximise a function of a few bounded variables without gradients: seeds, then
coordinate line searches, then a shrinking pattern search.

Used for the ceiling's stance times, where each evaluation is an LP whose optimum is a
piecewise-smooth function of the times. It finds the maximum to ``resolution`` in each
variable when the function is unimodal along each coordinate near the best seeds; it is
not a certificate, so its callers seed it densely where maxima lie (at the bounds).
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np

# Points per coordinate line search, bounds included. [-]
LINE_POINTS = 9
# Full passes of coordinate line searches at most, per seed. [-]
LINE_PASSES_MAX = 3
# A pass that raises the best value by less than this ends the line searches. [value units]
IMPROVED_BY = 1e-6


@dataclass(frozen=True)
class SearchResult:
    """The best point found and its value."""

    x: tuple[float, ...]
    value: float
    evaluations: int


def maximise_in_box(
    f: Callable[[tuple[float, ...]], float],
    lower: Sequence[float],
    upper: Sequence[float],
    seeds: Sequence[Sequence[float]],
    resolution: float,
    refined_seeds: int = 3,
) -> SearchResult:
    """Largest ``f`` over the box ``lower <= x <= upper`` (the units of ``x``), searched from
    the ``refined_seeds`` best of ``seeds``; every point evaluated lies in the box."""
    lo, hi = np.asarray(lower, dtype=float), np.asarray(upper, dtype=float)
    if lo.shape != hi.shape or np.any(hi < lo):
        raise ValueError(f"the box is empty: lower {list(lo)}, upper {list(hi)}")
    cache: dict[tuple[float, ...], float] = {}

    def value(x: np.ndarray) -> float:
        key = tuple(float(v) for v in np.clip(x, lo, hi))
        if key not in cache:
            cache[key] = f(key)
        return cache[key]

    ranked = sorted(
        (np.clip(np.asarray(s, dtype=float), lo, hi) for s in seeds), key=value, reverse=True
    )
    best_x, best_v = ranked[0], value(ranked[0])
    for start in ranked[:refined_seeds]:
        x, v = _line_searches(value, start, lo, hi)
        x, v = _pattern_search(value, x, v, lo, hi, resolution)
        if v > best_v:
            best_x, best_v = x, v
    return SearchResult(tuple(float(c) for c in best_x), best_v, len(cache))


def _line_searches(value, x: np.ndarray, lo: np.ndarray, hi: np.ndarray):
    """Coordinate by coordinate, the best of ``LINE_POINTS`` across the whole range."""
    v = value(x)
    for _ in range(LINE_PASSES_MAX):
        start_v = v
        for i in range(len(x)):
            if hi[i] == lo[i]:
                continue
            for c in np.linspace(lo[i], hi[i], LINE_POINTS):
                trial = x.copy()
                trial[i] = c
                tv = value(trial)
                if tv > v:
                    x, v = trial, tv
        if v - start_v < IMPROVED_BY:
            break
    return x, v


def _pattern_search(value, x: np.ndarray, v: float, lo, hi, resolution: float):
    """Steps of ``+-h`` per coordinate, ``h`` halved from a line search's spacing down to
    ``resolution`` whenever no step improves."""
    h = (hi - lo) / (LINE_POINTS - 1)
    while np.any(h > resolution):
        moved = False
        for i in range(len(x)):
            for sign in (1.0, -1.0):
                trial = x.copy()
                trial[i] = min(max(x[i] + sign * h[i], lo[i]), hi[i])
                tv = value(trial)
                if tv > v:
                    x, v, moved = trial, tv, True
        if not moved:
            h = 0.5 * h
    return x, v
