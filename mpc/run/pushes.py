"""Push schedule: when each scenario push starts and which force it applies."""

from __future__ import annotations

import math
from dataclasses import dataclass

from mpc.config.schema import PushConfig
from mpc.control.controller import ControllerStatus, Phase
from mpc.geometry.frames import Vec2, rotate
from mpc.pattern.footstep import side_sign
from mpc.sim.backend import SimulatorBackend

# Phases in which a step is under way (a push at a step and phase can start).
STEPPING = (Phase.WALKING, Phase.FLIGHT)
# Walking-frame angles of the sagittal named directions [deg].
NAMED_DIRECTION_DEG = {"forward": 0.0, "backward": 180.0}


@dataclass(frozen=True, slots=True)
class AppliedPush:
    """A push as it was applied."""

    t_s: float
    force_world_n: Vec2  # held force; zero for an impulse [N]
    duration_s: float  # how long it was held; 0 for an impulse [s]
    dv_mps: float  # |F| dt / m, or the impulse [m/s]
    step_index: int
    direction: str
    dv_world_mps: Vec2 = (0.0, 0.0)  # the velocity change as a vector, F dt / m [m/s]
    impulse: bool = False  # an instantaneous velocity change


def walking_frame_angle_deg(push: PushConfig, status: ControllerStatus) -> float:
    """The push direction as an angle in the walking frame (0 forward, 90 left) [deg]."""
    if push.direction_deg is not None:
        return push.direction_deg
    assert push.direction is not None
    if push.direction in NAMED_DIRECTION_DEG:
        return NAMED_DIRECTION_DEG[push.direction]
    # Lateral: outward points toward the stance foot's side, inward toward the swing foot's.
    stance_sign = side_sign(status.stance_side or "left")
    return 90.0 * stance_sign if push.direction == "outward" else -90.0 * stance_sign


def push_label(push: PushConfig) -> str:
    """How a push's direction was given, for the summary."""
    if push.direction is not None:
        return push.direction
    if push.direction_deg is not None:
        return f"{push.direction_deg:g} deg"
    return "vector"


def push_when(push: PushConfig) -> str:
    """When a push was scheduled, for messages."""
    if push.t_s is not None:
        return f"t = {push.t_s:g} s"
    return f"step {push.step} at phase {push.phase:g}"


def push_force_world(push: PushConfig, status: ControllerStatus) -> Vec2:
    """The push force in the world frame [N] (an impulse: see :func:`impulse_world`)."""
    if push.force_n is not None:
        return (float(push.force_n[0]), float(push.force_n[1]))
    assert push.magnitude_n is not None
    return rotate((push.magnitude_n, 0.0), _world_angle_rad(push, status))


def impulse_world(push: PushConfig, status: ControllerStatus) -> Vec2:
    """An impulse push's velocity change in the world frame [m/s]."""
    assert push.impulse_mps is not None
    return rotate((push.impulse_mps, 0.0), _world_angle_rad(push, status))


def _world_angle_rad(push: PushConfig, status: ControllerStatus) -> float:
    return math.radians(walking_frame_angle_deg(push, status)) + status.stance_heading_rad


def start_push(
    push: PushConfig, status: ControllerStatus, sim: SimulatorBackend, t_s: float, mass_kg: float
) -> AppliedPush:
    """Apply ``push`` on the backend ``sim`` now; the :class:`AppliedPush` record."""
    if push.is_impulse:
        dv = impulse_world(push, status)
        sim.apply_impulse(dv)
        return AppliedPush(
            t_s, (0.0, 0.0), 0.0, math.hypot(*dv), status.step_index, push_label(push), dv, True
        )
    force = push_force_world(push, status)
    sim.apply_push(force, push.duration_s)
    dv = (force[0] * push.duration_s / mass_kg, force[1] * push.duration_s / mass_kg)
    return AppliedPush(
        t_s,
        force,
        push.duration_s,
        math.hypot(*force) * push.duration_s / mass_kg,
        status.step_index,
        push_label(push),
        dv,
    )


class PushSchedule:
    """Starts each push once its time, or its step and swing phase, comes."""

    def __init__(self, pushes: list[PushConfig], half_tick_s: float) -> None:
        self._pending = list(pushes)
        self._half_tick = half_tick_s

    @property
    def pending(self) -> list[PushConfig]:
        """Pushes that have not started yet."""
        return list(self._pending)

    def due(self, t_s: float, status: ControllerStatus) -> list[PushConfig]:
        """Pushes that start at this tick (removed from the schedule)."""
        if not self._pending:
            return []
        ready = [p for p in self._pending if self._is_due(p, t_s, status)]
        for p in ready:
            self._pending.remove(p)
        return ready

    def _is_due(self, push: PushConfig, t_s: float, status: ControllerStatus) -> bool:
        if push.t_s is not None:
            return t_s + self._half_tick >= push.t_s
        return (
            status.phase in STEPPING
            and status.step_index == push.step
            and status.swing_elapsed_s + self._half_tick
            >= (push.phase or 0.0) * status.nominal_swing_s
        )
