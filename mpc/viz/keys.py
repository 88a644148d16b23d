"""Steering from the keyboard in ``mpc view``: each key changes the live velocity command
(:class:`mpc.pattern.live.LiveCommands`) by a step; what the viewer's key callback gets
is a GLFW key code."""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

from mpc.pattern.live import LiveCommands

# One key press changes the command by this much. [m/s], [m/s], [rad/s]
FORWARD_STEP_MPS = 0.05
LATERAL_STEP_MPS = 0.05
YAW_STEP_RADPS = 0.1

# GLFW key codes (letters are their upper-case ASCII codes).
KEY_SPACE = 32
KEY_RIGHT, KEY_LEFT, KEY_DOWN, KEY_UP = 262, 263, 264, 265


@dataclass(frozen=True)
class KeyAction:
    keys: tuple[int, ...]
    what: str  # shown in the help line
    act: Callable[[LiveCommands], None]


def _nudge(forward: float = 0.0, lateral: float = 0.0, yaw: float = 0.0):
    def act(live: LiveCommands) -> None:
        now = live.current_velocity
        live.set_velocity(now[0] + forward, now[1] + lateral, now[2] + yaw)

    return act


def _toggle(live: LiveCommands) -> None:
    if live.moving:
        live.stop()
    else:
        live.start()


KEY_ACTIONS: tuple[KeyAction, ...] = (
    KeyAction((KEY_UP, ord("W")), "faster", _nudge(forward=FORWARD_STEP_MPS)),
    KeyAction((KEY_DOWN, ord("S")), "slower", _nudge(forward=-FORWARD_STEP_MPS)),
    KeyAction((KEY_LEFT, ord("A")), "step left", _nudge(lateral=LATERAL_STEP_MPS)),
    KeyAction((KEY_RIGHT, ord("D")), "step right", _nudge(lateral=-LATERAL_STEP_MPS)),
    KeyAction((ord("Q"),), "turn left", _nudge(yaw=YAW_STEP_RADPS)),
    KeyAction((ord("E"),), "turn right", _nudge(yaw=-YAW_STEP_RADPS)),
    KeyAction((KEY_SPACE,), "stop / walk", _toggle),
)
_BY_KEY = {k: a for a in KEY_ACTIONS for k in a.keys}

HELP = "arrows/WASD speed and side step, Q/E turn, space stop/walk, mouse: Ctrl+drag pushes"


def apply_key(keycode: int, live: LiveCommands) -> str | None:
    """Change ``live`` for a key press; what the key did (None: not a steering key)."""
    action = _BY_KEY.get(keycode)
    if action is None:
        return None
    action.act(live)
    return action.what


def status_lines(live: LiveCommands, status, pushes_by_person: int) -> tuple[str, str]:
    """The viewer's overlay: labels and values (the command in force and the CP-timing
    state of the controller's ``status``, a ControllerStatus)."""
    forward, lateral, yaw = live.current_velocity
    command = "stopped" if not live.moving else f"{forward:+.2f} m/s, {lateral:+.2f} m/s"
    left = "command\nturn\nphase\ntiming rule\nCP to threshold\npushes by you"
    ttt = status.time_to_threshold_s
    right = "\n".join(
        (
            command,
            f"{yaw:+.2f} rad/s",
            status.phase.name.lower(),
            status.rule.name.lower(),
            "-" if not math.isfinite(ttt) else f"{ttt * 1000.0:.0f} ms",
            str(pushes_by_person),
        )
    )
    return left, right
