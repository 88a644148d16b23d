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
