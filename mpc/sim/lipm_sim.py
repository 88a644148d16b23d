"""Fast LIPM simulator: a point mass at constant height on rectangular feet.

Physics runs at a whole multiple of the control rate (>= ``physics_rate_hz``), each
physics step integrated exactly (the CoP and any push force are constant over it). The
simulator enforces the robot's limits itself (math note section 7): the CoP stays in
the support polygon, a touchdown outside the reach range is clipped to it, a touchdown
sooner than the minimum swing time waits for it, and a swing longer than the maximum
comes down where it was headed. It judges falls by its own rule, not the controller's.

Plant faults (:class:`~mpc.sim.faults.PlantFaults`): actuation latency delays each
command (CoP, lift-off, touchdown) by whole control ticks; a mass mismatch changes how
far a push moves the plant; a CoM offset shifts the measured CoM and CP (the controller's
model puts the CoM elsewhere than it is); a ground friction coefficient makes the feet
slip (a fall) when the ground force ``m w^2 |c - p|`` needs more than ``mu m g``.
"""

from __future__ import annotations

import math
import random
from collections import deque

from mpc.config.schema import RobotConfig, SimulatorConfig
from mpc.geometry.frames import Vec2, circular_mean
from mpc.geometry.keepout import KeepOut
from mpc.geometry.polygon import polygon_union_hull
from mpc.geometry.regions import (
    clip_to_foot,
    clip_to_reach,
    foot_polygon_world,
    support_polygon_world,
)
from mpc.geometry.rise_reach import RiseReach
from mpc.lipm.model import GRAVITY_MPS2, omega
from mpc.pattern.footstep import FootSide, Footstep, other_side
from mpc.sim.backend import (
    NO_PUSH,
    TIME_EPS_S,
    Command,
    FootState,
    HeldPush,
    Measurement,
    SimulatorBackend,
    TouchdownEvent,
)
from mpc.sim.faults import PlantFaults
from mpc.sim.swing_clearance import SwingClearance
from mpc.terrain.foothold import Foothold
from mpc.terrain.sequence import GROUND_HEIGHT_M
from mpc.wbc.swing import SwingSettings

# A sole corner this far past a foothold's edge still counts as on it (rounding). [m]
FOOTHOLD_EDGE_TOLERANCE_M = 1e-6


class LipmSimulator(SimulatorBackend):
    """Point-mass LIPM with single support and instantaneous double support at touchdown.

    Args:
        robot: the robot's parameters.
        sim: simulator settings (physics rate, measurement noise).
        control_rate_hz: how often :meth:`step` is called [Hz].
        left, right: initial footsteps (both in contact).
        com_world: initial CoM [m]; at rest.
        seed: seeds the measurement noise.
        keepouts: patches a foot must not land on (landing on one is a fall).
        plant: plant faults (default: none).
        footholds: where the feet may stand (non-empty: a foot that lands not wholly on
            one of them is a fall; a swing sole, moved along the multibody robots' swing
            trajectory, that runs into one is a fall too).
        swing: that swing trajectory's settings (default: the robot's swing limits).
        ground: a floor at height 0 around the footholds (blocks on it): a foot may
            also land wholly on the floor, but not over a block's edge.
    """

    def __init__(
        self,
        robot: RobotConfig,
        sim: SimulatorConfig,
        control_rate_hz: float,
        left: Footstep,
        right: Footstep,
        com_world: Vec2,
        seed: int = 0,
        keepouts: list[KeepOut] | None = None,
        plant: PlantFaults | None = None,
        footholds: tuple[Foothold, ...] = (),
        swing: SwingSettings | None = None,
        ground: bool = False,
    ) -> None:
        self._robot = robot
        self._footholds = footholds
        self._ground = ground
        self._swing_sole = (
            SwingClearance(
                footholds,
                0.5 * robot.foot_length_m,
                0.5 * robot.foot_width_m,
                swing or SwingSettings(max_accel_mps2=robot.swing_max_accel_mps2),
            )
            if footholds
            else None
        )
        self._rise = RiseReach.of(robot)
        self._plant = plant = plant or PlantFaults()
        self._keepouts = keepouts or []
        self._w = omega(robot.com_height_m)
        self._dt_ctrl = 1.0 / control_rate_hz
        self._n_sub = max(1, math.ceil(sim.physics_rate_hz * self._dt_ctrl - 1e-9))
        self._dt = self._dt_ctrl / self._n_sub
        wdt = self._w * self._dt
        self._ch, self._sh = math.cosh(wdt), math.sinh(wdt)
        self._noise = sim.cp_noise_std_m
        self._rng = random.Random(seed)
        self._max_lean_m = math.sqrt(robot.leg_length_m**2 - robot.com_height_m**2)
        self._inv_mw2 = 1.0 / (robot.mass_kg * plant.mass_scale * self._w * self._w)
        self._delay_ticks = round(plant.latency_s / self._dt_ctrl)
        self._queue: deque[Command] = deque()

        self._t = 0.0
        self._cx, self._cy = float(com_world[0]), float(com_world[1])
        self._vx = self._vy = 0.0
        self._feet: dict[FootSide, Footstep] = {"left": left, "right": right}
        self._contact: dict[FootSide, bool] = {"left": True, "right": True}
        self._liftoff_t: float | None = None
        self._swing_target: Footstep | None = None
        self._touchdown_at: float | None = None  # scheduled contact time [s]
        self._touchdown_target: Footstep | None = None
        self._early_clipped = False
        self._cop: Vec2 = (self._cx, self._cy)
        self._push = NO_PUSH

    # -- SimulatorBackend -------------------------------------------------------------
    @property
    def control_period_s(self) -> float:
        return self._dt_ctrl

    @property
    def physics_period_s(self) -> float:
        return self._dt

    @property
    def t_s(self) -> float:
        return self._t

    @property
    def true_cp_world(self) -> Vec2:
        return (self._cx + self._vx / self._w, self._cy + self._vy / self._w)

    @property
    def cop_world(self) -> Vec2:
        return self._cop

    @property
    def push_force_world_n(self) -> Vec2:
        return self._push.force_at(self._t)

    @property
    def swing_sole_checks(self) -> int:
        """Ticks the swing sole was checked against the blocks (0 without footholds)."""
        return 0 if self._swing_sole is None else self._swing_sole.checks

    def com_state(self) -> tuple[Vec2, Vec2]:
        """True CoM position [m] and velocity [m/s] (for tests and logs)."""
        return (self._cx, self._cy), (self._vx, self._vy)

    def set_com_state(self, com_world: Vec2, com_vel_world: Vec2) -> None:
        """Place the CoM (tests, and trials that start from a given state)."""
        self._cx, self._cy = float(com_world[0]), float(com_world[1])
        self._vx, self._vy = float(com_vel_world[0]), float(com_vel_world[1])

    def _measured_cp(self) -> Vec2:
        cpx, cpy = self.true_cp_world
        if self._noise > 0.0:
            cpx += self._rng.gauss(0.0, self._noise)
            cpy += self._rng.gauss(0.0, self._noise)
        return (cpx, cpy)

    def _model_offset_world(self) -> Vec2:
        """Where the controller's model puts the CoM, relative to the plant's [m]: minus
        the plant's CoM offset, turned with the walking heading."""
        ox, oy = self._plant.com_offset_base_m
        if ox == 0.0 and oy == 0.0:
            return (0.0, 0.0)
        h = circular_mean([f.heading_rad for f in self._feet.values()])
        c, s = math.cos(h), math.sin(h)
        return (-(c * ox - s * oy), -(s * ox + c * oy))

    def measure(self) -> Measurement:
        left, right = self._feet["left"], self._feet["right"]
        dx, dy = self._model_offset_world()
        cpx, cpy = self._measured_cp()
        return Measurement(
            t_s=self._t,
            cp_world=(cpx + dx, cpy + dy),
            com_world=(self._cx + dx, self._cy + dy),
            com_vel_world=(self._vx, self._vy),
            left=FootState(left.pos_world, left.heading_rad, self._contact["left"]),
            right=FootState(right.pos_world, right.heading_rad, self._contact["right"]),
        )

    def apply_push(self, force_world_n: Vec2, duration_s: float) -> None:
        f = (float(force_world_n[0]), float(force_world_n[1]))
        self._push = HeldPush(f, self._t, self._t + duration_s)

    def apply_impulse(self, dv_world_mps: Vec2) -> None:
        self._vx += float(dv_world_mps[0])
        self._vy += float(dv_world_mps[1])

    def _delayed(self, command: Command) -> Command:
        """The command issued ``latency`` ago (the CoP held before the first arrives)."""
        self._queue.append(command)
        if len(self._queue) <= self._delay_ticks:
            return Command(cop_world=self._cop)
        return self._queue.popleft()

    def step(self, command: Command) -> list[TouchdownEvent]:
        events: list[TouchdownEvent] = []
        if self.fell:
            self._t += self._dt_ctrl
            return events
        if self._delay_ticks:
            command = self._delayed(command)
        self._handle_liftoff(command)
        swing = self._swing_side()
        sole = self._swing_sole
        if swing is not None:
            if command.swing_target is not None:
                self._swing_target = command.swing_target
                if sole is not None:
                    sole.aim(self._t, command.swing_target)
            if command.touchdown and self._touchdown_at is None:
                self._schedule_touchdown(command.touchdown_in_s)
                if sole is not None and self._touchdown_at is not None:
                    sole.touch_down(self._t, self._touchdown_at - self._t)
        self._cop = self._clip_cop(command.cop_world)
        slips = bool(self._plant.friction)
        for _ in range(self._n_sub):
            if self._liftoff_t is not None and self._touchdown_at is None:
                self._maybe_force_touchdown()
            if self._touchdown_at is not None and self._touchdown_at <= self._t + TIME_EPS_S:
                events.append(self._land())
            self._integrate()
            if self._check_fall() or (slips and self._check_slip()):
                break
        if sole is not None and not self.fell:
            reason = sole.check(self._t)
            if reason is not None:
                self._record_fall(reason)
        return events

    # -- internals ----------------------------------------------------------------------
    def _swing_side(self) -> FootSide | None:
        for side in ("left", "right"):
            if not self._contact[side]:
                return side  # type: ignore[return-value]
        return None

    def _stance(self) -> Footstep:
        swing = self._swing_side()
        assert swing is not None
        return self._feet[other_side(swing)]

    def _handle_liftoff(self, command: Command) -> None:
        side = command.liftoff
        if side is None or not (self._contact["left"] and self._contact["right"]):
            return
        self._contact[side] = False
        self._liftoff_t = self._t
        self._swing_target = command.swing_target
        if self._swing_sole is not None:
            nominal_s = self._feet[other_side(side)].stance_s
            self._swing_sole.lift_off(self._t, self._feet[side], nominal_s)

    def _schedule_touchdown(self, delay_s: float) -> None:
        assert self._liftoff_t is not None
        asked = self._t + max(delay_s, self._robot.touchdown_latency_s)
        earliest = self._liftoff_t + self._robot.min_swing_s
        self._early_clipped = asked < earliest - TIME_EPS_S
        self._touchdown_at = max(asked, earliest)

    def _maybe_force_touchdown(self) -> None:
        """A swing past the maximum swing time comes down where it was headed (called while
        a swing is on and no touchdown is scheduled)."""
        assert self._liftoff_t is not None
        if self._t - self._liftoff_t >= self._robot.max_swing_s - TIME_EPS_S:
            self._early_clipped = False
            self._touchdown_at = self._t

    def _land(self) -> TouchdownEvent:
        swing = self._swing_side()
        assert swing is not None and self._liftoff_t is not None
        stance = self._stance()
        target = self._swing_target or self._feet[swing]
        reach = self._rise.at(target.height_m - stance.height_m)
        pos, clipped = clip_to_reach(reach, stance, target.pos_world)
        # The sole lands on the top of the foothold under it (the floor off them, or the
        # target's height without footholds).
        hold = self._foothold_under(pos, target.heading_rad)
        floor_m = GROUND_HEIGHT_M if self._footholds and self._ground else target.height_m
        landed = target.moved_to(pos, floor_m if hold is None else hold.height_m)
        event = TouchdownEvent(
            t_s=self._t,
            side=swing,
            footstep=landed,
            commanded_world=target.pos_world,
            cp_world=self._measured_cp(),
            swing_duration_s=self._t - self._liftoff_t,
            reach_clipped=clipped,
            early_clipped=self._early_clipped,
        )
        self._feet[swing] = landed
        self._contact[swing] = True
        self._touchdown_at = None
        self._swing_target = None
        sole = self._swing_sole
        if sole is not None:
            sole.landed()
        if landed.is_stop:
            self._liftoff_t = None  # both feet stay down
        else:
            self._contact[other_side(swing)] = False
            self._liftoff_t = self._t
            if sole is not None:
                sole.lift_off(self._t, self._feet[other_side(swing)], landed.stance_s)
        self._cop = self._clip_cop(landed.cop_world)
        for k in self._keepouts:
            if k.overlaps_foot(self._robot, landed.pos_world, landed.heading_rad):
                self._record_fall(
                    f"{swing} foot landed on keep-out {k.name or 'patch'} at t={self._t:.3f} s"
                )
        if self._footholds and not self._on_foothold(landed):
            x, y = landed.pos_world
            if not self._ground:
                self._record_fall(
                    f"{swing} foot landed at ({x:.3f}, {y:.3f}) m, not wholly on any foothold, "
                    f"at t={self._t:.3f} s"
                )
            elif hold is not None:  # partly on a block: over its edge
                self._record_fall(
                    f"{swing} foot landed at ({x:.3f}, {y:.3f}) m over the edge of {hold.name}, "
                    f"at t={self._t:.3f} s"
                )
        return event

    def _foothold_under(self, pos_world: Vec2, heading_rad: float) -> Foothold | None:
        """The foothold whose top the sole centred there lands on (the highest of those
        it overlaps), or None."""
        sole = foot_polygon_world(self._robot, pos_world, heading_rad)
        if not sole.is_degenerate:  # a sole that only grazes an edge is not over it
            sole = sole.shrunk([FOOTHOLD_EDGE_TOLERANCE_M] * len(sole.vertices)) or sole
        under = [f for f in self._footholds if f.polygon.overlaps(sole)]
        return max(under, key=lambda f: f.height_m) if under else None

    def _on_foothold(self, foot: Footstep) -> bool:
        """The simulator's own test: every corner of the sole inside one foothold."""
        sole = foot_polygon_world(self._robot, foot.pos_world, foot.heading_rad)
        return any(
            all(f.polygon.contains(v, FOOTHOLD_EDGE_TOLERANCE_M) for v in sole.vertices)
            for f in self._footholds
        )

    def _clip_cop(self, cop_world: Vec2) -> Vec2:
        swing = self._swing_side()
        if swing is None:
            hull = polygon_union_hull(
                [support_polygon_world(self._robot, f) for f in self._feet.values()]
            )
            return hull.closest_point(cop_world)
        stance = self._feet[other_side(swing)]
        return clip_to_foot(self._robot, stance.pos_world, stance.heading_rad, cop_world)

    def _integrate(self) -> None:
        px, py = self._cop
        fx, fy = self._push.force_at(self._t)
        px -= fx * self._inv_mw2
        py -= fy * self._inv_mw2
        ch, sh, w = self._ch, self._sh, self._w
        rx, ry = self._cx - px, self._cy - py
        self._cx = px + rx * ch + self._vx * sh / w
        self._cy = py + ry * ch + self._vy * sh / w
        self._vx = rx * w * sh + self._vx * ch
        self._vy = ry * w * sh + self._vy * ch
        self._t += self._dt

    def _check_slip(self) -> bool:
        """Fallen when the ground force needs more friction than the ground has (called
        when the plant has friction faults)."""
        mu = self._plant.friction_at(self._t)
        if mu is None:
            return False
        need = self._w * self._w * math.hypot(self._cx - self._cop[0], self._cy - self._cop[1])
        if need > mu * GRAVITY_MPS2:
            self._record_fall(
                f"the feet slipped at t={self._t:.3f} s: the ground force needed friction "
                f"{need / GRAVITY_MPS2:.2f}, more than the ground's {mu:g}"
            )
        return self.fell

    def _check_fall(self) -> bool:
        """Fallen when the CoM is beyond what every stance leg can support at z0."""
        best = math.inf
        cx, cy, contact, feet = self._cx, self._cy, self._contact, self._feet
        for side in ("left", "right"):
            if contact[side]:
                f = feet[side].pos_world  # type: ignore[index]
                best = min(best, math.hypot(cx - f[0], cy - f[1]))
        if best > self._max_lean_m:
            self._record_fall(
                f"CoM {best:.3f} m from the nearest stance foot exceeds the leg's reach "
                f"{self._max_lean_m:.3f} m at t={self._t:.3f} s"
            )
        return self.fell
