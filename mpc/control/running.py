"""Running with mechanically-timed lift-off (patent claim 10) on the LIPM.

A step is a stance on one foot and a flight. In stance the controller predicts the CP at
the end of a flight that would start now, ``xi + w (xi - c) T_f``, and leaves the ground
when that prediction reaches the threshold: the next pattern footstep plus the orbit's
touchdown offset (:mod:`mpc.lipm.running`); clock timing leaves after the nominal stance.
At lift-off, and on every tick of the flight (the touchdown CP is then known: the flight
is ballistic), the landing foot is sent where the CP at touchdown has the orbit's offset
from it, so a push is answered by the lift-off time and the landing place together.
"""

from __future__ import annotations

import math

from mpc.config.schema import Scenario
from mpc.control.controller import ControllerStatus, Phase, TouchdownIntent
from mpc.geometry.frames import NAN2, Vec2, from_frame, to_frame
from mpc.lipm.model import omega, propagate_com
from mpc.lipm.running import RunningOrbit, cp_after_flight, running_orbit
from mpc.pattern.commands import VelocityCommand
from mpc.pattern.footstep import FootSide, Footstep, other_side, side_sign
from mpc.pattern.planner import PlannedStep
from mpc.sim.backend import Command, Measurement, TouchdownEvent

# Lift-off is allowed from this fraction of the nominal stance and forced at the other
# (the leg's compression and extension take a least and a most time). [-]
MIN_STANCE_FRACTION = 0.5
MAX_STANCE_FRACTION = 2.0
# The command a planned step of a run carries (the run's own speed is in its orbit).
NO_COMMAND = VelocityCommand(0.0, 0.0, 0.0, 0.0)
# Lift-off times a mechanically-timed stance weighs, from now to the latest. [-]
LIFTOFF_CANDIDATES = 16
# Landings are planned this far inside the leg's reach of the CoM. [-]
LANDING_MARGIN = 0.95
# A landing moved this far from the pattern's footstep counts as adjusted. [m]
ADJUSTED_TOLERANCE_M = 0.01


class RunningController:
    """Runs the scenario's running gait (``gait.flight_s > 0``) on the LIPM running
    simulator. ``stance``: the foot the run starts on (at touchdown, on the orbit)."""

    chooser = None  # the landing place is the orbit's (no step chooser)
    disturbed_tick = None  # no step-region snapshots

    def __init__(self, scenario: Scenario, left: Footstep, right: Footstep, stance: FootSide):
        gait = scenario.gait
        self._sc = scenario
        self._w = omega(scenario.robot.com_height_m)
        self._stance_s, self._flight_s = gait.swing_period_s, gait.flight_s
        self.orbit: RunningOrbit = running_orbit(
            gait.speed_mps, self._stance_s, self._flight_s, gait.step_width_m, self._w
        )
        self._mechanical = scenario.controller.timing == "mechanical"
        self._set_stance(left if stance == "left" else right)
        self._touchdown_t = 0.0
        self._flying = False
        self._lift_elapsed = 0.0  # when in the step the flight began [s]
        self._target: Footstep | None = None
        self._intent: TouchdownIntent | None = None
        self._half_tick = 0.5 / scenario.controller.rate_hz
        robot = scenario.robot
        self._lean_m = math.sqrt(robot.leg_length_m**2 - robot.com_height_m**2)  # leg reach
        self.status = ControllerStatus(
            phase=Phase.WALKING,
            step_index=0,
            stance_side=stance,
            stance_heading_rad=self._stance.heading_rad,
            nominal_swing_s=self._stance_s + self._flight_s,
        )
        self.cp_jumps = 0

    @property
    def w(self) -> float:
        return self._w

    @property
    def stance(self) -> Footstep:
        return self._stance

    @property
    def plan(self) -> list[PlannedStep]:
        """The next footstep of the run."""
        return [PlannedStep(self._planned, NO_COMMAND)]

    def pop_intent(self) -> TouchdownIntent | None:
        intent, self._intent = self._intent, None
        return intent

    # -- the pattern ----------------------------------------------------------------------
    def _set_stance(self, foot: Footstep) -> None:
        """Stand on ``foot``: the run's next footstep and the orbit's CP offset at its
        touchdown follow from it alone, so they are found here once per stance."""
        self._stance = foot
        self._planned = self._next_planned()
        self._touchdown_offset = self._touchdown_offset_world(self._planned)

    def _next_planned(self) -> Footstep:
        """The next footstep of the periodic run from the stance foot."""
        s, o = self._stance, self.orbit
        nxt = other_side(s.side)
        pos = from_frame(
            (o.stride_m, side_sign(nxt) * self._sc.gait.step_width_m), s.pos_world, s.heading_rad
        )
        return Footstep(pos, s.heading_rad, nxt, (0.0, 0.0), self._stance_s)

    def _touchdown_offset_world(self, foot: Footstep) -> Vec2:
        """Where the orbit has the CP at ``foot``'s touchdown, relative to it [m, world]."""
        inward = -side_sign(foot.side)  # toward the other foot's side
        world = from_frame(
            (self.orbit.forward_touchdown_m, inward * self.orbit.lateral_touchdown_m),
            foot.pos_world,
            foot.heading_rad,
        )
        return (world[0] - foot.pos_world[0], world[1] - foot.pos_world[1])

    def _landing(self, cp_touchdown: Vec2) -> Footstep:
        """The next foot where the CP at touchdown has the orbit's offset from it; never
        across the stance foot (at least ``lateral_min_m`` to its own side)."""
        planned, (dx, dy) = self._planned, self._touchdown_offset
        pos = (cp_touchdown[0] - dx, cp_touchdown[1] - dy)
        s = self._stance
        local = to_frame(pos, s.pos_world, s.heading_rad)
        sign = side_sign(planned.side)
        lateral = sign * max(sign * local[1], self._sc.robot.reach.lateral_min_m)
        return planned.moved_to(from_frame((local[0], lateral), s.pos_world, s.heading_rad))

    # -- per tick -------------------------------------------------------------------------
    def step(self, meas: Measurement) -> Command:
        st = self.status
        t, cp, com = meas.t_s, meas.cp_world, meas.com_world
        elapsed = t - self._touchdown_t
        st.swing_elapsed_s = elapsed
        st.cp_est_world = cp
        if self._flying:
            # The rest of the flight is ballistic: the touchdown CP is known now.
            left = max(self._flight_s - (elapsed - self._lift_elapsed), 0.0)
            self._target = self._landing(self._after(cp, com, left))
            return Command(cop_world=self._stance.cop_world, swing_target=self._target)
        planned, (dx, dy) = self._planned, self._touchdown_offset
        threshold = (planned.pos_world[0] + dx, planned.pos_world[1] + dy)
        st.threshold_world = threshold
        st.pattern_threshold_world = threshold
        predicted = self._after(cp, com, self._flight_s)
        if not self._lifts(elapsed, cp, com, predicted, threshold):
            return Command(cop_world=self._stance.cop_world)
        self._flying = True
        self._lift_elapsed = elapsed
        st.phase = Phase.FLIGHT
        self._target = self._landing(predicted)
        moved = math.dist(self._target.pos_world, planned.pos_world)
        self._intent = TouchdownIntent(
            planned.pos_world, self._target.pos_world, threshold, moved > ADJUSTED_TOLERANCE_M
        )
        return Command(
            cop_world=self._stance.cop_world,
            swing_target=self._target,
            liftoff=self._stance.side,
        )

    def _after(self, cp: Vec2, com: Vec2, flight_s: float) -> Vec2:
        w = self._w
        return (
            cp_after_flight(cp[0], com[0], w, flight_s),
            cp_after_flight(cp[1], com[1], w, flight_s),
        )

    def _lifts(self, elapsed: float, cp: Vec2, com: Vec2, predicted: Vec2, threshold: Vec2) -> bool:
        """Leave the ground now? Clock: after the nominal stance. Mechanical (within the
        stance limits): once the predicted touchdown CP reaches the threshold along the
        running direction, or once no later lift-off would land the next foot better (a
        push the threshold never sees, backward or sideways: :meth:`_waiting_hurts`)."""
        lo, hi = MIN_STANCE_FRACTION * self._stance_s, MAX_STANCE_FRACTION * self._stance_s
        if elapsed + self._half_tick >= hi:
            return True
        if not self._mechanical:
            return elapsed + self._half_tick >= self._stance_s
        if elapsed + self._half_tick < lo:
            return False
        h = self._stance.heading_rad
        dx, dy = predicted[0] - threshold[0], predicted[1] - threshold[1]
        if dx * math.cos(h) + dy * math.sin(h) >= 0.0:
            return True
        return self._waiting_hurts(elapsed, hi, cp, com)

    def _waiting_hurts(self, elapsed: float, latest_s: float, cp: Vec2, com: Vec2) -> bool:
        """Whether every later lift-off (``LIFTOFF_CANDIDATES`` from now to ``latest_s``)
        would land the next foot worse than now, or the next one could no longer land it, or
        (past the nominal stance) none would land it better:
        the footstep that puts the CP at the orbit's touchdown offset must lie within the
        leg's reach of the CoM and not across the stance foot (:meth:`_landing_shortfall`)."""
        w, p = self._w, self._stance.cop_world
        vel = (w * (cp[0] - com[0]), w * (cp[1] - com[1]))
        shortfalls = []
        for k in range(LIFTOFF_CANDIDATES):
            dt = (latest_s - elapsed) * k / (LIFTOFF_CANDIDATES - 1)
            cx, vx = propagate_com(com[0], vel[0], p[0], w, dt)
            cy, vy = propagate_com(com[1], vel[1], p[1], w, dt)
            com_td = (cx + vx * self._flight_s, cy + vy * self._flight_s)
            cp_td = (com_td[0] + vx / w, com_td[1] + vy / w)
            shortfalls.append(self._landing_shortfall(cp_td, com_td))
        now, later = shortfalls[0], shortfalls[1:]
        if now < min(later) or (now == 0.0 and later[0] > 0.0):
            return True
        # Past the nominal stance with no threshold in sight (a push backward): go, unless
        # waiting helps the landing. (Waiting for the stance to give back the speed the
        # push took lost more than it won: 1.92 against the clock's 2.08 m/s at 25%.)
        return elapsed + self._half_tick >= self._stance_s and now <= min(later)

    def _landing_shortfall(self, cp_td: Vec2, com_td: Vec2) -> float:
        """How far the foot that captures ``cp_td`` lies outside what the legs can make,
        squared [m^2]: beyond the leg's reach of the CoM at touchdown, or across the
        stance foot."""
        planned, (dx, dy) = self._planned, self._touchdown_offset
        foot = (cp_td[0] - dx, cp_td[1] - dy)
        beyond = max(math.dist(foot, com_td) - LANDING_MARGIN * self._lean_m, 0.0)
        s = self._stance
        local_y = to_frame(foot, s.pos_world, s.heading_rad)[1]
        across = max(self._sc.robot.reach.lateral_min_m - side_sign(planned.side) * local_y, 0.0)
        return beyond * beyond + across * across

    def on_touchdown(self, event: TouchdownEvent) -> None:
        landed = event.footstep
        self._set_stance(landed)
        self._touchdown_t = event.t_s
        self._flying = False
        st = self.status
        st.phase = Phase.WALKING
        st.step_index += 1
        st.stance_side = landed.side
        st.stance_heading_rad = landed.heading_rad
        st.threshold_world = NAN2
