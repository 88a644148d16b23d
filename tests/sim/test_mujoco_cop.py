"""The CoP the MuJoCo ground actually exerts (``MujocoSimulator.measured_cop_world``, the
contact forces' weighted mean) and the CoP the controller commands (patent claim 6,
issue 16 item 3)."""

import math

import mujoco
import numpy as np
import pytest

from mpc.config.loader import load_scenario
from mpc.run.runner import build_simulation, run_simulation

# Standing still, the CoP is under the CoM (static equilibrium, a slowly settling robot). [m]
STATIC_TOLERANCE_M = 0.003
# Claim 6: the commanded stance CoP achieved during single support [m]: median and 95th
# percentile of the error. Measured 2026-12-18 on walk: with the CoP task at 1e6, 1.9 and
# 3.7 cm; as shipped (w_cop 0: the CoP follows from the CoM task alone), 9.5 and 11 cm.
SINGLE_SUPPORT_COP_MEDIAN_M = 0.025
SINGLE_SUPPORT_COP_P95_M = 0.05
# The CoP task's weight that achieves it (wbc.w_cop). Not the biped's default: with it,
# stand_push falls on MuJoCo (at 1e6 at 18.2 s, at 6e5 at 7.6 s; at 3e5 it stands but
# the CoP is 5.4 cm off). [-]
COP_TASK_WEIGHT = 1e6


def test_the_measured_cop_of_a_standing_robot_is_under_its_com():
    sim = build_simulation(load_scenario("walk", ["gait.start_s=2.0", "pushes=[]"]))
    run_simulation(sim, until_s=0.5)
    backend = sim.backend
    com = backend.measure().com_world
    cop = backend.measured_cop_world()
    assert cop is not None
    assert math.dist(cop, com) <= STATIC_TOLERANCE_M
    # With the feet in the air there is no CoP.
    backend.data.qpos[2] += 0.5
    mujoco.mj_forward(backend.model, backend.data)
    assert backend.measured_cop_world() is None


def _single_support_cop_errors(w_cop: float | None) -> list[float]:
    """|ground CoP - commanded CoP| [m] at every single-support tick of a steady walk,
    with the CoP task's weight ``w_cop`` (None: the biped's own)."""
    sim = build_simulation(
        load_scenario("walk", ["gait.stop_s=null", "duration_s=6.0", "pushes=[]"])
    )
    backend = sim.backend
    if w_cop is not None:
        backend.set_wbc_gains(w_cop=w_cop)
    errors: list[float] = []

    def observe(t_s: float) -> None:
        m = backend.measure()
        if t_s < 2.0 or m.left.in_contact == m.right.in_contact:
            return  # single support of the steady walk only
        cop = backend.measured_cop_world()
        if cop is not None:
            errors.append(math.dist(cop, backend.cop_world))

    result = run_simulation(sim, observer=observe)
    assert not result.fell
    assert len(errors) > 500
    return errors


def test_with_the_cop_task_the_whole_body_controller_achieves_the_commanded_stance_cop():
    """The stance leg's actuators put the ground's CoP where the controller asks (the
    whole-body QP's CoP task on the contact forces, mpc/wbc/tsid.py)."""
    errors = _single_support_cop_errors(COP_TASK_WEIGHT)
    assert float(np.median(errors)) <= SINGLE_SUPPORT_COP_MEDIAN_M
    assert float(np.percentile(errors, 95)) <= SINGLE_SUPPORT_COP_P95_M


@pytest.mark.xfail(
    strict=True,
    reason="claim 6 not met by the biped as shipped (wbc.w_cop 0): its CoP is 9.5 cm "
    "(median) from the commanded one in single support; the CoP task that achieves it "
    "makes stand_push fall on MuJoCo",
)
def test_the_biped_as_shipped_achieves_the_commanded_stance_cop():
    errors = _single_support_cop_errors(None)
    assert float(np.median(errors)) <= SINGLE_SUPPORT_COP_MEDIAN_M
