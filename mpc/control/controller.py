"""The walking controller: capture-point-triggered touchdowns with step adjustment.

Every tick (patent [0070]): estimate the CP from recent samples ([0104]); if the CP
ray still meets the target trajectory close to the threshold, keep the planned
footstep and take that crossing as the threshold ([0096]); otherwise choose a footstep
in the step constraint region and its threshold ([0106]-[0113]); shift the CoP to pull
the CP back across ([0097]); command touchdown when the timing rule says so. The same
code runs with clock timing ([0021]); only the timing rule differs.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from enum import Enum

from mpc.config.schema import RobotConfig, Scenario
from mpc.control.cop import (
    posture_shift,
    reaching_cop,
    regulation_cop,
    sideways_correction_cop,
)
from mpc.control.crossing import crossing_of_target, swing_arrives
from mpc.control.leg_reach import STANCE_LEAN_MARGIN_M, max_lean_m, within_leg_reach
from mpc.control.push_detector import PushDetector
from mpc.control.stance_lean import lean_keeping_cop
from mpc.control.state_guard import StateGuard
from mpc.control.timing import Rule, TimingRule, make_timing
from mpc.geometry.frames import NAN2, Vec2, rotate, to_frame
from mpc.geometry.leg_reach import LegReach
from mpc.geometry.polygon import ConvexPolygon, polygon_union_hull
from mpc.geometry.regions import clip_to_foot, support_polygon_world
from mpc.geometry.swing_reach import SwingReach, descent_time_s
from mpc.lipm.estimator import CpRay, CpTrajectoryEstimator
from mpc.lipm.model import omega
from mpc.lipm.nominal import nominal_offsets
from mpc.lipm.threshold import threshold_recursion
from mpc.pattern.commands import BodyPose, VelocityCommand
from mpc.pattern.footstep import FootSide, Footstep, other_side, side_sign
from mpc.pattern.planner import FootstepPlanner, PlannedStep
from mpc.sim.backend import Command, Measurement, TouchdownEvent
from mpc.stepping.choice import DisturbedTick, StepChooser, StepRequest


class Phase(Enum):
    STANDING = "standing"  # both feet down, CP held at a rest point
    INITIATING = "initiating"  # both feet down, weight shift onto the first stance foot
    WALKING = "walking"  # single support, a foot swinging
    FLIGHT = "flight"  # running: both feet in the air


@dataclass(slots=True)
class ControllerStatus:
    """The controller's state after its latest tick (for logs, pushes and plots)."""

    phase: Phase = Phase.STANDING
    rule: Rule = Rule.NONE
    step_index: int = -1  # index of the step being swung (first step: 0)
    stance_side: FootSide | None = None
    stance_heading_rad: float = 0.0
    swing_elapsed_s: float = 0.0
    nominal_swing_s: float = 0.0
    cp_est_world: Vec2 = NAN2  # estimated CP [m]
    cop_cmd_world: Vec2 = NAN2  # commanded CoP [m]
    threshold_world: Vec2 = NAN2  # threshold the timing fires on [m]
    pattern_threshold_world: Vec2 = NAN2  # the pattern's theta_0 [m]
    swing_target_world: Vec2 = NAN2  # where the swing foot is headed [m]
    swing_target_height_m: float = 0.0  # the height it lands at (its foothold's) [m]
    time_to_threshold_s: float = math.inf
    adjusted: bool = False
    fallbacks: int = 0  # optimiser failures replaced by the analytic choice
    blind_ticks: int = 0  # ticks without a CoM state (predicted by the LIPM instead)
    nan_guards: int = 0  # commands that held a non-finite value and were made safe


@dataclass(frozen=True, slots=True)
class TouchdownIntent:
    """What the controller meant when it commanded a touchdown."""

    planned_world: Vec2  # the pattern's footstep [m]
    target_world: Vec2  # the footstep commanded [m]
    threshold_world: Vec2  # threshold in force [m]
    adjusted: bool
    contact_due_s: float = math.nan  # when contact was commanded for [s]


class WalkingController:
    """Runs the gait on any :class:`~mpc.sim.backend.SimulatorBackend`.

    Args:
        scenario: robot, gait and controller settings.
        planner: footstep source.
        left, right: the initial footsteps (both down).
        chooser: step chooser (``mpc.stepping.make_step_chooser`` builds the one
            ``scenario.controller.step_chooser`` names, aware of the keep-out patches).
        timing: touchdown rule (default: the scenario's).
    """

    def __init__(
        self,
        scenario: Scenario,
        planner: FootstepPlanner,
        left: Footstep,
        right: Footstep,
        chooser: StepChooser,
        timing: TimingRule | None = None,
    ) -> None:
        self._sc = scenario
        self._ctrl = scenario.controller
        self._robot = scenario.robot
        self._planner = planner
        self._w = omega(scenario.robot.com_height_m)
        self._timing = timing or make_timing(scenario.controller, scenario.robot)
        self._chooser = chooser
        self._estimator = CpTrajectoryEstimator(
            self._w,
            scenario.controller.cp_window_samples,
            scenario.controller.disturbance_gain,
            scenario.controller.impulse_accel_mps2,
        )
        self._push = PushDetector(scenario.controller, self._w)
        self._swing_reach: SwingReach | None = None
        self._com_world: Vec2 = NAN2
        self._com_vel_world: Vec2 = NAN2
        self._guard = StateGuard(self._w)
        self._max_lean_m = max_lean_m(scenario.robot)
        self._max_stance_lean_m = max_lean_m(scenario.robot, STANCE_LEAN_MARGIN_M)
        self._half_tick = 0.5 / scenario.controller.rate_hz
        self._period_s = 1.0 / scenario.controller.rate_hz  # control period [s]

        self._feet: dict[FootSide, Footstep] = {"left": left, "right": right}
        # Midway between the feet's target CoPs [m, world], kept as the feet change (the
        # state guard is handed it every tick).
        self._mid_world: Vec2 = self._feet_midpoint()
        self._next_swing: FootSide = scenario.gait.first_swing
        self.status = ControllerStatus()
        self._cop_applied: Vec2 = self._mid_world
        self._rest: Vec2 = self._cop_applied
        self._hull: ConvexPolygon = self._double_support_hull()
        self._init_end_s = 0.0
        self._xi_start: Vec2 = NAN2
        self._liftoff_t = 0.0
        self._stance: Footstep = self._feet[other_side(self._next_swing)]
        self._plan: list[PlannedStep] = []
        self._capturing = False  # capture steps from standing: they end standing
        self._theta0: Vec2 = NAN2
        self._theta1: Vec2 = NAN2
        self._p0: Vec2 = NAN2
        self._p1: Vec2 = NAN2
        self._b_start: Vec2 = NAN2
        self._intent: TouchdownIntent | None = None
        self._cop_override: Vec2 | None = None
        self._plan_feet: tuple[Footstep, ...] = ()
        self._planned_blocked = False
        # This tick's step choice when the step was adjusted or a push is on (for the
        # step constraint regions of patent figure 8, drawn by whoever runs the loop).
        self.disturbed_tick: DisturbedTick | None = None
        self._b_all: tuple[Vec2, ...] = ()
        self._fired_target: Footstep | None = None
        self._touchdown_due_s = math.nan  # when the fired touchdown lands [s]

    # -- public ---------------------------------------------------------------------
    @property
    def w(self) -> float:
        return self._w

    @property
    def robot(self) -> RobotConfig:
        """The robot parameters the controller plans with."""
        return self._robot

    @property
    def timing(self) -> TimingRule:
        return self._timing

    @property
    def chooser(self) -> StepChooser:
        return self._chooser

    @property
    def plan(self) -> list[PlannedStep]:
        """The footsteps planned after the current stance foot."""
        return self._plan

    @property
    def stance(self) -> Footstep:
        return self._stance

    @property
    def cp_jumps(self) -> int:
        """CP samples the estimator took as jumps (impulses), so far."""
        return self._estimator.jumps

    def pop_intent(self) -> TouchdownIntent | None:
        """The intent of the touchdown that just happened (the runner pairs it)."""
        intent, self._intent = self._intent, None
        return intent

    def step(self, meas: Measurement) -> Command:
        """One control tick. Never raises on a bad measurement and never commands a
        non-finite value: a lost CoM state is predicted (:mod:`mpc.control.state_guard`),
        and a command is checked before it leaves."""
        self._chooser.start_tick()
        self.disturbed_tick = None
        meas, resumed = self._guard.check(
            meas, self._cop_applied, self._mid_world, self._estimator.has_estimate
        )
        if resumed:
            # Back from a gap: the sample's distance from the prediction is what the gap
            # hid (a push, say), not a force acting now; start the estimate afresh
            # instead of feeding it to the push observer.
            self._estimator.reset()
        self.status.blind_ticks = self._guard.blind_ticks
        cmd = self._tick(meas)
        cmd = self._finite_command(cmd)
        self._cop_applied = cmd.cop_world
        self.status.cop_cmd_world = cmd.cop_world
        return cmd

    def _finite_command(self, cmd: Command) -> Command:
        """The command with any non-finite value replaced by a safe one (the stance foot's
        CoP; the planned footstep), counted in ``status.nan_guards``."""
        # A sum is non-finite exactly when a term is (positions are far from overflow).
        cop_ok = math.isfinite(cmd.cop_world[0] + cmd.cop_world[1])
        target = cmd.swing_target
        target_ok = target is None or math.isfinite(target.pos_world[0] + target.pos_world[1])
        delay_ok = math.isfinite(cmd.touchdown_in_s)
        if cop_ok and target_ok and delay_ok:
            return cmd
        self.status.nan_guards += 1
        cop = cmd.cop_world if cop_ok else self._safe_cop()
        if not target_ok:
            target = self._plan[0].footstep if self._plan else None
        return replace(
            cmd,
            cop_world=cop,
            swing_target=target,
            touchdown_in_s=cmd.touchdown_in_s if delay_ok else 0.0,
        )

    def _safe_cop(self) -> Vec2:
        if self.status.phase is Phase.WALKING:
            return self._stance.cop_world
        return self._hull.closest_point(self._mid_world)

    def _tick(self, meas: Measurement) -> Command:
        cp = self._estimator.update(meas.t_s, meas.cp_world, self._cop_applied)
        est, st = self._estimator, self.status
        phase = st.phase
        # Walking, not standing or stepping to catch itself from standing.
        walking = phase is Phase.WALKING and not self._capturing
        cp = self._push.update(meas.t_s, cp, est.accel_world, est.sample_accel_world, walking)
        self._com_world, self._com_vel_world = meas.com_world, meas.com_vel_world
        self._swing_reach, self._timing.descent_s = self._measured_swing(meas)
        st.cp_est_world = cp
        if phase is Phase.WALKING:
            cmd = self._walk(meas.t_s, cp)
        elif phase is Phase.INITIATING:
            cmd = self._initiate(meas.t_s, cp)
        else:
            cmd = self._stand(meas.t_s, cp)
        return cmd

    def on_touchdown(self, event: TouchdownEvent) -> None:
        """Bookkeeping after the backend reports a contact."""
        landed = event.footstep
        self._set_foot(landed)
        self._stance = landed
        self._fired_target = None
        self._cop_override = None
        # The CoP switched at contact, inside the last tick: carry the estimate there first.
        self._estimator.propagate(event.t_s, self._cop_applied)
        self._cop_applied = landed.cop_world
        st = self.status
        st.stance_side = event.side
        st.stance_heading_rad = landed.heading_rad
        if landed.is_stop:
            self._capturing = False
            st.phase = Phase.STANDING
            self._rest = landed.cop_world
            self._hull = self._double_support_hull()
            self._next_swing = other_side(event.side)
            self._plan = []
            return
        self._liftoff_t = event.t_s
        st.step_index += 1
        # A capture from standing ends standing, whatever the command.
        self._replan(event.t_s, [self._stop_after(landed)] if self._capturing else None)

    # -- phases -----------------------------------------------------------------------
    def _stand(self, t: float, cp: Vec2) -> Command:
        st = self.status
        if self._ctrl.standing_steps and self._leaving_support(cp):
            return self._capture_step(t, cp)
        st.rule = Rule.NONE
        st.threshold_world = NAN2
        st.swing_target_world = NAN2
        cop = self._hull.closest_point(
            regulation_cop(cp, self._rest, self._w, self._ctrl.standing_gain_1ps)
        )
        if t + self._half_tick >= self._sc.gait.start_s:
            stance = self._feet[other_side(self._next_swing)]
            if not self._planner.command_at(t, self._planner.body_of(stance)).stop:
                self._begin_initiation(t, stance)
        return Command(cop_world=cop)

    def _leaving_support(self, cp: Vec2) -> bool:
        """The CP within the margin of the support polygon's edge, or outside it; between
        point feet (a segment, no inside), or soles so small that the polygon's middle is
        nearer its edge than the margin, more than the margin outside it (else a robot on
        2 mm soles would step at once, standing still)."""
        margin = self._ctrl.standing_step_margin_m
        hull = self._hull
        distance = hull.signed_distance(cp)
        thin = hull.is_degenerate or -hull.signed_distance(hull.centroid()) <= margin
        return distance > margin if thin else distance > -margin

    def _capture_step(self, t: float, cp: Vec2) -> Command:
        """Lift a foot now and step to catch the CP: the foot on the side the CP is
        leaving toward (the other would have to cross), planned on the spot and moved by
        the step chooser, set down by the timing rule; then the other foot comes alongside
        (a stop footstep) and the robot stands (another capture follows if the CP is still
        leaving)."""
        heading = self._feet["left"].heading_rad  # the feet stand side by side
        toward = to_frame(cp, self._mid_world, heading)
        swing: FootSide = "left" if toward[1] >= 0.0 else "right"
        stance = self._feet[other_side(swing)]
        period = self._sc.gait.swing_period_s
        # The stance foot gets the gait's CoP target (a stop foot's lies between the feet).
        body = self._planner.body_of(stance)
        self._stance = replace(
            self._planner.footstep_at(body, stance.side, period), pos_world=stance.pos_world
        )
        self._set_foot(self._stance)
        self._next_swing = swing
        # A step on the spot for the chooser to move, then the other foot alongside it.
        step = self._planner.footstep_at(body, swing, period)
        self._capturing = True
        self._replan(
            t, [PlannedStep(step, VelocityCommand(0.0, 0.0, 0.0, period)), self._stop_after(step)]
        )
        return self._lift_off(t, cp)

    def _stop_after(self, foot: Footstep) -> PlannedStep:
        """The other foot set down alongside ``foot``: the end of a capture."""
        period = self._sc.gait.swing_period_s
        stop = self._planner.stop_footstep(foot, period)
        return PlannedStep(stop, VelocityCommand(0.0, 0.0, 0.0, period, stop=True))

    def _begin_initiation(self, t: float, stance: Footstep) -> None:
        # End the weight shift on a tick, so the CP is exactly at theta_{-1} at lift-off.
        ticks = max(1, round(self._sc.gait.initiation_s * self._ctrl.rate_hz))
        self._init_end_s = t + ticks / self._ctrl.rate_hz
        body = self._planner.body_of(stance)
        first = self._planner.command_at(self._init_end_s, body)
        # The stance foot gets the gait's CoP target and the first step's period.
        self._stance = replace(
            self._planner.footstep_at(body, stance.side, first.swing_period_s),
            pos_world=stance.pos_world,
        )
        self._set_foot(self._stance)
        self._replan(self._init_end_s)
        # theta_{-1}: where the CP must be at lift-off (one more step of the recursion).
        e = math.exp(-self._w * self._stance.stance_s)
        p0, th = self._p0, self._theta0
        self._xi_start = (p0[0] + (th[0] - p0[0]) * e, p0[1] + (th[1] - p0[1]) * e)
        self.status.phase = Phase.INITIATING

    def _initiate(self, t: float, cp: Vec2) -> Command:
        st = self.status
        remaining = self._init_end_s - t
        st.threshold_world = self._xi_start
        if remaining > self._half_tick:
            cop = self._hull.closest_point(reaching_cop(cp, self._xi_start, self._w, remaining))
            return Command(cop_world=cop)
        return self._lift_off(t, cp)

    def _lift_off(self, t: float, cp: Vec2) -> Command:
        """Single support on the stance foot from now; ``_next_swing`` lifts."""
        st = self.status
        st.phase = Phase.WALKING
        self._liftoff_t = t
        st.step_index += 1
        self._cop_applied = self._p0  # the CP ray now starts at the stance foot's CoP
        self._cop_override = None
        cmd = self._walk(t, cp)
        return Command(
            cop_world=cmd.cop_world, swing_target=cmd.swing_target, liftoff=self._next_swing
        )

    def _walk(self, t: float, cp: Vec2) -> Command:
        st = self.status
        w = self._w
        elapsed = t - self._liftoff_t
        nominal = self._stance.stance_s
        st.swing_elapsed_s = elapsed
        st.nominal_swing_s = nominal
        planned = self._plan[0].footstep
        cop = self._cop_applied
        delay: float | None = None
        if self._fired_target is not None:
            # Touchdown already commanded; the foot is on its way down.
            target = self._fired_target
        else:
            chooser = self._chooser
            keep = None
            # The crossing rule keeps the planned footstep when the CP ray meets the target
            # trajectory; under a push toward the swing side the CP keeps running sideways
            # after the crossing, so the MPC chooses footstep and time instead.
            pushed = self._push.pushed
            swing_push = pushed and self._push.swing_side_accel(self._stance) != (0.0, 0.0)
            timing = self._timing
            if timing.follows_crossing and not self._planned_blocked and not swing_push:
                tol = self._ctrl.crossing_tolerance_m
                keep = crossing_of_target(cp, cop, self._p1, self._theta0, self._theta1, w, tol)
                if keep is not None and not swing_arrives(
                    self._swing_reach, timing, planned, elapsed, keep[1], tol
                ):
                    keep = None  # too soon for the foot: choose footstep and time instead
            if keep is not None and not chooser.every_tick:
                threshold, target, adjusted = keep[0], planned, False
                st.rule = timing.rule_in_force(kept_crossing=True)
            else:
                if keep is not None:  # the crossing fixes the time; the chooser places the step
                    remaining = [self._timing.clip_remaining(elapsed, keep[1])]
                else:
                    remaining = self._timing.landing_times(
                        elapsed, nominal, self._ctrl.adjust_candidates
                    )
                ray = self._push.pushed_ray(cop, t, self._stance) if pushed else CpRay(cop, cp)
                held = self._cop_override if self._cop_override is not None else cop
                request = StepRequest(
                    ray=ray,
                    w=w,
                    stance=self._stance,
                    planned=planned,
                    b_start_world=self._b_start,
                    remaining_s=remaining,
                    nominal_remaining_s=nominal - elapsed,
                    plan=self._plan_feet,
                    b_world=self._b_all,
                    swing=self._swing_reach,
                    leg=LegReach(self._com_world, self._com_vel_world, held, w, self._max_lean_m),
                )
                choice = chooser.choose(request)
                target, adjusted = choice.footstep, choice.adjusted
                if adjusted or pushed:
                    self.disturbed_tick = DisturbedTick(
                        t, st.step_index, request, choice, elapsed, nominal
                    )
                self._cop_override = choice.cop_world
                if choice.fallback:
                    st.fallbacks += 1
                threshold = timing.threshold_in_force(choice.threshold_world, self._theta0)
                st.rule = timing.rule_in_force(kept_crossing=keep is not None)
            # The CP ray from the CoP to be applied: an optimiser may move it.
            ray_origin = self._cop_override if self._cop_override is not None else cop
            # Under a push a chosen threshold lies on the pushed CP trajectory, reached after
            # the time chosen.
            chosen_s = choice.remaining_s if keep is None and pushed else None
            tau = timing.time_to_threshold(cp, ray_origin, threshold, w, chosen_s)
            st.time_to_threshold_s = tau
            st.threshold_world = threshold
            st.adjusted = adjusted
            delay = self._timing.touchdown_delay(elapsed, nominal, tau)
            if delay is not None:
                leg = LegReach(
                    self._com_world, self._com_vel_world, ray_origin, w, self._max_lean_m
                )
                target = within_leg_reach(target, self._stance, self._robot.reach, leg, delay)
                self._fired_target = target
                self._touchdown_due_s = t + delay
                self._intent = TouchdownIntent(
                    planned_world=planned.pos_world,
                    target_world=target.pos_world,
                    threshold_world=threshold,
                    adjusted=adjusted,
                    contact_due_s=self._touchdown_due_s,
                )
        st.swing_target_world = target.pos_world
        st.swing_target_height_m = target.height_m
        if self._cop_override is not None:
            cop_cmd = self._cop_override
        else:
            cop_cmd = clip_to_foot(
                self._robot,
                self._stance.pos_world,
                self._stance.heading_rad,
                sideways_correction_cop(cp, self._p0, self._theta0, w, self._ctrl.cop_gain_1ps),
            )
        if self._ctrl.stance_lean_guard and not self._push.pushed:
            # (under a push the forecast would need the push's unknown remainder)
            cop_cmd = self._keep_stance_lean(cop_cmd, elapsed, t)
        ctrl = self._ctrl
        shift = (
            posture_shift(
                cp,
                self._p0,
                self._theta0,
                ctrl.posture_adjustment_gain,
                ctrl.posture_adjustment_max_m,
            )
            if ctrl.posture_adjustment_gain > 0.0
            else (0.0, 0.0)
        )
        return Command(
            cop_world=cop_cmd,
            swing_target=target,
            touchdown=delay is not None,
            touchdown_in_s=delay or 0.0,
            posture_shift_world=shift,
        )

    # -- helpers ----------------------------------------------------------------------
    def _keep_stance_lean(self, cop_cmd: Vec2, elapsed_s: float, t_s: float) -> Vec2:
        """``cop_cmd`` moved (in the sole) so the CoM is still within the stance leg's
        reach when the swing foot can land: at the commanded touchdown once fired, else
        the earliest the swing limits allow (later contacts are the chooser's to plan)
        [m, world]."""
        timing = self._timing
        if self._fired_target is not None:
            until = max(self._touchdown_due_s - t_s, timing.earliest_remaining(elapsed_s))
        else:
            until = timing.earliest_remaining(elapsed_s)
        stance = self._stance
        return lean_keeping_cop(
            self._com_world,
            self._com_vel_world,
            cop_cmd,
            stance.pos_world,
            self._w,
            until,
            self._max_stance_lean_m,
            lambda p: clip_to_foot(self._robot, stance.pos_world, stance.heading_rad, p),
            self._period_s,
        )

    def _measured_swing(self, meas: Measurement) -> tuple[SwingReach | None, float]:
        """The swing foot's reach before contact and the time [s] it needs to come down
        from its height, where the backend measures its motion (else ``(None, 0)``)."""
        if self.status.phase is not Phase.WALKING:
            return None, 0.0
        foot = meas.foot(other_side(self._stance.side))
        if foot.in_contact or foot.vel_world is None:
            return None, 0.0
        accel = self._robot.swing_max_accel_mps2
        reach = SwingReach(foot.pos_world, foot.vel_world, accel)
        return reach, descent_time_s(foot.height_m, accel)

    def _replan(self, t_swing_start: float, plan: list[PlannedStep] | None = None) -> None:
        """Plan from the stance foot (or take ``plan``) and run the threshold recursion."""
        if plan is None:
            plan = self._planner.plan(self._stance, t_swing_start, self._ctrl.horizon_steps)
        self._plan = plan
        cops = [ps.footstep.cop_world for ps in self._plan]
        durations = [ps.footstep.stance_s for ps in self._plan]
        thetas = threshold_recursion(cops, durations, self._terminal_threshold(), self._w)
        self._p0 = self._stance.cop_world
        self._p1 = cops[0]
        self._theta0 = (float(thetas[0, 0]), float(thetas[0, 1]))
        self._theta1 = (float(thetas[1, 0]), float(thetas[1, 1]))
        self._b_start = (self._theta0[0] - self._p1[0], self._theta0[1] - self._p1[1])
        self._plan_feet = tuple(ps.footstep for ps in self._plan)
        self._planned_blocked = self._chooser.blocked(self._plan[0].footstep)
        self._b_all = tuple(
            (float(thetas[j, 0] - c[0]), float(thetas[j, 1] - c[1])) for j, c in enumerate(cops)
        )
        self.status.pattern_threshold_world = self._theta0
        self.status.stance_side = self._stance.side
        self.status.stance_heading_rad = self._stance.heading_rad

    def _terminal_threshold(self) -> Vec2:
        """theta_n: the last CoP for a stop, else the periodic end-of-step offset from it."""
        last = self._plan[-1]
        foot = last.footstep
        p = foot.cop_world
        if foot.is_stop:
            return p
        stride = last.command.speed_mps * foot.stance_s
        off = nominal_offsets(stride, self._sc.gait.step_width_m, foot.stance_s, self._w)
        lateral = side_sign(other_side(foot.side)) * off.lateral_end_m
        d = rotate((off.forward_end_m, lateral), foot.heading_rad)
        return (p[0] + d[0], p[1] + d[1])

    def _set_foot(self, foot: Footstep) -> None:
        self._feet[foot.side] = foot
        self._mid_world = self._feet_midpoint()

    def _feet_midpoint(self) -> Vec2:
        a, b = self._feet["left"].cop_world, self._feet["right"].cop_world
        return (0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1]))

    def _double_support_hull(self) -> ConvexPolygon:
        return polygon_union_hull(
            [support_polygon_world(self._robot, f) for f in self._feet.values()]
        )


def initial_feet(
    planner: FootstepPlanner, body: BodyPose, swing_period_s: float
) -> tuple[Footstep, Footstep]:
    """Left and right footsteps of a robot standing at ``body``."""
    return (
        planner.footstep_at(body, "left", swing_period_s),
        planner.footstep_at(body, "right", swing_period_s),
    )
