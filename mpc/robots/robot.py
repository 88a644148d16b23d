"""A robot loaded from its description: the edited MuJoCo model, the pinocchio model of
the same file, the feet as the planner groups them, and the checks that the description
fits the model (each failure a :class:`~mpc.errors.ConfigError` naming the field)."""

from __future__ import annotations

import functools
from collections.abc import Callable
from dataclasses import dataclass, replace
from pathlib import Path

import mujoco
import numpy as np
import pinocchio as pin

from mpc.errors import ConfigError
from mpc.multibody.legs import ContactFoot, LegLayout
from mpc.multibody.model import MultibodyRobot
from mpc.multibody.stance import standing_qpos
from mpc.pattern.footstep import FootSide
from mpc.robots.description import FootDescription, RobotDescription
from mpc.robots.mjcf import (
    FLOOR_GEOM,
    FOOT_SITE_PREFIX,
    FootFrame,
    add_foot_frames,
    add_foot_sites,
    contact_friction,
    floor_only_contacts,
    foot_frame,
    geom_label,
    match_joints,
    set_foot_contacts,
    set_friction_cone,
    torque_motors,
)
from mpc.robots.registry import load_description
from mpc.robots.source import model_files
from mpc.wbc.gains import TsidGains

SIDES: tuple[FootSide, FootSide] = ("left", "right")
# The feet-cover check lowers the standing robot this far into the floor: every foot and
# nothing else must then touch it. [m]
COVER_PROBE_M = 0.001
# Something that adds to a robot's scene before it is compiled (the terrain's blocks).
SceneEdit = Callable[[mujoco.MjSpec], None]


@dataclass(frozen=True)
class Robot:
    """One robot, ready for the MuJoCo backend and the whole-body controller."""

    description: RobotDescription
    description_file: Path
    mjcf_file: Path  # the robot's MJCF (pinocchio's source)
    scene_file: Path  # what MuJoCo loads
    feet: tuple[FootFrame, ...]  # left feet first
    layout: LegLayout
    _spec: mujoco.MjSpec

    @property
    def name(self) -> str:
        return self.description.name

    @property
    def gains(self) -> TsidGains:
        return self.description.wbc

    def mujoco_model(
        self, terrain: Callable[[mujoco.MjSpec], None] | None = None
    ) -> mujoco.MjModel:
        """A new MuJoCo model (the simulator changes its options and, for faults, masses);
        ``terrain`` adds the scene's terrain to a copy of the robot's scene first."""
        if terrain is None:
            return self._spec.compile()
        spec = self._spec.copy()
        terrain(spec)
        return spec.compile()

    def pinocchio_model(self) -> pin.Model:
        pm = pin.buildModelFromMJCF(str(self.mjcf_file))
        add_foot_frames(pm, self.feet)
        return pm

    def multibody(self, terrain: SceneEdit | None = None) -> MultibodyRobot:
        return MultibodyRobot(self.mujoco_model(terrain), self.pinocchio_model(), self.name)

    def posture_weights(self, joint_names: list[str]) -> np.ndarray:
        """Posture weight of each joint [-]: the last pattern that matches, else the
        gains' ``w_posture``."""
        return _per_joint(self.description.posture_weights, joint_names, self.gains.w_posture)

    def posture_adjustment(self, joint_names: list[str]) -> np.ndarray:
        """Posture offset of each joint per metre of upper-body shift to the left [rad/m]."""
        return _per_joint(self.description.posture_adjustment_rad_per_m, joint_names, 0.0)


def _per_joint(by_pattern: dict[str, float], joint_names: list[str], default: float) -> np.ndarray:
    """A value per joint: the last pattern that matches it, else ``default``."""
    out = np.full(len(joint_names), default)
    for pattern, value in by_pattern.items():
        for i, name in enumerate(joint_names):
            if match_joints(pattern, [name]):
                out[i] = value
    return out


def _fail(err: ConfigError, path: Path) -> ConfigError:
    return err.with_context(source=str(path))


def _contact_geoms(m: mujoco.MjModel, foot: FootDescription, field_name: str) -> tuple[int, ...]:
    body = m.body(foot.body).id
    if foot.geoms:
        ids = []
        for name in foot.geoms:
            gid = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_GEOM, name)
            if gid < 0 or m.geom_bodyid[gid] != body:
                on_body = [g for g in range(m.ngeom) if m.geom_bodyid[g] == body]
                named = [
                    n for g in on_body if (n := mujoco.mj_id2name(m, mujoco.mjtObj.mjOBJ_GEOM, g))
                ]
                unnamed = len(on_body) - len(named)
                raise ConfigError(
                    f"no geom {name!r} on body {foot.body!r} (its named geoms: "
                    f"{', '.join(named) or 'none'}"
                    + (f"; {unnamed} unnamed, which geoms cannot list" if unnamed else "")
                    + ")",
                    field=f"{field_name}.geoms",
                )
            ids.append(gid)
        return tuple(ids)
    ids = [
        g
        for g in range(m.ngeom)
        if m.geom_bodyid[g] == body and (m.geom_contype[g] or m.geom_conaffinity[g])
    ]
    if not ids:
        raise ConfigError(f"body {foot.body!r} has no colliding geom", field=field_name)
    return tuple(ids)


def _check_names(m: mujoco.MjModel, desc: RobotDescription) -> None:
    bodies = {m.body(b).name for b in range(m.nbody)}
    joints = [m.joint(j).name for j in range(m.njnt) if m.jnt_type[j] != mujoco.mjtJoint.mjJNT_FREE]

    def need_body(name: str, field_name: str) -> None:
        if name not in bodies:
            raise ConfigError(
                f"no body {name!r} in the model (bodies: {', '.join(sorted(bodies))})",
                field=field_name,
            )

    def need_joint(name: str, field_name: str) -> None:
        if name not in joints:
            raise ConfigError(
                f"no joint {name!r} in the model (joints: {', '.join(joints)})", field=field_name
            )

    need_body(desc.base_body, "base_body")
    if desc.pushed_body:
        need_body(desc.pushed_body, "pushed_body")
    for side in SIDES:
        for i, foot in enumerate(getattr(desc.feet, side)):
            where = f"feet.{side}[{i}]"
            need_body(foot.body, f"{where}.body")
            for name in ("hip_joint", "knee_joint"):
                if getattr(foot, name):
                    need_joint(getattr(foot, name), f"{where}.{name}")
    for name, angle in desc.standing_pose_rad.items():
        need_joint(name, f"standing_pose_rad.{name}")
        joint = m.joint(name).id
        lo, hi = (float(v) for v in m.jnt_range[joint])
        if m.jnt_limited[joint] and not lo <= angle <= hi:
            raise ConfigError(
                f"{angle:g} rad is outside joint {name!r}'s range [{lo:g}, {hi:g}] rad in the "
                "model",
                field=f"standing_pose_rad.{name}",
            )
    for section in ("posture_weights", "posture_adjustment_rad_per_m"):
        for pattern in getattr(desc, section):
            if not match_joints(pattern, joints):
                raise ConfigError(
                    f"matches no joint of the model (joints: {', '.join(joints)})",
                    field=f"{section}.{pattern}",
                )
    try:
        m.geom(FLOOR_GEOM)
    except KeyError:
        raise ConfigError(
            f"the MuJoCo model has no geom named {FLOOR_GEOM!r}: give a scene file that adds "
            "the floor",
            field="model.scene",
        ) from None


def _feet_frames(m: mujoco.MjModel, desc: RobotDescription) -> tuple[FootFrame, ...]:
    frames = []
    for side in SIDES:
        for i, foot in enumerate(getattr(desc.feet, side)):
            where = f"feet.{side}[{i}]"
            geoms = _contact_geoms(m, foot, where)
            frames.append(foot_frame(m, f"{FOOT_SITE_PREFIX}{side}_{i}", foot.body, geoms, where))
    point = [f.sole_half_m is None for f in frames]
    if any(point) and not all(point):
        raise ConfigError("feet must be all soles or all point feet", field="feet")
    if all(point):
        for side in SIDES:
            for i, foot in enumerate(getattr(desc.feet, side)):
                if not (foot.hip_joint and foot.knee_joint):
                    raise ConfigError(
                        "a point foot needs hip_joint and knee_joint (they bound its reach)",
                        field=f"feet.{side}[{i}]",
                    )
    return tuple(frames)


def _layout(desc: RobotDescription, frames: tuple[FootFrame, ...], m: mujoco.MjModel) -> LegLayout:
    """The layout, with each pair foot's offset read from the standing pose."""
    by_side: dict[FootSide, list[tuple[FootDescription, FootFrame]]] = {}
    k = 0
    for side in SIDES:
        group = getattr(desc.feet, side)
        by_side[side] = list(zip(group, frames[k : k + len(group)], strict=True))
        k += len(group)
    soles = [f.sole_half_m for f in frames if f.sole_half_m is not None]
    sole_half = (min(s[0] for s in soles), min(s[1] for s in soles)) if soles else None

    def feet(offsets: dict[str, tuple[float, float]]) -> dict[FootSide, tuple[ContactFoot, ...]]:
        return {
            side: tuple(
                ContactFoot(
                    fr.site, fr.geoms, offsets.get(fr.site, (0.0, 0.0)), fd.hip_joint, fd.knee_joint
                )
                for fd, fr in pairs
            )
            for side, pairs in by_side.items()
        }

    layout = LegLayout(
        model=desc.name,
        feet=feet({}),
        sole_half_m=sole_half,
        pushed_body=desc.pushed_body or desc.base_body,
        base_frame=desc.base_body,
        standing_joints_rad=dict(desc.standing_pose_rad),
        virtual_foot_m=desc.virtual_foot_m,
    )
    d = mujoco.MjData(m)
    d.qpos[:] = standing_qpos(m, None, None, layout)
    mujoco.mj_forward(m, d)
    offsets = {}
    for side in SIDES:
        group = layout.feet[side]
        pts = np.array([d.site_xpos[m.site(f.site).id][:2] for f in group])
        centre = pts.mean(axis=0)
        for f, p in zip(group, pts, strict=True):
            offsets[f.site] = (float(p[0] - centre[0]), float(p[1] - centre[1]))
    layout = replace(layout, feet=feet(offsets))
    layout.validate()
    return layout


def _check_feet_cover_the_ground(m: mujoco.MjModel, layout: LegLayout) -> None:
    """At the standing pose, lowered by ``COVER_PROBE_M`` into the floor, every foot
    touches it and no other geom does (``m``: every robot geom collides with the floor)."""
    d = mujoco.MjData(m)
    d.qpos[:] = standing_qpos(m, None, None, layout)
    d.qpos[2] -= COVER_PROBE_M
    mujoco.mj_forward(m, d)
    floor = m.geom(FLOOR_GEOM).id
    touching = set()
    for g1, g2 in d.contact.geom[: d.ncon]:
        other = int(g2) if g1 == floor else int(g1) if g2 == floor else None
        if other is not None:
            touching.add(other)
    strays = sorted(touching - layout.foot_geoms)
    if strays:
        names = ", ".join(geom_label(m, g) for g in strays)
        raise ConfigError(
            f"{names} touches the floor at the standing pose but belongs to no foot: list "
            "it as a foot, or change the standing pose",
            field="feet",
        )
    off = [f for f in layout.all_feet if not touching & set(f.geoms)]
    if off:
        # How much higher than the lowest foot each foot's frame stands (a sole's centre,
        # a sphere's centre: alike feet compare exactly). [m]
        heights = {f.site: float(d.site_xpos[m.site(f.site).id][2]) for f in layout.all_feet}
        lowest = min(heights.values())

        def above_m(f) -> float:
            return heights[f.site] - lowest

        def field_of(f) -> str:  # the description's own name for the foot
            side, index = f.site.removeprefix(FOOT_SITE_PREFIX).rsplit("_", 1)
            return f"feet.{side}[{index}]"

        def entry(f) -> str:
            return f"{field_of(f)} (geom {geom_label(m, f.geoms[0])})"

        on = [entry(f) for f in layout.all_feet if f not in off]
        raise ConfigError(
            "at the standing pose "
            + ", ".join(f"{entry(f)} is {100 * above_m(f):.1f} cm higher" for f in off)
            + " than the lowest foot"
            + (
                f", and only {', '.join(on)} touch{'es' if len(on) == 1 else ''} the floor"
                if on
                else ""
            )
            + ": standing_pose_rad must put every foot on the floor, and the feet's geoms "
            "must be the robot's lowest points",
            field=field_of(off[0]),
        )


def _check_wbc_friction(m: mujoco.MjModel, layout: LegLayout, friction: float) -> None:
    """The whole-body QP's friction pyramid lies inside every foot's contact with the
    floor: a QP that counts on more friction than the floor gives plans forces the feet
    cannot get, and the stance foot slides (G1's soles have 0.6 against the QP's default
    0.7; its stance foot turned about 0.2 rad in yaw in every stance of the unpushed walk)."""
    floor = m.geom(FLOOR_GEOM).id
    for g in sorted(layout.foot_geoms):
        mu = contact_friction(m, g, floor)
        if friction > mu:
            raise ConfigError(
                f"{friction:g} is more than the friction of {geom_label(m, g)} on the floor, "
                f"{mu:g} (the model's geom friction): set wbc.friction to at most {mu:g}",
                field="wbc.friction",
            )


@functools.cache
def load_robot(name_or_path: str) -> Robot:
    """The robot a registered name or a description file describes (loaded once per
    process); raises ConfigError naming the description's file and field."""
    desc, path = load_description(name_or_path)
    try:
        mjcf, scene = model_files(desc.model, path)
        try:
            spec = mujoco.MjSpec.from_file(str(scene))
            m0 = spec.compile()
        except (ValueError, mujoco.FatalError) as err:
            raise ConfigError(f"MuJoCo cannot load {scene}: {err}", field="model.file") from None
        _check_names(m0, desc)
        frames = _feet_frames(m0, desc)
        torque_motors(spec, desc.torque_limits_nm)
        foot_geoms = frozenset(g for f in frames for g in f.geoms)
        contact = desc.feet.contact
        set_foot_contacts(spec, foot_geoms, contact.condim, contact.solimp, contact.solref)
        set_friction_cone(spec, contact.cone, contact.impratio)
        add_foot_sites(spec, frames)
        probe = spec.copy()
        floor_only_contacts(probe)  # every robot geom touches the floor, for the check
        m = probe.compile()
        layout = _layout(desc, frames, m)
        _check_feet_cover_the_ground(m, layout)
        _check_wbc_friction(m, layout, desc.wbc.friction)
        if desc.floor_contact == "feet":
            floor_only_contacts(spec, foot_geoms)
        elif not desc.self_collisions:
            floor_only_contacts(spec)
    except ConfigError as err:
        raise _fail(err, path) from None
    return Robot(desc, path, mjcf, scene, frames, layout, spec)
