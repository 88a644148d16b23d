"""Whole-body controller gains and weights: one robot's tuning, given in its description."""

from __future__ import annotations

from dataclasses import dataclass

from mpc.config.ranges import bounded, check_ranges

# Gains and weights are positive; these bounds only catch a typo (a weight of 1e9). [-]
MAX_GAIN = 1e5
MAX_WEIGHT = 1e6


@dataclass
class TsidGains:
    """Task gains [1/s^2 for kp, 1/s for kd] and weights [-] of the whole-body QP."""

    com_kp: float = bounded(100.0, 0.0, MAX_GAIN)  # CoM height [1/s^2]
    com_kd: float = bounded(20.0, 0.0, MAX_GAIN)  # [1/s]
    torso_kp: float = bounded(300.0, 0.0, MAX_GAIN)  # torso orientation [1/s^2]
    torso_kd: float = bounded(35.0, 0.0, MAX_GAIN)  # [1/s]
    swing_kp: float = bounded(900.0, 0.0, MAX_GAIN)  # swing foot pose [1/s^2]
    swing_kd: float = bounded(60.0, 0.0, MAX_GAIN)  # [1/s]
    posture_kp: float = bounded(60.0, 0.0, MAX_GAIN)  # joint posture [1/s^2]
    posture_kd: float = bounded(12.0, 0.0, MAX_GAIN)  # [1/s]
    contact_kd: float = bounded(20.0, 0.0, MAX_GAIN)  # stance foot velocity damping [1/s]
    w_com: float = bounded(10000.0, 0.0, MAX_WEIGHT)
    # Torso orientation: at 0.1 the torso swung after a push and the biped's mechanical
    # timing fell backward from 0.75 m/s; at 1.0 every backward push to 0.95 m/s was
    # survived (measured: docs/mujoco.md).
    w_torso: float = bounded(1.0, 0.0, MAX_WEIGHT)
    w_swing: float = bounded(100.0, 0.0, MAX_WEIGHT)
    # The swing weight is multiplied by this once touchdown is commanded: the landing then
    # wins over the CoM task, which would otherwise lift a descending foot to catch the
    # body (measured on G1: docs/mujoco.md). [-]
    landing_weight_factor: float = bounded(1.0, 1.0, MAX_WEIGHT)
    # Every joint's posture weight unless the description's posture_weights says more.
    w_posture: float = bounded(0.01, 0.0, MAX_WEIGHT)
    w_force: float = bounded(1e-5, 0.0, MAX_WEIGHT)  # contact force regulariser
    # The contact forces' CoP on the commanded one (patent claim 6: the stance leg's
    # actuators shift the CoP), its error in metres weighted by this; 0: no CoP task (the
    # CoP then follows from the CoM task through the LIPM alone). [-]
    w_cop: float = bounded(0.0, 0.0, MAX_WEIGHT)
    # The CoP task fades out over this last band inside the CoP's clip polygon (the sole
    # ``cop_margin_m`` in from its edges) and is off at its edge: a command there asks for
    # all the CoP the sole gives, and the QP may then add what the sole cannot by the
    # angular momentum. With w_cop 1e6 and no fade, stand_push fell on MuJoCo (at 18.2 s);
    # with 0.02 it stands (docs/mujoco.md). 0: the task holds up to the edge. [m]
    cop_fade_m: float = bounded(0.02, 0.0, 0.1)
    friction: float = bounded(0.7, 0.05, 2.0)  # pyramid coefficient (inside the floor's) [-]
    # Least normal force per stance contact point (keeps soles flat) [N]
    min_normal_n: float = bounded(15.0, 0.0, 1000.0)

    # Joint position limits as bounds on the joint accelerations: a joint at its current
    # velocity and the bounded acceleration stops at its limit within this horizon (the
    # model's limits pinocchio read from it). 0: no bounds. Without them G1's trailing knee
    # reached its stop at lift-off, the QP kept pushing it (its model has no stop) and the
    # swing leg flew up (measured: docs/mujoco.md). [s]
    joint_limit_horizon_s: float = bounded(0.0, 0.0, 1.0)

    def validate(self) -> None:
        check_ranges(self)
