"""The largest push a standing robot survives: stepping when the CP leaves its feet
(``controller.standing_steps``), or by the CoP alone."""

from __future__ import annotations

import copy

from mpc.analysis.push_limit import (
    DEFAULT_PUSH_DURATION_S,
    DV_MAX_MPS,
    DV_RESOLUTION_MPS,
    default_scan_step_mps,
    largest_survived,
)
from mpc.config.schema import PushConfig, Scenario
from mpc.run.runner import run_scenario

# The push comes this long after the start, while the robot stands still. [s]
STAND_PUSH_T_S = 1.0
# Run this long after the push. [s]
STAND_RECOVERY_S = 5.0
# Recovered: standing again at the end, the CoM this slow. [m/s]
STANDING_SPEED_MPS = 0.05


def standing_scenario(base: Scenario) -> Scenario:
    """``base`` standing still throughout (stopped from the start), without its pushes."""
    sc = copy.deepcopy(base)
    sc.gait.stop_s = 0.0
    sc.gait.commands = []
    sc.gait.waypoints = []
    sc.pushes = []
    sc.duration_s = STAND_PUSH_T_S + STAND_RECOVERY_S
    sc.validate()
    return sc


def survives_standing_push(
    base: Scenario,
    direction_deg: float,
    dv_mps: float,
    duration_s: float = DEFAULT_PUSH_DURATION_S,
) -> bool:
    """Whether the robot, standing, survives a push of ``dv = F dt / m`` toward
    ``direction_deg`` (0 forward, 90 left, in the feet's frame) and stands again."""
    sc = standing_scenario(base)
    sc.pushes = [
        PushConfig(
            t_s=STAND_PUSH_T_S,
            direction_deg=direction_deg,
            magnitude_n=dv_mps * sc.robot.mass_kg / duration_s,
            duration_s=duration_s,
        )
    ]
    sc.validate()
    result = run_scenario(sc)
    if result.fell:
        return False
    phase = result.log.column("phase")
    vx, vy = result.log.column("com_vx_mps"), result.log.column("com_vy_mps")
    return bool(phase[-1] == 0 and (vx[-1] ** 2 + vy[-1] ** 2) ** 0.5 < STANDING_SPEED_MPS)


def max_standing_push(
    base: Scenario,
    direction_deg: float,
    dv_max_mps: float = DV_MAX_MPS,
    resolution_mps: float = DV_RESOLUTION_MPS,
) -> float:
    """Largest standing push survived [m/s] (upward scan, then bisection)."""
    return largest_survived(
        lambda dv: survives_standing_push(base, direction_deg, dv),
        default_scan_step_mps(base),
        dv_max_mps,
        resolution_mps,
    )
