"""Patent figure 8 at a disturbance: CP trajectory, reach range, step constraint region,
candidate footsteps, the chosen one and its threshold."""

from __future__ import annotations

from pathlib import Path

import numpy as np
from matplotlib.patches import Polygon as PolygonPatch

from mpc.plots.style import CP_COLOR, DPI, FOOT_COLORS, THRESHOLD_COLOR, plt, save_png

# Panels drawn at most: the pushed steps first, then the most adjusted ones.
MAX_PANELS = 3
REGION_COLOR = "tab:cyan"
# Space around the reach range in each panel. [m]
VIEW_MARGIN_M = 0.15
# Room below the panels for the shared legend [fraction of the figure height].
LEGEND_ROOM = 0.16


def _moved_m(snap: dict) -> float:
    (cx, cy), (px, py) = snap["chosen_xy"], snap["planned_xy"]
    return float(np.hypot(cx - px, cy - py))


def select_panels(snapshots: list[dict], pushed_steps: list[int], count: int) -> list[dict]:
    """The snapshots to draw: those of pushed steps (and the step after each push), then
    the most adjusted others; in time order."""
    disturbed = set(pushed_steps) | {k + 1 for k in pushed_steps}
    first = [s for s in snapshots if s["step_index"] in disturbed]
    rest = sorted((s for s in snapshots if s not in first), key=_moved_m, reverse=True)
    chosen = (first + rest)[:count]
    return sorted(chosen, key=lambda s: s["t_s"])


def plot_regions(
    snapshots: list[dict],
    path: Path,
    title: str = "",
    pushed_steps: list[int] | None = None,
    adjusted_steps: list[int] | None = None,
) -> bool:
    """Draw up to MAX_PANELS snapshots side by side, the disturbed steps first, with one
    legend below them; False when there are none. A panel says what its step was: pushed,
    adjusted (its touchdown moved past the tolerance: the summary's ``adjusted``), or only
    re-planned (the controller saw its CP leave the pattern and solved again)."""
    if not snapshots:
        return False
    pushed = list(pushed_steps or [])
    adjusted = set(adjusted_steps or [])
    snaps = select_panels(snapshots, pushed, MAX_PANELS)
    fig, axes = plt.subplots(
        1, len(snaps), figsize=(6.0 * len(snaps) + 1.0, 6.6), dpi=DPI, squeeze=False
    )
    for ax, snap in zip(axes[0], snaps, strict=True):
        step = snap["step_index"]
        what = "pushed" if step in pushed else "adjusted" if step in adjusted else "re-planned"
        _panel(ax, snap, what)
    handles: dict[str, object] = {}
    for ax in axes[0]:
        for h, label in zip(*ax.get_legend_handles_labels(), strict=True):
            handles.setdefault(label, h)
    fig.legend(
        list(handles.values()),
        list(handles),
        loc="lower center",
        ncol=min(4, len(handles)),
        fontsize=8,
        frameon=False,
    )
    if title:
        fig.suptitle(title)
    fig.tight_layout(rect=(0.0, LEGEND_ROOM, 1.0, 1.0))
    save_png(fig, path)
    return True


def _poly(ax, pts, **kw) -> None:
    ax.add_patch(PolygonPatch(np.asarray(pts), closed=True, **kw))


def _panel(ax, snap: dict, what: str) -> None:
    _poly(ax, snap["foot_polygon"], fc="0.8", ec="0.3", label="stance foot")
    _poly(ax, snap["reach_polygon"], fill=False, ec="0.2", ls="--", lw=1.2, label="reach range")
    if snap["region_polygon"]:
        _poly(
            ax,
            snap["region_polygon"],
            fc=REGION_COLOR,
            alpha=0.3,
            ec=REGION_COLOR,
            label="step constraint region",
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
        ax.plot(ins[:, 0], ins[:, 1], ".", color=REGION_COLOR, ms=4, label="feasible footsteps")
        ax.plot(ths[:, 0], ths[:, 1], ".", color=THRESHOLD_COLOR, ms=3, label="their thresholds")
    # The current CP trajectory (808): from the CoP through the CP to the latest candidate.
    cop, cp = np.array(snap["cop_xy"]), np.array(snap["cp_xy"])
    same_cop = [c for c in cands if np.allclose(c["cop_xy"], snap["cop_xy"])]
    far = np.array(same_cop[-1]["threshold_xy"]) if same_cop else cp
    ax.plot(
        [cop[0], far[0]],
        [cop[1], far[1]],
        color=CP_COLOR,
        lw=1.5,
        label="current CP trajectory",
    )
    ax.plot(*cp, "o", color=CP_COLOR, ms=6, label="capture point")
    ax.plot(*snap["planned_xy"], "s", mfc="none", mec="k", ms=10, label="pattern footstep")
    ax.plot(*snap["chosen_xy"], "s", color=FOOT_COLORS["left"], ms=8, label="chosen footstep")
    ax.plot(
        *snap["chosen_threshold_xy"],
        "x",
        color=THRESHOLD_COLOR,
        ms=10,
        mew=2,
        label="its threshold",
    )
    ax.set_title(
        f"step {snap['step_index']} ({what}), t = {snap['t_s']:.2f} s: "
        f"moved {100 * _moved_m(snap):.1f} cm"
    )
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
