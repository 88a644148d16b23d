"""The walking controller's crossing rule ([0096]) keeps the planned footstep only when
the swing foot can get there by the crossing time."""

from dataclasses import replace

import pytest

from mpc.config.loader import load_scenario
from mpc.control.controller import Phase
from mpc.control.timing import Rule
from mpc.geometry.swing_reach import swing_reach_box
from mpc.pattern.footstep import other_side
from mpc.run.runner import build_simulation, run_simulation
from mpc.sim.backend import FootState

# Early in step 3's swing: the crossing below is then well before the foot could arrive.
SWING_ELAPSED_S = 0.05
# The CP put this fraction of the way from the stance CoP to the pattern's threshold:
# the ray still meets the target trajectory at the threshold, but soon (forward push).
CP_FRACTION = 0.97
TICKS = 6


def _walking_controller():
    sc = load_scenario(
        "walk",
        [
            "simulator.backend=lipm",
            "pushes=[]",
            "controller.step_chooser=analytic",  # the crossing rule decides alone
            "controller.disturbance_threshold_mps2=1000",  # the CP jump is no push here
        ],
    )
    sim = build_simulation(sc)
    t3 = sc.gait.start_s + sc.gait.initiation_s + 3 * sc.gait.swing_period_s
    run_simulation(sim, until_s=t3 + SWING_ELAPSED_S)
    assert sim.controller.status.phase is Phase.WALKING
    return sim


@pytest.mark.parametrize("foot_at", ["lift-off", "planned footstep"])
def test_crossing_keeps_the_footstep_only_if_the_swing_foot_arrives(foot_at):
    sim = _walking_controller()
    ctrl, backend = sim.controller, sim.backend
    st = ctrl.status
    swing_side = other_side(st.stance_side)
    p0, theta0 = ctrl.stance.cop_world, st.pattern_threshold_world
    planned = ctrl.plan[0].footstep
    cp = tuple(p + CP_FRACTION * (th - p) for p, th in zip(p0, theta0, strict=True))
    meas = backend.measure()
    swing = meas.foot(swing_side)
    foot_pos = swing.pos_world if foot_at == "lift-off" else planned.pos_world
    foot = FootState(foot_pos, swing.heading_rad, in_contact=False, vel_world=(0.0, 0.0))
    # Independent of the controller: can a foot at rest there reach the planned footstep
    # within the earliest contact the swing limits allow?
    robot = ctrl.robot
    earliest_s = max(robot.min_swing_s - st.swing_elapsed_s, robot.touchdown_latency_s)
    lo, hi = swing_reach_box(foot_pos, (0.0, 0.0), earliest_s, robot.swing_max_accel_mps2)
    reachable = all(lo[k] <= planned.pos_world[k] <= hi[k] for k in range(2))
    assert reachable == (foot_at == "planned footstep")
    rules = []
    for i in range(TICKS):
        m = replace(
            meas,
            t_s=meas.t_s + i * backend.control_period_s,
            cp_world=cp,
            **{swing_side: foot},
        )
        ctrl.step(m)
        rules.append(st.rule)
    if reachable:
        assert rules[-1] is Rule.CROSSING
        tol_m = sim.scenario.controller.crossing_tolerance_m
        assert st.threshold_world == pytest.approx(theta0, abs=tol_m)
    else:
        # The footstep and its time are chosen in the step constraint region instead.
        assert rules[-1] is Rule.ADJUST
