"""Faults as scenario entries (issue 11): each does what it says, checked against an
independent computation, and the controller keeps walking or falls, never raises."""

import math

import numpy as np
import pytest

from mpc.config.loader import load_scenario
from mpc.config.schema import FaultConfig, RobotConfig, SimulatorConfig
from mpc.lipm.model import GRAVITY_MPS2, omega, propagate_com
from mpc.pattern.footstep import Footstep
from mpc.run.runner import build_simulation, run_scenario, run_simulation
from mpc.sim.backend import Command, FootState, Measurement
from mpc.sim.faults import PlantFaults, SensorFaults, plant_faults
from mpc.sim.lipm_sim import LipmSimulator

STATE_COLUMNS = [0, 1, 2, 3, 4, 5, 6, 9, 10, 11, 12]  # the measured CP may be NaN


def meas_at(t, cp=(0.1, 0.2)):
    foot = FootState((0.0, 0.0), 0.0, True)
    return Measurement(t, cp, (0.05, 0.1), (0.3, 0.0), foot, foot)


def fault(**kw):
    f = FaultConfig(**kw)
    f.validate()
    return f


def test_cp_bias_and_noise_act_only_in_their_window():
    sensors = SensorFaults(
        [
            fault(kind="cp_bias", t_s=1.0, duration_s=1.0, bias_m=[0.02, -0.01]),
            fault(kind="cp_noise", t_s=3.0, duration_s=1.0, std_m=0.01),
        ],
        seed=4,
    )
    assert sensors.apply(meas_at(0.5)).cp_world == (0.1, 0.2)
    assert sensors.apply(meas_at(1.5)).cp_world == pytest.approx((0.12, 0.19))
    assert sensors.apply(meas_at(2.0)).cp_world == (0.1, 0.2)  # the window is [t, t + d)
    noisy = np.array([sensors.apply(meas_at(3.0 + 1e-4 * k)).cp_world for k in range(4000)])
    assert noisy.mean(axis=0) == pytest.approx([0.1, 0.2], abs=1e-3)
    assert noisy.std(axis=0) == pytest.approx([0.01, 0.01], rel=0.05)


def test_dropout_reads_nan_or_freezes():
    nan = SensorFaults([fault(kind="sensor_dropout", t_s=1.0, duration_s=0.5, mode="nan")])
    nan.apply(meas_at(0.9))
    m = nan.apply(meas_at(1.1))
    assert all(math.isnan(v) for v in (*m.cp_world, *m.com_world, *m.com_vel_world))
    assert m.left == meas_at(1.1).left  # contact sensing is not the state estimate
    frozen = SensorFaults([fault(kind="sensor_dropout", t_s=1.0, duration_s=0.5, mode="frozen")])
    frozen.apply(meas_at(0.9, cp=(0.4, 0.5)))
    m = frozen.apply(meas_at(1.2, cp=(0.7, 0.8)))
    assert m.cp_world == (0.4, 0.5) and m.t_s == 1.2
    assert frozen.dropout_ticks == 1


def test_plant_faults_collects_the_timed_ones():
    plant = plant_faults(
        [
            fault(kind="friction", t_s=2.0, duration_s=1.0, friction=0.3),
            fault(kind="torque_derating", t_s=1.0, torque_scale=0.6),
            fault(kind="actuation_latency", latency_s=0.02),
            fault(kind="plant_mismatch", mass_scale=1.2, com_offset_m=[0.01, 0.0]),
        ]
    )
    assert plant.friction_at(1.0) is None and plant.friction_at(2.5) == 0.3
    assert plant.torque_scale_at(0.5) == 1.0 and plant.torque_scale_at(50.0) == 0.6
    assert plant.latency_s == 0.02 and plant.mass_scale == 1.2 and plant.changes_model


def lipm(plant=None, rate_hz=200.0):
    robot = RobotConfig()
    sim = SimulatorConfig(physics_rate_hz=1000.0)
    left = Footstep((0.0, 0.1), 0.0, "left")
    right = Footstep((0.0, -0.1), 0.0, "right")
    return LipmSimulator(robot, sim, rate_hz, left, right, (0.0, 0.0), plant=plant)


def test_lipm_latency_delays_the_cop_by_whole_ticks():
    sim = lipm(PlantFaults(latency_s=0.02))  # 4 ticks of 5 ms
    applied = []
    for k in range(8):
        sim.step(Command(cop_world=(0.001 * k, 0.0)))
        applied.append(sim.cop_world[0])
    assert applied[:4] == [0.0] * 4  # held at the start
    assert applied[4:] == pytest.approx([0.0, 0.001, 0.002, 0.003])


def test_lipm_mass_mismatch_scales_the_push():
    w = omega(RobotConfig().com_height_m)
    for scale in (1.0, 1.5):
        sim = lipm(PlantFaults(mass_scale=scale))
        sim.apply_push((120.0, 0.0), 0.1)
        for _ in range(20):  # 0.1 s, the CoP held at the CoM's start
            sim.step(Command(cop_world=(0.0, 0.0)))
        (cx, _), (vx, _) = sim.com_state()
        # Independently: the push as a shifted CoP, c'' = w^2 (c - p + F / (m s w^2)).
        shift = 120.0 / (60.0 * scale * w * w)
        c, v = propagate_com(0.0, 0.0, -shift, w, 0.1)
        assert (cx, vx) == pytest.approx((c, v), rel=1e-9)


def test_lipm_com_offset_is_what_the_controller_measures_wrongly():
    sim = lipm(PlantFaults(com_offset_base_m=(0.03, -0.01)))
    m = sim.measure()
    (cx, cy), _ = sim.com_state()
    assert m.com_world == pytest.approx((cx - 0.03, cy + 0.01))
    assert m.cp_world == pytest.approx((sim.true_cp_world[0] - 0.03, sim.true_cp_world[1] + 0.01))


def test_lipm_feet_slip_when_friction_runs_out():
    mu = 0.05
    sim = lipm(PlantFaults(friction=[fault(kind="friction", friction=mu)]))
    sim.set_com_state((0.0, 0.0), (0.0, 0.0))
    w = omega(RobotConfig().com_height_m)
    ok_cop = 0.9 * mu * GRAVITY_MPS2 / (w * w)  # needs 90% of the friction there is
    sim.step(Command(cop_world=(-ok_cop, 0.0)))
    assert not sim.fell
    sim.set_com_state((0.0, 0.0), (0.0, 0.0))
    sim.step(Command(cop_world=(-1.2 * mu * GRAVITY_MPS2 / (w * w), 0.0)))
    assert sim.fell and "slipped" in sim.fall_reason


# Each fault with what it does to a 6 s pushed walk on the LIPM (measured 2026-12-22):
# survived, or a fall the simulator explains; never an exception, never a NaN.
@pytest.mark.parametrize(
    ("entry", "falls"),
    [
        ("{kind: sensor_dropout, t_s: 0.0, duration_s: 0.05, mode: nan}", False),  # at start
        ("{kind: sensor_dropout, t_s: 3.0, duration_s: 0.2, mode: nan}", False),
        ("{kind: sensor_dropout, t_s: 3.0, duration_s: 0.2, mode: frozen}", False),
        ("{kind: sensor_dropout, t_s: 3.0, mode: nan}", True),  # blind to the end
        ("{kind: cp_bias, t_s: 2.0, duration_s: 2.0, bias_m: [0.03, -0.02]}", False),
        ("{kind: cp_noise, t_s: 2.0, duration_s: 2.0, std_m: 0.02}", True),  # 2 cm noise
        ("{kind: actuation_latency, latency_s: 0.03}", False),
        ("{kind: plant_mismatch, mass_scale: 1.3, com_offset_m: [0.02, 0.01]}", False),
        ("{kind: friction, t_s: 2.0, duration_s: 2.0, friction: 0.15}", True),  # slips
        ("{kind: friction, friction: 0.05}", True),  # slips at once: a fall, not an error
    ],
)
def test_the_lipm_loop_walks_or_falls_never_raises(entry, falls):
    sc = load_scenario("push_forward", [f"faults=[{entry}]", "duration_s=6.0"])
    result = run_scenario(sc)
    state = result.log.data[:, STATE_COLUMNS]
    assert np.all(np.isfinite(state))
    assert result.fell == falls, result.fall_reason
    if falls:
        assert result.fall_reason
    else:
        assert len(result.touchdowns) >= 8


def test_frozen_and_lost_state_are_predicted_not_trusted():
    frozen = load_scenario(
        "push_forward",
        ["faults=[{kind: sensor_dropout, t_s: 3.0, duration_s: 0.2, mode: frozen}]"],
    )
    result = run_scenario(frozen)
    ticks = round(0.2 * frozen.controller.rate_hz)
    assert result.extra["sensor_dropout_ticks"] == pytest.approx(ticks, abs=1)
    assert result.extra["blind_ticks"] == pytest.approx(ticks, abs=1)
    assert not result.fell


MUJOCO = ["duration_s=5.0", "pushes=[]", "gait.stop_s=null"]


@pytest.mark.parametrize(
    "entry",
    [
        "{kind: sensor_dropout, t_s: 0.0, duration_s: 0.03, mode: nan}",
        "{kind: actuation_latency, latency_s: 0.006}",
        "{kind: plant_mismatch, mass_scale: 1.1, com_offset_m: [0.01, 0.0]}",
        "{kind: friction, t_s: 2.0, friction: 0.4}",
        "{kind: torque_derating, t_s: 2.0, torque_scale: 0.7}",
    ],
)
def test_the_mujoco_loop_walks_on_under_each_fault(entry):
    # Each of these mild faults is survived by the biped (measured 2026-12-22; the
    # harsher ones of docs/results.md fell it), and the log stays finite.
    sc = load_scenario("walk", [*MUJOCO, f"faults=[{entry}]"])
    result = run_scenario(sc)
    assert np.all(np.isfinite(result.log.data[:, STATE_COLUMNS]))
    assert not result.fell, result.fall_reason
    assert len(result.touchdowns) >= 6
    assert not result.extra["simulator_warnings"]


def _backend(entries):
    sc = load_scenario("walk", [*MUJOCO, f"faults=[{', '.join(entries)}]"])
    return build_simulation(sc)


def test_mujoco_plant_mismatch_edits_the_plant_only():
    import mujoco

    nominal = _backend([]).backend
    sim = _backend(["{kind: plant_mismatch, mass_scale: 1.25, com_offset_m: [0.02, -0.01]}"])
    m, m0 = sim.backend.model, nominal.model
    assert m.body_mass.sum() == pytest.approx(1.25 * m0.body_mass.sum())
    # The whole robot's CoM at the same pose moved by the offset (base frame = world at
    # the start, facing +x), while the controller's pinocchio model kept the old mass.
    d, d0 = mujoco.MjData(m), mujoco.MjData(m0)
    d.qpos[:] = d0.qpos[:] = nominal.data.qpos
    mujoco.mj_forward(m, d)
    mujoco.mj_forward(m0, d0)
    assert (d.subtree_com[0] - d0.subtree_com[0])[:2] == pytest.approx([0.02, -0.01], abs=1e-9)
    assert sim.scenario.robot.mass_kg == pytest.approx(60.0)


def test_mujoco_torques_arrive_late_and_derated():
    sim = _backend(
        [
            "{kind: actuation_latency, latency_s: 0.004}",
            "{kind: torque_derating, t_s: 0.0, torque_scale: 0.5}",
        ]
    ).backend
    applied, planned = [], []
    original = sim._apply_plant_faults

    def spy():
        planned.append(sim._tau.copy())
        original()
        applied.append(sim.data.ctrl.copy())

    sim._apply_plant_faults = spy
    ctrl = build_simulation(load_scenario("walk", MUJOCO)).controller
    for _ in range(10):
        sim.step(ctrl.step(sim.measure()))
    limit = 0.5 * sim._tau_max
    for k in range(4, len(applied)):
        assert applied[k][sim._act] == pytest.approx(np.clip(planned[k - 4], -limit, limit))


def test_mujoco_friction_changes_in_its_window():
    sim = _backend(["{kind: friction, t_s: 0.03, duration_s: 0.03, friction: 0.2}"])
    backend = sim.backend
    geoms = backend._friction_geoms
    seen = []
    ctrl = sim.controller
    for _ in range(30):
        backend.step(ctrl.step(backend.measure()))
        seen.append(float(backend.model.geom_friction[geoms[0], 0]))
    assert 0.2 in seen and seen[-1] == pytest.approx(backend._friction0[0])


def test_a_nan_first_sample_is_handled():
    sc = load_scenario(
        "push_forward", ["faults=[{kind: sensor_dropout, t_s: 0.0, duration_s: 0.1, mode: nan}]"]
    )
    result = run_simulation(build_simulation(sc), until_s=2.0)
    assert result.extra["blind_ticks"] >= 30
    assert np.all(np.isfinite(result.log.data[:, STATE_COLUMNS]))
