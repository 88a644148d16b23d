"""Footstep patterns from velocity commands and waypoint paths."""

import math

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from mpc.config.schema import (
    MAX_TURN_PER_STEP_RAD,
    CommandChange,
    GaitConfig,
    nominal_liftoffs_s,
)
from mpc.pattern.commands import BodyPose, VelocitySchedule, WaypointFollower, command_source
from mpc.pattern.planner import FootstepPlanner

START = BodyPose((0.0, 0.0), 0.0)


def first_liftoff_s(gait: GaitConfig) -> float:
    """The nominal gait's first swing start (after ``start_s`` and the weight shift). [s]"""
    return nominal_liftoffs_s(gait, 1)[0][0]


def walk_headings(gait: GaitConfig, step_s: float, until_s: float) -> list[float]:
    """Footstep headings when every step takes ``step_s`` instead of the nominal period,
    replanned from each landed footstep as the controller does. [rad]"""
    planner = planner_for(gait)
    stance = planner.footstep_at(START, "right", gait.swing_period_s)
    t = first_liftoff_s(gait)
    headings = []
    while t < until_s:
        stance = planner.plan(stance, t, 1)[0].footstep
        headings.append(stance.heading_rad)
        t += step_s
    return headings


def planner_for(gait: GaitConfig) -> FootstepPlanner:
    return FootstepPlanner(gait, command_source(gait, START))


def test_straight_pattern_stride_and_width():
    gait = GaitConfig(speed_mps=0.5, step_width_m=0.2, swing_period_s=0.5)
    planner = planner_for(gait)
    stance = planner.footstep_at(START, "right", 0.5)
    steps = [ps.footstep for ps in planner.plan(stance, 0.0, 6)]
    assert [f.side for f in steps] == ["left", "right"] * 3
    prev = stance
    for f in steps:
        assert f.pos_world[0] - prev.pos_world[0] == pytest.approx(0.25)  # stride = v T
        assert abs(f.pos_world[1] - prev.pos_world[1]) == pytest.approx(0.2)
        prev = f


def test_turning_rotates_headings():
    gait = GaitConfig(speed_mps=0.4, yaw_rate_radps=0.4, swing_period_s=0.5)
    planner = planner_for(gait)
    stance = planner.footstep_at(START, "right", 0.5)
    steps = [ps.footstep for ps in planner.plan(stance, first_liftoff_s(gait), 5)]
    for k, f in enumerate(steps, start=1):
        assert f.heading_rad == pytest.approx(0.2 * k)
    # Left turn: the path curves toward +y.
    assert steps[-1].pos_world[1] > 0.2


def test_scheduled_stop_ends_plan_with_stop_step():
    gait = GaitConfig(speed_mps=0.5, stop_s=1.2, swing_period_s=0.5)
    planner = planner_for(gait)
    stance = planner.footstep_at(START, "right", 0.5)
    steps = [ps.footstep for ps in planner.plan(stance, 0.0, 8)]
    assert steps[-1].is_stop
    assert not any(f.is_stop for f in steps[:-1])
    last, before = steps[-1], steps[-2]
    assert last.pos_world[0] == pytest.approx(before.pos_world[0])  # alongside
    mid = (
        (last.pos_world[0] + before.pos_world[0]) / 2,
        (last.pos_world[1] + before.pos_world[1]) / 2,
    )
    assert last.cop_world == pytest.approx(mid)


def test_speed_and_period_changes():
    gait = GaitConfig(
        speed_mps=0.3,
        commands=[
            CommandChange(t_s=1.0, speed_mps=0.6),
            CommandChange(t_s=2.0, swing_period_s=0.4),
        ],
    )
    sched = VelocitySchedule(gait)
    assert sched.command(0.5, START).speed_mps == 0.3
    assert sched.command(1.5, START).speed_mps == 0.6
    c = sched.command(2.5, START)
    assert (c.speed_mps, c.swing_period_s) == (0.6, 0.4)


def test_waypoint_follower_turns_toward_and_stops_at_goal():
    gait = GaitConfig(speed_mps=0.4, waypoints=[[2.0, 0.0], [2.0, 2.0]])
    follow = WaypointFollower(gait, (0.0, 0.0))
    ahead = follow.command(0.0, BodyPose((0.5, 0.0), 0.0))
    assert ahead.speed_mps > 0.3 and abs(ahead.yaw_rate_radps) < 0.5
    corner = follow.command(0.0, BodyPose((2.0, 0.2), 0.0))
    assert corner.yaw_rate_radps > 0  # turn left toward (2, 2)
    assert follow.command(0.0, BodyPose((2.0, 1.95), math.pi / 2)).stop


def test_zero_velocity_steps_in_place_and_only_a_stop_command_stops():
    gait = GaitConfig(
        speed_mps=0.0,
        swing_period_s=0.5,
        commands=[CommandChange(t_s=2.0, stop=True), CommandChange(t_s=3.0, stop=False)],
    )
    planner = planner_for(gait)
    stance = planner.footstep_at(START, "right", 0.5)
    steps = [ps.footstep for ps in planner.plan(stance, 0.0, 10)]
    # Four steps on the spot (swings from 0, 0.5, 1, 1.5 s), then the stop step at 2 s.
    assert [f.is_stop for f in steps] == [False] * 4 + [True]
    for f in steps[:4]:
        assert f.pos_world[0] == pytest.approx(0.0, abs=1e-12)
        assert abs(f.pos_world[1]) == pytest.approx(0.5 * gait.step_width_m)
    sched = VelocitySchedule(gait)
    assert not sched.command(1.0, START).stop
    assert sched.command(2.5, START).stop
    restarted = sched.command(3.5, START)
    assert not restarted.stop and restarted.speed_mps == 0.0  # stepping in place again


@pytest.mark.parametrize(
    ("speed", "lateral", "yaw"), [(-0.2, 0.0, 0.0), (0.0, 0.2, 0.0), (0.0, -0.2, -0.3)]
)
def test_negative_and_sideways_commands_move_the_pattern_that_way(speed, lateral, yaw):
    gait = GaitConfig(
        speed_mps=speed, lateral_speed_mps=lateral, yaw_rate_radps=yaw, swing_period_s=0.5
    )
    planner = planner_for(gait)
    stance = planner.footstep_at(START, "right", 0.5)
    steps = [ps.footstep for ps in planner.plan(stance, first_liftoff_s(gait), 2)]
    # Two steps: one period of body motion per step, measured at the body (feet midpoint).
    body = planner.body_of(steps[1])
    start = planner.body_of(planner.footstep_at(START, "left", 0.5))
    moved = (body.pos_world[0] - start.pos_world[0], body.pos_world[1] - start.pos_world[1])
    if yaw == 0.0:
        assert moved == pytest.approx((2 * 0.5 * speed, 2 * 0.5 * lateral), abs=1e-12)
    assert body.heading_rad == pytest.approx(2 * 0.5 * yaw)
    assert not any(f.is_stop for f in steps)


@settings(max_examples=40, deadline=None)
@given(
    cadence=st.floats(0.8, 1.25),
    turn_from_s=st.floats(1.0, 3.0),
    turn_for_s=st.floats(0.5, 4.0),
    yaw=st.floats(-0.8, 0.8),
)
def test_turn_reaches_the_commanded_heading_whatever_the_cadence(
    cadence, turn_from_s, turn_for_s, yaw
):
    """A turn command held for a time turns the footsteps by yaw rate x that time, as
    integrated here in closed form, whether steps are shorter or longer than nominal."""
    gait = GaitConfig(
        speed_mps=0.3,
        swing_period_s=0.45,
        commands=[
            CommandChange(t_s=turn_from_s, yaw_rate_radps=yaw),
            CommandChange(t_s=turn_from_s + turn_for_s, yaw_rate_radps=0.0),
        ],
    )
    end_s = turn_from_s + turn_for_s
    headings = walk_headings(gait, cadence * gait.swing_period_s, end_s + 4.0)
    assert all(math.isfinite(h) for h in headings)
    # Steps that start after the window (plus the catch-up of a slow cadence) are there.
    assert headings[-1] == pytest.approx(yaw * turn_for_s, abs=1e-9)
    # No step turns more than the per-step limit.
    turns = [abs(b - a) for a, b in zip([0.0, *headings], headings, strict=False)]
    assert max(turns) <= MAX_TURN_PER_STEP_RAD + 1e-12


def test_commanded_heading_does_not_turn_while_standing_or_shifting_weight():
    """Standing before ``start_s``, stopped, and each weight shift count no turn."""
    gait = GaitConfig(
        speed_mps=0.2,
        yaw_rate_radps=0.5,
        start_s=0.3,
        initiation_s=0.4,
        commands=[CommandChange(t_s=2.0, stop=True), CommandChange(t_s=3.0, stop=False)],
    )
    sched = VelocitySchedule(gait, start_heading_rad=0.25)
    assert sched.heading_rad(0.7) == pytest.approx(0.25)  # walking starts at 0.3 + 0.4
    assert sched.heading_rad(2.0) == pytest.approx(0.25 + 0.5 * 1.3)
    assert sched.heading_rad(3.4) == pytest.approx(0.25 + 0.5 * 1.3)  # stop + weight shift
    assert sched.heading_rad(4.4) == pytest.approx(0.25 + 0.5 * 2.3)


def test_a_heading_far_behind_is_caught_up_at_the_per_step_limit():
    gait = GaitConfig(speed_mps=0.2, yaw_rate_radps=0.5, swing_period_s=0.5)
    sched = VelocitySchedule(gait)
    cmd = sched.command(10.0, BodyPose((0.0, 0.0), 0.0))  # 4.9 rad due: -1.38 wrapped
    assert abs(cmd.yaw_rate_radps) * cmd.swing_period_s == pytest.approx(MAX_TURN_PER_STEP_RAD)
