"""The footstep view of patent figure 6: footsteps, CoPs, CP path, thresholds, targets."""

from __future__ import annotations

import itertools
import math
from pathlib import Path

import numpy as np
from matplotlib.patches import Polygon as PolygonPatch

from mpc.geometry.regions import contact_points_world
from mpc.plots.style import (
    COM_COLOR,
    COP_COLOR,
    CP_COLOR,
    DPI,
    FOOT_COLORS,
    FOOTHOLD_COLOR,
    PUSH_COLOR,
    THRESHOLD_COLOR,
    plt,
    save_png,
)
from mpc.run.rundir import RunData

# Figure width [in]; the height follows the walked area's aspect, within limits.
FIG_WIDTH_IN = 14.0
FIG_HEIGHT_LIMITS_IN = (3.5, 11.0)
# Height of the legend row under the axes [in].
LEGEND_ROW_IN = 0.35
# Push arrows: this long per m/s of velocity change [m / (m/s)]; in run directories
# written before pushes recorded their velocity change, per newton-second [m / (N s)].
PUSH_ARROW_M_PER_MPS = 0.6
PUSH_ARROW_M_PER_NS = 0.01


def _foot_corners(center, heading: float, length: float, width: float) -> np.ndarray:
    c, s = math.cos(heading), math.sin(heading)
    hl, hw = 0.5 * length, 0.5 * width
    local = np.array([[-hl, -hw], [hl, -hw], [hl, hw], [-hl, hw]])
    rot = np.array([[c, -s], [s, c]])
    return local @ rot.T + np.asarray(center)


def _draw_point_feet(ax, robot: dict, center, heading: float, side: str, **style) -> None:
    """A group of point feet: a dot at each foot, joined through the group's centre."""
    pts = np.array(contact_points_world(robot["contact_points_m"], side, tuple(center), heading))
    ax.plot(pts[:, 0], pts[:, 1], "-", color=style["color"], lw=0.6, alpha=style["alpha"])
    ax.plot(pts[:, 0], pts[:, 1], "o", color=style["color"], ms=4, alpha=style["alpha"])


def plot_footsteps(data: RunData, path: Path) -> None:
    """Draw the top view of a run to ``path`` (PNG)."""
    robot = data.scenario["robot"]
    foot_l, foot_w = robot["foot_length_m"], robot["foot_width_m"]
    ts = data.series
    touchdowns = data.summary["touchdowns"]

    xs = np.concatenate([ts["com_x_m"], ts["cp_x_m"][np.isfinite(ts["cp_x_m"])]])
    ys = np.concatenate([ts["com_y_m"], ts["cp_y_m"][np.isfinite(ts["cp_y_m"])]])
    span_x = max(float(np.ptp(xs)), 0.5) + 0.6
    span_y = max(float(np.ptp(ys)), 0.5) + 0.6
    height = min(
        max(FIG_WIDTH_IN * span_y / span_x + 1.0, FIG_HEIGHT_LIMITS_IN[0]), FIG_HEIGHT_LIMITS_IN[1]
    )
    fig, ax = plt.subplots(figsize=(FIG_WIDTH_IN, height), dpi=DPI)

    for obstacle in data.scenario.get("obstacles", []):
        ax.add_patch(
            PolygonPatch(
                np.asarray(obstacle["vertices"]),
                closed=True,
                fc="0.75",
                ec="0.3",
                hatch="//",
                label="keep-out",
            )
        )
    for i, foothold in enumerate(data.summary.get("footholds", [])):
        ax.add_patch(
            PolygonPatch(
                np.asarray(foothold["vertices"]),
                closed=True,
                fc=FOOTHOLD_COLOR,
                ec="0.35",
                lw=0.8,
                label="foothold" if i == 0 else None,
            )
        )
    for side, foot in data.initial_feet.items():
        corners = _foot_corners(foot["pos_world"], foot["heading_rad"], foot_l, foot_w)
        ax.add_patch(
            PolygonPatch(
                corners, closed=True, fc=FOOT_COLORS[side], alpha=0.15, ec=FOOT_COLORS[side]
            )
        )
    point_feet = bool(robot.get("contact_points_m"))
    if not point_feet and foot_l == 0.0 and foot_w == 0.0:  # a point-foot biped: a dot each
        robot, point_feet = {**robot, "contact_points_m": [[0.0, 0.0]]}, True
        for side, foot in data.initial_feet.items():
            _draw_point_feet(
                ax, robot, foot["pos_world"], foot["heading_rad"], side, color=FOOT_COLORS[side],
                alpha=0.3,
            )  # fmt: skip
    for i, td in enumerate(touchdowns):
        color = FOOT_COLORS[td["foot"]]
        if point_feet:  # a trot's pair: the legs' feet as dots (the planner foot is tiny)
            _draw_point_feet(
                ax, robot, td["actual_xy"], td["heading_rad"], td["foot"], color=color, alpha=0.5
            )
        corners = _foot_corners(td["actual_xy"], td["heading_rad"], foot_l, foot_w)
        ax.add_patch(PolygonPatch(corners, closed=True, fc=color, alpha=0.25, ec=color, lw=1.0))
        if td["adjusted"]:
            planned = _foot_corners(td["planned_xy"], td["heading_rad"], foot_l, foot_w)
            ax.add_patch(PolygonPatch(planned, closed=True, fill=False, ec=color, ls="--", lw=1.0))
            ax.annotate(
                "",
                xy=td["actual_xy"],
                xytext=td["planned_xy"],
                arrowprops={"arrowstyle": "->", "color": color, "lw": 1.2},
            )
        ax.text(
            td["actual_xy"][0], td["actual_xy"][1], str(i), fontsize=6, ha="center", va="center"
        )

    ax.plot(ts["com_x_m"], ts["com_y_m"], color=COM_COLOR, lw=0.8, label="CoM")
    ax.plot(ts["cop_x_m"], ts["cop_y_m"], ".", color=COP_COLOR, ms=1.5, label="CoP")
    ax.plot(ts["cp_x_m"], ts["cp_y_m"], color=CP_COLOR, lw=1.2, label="capture point")

    # Target trajectories (611): from the CoP after each touchdown to the next threshold.
    t = ts["t_s"]
    for cur, nxt in itertools.pairwise(touchdowns):
        k = min(int(np.searchsorted(t, cur["t"])) + 1, len(t) - 1)
        cop = (ts["cop_x_m"][k], ts["cop_y_m"][k])
        th = nxt["threshold_xy"]
        if th[0] is None:
            continue
        ax.plot([cop[0], th[0]], [cop[1], th[1]], color=THRESHOLD_COLOR, lw=0.6, ls=":", alpha=0.8)
    th = np.array([td["threshold_xy"] for td in touchdowns if td["threshold_xy"][0] is not None])
    if len(th):
        ax.plot(
            th[:, 0], th[:, 1], "x", color=THRESHOLD_COLOR, ms=6, label="threshold at touchdown"
        )
    cps = np.array([td["cp_xy"] for td in touchdowns])
    if len(cps):
        ax.plot(
            cps[:, 0], cps[:, 1], "o", mfc="none", color=CP_COLOR, ms=5, label="CP at touchdown"
        )

    for push in data.summary["pushes"]:
        k = int(np.searchsorted(t, push["t_s"]))
        k = min(k, len(t) - 1)
        origin = (ts["com_x_m"][k], ts["com_y_m"][k])
        if "dv_world_mps" in push:
            (fx, fy), scale = push["dv_world_mps"], PUSH_ARROW_M_PER_MPS
        else:
            (fx, fy), scale = push["force_world_n"], PUSH_ARROW_M_PER_NS * push["duration_s"]
        ax.annotate(
            f"{'impulse' if push.get('impulse') else 'push'} {push['dv_mps']:.2f} m/s",
            xy=origin,
            xytext=(origin[0] - fx * scale, origin[1] - fy * scale),
            arrowprops={"arrowstyle": "-|>", "color": PUSH_COLOR, "lw": 1.5},
            fontsize=8,
            ha="center",
            va="center",
        )

    s = data.summary
    title = (
        f"{s['scenario']}: {s['timing']} timing on {s['sim']}, {s['steps']} steps, "
        f"{'FELL' if s['fell'] else 'no fall'}"
    )
    ax.set_title(title)
    ax.set_xlabel("x [m] (world)")
    ax.set_ylabel("y [m] (world)")
    ax.set_aspect("equal", adjustable="datalim")
    ax.grid(True, lw=0.3)
    # A row below the axes, outside the data; patches, arrows and dotted lines by proxy.
    handles, labels = ax.get_legend_handles_labels()
    for handle, label in _proxies(touchdowns, data.summary["pushes"], point_feet):
        handles.append(handle)
        labels.append(label)
    fig.legend(handles, labels, loc="lower center", fontsize=8, ncol=5, frameon=False)
    fig.tight_layout(rect=(0.0, LEGEND_ROW_IN / height, 1.0, 1.0))
    save_png(fig, path)


def _proxies(touchdowns: list[dict], pushes: list[dict], point_feet: bool) -> list[tuple]:
    """Legend entries for what is drawn as patches, arrows and dotted lines."""
    from matplotlib.lines import Line2D
    from matplotlib.patches import Patch

    out: list[tuple] = [
        (Patch(fc=FOOT_COLORS[side], alpha=0.25, ec=FOOT_COLORS[side]), f"{side} footstep")
        for side in ("left", "right")
    ]
    if point_feet:
        out.append((Line2D([], [], color="0.3", marker="o", ms=4, lw=0.6), "a foot group's feet"))
    if any(td["adjusted"] for td in touchdowns):
        out.append(
            (Patch(fill=False, ec="0.3", ls="--"), "planned footstep; arrow: where it landed")
        )
    if len(touchdowns) > 1:
        out.append(
            (Line2D([], [], color=THRESHOLD_COLOR, lw=0.6, ls=":"), "target CP path to threshold")
        )
    if pushes:
        arrow = Line2D([], [], color=PUSH_COLOR, lw=1.5, marker=">", ms=6, markevery=[-1])
        out.append((arrow, "push: direction and velocity change"))
    return out
