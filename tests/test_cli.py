"""The command line: runs write what they promise; bad input exits 2 with one message."""

import json
import os
import subprocess
import sys

import pytest

from mpc.cli import format_realtime, main
from mpc.config.loader import list_scenarios, load_scenario
from mpc.run.summary import WALL_CLOCK_FIELDS

SUMMARY_KEYS = {
    "scenario", "sim", "timing", "sim_time_s", "wall_time_s", "realtime_factor", "fell",
    "steps", "distance_m", "pushes", "touchdowns",
}  # fmt: skip
TOUCHDOWN_KEYS = {
    "t", "foot", "swing_duration_s", "planned_xy", "commanded_xy", "actual_xy", "threshold_xy",
    "cp_xy", "adjusted", "adjustment_m", "landing_error_m",
}  # fmt: skip


def test_run_writes_run_directory(tmp_path, capsys):
    # The command line's run on the LIPM (the MuJoCo walk's touchdowns, adjusted steps and
    # landing errors: tests/run/test_touchdown_reference.py, its one full run).
    out = tmp_path / "run"
    assert main(["run", "walk", "--sim", "lipm", "--out", str(out)]) == 0
    summary = json.loads((out / "summary.json").read_text())
    assert set(summary) >= SUMMARY_KEYS
    assert summary["fell"] is False and summary["steps"] > 20
    assert set(summary["touchdowns"][0]) >= TOUCHDOWN_KEYS
    adjusted = [i for i, td in enumerate(summary["touchdowns"]) if td["adjusted"]]
    assert adjusted == [8, 16]  # the pushed steps
    regions = json.loads((out / "regions.json").read_text())
    assert {8, 16} <= {r["step_index"] for r in regions}
    for name in ("timeseries.csv", "scenario.yaml", "footsteps.png", "timeseries.png"):
        assert (out / name).stat().st_size > 0
    header = (out / "timeseries.csv").read_text().splitlines()[0]
    assert header.startswith("t_s,com_x_m")
    assert "no fall" in capsys.readouterr().out


# Noisy CP samples, 10 of the scenario's 16 s: through its first push (8.95 s). The seed
# draws the sensor noise, the same on either simulator: the LIPM's is 20 times faster.
NOISY_SHORT_WALK = [
    "--sim", "lipm", "--set", "simulator.cp_noise_std_m=0.002", "--set", "duration_s=10",
]  # fmt: skip


def test_same_seed_same_summary(tmp_path):
    runs = []
    for k in range(2):
        out = tmp_path / f"r{k}"
        assert main(["run", "walk", "--seed", "7", *NOISY_SHORT_WALK,
                     "--out", str(out), "--no-plots"]) == 0  # fmt: skip
        s = json.loads((out / "summary.json").read_text())
        for key in WALL_CLOCK_FIELDS:
            s.pop(key, None)  # the LIPM has no whole-body QP
        runs.append(s)
    assert runs[0] == runs[1]
    out = tmp_path / "other"
    main(["run", "walk", "--seed", "8", *NOISY_SHORT_WALK,
          "--out", str(out), "--no-plots"])  # fmt: skip
    other = json.loads((out / "summary.json").read_text())
    assert other["touchdowns"] != runs[0]["touchdowns"]


def test_fall_is_a_result(tmp_path):
    out = tmp_path / "fall"
    assert main(["run", "push_forward", "--timing", "clock", "--out", str(out), "--no-plots"]) == 0
    assert json.loads((out / "summary.json").read_text())["fell"] is True


BAD_YAML = {
    "unknown_key.yaml": ("gait:\n  sped_mps: 0.3\n", "gait.sped_mps"),
    "wrong_type.yaml": ("duration_s: long\n", "duration_s"),
    "negative_height.yaml": ("robot:\n  com_height_m: -1\n", "robot.com_height_m"),
    "reach.yaml": ("robot:\n  reach: {lateral_max_m: 0.15}\n", "gait.step_width_m"),
    "broken.yaml": ("gait: {speed_mps: 0.3\n", "not valid YAML"),
}


@pytest.mark.parametrize("name", sorted(BAD_YAML))
def test_bad_files_exit_2_and_leave_nothing(tmp_path, capsys, name):
    text, needle = BAD_YAML[name]
    path = tmp_path / name
    path.write_text(text)
    out = tmp_path / "never"
    assert main(["run", str(path), "--out", str(out)]) == 2
    err = capsys.readouterr().err
    assert needle in err and name in err and err.count("\n") == 1
    assert not out.exists()
    assert [p.name for p in tmp_path.iterdir()] == [name]


@pytest.mark.parametrize(
    "argv, needle",
    [
        (["run", "nonexistent"], "unknown scenario 'nonexistent'"),
        (["run", "walk", "--set", "gait.speed_mps"], "FIELD=VALUE"),
        (["run", "walk", "--set", "gait.nope=1"], "gait.nope"),
        (["run", "walk", "--set", "controller.rate_hz=5"], "controller.rate_hz"),
        (["show", "walk", "--set", "robot.mass_kg=-3"], "robot.mass_kg"),
    ],
)
def test_bad_flags_exit_2(tmp_path, capsys, argv, needle):
    assert main([*argv]) == 2
    err = capsys.readouterr().err
    assert needle in err and "Traceback" not in err


def test_bad_choice_flag_exits_2():
    proc = subprocess.run(
        [sys.executable, "-m", "mpc", "run", "--timing", "sometimes"],
        capture_output=True,
        text=True,
    )
    assert proc.returncode == 2 and "mechanical" in proc.stderr and "Traceback" not in proc.stderr


def test_show_prints_every_default(capsys):
    assert main(["show", "turn"]) == 0
    text = capsys.readouterr().out
    for key in ("mass_kg", "lateral_min_m", "lead_s", "cp_noise_std_m", "yaw_rate_radps"):
        assert key in text


def test_list_and_plot(tmp_path, capsys):
    assert main(["list"]) == 0
    listed = capsys.readouterr().out.splitlines()
    assert len(listed) == len(list_scenarios())
    for line in listed:  # every scenario with its file's description
        name, description = line.split(maxsplit=1)
        assert description == load_scenario(name).description
    out = tmp_path / "r"
    main(["run", "turn", "--out", str(out), "--no-plots"])
    assert not (out / "footsteps.png").exists()
    assert main(["plot", str(out)]) == 0
    assert (out / "footsteps.png").exists()
    assert main(["plot", str(tmp_path / "missing")]) == 2


@pytest.mark.parametrize(
    "factor, text", [(120.4, "120x"), (2.44, "2.4x"), (0.35, "0.35x"), (0.004, "0.00x")]
)
def test_realtime_factor_is_printed_right(factor, text):
    assert format_realtime(factor) == text


def test_view_with_a_display_that_cannot_open_is_exit_2(monkeypatch, capsys):
    free = next(n for n in range(900, 1000) if not os.path.exists(f"/tmp/.X11-unix/X{n}"))
    monkeypatch.setenv("DISPLAY", f":{free}")  # no X server there
    assert main(["view", "walk"]) == 2
    err = capsys.readouterr().err
    assert "cannot open a window" in err and "--video" in err


def test_plot_refuses_a_damaged_run_directory(tmp_path, capsys):
    out = tmp_path / "r"
    assert main(["run", "turn", "--out", str(out), "--no-plots", "--set", "duration_s=3"]) == 0
    (out / "summary.json").write_text("{ not json")
    assert main(["plot", str(out)]) == 2
    assert "summary.json: damaged" in capsys.readouterr().err
    (out / "summary.json").write_text('{"scenario": "x", "touchdowns": [{"t": 1.0}]}')
    assert main(["plot", str(out)]) == 2
    assert "damaged" in capsys.readouterr().err
