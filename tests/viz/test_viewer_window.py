"""``mpc view`` as a person uses it: a real window on a virtual display (Xvfb). The robot
walks, a key press changes the command, and the process ends when the window is closed
and on Ctrl-C (SIGINT, exit 130)."""

from __future__ import annotations

import ctypes
import ctypes.util
import os
import re
import shutil
import signal
import subprocess
import sys
import time

import pytest

XVFB = shutil.which("Xvfb")
XDOTOOL = shutil.which("xdotool")
LIBX11 = ctypes.util.find_library("X11")
pytestmark = [
    pytest.mark.skipif(
        XVFB is None or XDOTOOL is None or LIBX11 is None,
        reason="needs a virtual display: Debian's xvfb and xdotool (apt-get install xvfb "
        "xdotool; .ci/run installs them where they are missing)",
    ),
    pytest.mark.xdist_group("x-display"),  # one worker, one X server for the three
]

# Waits, in wall time, generous for a loaded 2-core machine. [s]
WINDOW_TIMEOUT_S = 90.0
EXIT_TIMEOUT_S = 120.0
# A walk of this long, without pushes or a stop, for the viewer. [s]
WALK = ["--set", "pushes=[]", "--set", "gait.stop_s=null"]


@pytest.fixture(scope="module")
def display() -> str:
    """A fresh X display, e.g. ':57', on a number no other server holds."""
    number = next(n for n in range(50, 200) if not os.path.exists(f"/tmp/.X{n}-lock"))
    server = subprocess.Popen(
        [XVFB, f":{number}", "-screen", "0", "1280x800x24", "-nolisten", "tcp"],
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
    )
    socket = f"/tmp/.X11-unix/X{number}"
    deadline = time.monotonic() + WINDOW_TIMEOUT_S
    while not os.path.exists(socket) and server.poll() is None:
        assert time.monotonic() < deadline, "Xvfb never opened its socket"
        time.sleep(0.1)
    assert server.poll() is None, f"Xvfb could not start on :{number}"
    yield f":{number}"
    server.terminate()
    server.wait(timeout=10)


def _view(display: str, *args: str) -> subprocess.Popen:
    env = {**os.environ, "DISPLAY": display}
    env.pop("MUJOCO_GL", None)  # a window: GLFW, not offscreen EGL
    return subprocess.Popen(
        [sys.executable, "-m", "mpc.cli", "view", "walk", *WALK, *args],
        env=env,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )


def _window(display: str, proc: subprocess.Popen) -> str:
    """The id of the viewer's window, once it is mapped."""
    deadline = time.monotonic() + WINDOW_TIMEOUT_S
    env = {**os.environ, "DISPLAY": display}
    while time.monotonic() < deadline:
        assert proc.poll() is None, proc.communicate()
        found = subprocess.run(
            [XDOTOOL, "search", "--onlyvisible", "--name", "MuJoCo"],
            env=env, capture_output=True, text=True, check=False,
        )  # fmt: skip
        if found.stdout.split():
            return found.stdout.split()[0]
        time.sleep(0.5)
    proc.kill()
    raise AssertionError("the viewer's window never appeared")


def _press(display: str, window: str, key: str) -> None:
    env = {**os.environ, "DISPLAY": display}
    subprocess.run([XDOTOOL, "windowfocus", "--sync", window], env=env, check=True)
    subprocess.run([XDOTOOL, "key", key], env=env, check=True)


def _close_window(display: str, window: str) -> None:
    """Ask the window to close as a window manager's close button does: a WM_DELETE_WINDOW
    client message (what GLFW reads as the window closing)."""
    x11 = ctypes.cdll.LoadLibrary(LIBX11)
    x11.XOpenDisplay.restype = ctypes.c_void_p
    x11.XOpenDisplay.argtypes = [ctypes.c_char_p]
    x11.XInternAtom.restype = ctypes.c_ulong
    x11.XInternAtom.argtypes = [ctypes.c_void_p, ctypes.c_char_p, ctypes.c_int]
    x11.XSendEvent.argtypes = [
        ctypes.c_void_p, ctypes.c_ulong, ctypes.c_int, ctypes.c_long, ctypes.c_void_p,
    ]  # fmt: skip
    x11.XFlush.argtypes = [ctypes.c_void_p]
    x11.XCloseDisplay.argtypes = [ctypes.c_void_p]

    class ClientMessage(ctypes.Structure):
        _fields_ = [
            ("type", ctypes.c_int),
            ("serial", ctypes.c_ulong),
            ("send_event", ctypes.c_int),
            ("display", ctypes.c_void_p),
            ("window", ctypes.c_ulong),
            ("message_type", ctypes.c_ulong),
            ("format", ctypes.c_int),
            ("data", ctypes.c_long * 5),
        ]

    class Event(ctypes.Union):
        _fields_ = [("xclient", ClientMessage), ("pad", ctypes.c_long * 24)]

    dpy = x11.XOpenDisplay(display.encode())
    assert dpy, f"cannot open display {display}"
    event = Event()
    event.xclient.type = 33  # ClientMessage
    event.xclient.window = int(window)
    event.xclient.message_type = x11.XInternAtom(dpy, b"WM_PROTOCOLS", 0)
    event.xclient.format = 32
    event.xclient.data[0] = x11.XInternAtom(dpy, b"WM_DELETE_WINDOW", 0)
    x11.XSendEvent(dpy, int(window), 0, 0, ctypes.byref(event))
    x11.XFlush(dpy)
    x11.XCloseDisplay(dpy)


def test_the_robot_walks_and_a_key_changes_the_command(display):
    # 2.5 s of simulated time: the viewer paces to real time, or runs slower on a loaded
    # machine; the run's own end, not a wall-clock wait, decides when it stops.
    proc = _view(display, "--set", "duration_s=2.5")
    window = _window(display, proc)
    _press(display, window, "Up")  # faster by 0.05 m/s
    out, err = proc.communicate(timeout=EXIT_TIMEOUT_S)
    assert proc.returncode == 0, err
    line = out.strip().splitlines()[-1]
    assert line.startswith("view: scenario ended (duration_s) at 2.5 s"), line
    assert "command +0.55 m/s" in line, line  # the walk's 0.50 m/s and one key press
    steps = int(re.search(r"(\d+) steps started", line).group(1))
    moved = float(re.search(r"CoM moved ([0-9.]+) m", line).group(1))
    assert steps >= 3 and moved > 0.4, line  # walking at about 0.5 m/s from 0.6 s
    assert "fell" not in line


def test_closing_the_window_ends_the_viewer(display):
    proc = _view(display, "--set", "duration_s=60")
    window = _window(display, proc)
    time.sleep(1.0)
    _close_window(display, window)
    out, err = proc.communicate(timeout=EXIT_TIMEOUT_S)
    assert proc.returncode == 0, err
    assert out.strip().splitlines()[-1].startswith("view: window closed at"), out


def test_ctrl_c_ends_the_viewer_with_exit_130(display):
    proc = _view(display, "--set", "duration_s=60")
    window = _window(display, proc)
    _press(display, window, "Up")  # a key first: the exit must not race the window's thread
    time.sleep(1.0)
    proc.send_signal(signal.SIGINT)
    _, err = proc.communicate(timeout=EXIT_TIMEOUT_S)
    assert proc.returncode == 130, err
    assert "interrupted" in err
