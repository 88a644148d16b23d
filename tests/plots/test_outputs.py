"""Plots and video frames that say what happened (issue 11): the disturbed steps in
regions.png, a colour legend in the video."""

import numpy as np

from mpc.plots.regions import select_panels
from mpc.viz.video import blend_overlay, legend_overlay


def snap(step, t, moved):
    return {"step_index": step, "t_s": t, "chosen_xy": [moved, 0.0], "planned_xy": [0.0, 0.0]}


def test_regions_show_the_pushed_steps_first():
    snaps = [snap(0, 1.0, 0.05), snap(1, 1.5, 0.06), snap(2, 2.0, 0.04)]
    snaps += [snap(8, 5.0, 0.02), snap(16, 9.0, 0.03), snap(20, 11.0, 0.09)]
    chosen = select_panels(snaps, pushed_steps=[8, 16], count=3)
    assert [s["step_index"] for s in chosen] == [8, 16, 20]  # then the most adjusted
    assert [s["step_index"] for s in select_panels(snaps, [], 2)] == [1, 20]


def test_video_frames_carry_a_colour_legend():
    overlay = legend_overlay()
    assert overlay.ndim == 3 and overlay.shape[2] == 4
    assert 60 < overlay.shape[0] < 200 and 100 < overlay.shape[1] < 260  # a corner, not the frame
    frame = np.full((480, 640, 3), 200, dtype=np.uint8)
    out = blend_overlay(frame, overlay, 6)
    corner = out[6 : 6 + overlay.shape[0], 6 : 6 + overlay.shape[1]]
    assert np.any(corner != 200)  # drawn
    assert np.array_equal(out[300:, 400:], frame[300:, 400:])  # the scene untouched


def _figures(monkeypatch, module) -> list:
    """The figures ``module`` saves, kept open to inspect."""
    figures = []
    monkeypatch.setattr(module, "save_png", lambda fig, path: figures.append(fig))
    return figures


def _run_dir(tmp_path, name, overrides):
    from mpc.config.loader import load_scenario
    from mpc.output import write_run
    from mpc.run.rundir import load_run_dir
    from mpc.run.runner import run_scenario

    out = write_run(run_scenario(load_scenario(name, overrides)), tmp_path / name, plots=False)
    return load_run_dir(out)


def test_equal_swings_do_not_zoom_the_swing_panel_onto_rounding_noise(tmp_path, monkeypatch):
    from mpc.plots import timeseries

    data = _run_dir(tmp_path, "walk", ["simulator.backend=lipm", "controller.timing=clock",
                                      "pushes=[]", "duration_s=4"])  # fmt: skip
    figures = _figures(monkeypatch, timeseries)
    timeseries.plot_timeseries(data, tmp_path / "t.png")
    swing = figures[0].axes[2]
    figures[0].canvas.draw()
    lo, hi = swing.get_ylim()
    assert hi - lo >= timeseries.MIN_SWING_SPAN_S - 1e-12
    assert swing.yaxis.get_major_formatter().get_offset() == ""
    assert not any(line.get_label().startswith("fall") for line in figures[0].axes[0].lines)


def test_a_fall_is_marked_with_its_reason(tmp_path, monkeypatch):
    from mpc.plots import timeseries

    data = _run_dir(tmp_path, "push_forward", ["controller.timing=clock"])
    assert data.summary["fell"]
    figures = _figures(monkeypatch, timeseries)
    timeseries.plot_timeseries(data, tmp_path / "t.png")
    labels = [line.get_label() for line in figures[0].axes[0].lines]
    fall = [label for label in labels if label.startswith("fall:")]
    assert fall and "reach" in fall[0].replace("\n", " ")  # the summary's reason
    for ax in figures[0].axes:  # a line at the fall in every panel
        assert any(np.allclose(line.get_xdata(), data.series["t_s"][-1]) for line in ax.lines)


def test_footsteps_legend_names_the_dashed_boxes_arrows_and_paths(tmp_path, monkeypatch):
    from mpc.plots import footsteps

    data = _run_dir(tmp_path, "push_forward", [])
    assert any(td["adjusted"] for td in data.summary["touchdowns"])
    figures = _figures(monkeypatch, footsteps)
    footsteps.plot_footsteps(data, tmp_path / "f.png")
    labels = [t.get_text() for t in figures[0].legends[0].get_texts()]
    wanted = (
        "left footstep",
        "right footstep",
        "planned footstep; arrow: where it landed",
        "target CP path to threshold",
        "push: direction and velocity change",
    )
    assert set(wanted) <= set(labels), labels


def test_regions_panels_say_pushed_adjusted_or_replanned_as_the_summary_has_it(
    tmp_path, monkeypatch
):
    from mpc.plots import regions

    data = _run_dir(tmp_path, "push_forward", [])
    pushed = [p["step_index"] for p in data.summary["pushes"]]
    adjusted = [i for i, td in enumerate(data.summary["touchdowns"]) if td["adjusted"]]
    figures = _figures(monkeypatch, regions)
    assert regions.plot_regions(data.regions, tmp_path / "r.png", "", pushed, adjusted)
    for ax in figures[0].axes:
        step = int(ax.get_title().split()[1])
        what = ax.get_title().split("(")[1].split(")")[0]
        expected = "pushed" if step in pushed else "adjusted" if step in adjusted else "re-planned"
        assert what == expected, ax.get_title()


def test_sweep_lines_join_only_an_even_ring_of_directions():
    from mpc.plots.sweep import _even_ring

    assert _even_ring([0.0, 45.0, 90.0, 135.0, 180.0, 225.0, 270.0, 315.0])
    assert _even_ring([0.0, 120.0, 240.0])
    assert not _even_ring([90.0, 270.0])  # --angles 90 270: points only
    assert not _even_ring([0.0, 45.0, 90.0])  # a fan, not a ring
