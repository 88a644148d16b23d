"""Edits that make a public MJCF model one the whole-body controller can drive, applied to
the loaded model (``mujoco.MjSpec``), never to its file:

- every actuator becomes a torque motor (gain 1, no bias) limited to the joint's torque;
- each foot gets a site at its sole centre (a flat foot) or its sphere's centre (a point
  foot), mirrored as a frame in pinocchio;
- without self-collisions, robot geoms touch only the floor, so any contact but a foot's
  is a fall.
"""

from __future__ import annotations

import fnmatch
from dataclasses import dataclass

import mujoco
import numpy as np
import pinocchio as pin

from mpc.errors import ConfigError

# Name prefix of the sites (MuJoCo) and frames (pinocchio) mpc adds at the feet.
FOOT_SITE_PREFIX = "mpc_foot_"
FOOT_SITE_SIZE_M = 0.005  # drawn size of an added foot site [m]
FLOOR_GEOM = "floor"  # the ground plane's geom name in every scene


@dataclass(frozen=True)
class FootFrame:
    """A foot's frame, derived from its contact geoms (body frame)."""

    site: str  # name of the site / pinocchio frame mpc adds
    body: str
    pos_body_m: tuple[float, float, float]  # sole centre, or the point foot's centre [m]
    geoms: tuple[int, ...]  # the contact geoms' ids
    sole_half_m: tuple[float, float] | None  # half length and width [m]; None: point foot


def geom_label(m: mujoco.MjModel, gid: int) -> str:
    """A geom's name, or its body's for an unnamed one (public models name few geoms)."""
    name = mujoco.mj_id2name(m, mujoco.mjtObj.mjOBJ_GEOM, gid)
    return name or f"a geom of {m.body(int(m.geom_bodyid[gid])).name}"


def match_joints(pattern: str, joints: list[str]) -> list[str]:
    """The joint names a name or shell pattern selects."""
    return [j for j in joints if fnmatch.fnmatchcase(j, pattern)]


def torque_motors(spec: mujoco.MjSpec, limits_nm: dict[str, float]) -> None:
    """Every joint actuator of ``spec`` as a torque motor with the joint's limit.

    ``limits_nm``: per joint (name or pattern) [N m]; otherwise a motor keeps its control
    range and a servo takes its force range, else the joint's actuator force range.
    Raises ConfigError naming a joint that has no limit.
    """
    joints = [j.name for j in spec.joints]
    given: dict[str, float] = {}
    for pattern, tau in limits_nm.items():
        names = match_joints(pattern, joints)
        if not names:
            raise ConfigError(
                f"matches no joint of the model (joints: {', '.join(joints)})",
                field=f"torque_limits_nm.{pattern}",
            )
        given.update(dict.fromkeys(names, tau))
    for act in spec.actuators:
        if act.trntype != mujoco.mjtTrn.mjTRN_JOINT:
            continue
        joint = spec.joint(act.target)
        is_motor = (
            act.gaintype == mujoco.mjtGain.mjGAIN_FIXED
            and act.biastype == mujoco.mjtBias.mjBIAS_NONE
            and act.gainprm[0] == 1.0
        )
        if act.target in given:
            tau = given[act.target]
        elif (
            is_motor
            and act.ctrllimited != mujoco.mjtLimited.mjLIMITED_FALSE
            and act.ctrlrange[1] > act.ctrlrange[0]
        ):
            tau = float(max(abs(act.ctrlrange[0]), abs(act.ctrlrange[1])))
        elif (
            act.forcelimited != mujoco.mjtLimited.mjLIMITED_FALSE
            and act.forcerange[1] > act.forcerange[0]
        ):
            tau = float(max(abs(act.forcerange[0]), abs(act.forcerange[1])))
        elif joint.actfrcrange[1] > joint.actfrcrange[0]:
            tau = float(max(abs(joint.actfrcrange[0]), abs(joint.actfrcrange[1])))
        else:
            raise ConfigError(
                f"joint {act.target!r} has no torque limit in the model; give one",
                field=f"torque_limits_nm.{act.target}",
            )
        act.set_to_motor()
        act.inheritrange = 0.0
        act.gear[:] = 0.0
        act.gear[0] = 1.0
        act.ctrllimited = mujoco.mjtLimited.mjLIMITED_TRUE
        act.ctrlrange[:] = (-tau, tau)
        act.forcelimited = mujoco.mjtLimited.mjLIMITED_FALSE


def floor_only_contacts(spec: mujoco.MjSpec, only_geoms: frozenset[int] | None = None) -> None:
    """Robot geoms collide with the floor and nothing else; with ``only_geoms`` (geom ids
    of the compiled model, which numbers ``spec.geoms`` in order), only those touch it."""
    floor = spec.geom(FLOOR_GEOM)
    for gid, geom in enumerate(spec.geoms):
        if geom.parent.name == "world" or not (geom.contype or geom.conaffinity):
            continue
        keep = only_geoms is None or gid in only_geoms
        geom.contype, geom.conaffinity = 0, (1 if keep else 0)
    floor.contype, floor.conaffinity = 1, 0


def set_foot_contacts(
    spec: mujoco.MjSpec,
    geoms: frozenset[int],
    condim: int,
    solimp: list[float],
    solref: list[float],
) -> None:
    """The feet's contact settings (geom ids of the compiled model, ``spec.geoms`` order);
    a 0 or an empty list keeps the model's."""
    for gid, geom in enumerate(spec.geoms):
        if gid not in geoms:
            continue
        if condim:
            geom.condim = condim
        if solimp:
            geom.solimp[: len(solimp)] = solimp
        if solref:
            geom.solref[:] = solref


def contact_friction(m: mujoco.MjModel, geom_a: int, geom_b: int) -> float:
    """Sliding friction MuJoCo gives a contact between two geoms: the higher-priority geom's,
    or the larger of the two at equal priority (MuJoCo's mixing rule). [-]"""
    pa, pb = int(m.geom_priority[geom_a]), int(m.geom_priority[geom_b])
    fa, fb = float(m.geom_friction[geom_a][0]), float(m.geom_friction[geom_b][0])
    if pa != pb:
        return fa if pa > pb else fb
    return max(fa, fb)


def set_friction_cone(spec: mujoco.MjSpec, cone: str, impratio: float) -> None:
    """The model's friction cone ("pyramidal" or "elliptic"; "" keeps it) and impratio (0
    keeps it)."""
    if cone:
        spec.option.cone = getattr(mujoco.mjtCone, f"mjCONE_{cone.upper()}")
    if impratio:
        spec.option.impratio = impratio


def add_foot_sites(spec: mujoco.MjSpec, feet: tuple[FootFrame, ...]) -> None:
    for foot in feet:
        spec.body(foot.body).add_site(
            name=foot.site,
            pos=list(foot.pos_body_m),
            size=[FOOT_SITE_SIZE_M] * 3,
            group=5,
        )


def add_foot_frames(pm: pin.Model, feet: tuple[FootFrame, ...]) -> None:
    """The feet's sites as pinocchio frames (placement relative to the foot's body)."""
    for foot in feet:
        body = pm.frames[pm.getFrameId(foot.body)]
        placement = body.placement * pin.SE3(np.eye(3), np.array(foot.pos_body_m))
        pm.addFrame(
            pin.Frame(
                foot.site,
                body.parentJoint,
                pm.getFrameId(foot.body),
                placement,
                pin.FrameType.OP_FRAME,
            )
        )


def foot_frame(
    m: mujoco.MjModel, site: str, body: str, geoms: tuple[int, ...], field_name: str
) -> FootFrame:
    """A foot's frame from its contact geoms in model ``m``: one sphere is a point foot;
    axis-aligned boxes and spheres make a sole, the rectangle inside their lowest points
    (a box's bottom face; four corner spheres' lowest points)."""
    types = [int(m.geom_type[g]) for g in geoms]
    if len(geoms) == 1 and types[0] == mujoco.mjtGeom.mjGEOM_SPHERE:
        pos = m.geom_pos[geoms[0]]
        return FootFrame(site, body, (float(pos[0]), float(pos[1]), float(pos[2])), geoms, None)
    points = []
    for g, kind in zip(geoms, types, strict=True):
        name = geom_label(m, g)
        if kind not in (mujoco.mjtGeom.mjGEOM_BOX, mujoco.mjtGeom.mjGEOM_SPHERE):
            raise ConfigError(
                f"contact geom {name} is a {mujoco.mjtGeom(kind).name}: only sphere feet (a "
                "point foot) and box or corner-sphere soles are supported, not meshes or "
                "capsules; list a foot's box or spheres in geoms, or add a box sole to the "
                "model (docs/robots.md)",
                field=field_name,
            )
        if not np.allclose(m.geom_quat[g], (1.0, 0.0, 0.0, 0.0), atol=1e-9):
            raise ConfigError(
                f"contact geom {name} ({mujoco.mjtGeom(kind).name}) is rotated in its body: a "
                "sole's boxes and spheres must be aligned with the foot's body",
                field=field_name,
            )
        pos, size = m.geom_pos[g], m.geom_size[g]
        if kind == mujoco.mjtGeom.mjGEOM_BOX:
            for sx in (-1.0, 1.0):
                for sy in (-1.0, 1.0):
                    points.append((pos[0] + sx * size[0], pos[1] + sy * size[1], pos[2] - size[2]))
        else:  # a sphere
            points.append((pos[0], pos[1], pos[2] - size[0]))
    p = np.array(points)
    cx = 0.5 * (p[:, 0].min() + p[:, 0].max())
    cy = 0.5 * (p[:, 1].min() + p[:, 1].max())
    half = (float(np.abs(p[:, 0] - cx).min()), float(np.abs(p[:, 1] - cy).min()))
    if min(half) <= 0.0:
        raise ConfigError(
            "the contact geoms span no area: give a sole (a box, or spheres at its corners) "
            "or one sphere (a point foot)",
            field=field_name,
        )
    return FootFrame(site, body, (float(cx), float(cy), float(p[:, 2].min())), geoms, half)


def joint_actuators(m: mujoco.MjModel, joints: list[str]) -> np.ndarray:
    """The actuator of each joint, in ``joints``' order (the robot loader made them
    torque motors)."""
    by_joint = {
        int(m.actuator_trnid[a, 0]): a
        for a in range(m.nu)
        if m.actuator_trntype[a] == mujoco.mjtTrn.mjTRN_JOINT
    }
    out = []
    for name in joints:
        jid = m.joint(name).id
        if jid not in by_joint:
            raise ConfigError(f"joint {name!r} has no actuator in the model", field="model.file")
        out.append(by_joint[jid])
    return np.array(out)
