"""Which of a robot's feet act as the planner's two feet, as the simulator uses them.

The footstep planner and the controller know two feet, ``left`` and ``right``. A biped's
are its soles. A trotting quadruped's are its diagonal pairs (patent claims 10, 11, 20):
the planner's ``left`` foot is the front-left and rear-right legs, its ``right`` foot the
front-right and rear-left legs; a planner footstep is the pair's midpoint (a *virtual
foot*) and each leg's foot sits at a fixed offset from it in the footstep's frame.

A layout is built from a robot description and its model (:mod:`mpc.robots.robot`);
nothing here is specific to one robot.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from mpc.errors import MpcError
from mpc.geometry.frames import Vec2, rotate
from mpc.pattern.footstep import FootSide


@dataclass(frozen=True)
class ContactFoot:
    """One foot of the multibody model."""

    site: str  # frame of the sole centre (flat foot) or the foot sphere's centre (point foot)
    geoms: tuple[int, ...]  # its contact geoms: the only geoms allowed to touch the floor
    offset_foot: Vec2 = (0.0, 0.0)  # from the planner footstep's centre, footstep frame [m]
    # A point foot's leg, for its reach: the hip joint whose anchor the foot swings about,
    # and the knee, whose straightest allowed angle sets the leg's length ("": a sole).
    hip_joint: str = ""
    knee_joint: str = ""


@dataclass(frozen=True)
class LegLayout:
    """The model's feet grouped into the planner's two feet, and what else the backend
    needs to know about the model."""

    model: str  # the robot's name
    feet: dict[FootSide, tuple[ContactFoot, ...]]
    # Flat soles: half length and width of each sole [m]; None: point feet.
    sole_half_m: tuple[float, float] | None
    pushed_body: str  # pushes act on this body (torso or trunk)
    base_frame: str  # the frame held upright and whose height is watched for falls
    standing_joints_rad: dict[str, float]  # the initial stance; other joints at qpos0 [rad]
    # Size of the planner's foot (the CoP box) for point feet: a pair's CoP can only move
    # on the segment between its feet, so the planner gets a small square. [m]
    virtual_foot_m: float = 0.02

    def validate(self) -> None:
        if set(self.feet) != {"left", "right"} or not all(self.feet.values()):
            raise MpcError(f"{self.model}: feet must group model feet into 'left' and 'right'")
        for side, group in self.feet.items():
            cx = sum(f.offset_foot[0] for f in group) / len(group)
            cy = sum(f.offset_foot[1] for f in group) / len(group)
            if math.hypot(cx, cy) > 1e-9:
                raise MpcError(
                    f"{self.model}: the offsets of the {side} feet must average to zero "
                    f"(the planner's footstep is their midpoint), got ({cx:.3f}, {cy:.3f}) m"
                )

    @property
    def point_feet(self) -> bool:
        return self.sole_half_m is None

    @property
    def all_feet(self) -> tuple[ContactFoot, ...]:
        return self.feet["left"] + self.feet["right"]

    @property
    def foot_geoms(self) -> frozenset[int]:
        """Every geom a foot touches the floor with."""
        return frozenset(g for f in self.all_feet for g in f.geoms)

    def foot_positions_world(
        self, side: FootSide, pos_world: Vec2, heading_rad: float
    ) -> list[Vec2]:
        """Where each model foot of ``side`` goes for a planner footstep [m, world]."""
        out = []
        for f in self.feet[side]:
            dx, dy = rotate(f.offset_foot, heading_rad)
            out.append((pos_world[0] + dx, pos_world[1] + dy))
        return out
