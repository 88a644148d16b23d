"""The largest survivable push, by bisection on ``dv = F dt / m``."""

from __future__ import annotations

import copy
from dataclasses import dataclass

from mpc.config.schema import PushConfig, Scenario
from mpc.run.runner import run_scenario

# Bisection bracket and resolution on dv [m/s].
DV_MAX_MPS = 3.0
DV_RESOLUTION_MPS = 0.01
# Run this long after the push, so recovery shows. [s]
RECOVERY_TIME_S = 4.0
# Recovered: the last steps are back within this fraction of the nominal swing period
# (a robot that runs away at its reach limit has not recovered, even if still upright).
RECOVERED_STEPS = 3
RECOVERED_PERIOD_FRACTION = 0.2


@dataclass(frozen=True)
class PushTrial:
    """Where and how a push is applied in a trial."""

    direction_deg: float  # walking frame, 0 forward, 90 left [deg]
    step: int = 8  # step index being swung
    phase: float = 0.5  # fraction of the nominal swing period
    duration_s: float = 0.1  # [s]


def _trial_scenario(base: Scenario, trial: PushTrial, dv_mps: float, timing: str) -> Scenario:
    sc = copy.deepcopy(base)
    sc.controller.timing = timing  # type: ignore[assignment]
    magnitude = dv_mps * sc.robot.mass_kg / trial.duration_s
    sc.pushes = [
        PushConfig(
            step=trial.step,
            phase=trial.phase,
            direction_deg=trial.direction_deg,
            magnitude_n=magnitude,
            duration_s=trial.duration_s,
        )
    ]
    push_time = sc.gait.start_s + sc.gait.initiation_s + (trial.step + 1) * sc.gait.swing_period_s
    sc.duration_s = push_time + RECOVERY_TIME_S
    sc.validate()
    return sc


def survives_push(base: Scenario, trial: PushTrial, dv_mps: float, timing: str) -> bool:
    """Whether the robot neither falls nor stays off its gait after the push.

    Survived: no fall by the end of the trial, and the last ``RECOVERED_STEPS`` swings
    are within ``RECOVERED_PERIOD_FRACTION`` of their nominal period and not clipped to
    the reach limit.
    """
    result = run_scenario(_trial_scenario(base, trial, dv_mps, timing))
    if result.fell:
        return False
    last = result.touchdowns[-RECOVERED_STEPS:]
    return len(last) == RECOVERED_STEPS and all(
        abs(td.swing_duration_s - td.nominal_swing_s)
        <= RECOVERED_PERIOD_FRACTION * td.nominal_swing_s
        and not td.reach_clipped
        for td in last
    )


def max_survivable_push(
    base: Scenario,
    trial: PushTrial,
    timing: str,
    dv_max_mps: float = DV_MAX_MPS,
    resolution_mps: float = DV_RESOLUTION_MPS,
) -> float:
    """Largest ``dv`` [m/s] survived, to ``resolution_mps`` (0 if even a tiny push fells it).

    Assumes survival is monotone in ``dv`` along a direction (bisection).
    """
    lo, hi = 0.0, dv_max_mps
    if survives_push(base, trial, hi, timing):
        return hi
    while hi - lo > resolution_mps:
        mid = 0.5 * (lo + hi)
        if survives_push(base, trial, mid, timing):
            lo = mid
        else:
            hi = mid
    return lo
