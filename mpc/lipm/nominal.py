"""Closed-form capture-point offsets of a straight periodic gait (patent [0077]-[0090]).

With the patent's erratum fixed: the exponent is ``omega * T``, ``omega = sqrt(g / z0)``.
Offsets are measured from the stance CoP, in the walking frame (x forward, y toward the
swing foot's side for the lateral offsets, which the caller signs).
"""

from __future__ import annotations

import math
from dataclasses import dataclass


@dataclass(frozen=True, slots=True)
class NominalOffsets:
    """CP offsets from the stance CoP at the start and end of a nominal step. [m]"""

    forward_start_m: float  # xi_x(0) - p_x = L / (E - 1)
    forward_end_m: float  # xi_x(T) - p_x = L E / (E - 1)   (the touchdown threshold)
    lateral_start_m: float  # |xi_y(0) - p_y| = W / (1 + E), toward the swing side
    lateral_end_m: float  # |xi_y(T) - p_y| = W E / (1 + E), toward the swing side


def nominal_offsets(
    stride_m: float, width_m: float, swing_period_s: float, w: float
) -> NominalOffsets:
    """The four closed-form offsets for stride ``L``, width ``W``, period ``T``, ``omega``.

    ``L = v_d T`` (claim 12). ``E = exp(omega T)``. A zero stride gives zero forward offsets.
    """
    e = math.exp(w * swing_period_s)
    return NominalOffsets(
        forward_start_m=stride_m / (e - 1.0),
        forward_end_m=stride_m * e / (e - 1.0),
        lateral_start_m=width_m / (1.0 + e),
        lateral_end_m=width_m * e / (1.0 + e),
    )
