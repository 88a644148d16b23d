"""MuJoCo backend: the multibody biped under whole-body control, behind the same
interface as the LIPM simulator.

The controller's plan (CoP, swing target, touchdown command) goes to a task-space
inverse-dynamics QP (:mod:`mpc.wbc.tsid`) at ``wbc_rate_hz``; physics runs at the model's
time step. What the controller measures comes from pinocchio on the joint state (CoM,
its velocity, hence the CP), never from simulator internals. Touchdown is confirmed by
the sole's touch sensor, and only once the foot was commanded down (or has swung for the
maximum swing time). A fall: the pelvis below ``FALL_HEIGHT_FRACTION`` of its initial
height, or any geom but a sole touching the floor.
"""

from __future__ import annotations

import math
import random
from dataclasses import replace

import mujoco
import numpy as np

from mpc.config.schema import RobotConfig, SimulatorConfig
from mpc.errors import SolverError
from mpc.geometry.frames import Vec2
from mpc.geometry.polygon import polygon_union_hull
from mpc.geometry.regions import clip_to_reach, foot_polygon_world
from mpc.lipm.model import omega
from mpc.multibody.model import MultibodyRobot, model_path
from mpc.multibody.state import com_state
from mpc.pattern.footstep import FootSide, Footstep, other_side
from mpc.sim.backend import (
    NO_PUSH,
    Command,
    FootState,
    HeldPush,
    Measurement,
    SimulatorBackend,
    TouchdownEvent,
    percentiles_us,
)
from mpc.wbc.swing import SwingSettings, SwingTrajectory
from mpc.wbc.tsid import Tsid, TsidTargets

SOLES: dict[FootSide, str] = {"left": "l_sole", "right": "r_sole"}
TOUCH_SENSORS: dict[FootSide, str] = {"left": "l_touch", "right": "r_touch"}
TORSO_BODY = "torso"
PELVIS_FRAME = "pelvis"
# Knee bend of the initial stance: hip pitch -a, knee 2a, ankle pitch -a. [rad]
INITIAL_KNEE_HALF_BEND_RAD = 0.5
# A sole bears weight when its touch sensor reads more than this. [N]
CONTACT_FORCE_N = 5.0
# Fallen: pelvis lower than this fraction of its initial height. [-]
FALL_HEIGHT_FRACTION = 0.6
# The commanded CoP is kept this far inside a sole's edges. [m]
COP_MARGIN_M = 0.015
# Whole-body control rate (a divisor of the physics rate). [Hz]
WBC_RATE_HZ = 500.0


# Least time from a touchdown command to contact: the sole's descent from its hover height
# (the controller compensates it as touchdown latency). [s]
DESCENT_S = 0.04


def model_robot(robot: RobotConfig, model: str = "biped") -> RobotConfig:
    """``robot`` with its body read from the model: mass, CoM height of the initial stance
    (the height the WBC holds), effective leg length (sole to CoM with straight legs), sole
    size, and the descent time as least touchdown latency. Reach and swing limits stay."""
    mb = MultibodyRobot(model_path(model))
    m = mb.mj_model
    d = mujoco.MjData(m)
    mujoco.mj_forward(m, d)
    straight = float(d.subtree_com[0][2] - d.site_xpos[m.site(SOLES["left"]).id][2])
    d.qpos[:] = standing_qpos(m, None, None)
    mujoco.mj_forward(m, d)
    sole = m.geom(SOLES["left"]).size
    return replace(
        robot,
        mass_kg=mb.total_mass_kg,
        com_height_m=float(d.subtree_com[0][2]),
        leg_length_m=straight,
        foot_length_m=2.0 * float(sole[0]),
        foot_width_m=2.0 * float(sole[1]),
        touchdown_latency_s=max(robot.touchdown_latency_s, DESCENT_S),
    )


def standing_qpos(m: mujoco.MjModel, left: Footstep | None, right: Footstep | None) -> np.ndarray:
    """The initial pose: knees bent, soles flat on the ground (at the footsteps if given)."""
    d = mujoco.MjData(m)
    qpos = m.qpos0.copy()
    a = INITIAL_KNEE_HALF_BEND_RAD
    for s in "lr":
        qpos[m.joint(f"{s}_hip_pitch").qposadr[0]] = -a
        qpos[m.joint(f"{s}_knee").qposadr[0]] = 2 * a
        qpos[m.joint(f"{s}_ankle_pitch").qposadr[0]] = -a
    d.qpos[:] = qpos
    mujoco.mj_forward(m, d)
    ls, rs = (d.site_xpos[m.site(SOLES[side]).id] for side in ("left", "right"))
    mid_sole = 0.5 * (ls + rs)
    if left is not None and right is not None:
        mid_feet = 0.5 * (np.array(left.pos_world) + np.array(right.pos_world))
        heading = 0.5 * (left.heading_rad + right.heading_rad)
        qpos[0:2] += mid_feet - mid_sole[:2]
        qpos[3:7] = (math.cos(0.5 * heading), 0.0, 0.0, math.sin(0.5 * heading))
    qpos[2] -= mid_sole[2]
    return qpos


def yaw_of(rot: np.ndarray) -> float:
    """Heading of a rotation matrix (its x axis projected on the ground) [rad]."""
    return math.atan2(rot[1, 0], rot[0, 0])


class MujocoSimulator(SimulatorBackend):
    """The biped model in MuJoCo under whole-body control.

    Args:
        robot: the robot's walking parameters (``com_height_m`` is the height the WBC
            holds; the reach box and swing limits as for the LIPM simulator).
        sim: simulator settings (measurement noise).
        control_rate_hz: how often :meth:`step` is called [Hz].
        left, right: initial footsteps (both in contact).
        seed: seeds the measurement noise.
        model: robot model name in ``models/``.
    """

    def __init__(
        self,
        robot: RobotConfig,
        sim: SimulatorConfig,
        control_rate_hz: float,
        left: Footstep,
        right: Footstep,
        seed: int = 0,
        model: str = "biped",
    ) -> None:
        self._robot = robot
        self._cop_sole = replace(
            robot,
            foot_length_m=robot.foot_length_m - 2.0 * COP_MARGIN_M,
            foot_width_m=robot.foot_width_m - 2.0 * COP_MARGIN_M,
        )
        self._mb = MultibodyRobot(model_path(model))
        m = self._mb.mj_model
        self._m, self._d = m, mujoco.MjData(m)
        self._dt_phys = float(m.opt.timestep)
        self._dt_ctrl = 1.0 / control_rate_hz
        self._n_sub = max(1, round(self._dt_ctrl / self._dt_phys))
        self._dt_ctrl = self._n_sub * self._dt_phys
        self._wbc_every = max(1, round(1.0 / (WBC_RATE_HZ * self._dt_phys)))
        self._w = omega(robot.com_height_m)
        self._noise = sim.cp_noise_std_m
        self._rng = random.Random(seed)
        self._sole_site = {s: m.site(n).id for s, n in SOLES.items()}
        self._touch = {s: m.sensor(n).adr[0] for s, n in TOUCH_SENSORS.items()}
        self._vel6 = np.zeros(6)
        self._swing_settings = SwingSettings(max_accel_mps2=robot.swing_max_accel_mps2)
        self._torso = m.body(TORSO_BODY).id
        pm = self._mb.pin_model
        self._act = np.array([m.actuator(pm.names[j]).id for j in range(2, pm.njoints)])
        self._sole_geoms = {m.geom(n).id for n in SOLES.values()}
        self._floor = m.geom("floor").id
        self._kinematics_t = math.nan  # time of the state the kinematics were computed for
        self._place(left, right)
        tau_max = np.array([m.actuator_ctrlrange[a, 1] for a in self._act])
        q0 = self._mb.pin_q(self._d.qpos)
        self._wbc = Tsid(
            self._mb,
            (SOLES["left"], SOLES["right"]),
            tuple(float(h) for h in m.geom(SOLES["left"]).size[:2]),  # the real sole
            PELVIS_FRAME,
            q0,
            tau_max,
        )
        self._pelvis_z0 = float(self._d.qpos[2])
        self._feet: dict[FootSide, Footstep] = {"left": left, "right": right}
        self._stance: dict[FootSide, bool] = {"left": True, "right": True}
        self._swing: SwingTrajectory | None = None
        self._swing_side: FootSide | None = None
        self._swing_target: Footstep | None = None
        self._liftoff_t = 0.0
        self._commanded = False
        self._early_clipped = False
        self._cop: Vec2 = self._support_centre()
        self._push = NO_PUSH
        self._tau = np.zeros(len(self._act))
        self._tick = 0
        self.wbc_solve_s: list[float] = []
        self.pelvis_min_m = self.pelvis_max_m = self._pelvis_z0
        self.wbc_failures = 0

    def _place(self, left: Footstep, right: Footstep) -> None:
        self._d.qpos[:] = standing_qpos(self._m, left, right)
        self._d.qvel[:] = 0.0
        mujoco.mj_forward(self._m, self._d)

    # -- SimulatorBackend -------------------------------------------------------------
    @property
    def control_period_s(self) -> float:
        return self._dt_ctrl

    def _sync_kinematics(self) -> None:
        """Positions and CoM for the current state (``mj_step`` leaves them one step old);
        once per state, as ``measure`` and the log's ``true_cp_world`` both ask."""
        if self._kinematics_t == self._d.time:
            return
        mujoco.mj_kinematics(self._m, self._d)
        mujoco.mj_comPos(self._m, self._d)
        self._kinematics_t = float(self._d.time)

    @property
    def true_cp_world(self) -> Vec2:
        d = self._d
        self._sync_kinematics()
        mujoco.mj_comVel(self._m, d)
        mujoco.mj_subtreeVel(self._m, d)
        c, v = d.subtree_com[0], d.subtree_linvel[0]
        return (float(c[0] + v[0] / self._w), float(c[1] + v[1] / self._w))

    @property
    def cop_world(self) -> Vec2:
        return self._cop

    @property
    def push_force_world_n(self) -> Vec2:
        return self._push.force_at(float(self._d.time))

    @property
    def data(self) -> mujoco.MjData:
        return self._d

    @property
    def model(self) -> mujoco.MjModel:
        return self._m

    def measure(self) -> Measurement:
        d = self._d
        self._sync_kinematics()  # sole positions of the current state
        st = com_state(self._mb, d.qpos, d.qvel)
        cp = st.capture_point(self._w)
        cpx, cpy = float(cp[0]), float(cp[1])
        if self._noise > 0.0:
            cpx += self._rng.gauss(0.0, self._noise)
            cpy += self._rng.gauss(0.0, self._noise)
        return Measurement(
            t_s=float(d.time),
            cp_world=(cpx, cpy),
            com_world=(float(st.pos_world[0]), float(st.pos_world[1])),
            com_vel_world=(float(st.vel_world[0]), float(st.vel_world[1])),
            left=self._foot_state("left", with_velocity=True),
            right=self._foot_state("right", with_velocity=True),
        )

    def _foot_state(self, side: FootSide, with_velocity: bool = False) -> FootState:
        """Sole pose and contact; its velocity only when asked (the measurement: the
        whole-body control's many pose queries do not need it)."""
        sid = self._sole_site[side]
        pos = self._d.site_xpos[sid]
        yaw = yaw_of(self._d.site_xmat[sid].reshape(3, 3))
        vel = None
        if with_velocity:
            mujoco.mj_objectVelocity(self._m, self._d, mujoco.mjtObj.mjOBJ_SITE, sid, self._vel6, 0)
            vel = (float(self._vel6[3]), float(self._vel6[4]))  # [angular; linear], world
        return FootState((float(pos[0]), float(pos[1])), yaw, self._stance[side], vel)

    def apply_push(self, force_world_n: Vec2, duration_s: float) -> None:
        t = float(self._d.time)
        f = (float(force_world_n[0]), float(force_world_n[1]))
        self._push = HeldPush(f, t, t + duration_s)

    def step(self, command: Command) -> list[TouchdownEvent]:
        events: list[TouchdownEvent] = []
        if self.fell:
            self._advance_fallen()
            return events
        d = self._d
        t = float(d.time)
        if command.liftoff is not None and self._swing is None:
            self._lift(command.liftoff, t)
        if self._swing is not None and command.swing_target is not None:
            target, _ = clip_to_reach(
                self._robot.reach,
                self._feet[other_side(self._swing_side)],
                command.swing_target.pos_world,
            )
            self._swing_target = command.swing_target.moved_to(target)
            if not self._commanded:
                self._swing.set_target(t, np.array(target))
        if self._swing is not None and command.touchdown and not self._commanded:
            elapsed = t - self._liftoff_t
            delay = max(command.touchdown_in_s, self._robot.touchdown_latency_s)
            self._early_clipped = elapsed + delay < self._robot.min_swing_s
            delay = max(delay, self._robot.min_swing_s - elapsed)
            self._swing.set_target(t, np.array(self._swing_target.pos_world))
            self._swing.touch_down(t, delay)
            self._commanded = True
        self._cop = self._clip_cop(command.cop_world)
        for _ in range(self._n_sub):
            if self._swing is not None:
                elapsed = float(d.time) - self._liftoff_t
                if not self._commanded and elapsed >= self._robot.max_swing_s:
                    self._swing.touch_down(float(d.time), 0.0)
                    self._commanded = True
            if self._tick % self._wbc_every == 0:
                self._control()
            self._tick += 1
            self._apply_push_force()
            mujoco.mj_step(self._m, d)
            ev = self._detect_touchdown()
            if ev is not None:
                events.append(ev)
            if self._check_fall():
                break
        return events

    def stats(self) -> dict:
        return {
            "pelvis_height_m": {"min": self.pelvis_min_m, "max": self.pelvis_max_m},
            "wbc_qp_solve_us": percentiles_us(self.wbc_solve_s),
            "wbc_failures": self.wbc_failures,
            "wbc_backup_solves": self._wbc.backup_solves,
            "wbc_torque_relaxed_solves": self._wbc.relaxed_solves,
            "simulator_warnings": self.warnings(),
        }

    def warnings(self) -> dict[str, int]:
        """MuJoCo's warning counters that fired (instability, contact overflow, ...)."""
        out = {}
        for name in dir(mujoco.mjtWarning):
            if name.startswith("mjWARN_"):
                n = int(self._d.warning[int(getattr(mujoco.mjtWarning, name))].number)
                if n:
                    out[name] = n
        return out

    # -- internals ------------------------------------------------------------------------
    def _lift(self, side: FootSide, t: float) -> None:
        self._stance[side] = False
        self._swing_side = side
        start = self._d.site_xpos[self._sole_site[side]].copy()
        nominal = self._feet[other_side(side)].stance_s
        self._swing = SwingTrajectory(t, start, nominal, self._swing_settings)
        self._liftoff_t = t
        self._commanded = False
        self._swing_target = None

    def _support_centre(self) -> Vec2:
        feet = [self._foot_state(s).pos_world for s in ("left", "right") if self._stance[s]]
        return (
            float(np.mean([f[0] for f in feet])),
            float(np.mean([f[1] for f in feet])),
        )

    def _clip_cop(self, cop: Vec2) -> Vec2:
        """Into the stance sole (single support) or the hull of both (double support), kept
        ``COP_MARGIN_M`` inside the sole's edges: the CoP needs room to balance the
        angular momentum of the swing leg, or the whole-body QP must give up the CoM."""
        polys = [
            foot_polygon_world(self._cop_sole, fs.pos_world, fs.heading_rad)
            for s in ("left", "right")
            if self._stance[s]
            for fs in [self._foot_state(s)]
        ]
        return polygon_union_hull(polys).closest_point(cop)

    def _control(self) -> None:
        d, mb = self._d, self._mb
        q = mb.pin_q(d.qpos)
        v = mb.pin_v(d.qpos, d.qvel)
        stance_names = {SOLES[s]: self._stance[s] for s in ("left", "right")}
        yaws = [self._foot_state(s).heading_rad for s in ("left", "right") if self._stance[s]]
        targets = TsidTargets(
            cop_world=np.array(self._cop),
            com_height_m=self._robot.com_height_m,
            torso_yaw_rad=float(np.mean(yaws)),
            stance=stance_names,
        )
        if self._swing is not None:
            name = SOLES[self._swing_side]
            p, vel, acc = self._swing.reference(float(d.time))
            targets.swing_pos[name], targets.swing_vel[name], targets.swing_acc[name] = p, vel, acc
            heading = (
                self._swing_target.heading_rad
                if self._swing_target is not None
                else self._feet[self._swing_side].heading_rad
            )
            targets.swing_yaw_rad[name] = heading
        try:
            res = self._wbc.solve(q, v, targets)
            self._tau = res.tau
            self.wbc_solve_s.append(res.solve_time_s)
        except SolverError:
            self.wbc_failures += 1  # keep the last torques for this tick
        d.ctrl[self._act] = self._tau

    def _apply_push_force(self) -> None:
        fx, fy = self.push_force_world_n
        self._d.xfrc_applied[self._torso, 0] = fx
        self._d.xfrc_applied[self._torso, 1] = fy

    def _detect_touchdown(self) -> TouchdownEvent | None:
        side = self._swing_side
        if self._swing is None or side is None or not self._commanded:
            return None
        if self._d.sensordata[self._touch[side]] < CONTACT_FORCE_N:
            return None
        t = float(self._d.time)
        fs = self._foot_state(side)
        target = self._swing_target or self._feet[side]
        # Landed where the sole is, with the commanded heading (the swing task holds it; a
        # few mrad of measured yaw must not steer the pattern).
        landed = target.moved_to(fs.pos_world)
        self._feet[side] = landed
        self._stance[side] = True
        swing_s = t - self._liftoff_t
        self._swing, self._swing_side, self._commanded = None, None, False
        early = self._early_clipped
        self._early_clipped = False
        if not landed.is_stop:
            self._lift(other_side(side), t)  # single support on the new foot at once
        st = com_state(self._mb, self._d.qpos, self._d.qvel)
        cp = st.capture_point(self._w)
        return TouchdownEvent(
            t_s=t,
            side=side,
            footstep=landed,
            commanded_world=target.pos_world,
            cp_world=(float(cp[0]), float(cp[1])),
            swing_duration_s=swing_s,
            reach_clipped=False,
            early_clipped=early,
        )

    def _check_fall(self) -> bool:
        d = self._d
        z = float(d.qpos[2])
        self.pelvis_min_m = min(self.pelvis_min_m, z)
        self.pelvis_max_m = max(self.pelvis_max_m, z)
        if z < FALL_HEIGHT_FRACTION * self._pelvis_z0:
            self._record_fall(
                f"pelvis at {z:.3f} m, below {FALL_HEIGHT_FRACTION:.0%} of its "
                f"initial height, at t={d.time:.3f} s"
            )
            return True
        for i in range(d.ncon):
            con = d.contact[i]
            g1, g2 = int(con.geom1), int(con.geom2)
            other = g2 if g1 == self._floor else g1 if g2 == self._floor else None
            if other is not None and other not in self._sole_geoms:
                name = mujoco.mj_id2name(self._m, mujoco.mjtObj.mjOBJ_GEOM, other)
                self._record_fall(f"{name} touched the floor at t={d.time:.3f} s")
                return True
        if not np.all(np.isfinite(d.qpos)):
            self._record_fall(f"simulation diverged at t={d.time:.3f} s")
            return True
        return False

    def _advance_fallen(self) -> None:
        self._d.time += self._dt_ctrl
