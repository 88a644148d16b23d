"""Patent figure 8 at a disturbance: CP trajectory, reach range, step constraint region,
candidate footsteps, the chosen one and its threshold."""

from __future__ import annotations

from pathlib import Path

import numpy as np
from matplotlib.patches import Polygon as PolygonPatch

from mpc.plots.style import CP_COLOR, DPI, FOOT_COLORS, THRESHOLD_COLOR, plt

# Panels drawn at most (the first disturbed steps of the run).
MAX_PANELS = 3
REGION_COLOR = "tab:cyan"
# Space around the reach range in each panel. [m]
VIEW_MARGIN_M = 0.15


def plot_regions(snapshots: list[dict], path: Path, title: str = "") -> bool:
    """Draw up to MAX_PANELS snapshots side by side; False when there are none."""
    if not snapshots:
        return False
    snaps = snapshots[:MAX_PANELS]
    fig, axes = plt.subplots(1, len(snaps), figsize=(6.5 * len(snaps), 6.0), dpi=DPI, squeeze=False)
    for ax, snap in zip(axes[0], snaps, strict=True):
        _panel(ax, snap)
    if title:
        fig.suptitle(title)
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)
    return True


def _poly(ax, pts, **kw) -> None:
    ax.add_patch(PolygonPatch(np.asarray(pts), closed=True, **kw))


def _panel(ax, snap: dict) -> None:
    _poly(ax, snap["foot_polygon"], fc="0.8", ec="0.3", label="stance foot")
    _poly(
        ax, snap["reach_polygon"], fill=False, ec="0.2", ls="--", lw=1.2, label="reach range (810)"
    )
    if snap["region_polygon"]:
        _poly(
            ax,
            snap["region_polygon"],
            fc=REGION_COLOR,
            alpha=0.3,
            ec=REGION_COLOR,
            label="step constraint region (811)",
        )
    if snap["capture_region"]:
        _poly(
            ax,
            snap["capture_region"],
            fill=False,
            ec="tab:green",
            lw=1.0,
            label="one-step capture region",
        )
    cands = snap["candidates"]
    out = np.array([c["foot_xy"] for c in cands if not c["in_region"]] or np.zeros((0, 2)))
    ins = np.array([c["foot_xy"] for c in cands if c["in_region"]] or np.zeros((0, 2)))
    ths = np.array([c["threshold_xy"] for c in cands if c["in_region"]] or np.zeros((0, 2)))
    if len(out):
        ax.plot(out[:, 0], out[:, 1], ".", color="0.65", ms=3, label="candidates out of reach")
    if len(ins):
        ax.plot(
            ins[:, 0], ins[:, 1], ".", color=REGION_COLOR, ms=4, label="feasible footsteps (812)"
        )
        ax.plot(
            ths[:, 0], ths[:, 1], ".", color=THRESHOLD_COLOR, ms=3, label="their thresholds (814)"
        )
    # The current CP trajectory (808): from the CoP through the CP to the latest candidate.
    cop, cp = np.array(snap["cop_xy"]), np.array(snap["cp_xy"])
    same_cop = [c for c in cands if np.allclose(c["cop_xy"], snap["cop_xy"])]
    far = np.array(same_cop[-1]["threshold_xy"]) if same_cop else cp
    ax.plot(
        [cop[0], far[0]],
        [cop[1], far[1]],
        color=CP_COLOR,
        lw=1.5,
        label="current CP trajectory (808)",
    )
    ax.plot(*cp, "o", color=CP_COLOR, ms=6, label="capture point")
    ax.plot(*snap["planned_xy"], "s", mfc="none", mec="k", ms=10, label="pattern footstep (801)")
    ax.plot(*snap["chosen_xy"], "s", color=FOOT_COLORS["left"], ms=8, label="chosen footstep")
    ax.plot(
        *snap["chosen_threshold_xy"],
        "x",
        color=THRESHOLD_COLOR,
        ms=10,
        mew=2,
        label="its threshold",
    )
    ax.set_title(f"t = {snap['t_s']:.2f} s, step {snap['step_index']}")
    # Frame the reach range, the stance foot and the CP; far candidates may run off it.
    pts = np.array(
        [
            *snap["reach_polygon"],
            *snap["foot_polygon"],
            snap["cp_xy"],
            snap["chosen_xy"],
            snap["planned_xy"],
        ]
    )
    lo, hi = pts.min(axis=0) - VIEW_MARGIN_M, pts.max(axis=0) + VIEW_MARGIN_M
    ax.set_xlim(lo[0], hi[0])
    ax.set_ylim(lo[1], hi[1])
    ax.set_aspect("equal", adjustable="box")
    ax.grid(True, lw=0.3)
    ax.set_xlabel("x [m] (world)")
    ax.set_ylabel("y [m] (world)")
    ax.legend(fontsize=6, loc="best")
