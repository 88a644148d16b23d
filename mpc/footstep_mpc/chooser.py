"""The footstep MPC behind the step-chooser interface, with the analytic fallback.

Every tick the analytic chooser picks the touchdown time among those the timing rule
allows (one time when the CP follows its target trajectory or under clock timing); the
MPC then places the footsteps and the stance CoP for that time. A failed solve falls
back to the analytic choice, is counted, and the loop goes on.
"""

from __future__ import annotations

import math
from dataclasses import replace

from mpc.config.schema import MpcConfig, RobotConfig, Scenario
from mpc.control.step_adjuster import (
    ADJUSTED_TOLERANCE_M,
    AnalyticStepChooser,
    StepChoice,
    StepChooser,
    StepRequest,
)
from mpc.errors import SolverError
from mpc.footstep_mpc.mpc import FootstepMpc
from mpc.footstep_mpc.solvers import QpSolver


class MpcStepChooser(StepChooser):
    """Footstep MPC every tick; ``fallback`` when it fails."""

    every_tick = True

    def __init__(
        self,
        robot: RobotConfig,
        config: MpcConfig,
        fallback: StepChooser,
        solver: QpSolver | None = None,
    ) -> None:
        self.mpc = FootstepMpc(robot, config, solver)
        self.fallback = fallback
        self.fallbacks = 0  # failed solves replaced by the analytic choice
        self.solve_wall_s: list[float] = []  # whole MPC call per tick [s]
        self.solver_time_s: list[float] = []  # the QP solver's own time per tick [s]
        self.last_error: str | None = None

    def choose(self, request: StepRequest) -> StepChoice:
        analytic = self.fallback.choose(request)
        try:
            sol = self.mpc.solve(request, analytic.remaining_s)
        except SolverError as err:
            self.fallbacks += 1
            self.last_error = str(err)
            return replace(analytic, fallback=True)
        self.solve_wall_s.append(sol.wall_time_s)
        self.solver_time_s.append(sol.solver_time_s)
        planned = request.planned.pos_world
        moved = math.hypot(
            sol.footstep.pos_world[0] - planned[0], sol.footstep.pos_world[1] - planned[1]
        )
        return StepChoice(
            footstep=sol.footstep,
            threshold_world=sol.threshold_world,
            remaining_s=analytic.remaining_s,
            cp_error_m=analytic.cp_error_m,
            adjusted=moved > ADJUSTED_TOLERANCE_M,
            cop_world=sol.cop_world,
        )


def make_step_chooser(scenario: Scenario) -> StepChooser:
    """The step chooser a scenario asks for (the MPC keeps the analytic one as fallback)."""
    analytic = AnalyticStepChooser(scenario.robot.reach)
    if scenario.controller.step_chooser == "mpc":
        return MpcStepChooser(scenario.robot, scenario.controller.mpc, analytic)
    return analytic
