"""Whether this process can open a window (decides MuJoCo's OpenGL backend)."""

from __future__ import annotations

import os


def display_available() -> bool:
    """Whether an X11 or Wayland display is set."""
    return bool(os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY"))


def window_error() -> str | None:
    """Why no window can open here (None: one can). MuJoCo's viewer exits the process
    when GLFW fails, so this asks GLFW first."""
    if not display_available():
        return "no display (neither DISPLAY nor WAYLAND_DISPLAY is set)"
    import warnings

    try:
        import glfw
    except ImportError as err:
        return f"GLFW is not available ({err})"
    errors: list[str] = []
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        ok = glfw.init()
        errors = [str(w.message) for w in caught]
    if not ok:
        shown = os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY")
        detail = f": {errors[-1]}" if errors else ""
        return f"cannot open a window on display {shown} (GLFW failed{detail})"
    glfw.terminate()
    return None
