"""Shared plot styling and the headless backend."""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")  # files only; no display needed

import matplotlib.pyplot as plt

FOOT_COLORS = {"left": "tab:blue", "right": "tab:red"}
CP_COLOR = "tab:green"
COM_COLOR = "0.35"
COP_COLOR = "tab:orange"
THRESHOLD_COLOR = "tab:purple"
PUSH_COLOR = "black"
DPI = 120

__all__ = [
    "COM_COLOR",
    "COP_COLOR",
    "CP_COLOR",
    "DPI",
    "FOOT_COLORS",
    "PUSH_COLOR",
    "THRESHOLD_COLOR",
    "plt",
]
