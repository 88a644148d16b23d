"""The simulator-backend interface: what the controller sees and what it commands.

The controller reads a :class:`Measurement` and returns a :class:`Command` every control
tick; it never touches a simulator. The fast LIPM simulator (:mod:`mpc.sim.lipm_sim`)
and the MuJoCo backend (:mod:`mpc.sim.mujoco_sim`) implement this interface.
"""

from __future__ import annotations

from abc import ABC, abstractmethod
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from mpc.geometry.frames import Vec2
from mpc.pattern.footstep import FootSide, Footstep


# Read-only by convention, not frozen: built every tick, and a frozen dataclass's
# __init__ takes about 6x as long (1.1 vs 0.17 us measured).
@dataclass(slots=True)
class FootState:
    """Where a foot is and whether it bears weight."""

    pos_world: Vec2  # foot centre [m, world]
    heading_rad: float  # [rad, world]
    in_contact: bool
    # Horizontal velocity of the sole [m/s, world]; None where the backend does not model
    # the swing foot's motion (the LIPM simulator puts it down where commanded).
    vel_world: Vec2 | None = None
    # Height of the sole above the ground it lifted off from [m]; 0 in contact, and where
    # the backend does not model the swing foot's motion.
    height_m: float = 0.0


# Read-only by convention, not frozen (as FootState).
@dataclass(slots=True)
class Measurement:
    """What the controller measures at a tick.

    ``cp_world`` is the measured capture point (with the backend's sensor noise);
    ``com_world``/``com_vel_world`` are the estimated CoM state it came from.
    """

    t_s: float
    cp_world: Vec2  # [m]
    com_world: Vec2  # [m]
    com_vel_world: Vec2  # [m/s]
    left: FootState
    right: FootState

    def foot(self, side: FootSide) -> FootState:
        return self.left if side == "left" else self.right


# Read-only by convention, not frozen (as FootState).
@dataclass(slots=True)
class Command:
    """What the controller asks for until the next tick.

    Attributes:
        cop_world: desired CoP [m, world]; the backend keeps it inside the support polygon.
        swing_target: where the swing foot is headed (``None`` when both feet are down).
        touchdown: put the swing foot down at ``swing_target``, making contact
            ``touchdown_in_s`` from now (the backend adds at least its latency).
        liftoff: lift this foot now (from double support).
        posture_shift_world: where the upper body's mass should move (posture adjustment,
            patent [0098]) [m, world]; a backend without arms ignores it.
    """

    cop_world: Vec2
    swing_target: Footstep | None = None
    touchdown: bool = False
    touchdown_in_s: float = 0.0  # [s]
    liftoff: FootSide | None = None
    posture_shift_world: Vec2 = (0.0, 0.0)


@dataclass(frozen=True, slots=True)
class TouchdownEvent:
    """A foot made contact.

    ``pos_world`` is where it landed, ``commanded_world`` where it was asked to;
    they differ when the backend clipped the step to the leg's reach (``reach_clipped``).
    ``early_clipped`` is set when the command came sooner than the minimum swing time.
    """

    t_s: float
    side: FootSide
    footstep: Footstep  # the footstep as landed
    commanded_world: Vec2
    cp_world: Vec2  # measured CP at contact [m]
    swing_duration_s: float
    reach_clipped: bool
    early_clipped: bool


# Slack when comparing event times with a physics clock. [s]
TIME_EPS_S = 1e-9


@dataclass(frozen=True, slots=True)
class HeldPush:
    """A horizontal force held on the body from ``start_s`` to ``end_s``."""

    force_world_n: Vec2  # [N]
    start_s: float  # [s]
    end_s: float  # [s]

    def force_at(self, t_s: float) -> Vec2:
        """The force acting at ``t_s`` [N] (zero outside the interval)."""
        if self.start_s - TIME_EPS_S <= t_s < self.end_s - TIME_EPS_S:
            return self.force_world_n
        return (0.0, 0.0)


NO_PUSH = HeldPush((0.0, 0.0), 0.0, 0.0)


def percentiles_us(samples_s: Sequence[float]) -> dict[str, float] | None:
    """``p50``, ``p99`` and ``max`` of timing samples, in microseconds (``None`` if empty)."""
    if len(samples_s) == 0:
        return None
    us = np.asarray(samples_s) * 1e6
    return {
        "p50": float(np.percentile(us, 50)),
        "p99": float(np.percentile(us, 99)),
        "max": float(us.max()),
    }


class SimulatorBackend(ABC):
    """A simulator the walking controller can run on."""

    @property
    @abstractmethod
    def control_period_s(self) -> float:
        """Time advanced by one :meth:`step` [s]."""

    @abstractmethod
    def measure(self) -> Measurement:
        """The measurement at the current time."""

    @abstractmethod
    def step(self, command: Command) -> list[TouchdownEvent]:
        """Apply ``command`` and advance one control period; the touchdowns it saw."""

    @abstractmethod
    def apply_push(self, force_world_n: Vec2, duration_s: float) -> None:
        """Start a horizontal push on the body now, held for ``duration_s``."""

    @abstractmethod
    def apply_impulse(self, dv_world_mps: Vec2) -> None:
        """Change the CoM's horizontal velocity by ``dv_world_mps`` [m/s] now (an
        instantaneous push)."""

    # Set once, by _record_fall, when the simulator's own rules judge a fall.
    _fall_reason: str | None = None

    @property
    def fell(self) -> bool:
        """Whether the robot has fallen (judged by the simulator's own physics rules)."""
        return self._fall_reason is not None

    @property
    def fall_reason(self) -> str | None:
        return self._fall_reason

    def _record_fall(self, reason: str) -> None:
        self._fall_reason = reason

    @property
    @abstractmethod
    def true_cp_world(self) -> Vec2:
        """The CP without sensor noise, for logs only (never for control) [m]."""

    @property
    @abstractmethod
    def cop_world(self) -> Vec2:
        """The CoP the backend applied last [m]."""

    @property
    @abstractmethod
    def push_force_world_n(self) -> Vec2:
        """The push force acting now [N]."""

    @property
    def user_force_world_n(self) -> Vec2:
        """A push a person applies now, outside the scenario (the viewer's mouse) [N,
        world]; (0, 0) on a backend without one."""
        return (0.0, 0.0)

    def measured_pivots_world(self) -> tuple[Vec2 | None, Vec2 | None]:
        """The ground's CoP and centroidal moment pivot [m, world], from one reading of
        the contact forces; each None when nothing bears weight. A backend that applies
        the CoP exactly and has no angular momentum (the LIPM) returns the applied CoP."""
        return self.cop_world, self.cop_world

    def measured_cop_world(self) -> Vec2 | None:
        """The CoP the ground's contact forces make [m, world]; None when nothing bears
        weight (:meth:`measured_pivots_world`)."""
        return self.measured_pivots_world()[0]

    def measured_cmp_world(self) -> Vec2 | None:
        """The centroidal moment pivot the contact forces make [m, world]: where the line
        through the CoM along the total ground force meets the ground; None when nothing
        bears weight (:meth:`measured_pivots_world`)."""
        return self.measured_pivots_world()[1]

    def stats(self) -> dict:
        """Backend figures for ``summary.json`` (e.g. solver timing, simulator warnings)."""
        return {}
