"""Linear inverted pendulum (LIPM) core: dynamics, capture point, thresholds, estimation.

Formulas follow ``docs/math.md`` (and the project's capture-point note, which fixes the
patent's exponent: every exponential here is ``exp(omega * t)`` with
``omega = sqrt(g / z0)``).
"""

from mpc.lipm.estimator import CpRay, CpTrajectoryEstimator, fit_cp_ray
from mpc.lipm.model import (
    GRAVITY_MPS2,
    capture_point,
    effective_cop,
    omega,
    propagate_com,
    propagate_cp,
)
from mpc.lipm.nominal import NominalOffsets, nominal_offsets
from mpc.lipm.threshold import (
    crossing_rule,
    progress_along,
    threshold_recursion,
    time_to_line,
    time_to_threshold,
)

__all__ = [
    "GRAVITY_MPS2",
    "CpRay",
    "CpTrajectoryEstimator",
    "NominalOffsets",
    "capture_point",
    "crossing_rule",
    "effective_cop",
    "fit_cp_ray",
    "nominal_offsets",
    "omega",
    "progress_along",
    "propagate_com",
    "propagate_cp",
    "threshold_recursion",
    "time_to_line",
    "time_to_threshold",
]
