"""Online footstep pattern: the next footsteps from the actual stance foot and the command.

The pattern is re-anchored on the footstep the robot actually stands on, so after a step
adjustment the plan continues from where the foot really is. A command previewed at each
future step's nominal start time decides that step, so scheduled speed changes and stops
enter the plan (and its thresholds) before they happen. On footholds without ground
(:mod:`mpc.terrain.sequence`) each footstep goes on the next foothold in walking order.
"""

from __future__ import annotations

from dataclasses import dataclass

from mpc.config.schema import GaitConfig
from mpc.geometry.frames import from_frame, rotate, to_frame
from mpc.pattern.commands import BodyPose, CommandSource, VelocityCommand
from mpc.pattern.footstep import FootSide, Footstep, other_side, side_sign
from mpc.terrain.foothold import Foothold
from mpc.terrain.sequence import FootholdSequence


@dataclass(frozen=True, slots=True)
class PlannedStep:
    """A planned footstep and the command that produced it."""

    footstep: Footstep
    command: VelocityCommand


class FootstepPlanner:
    """Footsteps from a command source, for a gait's width and CoP offsets; on
    ``footholds`` (None: flat ground) one footstep per foothold in walking order."""

    def __init__(
        self, gait: GaitConfig, source: CommandSource, footholds: FootholdSequence | None = None
    ) -> None:
        self._gait = gait
        self._source = source
        self._footholds = footholds

    @property
    def source(self) -> CommandSource:
        return self._source

    def body_of(self, foot: Footstep) -> BodyPose:
        """The body pose implied by a footstep: half a step width toward the other foot."""
        half = 0.5 * self._gait.step_width_m * side_sign(foot.side)
        return BodyPose(
            from_frame((0.0, -half), foot.pos_world, foot.heading_rad), foot.heading_rad
        )

    def footstep_at(self, body: BodyPose, side: FootSide, stance_s: float) -> Footstep:
        """A footstep of ``side`` beside ``body`` with the gait's target CoP offset."""
        half = 0.5 * self._gait.step_width_m * side_sign(side)
        pos = from_frame((0.0, half), body.pos_world, body.heading_rad)
        inward = -side_sign(side) * self._gait.cop_offset_inward_m
        return Footstep(
            pos_world=pos,
            heading_rad=body.heading_rad,
            side=side,
            cop_offset_foot=(self._gait.cop_offset_forward_m, inward),
            stance_s=stance_s,
        )

    def stop_footstep(
        self,
        stance: Footstep,
        period_s: float,
        foothold: Foothold | None = None,
        placed: bool = False,
    ) -> Footstep:
        """The other foot set down alongside ``stance`` to stand: a stop footstep, its
        target CoP midway between the feet. ``placed``: put on ``foothold`` (None: on the
        floor, where there is ground around the footholds)."""
        body = self.body_of(stance)
        nxt = self.footstep_at(body, other_side(stance.side), period_s)
        if self._footholds is not None and (placed or foothold is not None):
            nxt = self._footholds.place(nxt, foothold)
        mid_foot = to_frame(
            (
                0.5 * (stance.pos_world[0] + nxt.pos_world[0]),
                0.5 * (stance.pos_world[1] + nxt.pos_world[1]),
            ),
            nxt.pos_world,
            nxt.heading_rad,
        )
        return Footstep(
            nxt.pos_world, nxt.heading_rad, nxt.side, mid_foot, period_s, True, nxt.height_m
        )

    def command_at(self, t_s: float, body: BodyPose) -> VelocityCommand:
        return self._source.command(t_s, body)

    def plan(self, stance: Footstep, t_swing_start_s: float, count: int) -> list[PlannedStep]:
        """Up to ``count`` footsteps after ``stance``, whose swing starts at ``t_swing_start_s``.

        Stops early at a stop footstep (a stop command): the robot comes to rest there,
        with its target CoP midway between the feet.
        """
        steps: list[PlannedStep] = []
        foot = stance
        t = t_swing_start_s
        holds = self._footholds
        hold = holds.under(stance) if holds is not None else None
        for _ in range(count):
            body = self.body_of(foot)
            cmd = self._source.command(t, body)
            period = cmd.swing_period_s
            side = other_side(foot.side)
            if cmd.stop:
                if holds is not None:
                    alongside = self.footstep_at(body, side, period)
                    hold = holds.next_for(hold, alongside)
                stop = self.stop_footstep(foot, period, hold, placed=holds is not None)
                steps.append(PlannedStep(stop, cmd))
                break
            dyaw = cmd.yaw_rate_radps * period
            advance = rotate(
                (cmd.speed_mps * period, cmd.lateral_speed_mps * period),
                body.heading_rad + 0.5 * dyaw,
            )
            new_body = BodyPose(
                (body.pos_world[0] + advance[0], body.pos_world[1] + advance[1]),
                body.heading_rad + dyaw,
            )
            # The stance on the new foot lasts the swing period in force when it lands.
            stance_s = self._source.command(t + period, new_body).swing_period_s
            foot = self.footstep_at(new_body, side, stance_s)
            if holds is not None:
                hold = holds.next_for(hold, foot)
                foot = holds.place(foot, hold)
            steps.append(PlannedStep(foot, cmd))
            t += period
        return steps
