"""Scenario loading: every shipped file is valid; bad input names the field."""

import textwrap

import pytest

from mpc.config.loader import list_scenarios, load_scenario, scenario_to_yaml
from mpc.errors import ConfigError, ScenarioNotFoundError

REQUIRED = {
    "walk",
    "trot",
    "trot_turn",
    "trot_speed_change",
    "trot_push",
    "speed_change",
    "turn",
    "stop_and_go",
    "push_forward",
    "push_backward",
    "push_inward",
    "push_outward",
}


def test_shipped_scenarios_load():
    names = set(list_scenarios())
    assert names >= REQUIRED
    for name in names:
        sc = load_scenario(name)
        assert sc.name == name


def write(tmp_path, text, name="bad.yaml"):
    path = tmp_path / name
    path.write_text(textwrap.dedent(text))
    return path


@pytest.mark.parametrize(
    "text, field, words",
    [
        ("gait:\n  sped_mps: 0.3\n", "gait.sped_mps", "allowed: speed_mps"),
        ("gait:\n  speed_mps: fast\n", "gait.speed_mps", "must be a number"),
        ("robot:\n  com_height_m: -0.8\n", "robot.com_height_m", "must be in [0.05, 5] m"),
        ("robot:\n  reach: {forward_m: 0.1}\n", "robot.reach", "outside the reach region"),
        ("controller:\n  timing: sometimes\n", "controller.timing", "'mechanical', 'clock'"),
        ("pushes:\n  - {t_s: 1.0}\n", "pushes[0].force_n", "give either force_n"),
        ("simulator:\n  backend: bullet\n", "simulator.backend", "'lipm'"),
    ],
)
def test_bad_fields_are_named(tmp_path, text, field, words):
    path = write(tmp_path, text)
    with pytest.raises(ConfigError) as info:
        load_scenario(str(path))
    msg = str(info.value)
    assert str(path) in msg and field in msg and words in msg, msg


def test_extends_merges_mappings_over_the_base(tmp_path):
    write(tmp_path, "gait: {speed_mps: 0.3, step_width_m: 0.25}\nduration_s: 5.0\n", "base.yaml")
    path = write(tmp_path, "extends: base.yaml\ngait: {speed_mps: 0.4}\n", "child.yaml")
    sc = load_scenario(str(path))
    assert sc.name == "child"
    assert sc.gait.speed_mps == 0.4  # the child's value
    assert sc.gait.step_width_m == 0.25 and sc.duration_s == 5.0  # the base's


def test_shipped_trot_variants_extend_the_trot():
    trot = load_scenario("trot")
    turn = load_scenario("trot_turn")
    assert turn.simulator.model == "quadruped" and turn.robot == trot.robot
    assert turn.gait.commands and not trot.gait.commands


def test_extends_in_a_loop_is_an_error(tmp_path):
    write(tmp_path, "extends: b.yaml\n", "a.yaml")
    path = write(tmp_path, "extends: a.yaml\n", "b.yaml")
    with pytest.raises(ConfigError, match="loop"):
        load_scenario(str(path))


def test_unreadable_yaml(tmp_path):
    path = write(tmp_path, "gait: [unclosed\n")
    with pytest.raises(ConfigError, match="not valid YAML"):
        load_scenario(str(path))


def test_unknown_scenario_lists_names():
    with pytest.raises(ScenarioNotFoundError, match="walk"):
        load_scenario("no_such_scenario")


def test_overrides_are_validated():
    sc = load_scenario("walk", ["gait.speed_mps=0.3", "pushes.0.magnitude_n=100"])
    assert sc.gait.speed_mps == 0.3 and sc.pushes[0].magnitude_n == 100
    with pytest.raises(ConfigError, match=r"gait\.sped_mps.*allowed"):
        load_scenario("walk", ["gait.sped_mps=0.3"])
    with pytest.raises(ConfigError, match="FIELD=VALUE"):
        load_scenario("walk", ["gait.speed_mps"])
    with pytest.raises(ConfigError, match="must be a number"):
        load_scenario("walk", ["gait.speed_mps=abc"])


def test_show_round_trips(tmp_path):
    sc = load_scenario("turn")
    path = tmp_path / "turn_copy.yaml"
    path.write_text(scenario_to_yaml(sc))
    again = load_scenario(str(path))
    assert again == sc
