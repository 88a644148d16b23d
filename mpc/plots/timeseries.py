"""Time-series view: CP, CoM and CoP in x and y, touchdowns, swing durations."""

from __future__ import annotations

import textwrap
from pathlib import Path

import numpy as np

from mpc.plots.style import (
    COM_COLOR,
    COP_COLOR,
    CP_COLOR,
    DPI,
    FLIGHT_COLOR,
    FOOT_COLORS,
    GROUND_COP_COLOR,
    THRESHOLD_COLOR,
    plt,
    save_png,
)
from mpc.run.log import FLIGHT_CODE
from mpc.run.rundir import RunData

# The ground's CoP is drawn where it leaves the applied one by more than this (on MuJoCo;
# the LIPM applies its CoP exactly). [m]
GROUND_COP_SHOWN_M = 1e-3
# The swing-duration panel spans at least this, so equal swings (a clock-timed run) do not
# zoom it onto rounding noise. [s]
MIN_SWING_SPAN_S = 0.1
FALL_COLOR = "crimson"


def _ground_cop_differs(ts: dict[str, np.ndarray]) -> bool:
    """Whether the run logged a ground CoP apart from the applied one (runs written before
    the column existed have none)."""
    if "ground_cop_x_m" not in ts:
        return False
    gap = np.hypot(ts["ground_cop_x_m"] - ts["cop_x_m"], ts["ground_cop_y_m"] - ts["cop_y_m"])
    return bool(np.nanmax(gap, initial=0.0) > GROUND_COP_SHOWN_M)


def plot_timeseries(data: RunData, path: Path) -> None:
    """Draw x(t), y(t) and the swing durations of a run to ``path`` (PNG)."""
    ts = data.series
    t = ts["t_s"]
    tds = data.summary["touchdowns"]
    fig, axes = plt.subplots(3, 1, figsize=(13.5, 9), dpi=DPI, sharex=True)
    for ax, axis in zip(axes[:2], ("x", "y"), strict=True):
        ax.plot(t, ts[f"cp_{axis}_m"], color=CP_COLOR, lw=1.2, label="capture point")
        ax.plot(t, ts[f"com_{axis}_m"], color=COM_COLOR, lw=1.0, label="CoM")
        ax.plot(t, ts[f"cop_{axis}_m"], color=COP_COLOR, lw=0.8, label="CoP")
        if _ground_cop_differs(ts):
            ax.plot(
                t,
                ts[f"ground_cop_{axis}_m"],
                color=GROUND_COP_COLOR,
                lw=0.5,
                label="ground CoP (contact forces)",
            )
        ax.plot(
            t, ts[f"threshold_{axis}_m"], color=THRESHOLD_COLOR, lw=0.8, ls="--", label="threshold"
        )
        for td in tds:
            ax.axvline(td["t"], color=FOOT_COLORS[td["foot"]], lw=0.5, alpha=0.5)
        ax.set_ylabel(f"{axis} [m] (world)")
        ax.grid(True, lw=0.3)
        _shade_pushes(ax, data)
        _shade_flights(ax, t, ts["phase"], label=axis == "x")
    # Legends beside the axes, outside the data.
    axes[0].legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=8, frameon=False)
    axes[0].set_title(
        f"{data.summary['scenario']}: {data.summary['timing']} timing; vertical lines: touchdowns "
        "(blue left, red right); grey bands: pushes"
    )

    ax = axes[2]
    if tds:
        t_td = np.array([td["t"] for td in tds])
        dur = np.array([td["swing_duration_s"] for td in tds])
        nominal = np.array([td["nominal_swing_s"] for td in tds])
        colors = [FOOT_COLORS[td["foot"]] for td in tds]
        ax.step(t_td, nominal, where="pre", color="0.5", lw=1.0, label="nominal swing period")
        ax.scatter(t_td, dur, c=colors, s=18, zorder=3, label="actual swing duration")
        adjusted = np.array([td["adjusted"] for td in tds])
        if adjusted.any():
            ax.scatter(
                t_td[adjusted],
                dur[adjusted],
                s=70,
                facecolors="none",
                edgecolors="k",
                label="step adjusted",
            )
        _at_least_span(ax, np.concatenate([dur, nominal]), MIN_SWING_SPAN_S)
    ax.set_xlabel("time [s]")
    running = bool(np.any(ts["phase"] == FLIGHT_CODE))
    ax.set_ylabel("step (stance + flight) [s]" if running else "swing duration [s]")
    ax.grid(True, lw=0.3)
    if tds:
        ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=8, frameon=False)
    _shade_pushes(ax, data)
    _shade_flights(ax, t, ts["phase"], label=False)
    if data.summary.get("fell"):
        for k, a in enumerate(axes):
            a.axvline(
                t[-1], color=FALL_COLOR, lw=2.0,
                label=textwrap.fill(f"fall: {data.summary.get('fall_reason') or 'fell'}", 40)
                if k == 0
                else None,
            )  # fmt: skip
        axes[0].legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=8, frameon=False)
    fig.tight_layout()
    save_png(fig, path)


def _at_least_span(ax, values: np.ndarray, span: float) -> None:
    """Limit ``ax``'s y axis to the values' range, widened about its middle to ``span``,
    written out without an offset."""
    lo, hi = float(np.min(values)), float(np.max(values))
    if hi - lo < span:
        mid = 0.5 * (lo + hi)
        ax.set_ylim(mid - 0.5 * span, mid + 0.5 * span)
    ax.ticklabel_format(axis="y", useOffset=False)


def _shade_flights(ax, t: np.ndarray, phase: np.ndarray, label: bool) -> None:
    """Running: a light band over each flight (both feet in the air)."""
    flying = phase == FLIGHT_CODE
    if not flying.any():
        return
    edges = np.flatnonzero(np.diff(np.concatenate([[0], flying.astype(int), [0]])))
    for k, (a, b) in enumerate(zip(edges[::2], edges[1::2], strict=True)):
        ax.axvspan(
            t[a], t[min(b, len(t) - 1)], color=FLIGHT_COLOR, alpha=0.25, lw=0,
            label="flight" if label and k == 0 else None,
        )  # fmt: skip


def _shade_pushes(ax, data: RunData) -> None:
    for push in data.summary["pushes"]:
        if push["duration_s"] > 0.0:
            ax.axvspan(push["t_s"], push["t_s"] + push["duration_s"], color="0.6", alpha=0.35, lw=0)
        else:  # an impulse
            ax.axvline(push["t_s"], color="0.6", alpha=0.8, lw=1.0)
