"""Polar plot of a push sweep: survivable push per direction, per timing, and the ceiling."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from mpc.plots.style import DPI, plt, save_png

TIMING_COLORS = {"mechanical": "tab:blue", "clock": "tab:red"}


def plot_sweep(rows: list[dict], path: Path, title: str = "") -> None:
    phases = sorted({r["phase"] for r in rows})
    fig, axes = plt.subplots(
        1,
        len(phases),
        figsize=(5.2 * len(phases), 5.4),
        dpi=DPI,
        subplot_kw={"projection": "polar"},
        squeeze=False,
    )
    for ax, phase in zip(axes[0], phases, strict=True):
        sel = [r for r in rows if r["phase"] == phase]
        dirs = sorted({r["direction_deg"] for r in sel})
        theta = np.radians([*dirs, dirs[0]])
        ceiling = {r["direction_deg"]: r["ceiling_dv_mps"] for r in sel}
        if all(np.isfinite(list(ceiling.values()))):  # none for a run
            ax.plot(
                theta,
                [ceiling[d] for d in [*dirs, dirs[0]]],
                "k--",
                lw=1.2,
                label="capturability ceiling",
            )
        for timing in sorted({r["timing"] for r in sel}):
            dv = {r["direction_deg"]: r["max_dv_mps"] for r in sel if r["timing"] == timing}
            ax.plot(
                theta,
                [dv[d] for d in [*dirs, dirs[0]]],
                "o-",
                color=TIMING_COLORS.get(timing),
                ms=3,
                label=f"{timing} timing",
            )
        ax.set_theta_zero_location("E")
        ax.set_title(f"push at {phase:.0%} of the swing", fontsize=10, pad=14)
    handles, labels = axes[0][0].get_legend_handles_labels()
    fig.legend(handles, labels, loc="lower center", ncol=len(labels), fontsize=9)
    heading = "largest survivable push dv [m/s]; 0 deg forward, 90 deg left"
    fig.suptitle(f"{title}\n{heading}" if title else heading)
    fig.tight_layout(rect=(0.0, 0.07, 1.0, 0.9))
    save_png(fig, path)
