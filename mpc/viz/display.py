"""Whether this process can open a window (decides MuJoCo's OpenGL backend)."""

from __future__ import annotations

import os


def display_available() -> bool:
    """Whether an X11 or Wayland display is set."""
    return bool(os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY"))
