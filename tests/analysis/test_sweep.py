"""The capturability ceiling bounds every controller; the sweep writes what it promises."""

import json
import math

import pytest

from mpc.analysis import push_limit
from mpc.analysis.ceiling import capturability_ceiling, capturable, state_at_push
from mpc.analysis.push_limit import DV_RESOLUTION_MPS, PushTrial, max_survivable_push
from mpc.cli import main
from mpc.config.schema import Scenario
from mpc.errors import ConfigError

BASE = Scenario(name="sweep-test", duration_s=10.0)
BASE.validate()


# Forward pushes take the longest searches, and the analytic chooser is the MPC's
# fallback: the slow suite runs those.
@pytest.mark.parametrize(
    ("direction", "chooser"),
    [
        (270.0, "mpc"),
        pytest.param(270.0, "analytic", marks=pytest.mark.slow),
        pytest.param(0.0, "mpc", marks=pytest.mark.slow),
        pytest.param(0.0, "analytic", marks=pytest.mark.slow),
    ],
)
def test_no_controller_beats_the_ceiling(direction, chooser):
    trial = PushTrial(direction_deg=direction)
    ceiling = capturability_ceiling(BASE, trial)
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
    argv = ["sweep", "walk", "--sim", "lipm", "--angles", "270", "--phases", "0.5"]
    argv += ["--jobs", "2", "--out", str(out)]
    assert main(argv) == 0
    rows = json.loads((out / "sweep.json").read_text())
    assert len(rows) == 2  # one direction, both timings
    assert set(rows[0]) == {
        "direction_deg",
        "phase",
        "timing",
        "max_dv_mps",
        "ceiling_dv_mps",
        "ratio",
        "push_duration_s",
        "equivalent_impulse_mps",
    }
    assert all(r["push_duration_s"] == 0.1 for r in rows)
    assert (out / "sweep.csv").read_text().startswith("direction_deg,phase,timing")
    assert (out / "sweep.png").stat().st_size > 0
    for r in rows:  # the limit and the ceiling are each searched to DV_RESOLUTION_MPS
        assert r["max_dv_mps"] <= r["ceiling_dv_mps"] + 2 * DV_RESOLUTION_MPS, r
        assert r["ratio"] == pytest.approx(r["max_dv_mps"] / r["ceiling_dv_mps"])
    assert "mechanical/clock" in capsys.readouterr().out


def test_sweep_rejects_bad_phase(capsys):
    with pytest.raises(SystemExit) as info:
        main(["sweep", "--phases", "1.5", "--directions", "2"])
    assert info.value.code == 2
    err = capsys.readouterr().err
    assert "--phases" in err and "must be in [0, 1]" in err


def _fake_survival(monkeypatch, survives):
    tried = []

    def fake(base, trial, dv, timing):
        tried.append(dv)
        return survives(dv)

    monkeypatch.setattr(push_limit, "survives_push", fake)
    return tried


def test_push_limit_is_below_the_first_push_that_fells(monkeypatch):
    # Survival that is not monotone (as on the multibody robot): 0.32-0.5 fells, 0.5-0.7
    # does not. The limit is the first boundary; a bisection from 3 m/s would pass 0.6.
    tried = _fake_survival(monkeypatch, lambda dv: dv < 0.32 or 0.5 < dv < 0.7)
    limit = max_survivable_push(BASE, PushTrial(0.0), "mechanical", scan_step_mps=0.05)
    assert 0.32 - DV_RESOLUTION_MPS <= limit < 0.32
    grid = [dv for dv in tried if dv <= 0.3 + 1e-9]
    assert grid == pytest.approx([0.05 * k for k in range(1, 7)])  # every grid push below


def test_push_limit_edges(monkeypatch):
    _fake_survival(monkeypatch, lambda dv: True)
    assert max_survivable_push(BASE, PushTrial(0.0), "clock", dv_max_mps=1.02) == 1.02
    _fake_survival(monkeypatch, lambda dv: dv < 0.03)
    limit = max_survivable_push(BASE, PushTrial(0.0), "clock", scan_step_mps=0.25)
    assert 0.03 - DV_RESOLUTION_MPS <= limit < 0.03  # bisected from 0
    with pytest.raises(ConfigError, match="scan_step_mps"):
        max_survivable_push(BASE, PushTrial(0.0), "clock", scan_step_mps=0.0)


def test_default_scan_grid_is_fine_on_the_multibody_robot():
    mujoco = Scenario(name="m")
    mujoco.simulator.backend = "mujoco"
    assert push_limit.default_scan_step_mps(mujoco) == push_limit.SCAN_STEP_MULTIBODY_MPS
    assert push_limit.default_scan_step_mps(BASE) == push_limit.SCAN_STEP_LIPM_MPS


def test_run_sweep_takes_a_count_or_the_angles(monkeypatch):
    import mpc.analysis.sweep as sweep_mod

    monkeypatch.setattr(sweep_mod, "_task", lambda kind, *a: 2.0 if kind == "ceiling" else 1.0)
    by_count = sweep_mod.run_sweep(BASE, 4, ["mechanical"], (0.5,), jobs=1)
    assert [r.direction_deg for r in by_count] == [0.0, 90.0, 180.0, 270.0]
    by_angles = sweep_mod.run_sweep(BASE, [10.0, -45.0], ["mechanical"], (0.5,), jobs=1)
    assert [(r.direction_deg, r.ratio) for r in by_angles] == [(10.0, 0.5), (-45.0, 0.5)]


def test_equivalent_impulse_moves_the_cp_as_far_as_the_held_push():
    """Against integrating the LIPM: a force held for dt about a fixed CoP, and the
    equivalent impulse at its start, put the CP at the same place at the push's end."""
    from mpc.analysis.push_limit import equivalent_impulse_mps
    from mpc.lipm.model import omega

    w, dv, push_s, cop = omega(0.85), 0.8, 0.1, 0.02
    steps = 100_000
    h = push_s / steps
    xi = 0.05
    for _ in range(steps):  # xi' = w (xi - p) + a / w, a = dv / dt; midpoint rule
        k1 = w * (xi - cop) + dv / push_s / w
        k2 = w * (xi + 0.5 * h * k1 - cop) + dv / push_s / w
        xi += h * k2
    jumped = 0.05 + equivalent_impulse_mps(dv, push_s, w) / w
    unpushed_end = cop + (jumped - cop) * math.exp(w * push_s)
    assert unpushed_end == pytest.approx(xi, abs=1e-9)
    assert equivalent_impulse_mps(dv, 0.0, w) == dv


def test_impulse_ceiling_is_the_held_ceiling_in_equivalent_impulse():
    from mpc.analysis.push_limit import equivalent_impulse_mps
    from mpc.lipm.model import omega

    held = capturability_ceiling(BASE, PushTrial(0.0))
    impulse = capturability_ceiling(BASE, PushTrial(0.0, impulse=True))
    w = omega(BASE.robot.com_height_m)
    assert impulse == pytest.approx(equivalent_impulse_mps(held, 0.1, w), abs=2 * DV_RESOLUTION_MPS)


def test_sweep_cli_impulses_and_push_duration(tmp_path, capsys):
    base = ["sweep", "walk", "--sim", "lipm", "--angles", "270", "--phases", "0.5", "--jobs", "1"]
    base += ["--timing", "mechanical"]
    assert main([*base, "--impulse", "--out", str(tmp_path / "i")]) == 0
    (row,) = [r for r in json.loads((tmp_path / "i" / "sweep.json").read_text())][:1]
    assert row["push_duration_s"] == 0.0
    assert row["equivalent_impulse_mps"] == row["max_dv_mps"]
    assert main([*base, "--push-duration", "0.2", "--out", str(tmp_path / "d")]) == 0
    rows = json.loads((tmp_path / "d" / "sweep.json").read_text())
    assert all(r["push_duration_s"] == 0.2 for r in rows)
    assert all(r["equivalent_impulse_mps"] < r["max_dv_mps"] for r in rows)
    with pytest.raises(SystemExit) as info:
        main([*base, "--impulse", "--push-duration", "0.2"])
    assert info.value.code == 2
    assert "not allowed with argument" in capsys.readouterr().err
