"""Push detection: when the CP-trajectory estimator's disturbance (the push's ``F / m``)
counts as a push, where it is taking the CP, and the part of it the legs cannot follow.

A push counts from ``controller.disturbance_threshold_mps2`` (on the filtered estimate,
which ignores a noisy sample); while it is on the controller plans with the force the
newest sample implies (``controller.push_from_latest_sample``: the filtered estimate
lags a held push by several samples) and with the CP it is heading for
(``push_lookahead_s`` ahead), and a step chooser sees its sideways part toward the
swing side as a force that goes on after contact
(:class:`~mpc.lipm.estimator.PushedCpRay`).
"""

from __future__ import annotations

import math

from mpc.config.schema import ControllerConfig
from mpc.geometry.frames import NAN2, Vec2
from mpc.lipm.estimator import PushedCpRay
from mpc.pattern.footstep import Footstep, side_sign

# A detected push is assumed to last this long from when it was seen (for its part that
# acts after contact). [s]
ASSUMED_PUSH_S = 0.08
# Time constant of the running mean of the newest sample's scatter about the filtered
# estimate while no push is on (the measurement noise, as force / mass). [s]
SAMPLE_SCATTER_TIME_S = 1.0
# While a push is on, the newest sample's departure from the filtered estimate is trusted
# in full only where it exceeds this many standard deviations of that scatter: the
# planned force is ``filtered + k d`` with ``k = max(0, 1 - (n sigma)^2 / |d|^2)``. [-]
SAMPLE_TRUST_SIGMAS = 2.0


class PushDetector:
    """Gates the estimator's disturbance into pushes, tick by tick."""

    def __init__(self, config: ControllerConfig, w: float) -> None:
        self._threshold2 = config.disturbance_threshold_mps2**2
        self._lookahead = config.push_lookahead_s / w  # CP gain per unit F / m [s^2]
        self._from_sample = config.push_from_latest_sample
        self.pushed = False  # a push is on this tick
        self._seen_t = 0.0
        self._accel: Vec2 = (0.0, 0.0)
        self._cp_unshifted: Vec2 = NAN2
        self._scatter2 = 0.0  # mean |sample - filtered|^2 while unpushed [m^2/s^4]
        self._t_prev: float | None = None

    @property
    def sample_scatter_mps2(self) -> float:
        """RMS of the newest sample's departure from the filtered estimate while no push
        is on [m/s^2]: the measurement noise as the observer sees it."""
        return math.sqrt(self._scatter2)

    def update(
        self,
        t_s: float,
        cp: Vec2,
        accel_world: Vec2,
        sample_accel_world: Vec2,
        walking: bool = True,
    ) -> Vec2:
        """This tick's estimate ``cp`` [m], filtered disturbance ``accel_world`` and the
        newest sample's ``sample_accel_world`` [m/s^2]; returns the CP to plan with:
        ``cp`` itself, or where a push is taking it [m, world]. The newest sample plans
        only while ``walking``: a standing robot's capture steps did better with the
        filtered estimate (docs/math.md)."""
        ax, ay = accel_world
        pushed = ax * ax + ay * ay > self._threshold2
        if pushed and not self.pushed:
            self._seen_t = t_s
        self.pushed = pushed
        dx, dy = sample_accel_world[0] - ax, sample_accel_world[1] - ay
        d2 = dx * dx + dy * dy
        if not pushed and self._t_prev is not None:
            blend = min((t_s - self._t_prev) / SAMPLE_SCATTER_TIME_S, 1.0)
            self._scatter2 += blend * (d2 - self._scatter2)
        self._t_prev = t_s
        if pushed and walking and self._from_sample and d2 > 0.0:
            # Noise-free the sample is the force at once; in noise, only what stands
            # out of the unpushed scatter counts.
            k = max(0.0, 1.0 - SAMPLE_TRUST_SIGMAS**2 * self._scatter2 / d2)
            accel_world = ax, ay = (ax + k * dx, ay + k * dy)
        self._accel = accel_world
        self._cp_unshifted = cp
        if pushed:
            # A push is on: plan for where it is taking the CP (the CP gains a dt / w).
            return (cp[0] + ax * self._lookahead, cp[1] + ay * self._lookahead)
        return cp

    def swing_side_accel(self, stance: Footstep) -> Vec2:
        """The push's sideways part toward the swing side [m/s^2, world]; zero toward the
        stance side (the other leg steps out next anyway)."""
        ax, ay = self._accel
        h = stance.heading_rad
        c, s = math.cos(h), math.sin(h)
        lateral = -s * ax + c * ay
        if lateral * -side_sign(stance.side) <= 0.0:
            return (0.0, 0.0)
        return (-s * lateral, c * lateral)

    def pushed_ray(self, cop: Vec2, t_s: float, stance: Footstep) -> PushedCpRay:
        """The CP ray from ``cop`` with the sideways part of the push, assumed to last
        ASSUMED_PUSH_S from when it was seen, before and after contact (the legs cannot
        cross to follow it); the rest of the push enters as the look-ahead shift."""
        ax, ay = self._accel
        modelled = self.swing_side_accel(stance)
        left = max(ASSUMED_PUSH_S - (t_s - self._seen_t), 0.0)
        raw, k = self._cp_unshifted, self._lookahead
        cp = (raw[0] + (ax - modelled[0]) * k, raw[1] + (ay - modelled[1]) * k)
        return PushedCpRay(cop, cp, modelled, left)
