"""The side view of a run over terrain: footholds at their heights, where each foot
landed, and the CoM height the model keeps above the stance foot (x-z plane, world)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
from matplotlib.patches import Rectangle

from mpc.plots.style import COM_COLOR, DPI, FOOT_COLORS, FOOTHOLD_COLOR, plt, save_png
from mpc.run.rundir import RunData

FIG_SIZE_IN = (14.0, 4.5)
# Blocks are drawn down to this far below the lowest top, so a top at height 0 shows. [m]
BLOCK_DEPTH_M = 0.1


def has_heights(data: RunData) -> bool:
    """Whether the run's terrain has footholds above or below the ground."""
    return any(f["height_m"] != 0.0 for f in data.summary.get("footholds", []))


def plot_terrain(data: RunData, path: Path) -> None:
    """Draw the side view to ``path`` (PNG)."""
    holds = data.summary["footholds"]
    touchdowns = data.summary["touchdowns"]
    z0 = data.scenario["robot"]["com_height_m"]
    on_floor = bool(data.scenario.get("terrain", {}).get("ground", True))
    # Blocks on the floor stand on it; without ground they are drawn down a little way.
    floor = 0.0 if on_floor else min(f["height_m"] for f in holds) - BLOCK_DEPTH_M
    fig, ax = plt.subplots(figsize=FIG_SIZE_IN, dpi=DPI)
    if on_floor:
        ax.axhline(0.0, color="0.35", lw=1.2, label="floor")
    for i, f in enumerate(holds):
        xs = [v[0] for v in f["vertices"]]
        ax.add_patch(
            Rectangle(
                (min(xs), floor),
                max(xs) - min(xs),
                f["height_m"] - floor,
                fc=FOOTHOLD_COLOR,
                ec="0.35",
                lw=0.8,
                label="foothold" if i == 0 else None,
            )
        )
    for side, color in FOOT_COLORS.items():
        mine = [td for td in touchdowns if td["foot"] == side]
        ax.plot(
            [td["actual_xy"][0] for td in mine],
            [td.get("height_m", 0.0) for td in mine],
            "v",
            color=color,
            ms=7,
            label=f"{side} foot lands",
        )
    # The model's CoM height: z0 above the stance foot, from each touchdown on.
    t = np.asarray(data.series["t_s"])
    com_x = np.asarray(data.series["com_x_m"])
    heights = np.zeros_like(com_x)
    for td in touchdowns:
        heights[t >= td["t"]] = td.get("height_m", 0.0)
    ax.plot(com_x, heights + z0, "-", color=COM_COLOR, lw=1.2, label="CoM (model)")
    ax.set_xlabel("x [m] (world)")
    ax.set_ylabel("z [m] (world)")
    ax.set_aspect("equal", adjustable="datalim")
    ax.grid(True, lw=0.3)
    ax.legend(loc="upper left", fontsize=8, ncol=4)
    ax.set_title(f"{data.summary['scenario']}: side view")
    save_png(fig, path)
