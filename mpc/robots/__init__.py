"""Robots as data: one description per robot (``mpc/robots/NAME.yaml`` or a user's file),
loaded with its model by :func:`mpc.robots.robot.load_robot`."""

from mpc.robots.registry import description_path, load_description, registered_robots

__all__ = ["description_path", "load_description", "registered_robots"]
