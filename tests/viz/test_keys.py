"""``mpc view``'s steering (issue 16 item 2), without a display: the key-to-command mapping
and the overlay; and a person's push, injected as the viewer applies it (MuJoCo's own
perturbation force), shows up in summary.json like a scripted one."""

import json
import math

import numpy as np
import pytest

from mpc.config.loader import load_scenario
from mpc.control.controller import ControllerStatus
from mpc.output import write_run
from mpc.pattern.live import LiveCommands
from mpc.run.runner import build_simulation, run_simulation
from mpc.viz.keys import (
    FORWARD_STEP_MPS,
    KEY_DOWN,
    KEY_LEFT,
    KEY_RIGHT,
    KEY_SPACE,
    KEY_UP,
    LATERAL_STEP_MPS,
    YAW_STEP_RADPS,
    apply_key,
    status_lines,
)
from mpc.viz.perturb import perturbation_wrench, pull_toward


def _live() -> LiveCommands:
    return LiveCommands(load_scenario("walk", ["gait.speed_mps=0.3"]))


@pytest.mark.parametrize(
    "key, change",
    [
        (KEY_UP, (FORWARD_STEP_MPS, 0.0, 0.0)),
        (ord("W"), (FORWARD_STEP_MPS, 0.0, 0.0)),
        (KEY_DOWN, (-FORWARD_STEP_MPS, 0.0, 0.0)),
        (ord("S"), (-FORWARD_STEP_MPS, 0.0, 0.0)),
        (KEY_LEFT, (0.0, LATERAL_STEP_MPS, 0.0)),
        (ord("A"), (0.0, LATERAL_STEP_MPS, 0.0)),
        (KEY_RIGHT, (0.0, -LATERAL_STEP_MPS, 0.0)),
        (ord("D"), (0.0, -LATERAL_STEP_MPS, 0.0)),
        (ord("Q"), (0.0, 0.0, YAW_STEP_RADPS)),
        (ord("E"), (0.0, 0.0, -YAW_STEP_RADPS)),
    ],
)
def test_each_key_changes_the_command_by_its_step(key, change):
    live = _live()
    before = np.array(live.current_velocity)
    assert apply_key(key, live) is not None
    np.testing.assert_allclose(np.array(live.current_velocity) - before, change, atol=1e-12)


def test_space_stops_and_starts_and_other_keys_do_nothing():
    live = _live()
    assert apply_key(KEY_SPACE, live) == "stop / walk"
    assert live.current.stop
    assert apply_key(KEY_SPACE, live) == "stop / walk"
    assert not live.current.stop and live.current.speed_mps == 0.3
    before = live.current_velocity
    assert apply_key(ord("X"), live) is None
    assert live.current_velocity == before


def test_holding_a_key_stops_at_the_limit_with_a_warning_and_no_error():
    live = _live()
    with pytest.warns(UserWarning, match="clipped"):
        for _ in range(100):
            apply_key(KEY_UP, live)
    assert live.current_velocity[0] == pytest.approx(live.limits.speed_mps[1])


def test_the_overlay_shows_the_command_and_the_timing_state():
    live = _live()
    left, right = status_lines(live, ControllerStatus(time_to_threshold_s=0.123), 2)
    assert len(left.splitlines()) == len(right.splitlines())
    assert "+0.30 m/s" in right and "123 ms" in right and "standing" in right
    live.stop()
    assert "stopped" in status_lines(live, ControllerStatus(), 0)[1]


def test_a_push_applied_as_the_viewer_applies_it_is_in_the_summary(tmp_path):
    sc = load_scenario("walk", ["gait.stop_s=null", "duration_s=6.0", "pushes=[]"])
    sim = build_simulation(sc)
    backend = sim.backend
    torso = backend.model.body("torso").id
    # A mouse drag pulling the torso 5 cm to the left for 0.1 s.
    start_s, end_s = 3.0, 3.1

    def mouse(t_s: float) -> None:
        if start_s <= t_s < end_s:
            pert = pull_toward(backend.model, backend.data, torso, np.array([0.0, 0.05, 0.0]))
            backend.set_user_force(*perturbation_wrench(backend.model, backend.data, pert))
        else:
            backend.set_user_force(-1, None)

    result = run_simulation(sim, observer=mouse)
    assert not result.fell, result.fall_reason
    (push,) = result.pushes
    assert push.direction == "person"
    assert push.t_s == pytest.approx(start_s, abs=0.01)
    assert push.duration_s == pytest.approx(end_s - start_s, abs=0.01)
    assert push.force_world_n[1] > 10.0  # toward the cursor, left
    # The velocity change is the impulse over the robot's mass: the logged force, summed.
    impulse_y = float(np.sum(result.log.column("push_fy_n"))) * backend.control_period_s
    assert push.dv_world_mps[1] == pytest.approx(impulse_y / sim.scenario.robot.mass_kg, rel=1e-9)
    out = tmp_path / "run"
    write_run(result, out, plots=False)
    summary = json.loads((out / "summary.json").read_text())
    (logged,) = summary["pushes"]
    assert logged["direction"] == "person"
    assert math.isclose(logged["dv_mps"], push.dv_mps)
