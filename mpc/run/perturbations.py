"""Pushes a person applies while the robot runs (the MuJoCo viewer's mouse perturbation),
measured and recorded like scripted ones: when each began, its mean force, how long it
lasted and the velocity change it gave (the force's impulse over the robot's mass)."""

from __future__ import annotations

import math

from mpc.geometry.frames import Vec2
from mpc.run.pushes import AppliedPush

# A horizontal force above this is a push, not the mouse resting on a body. [N]
PERTURBATION_THRESHOLD_N = 1.0
# The direction label of a person's push in summary.json.
PERSON_PUSH_LABEL = "person"


class PerturbationRecorder:
    """Turns the per-tick force a person applies into :class:`AppliedPush` records."""

    def __init__(self, mass_kg: float, threshold_n: float = PERTURBATION_THRESHOLD_N) -> None:
        self._mass_kg = mass_kg
        self._threshold_n = threshold_n
        self._start_s: float | None = None
        self._impulse = [0.0, 0.0]  # [N s, world]
        self._step_index = 0

    def observe(
        self, t_s: float, force_world_n: Vec2, dt_s: float, step_index: int
    ) -> AppliedPush | None:
        """The force over the tick from ``t_s`` [s] (held for ``dt_s`` [s]); the record of
        a push that has just ended, else None."""
        on = math.hypot(*force_world_n) > self._threshold_n
        if on:
            if self._start_s is None:
                self._start_s, self._impulse, self._step_index = t_s, [0.0, 0.0], step_index
            self._impulse[0] += force_world_n[0] * dt_s
            self._impulse[1] += force_world_n[1] * dt_s
            return None
        return self.finish(t_s)

    def finish(self, t_s: float) -> AppliedPush | None:
        """End a push under way at ``t_s`` [s] (the run's end); its record, or None."""
        if self._start_s is None:
            return None
        start, (jx, jy) = self._start_s, self._impulse
        self._start_s = None
        duration = max(t_s - start, 0.0)
        mean = (jx / duration, jy / duration) if duration > 0.0 else (0.0, 0.0)
        dv = (jx / self._mass_kg, jy / self._mass_kg)
        return AppliedPush(
            start, mean, duration, math.hypot(*dv), self._step_index, PERSON_PUSH_LABEL, dv
        )
