"""Every bad input is a ConfigError (exit 2) that names its true source; numbers in every
spelling; plausible ranges documented and enforced (issue 11)."""

import dataclasses
import re
from pathlib import Path

import pytest

from mpc.analysis.push_limit import DV_MAX_MPS
from mpc.cli import main
from mpc.config import schema
from mpc.config.loader import load_scenario
from mpc.config.ranges import RANGE_KEY, field_range, unit_of
from mpc.config.terrain import FootholdConfig, StairsConfig, SteppingStonesConfig
from mpc.errors import ConfigError

ROOT = Path(__file__).resolve().parents[2]
LIPM = ["simulator.backend=lipm"]


def error_of(name_or_path, overrides=()) -> ConfigError:
    with pytest.raises(ConfigError) as info:
        load_scenario(name_or_path, list(overrides))
    return info.value


@pytest.mark.parametrize(
    "text, value",
    [("1e-3", 1e-3), ("1E-3", 1e-3), (".5e-2", 5e-3), ("+5e-3", 5e-3), ("0.005", 5e-3)],
)
def test_numbers_in_every_spelling(tmp_path, text, value):
    sc = load_scenario("walk", [*LIPM, f"controller.lead_s={text}"])
    assert sc.controller.lead_s == pytest.approx(value)
    path = tmp_path / "n.yaml"
    path.write_text(f"controller: {{lead_s: {text}}}\nduration_s: 1e1\n")
    sc = load_scenario(str(path))
    assert sc.controller.lead_s == pytest.approx(value) and sc.duration_s == 10.0


def test_integral_floats_are_counts():
    assert (
        load_scenario(
            "walk", [*LIPM, "controller.adjust_candidates=4e1"]
        ).controller.adjust_candidates
        == 40
    )


def test_a_huge_number_is_out_of_range_not_a_string():
    err = error_of("walk", [*LIPM, "robot.mass_kg=1e30"])
    assert err.field == "robot.mass_kg" and "must be in [0.5, 1000] kg" in err.reason


def test_duplicate_keys_and_empty_files_are_rejected(tmp_path):
    dup = tmp_path / "dup.yaml"
    dup.write_text("gait:\n  speed_mps: 0.3\n  speed_mps: 0.4\n")
    err = error_of(str(dup))
    assert err.source == str(dup) and "given twice (lines 2 and 3)" in err.reason
    for text in ("", "# nothing but a comment\n"):
        empty = tmp_path / "empty.yaml"
        empty.write_text(text)
        err = error_of(str(empty))
        assert err.source == str(empty) and "empty" in err.reason


@pytest.mark.parametrize(
    "override, field",
    [
        ("robot.com_height_m=1.0e-6", "robot.com_height_m"),
        ("duration_s=1.0e+9", "duration_s"),
        ("simulator.physics_rate_hz=.inf", "simulator.physics_rate_hz"),
        ("controller.adjust_candidates=1000000", "controller.adjust_candidates"),
        ("gait.yaw_rate_radps=100", "gait.yaw_rate_radps"),
        ("gait.yaw_rate_radps=2.0", "gait.yaw_rate_radps"),  # 1 rad per step
        ("robot.foot_length_m=5", "robot.foot_length_m"),
        ("robot.reach.lateral_max_m=.inf", "robot.reach.lateral_max_m"),
        ("controller.mpc.timing_weight=.inf", "controller.mpc.timing_weight"),
        ("robot.max_swing_s=.inf", "robot.max_swing_s"),
        ("robot.reach.forward_m=1.2", "robot.reach"),  # beyond what the leg holds
        ("pushes.0.step=10000", "pushes[0].step"),
        ("pushes=[{t_s: 1000, force_n: [10, 0]}]", "pushes[0].t_s"),
        ("pushes=[{t_s: 1, force_n: [10, 0], impulse_mps: 0.2}]", "pushes[0].impulse_mps"),
        (
            "pushes=[{t_s: 1, direction: inward, magnitude_n: 9, impulse_mps: 0.2}]",
            "pushes[0].magnitude_n",
        ),
        ("pushes=[{t_s: 1, direction: inward}]", "pushes[0].magnitude_n"),
        ("gait.commands=[{t_s: 1, stop: maybe}]", "gait.commands[0].stop"),
        ("gait.stop_s=2.0", "gait.stop_s"),  # stopped long before the push at step 8
        ("gait.cop_offset_forward_m=0.2", "gait.cop_offset_forward_m"),  # off the sole
        ("name=../x", "name"),
        ("seed=-1", "seed"),
        ("faults=[{kind: torque_derating, torque_scale: 0.5}]", "faults[0].kind"),
        ("faults=[{kind: cp_bias, std_m: 0.1}]", "faults[0].std_m"),
        ("faults=[{kind: actuation_latency, latency_s: 0.01, t_s: 2}]", "faults[0].t_s"),
    ],
)
def test_nonsense_is_rejected_naming_the_set_flag(override, field):
    err = error_of("push_forward", [override])
    assert err.field == field, err
    assert err.source == f"--set {override}", err


def test_obstacle_over_the_start_feet_is_rejected():
    patch = "obstacles=[{vertices: [[-0.1, 0.05], [0.1, 0.05], [0.1, 0.2], [-0.1, 0.2]]}]"
    err = error_of("push_forward", [patch])
    assert err.field == "obstacles[0].vertices" and "starts on" in err.reason


@pytest.mark.parametrize("sim", [LIPM, []])  # walk runs on MuJoCo by default
def test_soles_wider_than_the_step_width_are_an_error_naming_both_fields(sim):
    err = error_of("walk", [*sim, "robot.foot_width_m=0.5"])
    assert err.field == "robot.foot_width_m" and "gait.step_width_m" in err.also
    assert "overlap" in err.reason and "0.2 m apart" in err.reason
    load_scenario("walk", [*LIPM, "robot.foot_width_m=0.19"])  # narrower: fine


def test_a_push_after_the_run_ends_names_the_push_and_how_to_drop_it():
    for name, push in (("walk", "pushes[1]"), ("g1_push", "pushes[1]")):
        err = error_of(name, ["duration_s=6"])
        assert push in err.reason and "--set pushes=[]" in err.reason, err
    load_scenario("walk", ["duration_s=6", "pushes=[]"])  # the fix it names works


def test_lateral_speed_is_named_when_it_is_the_cause():
    err = error_of("push_forward", ["gait.lateral_speed_mps=0.3"])
    assert err.field == "gait.lateral_speed_mps" and err.source.startswith("--set")


def test_a_cross_field_error_names_the_field_that_was_set():
    err = error_of("push_forward", ["robot.com_height_m=1.2"])
    assert err.field == "robot.com_height_m" and err.source == "--set robot.com_height_m=1.2"
    assert "leg_length_m (1.0) must exceed com_height_m (1.2)" in err.reason


def test_a_bad_key_in_a_parent_is_blamed_on_the_parent(tmp_path):
    (tmp_path / "base.yaml").write_text("gait:\n  sped_mps: 0.3\n")
    child = tmp_path / "child.yaml"
    child.write_text("extends: base.yaml\nduration_s: 5.0\n")
    err = error_of(str(child))
    assert err.source == str(tmp_path / "base.yaml") and err.field == "gait.sped_mps"


def test_a_bad_value_in_the_child_is_blamed_on_the_child(tmp_path):
    (tmp_path / "base.yaml").write_text("gait:\n  speed_mps: 0.3\n")
    child = tmp_path / "child.yaml"
    child.write_text("extends: base.yaml\ngait: {speed_mps: fast}\n")
    assert error_of(str(child)).source == str(child)


def test_a_missing_parent_names_the_file_and_field(tmp_path):
    child = tmp_path / "child.yaml"
    child.write_text("extends: no_such_parent\n")
    err = error_of(str(child))
    assert err.source == str(child) and err.field == "extends"
    assert "no_such_parent" in err.reason


def test_a_bad_set_value_blames_the_flag_not_the_file():
    err = error_of("push_forward", ["gait.speed_mps=abc"])
    assert err.source == "--set gait.speed_mps=abc" and err.field == "gait.speed_mps"


def test_model_fields_on_mujoco_are_the_models_or_an_error():
    err = error_of("walk", ["robot.mass_kg=72"])
    assert err.field == "robot.mass_kg" and "read from the biped model" in err.reason
    assert err.source == "--set robot.mass_kg=72"
    sc = load_scenario("walk")
    assert sc.robot.mass_kg == pytest.approx(60.0) and sc.robot.com_height_m < 0.81
    again = load_scenario("walk", ["robot.mass_kg=60.0"])  # repeating the model is fine
    assert again.robot == sc.robot
    assert load_scenario("walk", LIPM).robot.com_height_m == 0.85  # the LIPM's default


def test_a_swing_acceleration_beyond_the_legs_is_an_error_on_mujoco():
    err = error_of("walk", ["robot.swing_max_accel_mps2=900"])
    assert err.field == "robot.swing_max_accel_mps2" and "can give" in err.reason
    assert err.source == "--set robot.swing_max_accel_mps2=900"
    # The biped's legs give 193 m/s^2 at least (tests/multibody/test_swing_capacity.py).
    within = load_scenario("walk", ["robot.swing_max_accel_mps2=150"])
    assert within.robot.swing_max_accel_mps2 == 150
    assert load_scenario("walk", [*LIPM, "robot.swing_max_accel_mps2=900"])  # no legs there


def test_physics_rate_is_honoured_on_mujoco():
    from mpc.run.runner import build_simulation

    sim = build_simulation(load_scenario("walk", ["simulator.physics_rate_hz=2000"]))
    assert sim.backend.model.opt.timestep == pytest.approx(1.0 / 2000.0)
    assert sim.backend.control_period_s == pytest.approx(6 * 0.0005)


@pytest.mark.parametrize(
    "argv, words",
    [
        (["sweep", "--directions", "abc"], "must be a whole number, got 'abc'"),
        (["sweep", "--step", "-1"], "must be in [0, 200], got -1"),
        (["sweep", "--step", "10000"], "must be in [0, 200], got 10000"),
        (["sweep", "--scan-step", "1e-9"], f"must be in [0.01, {DV_MAX_MPS:g}] m/s"),
        (["run", "--seed", "x"], "must be a whole number"),
    ],
)
def test_cli_argument_errors_in_words(capsys, argv, words):
    with pytest.raises(SystemExit) as info:
        main(argv)
    assert info.value.code == 2
    err = capsys.readouterr().err
    assert words in err and "_int" not in err and "Traceback" not in err


def test_a_step_a_trial_cannot_reach_is_exit_2(capsys):
    argv = ["sweep", "walk", "--sim", "lipm", "--set", "gait.stop_s=0", "--directions", "1"]
    assert main(argv) == 2
    assert "--step" in capsys.readouterr().err


def _bounded_fields():
    for cls in (
        schema.Scenario,
        schema.RobotConfig,
        schema.ReachConfig,
        schema.GaitConfig,
        schema.CommandChange,
        schema.PushConfig,
        schema.ObstacleConfig,
        FootholdConfig,
        SteppingStonesConfig,
        StairsConfig,
        schema.FaultConfig,
        schema.ControllerConfig,
        schema.MpcConfig,
        schema.SimulatorConfig,
    ):
        for f in dataclasses.fields(cls):
            rng = field_range(cls, f.name)
            if rng is not None:
                yield cls, f.name, rng


def test_every_range_is_in_the_docs():
    text = (ROOT / "docs/scenarios.md").read_text()
    missing = []
    for cls, name, rng in _bounded_fields():
        want = rng.text(unit_of(name))
        rows = [line for line in text.splitlines() if re.search(rf"`([\w.]*\.)?{name}`", line)]
        if not any(want in row for row in rows):
            missing.append(f"{cls.__name__}.{name}: {want}")
    assert not missing, missing


def test_every_numeric_field_has_a_range():
    import typing

    bare = []
    for cls in (schema.RobotConfig, schema.GaitConfig, schema.ControllerConfig, schema.MpcConfig):
        hints = typing.get_type_hints(cls)
        for f in dataclasses.fields(cls):
            numeric = hints[f.name] in (float, int, float | None, int | None)
            if numeric and RANGE_KEY not in f.metadata:
                bare.append(f.name)
    assert not bare
