"""The robot models: MuJoCo and pinocchio read the same file and agree, for every
registered robot (our own two and the public G1 and Spot)."""

import mujoco
import numpy as np
import pytest

from mpc.multibody import com_state
from mpc.multibody.stance import standing_qpos
from mpc.robots.registry import registered_robots
from mpc.robots.robot import load_robot

SEED = 7
N_STATES = 20
# Documented total masses (models/*.xml headers, docs/robots.md; the public models' as
# measured in ../shared/notes/public-robots.md). [kg]
TOTAL_MASS_KG = {
    "biped": 60.0,
    "biped_cop": 60.0,
    "biped_low": 60.0,
    "quadruped": 16.0,
    "g1": 33.34,
    "spot": 50.34,
}
# Actuated joints (leg joints only for G1, which has 29 in all). [-]
N_ACTUATED = {"biped": 12, "biped_cop": 12, "biped_low": 12, "quadruped": 12, "g1": 29, "spot": 12}


@pytest.fixture(scope="module", params=registered_robots())
def robot(request):
    return load_robot(request.param).multibody()


def model_name(robot) -> str:
    return robot.name


def leg_layout(name: str):
    return load_robot(name).layout


def foot_sites(robot) -> list[str]:
    return [f.site for f in leg_layout(model_name(robot)).all_feet]


def random_state(robot, rng):
    """A random configuration within joint limits, a rotated base and random velocities."""
    m = robot.mj_model
    qpos = m.qpos0.copy()
    qpos[0:3] = rng.uniform(-1, 1, 3)
    quat = rng.normal(size=4)
    qpos[3:7] = quat / np.linalg.norm(quat)
    for j in range(1, m.njnt):
        lo, hi = m.jnt_range[j]
        qpos[m.jnt_qposadr[j]] = rng.uniform(lo, hi)
    qvel = rng.normal(size=m.nv)
    return qpos, qvel


def test_every_joint_is_driven_by_a_torque_motor(robot):
    """The loader turned every actuator (a position servo in G1 and Spot) into a plain
    torque motor with a symmetric limit: gain 1, no bias."""
    m = robot.mj_model
    assert m.nu == N_ACTUATED[model_name(robot)] == len(robot.joint_names)
    for a in range(m.nu):
        assert m.actuator_gaintype[a] == mujoco.mjtGain.mjGAIN_FIXED
        assert m.actuator_gainprm[a, 0] == 1.0
        assert m.actuator_biastype[a] == mujoco.mjtBias.mjBIAS_NONE
        lo, hi = m.actuator_ctrlrange[a]
        assert m.actuator_ctrllimited[a] and hi > 0 and lo == -hi
    d = mujoco.MjData(m)
    d.ctrl[:] = 0.5 * m.actuator_ctrlrange[:, 1]
    mujoco.mj_forward(m, d)  # a torque motor's force is its control, whatever the pose
    np.testing.assert_allclose(d.actuator_force, d.ctrl, atol=1e-12)


def test_total_mass_agrees(robot):
    assert robot.total_mass_kg == pytest.approx(float(np.sum(robot.mj_model.body_mass)))
    assert robot.total_mass_kg == pytest.approx(TOTAL_MASS_KG[model_name(robot)], abs=0.01)


def forwarded_states(robot, seed):
    """Random states, each with MuJoCo's data computed for it."""
    rng = np.random.default_rng(seed)
    m = robot.mj_model
    d = mujoco.MjData(m)
    for _ in range(N_STATES):
        qpos, qvel = random_state(robot, rng)
        d.qpos[:], d.qvel[:] = qpos, qvel
        mujoco.mj_forward(m, d)
        mujoco.mj_subtreeVel(m, d)
        yield qpos, qvel, d


def test_com_and_foot_frames_agree_at_random_states(robot):
    m = robot.mj_model
    for qpos, qvel, d in forwarded_states(robot, SEED):
        state = com_state(robot, qpos, qvel)
        np.testing.assert_allclose(state.pos_world, d.subtree_com[0], atol=1e-9)
        q = robot.pin_q(qpos)
        for site in foot_sites(robot):
            pose = robot.frame_pose(q, site)
            sid = m.site(site).id
            np.testing.assert_allclose(pose.translation, d.site_xpos[sid], atol=1e-9)
            np.testing.assert_allclose(pose.rotation, d.site_xmat[sid].reshape(3, 3), atol=1e-9)


def test_com_velocity_from_joint_state_matches_mujoco_on_a_rotating_base(robot):
    """pinocchio's CoM velocity from the measured joints equals MuJoCo's own (the base's
    linear velocity has to go from the world frame to the base frame on the way)."""
    for qpos, qvel, d in forwarded_states(robot, SEED + 1):
        state = com_state(robot, qpos, qvel)
        np.testing.assert_allclose(state.vel_world, d.subtree_linvel[0], atol=1e-9)


def test_com_velocity_matches_finite_differences(robot):
    """Independent check: integrate the state a little in MuJoCo and difference the CoM."""
    rng = np.random.default_rng(SEED + 2)
    m = robot.mj_model
    d = mujoco.MjData(m)
    qpos, qvel = random_state(robot, rng)
    h = 1e-6
    com = []
    for sign in (-1.0, 1.0):
        q = qpos.copy()
        mujoco.mj_integratePos(m, q, qvel, sign * h)
        d.qpos[:] = q
        mujoco.mj_forward(m, d)
        com.append(d.subtree_com[0].copy())
    fd = (com[1] - com[0]) / (2 * h)
    np.testing.assert_allclose(com_state(robot, qpos, qvel).vel_world, fd, atol=1e-6)


def standing(robot):
    """The model, its leg layout and MuJoCo's data at the initial stance."""
    m = robot.mj_model
    layout = leg_layout(model_name(robot))
    d = mujoco.MjData(m)
    d.qpos[:] = standing_qpos(m, None, None, layout)
    mujoco.mj_forward(m, d)
    return m, layout, d


def test_standing_pose_puts_every_foot_on_the_floor(robot):
    """The initial stance: each foot's lowest point on z = 0, none below it."""
    m, layout, d = standing(robot)
    for f in layout.all_feet:
        if layout.point_feet:  # the site is the sphere's centre
            (gid,) = f.geoms
            bottom = d.site_xpos[m.site(f.site).id][2] - m.geom_size[gid][0]
        else:
            bottom = d.site_xpos[m.site(f.site).id][2]  # the sole site is on its underside
        assert bottom == pytest.approx(0.0, abs=1e-9)


def test_leg_layout_offsets_match_the_standing_pose(robot):
    """Each model foot stands at its layout offset from its planner foot's centre."""
    m, layout, d = standing(robot)
    for group in layout.feet.values():
        pts = np.array([d.site_xpos[m.site(f.site).id][:2] for f in group])
        centre = pts.mean(axis=0)
        for f, p in zip(group, pts, strict=True):
            np.testing.assert_allclose(p - centre, f.offset_foot, atol=1e-9)


def test_the_feet_are_where_the_contact_geoms_say():
    """Independent of the loader's rule: G1's sole is the rectangle of its four corner
    spheres (x -0.05..0.12, y +-0.025 inside, 5 mm radius, 3 cm below the ankle); our
    biped's is its box's bottom face (0.22 x 0.10 m)."""
    g1 = load_robot("g1")
    assert g1.layout.sole_half_m == pytest.approx((0.085, 0.025))
    assert g1.feet[0].pos_body_m == pytest.approx((0.035, 0.0, -0.035))
    assert load_robot("biped").layout.sole_half_m == pytest.approx((0.11, 0.05))
    assert load_robot("spot").layout.point_feet
