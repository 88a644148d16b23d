"""Faults a scenario injects (``faults:``, docs/faults.md), split by where they act.

Sensor faults sit between the plant and the controller and corrupt what it measures
(:class:`SensorFaults`: dropout, CP bias, CP noise bursts); the same code serves every
backend. Plant faults change the robot itself (:class:`PlantFaults`: actuation latency,
mass and CoM mismatch against the controller's model, ground friction, motor torque
derating); each backend applies those it can model (validation rejects the others).
"""

from __future__ import annotations

import random
from dataclasses import dataclass, field, replace

from mpc.config.schema import FaultConfig
from mpc.geometry.frames import NAN2, Vec2
from mpc.sim.backend import Measurement

# Separates the fault noise's random stream from the simulator's own noise. [-]
FAULT_SEED_SALT = 0x5F3759DF


def _of_kind(faults: list[FaultConfig], kind: str) -> list[FaultConfig]:
    return [f for f in faults if f.kind == kind]


class SensorFaults:
    """Corrupts each measurement with the scenario's active sensor faults: CP bias and
    noise bursts first, then a dropout (the CoM state, and so the CP, reads NaN, or
    stays at its last value before the dropout)."""

    def __init__(self, faults: list[FaultConfig], seed: int = 0) -> None:
        self._bias = _of_kind(faults, "cp_bias")
        self._noise = _of_kind(faults, "cp_noise")
        self._dropout = _of_kind(faults, "sensor_dropout")
        self._rng = random.Random(seed ^ FAULT_SEED_SALT)
        self._held: Measurement | None = None
        self.dropout_ticks = 0  # measurements lost to a dropout

    @property
    def any(self) -> bool:
        return bool(self._bias or self._noise or self._dropout)

    def apply(self, meas: Measurement) -> Measurement:
        if not self.any:
            return meas
        t = meas.t_s
        cx, cy = meas.cp_world
        for f in self._bias:
            if f.active(t):
                cx, cy = cx + f.bias_m[0], cy + f.bias_m[1]  # type: ignore[index]
        for f in self._noise:
            if f.active(t):
                cx += self._rng.gauss(0.0, f.std_m)  # type: ignore[arg-type]
                cy += self._rng.gauss(0.0, f.std_m)  # type: ignore[arg-type]
        meas = replace(meas, cp_world=(cx, cy))
        dropout = next((f for f in self._dropout if f.active(t)), None)
        if dropout is None:
            self._held = meas
            return meas
        self.dropout_ticks += 1
        held = self._held
        if dropout.mode == "frozen" and held is not None:
            return replace(
                meas,
                cp_world=held.cp_world,
                com_world=held.com_world,
                com_vel_world=held.com_vel_world,
            )
        return replace(meas, cp_world=NAN2, com_world=NAN2, com_vel_world=NAN2)


@dataclass(frozen=True)
class PlantFaults:
    """What the scenario's faults change in the plant (defaults: nothing)."""

    latency_s: float = 0.0  # commands (LIPM) or torques (MuJoCo) act this late [s]
    mass_scale: float = 1.0  # plant mass / the controller's model mass [-]
    com_offset_base_m: Vec2 = (0.0, 0.0)  # plant CoM minus the model's, base frame [m]
    friction: list[FaultConfig] = field(default_factory=list)  # timed friction changes
    torque: list[FaultConfig] = field(default_factory=list)  # timed torque derating

    def friction_at(self, t_s: float) -> float | None:
        """The ground's sliding friction coefficient at ``t_s`` (None: the model's)."""
        active = [f.friction for f in self.friction if f.active(t_s)]
        return min(active) if active else None  # type: ignore[type-var]

    def torque_scale_at(self, t_s: float) -> float:
        """Fraction of each motor's torque limit available at ``t_s``."""
        active = [f.torque_scale for f in self.torque if f.active(t_s)]
        return min(active) if active else 1.0  # type: ignore[type-var]

    @property
    def changes_model(self) -> bool:
        return self.mass_scale != 1.0 or self.com_offset_base_m != (0.0, 0.0)


def plant_faults(faults: list[FaultConfig]) -> PlantFaults:
    """The plant faults of a scenario."""
    latency = sum(f.latency_s or 0.0 for f in _of_kind(faults, "actuation_latency"))
    mass_scale = 1.0
    offset = [0.0, 0.0]
    for f in _of_kind(faults, "plant_mismatch"):
        mass_scale *= f.mass_scale if f.mass_scale is not None else 1.0
        if f.com_offset_m is not None:
            offset = [offset[0] + f.com_offset_m[0], offset[1] + f.com_offset_m[1]]
    return PlantFaults(
        latency_s=latency,
        mass_scale=mass_scale,
        com_offset_base_m=(offset[0], offset[1]),
        friction=_of_kind(faults, "friction"),
        torque=_of_kind(faults, "torque_derating"),
    )
