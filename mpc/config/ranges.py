"""Plausible ranges of numeric scenario fields, kept in the dataclass field metadata.

A field declared ``bounded(default, lo, hi)`` documents its range in one place; the
generic :func:`check_ranges` enforces it (finite, inside the range) before the cross-field
checks of each ``validate()``. ``docs/scenarios.md`` lists the same ranges (a test
compares them).
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass, field
from typing import Any

from mpc.errors import ConfigError

RANGE_KEY = "range"
# The default of a field that must be given.
REQUIRED = dataclasses.MISSING
ITEM_RANGE_KEY = "item_range"

# Units by field-name suffix (longest first), as in the field names' convention.
UNIT_SUFFIXES: tuple[tuple[str, str], ...] = (
    ("_mps2", "m/s^2"),
    ("_radps", "rad/s"),
    ("_mps", "m/s"),
    ("_1ps", "1/s"),
    ("_hz", "Hz"),
    ("_kg", "kg"),
    ("_deg", "deg"),
    ("_rad", "rad"),
    ("_m", "m"),
    ("_s", "s"),
    ("_n", "N"),
)


def unit_of(name: str) -> str:
    """The unit a field name says it is in (``com_height_m`` -> ``m``), or ``""``."""
    for suffix, unit in UNIT_SUFFIXES:
        if name.endswith(suffix):
            return unit
    return ""


@dataclass(frozen=True)
class Range:
    """An interval ``[lo, hi]`` (either end open)."""

    lo: float
    hi: float
    lo_open: bool = False
    hi_open: bool = False

    def contains(self, value: float) -> bool:
        above = value > self.lo if self.lo_open else value >= self.lo
        below = value < self.hi if self.hi_open else value <= self.hi
        return above and below

    def text(self, unit: str = "") -> str:
        """``[0.05, 5] m``, ``(0, 1000] kg``, ``[0, 1e+06]``."""
        left = "(" if self.lo_open else "["
        right = ")" if self.hi_open else "]"
        out = f"{left}{_number(self.lo)}, {_number(self.hi)}{right}"
        return f"{out} {unit}" if unit else out


def _number(x: float) -> str:
    """Short and exact: ``0.05``, ``3600``, ``4294967295``; powers of ten as ``1e+06``."""
    if float(x).is_integer():
        power_of_ten = abs(x) >= 1e5 and math.log10(abs(x)).is_integer()
        return f"{x:g}" if power_of_ten else str(int(x))
    return f"{x:g}"


def bounded(
    default: Any, lo: float, hi: float, *, lo_open: bool = False, hi_open: bool = False
) -> Any:
    """A dataclass field with a plausible range (``None`` values are not checked);
    ``REQUIRED`` as the default makes the field required."""
    meta = {RANGE_KEY: Range(lo, hi, lo_open, hi_open)}
    if default is REQUIRED:
        return field(metadata=meta)
    return field(default=default, metadata=meta)


def bounded_items(lo: float, hi: float, default: Any = None) -> Any:
    """A list field (of numbers, or of lists of numbers) whose every number has a range;
    ``default`` is None, a factory (``list``) or ``REQUIRED``."""
    meta = {ITEM_RANGE_KEY: Range(lo, hi)}
    if default is REQUIRED:
        return field(metadata=meta)
    if default is None:
        return field(default=None, metadata=meta)
    return field(default_factory=default, metadata=meta)


def field_range(cls: type, name: str) -> Range | None:
    """The documented range of ``cls.name`` (None where it has none)."""
    for f in dataclasses.fields(cls):
        if f.name == name:
            return f.metadata.get(RANGE_KEY) or f.metadata.get(ITEM_RANGE_KEY)
    return None


def _numbers(value: Any) -> list[float]:
    if isinstance(value, dict):
        return [x for v in value.values() for x in _numbers(v)]
    if isinstance(value, (list, tuple)):
        return [x for v in value for x in _numbers(v)]
    return [value] if isinstance(value, (int, float)) and not isinstance(value, bool) else []


def check_ranges(obj: Any) -> None:
    """Raise :class:`ConfigError` for a numeric field of ``obj`` outside its range."""
    for f in dataclasses.fields(obj):
        value = getattr(obj, f.name)
        if value is None:
            continue
        unit = unit_of(f.name)
        rng = f.metadata.get(RANGE_KEY)
        if rng is not None and not isinstance(value, bool) and isinstance(value, (int, float)):
            _check(value, rng, unit, f.name)
        rng = f.metadata.get(ITEM_RANGE_KEY)
        if rng is not None:
            for v in _numbers(value):
                _check(v, rng, unit, f.name, item=True)


def _check(value: float, rng: Range, unit: str, name: str, item: bool = False) -> None:
    lead = "every value must be" if item else "must be"
    if not math.isfinite(value):
        raise ConfigError(f"{lead} a finite number in {rng.text(unit)}, got {value}", field=name)
    if not rng.contains(value):
        shown = str(value) if isinstance(value, int) else f"{value:g}"
        raise ConfigError(f"{lead} in {rng.text(unit)}, got {shown}", field=name)
