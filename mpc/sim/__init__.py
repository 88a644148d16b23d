"""Simulator backends behind one interface (:class:`SimulatorBackend`)."""

from mpc.sim.backend import Command, FootState, Measurement, SimulatorBackend, TouchdownEvent
from mpc.sim.lipm_sim import LipmSimulator

__all__ = [
    "Command",
    "FootState",
    "LipmSimulator",
    "Measurement",
    "SimulatorBackend",
    "TouchdownEvent",
]
