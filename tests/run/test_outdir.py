"""Nothing of the user's is ever deleted or lost (issue 11): output paths are checked
before any work, only mpc's own directories are replaced (with --force), default run
directories never collide, and an interrupted run leaves nothing behind."""

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

import mpc.run.runner
from mpc.cli import main
from mpc.errors import OutputError
from mpc.run.outdir import MARKER_FILE, STAGING_TAG, StagedDir, check_target, default_out_dir

RUN = ["run", "push_forward", "--no-plots", "--set", "pushes=[]", "--set", "duration_s=2.0"]


def tree(folder: Path) -> dict[str, bytes]:
    """Every file under ``folder`` with its bytes (to show nothing changed)."""
    return {
        str(p.relative_to(folder)): p.read_bytes() for p in sorted(folder.rglob("*")) if p.is_file()
    }


@pytest.fixture
def no_run(monkeypatch):
    """Fail the test if a simulation starts: path checks must come before any work."""

    def refuse(*args, **kwargs):
        raise AssertionError("the run started before the output path was checked")

    monkeypatch.setattr(mpc.run.runner, "run_simulation", refuse)


def test_out_into_a_users_folder_is_refused_before_the_run(tmp_path, capsys, no_run):
    user = tmp_path / "thesis"
    user.mkdir()
    (user / "chapter1.tex").write_text("years of work")
    (user / "data").mkdir()
    (user / "data" / "trial.csv").write_text("1,2,3")
    before = tree(tmp_path)
    assert main([*RUN, "--out", str(user)]) == 2
    assert "not written by mpc" in capsys.readouterr().err
    assert tree(tmp_path) == before
    assert main([*RUN, "--out", str(user), "--force"]) == 2  # --force does not change that
    assert tree(tmp_path) == before


def test_out_dot_leaves_the_current_folder_alone(tmp_path, monkeypatch, capsys, no_run):
    monkeypatch.chdir(tmp_path)
    (tmp_path / "notes.txt").write_text("mine")
    assert main([*RUN, "--out", "."]) == 2
    assert "not written by mpc" in capsys.readouterr().err
    assert sorted(os.listdir(tmp_path)) == ["notes.txt"]


@pytest.mark.parametrize("target", ["a_file", "/proc/mpc-x", "a_file/below"])
def test_unwritable_out_is_exit_2_before_the_run(tmp_path, capsys, no_run, target):
    (tmp_path / "a_file").write_text("keep")
    out = target if target.startswith("/") else str(tmp_path / target)
    assert main([*RUN, "--out", out]) == 2
    err = capsys.readouterr().err
    assert "--out" in err and "Traceback" not in err
    assert (tmp_path / "a_file").read_text() == "keep"
    assert sorted(os.listdir(tmp_path)) == ["a_file"]


def test_an_mpc_run_directory_is_replaced_only_with_force(tmp_path, capsys):
    out = tmp_path / "run"
    assert main([*RUN, "--out", str(out)]) == 0
    assert (out / MARKER_FILE).is_file()
    first = (out / "summary.json").read_text()
    assert main([*RUN, "--out", str(out), "--set", "seed=3"]) == 2
    assert "--force" in capsys.readouterr().err
    assert (out / "summary.json").read_text() == first
    assert main([*RUN, "--out", str(out), "--set", "seed=3", "--force"]) == 0
    assert json.loads((out / "summary.json").read_text())["seed"] == 3
    assert [p.name for p in tmp_path.iterdir()] == ["run"]  # no staging folders left


def test_an_empty_folder_may_be_written(tmp_path):
    out = tmp_path / "empty"
    out.mkdir()
    assert main([*RUN, "--out", str(out)]) == 0
    assert (out / "summary.json").is_file()


def test_default_run_directories_never_collide(tmp_path, monkeypatch, capsys):
    monkeypatch.chdir(tmp_path)
    assert main(RUN) == 0
    assert main(RUN) == 0  # same scenario, same second: a second directory
    assert main([*RUN, "--timing", "clock"]) == 0
    runs = sorted(p for p in (tmp_path / "runs").iterdir() if not p.is_symlink())
    assert len(runs) == 3 and all((r / "summary.json").is_file() for r in runs)
    assert any("-clock-lipm-" in r.name for r in runs)
    latest = tmp_path / "runs" / "latest"
    assert latest.is_symlink()
    assert json.loads((latest / "summary.json").read_text())["timing"] == "clock"


def test_default_name_skips_taken_names(tmp_path):
    first = default_out_dir("x", tmp_path)
    first.mkdir()
    second = default_out_dir("x", tmp_path)
    assert second != first and second.name.startswith(first.name)


def test_latest_is_never_a_users_file(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    (tmp_path / "runs").mkdir()
    (tmp_path / "runs" / "latest").write_text("my own file called latest")
    assert main(RUN) == 0
    assert (tmp_path / "runs" / "latest").read_text() == "my own file called latest"


def test_an_interrupted_run_leaves_nothing(tmp_path, monkeypatch, capsys):
    def interrupted(*args, **kwargs):
        raise KeyboardInterrupt

    monkeypatch.setattr(mpc.run.runner, "run_simulation", interrupted)
    out = tmp_path / "deep" / "run"
    assert main([*RUN, "--out", str(out)]) == 130
    assert "interrupted" in capsys.readouterr().err
    assert list(tmp_path.iterdir()) == []  # not even the parents it made


def test_ctrl_c_during_video_leaves_no_partial_mp4(tmp_path):
    """A real SIGINT to ``mpc run --video`` (ffmpeg running): no run directory, no staging
    folder, no temporary video anywhere."""
    out = tmp_path / "video_run"
    env = {**os.environ, "TMPDIR": str(tmp_path)}
    cmd = [sys.executable, "-m", "mpc", "run", "walk", "--video", "--out", str(out)]
    proc = subprocess.Popen(
        cmd,
        env=env,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        # A shell's background job ignores SIGINT and its children inherit that (Python then
        # installs no KeyboardInterrupt handler): restore the default so the test holds
        # however the suite was started.
        preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL),
    )
    deadline = time.monotonic() + 60.0
    staging = []
    while time.monotonic() < deadline and proc.poll() is None:
        staging = [p for p in tmp_path.iterdir() if STAGING_TAG in p.name]
        if staging and (staging[0] / "video.mp4").exists():
            break
        time.sleep(0.2)
    assert staging, "the run never started writing its video"
    time.sleep(1.0)  # frames are being encoded now
    proc.send_signal(signal.SIGINT)
    _, err = proc.communicate(timeout=60)
    assert proc.returncode == 130, err.decode()
    assert list(tmp_path.iterdir()) == []


def test_scenario_name_cannot_leave_runs(tmp_path, monkeypatch, capsys, no_run):
    monkeypatch.chdir(tmp_path)
    assert main([*RUN, "--set", "name=../outside"]) == 2
    assert "field 'name'" in capsys.readouterr().err
    assert list(tmp_path.iterdir()) == []


def test_staged_dir_checks_again_at_commit(tmp_path):
    target = tmp_path / "t"
    staged = StagedDir(target, "run")
    target.mkdir()
    (target / "user.txt").write_text("appeared during the run")
    with pytest.raises(OutputError):
        staged.commit()
    staged.discard()
    assert (target / "user.txt").read_text() == "appeared during the run"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["t"]


def test_check_target_refuses_a_symlink(tmp_path):
    (tmp_path / "real").mkdir()
    (tmp_path / "link").symlink_to("real")
    with pytest.raises(OutputError, match="symbolic link"):
        check_target(tmp_path / "link")


def test_write_run_in_the_library_is_as_safe(tmp_path):
    from mpc import load_scenario, run_scenario, write_run

    result = run_scenario(load_scenario("push_forward", ["pushes=[]", "duration_s=1.0"]))
    user = tmp_path / "u"
    user.mkdir()
    (user / "x").write_text("x")
    with pytest.raises(OutputError):
        write_run(result, user, plots=False)
    assert (user / "x").read_text() == "x"
    out = write_run(result, tmp_path / "r", plots=False)
    write_run(result, out, plots=False, force=True)
    assert (out / "summary.json").is_file()
