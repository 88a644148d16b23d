"""Walking control: the timing rule, the CoP laws, the state guard and the controller that
runs them with a step chooser (:mod:`mpc.stepping`)."""

from mpc.control.controller import (
    ControllerStatus,
    Phase,
    TouchdownIntent,
    WalkingController,
    initial_feet,
)
from mpc.control.timing import (
    ClockTiming,
    MechanicalTiming,
    Rule,
    SwingLimits,
    TimingRule,
    make_timing,
)

__all__ = [
    "ClockTiming",
    "ControllerStatus",
    "MechanicalTiming",
    "Phase",
    "Rule",
    "SwingLimits",
    "TimingRule",
    "TouchdownIntent",
    "WalkingController",
    "initial_feet",
    "make_timing",
]
