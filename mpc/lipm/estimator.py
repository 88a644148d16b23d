"""Capture-point trajectory estimation from recent noisy samples (patent [0104]).

Between samples the CP obeys ``xi' = omega (xi - p)`` with the CoP ``p`` the controller
applied, so each old sample can be carried forward exactly to the present. The
estimator keeps an exponentially weighted window of samples carried forward this way:
noise averages out without the lag of a plain low-pass filter.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from mpc.errors import MpcError
from mpc.geometry.frames import Vec2


# Read-only by convention, not frozen: built every tick, and a frozen dataclass's
# __init__ takes about 6x as long (1.1 vs 0.17 us measured).
@dataclass(slots=True)
class CpRay:
    """The current CP trajectory: a ray from the CoP ``origin`` through the CP ``cp``. [m]"""

    origin: Vec2  # CoP the CP diverges from [m, world]
    cp: Vec2  # CP now [m, world]

    def at(self, dt_s: float, w: float) -> Vec2:
        """CP after a further ``dt_s`` if the CoP stays at ``origin``."""
        e = math.exp(w * dt_s)
        ox, oy = self.origin
        return (ox + (self.cp[0] - ox) * e, oy + (self.cp[1] - oy) * e)


# Read-only by convention, not frozen (as CpRay).
@dataclass(slots=True)
class PushedCpRay(CpRay):
    """A CP ray with a push that goes on for a while, also after the next contact.

    ``accel`` (force / mass) acts until ``push_s`` from now: ``at`` includes what it adds
    before contact, ``after_contact`` what its remainder adds by the end of the next
    stance. (By linearity a push's effect on the CP does not depend on the CoPs applied
    meanwhile, so the two parts simply add to the unpushed CP.)
    """

    accel: Vec2 = (0.0, 0.0)  # [m/s^2, world]
    push_s: float = 0.0  # [s]

    def before_contact(self, dt_s: float, w: float) -> Vec2:
        """What the push adds to the CP by contact after ``dt_s`` [m]."""
        on = min(max(self.push_s, 0.0), max(dt_s, 0.0))
        if on <= 0.0:
            return (0.0, 0.0)
        g = (math.exp(w * on) - 1.0) * math.exp(w * (dt_s - on)) / (w * w)
        return (self.accel[0] * g, self.accel[1] * g)

    def at(self, dt_s: float, w: float) -> Vec2:
        x, y = CpRay.at(self, dt_s, w)
        dx, dy = self.before_contact(dt_s, w)
        return (x + dx, y + dy)

    def after_contact(self, dt_s: float, stance_s: float, w: float) -> Vec2:
        rest = min(max(self.push_s - dt_s, 0.0), stance_s)
        if rest <= 0.0:
            return (0.0, 0.0)
        g = (math.exp(w * rest) - 1.0) * math.exp(w * (stance_s - rest)) / (w * w)
        return (self.accel[0] * g, self.accel[1] * g)


class CpTrajectoryEstimator:
    """Exponentially weighted window of CP samples, carried forward with the LIPM.

    Optionally also a disturbance observer: an external force shows as CP samples that
    run ahead of the prediction. ``xi' = w (xi - p) + a / w`` for an acceleration ``a``
    (force / mass), so each innovation ``e`` over ``dt`` corrects the estimate of ``a`` by
    ``gain * e * w^2 / (e^{w dt} - 1)``, and the prediction carries ``a`` forward.

    An impulse (a kick: the CoM velocity changes at once) makes the CP jump by ``dv / w``
    in one sample. Read as a force, that jump would be a large acceleration that the
    observer keeps predicting with after the jump, and then overcorrects. So a sample
    whose innovation is larger than a force of ``jump_accel_mps2`` could cause over the
    interval (``a (e^{w dt} - 1) / w^2``) is taken as a jump: the estimate moves to it and
    the disturbance estimate is left as it was (counted in ``jumps``).

    The filtered estimate lags a held push (gain 0.3: it takes several samples to reach
    the force), so the observer also keeps what the newest sample implies alone
    (:attr:`sample_accel_world`, the same correction with gain 1): noisier, and while
    the windowed CP lags the samples it reads more than the force, but it is current.

    Args:
        w: pendulum frequency [1/s].
        window_samples: effective window length ``N`` (>= 1); the weight of a new
            sample is ``2 / (N + 1)``. ``N = 1`` passes measurements through.
        disturbance_gain: observer gain in [0, 1]; 0 turns the observer off.
        jump_accel_mps2: the force / mass above which a sample is a jump [m/s^2]; 0: no
            jumps (every innovation is filtered).
    """

    def __init__(
        self,
        w: float,
        window_samples: int,
        disturbance_gain: float = 0.0,
        jump_accel_mps2: float = 0.0,
    ) -> None:
        if window_samples < 1:
            raise MpcError(f"window_samples must be >= 1, got {window_samples}")
        self._w = w
        self._alpha = 2.0 / (window_samples + 1.0)
        self._gain = disturbance_gain
        # The jump gate per unit e^{w dt} - 1 [m]; 0: off.
        self._jump_m = jump_accel_mps2 / (w * w)
        self.jumps = 0  # samples taken as CP jumps (impulses)
        self._t: float | None = None
        self._x = 0.0
        self._y = 0.0
        self._ax = 0.0
        self._ay = 0.0
        self._sample_accel: Vec2 = (0.0, 0.0)

    @property
    def accel_world(self) -> Vec2:
        """Estimated external force / mass [m/s^2, world] (0 without the observer)."""
        return (self._ax, self._ay)

    @property
    def sample_accel_world(self) -> Vec2:
        """The force / mass the newest sample implies alone [m/s^2, world]: the previous
        estimate corrected by the whole innovation against the windowed prediction,
        ``a + e w^2 / (e^{w dt} - 1)`` (exact noise-free with a one-sample window, or at a
        push's first sample). Equal to :attr:`accel_world` after a jump, and 0 without
        the observer."""
        return self._sample_accel

    @property
    def has_estimate(self) -> bool:
        """Whether a sample has been folded in (the estimate can be carried forward)."""
        return self._t is not None

    def reset(self) -> None:
        """Forget the estimate and the disturbance: the next sample starts afresh."""
        self._t = None
        self._ax = self._ay = 0.0
        self._sample_accel = (0.0, 0.0)

    def propagate(self, t_s: float, cop_applied: Vec2) -> None:
        """Carry the estimate to ``t_s`` without a sample (e.g. to a CoP switch)."""
        if self._t is None:
            return
        e = math.exp(self._w * (t_s - self._t))
        inv_w2 = 1.0 / (self._w * self._w)
        px, py = cop_applied[0] - self._ax * inv_w2, cop_applied[1] - self._ay * inv_w2
        self._x = px + (self._x - px) * e
        self._y = py + (self._y - py) * e
        self._t = t_s

    def update(self, t_s: float, cp_measured: Vec2, cop_applied: Vec2) -> Vec2:
        """Fold in a sample taken at ``t_s``; ``cop_applied`` held since the previous one.

        Returns the estimated CP at ``t_s`` [m, world]. A non-finite sample is skipped
        (the estimate is carried forward without it), so a bad reading never poisons it.
        """
        if not (math.isfinite(cp_measured[0]) and math.isfinite(cp_measured[1])):
            if self._t is not None:
                self.propagate(t_s, cop_applied)
                return (self._x, self._y)
            raise MpcError("the first CP sample must be finite")
        if self._t is None:
            self._x, self._y = float(cp_measured[0]), float(cp_measured[1])
        else:
            dt = t_s - self._t
            self.propagate(t_s, cop_applied)
            ex, ey = cp_measured[0] - self._x, cp_measured[1] - self._y
            growth = math.exp(self._w * dt) - 1.0 if dt > 0.0 else 0.0
            gate = self._jump_m * growth
            if gate > 0.0 and ex * ex + ey * ey > gate * gate:
                self._x, self._y = float(cp_measured[0]), float(cp_measured[1])
                self.jumps += 1
                self._sample_accel = (self._ax, self._ay)
            else:
                if self._gain > 0.0 and dt > 0.0:
                    k1 = self._w * self._w / growth  # the whole innovation as F / m
                    self._sample_accel = (self._ax + k1 * ex, self._ay + k1 * ey)
                    k = self._gain * self._w * self._w / growth
                    self._ax += k * ex
                    self._ay += k * ey
                a = self._alpha
                self._x += a * ex
                self._y += a * ey
        self._t = t_s
        return (self._x, self._y)


def fit_cp_ray(times_s: Sequence[float], cps_world: np.ndarray | Sequence[Vec2], w: float) -> CpRay:
    """Least-squares CP ray from samples under an unknown constant CoP.

    Model: ``xi(t_i) = p (1 - e_i) + xi_now e_i``, ``e_i = exp(omega (t_i - t_last))``,
    linear in the unknown CoP ``p`` and current CP ``xi_now``. Needs at least two
    distinct times; the CoP is poorly determined when the window is short compared with
    ``1 / omega``.
    """
    t = np.asarray(times_s, dtype=float)
    xi = np.asarray(cps_world, dtype=float).reshape(-1, 2)
    if t.size < 2 or t.size != xi.shape[0] or np.ptp(t) <= 0.0:
        raise MpcError("fit_cp_ray needs >= 2 samples at distinct times, one per CP")
    e = np.exp(w * (t - t[-1]))
    a = np.column_stack([1.0 - e, e])
    sol, *_ = np.linalg.lstsq(a, xi, rcond=None)
    return CpRay(
        origin=(float(sol[0, 0]), float(sol[0, 1])), cp=(float(sol[1, 0]), float(sol[1, 1]))
    )
