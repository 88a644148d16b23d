"""Walking control: timing rules, the step chooser, CoP laws and the controller."""

from mpc.control.controller import (
    ControllerStatus,
    Phase,
    TouchdownIntent,
    WalkingController,
    initial_feet,
)
from mpc.control.step_adjuster import (
    AnalyticStepChooser,
    StepCandidate,
    StepChoice,
    StepChooser,
    StepRequest,
    step_candidates,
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
    "AnalyticStepChooser",
    "ClockTiming",
    "ControllerStatus",
    "MechanicalTiming",
    "Phase",
    "Rule",
    "StepCandidate",
    "StepChoice",
    "StepChooser",
    "StepRequest",
    "SwingLimits",
    "TimingRule",
    "TouchdownIntent",
    "WalkingController",
    "initial_feet",
    "make_timing",
    "step_candidates",
]
