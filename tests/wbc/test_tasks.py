"""The whole-body QP's tasks: their Jacobians and drifts against finite differences of the
kinematics (pinocchio positions only), on G1 at a random state."""

import numpy as np
import pinocchio as pin
import pytest

from mpc.multibody.stance import standing_qpos
from mpc.robots.robot import load_robot
from mpc.wbc.gains import TsidGains
from mpc.wbc.tasks import ComTask, OrientationTask, PostureTask, SwingFootTask, WbcTick
from mpc.wbc.tsid import TsidTargets

H = 1e-6  # finite-difference step [s]


@pytest.fixture(scope="module")
def g1():
    robot = load_robot("g1")
    mb = robot.multibody()
    q = mb.pin_q(standing_qpos(mb.mj_model, None, None, robot.layout))
    rng = np.random.default_rng(5)
    v = 0.3 * rng.normal(size=mb.pin_model.nv)
    return robot, mb, q, v


def tick_at(mb, q, v, targets):
    pm, data = mb.pin_model, mb.pin_model.createData()
    pin.computeAllTerms(pm, data, q, v)
    Jcom, com, vcom = data.Jcom.copy(), data.com[0].copy(), data.vcom[0].copy()
    pin.forwardKinematics(pm, data, q, v, np.zeros(pm.nv))
    pin.updateFramePlacements(pm, data)
    pin.centerOfMass(pm, data, q, v, np.zeros(pm.nv))
    return WbcTick(pm, data, q, v, targets, com, vcom, data.acom[0].copy(), Jcom)


def targets_for(robot, swing: str) -> TsidTargets:
    names = [f.site for f in robot.layout.all_feet]
    zero = np.zeros(3)
    return TsidTargets(
        cop_world=np.zeros(2),
        com_height_m=0.65,
        torso_yaw_rad=0.0,
        stance={n: n != swing for n in names},
        swing_pos={swing: zero},
        swing_vel={swing: zero},
        swing_acc={swing: zero},
        swing_yaw_rad={swing: 0.0},
    )


def point_velocity(mb, q, v, position) -> np.ndarray:
    """d/dt position(q(t)) at q with velocity v, by central differences [m/s]."""
    pm = mb.pin_model
    return (position(pin.integrate(pm, q, H * v)) - position(pin.integrate(pm, q, -H * v))) / (
        2 * H
    )


def test_com_task_rows_are_the_com_kinematics(g1):
    """J v is the CoM velocity; the drift is the CoM's acceleration at a = 0 (the change of
    J v along the motion)."""
    robot, mb, q, v = g1
    pm, data = mb.pin_model, mb.pin_model.createData()

    def com(qq):
        return pin.centerOfMass(pm, data, qq).copy()

    rows = ComTask(TsidGains()).rows(tick_at(mb, q, v, targets_for(robot, "mpc_foot_left_0")))
    np.testing.assert_allclose(rows.J @ v, point_velocity(mb, q, v, com), atol=1e-6)

    def com_velocity(qq):
        pin.centerOfMass(pm, data, qq, v)
        return data.vcom[0].copy()

    np.testing.assert_allclose(rows.drift, point_velocity(mb, q, v, com_velocity), atol=1e-4)


def test_swing_foot_task_rows_are_the_foot_kinematics(g1):
    robot, mb, q, v = g1
    pm, data = mb.pin_model, mb.pin_model.createData()
    name = "mpc_foot_left_0"
    fid = pm.getFrameId(name)
    task = SwingFootTask(name, fid, 6, TsidGains())
    rows = task.rows(tick_at(mb, q, v, targets_for(robot, name)))

    def foot(qq):
        pin.framesForwardKinematics(pm, data, qq)
        return data.oMf[fid].translation.copy()

    np.testing.assert_allclose(rows.J[:3] @ v, point_velocity(mb, q, v, foot), atol=1e-6)

    def foot_velocity(qq):
        pin.forwardKinematics(pm, data, qq, v)
        pin.updateFramePlacements(pm, data)
        return pin.getFrameVelocity(pm, data, fid, pin.LOCAL_WORLD_ALIGNED).linear.copy()

    np.testing.assert_allclose(rows.drift[:3], point_velocity(mb, q, v, foot_velocity), atol=1e-4)
    # A foot in stance is a contact constraint, not a task.
    assert task.rows(tick_at(mb, q, v, targets_for(robot, "mpc_foot_right_0"))) is None


def test_swing_foot_weight_rises_once_touchdown_is_commanded(g1):
    """The landing weight factor applies only to a foot told to touch down; the rows are
    the same."""
    robot, mb, q, v = g1
    name = "mpc_foot_left_0"
    gains = TsidGains(w_swing=100.0, landing_weight_factor=50.0)
    task = SwingFootTask(name, mb.pin_model.getFrameId(name), 6, gains)
    targets = targets_for(robot, name)
    swinging = task.rows(tick_at(mb, q, v, targets))
    targets.landing[name] = True
    landing = task.rows(tick_at(mb, q, v, targets))
    assert swinging.weight == pytest.approx(100.0)
    assert landing.weight == pytest.approx(5000.0)
    np.testing.assert_allclose(landing.J, swinging.J)
    np.testing.assert_allclose(landing.acc_des, swinging.acc_des)


def test_posture_task_weights_each_joint_and_shifts_its_target(g1):
    """w_i |a_i - (kp (q*_i + offset_i - q_i) - kd v_i)|^2 per joint."""
    robot, mb, q, v = g1
    pm = mb.pin_model
    joints = [pm.names[j] for j in range(2, pm.njoints)]
    weights = robot.posture_weights(joints)
    g = TsidGains()
    task = PostureTask(q, weights, pm.nv, g)
    task.offset_rad[:] = 0.1
    rows = task.rows(tick_at(mb, q, v, targets_for(robot, "mpc_foot_left_0")))
    a = np.random.default_rng(2).normal(size=pm.nv)
    cost = rows.weight * np.sum((rows.J @ a + rows.drift - rows.acc_des) ** 2)
    by_hand = np.sum(weights * (a[6:] - (g.posture_kp * 0.1 - g.posture_kd * v[6:])) ** 2)
    assert cost == pytest.approx(by_hand)
    assert weights[joints.index("left_shoulder_roll_joint")] == 1.0
    assert weights[joints.index("left_knee_joint")] == g.w_posture


def test_orientation_task_rows_are_the_base_kinematics(g1):
    """J v is the base body's angular velocity (world axes) and the drift its angular
    acceleration at a = 0, both by finite differences of its rotation."""
    robot, mb, q, v = g1
    pm, data = mb.pin_model, mb.pin_model.createData()
    fid = pm.getFrameId(robot.layout.base_frame)
    tick = tick_at(mb, q, v, targets_for(robot, "mpc_foot_left_0"))
    rows = OrientationTask(fid, TsidGains()).rows(tick)

    def rotation(qq):
        pin.framesForwardKinematics(pm, data, qq)
        return data.oMf[fid].rotation.copy()

    omega_fd = pin.log3(
        rotation(pin.integrate(pm, q, H * v)) @ rotation(pin.integrate(pm, q, -H * v)).T
    ) / (2 * H)
    np.testing.assert_allclose(rows.J @ v, omega_fd, atol=1e-6)

    def angular_velocity(qq):
        pin.forwardKinematics(pm, data, qq, v)
        pin.updateFramePlacements(pm, data)
        return pin.getFrameVelocity(pm, data, fid, pin.LOCAL_WORLD_ALIGNED).angular.copy()

    np.testing.assert_allclose(rows.drift, point_velocity(mb, q, v, angular_velocity), atol=1e-4)
