"""Between the measurement and the controller: a CoM state that was lost is predicted.

Lost: not finite (a sensor dropout, a failed estimator), or a moving CoM exactly where it
was the tick before (a frozen sensor: a real state never repeats to the last bit while
the CoM moves; at rest a repeat is real, and the prediction would be the same anyway).
The prediction is the LIPM's from the last state with the CoP applied since; with no
state yet (a NaN first sample), the robot is taken to be at rest over its feet.
"""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np

from mpc.geometry.frames import NAN2, Vec2
from mpc.lipm.model import propagate_com
from mpc.sim.backend import Measurement


def _finite(values: tuple[float, ...]) -> bool:
    """All finite: a NaN or inf makes the sum non-finite (finite values could overflow it
    only beyond 1e308, which is no state either). One sum instead of a test per value."""
    return math.isfinite(sum(values))


class StateGuard:
    """Replaces a lost CoM state by its prediction and says when sensing comes back.

    Args:
        w: pendulum frequency [1/s].
    """

    def __init__(self, w: float) -> None:
        self._w = w
        self._t: float | None = None  # time of the last state, measured or predicted [s]
        self._com: Vec2 = NAN2  # [m, world]
        self._vel: Vec2 = NAN2  # [m/s, world]
        self._last: tuple[float, ...] = ()  # the last measured state, as given
        self.blind = False  # the state is being predicted now
        self.blind_ticks = 0  # ticks with a predicted state

    def check(
        self, meas: Measurement, cop_applied: Vec2, rest_world: Vec2, has_cp_estimate: bool
    ) -> tuple[Measurement, bool]:
        """The measurement to use, and whether sensing just came back after a gap.

        ``cop_applied``: the CoP held since the last tick [m]; ``rest_world``: where the
        CoM rests over the feet [m]; ``has_cp_estimate``: the CP estimator can carry its
        own estimate forward (then the predicted measurement's CP is NaN, for it to skip).
        """
        values = (*meas.cp_world, *meas.com_world, *meas.com_vel_world)
        stale = meas.com_vel_world != (0.0, 0.0) and values == self._last
        self._last = values
        if not stale and _finite(values):
            resumed, self.blind = self.blind, False
            self._t, self._com, self._vel = meas.t_s, meas.com_world, meas.com_vel_world
            return meas, resumed
        self.blind = True
        self.blind_ticks += 1
        if self._t is None or not _finite((*self._com, *self._vel)):
            com, vel = rest_world, (0.0, 0.0)
        else:
            c, v = propagate_com(
                np.array(self._com),
                np.array(self._vel),
                np.array(cop_applied),
                self._w,
                meas.t_s - self._t,
            )
            com, vel = (float(c[0]), float(c[1])), (float(v[0]), float(v[1]))
        self._t, self._com, self._vel = meas.t_s, com, vel
        cp = NAN2 if has_cp_estimate else (com[0] + vel[0] / self._w, com[1] + vel[1] / self._w)
        return replace(meas, cp_world=cp, com_world=com, com_vel_world=vel), False
