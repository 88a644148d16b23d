"""The CoP the MuJoCo ground actually exerts (``MujocoSimulator.measured_cop_world``, the
contact forces' weighted mean), its centroidal moment pivot (``measured_cmp_world``), and
the CoP the controller commands (patent claim 6, issue 16 item 3).

The controller's CoP is the LIPM's pivot. A multibody robot meets it either as its CMP
(the CoM task alone: the CoM follows the LIPM, and the swing leg's angular momentum moves
the ground's CoP) or as its CoP (the CoP task: then that momentum moves the CoM). The
biped's legs are a quarter of its mass and it has no arms, so the two differ by up to the
sole's half length in single support.
"""

import functools
import math

import mujoco
import numpy as np
import pytest

from mpc.analysis.pivot_errors import single_support_pivot_errors
from mpc.config.loader import load_scenario
from mpc.errors import ConfigError
from mpc.run.runner import build_simulation, run_simulation

# Standing still, the CoP is under the CoM (static equilibrium, a slowly settling robot). [m]
STATIC_TOLERANCE_M = 0.003
# Claim 6: the commanded stance CoP achieved during single support [m]: median and 95th
# percentile of the error. Measured 2026-12-18 on walk: with the CoP task at 1e6, 1.9 and
# 3.6 cm; as shipped (w_cop 0: the CoP follows from the CoM task alone), 9.5 and 11 cm.
SINGLE_SUPPORT_COP_MEDIAN_M = 0.025
SINGLE_SUPPORT_COP_P95_M = 0.05
# The registered robot with the CoP task on (wbc.w_cop 1e6, faded out near the sole's edge:
# wbc.cop_fade_m); not the biped's default (docs/mujoco.md).
COP_TASK_ROBOT = "biped_cop"
COP_TASK_WEIGHT = 1e6  # its weight [-]
# The logged ground CoP's median error against the observer's: the controller's stance and
# the feet's contacts disagree on a few ticks around each touchdown [m].
LOG_AGREEMENT_M = 0.005
# Physics steps of the CMP's check against the CoM's momentum, and its tolerance: MuJoCo's
# implicit joint damping moves the momentum by a few tenths of a newton per step. [-], [m]
FD_STEPS = 20
FD_CMP_TOL_M = 0.002
# The biped as shipped meets the commanded pivot as its CMP in single support [m]: median
# and 95th percentile. Measured 2026-12-18 on walk: 1.3 and 4.5 cm (touchdown impacts set
# the tail; the whole-body QP's own forces: 0.5 and 1.7 cm).
SINGLE_SUPPORT_CMP_MEDIAN_M = 0.02
SINGLE_SUPPORT_CMP_P95_M = 0.06


def test_the_measured_cop_and_cmp_of_a_standing_robot_are_under_its_com():
    sim = build_simulation(load_scenario("walk", ["gait.start_s=2.0", "pushes=[]"]))
    run_simulation(sim, until_s=0.5)
    backend = sim.backend
    com = backend.measure().com_world
    cop, cmp_ = backend.measured_cop_world(), backend.measured_cmp_world()
    assert cop is not None and cmp_ is not None
    assert math.dist(cop, com) <= STATIC_TOLERANCE_M
    assert math.dist(cmp_, com) <= STATIC_TOLERANCE_M
    # With the feet in the air there is neither.
    backend.data.qpos[2] += 0.5
    mujoco.mj_forward(backend.model, backend.data)
    assert backend.measured_cop_world() is None
    assert backend.measured_cmp_world() is None


# A forward push in mid-swing of step 8 (0.5 m/s on the 60 kg biped).
FORWARD_PUSH = (
    "pushes=[{step: 8, phase: 0.5, direction: forward, magnitude_n: 300.0, duration_s: 0.1}]"
)


@functools.cache
def _single_support_errors(
    model: str, pushes: str = "pushes=[]"
) -> tuple[list[float], list[float]]:
    """|ground CoP - commanded CoP| and |CMP - commanded CoP| [m] at every single-support
    tick of a walk of the registered robot ``model`` (steady, or with ``pushes``)."""
    sim = build_simulation(
        load_scenario(
            "walk",
            ["gait.stop_s=null", "duration_s=6.0", pushes, f"simulator.model={model}"],
        )
    )
    cop_errors, cmp_errors, result = single_support_pivot_errors(sim)
    assert not result.fell
    assert len(cop_errors) > 500
    # The run's log holds the same ground CoP (timeseries.csv, timeseries.png).
    log = result.log
    stance = log.column("stance")
    single = (log.column("t_s") >= 2.0) & (stance >= 0.0)
    logged = np.hypot(
        log.column("ground_cop_x_m") - log.column("cop_x_m"),
        log.column("ground_cop_y_m") - log.column("cop_y_m"),
    )[single]
    assert abs(float(np.nanmedian(logged)) - float(np.median(cop_errors))) <= LOG_AGREEMENT_M
    return cop_errors, cmp_errors


def test_with_the_cop_task_the_whole_body_controller_achieves_the_commanded_stance_cop():
    """The stance leg's actuators put the ground's CoP where the controller asks (the
    whole-body QP's CoP task on the contact forces, mpc/wbc/tsid.py)."""
    cop_errors, _ = _single_support_errors(COP_TASK_ROBOT)
    assert float(np.median(cop_errors)) <= SINGLE_SUPPORT_COP_MEDIAN_M
    assert float(np.percentile(cop_errors, 95)) <= SINGLE_SUPPORT_COP_P95_M


# Through a push the tail is wider: the 95th percentile of the CoP's error in single
# support. Measured 2026-12-22: median 2.0 cm, 95th percentile 4.9 cm (unpushed, the same
# day: 1.9 and 3.6). [m]
PUSHED_COP_P95_M = 0.06


def test_with_the_cop_task_the_commanded_stance_cop_is_held_through_a_push():
    """Claim 6 under a disturbance: the same walk with a 0.5 m/s forward push in mid-swing,
    the commanded CoP moved by the controller to answer it."""
    cop_errors, _ = _single_support_errors(COP_TASK_ROBOT, FORWARD_PUSH)
    assert float(np.median(cop_errors)) <= SINGLE_SUPPORT_COP_MEDIAN_M
    assert float(np.percentile(cop_errors, 95)) <= PUSHED_COP_P95_M


def test_the_biped_as_shipped_achieves_the_commanded_pivot_as_its_cmp():
    """Without the CoP task the stance leg's actuators make the ground force's line pass
    through the CoM and the commanded pivot (the CMP): the CoM follows the LIPM."""
    cop_errors, cmp_errors = _single_support_errors("biped")
    assert float(np.median(cmp_errors)) <= SINGLE_SUPPORT_CMP_MEDIAN_M
    assert float(np.percentile(cmp_errors, 95)) <= SINGLE_SUPPORT_CMP_P95_M
    # ... while the ground's CoP is far off it: the two are not the same point here.
    assert float(np.median(cop_errors)) > 2 * SINGLE_SUPPORT_COP_MEDIAN_M


# 10 s: a second robot's stand_push, so in the slow suite (claim 6 itself is the
# single-support test above; the shipped biped's stand_push is in tests/run/test_standing.py).
@pytest.mark.slow
def test_with_the_cop_task_the_biped_still_catches_standing_pushes():
    """stand_push (8 pushes, capture steps) on MuJoCo with the CoP task: the fade near the
    sole's edge keeps it standing (without it, it fell at 18.2 s)."""
    sc = load_scenario(
        "stand_push", ["simulator.backend=mujoco", f"simulator.model={COP_TASK_ROBOT}"]
    )
    result = run_simulation(build_simulation(sc))
    assert not result.fell, result.fall_reason
    assert len(result.pushes) == 8


@pytest.mark.xfail(
    strict=True,
    reason="claim 6 as the ground's CoP is not met by the biped as shipped (wbc.w_cop 0): "
    "its CoP is 9.5 cm (median) from the commanded one in single support; the CoP task "
    "that meets it costs push recovery (docs/mujoco.md)",
)
def test_the_biped_as_shipped_achieves_the_commanded_stance_cop():
    cop_errors, _ = _single_support_errors("biped")
    assert float(np.median(cop_errors)) <= SINGLE_SUPPORT_COP_MEDIAN_M


def test_set_wbc_gains_changes_one_simulation_and_checks_the_values():
    sim = build_simulation(load_scenario("walk", ["pushes=[]"]))
    other = build_simulation(load_scenario("walk", ["pushes=[]"]))
    sim.backend.set_wbc_gains(w_cop=COP_TASK_WEIGHT)
    assert sim.backend.wbc_gains.w_cop == COP_TASK_WEIGHT
    assert other.backend.wbc_gains.w_cop == 0.0  # the description's gains are not touched
    with pytest.raises(ConfigError, match="w_cop"):
        sim.backend.set_wbc_gains(w_cop=-1.0)


def test_the_measured_cmp_agrees_with_the_com_acceleration():
    """Newton on the whole robot, independently of the contact forces: over one physics
    step the CoM's momentum changes by (ground force - weight) dt, so the CMP follows from
    the CoM's velocity before and after the step (the kinematics MuJoCo integrates)."""
    sim = build_simulation(load_scenario("walk", ["pushes=[]"]))
    run_simulation(sim, until_s=1.45)  # single support, the right foot swinging
    backend = sim.backend
    m, d = backend.model, backend.data
    mass = float(np.sum(m.body_mass))
    weight = np.array([0.0, 0.0, -m.opt.gravity[2]]) * mass
    checked = 0
    for _ in range(FD_STEPS):
        mujoco.mj_forward(m, d)  # the forces and kinematics of this state
        mujoco.mj_subtreeVel(m, d)
        v_before = d.subtree_linvel[0].copy()
        cmp_ = backend.measured_cmp_world()
        mujoco.mj_step(m, d)
        mujoco.mj_forward(m, d)
        mujoco.mj_subtreeVel(m, d)
        force = mass * (d.subtree_linvel[0] - v_before) / m.opt.timestep + weight
        com = d.subtree_com[0]
        # The CoM moved by v dt during the step: evaluate at the state the force acted in.
        com_before = com - v_before * m.opt.timestep
        cmp_kinematic = com_before[:2] - com_before[2] * force[:2] / force[2]
        assert cmp_ is not None
        assert math.dist(cmp_, cmp_kinematic) <= FD_CMP_TOL_M
        checked += 1
    assert checked == FD_STEPS
