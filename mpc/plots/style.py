"""Shared plot styling and the headless backend."""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")  # files only; no display needed

from pathlib import Path

import matplotlib.pyplot as plt

FOOT_COLORS = {"left": "tab:blue", "right": "tab:red"}
CP_COLOR = "tab:green"
COM_COLOR = "0.35"
COP_COLOR = "tab:orange"
GROUND_COP_COLOR = "tab:brown"  # the CoP the contact forces make (MuJoCo)
THRESHOLD_COLOR = "tab:purple"
PUSH_COLOR = "black"
FLIGHT_COLOR = "tab:cyan"  # running: both feet in the air
FOOTHOLD_COLOR = "0.85"  # stepping stones, block tops
DPI = 120


def save_png(fig, path: Path) -> None:
    """Save and close ``fig`` as a PNG at ``path``, atomically (a reader never sees half a
    file; an error leaves the old one)."""
    from mpc.run.outdir import write_atomically

    try:
        write_atomically(Path(path), lambda tmp: fig.savefig(tmp, format="png"), ".png")
    finally:
        plt.close(fig)


__all__ = [
    "COM_COLOR",
    "COP_COLOR",
    "CP_COLOR",
    "DPI",
    "FLIGHT_COLOR",
    "FOOTHOLD_COLOR",
    "FOOT_COLORS",
    "GROUND_COP_COLOR",
    "PUSH_COLOR",
    "THRESHOLD_COLOR",
    "plt",
    "save_png",
]
