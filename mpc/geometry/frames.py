"""2D frame transforms on ``(x, y)`` tuples of floats.

The hot control loop works on plain floats (a numpy call on a 2-vector costs
about a microsecond, the whole tick budget is a few tens), so these helpers take
and return tuples.
"""

from __future__ import annotations

import math

Vec2 = tuple[float, float]
# A quantity that does not exist (no threshold while standing) or was not measured.
NAN2: Vec2 = (math.nan, math.nan)


def rotate(v: Vec2, angle_rad: float) -> Vec2:
    """Rotate ``v`` by ``angle_rad`` (counter-clockwise about +z)."""
    c, s = math.cos(angle_rad), math.sin(angle_rad)
    return (c * v[0] - s * v[1], s * v[0] + c * v[1])


def from_frame(v_frame: Vec2, origin_world: Vec2, heading_rad: float) -> Vec2:
    """Map a point from a frame at ``origin_world`` with yaw ``heading_rad`` to world."""
    r = rotate(v_frame, heading_rad)
    return (origin_world[0] + r[0], origin_world[1] + r[1])


def to_frame(p_world: Vec2, origin_world: Vec2, heading_rad: float) -> Vec2:
    """Map a world point into the frame at ``origin_world`` with yaw ``heading_rad``."""
    d = (p_world[0] - origin_world[0], p_world[1] - origin_world[1])
    return rotate(d, -heading_rad)


def wrap_angle(angle_rad: float) -> float:
    """Wrap an angle to [-pi, pi)."""
    return (angle_rad + math.pi) % (2.0 * math.pi) - math.pi


def circular_mean(angles_rad: list[float]) -> float:
    """Mean direction of headings [rad] (no jump at +-pi)."""
    return math.atan2(sum(math.sin(a) for a in angles_rad), sum(math.cos(a) for a in angles_rad))
