"""Sweeps on an existing distributed engine (issue 11): Ray tasks give exactly the
results of the local process pool, with the same progress and resume."""

import builtins
import json

import pytest

from mpc.analysis.engines import run_tasks
from mpc.analysis.journal import TRIALS_FILE
from mpc.cli import main
from mpc.errors import ConfigError

SWEEP = ["sweep", "walk", "--sim", "lipm", "--angles", "0", "90", "--phases", "0.5", "--jobs", "2"]
SWEEP += ["--timing", "mechanical", "--set", "controller.step_chooser=analytic"]


def square(x: int) -> int:
    return x * x


@pytest.mark.parametrize("engine", ["local", "ray"])
def test_every_task_once_whatever_the_order(engine):
    got = dict(run_tasks(square, [(i,) for i in range(6)], engine=engine, jobs=2))
    assert got == {i: i * i for i in range(6)}


# Slow (about 40 s, most of it Ray's start-up and two sweeps' ceilings); the default
# suite runs Ray tasks in test_every_task_once_whatever_the_order.
@pytest.mark.slow
def test_a_small_sweep_is_identical_on_ray_and_locally(tmp_path, capsys):
    local, on_ray = tmp_path / "local", tmp_path / "ray"
    assert main([*SWEEP, "--out", str(local)]) == 0
    assert main([*SWEEP, "--engine", "ray", "--out", str(on_ray)]) == 0
    assert json.loads((on_ray / "sweep.json").read_text()) == json.loads(
        (local / "sweep.json").read_text()
    )
    # Resume works the same: half the trials kept, the rest run as Ray tasks.
    lines = (on_ray / TRIALS_FILE).read_text().splitlines()
    (on_ray / TRIALS_FILE).write_text("\n".join(lines[:2]) + "\n")
    (on_ray / "sweep.json").unlink()
    assert main([*SWEEP, "--engine", "ray", "--resume", str(on_ray)]) == 0
    assert json.loads((on_ray / "sweep.json").read_text()) == json.loads(
        (local / "sweep.json").read_text()
    )
    assert len((on_ray / TRIALS_FILE).read_text().splitlines()) == 4


def test_without_ray_the_error_says_how_to_install_it(monkeypatch):
    real_import = builtins.__import__

    def no_ray(name, *args, **kwargs):
        if name == "ray":
            raise ImportError("No module named 'ray'")
        return real_import(name, *args, **kwargs)

    monkeypatch.setattr(builtins, "__import__", no_ray)
    with pytest.raises(ConfigError, match=r'pip install -e "\.\[ray\]"'):
        run_tasks(square, [(1,)], engine="ray")


def test_address_needs_the_ray_engine(tmp_path, capsys):
    out = tmp_path / "sw"
    assert main([*SWEEP, "--address", "127.0.0.1:6379", "--out", str(out)]) == 2
    assert "--address" in capsys.readouterr().err
    assert not out.exists()  # refused before the sweep folder was made
