"""The capturability ceiling bounds every controller; the sweep writes what it promises."""

import json

import pytest

from mpc.analysis.ceiling import capturability_ceiling, capturable, state_at_push
from mpc.analysis.push_limit import DV_RESOLUTION_MPS, PushTrial, max_survivable_push
from mpc.cli import main
from mpc.config.schema import Scenario

BASE = Scenario(name="sweep-test", duration_s=10.0)
BASE.validate()


@pytest.mark.parametrize("direction", [0.0, 270.0])
def test_no_controller_beats_the_ceiling(direction):
    trial = PushTrial(direction_deg=direction)
    ceiling = capturability_ceiling(BASE, trial)
    for chooser in ("mpc", "analytic"):
        sc = Scenario(name="c", duration_s=10.0)
        sc.controller.step_chooser = chooser
        sc.validate()
        for timing in ("mechanical", "clock"):
            limit = max_survivable_push(sc, trial, timing)
            assert limit <= ceiling + 2 * DV_RESOLUTION_MPS, (chooser, timing, limit, ceiling)


def test_ceiling_lp_basics():
    trial = PushTrial(direction_deg=0.0)
    state = state_at_push(BASE, trial)
    assert capturable(BASE, state, 0.0, 0.0, 0.1)
    assert not capturable(BASE, state, 0.0, 20.0, 0.1)
    # Stepping can't cross the legs: an outward push is the hardest.
    out = capturability_ceiling(BASE, PushTrial(direction_deg=270.0))
    fwd = capturability_ceiling(BASE, trial)
    assert out < fwd


def test_sweep_cli_writes_records(tmp_path, capsys):
    out = tmp_path / "sw"
    argv = ["sweep", "--directions", "4", "--phases", "0.5", "--jobs", "2", "--out", str(out)]
    assert main(argv) == 0
    rows = json.loads((out / "sweep.json").read_text())
    assert len(rows) == 4 * 2
    assert set(rows[0]) == {
        "direction_deg",
        "phase",
        "timing",
        "max_dv_mps",
        "ceiling_dv_mps",
        "ratio",
    }
    assert (out / "sweep.csv").read_text().startswith("direction_deg,phase,timing")
    assert (out / "sweep.png").stat().st_size > 0
    for r in rows:
        assert r["ratio"] <= 1.0 + 0.05
    assert "mechanical/clock" in capsys.readouterr().out


def test_sweep_rejects_bad_phase(capsys):
    assert main(["sweep", "--phases", "1.5", "--directions", "2"]) == 2
    assert "--phases" in capsys.readouterr().err
