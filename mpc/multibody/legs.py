"""Which of a robot's feet act as the planner's two feet: robot configuration, not planner code.

The footstep planner and the controller know two feet, ``left`` and ``right``. A biped's
are its soles. A trotting quadruped's are its diagonal pairs (patent claims 10, 11, 20):
the planner's ``left`` foot is the front-left and rear-right legs, its ``right`` foot the
front-right and rear-left legs; a planner footstep is the pair's midpoint (a *virtual
foot*) and each leg's foot sits at a fixed offset from it in the footstep's frame.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from mpc.errors import MpcError
from mpc.geometry.frames import Vec2, rotate
from mpc.pattern.footstep import FootSide


@dataclass(frozen=True)
class ContactFoot:
    """One foot of the multibody model, as the model names it."""

    site: str  # frame of the sole centre (flat foot) or the foot sphere's centre (point foot)
    geom: str  # its collision geom: the only geoms allowed to touch the floor
    touch_sensor: str  # touch sensor around it
    offset_foot: Vec2 = (0.0, 0.0)  # from the planner footstep's centre, footstep frame [m]
    # A point foot's leg, for its reach: the hip joint whose anchor the foot swings about,
    # and the knee, whose straightest allowed angle sets the leg's length ("": a sole).
    hip_joint: str = ""
    knee_joint: str = ""


@dataclass(frozen=True)
class LegLayout:
    """The model's feet grouped into the planner's two feet, and what else the backend
    needs to know about the model."""

    model: str  # file name in models/ without .xml
    feet: dict[FootSide, tuple[ContactFoot, ...]]
    # Flat soles: half length and width of each sole [m]; None: point feet.
    sole_half_m: tuple[float, float] | None
    pushed_body: str  # pushes act on this body (torso or trunk)
    base_frame: str  # the frame held upright and whose height is watched for falls
    standing_joints_rad: dict[str, float]  # the initial stance; other joints at 0 [rad]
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

    def foot_positions_world(
        self, side: FootSide, pos_world: Vec2, heading_rad: float
    ) -> list[Vec2]:
        """Where each model foot of ``side`` goes for a planner footstep [m, world]."""
        out = []
        for f in self.feet[side]:
            dx, dy = rotate(f.offset_foot, heading_rad)
            out.append((pos_world[0] + dx, pos_world[1] + dy))
        return out


def _same_on_every_leg(prefixes: tuple[str, ...], angles_rad: dict[str, float]) -> dict[str, float]:
    """``{f"{leg}_{joint}": angle}`` for every leg prefix [rad]."""
    return {f"{leg}_{joint}": a for leg in prefixes for joint, a in angles_rad.items()}


# Biped knee bend of the initial stance: hip pitch -a, knee 2a, ankle pitch -a. [rad]
BIPED_KNEE_HALF_BEND_RAD = 0.5
# Quadruped stance: hip pitch +a, knee -2a (knees point backward, feet under the hips). [rad]
QUADRUPED_KNEE_HALF_BEND_RAD = 0.8
# Quadruped foot positions from the trunk centre at the stance (hips at x +-0.19 m,
# y +-0.05 m, abduction offset 0.06 m). [m]
QUADRUPED_FOOT_X_M = 0.19
QUADRUPED_FOOT_Y_M = 0.11

BIPED = LegLayout(
    model="biped",
    feet={
        "left": (ContactFoot("l_sole", "l_sole", "l_touch"),),
        "right": (ContactFoot("r_sole", "r_sole", "r_touch"),),
    },
    sole_half_m=(0.11, 0.05),
    pushed_body="torso",
    base_frame="pelvis",
    standing_joints_rad=_same_on_every_leg(
        ("l", "r"),
        {
            "hip_pitch": -BIPED_KNEE_HALF_BEND_RAD,
            "knee": 2.0 * BIPED_KNEE_HALF_BEND_RAD,
            "ankle_pitch": -BIPED_KNEE_HALF_BEND_RAD,
        },
    ),
)

_QX, _QY = QUADRUPED_FOOT_X_M, QUADRUPED_FOOT_Y_M
QUADRUPED = LegLayout(
    model="quadruped",
    feet={
        "left": (
            ContactFoot("fl_foot", "fl_foot", "fl_touch", (_QX, _QY), "fl_hip_pitch", "fl_knee"),
            ContactFoot("rr_foot", "rr_foot", "rr_touch", (-_QX, -_QY), "rr_hip_pitch", "rr_knee"),
        ),
        "right": (
            ContactFoot("fr_foot", "fr_foot", "fr_touch", (_QX, -_QY), "fr_hip_pitch", "fr_knee"),
            ContactFoot("rl_foot", "rl_foot", "rl_touch", (-_QX, _QY), "rl_hip_pitch", "rl_knee"),
        ),
    },
    sole_half_m=None,
    pushed_body="trunk",
    base_frame="trunk",
    standing_joints_rad=_same_on_every_leg(
        ("fl", "fr", "rl", "rr"),
        {"hip_pitch": QUADRUPED_KNEE_HALF_BEND_RAD, "knee": -2.0 * QUADRUPED_KNEE_HALF_BEND_RAD},
    ),
)

LAYOUTS: dict[str, LegLayout] = {lay.model: lay for lay in (BIPED, QUADRUPED)}


def leg_layout(model: str) -> LegLayout:
    """The leg layout of a shipped model; the error lists the models there are."""
    if model not in LAYOUTS:
        raise MpcError(f"unknown robot model {model!r}; available: {', '.join(LAYOUTS)}")
    layout = LAYOUTS[model]
    layout.validate()
    return layout
