"""The planner's robot read from a multibody model: mass, CoM height, leg length, feet.

On the MuJoCo simulator these body fields of ``robot`` come from the model, never from
the scenario: :func:`bind_model_body` puts them in and rejects a scenario value that
disagrees with the model (``MODEL_BODY_FIELDS``), so what ``mpc show`` prints is what
runs. Reach and swing limits stay the scenario's (checked against the legs; the swing
foot's acceleration against what the legs can give at their torque limits).
"""

from __future__ import annotations

import dataclasses
import functools
import math
from dataclasses import replace

import mujoco
import numpy as np

from mpc.config.schema import ReachConfig, RobotConfig, Scenario
from mpc.errors import ConfigError
from mpc.multibody.legs import LegLayout
from mpc.multibody.stance import lowest_foot_z, standing_qpos
from mpc.multibody.swing_capacity import swing_accel_capacity_mps2
from mpc.robots.robot import load_robot

# Least time from a touchdown command to contact: the foot's descent from its hover height
# (the controller compensates it as touchdown latency). [s]
DESCENT_S = 0.04


# Robot fields read from the model on MuJoCo (a scenario may repeat them, not change them).
MODEL_BODY_FIELDS = (
    "mass_kg",
    "com_height_m",
    "leg_length_m",
    "foot_length_m",
    "foot_width_m",
    "contact_points_m",
)
# A scenario value this close to the model's (relative) is the model's. [-]
MODEL_VALUE_RTOL = 1e-3
MODEL_VALUE_ATOL = 1e-6


@dataclasses.dataclass(frozen=True)
class ModelBody:
    """What the planner needs of a multibody robot, read from its model."""

    mass_kg: float  # total mass [kg]
    com_height_m: float  # CoM height in the initial stance (the height the WBC holds) [m]
    leg_length_m: float  # effective leg: ground to CoM with straight legs [m]
    foot_length_m: float  # a sole, or a pair's small virtual foot [m]
    foot_width_m: float  # [m]
    contact_points_m: tuple[tuple[float, float], ...]  # a pair's feet in its frame [m]
    pair_reach_m: float | None  # how far a pair of point feet can step (None: soles) [m]
    # The least horizontal acceleration a swing leg can give its foot at full torque, the
    # base held (mpc.multibody.swing_capacity). [m/s^2]
    swing_accel_capacity_mps2: float


@functools.cache
def model_body(model: str) -> ModelBody:
    """The body of a robot (a registered name or a description file; read once per
    process)."""
    robot = load_robot(model)
    layout = robot.layout
    mb = robot.multibody()
    m = mb.mj_model
    d = mujoco.MjData(m)
    mujoco.mj_forward(m, d)
    straight = float(d.subtree_com[0][2] - lowest_foot_z(m, d, layout))
    d.qpos[:] = standing_qpos(m, None, None, layout)
    mujoco.mj_forward(m, d)
    if layout.sole_half_m is None:
        foot_l = foot_w = layout.virtual_foot_m
        points = tuple(
            (float(f.offset_foot[0]), float(f.offset_foot[1])) for f in layout.feet["left"]
        )
    else:
        foot_l, foot_w = (2.0 * h for h in layout.sole_half_m)
        points = ()
    return ModelBody(
        mass_kg=mb.total_mass_kg,
        com_height_m=float(d.subtree_com[0][2]),
        leg_length_m=straight,
        foot_length_m=float(foot_l),
        foot_width_m=float(foot_w),
        contact_points_m=points,
        pair_reach_m=pair_reach_radius_m(m, layout) if layout.point_feet else None,
        swing_accel_capacity_mps2=swing_accel_capacity_mps2(m, layout),
    )


def model_robot(robot: RobotConfig, model: str = "biped") -> RobotConfig:
    """``robot`` with its body read from the model (``MODEL_BODY_FIELDS``) and the foot's
    descent as least touchdown latency. Reach and swing limits stay (a pair's reach box
    is checked against its legs)."""
    body = model_body(model)
    if body.pair_reach_m is not None:
        check_pair_reach(robot.reach, body.pair_reach_m, model)
    return replace(
        robot,
        mass_kg=body.mass_kg,
        com_height_m=body.com_height_m,
        leg_length_m=body.leg_length_m,
        foot_length_m=body.foot_length_m,
        foot_width_m=body.foot_width_m,
        contact_points_m=[list(p) for p in body.contact_points_m],
        touchdown_latency_s=max(robot.touchdown_latency_s, DESCENT_S),
    )


def _agrees(given: object, model_value: object) -> bool:
    a = np.asarray(given, dtype=float)
    b = np.asarray(model_value, dtype=float)
    return a.shape == b.shape and bool(
        np.allclose(a, b, rtol=MODEL_VALUE_RTOL, atol=MODEL_VALUE_ATOL)
    )


def bind_model_body(scenario: Scenario, given: set[str] | None = None) -> Scenario:
    """The scenario with the robot's body from its MuJoCo model.

    ``given``: the robot fields the scenario set explicitly (None: those that differ
    from the defaults). A given body field that disagrees with the model, a touchdown
    latency below the foot's descent, or a swing acceleration beyond what the legs can
    give (``ModelBody.swing_accel_capacity_mps2``) is a :class:`ConfigError`.
    """
    robot, model = scenario.robot, scenario.simulator.model
    if given is None:
        defaults = RobotConfig()
        given = {f for f in MODEL_BODY_FIELDS if getattr(robot, f) != getattr(defaults, f)}
        if robot.touchdown_latency_s != defaults.touchdown_latency_s:
            given.add("touchdown_latency_s")
    body = model_body(model)
    for name in MODEL_BODY_FIELDS:
        value, wanted = getattr(robot, name), getattr(body, name)
        if name in given and not _agrees(value, wanted):
            raise ConfigError(
                f"is read from the {model} model on MuJoCo ({_show(wanted)}), got "
                f"{_show(value)}: drop it, or run on the LIPM (--sim lipm); to give the plant "
                "another mass or CoM, use a plant_mismatch fault",
                field=f"robot.{name}",
            )
    if "touchdown_latency_s" in given and robot.touchdown_latency_s < DESCENT_S - 1e-12:
        raise ConfigError(
            f"must be >= {DESCENT_S} s on MuJoCo (the foot's descent from its hover height), "
            f"got {robot.touchdown_latency_s}",
            field="robot.touchdown_latency_s",
        )
    if robot.swing_max_accel_mps2 > body.swing_accel_capacity_mps2:
        raise ConfigError(
            f"asks more than the {model} model's legs can give: at their torque limits, the "
            f"base held, a swing foot accelerates at least "
            f"{body.swing_accel_capacity_mps2:.0f} m/s^2 in every horizontal direction, got "
            f"{robot.swing_max_accel_mps2:g}",
            field="robot.swing_max_accel_mps2",
        )
    bound = dataclasses.replace(scenario, robot=model_robot(robot, model))
    bound.validate()
    return bound


def _show(value: object) -> str:
    if isinstance(value, float):
        return f"{value:.4g}"
    return str([list(p) for p in value]) if isinstance(value, (list, tuple)) else str(value)


def pair_reach_radius_m(m: mujoco.MjModel, layout: LegLayout) -> float:
    """How far a pair of point feet can step from the other pair [m]: the legs' reach
    mapped to the pair. At the stance height ``h`` a leg of length ``L`` (hip anchor to
    foot, knee at its straightest allowed angle) reaches ``sqrt(L^2 - h^2)`` around its
    hip. Over a stance the body moves one step and the foot, fixed on the ground, goes from
    half a step ahead of its hip to half a step behind: a step up to twice the leg's
    reach, the shortest leg's."""
    d = mujoco.MjData(m)
    d.qpos[:] = standing_qpos(m, None, None, layout)
    mujoco.mj_forward(m, d)
    heights = {
        f.site: float(d.xanchor[m.joint(f.hip_joint).id][2] - d.site_xpos[m.site(f.site).id][2])
        for f in layout.all_feet
    }
    for f in layout.all_feet:
        d.qpos[m.joint(f.knee_joint).qposadr[0]] = _straightest(m, f.knee_joint)
    mujoco.mj_forward(m, d)
    reach = []
    for f in layout.all_feet:
        hip = d.xanchor[m.joint(f.hip_joint).id]
        length = float(np.linalg.norm(hip - d.site_xpos[m.site(f.site).id]))
        reach.append(math.sqrt(max(length**2 - heights[f.site] ** 2, 0.0)))
    return 2.0 * min(reach)


def _straightest(m: mujoco.MjModel, knee_joint: str) -> float:
    """The knee angle of the range end nearest a straight leg (0) [rad]."""
    lo, hi = m.jnt_range[m.joint(knee_joint).id]
    return float(min((lo, hi), key=abs))


def check_pair_reach(reach: ReachConfig, radius_m: float, model: str) -> None:
    """Every corner of the pair's reach box must be a step its legs can make."""
    corner = reach.farthest_m()
    if corner > radius_m:
        raise ConfigError(
            f"the reach box's farthest corner is {corner:.3f} m from the stance pair, beyond "
            f"the {radius_m:.3f} m the {model}'s legs can step (twice each leg's reach at the "
            "stance height); shrink forward_m/backward_m/lateral_*_m",
            field="robot.reach",
        )
