"""The largest survivable push ``dv = F dt / m``: pushes tried upward on a grid until
the first that fells, then bisection between it and the last one survived.

Survival need not be monotone in ``dv`` on a multibody robot (a push can fell it while a
larger one does not, through the whole body's response); a plain bisection would then
report a limit above a push that was not survived. The upward scan makes the reported
limit one below which every grid push was survived."""

from __future__ import annotations

import copy
import math
from collections.abc import Callable
from dataclasses import dataclass

from mpc.config.schema import PushConfig, Scenario
from mpc.errors import ConfigError

# Largest push tried (above every ceiling of the shipped scenarios: the largest, the
# LIPM's mid-swing pushes fore and aft, is 3.06 m/s; a limit capped below its ceiling
# would understate the ratio), and the resolution of the final bisection. [m/s]
DV_MAX_MPS = 5.0
DV_RESOLUTION_MPS = 0.01
# Grid of the upward scan: fine on a multibody robot, coarse on the LIPM, whose survival
# is monotone in dv (its bisection then finds the same limit with fewer runs). [m/s]
SCAN_STEP_MULTIBODY_MPS = 0.05
SCAN_STEP_LIPM_MPS = 0.25
# Run this long after the push, so recovery shows. [s]
RECOVERY_TIME_S = 4.0
# Recovered: the last steps are back within this fraction of the nominal swing period
# (a robot that runs away at its reach limit has not recovered, even if still upright).
RECOVERED_STEPS = 3
RECOVERED_PERIOD_FRACTION = 0.2


# How long a swept push is held, unless asked otherwise. [s]
DEFAULT_PUSH_DURATION_S = 0.1
# A sweep's swing phases, unless asked otherwise (fractions of the swing). [-]
DEFAULT_PHASES = (0.25, 0.5, 0.75)


@dataclass(frozen=True)
class PushTrial:
    """Where and how a push is applied in a trial: a force held for ``duration_s`` with
    ``dv = F dt / m``, or with ``impulse`` an instantaneous velocity change ``dv``."""

    direction_deg: float  # walking frame, 0 forward, 90 left [deg]
    step: int = 8  # step index being swung
    phase: float = 0.5  # fraction of the nominal swing period
    duration_s: float = DEFAULT_PUSH_DURATION_S  # [s] (unused for an impulse)
    impulse: bool = False  # an instantaneous velocity change instead of a held force

    @property
    def push_s(self) -> float:
        """How long the push acts: 0 for an impulse [s]."""
        return 0.0 if self.impulse else self.duration_s


def equivalent_impulse_mps(dv_mps: float, push_s: float, w: float) -> float:
    """The instantaneous velocity change at the push's start that moves the LIPM's CP as
    far as ``dv = F dt / m`` held over ``push_s`` does by the push's end, whatever the
    CoP [m/s]: ``dv (1 - e^{-w dt}) / (w dt)`` (``dv`` itself for an impulse)."""
    if push_s <= 0.0:
        return dv_mps
    x = w * push_s
    return dv_mps * -math.expm1(-x) / x


def trial_scenario(base: Scenario, trial: PushTrial, dv_mps: float, timing: str) -> Scenario:
    """``base`` with the trial's push of ``dv_mps`` [m/s] and long enough to recover."""
    sc = copy.deepcopy(base)
    sc.controller.timing = timing  # type: ignore[assignment]
    if trial.impulse:
        push = PushConfig(
            step=trial.step,
            phase=trial.phase,
            direction_deg=trial.direction_deg,
            impulse_mps=dv_mps,
        )
    else:
        push = PushConfig(
            step=trial.step,
            phase=trial.phase,
            direction_deg=trial.direction_deg,
            magnitude_n=dv_mps * sc.robot.mass_kg / trial.duration_s,
            duration_s=trial.duration_s,
        )
    sc.pushes = [push]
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
    from mpc.run.runner import run_scenario  # the closed loop: loaded when a trial runs

    result = run_scenario(trial_scenario(base, trial, dv_mps, timing))
    if result.fell:
        return False
    last = result.touchdowns[-RECOVERED_STEPS:]
    return len(last) == RECOVERED_STEPS and all(
        abs(td.swing_duration_s - td.nominal_swing_s)
        <= RECOVERED_PERIOD_FRACTION * td.nominal_swing_s
        and not td.reach_clipped
        for td in last
    )


def default_scan_step_mps(scenario: Scenario) -> float:
    """The scan grid for the scenario's simulator [m/s]."""
    if scenario.simulator.backend == "lipm":
        return SCAN_STEP_LIPM_MPS
    return SCAN_STEP_MULTIBODY_MPS


def max_survivable_push(
    base: Scenario,
    trial: PushTrial,
    timing: str,
    dv_max_mps: float = DV_MAX_MPS,
    resolution_mps: float = DV_RESOLUTION_MPS,
    scan_step_mps: float | None = None,
) -> float:
    """Largest ``dv`` [m/s] survived with every smaller grid push survived too.

    Pushes ``k * scan_step_mps`` (default: :func:`default_scan_step_mps`) are tried
    upward to ``dv_max_mps``; the first that fells is refined by bisection from the last
    survived one (or from 0) to ``resolution_mps``; ``dv_max_mps`` if no push fells it.
    """
    step = scan_step_mps if scan_step_mps is not None else default_scan_step_mps(base)
    return largest_survived(
        lambda dv: survives_push(base, trial, dv, timing), step, dv_max_mps, resolution_mps
    )


def largest_survived(
    survives: Callable[[float], bool],
    scan_step_mps: float,
    dv_max_mps: float = DV_MAX_MPS,
    resolution_mps: float = DV_RESOLUTION_MPS,
) -> float:
    """Largest ``dv`` [m/s] that ``survives`` with every smaller grid push surviving too:
    pushes ``k * scan_step_mps`` upward to ``dv_max_mps``, then bisection from the last
    survived one (or 0) to the first that was not, to ``resolution_mps``."""
    if not scan_step_mps > 0.0:
        raise ConfigError(f"must be > 0 m/s, got {scan_step_mps}", field="scan_step_mps")
    lo, hi = 0.0, None
    k = 1
    while hi is None and lo < dv_max_mps:
        dv = min(k * scan_step_mps, dv_max_mps)
        if survives(dv):
            lo, k = dv, k + 1
        else:
            hi = dv
    if hi is None:
        return lo
    while hi - lo > resolution_mps:
        mid = 0.5 * (lo + hi)
        if survives(mid):
            lo = mid
        else:
            hi = mid
    return lo
