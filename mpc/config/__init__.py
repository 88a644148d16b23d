"""Scenario configuration: typed dataclasses and the YAML loader."""

from mpc.config.loader import (
    DEFAULT_SCENARIO,
    apply_override,
    list_scenarios,
    load_scenario,
    resolve_scenario_path,
    scenario_from_dict,
    scenario_to_dict,
    scenario_to_yaml,
)
from mpc.config.schema import (
    CommandChange,
    ControllerConfig,
    GaitConfig,
    PushConfig,
    ReachConfig,
    RobotConfig,
    Scenario,
    SimulatorConfig,
)

__all__ = [
    "DEFAULT_SCENARIO",
    "CommandChange",
    "ControllerConfig",
    "GaitConfig",
    "PushConfig",
    "ReachConfig",
    "RobotConfig",
    "Scenario",
    "SimulatorConfig",
    "apply_override",
    "list_scenarios",
    "load_scenario",
    "resolve_scenario_path",
    "scenario_from_dict",
    "scenario_to_dict",
    "scenario_to_yaml",
]
