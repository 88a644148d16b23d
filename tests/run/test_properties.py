"""Closed-loop invariants over random pushes (hypothesis)."""

import copy

import numpy as np
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from mpc.config.schema import PushConfig, Scenario
from mpc.geometry.regions import reach_polygon_world
from mpc.run.runner import run_scenario
from tests.helpers import touchdowns_with_stance

BASE = Scenario(name="prop", duration_s=7.0)
BASE.validate()


@settings(max_examples=25, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(
    direction_deg=st.floats(0.0, 360.0),
    dv_mps=st.floats(0.0, 2.5),
    phase=st.floats(0.0, 1.0),
    timing=st.sampled_from(["mechanical", "clock"]),
    noise_m=st.sampled_from([0.0, 0.003]),
    chooser=st.sampled_from(["mpc", "analytic"]),
    point_feet=st.booleans(),
    impulse=st.booleans(),
)
def test_footsteps_reachable_and_no_nan(
    direction_deg, dv_mps, phase, timing, noise_m, chooser, point_feet, impulse
):
    sc = copy.deepcopy(BASE)
    sc.controller.timing = timing
    sc.controller.step_chooser = chooser
    sc.simulator.cp_noise_std_m = noise_m
    if point_feet:
        sc.robot.foot_length_m = sc.robot.foot_width_m = 0.0
    push = {"impulse_mps": dv_mps} if impulse else {"magnitude_n": dv_mps * sc.robot.mass_kg / 0.1}
    sc.pushes = [PushConfig(step=4, phase=phase, direction_deg=direction_deg, **push)]
    sc.validate()
    result = run_scenario(sc)
    assert np.all(np.isfinite(result.log.data[:, :13]))
    for td, stance in touchdowns_with_stance(result):
        # The controller never asks for a step the leg cannot make.
        assert not td.reach_clipped
        region = reach_polygon_world(sc.robot.reach, stance)
        assert region.contains(tuple(td.actual_xy), tol_m=1e-9)
        assert sc.robot.min_swing_s - 1e-9 <= td.swing_duration_s <= sc.robot.max_swing_s + 2e-3
