"""Scenario configuration: typed dataclasses and the YAML loader."""

from mpc.lazy import lazy_exports

# Imported on first use: the leaves (ranges, yaml_io) serve modules that the schema's
# checks import in turn (the robot registry), which an eager import here would loop.
_LOADER = (
    "DEFAULT_SCENARIO", "apply_override", "list_scenarios", "load_scenario",
    "resolve_scenario_path", "scenario_from_dict", "scenario_to_dict", "scenario_to_yaml",
)  # fmt: skip
_SCHEMA = (
    "CommandChange", "ControllerConfig", "GaitConfig", "PushConfig", "ReachConfig",
    "RobotConfig", "Scenario", "SimulatorConfig",
)  # fmt: skip
_EXPORTS = {
    **{name: "mpc.config.loader" for name in _LOADER},
    **{name: "mpc.config.schema" for name in _SCHEMA},
}
__getattr__, __dir__ = lazy_exports(__name__, globals(), _EXPORTS)
__all__ = sorted(_EXPORTS)
