"""Multibody robots: one MJCF file loaded by MuJoCo (simulation) and pinocchio (model)."""

from mpc.multibody.model import MultibodyRobot, model_path
from mpc.multibody.state import ComState, com_state

__all__ = ["ComState", "MultibodyRobot", "com_state", "model_path"]
