"""A sweep writes each trial as it finishes; --resume continues one that was stopped or
crashed and gives the same tables as an uninterrupted sweep (issue 11)."""

import json
import shutil

import pytest

import mpc.analysis.sweep as sweep_mod
from mpc.analysis.journal import TRIALS_FILE
from mpc.cli import main

# One outward direction (the quickest search): a ceiling and a limit, two trials to stop between.
SWEEP = ["sweep", "walk", "--sim", "lipm", "--angles", "270", "--phases", "0.5"]
SWEEP += ["--timing", "mechanical", "--jobs", "1", "--set", "controller.step_chooser=analytic"]


def tables(folder):
    return json.loads((folder / "sweep.json").read_text())


def copy_of(finished, tmp_path):
    """A finished sweep's folder, as the same command would have written it at ``sw``."""
    out = tmp_path / "sw"
    shutil.copytree(finished, out)
    return out


@pytest.fixture(scope="module")
def uninterrupted(tmp_path_factory):
    out = tmp_path_factory.mktemp("full") / "sw"
    assert main([*SWEEP, "--out", str(out)]) == 0
    return out


def test_each_trial_is_on_disk_as_it_finishes(uninterrupted):
    lines = (uninterrupted / TRIALS_FILE).read_text().splitlines()
    assert len(lines) == 2  # a ceiling and a limit
    keys = {(r["kind"], r["direction_deg"]) for r in map(json.loads, lines)}
    assert keys == {("ceiling", 270.0), ("limit", 270.0)}


def test_resume_after_ctrl_c_runs_only_the_rest(tmp_path, monkeypatch, capsys, uninterrupted):
    real = sweep_mod._task
    calls = []

    def stopped_after_one(*args):
        if len(calls) == 1:
            raise KeyboardInterrupt
        calls.append(args[0])
        return real(*args)

    monkeypatch.setattr(sweep_mod, "_task", stopped_after_one)
    out = tmp_path / "sw"
    assert main([*SWEEP, "--out", str(out)]) == 130
    err = capsys.readouterr().err
    assert "1 finished trial is saved" in err and f"--resume {out}" in err
    assert not (out / "sweep.json").exists()
    assert len((out / TRIALS_FILE).read_text().splitlines()) == 1

    resumed = []
    monkeypatch.setattr(sweep_mod, "_task", lambda *a: resumed.append(a[0]) or real(*a))
    assert main([*SWEEP, "--resume", str(out)]) == 0
    assert len(resumed) == 1  # only the trial it lacked
    assert tables(out) == tables(uninterrupted)


def test_resume_after_a_crash_mid_line(tmp_path, uninterrupted):
    out = copy_of(uninterrupted, tmp_path)
    lines = (out / TRIALS_FILE).read_text().splitlines()
    (out / TRIALS_FILE).write_text(lines[0] + "\n" + lines[1][:17])  # cut short
    (out / "sweep.json").unlink()
    assert main([*SWEEP, "--resume", str(out)]) == 0
    assert tables(out) == tables(uninterrupted)


def test_resume_checks_the_settings(tmp_path, capsys, uninterrupted):
    out = copy_of(uninterrupted, tmp_path)
    assert main([*SWEEP, "--resume", str(out), "--set", "gait.speed_mps=0.4"]) == 2
    err = capsys.readouterr().err
    assert "--resume" in err and "scenario.gait.speed_mps" in err
    assert main([*SWEEP[:-2], "--resume", str(tmp_path)]) == 2  # not a sweep folder


def test_an_earlier_sweep_is_kept_without_resume_or_force(tmp_path, capsys, uninterrupted):
    out = copy_of(uninterrupted, tmp_path)
    before = (out / TRIALS_FILE).read_text()
    assert main([*SWEEP, "--out", str(out)]) == 2
    assert "--resume" in capsys.readouterr().err
    assert (out / TRIALS_FILE).read_text() == before
    assert main([*SWEEP, "--out", str(out), "--force"]) == 0


def test_sweep_into_a_users_folder_is_refused(tmp_path, capsys):
    user = tmp_path / "mine"
    user.mkdir()
    (user / "keep.txt").write_text("keep")
    assert main([*SWEEP, "--out", str(user)]) == 2
    assert sorted(p.name for p in user.iterdir()) == ["keep.txt"]
