"""The LIPM simulator: exact physics, enforced limits, determinism."""

import math

import numpy as np
import pytest

from mpc.config.schema import RobotConfig, SimulatorConfig
from mpc.lipm.model import omega, propagate_com
from mpc.pattern.footstep import Footstep
from mpc.sim.backend import Command
from mpc.sim.lipm_sim import LipmSimulator

ROBOT = RobotConfig()
LEFT = Footstep((0.0, 0.1), 0.0, "left")
RIGHT = Footstep((0.0, -0.1), 0.0, "right")


def make_sim(noise=0.0, seed=0, rate=333.0):
    return LipmSimulator(
        ROBOT, SimulatorConfig(cp_noise_std_m=noise), rate, LEFT, RIGHT, (0.0, 0.0), seed
    )


def test_physics_rate_at_least_1khz():
    sim = make_sim()
    assert sim.physics_period_s <= 1e-3 + 1e-12
    assert sim.control_period_s / sim.physics_period_s == pytest.approx(
        round(sim.control_period_s / sim.physics_period_s)
    )


def test_exact_discretisation_matches_closed_form():
    sim = make_sim()
    sim.set_com_state((0.0, 0.0), (0.3, 0.1))
    cop = (0.02, -0.03)  # inside the double-support hull
    for _ in range(50):
        sim.step(Command(cop_world=cop))
    w = omega(ROBOT.com_height_m)
    c_ref, v_ref = propagate_com(np.zeros(2), np.array([0.3, 0.1]), np.array(cop), w, sim.t_s)
    c, v = sim.com_state()
    np.testing.assert_allclose(c, c_ref, atol=1e-9)
    np.testing.assert_allclose(v, v_ref, atol=1e-9)


def test_cop_is_kept_in_stance_foot_and_reach_enforced():
    sim = make_sim()
    sim.step(Command(cop_world=(0.0, -0.1), liftoff="left", swing_target=LEFT))
    assert sim.cop_world == pytest.approx((0.0, -0.1))
    sim.step(Command(cop_world=(1.0, 0.0), swing_target=LEFT))
    assert sim.cop_world == pytest.approx((ROBOT.foot_length_m / 2, -0.1 + ROBOT.foot_width_m / 2))
    far = Footstep((2.0, 0.1), 0.0, "left")
    events = []
    while not events:
        events = sim.step(Command(cop_world=(0.0, -0.1), swing_target=far, touchdown=True))
    ev = events[0]
    assert ev.reach_clipped
    assert ev.footstep.pos_world[0] == pytest.approx(-0.1 * 0 + ROBOT.reach.forward_m)
    # Commanded immediately after lift-off: contact waits for the minimum swing time.
    assert ev.early_clipped
    assert ev.swing_duration_s == pytest.approx(ROBOT.min_swing_s, abs=sim.physics_period_s)


def test_max_swing_forces_touchdown():
    sim = make_sim()
    sim.set_com_state((0.0, -0.1), (0.0, 0.0))  # balanced over the stance foot
    sim.step(Command(cop_world=(0.0, -0.1), liftoff="left", swing_target=LEFT))
    events = []
    for _ in range(400):
        events += sim.step(Command(cop_world=(0.0, -0.1), swing_target=LEFT))
        if events:
            break
    assert events and events[0].swing_duration_s == pytest.approx(
        ROBOT.max_swing_s, abs=2 * sim.physics_period_s
    )


def test_fall_by_leg_reach():
    sim = make_sim()
    sim.set_com_state((0.0, 0.0), (3.0, 0.0))
    for _ in range(200):
        sim.step(Command(cop_world=(0.0, 0.0)))
        if sim.fell:
            break
    assert sim.fell and "leg" in sim.fall_reason


def test_push_moves_cp_as_note_predicts():
    sim = make_sim()
    force, dt = 300.0, 0.1
    sim.apply_push((force, 0.0), dt)
    n = round(dt / sim.control_period_s)
    for _ in range(n):
        sim.step(Command(cop_world=(0.0, 0.0)))
    w = omega(ROBOT.com_height_m)
    applied = n * sim.control_period_s
    expected = force * (math.exp(w * applied) - 1) / (ROBOT.mass_kg * w * w)
    assert sim.true_cp_world[0] == pytest.approx(expected, rel=1e-9)


def test_noise_is_seeded():
    a, b, c = make_sim(0.01, 1), make_sim(0.01, 1), make_sim(0.01, 2)
    ma, mb, mc = a.measure(), b.measure(), c.measure()
    assert ma.cp_world == mb.cp_world != mc.cp_world


def test_impulse_changes_the_com_velocity_at_once():
    sim = make_sim()
    cp0 = sim.true_cp_world
    com0 = sim.measure().com_world
    sim.apply_impulse((0.3, -0.2))
    w = omega(ROBOT.com_height_m)
    assert sim.true_cp_world == pytest.approx((cp0[0] + 0.3 / w, cp0[1] - 0.2 / w), abs=1e-12)
    meas = sim.measure()
    assert meas.com_world == com0 and meas.com_vel_world == pytest.approx((0.3, -0.2))
