"""The whole-body QP: its solution obeys the multibody dynamics (checked with pinocchio's
RNEA and finite-difference contact Jacobians, not the QP's own matrices), the friction
pyramids and the contact constraints."""

import dataclasses

import numpy as np
import pinocchio as pin
import pytest
from hypothesis import given
from hypothesis import strategies as st

from mpc.multibody.stance import standing_qpos
from mpc.robots.mjcf import joint_actuators
from mpc.robots.registry import registered_robots
from mpc.robots.robot import load_robot
from mpc.wbc.tsid import Tsid, TsidTargets, cop_task_share

# OSQP is approximate (eps 1e-5 on a problem scaled by masses of ~60 kg).
DYNAMICS_TOL = 0.5  # [N or N m]
FORCE_TOL_N = 0.05
# The CoP task at the weight that holds the MuJoCo biped's CoP (tests/sim/test_mujoco_cop.py),
# where it trades against the torso and posture tasks, and at a weight that dominates them
# (above the descriptions' bound: the task's own arithmetic) [-].
COP_TASK_TEST_WEIGHT = 1e6
COP_TASK_DOMINANT_WEIGHT = 1e8
# The dominant task's CoP off the command, from the QP's forces and the corners [m]
COP_TASK_MISS_M = 0.001


def make_tsid(described, robot, q_posture, gains=None) -> Tsid:
    """The whole-body QP for a robot description, as the MuJoCo backend builds it."""
    layout, m, pm = described.layout, robot.mj_model, robot.pin_model
    joints = [pm.names[j] for j in range(2, pm.njoints)]
    return Tsid(
        robot,
        tuple(f.site for f in layout.all_feet),
        layout.sole_half_m,
        layout.base_frame,
        q_posture,
        m.actuator_ctrlrange[joint_actuators(m, joints), 1],
        gains=gains or described.gains,
        posture_weights=described.posture_weights(joints),
    )


def set_swing_target(targets: TsidTargets, name: str, pos_world: np.ndarray) -> None:
    """A swing foot held at ``pos_world`` [m], at rest, heading 0."""
    targets.swing_pos[name] = pos_world
    targets.swing_vel[name] = np.zeros(3)
    targets.swing_acc[name] = np.zeros(3)
    targets.swing_yaw_rad[name] = 0.0


@pytest.fixture(scope="module", params=registered_robots())
def setup(request):
    described = load_robot(request.param)
    robot = described.multibody()
    q = robot.pin_q(standing_qpos(robot.mj_model, None, None, described.layout))
    return robot, make_tsid(described, robot, q), q, described.layout


def corner_jacobian_fd(robot, q, frame, corner_local, h=1e-7):
    """d(corner position)/dv by finite differences of pin.integrate (world frame)."""
    pm, data = robot.pin_model, robot.pin_model.createData()

    def pos(qq):
        pin.framesForwardKinematics(pm, data, qq)
        placement = data.oMf[pm.getFrameId(frame)]
        return placement.translation + placement.rotation @ corner_local

    J = np.zeros((3, pm.nv))
    for i in range(pm.nv):
        dv = np.zeros(pm.nv)
        dv[i] = h
        J[:, i] = (pos(pin.integrate(pm, q, dv)) - pos(pin.integrate(pm, q, -dv))) / (2 * h)
    return J


@pytest.mark.parametrize("right_in_stance", [True, False])
def test_solution_obeys_dynamics_friction_and_contacts(setup, right_in_stance):
    """Double support, and the planner's right foot (a sole, or a diagonal pair) swinging."""
    robot, tsid, q, layout = setup
    pm = robot.pin_model
    swing = set() if right_in_stance else {f.site for f in layout.feet["right"]}
    rng = np.random.default_rng(3)
    v = 0.05 * rng.normal(size=pm.nv)
    data = pm.createData()
    pin.centerOfMass(pm, data, q)
    targets = TsidTargets(
        cop_world=data.com[0][:2] + np.array([0.01, -0.02]),
        com_height_m=float(data.com[0][2]),
        torso_yaw_rad=0.0,
        stance={name: name not in swing for name in tsid.feet},
    )
    pin.framesForwardKinematics(pm, data, q)
    for name in swing:
        p = data.oMf[pm.getFrameId(name)].translation + np.array([0.02, 0.0, 0.03])
        set_swing_target(targets, name, p)
    res = tsid.solve(q, v, targets)
    a = res.accelerations
    forces = res.forces
    # Dynamics, independently: RNEA(q, v, a) = S^T tau + sum J_corner^T f.
    nc = len(tsid.corners_local)
    generalised = np.zeros(pm.nv)
    for i, foot in enumerate(tsid.feet):
        for k, corner in enumerate(tsid.corners_local):
            Jc = corner_jacobian_fd(robot, q, foot, corner)
            generalised += Jc.T @ forces[nc * i + k]
    rnea = pin.rnea(pm, pm.createData(), q, v, a)
    residual = rnea - generalised
    assert np.max(np.abs(residual[:6])) <= DYNAMICS_TOL
    np.testing.assert_allclose(residual[6:], res.tau, atol=DYNAMICS_TOL)
    # Friction pyramids; a swing foot carries nothing.
    mu = tsid.g.friction
    for i, foot in enumerate(tsid.feet):
        f = forces[nc * i : nc * (i + 1)]
        if foot not in swing:
            assert np.all(f[:, 2] >= -FORCE_TOL_N)
            assert np.all(np.abs(f[:, :2]) <= mu * f[:, 2, None] + FORCE_TOL_N)
        else:
            assert np.all(np.abs(f) <= FORCE_TOL_N)
    # Newton on the whole robot: the contact forces are mass times (CoM acceleration + g).
    pin.centerOfMass(pm, data, q, v, a)
    gravity = np.array([0.0, 0.0, 9.81])
    np.testing.assert_allclose(
        forces.sum(axis=0), robot.total_mass_kg * (data.acom[0] + gravity), atol=DYNAMICS_TOL
    )


@pytest.mark.parametrize("horizon_s", [0.05, 0.1])
def test_joint_limits_bound_the_accelerations(horizon_s):
    """G1's swinging knee close to its stop, moving toward it, and the foot asked to go
    where the knee would be past the stop: with the bounds on, the knee's acceleration
    stops it at the limit within the horizon; without them the QP, whose model has no stop,
    drives it through."""
    described = load_robot("g1")
    layout = described.layout
    robot = described.multibody()
    pm = robot.pin_model
    q = robot.pin_q(standing_qpos(robot.mj_model, None, None, layout))
    knee = pm.getJointId("right_knee_joint")
    iq, iv = pm.joints[knee].idx_q, pm.joints[knee].idx_v
    q_lo = pm.lowerPositionLimit[iq]
    q[iq] = q_lo + 0.01
    v = np.zeros(pm.nv)
    v[iv] = -1.0  # toward the stop [rad/s]
    swing = {f.site for f in layout.feet["right"]}
    data = pm.createData()
    pin.centerOfMass(pm, data, q)
    targets = TsidTargets(
        cop_world=data.com[0][:2].copy(),
        com_height_m=float(data.com[0][2]),
        torso_yaw_rad=0.0,
        stance={f.site: f.site not in swing for f in layout.all_feet},
    )
    beyond = q.copy()
    beyond[iq] = q_lo - 0.3  # [rad]
    pin.framesForwardKinematics(pm, data, beyond)
    for name in swing:
        set_swing_target(targets, name, data.oMf[pm.getFrameId(name)].translation.copy())

    def knee_acc(h):
        gains = dataclasses.replace(described.gains, joint_limit_horizon_s=h)
        return make_tsid(described, robot, q, gains).solve(q, v, targets).accelerations[iv]

    least = 2.0 * (q_lo - q[iq] - v[iv] * horizon_s) / horizon_s**2  # [rad/s^2]
    assert knee_acc(0.0) < least  # the case needs the bound
    assert knee_acc(horizon_s) >= least - 1e-3 * abs(least)


@given(
    distance_m=st.floats(-1.0, 1.0, allow_nan=False),
    deeper_m=st.floats(0.0, 1.0, allow_nan=False),
    fade_m=st.floats(0.0, 0.1, allow_nan=False),
)
def test_the_cop_task_share_fades_toward_the_edge_and_is_off_beyond_it(
    distance_m, deeper_m, fade_m
):
    share = cop_task_share(distance_m, fade_m)
    assert 0.0 <= share <= 1.0
    if distance_m >= 0.0 and not (fade_m == 0.0 and distance_m == 0.0):
        assert share == 0.0  # at the edge or outside
    if distance_m <= -fade_m and distance_m < 0.0:
        assert share == 1.0  # deeper than the band
    assert cop_task_share(distance_m - deeper_m, fade_m) >= share  # deeper, never less


def _qp_cop_world(tsid: Tsid, forces: np.ndarray) -> np.ndarray:
    """The QP's contact forces' CoP [m, world], from the corners' placements."""
    data = tsid.data
    moment, normal = np.zeros(2), 0.0
    for i, fid in enumerate(tsid.foot_ids):
        placement = data.oMf[fid]
        for k, corner in enumerate(tsid.corners_local):
            fz = forces[tsid.nc * i + k, 2]
            moment += fz * (placement.translation + placement.rotation @ corner)[:2]
            normal += fz
    return moment / normal


def test_the_cop_task_puts_the_contact_forces_cop_on_the_commanded_one():
    """The biped on its left sole, the right foot asked to move (its reaction, and the
    CoM task, move the CoP): the CoP task brings the forces' CoP toward the command, onto
    it when it dominates; its share at 0 is the QP without the task."""
    described = load_robot("biped")
    robot = described.multibody()
    pm = robot.pin_model
    q = robot.pin_q(standing_qpos(robot.mj_model, None, None, described.layout))
    swing = {f.site for f in described.layout.feet["right"]}
    data = pm.createData()
    pin.centerOfMass(pm, data, q)
    pin.framesForwardKinematics(pm, data, q)
    stance_site = described.layout.feet["left"][0].site
    stance_xy = data.oMf[pm.getFrameId(stance_site)].translation[:2]
    cop_world = stance_xy + np.array([0.03, -0.01])  # inside the sole, away from its edges

    def solve(w_cop: float, share: float) -> tuple[Tsid, np.ndarray]:
        targets = TsidTargets(
            cop_world=cop_world,
            com_height_m=float(data.com[0][2]),
            torso_yaw_rad=0.0,
            stance={f.site: f.site not in swing for f in described.layout.all_feet},
            cop_task_share=share,
        )
        for name in swing:
            p = data.oMf[pm.getFrameId(name)].translation + np.array([0.05, 0.0, 0.02])
            set_swing_target(targets, name, p)
        gains = dataclasses.replace(described.gains, w_cop=w_cop)
        tsid = make_tsid(described, robot, q, gains)
        return tsid, tsid.solve(q, np.zeros(pm.nv), targets).forces

    off = solve(0.0, 1.0)
    miss_off = np.linalg.norm(_qp_cop_world(*off) - cop_world)
    miss_on = np.linalg.norm(_qp_cop_world(*solve(COP_TASK_TEST_WEIGHT, 1.0)) - cop_world)
    miss_dominant = np.linalg.norm(_qp_cop_world(*solve(COP_TASK_DOMINANT_WEIGHT, 1.0)) - cop_world)
    assert miss_off > 0.03  # the swing's reaction and the CoM task move the CoP (6.6 cm)
    assert miss_on <= miss_off / 2.0  # measured 2.4 cm: the torso and posture tasks
    assert miss_dominant <= COP_TASK_MISS_M
    # Faded out, the task is not in the QP at all.
    np.testing.assert_allclose(solve(COP_TASK_TEST_WEIGHT, 0.0)[1], off[1], atol=FORCE_TOL_N)
