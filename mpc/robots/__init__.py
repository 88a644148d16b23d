"""Robots as data: one description per robot (``mpc/robots/NAME.yaml`` or a user's file),
loaded with its model by :func:`mpc.robots.robot.load_robot`."""

from mpc.lazy import lazy_exports

# Imported on first use: the scenario schema checks a robot name through the registry,
# and the registry's description uses the config's leaves; eager here, that loops.
_EXPORTS = {
    name: "mpc.robots.registry"
    for name in ("description_path", "load_description", "registered_robots")
}
__getattr__, __dir__ = lazy_exports(__name__, globals(), _EXPORTS)
__all__ = sorted(_EXPORTS)
