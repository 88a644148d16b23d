"""The LIPM simulator for running: single stances joined by ballistic flight phases.

In stance the CoM follows the LIPM about the CoP held in the stance foot (the walking
simulator's integration); a lift-off of the stance foot while the other is in the air
starts a flight. In flight there is no ground force: the horizontal CoM velocity changes
only by a push (``F / m``). The flight lasts the pattern's ``flight_s`` (the take-off the
stance is assumed to produce, ``g T_f / 2`` upward; the LIPM keeps the CoM height), and
the other foot lands where it was sent, within the leg's reach of the CoM. A fall: the CoM
beyond the leg's reach of the stance foot (in stance), or not finite.
"""

from __future__ import annotations

import math

from mpc.config.schema import RobotConfig, SimulatorConfig
from mpc.geometry.frames import Vec2
from mpc.geometry.regions import clip_to_foot
from mpc.pattern.footstep import FootSide, Footstep, other_side
from mpc.sim.backend import TIME_EPS_S, Command, TouchdownEvent
from mpc.sim.lipm_sim import LipmSimulator

# A landing is kept this far inside the leg's reach of the CoM (so it is not a fall at
# once). [-]
LANDING_REACH_FRACTION = 0.999


class RunningLipmSimulator(LipmSimulator):
    """LIPM running. Starts in single support on ``stance``, the CoM at ``com_world``
    moving at ``com_vel_world`` (a run starts on its orbit), the other foot in the air.

    Args:
        flight_s: how long each flight lasts [s].
        (the rest as :class:`~mpc.sim.lipm_sim.LipmSimulator`).
    """

    def __init__(
        self,
        robot: RobotConfig,
        sim: SimulatorConfig,
        control_rate_hz: float,
        left: Footstep,
        right: Footstep,
        stance: FootSide,
        com_world: Vec2,
        com_vel_world: Vec2,
        flight_s: float,
        seed: int = 0,
    ) -> None:
        super().__init__(robot, sim, control_rate_hz, left, right, com_world, seed)
        self.set_com_state(com_world, com_vel_world)
        self._flight_s = flight_s
        self._contact = {"left": stance == "left", "right": stance == "right"}
        self._step_t = 0.0  # the last touchdown (a run starts at one) [s]
        self._land_at: float | None = None  # end of the flight under way [s]
        self._landing: FootSide | None = None
        self._cop = self._feet[stance].cop_world

    @property
    def in_flight(self) -> bool:
        return not (self._contact["left"] or self._contact["right"])

    def _stance_foot(self) -> Footstep | None:
        for side in ("left", "right"):
            if self._contact[side]:
                return self._feet[side]  # type: ignore[index]
        return None

    def step(self, command: Command) -> list[TouchdownEvent]:
        events: list[TouchdownEvent] = []
        if self.fell:
            self._t += self._dt_ctrl
            return events
        side = command.liftoff
        if side is not None and self._contact[side] and not self.in_flight:
            self._contact[side] = False
            self._landing = other_side(side)
            self._land_at = self._t + self._flight_s
        if command.swing_target is not None:
            self._swing_target = command.swing_target
        stance = self._stance_foot()
        if stance is not None:
            self._cop = self._clip_to_stance(stance, command.cop_world)
        for _ in range(self._n_sub):
            if self._land_at is not None and self._land_at <= self._t + TIME_EPS_S:
                events.append(self._touch_down())
            if self.in_flight:
                self._fly()
            else:
                self._integrate()
            if self._check_fall():
                break
        return events

    def _clip_to_stance(self, stance: Footstep, cop_world: Vec2) -> Vec2:
        return clip_to_foot(self._robot, stance.pos_world, stance.heading_rad, cop_world)

    def _fly(self) -> None:
        """Ballistic horizontally: only a push accelerates the CoM."""
        fx, fy = self._push.force_at(self._t)
        m = self._robot.mass_kg
        dt = self._dt
        ax, ay = fx / m, fy / m
        self._cx += self._vx * dt + 0.5 * ax * dt * dt
        self._cy += self._vy * dt + 0.5 * ay * dt * dt
        self._vx += ax * dt
        self._vy += ay * dt
        self._t += dt

    def _touch_down(self) -> TouchdownEvent:
        side = self._landing
        assert side is not None
        target = self._swing_target or self._feet[side]
        # The leg reaches at most its lean from the CoM.
        dx, dy = target.pos_world[0] - self._cx, target.pos_world[1] - self._cy
        reach = LANDING_REACH_FRACTION * self._max_lean_m
        dist = math.hypot(dx, dy)
        clipped = dist > reach
        if clipped:
            dx, dy = dx * reach / dist, dy * reach / dist
        landed = target.moved_to((self._cx + dx, self._cy + dy))
        event = TouchdownEvent(
            t_s=self._t,
            side=side,
            footstep=landed,
            commanded_world=target.pos_world,
            cp_world=self._measured_cp(),
            # A run's step: stance and flight, from the last touchdown to this one.
            swing_duration_s=self._t - self._step_t,
            reach_clipped=clipped,
            early_clipped=False,
        )
        self._feet[side] = landed
        self._contact[side] = True
        self._step_t = self._t
        self._land_at, self._landing, self._swing_target = None, None, None
        self._cop = landed.cop_world
        return event

    def _check_fall(self) -> bool:
        if self.in_flight:
            if not (math.isfinite(self._cx) and math.isfinite(self._cy)):
                self._record_fall(f"the state diverged at t={self._t:.3f} s")
            return self.fell
        return super()._check_fall()
