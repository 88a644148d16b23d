"""Footstep patterns from velocity commands and waypoint paths."""

import math

import pytest

from mpc.config.schema import CommandChange, GaitConfig
from mpc.pattern.commands import BodyPose, VelocitySchedule, WaypointFollower, command_source
from mpc.pattern.planner import FootstepPlanner

START = BodyPose((0.0, 0.0), 0.0)


def planner_for(gait: GaitConfig) -> FootstepPlanner:
    return FootstepPlanner(gait, command_source(gait, START.pos_world))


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
    steps = [ps.footstep for ps in planner.plan(stance, 0.0, 5)]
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
    assert follow.command(0.0, BodyPose((2.0, 1.95), math.pi / 2)).is_still
