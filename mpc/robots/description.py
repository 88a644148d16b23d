"""A robot description: what the controller needs to know about a robot and cannot read
from its model file.

One YAML file per robot (``mpc/robots/*.yaml`` for the registered ones, or a file of the
user's, see docs/robots.md). Everything derivable (mass, CoM height, leg length, foot size
and frames, reach of point-foot legs, where the pair feet sit) is read from the model by
:mod:`mpc.robots.robot` and checked there; a description holds only the choices: which
bodies are feet and how they pair into the planner's two feet, the standing pose, which
joints posture holds and how firmly, torque limits where the model has none, and the
whole-body gains.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Literal

from mpc.config.ranges import bounded, check_ranges
from mpc.errors import ConfigError
from mpc.robots.sensors import SensorsDescription
from mpc.wbc.gains import TsidGains

FloorContact = Literal["all", "feet"]
FLOOR_CONTACTS: tuple[str, ...] = ("all", "feet")
# MuJoCo friction cones a description may ask for ("": the model's).
FrictionCone = Literal["", "pyramidal", "elliptic"]
# Largest impratio accepted (MuJoCo's own examples go to 100; this catches a typo). [-]
MAX_IMPRATIO = 1000.0

# Largest early-landing speed a description may give (a typo guard: a foot hitting the
# floor at several m/s). [m/s]
MAX_LANDING_SPEED_MPS = 3.0
# Whole-body control rates a description may ask for (below, a leg's torques would be
# held for tens of milliseconds; above, faster than MuJoCo's usual 1 ms step). [Hz]
MIN_WBC_RATE_HZ = 100.0
MAX_WBC_RATE_HZ = 1000.0
# Largest posture weight a joint may be given (a typo guard). [-]
MAX_POSTURE_WEIGHT = 1e6
# Largest torque limit a description may give. [N m]
MAX_TORQUE_NM = 1e4


def _need(value: str, name: str, what: str) -> None:
    if not value:
        raise ConfigError(f"is required: {what}", field=name)


@dataclass
class ModelSource:
    """Where the MJCF model comes from: a file shipped in an installed package, or a file
    on disk."""

    # The robot's MJCF: a path inside ``package``, or a path relative to the description
    # file (absolute paths allowed) when ``package`` is empty.
    file: str = ""
    # Importable package that ships ``file`` (installed from PyPI); "" for a file on disk.
    package: str = ""
    # MuJoCo scene beside ``file`` that includes it and adds a plane named ``floor`` (and
    # lights); "" when the robot file has its own floor. Pinocchio always reads ``file``.
    scene: str = ""

    def validate(self) -> None:
        _need(self.file, "file", "the robot's MJCF file")


@dataclass
class FootDescription:
    """One foot of the model: a body and the geoms it touches the ground with."""

    body: str = ""  # the foot's body in the model
    # Its contact geoms, by name ([]: every geom of the body that collides). Boxes (a
    # sole: their bottom face) or spheres (several: the rectangle through their lowest
    # points is the sole; one: a point foot at its centre).
    geoms: list[str] = field(default_factory=list)
    # Point feet only: the joint the leg swings about (its anchor is the hip) and the knee
    # (its straightest allowed angle sets the leg's length); they bound the pair's reach.
    hip_joint: str = ""
    knee_joint: str = ""

    def validate(self) -> None:
        _need(self.body, "body", "the foot's body in the model")


@dataclass
class FootContactDescription:
    """MuJoCo contact settings the feet get instead of the model's (empty: the model's)."""

    # Contact dimensionality: 3 (a point contact with friction, as the whole-body QP
    # models it), 4, or 6 (adds torsional and rolling friction); 0: the model's.
    condim: int = 0
    solimp: list[float] = field(default_factory=list)  # MuJoCo solimp, 3 or 5 numbers
    solref: list[float] = field(default_factory=list)  # MuJoCo solref [s, -] or [-, -]
    # The friction cone of every contact (a model option): "pyramidal", "elliptic", or ""
    # for the model's. MuJoCo's pyramidal cone at impratio 1 lets a loaded sole slide.
    cone: FrictionCone = ""
    # MuJoCo's ratio of frictional to normal constraint impedance (> 1 makes friction
    # harder, so loaded feet slip less); 0: the model's. [-]
    impratio: float = bounded(0.0, 0.0, MAX_IMPRATIO)

    def validate(self) -> None:
        check_ranges(self)
        if self.condim not in (0, 1, 3, 4, 6):
            raise ConfigError(
                f"must be 0 (the model's), 1, 3, 4 or 6, got {self.condim}", field="condim"
            )
        if self.solimp and len(self.solimp) not in (3, 5):
            raise ConfigError("must be 3 or 5 numbers (MuJoCo's solimp)", field="solimp")
        if self.solref and len(self.solref) != 2:
            raise ConfigError("must be 2 numbers (MuJoCo's solref)", field="solref")


@dataclass
class FeetDescription:
    """The model's feet grouped into the planner's two feet: a biped's soles, or a
    trotting quadruped's diagonal pairs (left: front-left and rear-right legs)."""

    left: list[FootDescription] = field(default_factory=list)
    right: list[FootDescription] = field(default_factory=list)
    contact: FootContactDescription = field(default_factory=FootContactDescription)

    def validate(self) -> None:
        try:
            self.contact.validate()
        except ConfigError as err:
            raise err.with_context(field_prefix="contact") from None
        for side in ("left", "right"):
            group = getattr(self, side)
            if not group:
                raise ConfigError("must list at least one foot", field=side)
            if len(group) != len(self.left) or len(group) > 2:
                raise ConfigError(
                    "left and right must each hold one foot (a biped) or two (a trot's "
                    f"diagonal pair), got {len(self.left)} and {len(self.right)}",
                    field=side,
                )
            for i, foot in enumerate(group):
                try:
                    foot.validate()
                except ConfigError as err:
                    raise err.with_context(field_prefix=f"{side}[{i}]") from None


@dataclass
class RobotDescription:
    """Everything about one robot that its model does not say (units in the names)."""

    name: str = ""  # short name, used in run directory names and messages
    summary: str = ""  # one line: what the robot is
    license: str = ""  # the model's license, and where its LICENSE file is
    model: ModelSource = field(default_factory=ModelSource)
    feet: FeetDescription = field(default_factory=FeetDescription)
    base_body: str = ""  # the floating base: held upright, its height watched for falls
    pushed_body: str = ""  # scripted pushes act on this body ("": the base)
    # The initial stance: joint name -> angle; joints not named start at the model's
    # qpos0 (0 for hinges). [rad]
    standing_pose_rad: dict[str, float] = field(default_factory=dict)
    # Posture task weight per joint, by name or shell pattern (``*shoulder*``); joints no
    # pattern matches get ``wbc.w_posture``. Large weights hold arms and waist. [-]
    posture_weights: dict[str, float] = field(default_factory=dict)
    # Torque limit per joint, by name or pattern; a joint no pattern matches takes its
    # model limit (a motor's control range, else the joint's actuator force range). [N m]
    torque_limits_nm: dict[str, float] = field(default_factory=dict)
    wbc: TsidGains = field(default_factory=TsidGains)
    # The IMU's place and noise, the encoders' (mpc/robots/sensors.py)
    sensors: SensorsDescription = field(default_factory=SensorsDescription)
    # The whole-body QP adds the model's joint damping torques (D qdot) to what it asks of
    # the motors: needed where damping is a large share of the torque (Go1: 2 N m s/rad on
    # 23.7 N m motors). Our own robots (0.5 and 0.1 N m s/rad) leave it off, as tuned.
    compensate_joint_damping: bool = False
    # Posture adjustment (patent [0098]): joint name or pattern -> posture offset per metre
    # of requested upper-body shift to the base's left [rad/m] (e.g. both shoulder rolls
    # out to the left, the waist rolled left); {}: the robot has no such posture.
    posture_adjustment_rad_per_m: dict[str, float] = field(default_factory=dict)
    # False: robot geoms touch only the floor (contype 0, conaffinity 1; the floor contype
    # 1, conaffinity 0), so any non-foot contact is a fall and no link collides with another.
    self_collisions: bool = False
    # Which geoms touch the floor: "all" (any contact but a foot's is a fall), or "feet"
    # only (as MuJoCo Playground's feet-only models; for legs whose collision meshes reach
    # the ground beside the foot sphere: a fall is then the base's height alone).
    floor_contact: FloorContact = "all"
    # The commanded CoP stays this far inside a sole's edges: the CoP needs room to
    # balance the swing leg's angular momentum, or the whole-body QP must give up the CoM
    # (1.5 cm was tuned on the biped's 10 cm wide soles) [m]
    cop_margin_m: float = bounded(0.015, 0.0, 0.1)
    # A swing foot told to touch down while still well above its hover height (an early
    # touchdown, as after a push) comes down at this speed; 0: at the swing's usual 0.15
    # (docs/robots.md) [m/s]
    early_landing_speed_mps: float = bounded(0.0, 0.0, MAX_LANDING_SPEED_MPS)
    # How often the whole-body QP runs (rounded to a divisor of the physics rate; the
    # torques are held in between): its solve is most of a MuJoCo tick's time [Hz]
    wbc_rate_hz: float = bounded(500.0, MIN_WBC_RATE_HZ, MAX_WBC_RATE_HZ)
    # Point feet: side of the planner's small square foot (its CoP box) [m]
    virtual_foot_m: float = bounded(0.02, 0.001, 0.2)

    def validate(self) -> None:
        check_ranges(self)
        _need(self.name, "name", "a short name for the robot")
        _need(self.base_body, "base_body", "the floating base body")
        for name, part in (
            ("model", self.model),
            ("feet", self.feet),
            ("wbc", self.wbc),
            ("sensors", self.sensors),
        ):
            try:
                part.validate()
            except ConfigError as err:
                raise err.with_context(field_prefix=name) from None
        for joint, w in self.posture_weights.items():
            if not 0.0 <= w <= MAX_POSTURE_WEIGHT:
                raise ConfigError(
                    f"must be in [0, {MAX_POSTURE_WEIGHT:g}], got {w:g}",
                    field=f"posture_weights.{joint}",
                )
        for joint, tau in self.torque_limits_nm.items():
            if not 0.0 < tau <= MAX_TORQUE_NM:
                raise ConfigError(
                    f"must be in (0, {MAX_TORQUE_NM:g}] N m, got {tau:g}",
                    field=f"torque_limits_nm.{joint}",
                )
