"""Swing-foot trajectory: quintic segments re-planned from the desired state.

Horizontal: a quintic from the current desired position, velocity and acceleration to
the target at the landing time, re-planned whenever the target or the landing time
moves (re-planning a quintic from its own state with unchanged end conditions reproduces
it, so updates are smooth). Vertical: up to the clearance by ``rise_fraction`` of the
nominal swing, held there, and down to the ground when touchdown is commanded, arriving at
the commanded contact time with a small downward speed so contact is made for sure.

Over terrain the foot lands at its target's height, and the clearance is counted from the
highest ground along the way (the lift-off, the landing, any block the sole passes over).
When that ground is above the lift-off height (a step up), the foot rises before it moves:
the horizontal motion starts once the foot is ``edge_clearance_m`` above it, so the toe
cannot catch a riser's edge.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from mpc.geometry.swing_reach import DEFAULT_SWING_MAX_ACCEL_MPS2, QUINTIC_PEAK_ACCEL

# A foot this far above its hover height when told to touch down lands early (at
# ``SwingSettings.early_landing_speed_mps``): above the few millimetres a hovering foot
# is off its height. [m]
EARLY_LANDING_MARGIN_M = 0.005
# Shortest time a quintic segment is planned over (a faster move is not asked of a leg). [s]
MIN_SEGMENT_S = 0.03
# A target closer than this to the last one is the same target (numpy's allclose). [m], [-]
TARGET_ATOL_M = 1e-6
TARGET_RTOL = 1e-5
# Shortest time the foot is given to go down from its swing height to hover (a step
# down lowers it only once it is over its target). [s]
MIN_LOWERING_S = 0.1
# Over a step down the foot goes down once this close to its target (horizontally). [m]
STEP_DOWN_NEAR_M = 0.02
# A target this close to where the ending move goes waits for the move to end (a larger
# one, a step adjustment, is re-planned at once). [m]
DEFER_MAX_M = 0.01
# Halvings of the rise segment that find when the sole passes a height (1e-6 of it). [-]
BISECTION_STEPS = 20


Quintic = tuple[float, float, float, float, float, float]


def quintic(
    p0: float, v0: float, a0: float, p1: float, v1: float, a1: float, duration_s: float
) -> Quintic:
    """Coefficients ``c[k]`` (``p(t) = sum c_k t^k``) of a quintic matching both ends, one
    axis (plain floats: a tick re-plans a swing foot's axes, and numpy on 2-vectors took
    several times as long)."""
    T = max(duration_s, 1e-6)
    p0, v0, a0, p1, v1, a1 = (float(x) for x in (p0, v0, a0, p1, v1, a1))
    c0, c1, c2 = p0, v0, 0.5 * a0
    h = p1 - p0 - v0 * T - 0.5 * a0 * T**2
    dv = v1 - v0 - a0 * T
    da = a1 - a0
    c3 = (10 * h - 4 * dv * T + 0.5 * da * T**2) / T**3
    c4 = (-15 * h + 7 * dv * T - da * T**2) / T**4
    c5 = (6 * h - 3 * dv * T + 0.5 * da * T**2) / T**5
    return (c0, c1, c2, c3, c4, c5)


def evaluate(c: Quintic, t: float) -> tuple[float, float, float]:
    """Position, velocity and acceleration of a quintic at ``t``."""
    t = float(t)
    p = c[0] + t * (c[1] + t * (c[2] + t * (c[3] + t * (c[4] + t * c[5]))))
    v = c[1] + t * (2 * c[2] + t * (3 * c[3] + t * (4 * c[4] + t * 5 * c[5])))
    a = 2 * c[2] + t * (6 * c[3] + t * (12 * c[4] + t * 20 * c[5]))
    return p, v, a


def _close(a: tuple[float, float], b: tuple[float, float]) -> bool:
    """``np.allclose(a, b, atol=TARGET_ATOL_M)`` for two finite 2-vectors, without numpy's
    overhead (about 20 us a call, every tick)."""
    return all(
        abs(x - y) <= TARGET_ATOL_M + TARGET_RTOL * abs(y) for x, y in zip(a, b, strict=True)
    )


@dataclass
class SwingSettings:
    clearance_m: float = 0.05  # foot height above the ground in mid-swing [m]
    rise_fraction: float = 0.35  # of the nominal swing spent rising [-]
    hover_m: float = 0.015  # height held from ``hover_fraction`` on, ready to land [m]
    hover_fraction: float = 0.85  # of the nominal swing [-]
    landing_speed_mps: float = 0.15  # downward speed at the planned contact [m/s]
    # The sole reaches its target above ground by this fraction of the nominal swing (or
    # the landing time, if sooner), so an early touchdown lands close to it. [-]
    arrive_fraction: float = 0.7
    # The same over a step down: sooner, as the foot goes down only once it is over its
    # target (and the touchdown may come before it has). [-]
    step_down_arrive_fraction: float = 0.5
    # A foot commanded down while still above its hover height by more than
    # ``EARLY_LANDING_MARGIN_M`` (an early touchdown, as after a push) lands at this speed
    # instead, if faster: a slow final approach from high up left the tracked foot up to
    # 60 ms late. 0: every landing at ``landing_speed_mps``. [m/s]
    early_landing_speed_mps: float = 0.0
    # A re-planned horizontal move asks no more than about this acceleration: a target
    # moved late is reached a little after contact rather than by a jerk (the robot's
    # ``swing_max_accel_mps2``, which the controller plans with). [m/s^2]
    max_accel_mps2: float = DEFAULT_SWING_MAX_ACCEL_MPS2
    # Over a step up, the sole is this far above the highest ground on its way before it
    # moves toward the target. [m]
    edge_clearance_m: float = 0.02


class SwingTrajectory:
    """Desired sole position (3,) [m, world] of one swing, updated as the plan moves."""

    def __init__(
        self,
        t0_s: float,
        start_world: np.ndarray,
        nominal_s: float,
        settings: SwingSettings | None = None,
    ) -> None:
        self.s = settings or SwingSettings()
        self._t0 = t0_s
        self._nominal = nominal_s
        self._pos = np.array(start_world, dtype=float)
        self._vel = np.zeros(3)
        self._acc = np.zeros(3)
        self._ground_z = float(start_world[2])
        self._land_z = self._ground_z  # where the sole lands [m, world]
        self._top_z = self._ground_z  # highest ground on the way [m, world]
        self._xy_from_t = t0_s  # the horizontal motion starts no earlier [s]
        self._land_t = t0_s + nominal_s
        self._descending = False
        self._lowering = False
        self._landing_speed = self.s.landing_speed_mps  # of this swing's descent [m/s]
        self._target = (float(self._pos[0]), float(self._pos[1]))
        self._land_xy_t = t0_s  # the horizontal move's end [s]
        self._xy_deferred = False  # a re-plan waits for the ending move to end
        self._plan_z(t0_s)
        self._plan_xy(t0_s)

    @property
    def descending(self) -> bool:
        return self._descending

    @property
    def land_z_m(self) -> float:
        """Height the foot lands at [m, world] (its lift-off height until told)."""
        return self._land_z

    def set_target(
        self,
        t_s: float,
        target_xy: np.ndarray,
        land_z_m: float | None = None,
        top_z_m: float | None = None,
    ) -> None:
        """A (possibly new) landing point; re-plans the horizontal motion if it moved.

        ``land_z_m``: the sole's height there [m, world] (default: unchanged);
        ``top_z_m``: the highest ground the sole passes over [m, world] (default: the
        higher of lift-off and landing). A changed height re-plans the vertical motion
        while the foot still rises or hovers.
        """
        target = (float(target_xy[0]), float(target_xy[1]))
        land = self._land_z if land_z_m is None else float(land_z_m)
        top = max(self._ground_z, land, land if top_z_m is None else float(top_z_m))
        heights_moved = abs(land - self._land_z) > TARGET_ATOL_M or (
            abs(top - self._top_z) > TARGET_ATOL_M
        )
        if _close(target, self._target) and not heights_moved:
            return
        self._sync(t_s)
        if heights_moved and not self._descending:
            self._land_z, self._top_z = land, top
            self._plan_z(t_s)
            self._xy_from_t = self._time_above(top + self.s.edge_clearance_m, t_s)
        self._target = target
        self._plan_xy(t_s)

    def touch_down(
        self, t_s: float, contact_in_s: float, measured_z_m: float | None = None
    ) -> None:
        """Start the descent now, to make contact ``contact_in_s`` from now; a foot
        (desired, or ``measured_z_m`` [m, world] if higher) still well above its hover
        height lands at the early-landing speed."""
        self._sync(t_s)
        self._land_t = t_s + max(contact_in_s, MIN_SEGMENT_S)
        self._descending = True
        height = self._pos[2] if measured_z_m is None else max(self._pos[2], measured_z_m)
        if height - self._land_z > self.s.hover_m + EARLY_LANDING_MARGIN_M:
            self._landing_speed = max(self.s.landing_speed_mps, self.s.early_landing_speed_mps)
        self._plan_z(t_s)
        self._plan_xy(t_s)

    def reference(self, t_s: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Desired position, velocity, acceleration at ``t_s``."""
        self._sync(t_s)
        return self._pos.copy(), self._vel.copy(), self._acc.copy()

    # -- internals ----------------------------------------------------------------------
    def _sync(self, t_s: float) -> None:
        """Advance the desired state to ``t_s`` along the current segments."""
        if self._xy_deferred and t_s >= self._land_xy_t:
            # The move that was ending has ended, at rest: now re-plan toward the target.
            self._xy_deferred = False
            end = self._land_xy_t
            self._sync_xy(end)
            self._plan_xy(end)
        self._sync_xy(t_s)
        self._sync_z(t_s)

    def _sync_xy(self, t_s: float) -> None:
        txy = max(min(t_s, self._land_xy_t) - self._xy_t0, 0.0)
        moving = t_s <= self._land_xy_t
        pos, vel, acc = self._pos, self._vel, self._acc
        for axis, c in enumerate(self._xy):
            p, v, a = evaluate(c, txy)
            pos[axis] = p
            vel[axis], acc[axis] = (v, a) if moving else (0.0, 0.0)

    def _sync_z(self, t_s: float) -> None:
        tz = t_s - self._z_t0
        if tz <= self._z_T:
            pz, vz, az = evaluate(self._z, tz)
        elif not self._descending and not self._lowering and self._may_lower():
            # Risen: go down to the hover height, ready for an early or late touchdown.
            self._lowering = True
            self._plan_z(self._z_t0 + self._z_T if not self._steps_down() else t_s)
            self._sync(t_s)
            return
        else:  # past the segment's end: hold (hover) or keep moving down slowly (descent)
            pz, _, _ = evaluate(self._z, self._z_T)
            vz = -self._landing_speed if self._descending else 0.0
            pz = pz + vz * (tz - self._z_T)
            az = 0.0
        self._pos[2], self._vel[2], self._acc[2] = float(pz), float(vz), float(az)

    def _may_lower(self) -> bool:
        """Whether the risen foot may start down to its hover height (called past the
        rise's end): at once, or over a step down (landing below the highest ground on
        the way) once it is within ``STEP_DOWN_NEAR_M`` of its target, so the heel does
        not catch the edge it steps down from."""
        if not self._steps_down():
            return True
        dx, dy = self._target[0] - self._pos[0], self._target[1] - self._pos[1]
        return dx * dx + dy * dy <= STEP_DOWN_NEAR_M**2

    def _steps_down(self) -> bool:
        """Whether the foot lands below the highest ground on its way."""
        return self._land_z < self._top_z - TARGET_ATOL_M

    def _time_above(self, z_m: float, t_s: float) -> float:
        """When the rising sole reaches ``z_m`` [m, world] (``t_s`` if it is there or does
        not rise above the lift-off ground to it; the rise's end if it never does)."""
        if z_m <= self._ground_z + self.s.edge_clearance_m or self._pos[2] >= z_m:
            return t_s
        if self._lowering or self._descending:
            return t_s
        lo, hi = 0.0, self._z_T
        if evaluate(self._z, hi)[0] < z_m:
            return self._z_t0 + hi
        for _ in range(BISECTION_STEPS):  # the rise is monotone
            mid = 0.5 * (lo + hi)
            lo, hi = (mid, hi) if evaluate(self._z, mid)[0] < z_m else (lo, mid)
        return self._z_t0 + hi

    def _plan_xy(self, t_s: float) -> None:
        # Held in place until the sole is above the ground it must pass over.
        t_s = max(t_s, self._xy_from_t)
        fraction = (
            self.s.step_down_arrive_fraction if self._steps_down() else self.s.arrive_fraction
        )
        arrive = min(self._land_t, self._t0 + fraction * self._nominal)
        if arrive < t_s + MIN_SEGMENT_S:
            if t_s < self._land_xy_t <= min(t_s + MIN_SEGMENT_S, self._land_t) and (
                self._end_offset_m() <= DEFER_MAX_M
            ):
                # The move ends within MIN_SEGMENT_S, before contact: let it end and
                # re-plan from rest then. Stretching a braking move to the contact carried
                # its braking on and took the foot back (2.6 cm measured over a step
                # down, the toe back over the edge it steps from).
                self._xy_deferred = True
                return
            # Past the arrival time: spread a late correction over the time left to contact.
            arrive = self._land_t
        # No faster than the acceleration a leg can give (peak of a rest-to-rest quintic
        # over distance h in time T: QUINTIC_PEAK_ACCEL h / T^2).
        dist = float(np.hypot(self._target[0] - self._pos[0], self._target[1] - self._pos[1]))
        least = max(MIN_SEGMENT_S, math.sqrt(QUINTIC_PEAK_ACCEL * dist / self.s.max_accel_mps2))
        end = max(arrive, t_s + least)
        self._xy_t0, self._land_xy_t = t_s, end
        self._xy = tuple(
            quintic(self._pos[k], self._vel[k], self._acc[k], self._target[k], 0.0, 0.0, end - t_s)
            for k in (0, 1)
        )

    def _end_offset_m(self) -> float:
        """How far the target is from where the current horizontal move ends [m]."""
        T = self._land_xy_t - self._xy_t0
        ex, ey = (evaluate(c, T)[0] for c in self._xy)
        return math.hypot(self._target[0] - ex, self._target[1] - ey)

    def _plan_z(self, t_s: float) -> None:
        s = self.s
        if self._descending:
            T = max(self._land_t - t_s, MIN_SEGMENT_S)
            goal, vgoal = self._land_z, -self._landing_speed
        elif self._lowering:
            T = max(self._t0 + s.hover_fraction * self._nominal - t_s, MIN_LOWERING_S)
            goal, vgoal = self._land_z + s.hover_m, 0.0
        else:
            T = max(self._t0 + s.rise_fraction * self._nominal - t_s, MIN_SEGMENT_S)
            goal, vgoal = self._top_z + s.clearance_m, 0.0
        self._z_t0, self._z_T = t_s, T
        self._z = quintic(self._pos[2], self._vel[2], self._acc[2], goal, vgoal, 0.0, T)
