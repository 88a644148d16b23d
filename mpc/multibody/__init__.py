"""Multibody robots: one MJCF file loaded by MuJoCo (simulation) and pinocchio (model)."""

from mpc.multibody.model import MultibodyRobot
from mpc.multibody.state import ComState, com_state

__all__ = ["ComState", "MultibodyRobot", "com_state"]
