"""Running on the LIPM: single stances joined by flight phases (patent claim 10).

In stance the CoP holds at the foot and the CP diverges from it, ``xi - p = b e^{w t}``;
in flight there is no ground force, so the horizontal CoM velocity ``v`` is constant and
the CP moves rigidly with the CoM, ``xi(t) = xi_LO + v_LO t`` (capture-point note,
section 8). Per axis, with ``E = e^{w T_s}`` for a stance of ``T_s`` and a flight of
``T_f``, the periodic run has these closed forms (derived in docs/math.md):

- flight speed ``v = L / ((2 / w) tanh(w T_s / 2) + T_f)`` for a stride ``L``;
- CP ahead of the foot at touchdown ``b = 2 v / (w (E + 1))``, at lift-off ``b E``;
- sideways, CP toward the other foot's side at touchdown
  ``beta = W / (1 + E + w T_f (E - 1) / 2)`` for a step width ``W``, lateral velocity
  ``-w beta (E - 1) / 2`` (away from the other foot) at touchdown, the opposite at lift-off.

Mechanical timing moves to lift-off: leave stance when the CP predicted at the end of the
flight, ``xi + v T_f`` (``v = w (xi - c)``), reaches the threshold, the next footstep plus
the touchdown offset; the touchdown is then ballistic.
"""

from __future__ import annotations

import math
from dataclasses import dataclass


@dataclass(frozen=True, slots=True)
class RunningOrbit:
    """The periodic run, per step, in the walking frame of each stance foot. [m, m/s]"""

    stride_m: float  # L: from one footstep to the next, along the walking direction
    flight_speed_mps: float  # v: forward CoM speed through the flight (and at touchdown)
    forward_touchdown_m: float  # b: CP ahead of the stance foot at touchdown
    forward_liftoff_m: float  # b E: CP ahead of the stance foot at lift-off
    lateral_touchdown_m: float  # beta: CP toward the other foot's side at touchdown
    lateral_liftoff_m: float  # beta E
    lateral_speed_mps: float  # at touchdown, toward the other foot's side (negative: away)


def running_orbit(
    speed_mps: float, stance_s: float, flight_s: float, width_m: float, w: float
) -> RunningOrbit:
    """The periodic run at an average forward ``speed_mps`` [m/s] with stances of
    ``stance_s`` and flights of ``flight_s`` [s], footsteps ``width_m`` apart sideways [m],
    pendulum frequency ``w`` [1/s]."""
    e = math.exp(w * stance_s)
    stride = speed_mps * (stance_s + flight_s)
    v = stride / ((2.0 / w) * math.tanh(0.5 * w * stance_s) + flight_s)
    b = 2.0 * v / (w * (e + 1.0))
    beta = width_m / (1.0 + e + 0.5 * w * flight_s * (e - 1.0))
    return RunningOrbit(
        stride_m=stride,
        flight_speed_mps=v,
        forward_touchdown_m=b,
        forward_liftoff_m=b * e,
        lateral_touchdown_m=beta,
        lateral_liftoff_m=beta * e,
        lateral_speed_mps=-0.5 * w * beta * (e - 1.0),
    )


def cp_after_flight(cp: float, com: float, w: float, flight_s: float) -> float:
    """The CP at touchdown after a flight of ``flight_s`` [s] from lift-off now, per axis:
    ``xi + v T_f`` with the CoM velocity ``v = w (xi - c)`` [m]."""
    return cp + w * (cp - com) * flight_s
