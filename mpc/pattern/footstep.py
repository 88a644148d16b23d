"""A footstep of the plan: where a foot goes, its heading, and its target CoP."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

from mpc.geometry.frames import Vec2, from_frame

FootSide = Literal["left", "right"]


def other_side(side: FootSide) -> FootSide:
    return "right" if side == "left" else "left"


def side_sign(side: FootSide) -> float:
    """+1 for the left foot (it lies at +y of the body), -1 for the right."""
    return 1.0 if side == "left" else -1.0


# Read-only by convention, not frozen (several are built every tick, and a frozen
# dataclass's __init__ takes about 6x as long); hashable on its fields as before.
@dataclass(slots=True, unsafe_hash=True)
class Footstep:
    """One footstep.

    Attributes:
        pos_world: foot centre (the ankle's ground projection) [m, world].
        heading_rad: foot yaw [rad, world].
        side: which foot.
        cop_offset_foot: target CoP relative to the foot centre [m, foot frame].
        stance_s: nominal stance duration on this foot, i.e. the swing period of the
            step that follows its touchdown [s].
        is_stop: the last footstep of a walk: the robot comes to rest after it.
        height_m: the sole's height above the ground (the foothold it stands on) [m].
    """

    pos_world: Vec2
    heading_rad: float
    side: FootSide
    cop_offset_foot: Vec2 = (0.0, 0.0)
    stance_s: float = 0.5
    is_stop: bool = False
    height_m: float = 0.0

    @property
    def cop_world(self) -> Vec2:
        """Target CoP [m, world]."""
        return from_frame(self.cop_offset_foot, self.pos_world, self.heading_rad)

    def moved_to(self, pos_world: Vec2, height_m: float | None = None) -> Footstep:
        """The same footstep (heading, CoP offset, timing) at another position (and
        height, when given)."""
        # Built directly: dataclasses.replace costs 4x as much, and this runs every tick.
        return Footstep(
            (float(pos_world[0]), float(pos_world[1])),
            self.heading_rad,
            self.side,
            self.cop_offset_foot,
            self.stance_s,
            self.is_stop,
            self.height_m if height_m is None else float(height_m),
        )
