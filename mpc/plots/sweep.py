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
        dirs = sorted({r["direction_deg"] % 360.0 for r in sel})
        # Lines join measured directions only around an even ring of them (8 or 16
        # directions); other sets (--angles 90 270) are points: a line through directions
        # never measured would draw limits nobody measured.
        closed = _even_ring(dirs)
        ring = [*dirs, dirs[0]] if closed else dirs
        style = "-" if closed else ""
        theta = np.radians(ring)
        ceiling = {r["direction_deg"] % 360.0: r["ceiling_dv_mps"] for r in sel}
        if all(np.isfinite(list(ceiling.values()))):  # none for a run
            ax.plot(
                theta,
                [ceiling[d] for d in ring],
                "k" + ("--" if style else "x"),
                lw=1.2,
                label="capturability ceiling",
            )
        for timing in sorted({r["timing"] for r in sel}):
            dv = {r["direction_deg"] % 360.0: r["max_dv_mps"] for r in sel if r["timing"] == timing}
            ax.plot(
                theta,
                [dv[d] for d in ring],
                "o" + style,
                color=TIMING_COLORS.get(timing),
                ms=3 if style else 6,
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


# Directions closer than this count as one step of an even ring. [deg]
RING_TOLERANCE_DEG = 1e-6


def _even_ring(dirs: list[float]) -> bool:
    """Whether the sorted directions [deg] are evenly spaced all round (at least 3)."""
    if len(dirs) < 3:
        return False
    gaps = np.diff([*dirs, dirs[0] + 360.0])
    return bool(np.ptp(gaps) < RING_TOLERANCE_DEG)
