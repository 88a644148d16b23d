"""MuJoCo backend: a multibody robot (any robot description: a biped on its soles, or a
quadruped trotting on diagonal pairs) under whole-body control, behind the same interface
as the LIPM simulator.

The controller's plan (CoP, swing target, touchdown command) goes to a task-space
inverse-dynamics QP (:mod:`mpc.wbc.tsid`) at ``wbc_rate_hz``; physics runs at the model's
time step. What the controller measures comes from pinocchio on the joint state (CoM,
its velocity, hence the CP), never from simulator internals. Touchdown is confirmed by
the normal force of each foot's contacts, and only once the foot was commanded down (or
has swung for the maximum swing time). A fall: the base below ``FALL_HEIGHT_FRACTION``
of its initial height above the stance ground, any geom but a foot touching the ground (the
floor or a foothold's block), a foot in the pit when there is no ground between the
footholds, or a landing whose sole centre is over no foothold.

Terrain (:mod:`mpc.sim.terrain_scene`): the footholds are blocks in the scene. A swing foot
lands at its footstep's height and clears the highest block on its way; the whole-body
controller holds the CoM on planes ``z0`` above the stance foot, sloped to the footsteps
before and after it (:mod:`mpc.wbc.com_path`).

Plant faults (:class:`~mpc.sim.faults.PlantFaults`) change the MuJoCo model only: the
controller (state estimate, whole-body QP) keeps the pinocchio model of the same file,
so a mass or CoM mismatch, a slippery floor, derated motors or late torques are
differences between what it believes and what the robot does.
"""

from __future__ import annotations

import dataclasses
import math
import random
from array import array
from collections import deque
from dataclasses import replace

import mujoco
import numpy as np

from mpc.config.schema import FaultConfig, RobotConfig, SimulatorConfig
from mpc.errors import SolverError
from mpc.estimation.base_estimator import BaseEstimator
from mpc.estimation.body_state import BodyState
from mpc.geometry.frames import Vec2, circular_mean, wrap_angle
from mpc.geometry.polygon import ConvexPolygon, polygon_union_hull
from mpc.geometry.regions import clip_to_reach, foot_polygon_world
from mpc.lipm.model import omega
from mpc.multibody.legs import LegLayout
from mpc.multibody.stance import standing_qpos
from mpc.multibody.state import com_state
from mpc.pattern.footstep import FootSide, Footstep, other_side
from mpc.robots.mjcf import FLOOR_GEOM, geom_label, joint_actuators
from mpc.robots.robot import load_robot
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
from mpc.sim.estimate_errors import EstimateErrors
from mpc.sim.faults import PlantFaults
from mpc.sim.mujoco_sensors import MujocoSensors, add_imu, imu_mount
from mpc.sim.terrain_scene import add_terrain, floor_height_m, foothold_geom_name
from mpc.terrain.foothold import Foothold, highest_top_along
from mpc.wbc.com_path import (
    ComPath,
    aimed_path,
    landed_path,
    level_path,
    slope_between,
    stopped_path,
)
from mpc.wbc.gains import TsidGains
from mpc.wbc.swing import SwingSettings, SwingTrajectory
from mpc.wbc.tsid import Tsid, TsidTargets, cop_task_share

# A foot bears weight when the normal force of its contacts exceeds this. [N]
CONTACT_FORCE_N = 5.0
# Fallen: base lower than this fraction of its initial height. [-]
FALL_HEIGHT_FRACTION = 0.6
# The estimate is compared with the truth every this many updates (100 Hz at the usual
# 500 Hz: the comparison, a log's, cost a third of the estimator itself). [-]
ERROR_SAMPLE_EVERY = 5
# Half size of the square a point foot's CoP may use around its centre. [m]
POINT_COP_HALF_M = 0.005


def yaw_of(rot: np.ndarray) -> float:
    """Heading of a rotation matrix (its x axis projected on the ground) [rad]."""
    return math.atan2(rot[1, 0], rot[0, 0])


class MujocoSimulator(SimulatorBackend):
    """A multibody robot in MuJoCo under whole-body control.

    The planner's two feet are the model's feet as its leg layout groups them
    (:mod:`mpc.multibody.legs`): a biped's soles, or a quadruped's diagonal pairs. A
    planner foot lifts, swings and lands as a group; it has landed when every foot of the
    group has touched down.

    Args:
        robot: the robot's walking parameters (``com_height_m`` is the height the WBC
            holds; the reach box and swing limits as for the LIPM simulator).
        sim: simulator settings (measurement noise, robot model).
        control_rate_hz: how often :meth:`step` is called [Hz].
        left, right: initial planner footsteps (both in contact).
        seed: seeds the measurement noise.
        plant: plant faults (default: none).
        footholds: blocks the feet stand on (built into the scene); none: flat floor.
        ground: whether there is floor between the footholds (false: a pit).
        sensor_faults: the scenario's faults; the robot's sensors act on theirs
            (``imu_bias_drift``, ``stuck_encoder``) when the state is estimated.
    """

    def __init__(
        self,
        robot: RobotConfig,
        sim: SimulatorConfig,
        control_rate_hz: float,
        left: Footstep,
        right: Footstep,
        seed: int = 0,
        plant: PlantFaults | None = None,
        footholds: tuple[Foothold, ...] = (),
        ground: bool = True,
        sensor_faults: list[FaultConfig] | None = None,
    ) -> None:
        self._robot = robot
        self._footholds = footholds
        self._plant = plant = plant or PlantFaults()
        described = load_robot(sim.model)
        self._layout = layout = described.layout
        if layout.sole_half_m is None:
            patch = 2.0 * POINT_COP_HALF_M
            self._cop_patch = replace(robot, foot_length_m=patch, foot_width_m=patch)
        else:
            self._cop_patch = replace(
                robot,
                foot_length_m=2.0 * (layout.sole_half_m[0] - described.description.cop_margin_m),
                foot_width_m=2.0 * (layout.sole_half_m[1] - described.description.cop_margin_m),
            )
        sensors = described.description.sensors

        estimated = sim.state == "estimated"

        def edit(spec: mujoco.MjSpec) -> None:
            if estimated:  # the accelerometer costs MuJoCo a pass per step: only if read
                add_imu(spec, layout.base_frame, sensors)
            if footholds:
                add_terrain(spec, footholds, ground)

        self._mb = described.multibody(edit if estimated or footholds else None)
        m = self._mb.mj_model
        m.opt.timestep = 1.0 / sim.physics_rate_hz
        if plant.changes_model:
            _mismatch_plant(m, plant, layout)
        self._m, self._d = m, mujoco.MjData(m)
        self._dt_phys = float(m.opt.timestep)
        self._dt_ctrl = 1.0 / control_rate_hz
        self._n_sub = max(1, round(self._dt_ctrl / self._dt_phys))
        self._dt_ctrl = self._n_sub * self._dt_phys
        # Whole-body control every this many physics steps (its rate rounded to a divisor
        # of the physics rate).
        self._wbc_every = max(1, round(1.0 / (described.description.wbc_rate_hz * self._dt_phys)))
        self._w = omega(robot.com_height_m)
        self._noise = sim.cp_noise_std_m
        self._rng = random.Random(seed)
        self._site = {f.site: m.site(f.site).id for f in layout.all_feet}
        # Which foot each contact geom belongs to (touchdown: the foot's normal force).
        self._geom_foot = {g: f.site for f in layout.all_feet for g in f.geoms}
        self._vel6 = np.zeros(6)
        self._force6 = np.zeros(6)
        self._swing_settings = SwingSettings(
            max_accel_mps2=robot.swing_max_accel_mps2,
            early_landing_speed_mps=described.description.early_landing_speed_mps,
        )
        self._torso = m.body(layout.pushed_body).id
        self._user_body = -1  # a body a person pushes (the viewer's perturbation), or -1
        self._user_wrench = np.zeros(6)
        self._base = m.body(layout.base_frame).id
        pm = self._mb.pin_model
        joints = [pm.names[j] for j in range(2, pm.njoints)]
        self._act = joint_actuators(m, joints)
        self._foot_geoms = layout.foot_geoms
        self._floor = m.geom(FLOOR_GEOM).id
        block_geoms = [m.geom(foothold_geom_name(f.index)).id for f in footholds]
        # Per geom id: is it ground (the floor, a block)? May it touch the ground (a foot)?
        # Index -1 (a contact without the ground): no, and yes.
        self._is_ground = np.zeros(m.ngeom + 1, dtype=bool)
        self._is_ground[[self._floor, *block_geoms]] = True
        self._may_touch_ground = np.zeros(m.ngeom + 1, dtype=bool)
        self._may_touch_ground[list(self._foot_geoms)] = True
        self._may_touch_ground[-1] = True
        # With no ground between the footholds the floor is a pit: nothing may touch it.
        self._pit = self._floor if footholds and not ground else -2
        self._floor_between = ground  # blocks on the floor: a foot may land beside them
        self._floor_z = floor_height_m(footholds, ground)
        # The stance ground's height [m, world] and the path the WBC holds the CoM on
        # (None on flat ground).
        self._ground_z = 0.5 * (left.height_m + right.height_m)
        self._com_path: ComPath | None = (
            level_path(self._ground_z + robot.com_height_m) if footholds else None
        )
        self._path_aim: float | None = None  # target height the front plane slopes to [m]
        # A planner foot's footprint (a pair of point feet: its virtual foot) [m].
        self._sole_half_m = (0.5 * robot.foot_length_m, 0.5 * robot.foot_width_m)
        self._top_cache: tuple[tuple[float, float] | None, float | None] = (None, None)
        self._kinematics_t = math.nan  # time of the state the kinematics were computed for
        self._place(left, right)
        tau_max = np.array([m.actuator_ctrlrange[a, 1] for a in self._act])
        q0 = self._mb.pin_q(self._d.qpos)
        # Each foot site's height above the ground it stands on (a sole's bottom: about 0;
        # a point foot's centre: its radius), from the standing start: a landing puts the
        # site this far above the target's block.
        self._site_above_ground_m = {
            f.site: float(self._d.site_xpos[self._site[f.site], 2]) - self._ground_z
            for f in layout.all_feet
        }
        # What the controller side reads of the robot: the feet's poses by site id, and the
        # CoM. With the estimator: from its estimate (pinocchio), updated each whole-body
        # tick; with the oracle: MuJoCo's own arrays.
        self.state_source = sim.state
        self._foot_sites = tuple(f.site for f in layout.all_feet)
        self._foot_site_ids = [self._site[f] for f in self._foot_sites]
        # Each planner foot's rows of the estimated feet (its model feet).
        self._foot_rows = {
            side: [self._foot_sites.index(f.site) for f in layout.feet[side]]
            for side in ("left", "right")
        }
        self._estimator: BaseEstimator | None = None
        self._xpos, self._xmat = self._d.site_xpos, self._d.site_xmat
        if estimated:
            self._sensors = MujocoSensors(m, self._mb, sensors, seed, sensor_faults)
            self._estimator = BaseEstimator(
                self._mb.pin_model,
                self._mb.joint_names,
                self._foot_sites,
                imu_mount(sensors),
                q0,
                contact_below_m=np.array([self._site_above_ground_m[f] for f in self._foot_sites]),
            )
            self._body = BodyState(self._mb.pin_model, self._foot_sites)
            self._body.update(q0, np.zeros(self._mb.pin_model.nv))
            self._xpos, self._xmat = self._d.site_xpos.copy(), self._d.site_xmat.copy()
            self._estimate_errors = EstimateErrors(self._mb, self._base, self._w)
        self._wbc = Tsid(
            self._mb,
            tuple(f.site for f in layout.all_feet),
            layout.sole_half_m,
            layout.base_frame,
            q0,
            tau_max,
            gains=described.gains,
            posture_weights=described.posture_weights(joints),
            joint_damping=(
                np.array([m.dof_damping[m.joint(j).dofadr[0]] for j in joints])
                if described.description.compensate_joint_damping
                else None
            ),
        )
        # Posture adjustment: joint offsets per metre of upper-body shift to the left.
        self._posture_rad_per_m = described.posture_adjustment(joints)
        self._posture_shift: Vec2 = (0.0, 0.0)
        self._base_z0 = float(self._d.qpos[2]) - self._ground_z
        self._feet: dict[FootSide, Footstep] = {"left": left, "right": right}
        # Weight-bearing per model foot (a group's feet may land at different ticks).
        self._in_contact: dict[str, bool] = {f.site: True for f in layout.all_feet}
        self._swings: dict[str, SwingTrajectory] = {}  # per model foot of the swing group
        self._swing_side: FootSide | None = None
        self._swing_target: Footstep | None = None
        self._liftoff_t = 0.0
        self._commanded = False
        self._early_clipped = False
        self._cop: Vec2 = self._support_centre()
        self._cop_share = 1.0  # the CoP task's share this tick (cop_task_share)
        self._push = NO_PUSH
        self._tau = np.zeros(len(self._act))
        self._tau_max = tau_max
        # Torques computed but not yet applied (actuation latency, whole physics steps).
        self._tau_delay = round(plant.latency_s / self._dt_phys)
        self._tau_queue: deque[np.ndarray] = deque()
        self._timed_plant = bool(self._tau_delay or plant.torque or plant.friction)
        self._friction_geoms = np.array([self._floor, *block_geoms, *sorted(self._foot_geoms)])
        self._friction0 = m.geom_friction[self._friction_geoms, 0].copy()
        self._tick = 0
        self.wbc_solve_s = array("d")  # per whole-body solve, 8 bytes each [s]
        self.pelvis_min_m = self.pelvis_max_m = self._base_z0
        self.wbc_failures = 0

    def _place(self, left: Footstep, right: Footstep) -> None:
        self._d.qpos[:] = standing_qpos(self._m, left, right, self._layout)
        self._d.qpos[2] += 0.5 * (left.height_m + right.height_m)  # on the start blocks
        self._d.qvel[:] = 0.0
        mujoco.mj_forward(self._m, self._d)

    def _stance(self, side: FootSide) -> bool:
        return all(self._in_contact[f.site] for f in self._layout.feet[side])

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
    def wbc_gains(self) -> TsidGains:
        """The whole-body QP's gains and weights in force (the description's, shared with
        every simulation of that robot: change them with :meth:`set_wbc_gains`)."""
        return self._wbc.g

    def set_wbc_gains(self, **changes: float) -> None:
        """This simulation's whole-body QP weights with ``changes`` (a copy: the
        description's own stay as they are), e.g. ``set_wbc_gains(w_cop=1e6)``. The QP
        reads ``w_cop`` and ``w_force`` each tick; the tasks keep the gains they were built
        with."""
        gains = dataclasses.replace(self._wbc.g, **changes)
        gains.validate()
        self._wbc.g = gains

    @property
    def data(self) -> mujoco.MjData:
        return self._d

    @property
    def model(self) -> mujoco.MjModel:
        return self._m

    @property
    def layout(self) -> LegLayout:
        return self._layout

    def _com(self) -> tuple[np.ndarray, np.ndarray]:
        """The CoM's position [m] and velocity [m/s] (world) as the controller knows them."""
        if self._estimator is not None:
            return self._body.com_world_m, self._body.com_vel_world_mps
        st = com_state(self._mb, self._d.qpos, self._d.qvel)
        return st.pos_world, st.vel_world

    def _estimate(self) -> None:
        """Read the sensors, fold them into the estimate, and derive the feet and the CoM
        from it (each whole-body tick); the estimate's errors against the true state go to
        the run's statistics."""
        est = self._estimator
        assert est is not None
        stance = np.array([self._in_contact[s] for s in self._foot_sites])
        # The ground under each foot is known (footholds are in the world frame): its
        # contact point stands at its footstep's height.
        ground = np.array(
            [
                self._feet[side].height_m
                for side in ("left", "right")
                for _ in self._layout.feet[side]
            ]
        )
        est.update(self._sensors.read(self._d), stance, ground)
        self._body.update(est.q, est.v)
        for k, site in enumerate(self._foot_sites):
            sid = self._site[site]
            self._xpos[sid] = self._body.foot_pos_world_m[k]
            self._xmat[sid] = self._body.foot_rot_world[k].ravel()
        if est.stats.updates % ERROR_SAMPLE_EVERY:
            return
        self._sync_kinematics()  # the true feet, for the errors
        self._estimate_errors.add(
            self._d,
            est.q,
            est.v,
            self._body.com_world_m,
            self._body.com_vel_world_mps,
            self._body.foot_pos_world_m,
            self._d.site_xpos[self._foot_site_ids],
        )

    def measure(self) -> Measurement:
        d = self._d
        if self._estimator is None:
            self._sync_kinematics()  # the true feet of the current state (the oracle's)
        pos, vel = self._com()
        cpx = float(pos[0] + vel[0] / self._w)
        cpy = float(pos[1] + vel[1] / self._w)
        if self._noise > 0.0:
            cpx += self._rng.gauss(0.0, self._noise)
            cpy += self._rng.gauss(0.0, self._noise)
        return Measurement(
            t_s=float(d.time),
            cp_world=(cpx, cpy),
            com_world=(float(pos[0]), float(pos[1])),
            com_vel_world=(float(vel[0]), float(vel[1])),
            left=self._foot_state("left", with_velocity=True),
            right=self._foot_state("right", with_velocity=True),
        )

    def _foot_state(self, side: FootSide, with_velocity: bool = False) -> FootState:
        """The planner foot's pose (the centre of its model feet; a sole's own heading, a
        pair's from the line between its feet) and contact; its velocity and height only
        when asked (the measurement: the whole-body control's many pose queries do not
        need them)."""
        group = self._layout.feet[side]
        sids = [self._site[f.site] for f in group]
        xpos = self._xpos
        if len(group) == 1:
            pos = (float(xpos[sids[0], 0]), float(xpos[sids[0], 1]))
            yaw = yaw_of(self._xmat[sids[0]].reshape(3, 3))
        else:
            if len(group) == 2:  # the mean as numpy takes it, without building an array
                a, b = sids
                pos = (
                    (float(xpos[a, 0]) + float(xpos[b, 0])) / 2,
                    (float(xpos[a, 1]) + float(xpos[b, 1])) / 2,
                )
            else:
                mean = xpos[sids, :2].mean(axis=0)
                pos = (float(mean[0]), float(mean[1]))
            (ox0, oy0), (ox1, oy1) = group[0].offset_foot, group[-1].offset_foot
            dx = float(xpos[sids[0], 0]) - float(xpos[sids[-1], 0])
            dy = float(xpos[sids[0], 1]) - float(xpos[sids[-1], 1])
            yaw = wrap_angle(math.atan2(dy, dx) - math.atan2(oy0 - oy1, ox0 - ox1))
        vel = None
        if with_velocity and self._estimator is not None:
            mean = self._body.foot_vel_world_mps[self._foot_rows[side], :2].mean(axis=0)
            vel = (float(mean[0]), float(mean[1]))
        elif with_velocity:
            v = np.zeros(2)
            for sid in sids:
                mujoco.mj_objectVelocity(
                    self._m, self._d, mujoco.mjtObj.mjOBJ_SITE, sid, self._vel6, 0
                )
                v += self._vel6[3:5]  # [angular; linear], world
            vel = (float(v[0] / len(sids)), float(v[1] / len(sids)))
        height = 0.0
        if with_velocity and side == self._swing_side:  # the highest swinging foot's
            for f, sid in zip(group, sids, strict=True):
                swing = self._swings.get(f.site)
                if swing is not None:
                    height = max(height, float(xpos[sid, 2]) - swing.land_z_m)
        return FootState(pos, yaw, self._stance(side), vel, height)

    def apply_push(self, force_world_n: Vec2, duration_s: float) -> None:
        t = float(self._d.time)
        f = (float(force_world_n[0]), float(force_world_n[1]))
        self._push = HeldPush(f, t, t + duration_s)

    def apply_impulse(self, dv_world_mps: Vec2) -> None:
        # The free joint's linear velocity is world-frame: adding dv moves every body, so
        # the CoM, by dv; nothing turns.
        b = self._mb.free_vadr
        self._d.qvel[b] += float(dv_world_mps[0])
        self._d.qvel[b + 1] += float(dv_world_mps[1])

    def step(self, command: Command) -> list[TouchdownEvent]:
        events: list[TouchdownEvent] = []
        if self.fell:
            self._advance_fallen()
            return events
        d = self._d
        t = float(d.time)
        if command.liftoff is not None and not self._swings:
            self._lift(command.liftoff, t)
        if self._swings and command.swing_target is not None:
            target, _ = clip_to_reach(
                self._robot.reach,
                self._feet[other_side(self._swing_side)],
                command.swing_target.pos_world,
            )
            self._swing_target = command.swing_target.moved_to(target)
            if self._com_path is not None:
                self._aim_com_path(self._swing_target, t)
            if not self._commanded:
                self._set_swing_targets(t)
        if self._swings and command.touchdown and not self._commanded:
            elapsed = t - self._liftoff_t
            delay = max(command.touchdown_in_s, self._robot.touchdown_latency_s)
            self._early_clipped = elapsed + delay < self._robot.min_swing_s
            delay = max(delay, self._robot.min_swing_s - elapsed)
            self._set_swing_targets(t)
            sole_z = self._xpos[:, 2]
            for name, swing in self._swings.items():
                swing.touch_down(t, delay, float(sole_z[self._site[name]]))
            self._commanded = True
        hull = self._cop_hull()
        self._cop = hull.closest_point(command.cop_world)
        self._cop_share = cop_task_share(
            hull.signed_distance(command.cop_world), self._wbc.g.cop_fade_m
        )
        self._posture_shift = command.posture_shift_world
        for _ in range(self._n_sub):
            if self._swings:
                elapsed = float(d.time) - self._liftoff_t
                if not self._commanded and elapsed >= self._robot.max_swing_s:
                    for swing in self._swings.values():
                        swing.touch_down(float(d.time), 0.0)
                    self._commanded = True
            if self._tick % self._wbc_every == 0:
                self._control()
            if self._timed_plant:
                self._apply_plant_faults()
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
            "state_source": self.state_source,
            **self._estimator_stats(),
        }

    def _estimator_stats(self) -> dict:
        if self._estimator is None:
            return {}
        st = self._estimator.stats
        return {
            "estimator": dataclasses.asdict(st),
            "estimate_error": self._estimate_errors.summary(),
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
        nominal = self._feet[other_side(side)].stance_s
        self._swings = {}
        for f in self._layout.feet[side]:
            self._in_contact[f.site] = False
            start = self._xpos[self._site[f.site]].copy()
            self._swings[f.site] = SwingTrajectory(t, start, nominal, self._swing_settings)
        self._swing_side = side
        self._liftoff_t = t
        self._commanded = False
        self._swing_target = None

    def _set_swing_targets(self, t: float) -> None:
        """Each swinging model foot toward its place at the planner's target footstep."""
        target, side = self._swing_target, self._swing_side
        if target is None or side is None:
            return
        places = self._layout.foot_positions_world(side, target.pos_world, target.heading_rad)
        top = self._top_along(side, target)
        for f, place in zip(self._layout.feet[side], places, strict=True):
            if f.site not in self._swings:
                continue
            if not self._footholds:  # flat: the foot lands at the height it lifted off
                self._swings[f.site].set_target(t, np.array(place))
                continue
            above = self._site_above_ground_m[f.site]
            self._swings[f.site].set_target(
                t, np.array(place), target.height_m + above, None if top is None else top + above
            )

    def _top_along(self, side: FootSide, target: Footstep) -> float | None:
        """The highest foothold top the swing foot passes over on its way to ``target``
        [m, world] (None on flat ground); recomputed when the target moves."""
        if not self._footholds:
            return None
        key = (round(target.pos_world[0], 3), round(target.pos_world[1], 3))
        if self._top_cache[0] != key:
            start = self._feet[side]
            hl, hw = self._sole_half_m
            self._top_cache = (
                key,
                highest_top_along(
                    self._footholds,
                    start.pos_world,
                    start.heading_rad,
                    target.pos_world,
                    target.heading_rad,
                    hl,
                    hw,
                ),
            )
        return self._top_cache[1]

    def _support_centre(self) -> Vec2:
        feet = [self._foot_state(s).pos_world for s in ("left", "right") if self._stance(s)]
        return (
            float(np.mean([f[0] for f in feet])),
            float(np.mean([f[1] for f in feet])),
        )

    def _cop_hull(self) -> ConvexPolygon:
        """Where the CoP is clipped to: the hull of the weight-bearing feet, a sole kept
        the description's ``cop_margin_m`` inside its edges (the CoP needs room to balance
        the angular momentum of the swing leg, or the whole-body QP must give up the CoM),
        a point foot a small square around it."""
        polys = []
        for f in self._layout.all_feet:
            if not self._in_contact[f.site]:
                continue
            sid = self._site[f.site]
            pos = (float(self._xpos[sid][0]), float(self._xpos[sid][1]))
            yaw = yaw_of(self._xmat[sid].reshape(3, 3))
            polys.append(foot_polygon_world(self._cop_patch, pos, yaw))
        return polygon_union_hull(polys)

    def _control(self) -> None:
        d, mb = self._d, self._mb
        if self._estimator is not None:
            self._estimate()
            q, v = self._estimator.q, self._estimator.v
            rot = self._estimator.base_rot_world
        else:
            q = mb.pin_q(d.qpos)
            v = mb.pin_v(d.qpos, d.qvel)
            rot = d.xmat[self._base].reshape(3, 3)
        yaws = [self._foot_state(s).heading_rad for s in ("left", "right") if self._stance(s)]
        if not yaws:  # a group half landed: hold the heading of the last footsteps
            yaws = [self._feet[s].heading_rad for s in ("left", "right")]
        targets = TsidTargets(
            cop_world=np.array(self._cop),
            com_height_m=self._robot.com_height_m,
            torso_yaw_rad=circular_mean(yaws),
            stance=dict(self._in_contact),
            com_path=self._com_path,
            t_s=float(d.time),
            cop_task_share=self._cop_share,
        )
        if self._swings:
            heading = (
                self._swing_target.heading_rad
                if self._swing_target is not None
                else self._feet[self._swing_side].heading_rad
            )
            for name, swing in self._swings.items():
                if self._in_contact[name]:
                    continue
                p, vel, acc = swing.reference(float(d.time))
                targets.swing_pos[name], targets.swing_vel[name] = p, vel
                targets.swing_acc[name] = acc
                targets.swing_yaw_rad[name] = heading
                targets.landing[name] = swing.descending
        if self._posture_rad_per_m.any():
            left = rot[0, 1] * self._posture_shift[0] + rot[1, 1] * self._posture_shift[1]
            self._wbc.posture.offset_rad[:] = self._posture_rad_per_m * left
        try:
            res = self._wbc.solve(q, v, targets)
            self._tau = res.tau
            self.wbc_solve_s.append(res.solve_time_s)
        except SolverError:
            self.wbc_failures += 1  # keep the last torques for this tick
        d.ctrl[self._act] = self._tau

    def _apply_plant_faults(self) -> None:
        """Late torques, derated motors and the floor's friction, per physics step."""
        t = float(self._d.time)
        tau = self._tau
        if self._tau_delay:
            if not self._tau_queue:  # before the first torques arrive, they hold
                self._tau_queue.extend(tau.copy() for _ in range(self._tau_delay))
            self._tau_queue.append(tau.copy())
            tau = self._tau_queue.popleft()
        scale = self._plant.torque_scale_at(t)
        if scale < 1.0:
            limit = scale * self._tau_max
            tau = np.clip(tau, -limit, limit)
        self._d.ctrl[self._act] = tau
        if self._plant.friction:
            mu = self._plant.friction_at(t)
            wanted = self._friction0 if mu is None else np.full(len(self._friction_geoms), mu)
            self._m.geom_friction[self._friction_geoms, 0] = wanted

    def _apply_push_force(self) -> None:
        fx, fy = self.push_force_world_n
        xfrc = self._d.xfrc_applied
        # Written whole every step: the scripted push on the torso, and a person's
        # perturbation (the viewer's mouse) on the body it grabbed.
        xfrc[:] = 0.0
        xfrc[self._torso, 0] = fx
        xfrc[self._torso, 1] = fy
        if self._user_body >= 0:
            xfrc[self._user_body] += self._user_wrench

    def set_user_force(self, body_id: int, wrench_world: np.ndarray | None) -> None:
        """A force and torque ``(fx, fy, fz, tx, ty, tz)`` [N, N m, world] on body
        ``body_id`` from now on, as the viewer's mouse perturbation applies it (None: none);
        applied at every physics step, on top of a scripted push."""
        if wrench_world is None or body_id < 0:
            self._user_body = -1
            self._user_wrench = np.zeros(6)
            return
        self._user_body = int(body_id)
        self._user_wrench = np.array(wrench_world, dtype=float).reshape(6)

    @property
    def user_force_world_n(self) -> Vec2:
        """The horizontal part of a person's perturbation [N, world] ((0, 0): none)."""
        if self._user_body < 0:
            return (0.0, 0.0)
        return (float(self._user_wrench[0]), float(self._user_wrench[1]))

    def _detect_touchdown(self) -> TouchdownEvent | None:
        side = self._swing_side
        if not self._swings or side is None or not self._commanded:
            return None
        for name, force in self._foot_forces_n().items():
            if force >= CONTACT_FORCE_N:
                self._in_contact[name] = True  # bears weight from now on
        if not self._stance(side):
            return None
        t = float(self._d.time)
        fs = self._foot_state(side)
        target = self._swing_target or self._feet[side]
        # Landed where the feet are, with the commanded heading (the swing task holds it; a
        # few mrad of measured yaw must not steer the pattern).
        landed = target.moved_to(fs.pos_world)
        self._feet[side] = landed
        self._top_cache = (None, None)
        if self._footholds:
            self._check_landing(side, landed, t)
            self._new_stance(landed, self._feet[other_side(side)], t)
        swing_s = t - self._liftoff_t
        self._swings, self._swing_side, self._commanded = {}, None, False
        early = self._early_clipped
        self._early_clipped = False
        if not landed.is_stop:
            self._lift(other_side(side), t)  # single support on the new foot at once
        pos, vel = self._com()
        cp = pos[:2] + vel[:2] / self._w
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

    def measured_pivots_world(self) -> tuple[Vec2 | None, Vec2 | None]:
        """The ground's CoP and CMP [m, world] from MuJoCo's contact forces; (None, None)
        when nothing bears weight. The CoP: the normal forces' weighted mean of the
        contact points (exact for MuJoCo's point contacts on a flat top). The CMP: where
        the line through the CoM along the total ground force meets the CoP's height; the
        LIPM's pivot, the CoP of a robot whose angular momentum about its CoM does not
        change (the ground's CoP differs from it by that momentum's rate over the normal
        force)."""
        reaction = self._ground_reaction()
        if reaction is None:
            return None, None
        force, cop, ground_z = reaction
        com = self._d.subtree_com[0]
        lever = (float(com[2]) - ground_z) / float(force[2])
        cmp_ = (float(com[0]) - lever * float(force[0]), float(com[1]) - lever * float(force[1]))
        return cop, cmp_

    def _ground_reaction(self) -> tuple[np.ndarray, Vec2, float] | None:
        """The contacts' total force (3,) [N, world], their CoP [m, world] and its height
        [m] (the normal forces' weighted means); None when nothing bears weight."""
        d = self._d
        total = np.zeros(3)
        weighted = np.zeros(3)
        normal_sum = 0.0
        for i in range(d.ncon):
            mujoco.mj_contactForce(self._m, d, i, self._force6)
            fn = float(self._force6[0])  # along the contact normal (frame row 0)
            if fn <= 0.0:
                continue
            # The contact frame's rows are its axes in the world: force_world = frame^T f.
            total += d.contact.frame[i].reshape(3, 3).T @ self._force6[:3]
            weighted += fn * d.contact.pos[i]
            normal_sum += fn
        if normal_sum <= 0.0 or total[2] <= 0.0:
            return None
        mean = weighted / normal_sum
        return total, (float(mean[0]), float(mean[1])), float(mean[2])

    def _foot_forces_n(self) -> dict[str, float]:
        """Normal force on each swinging model foot, summed over its contacts [N]."""
        d = self._d
        out = dict.fromkeys(self._swings, 0.0)
        for i, (g1, g2) in enumerate(d.contact.geom[: d.ncon]):
            foot = self._geom_foot.get(int(g1)) or self._geom_foot.get(int(g2))
            if foot in out:
                mujoco.mj_contactForce(self._m, d, i, self._force6)
                out[foot] += float(self._force6[0])
        return out

    def _check_fall(self) -> bool:
        """Contacts first (their reasons name what touched what), then the base's height."""
        d = self._d
        z = float(d.qpos[2])
        self.pelvis_min_m = min(self.pelvis_min_m, z)
        self.pelvis_max_m = max(self.pelvis_max_m, z)
        if d.ncon:
            # The geom in contact with the ground (-1: a contact without it), all contacts
            # at once: a loop over MuJoCo's contact structs took ~3 us each.
            geom = d.contact.geom[: d.ncon]
            g1, g2 = geom[:, 0], geom[:, 1]
            on1 = self._is_ground[g1]
            other = np.where(on1, g2, np.where(self._is_ground[g2], g1, -1))
            ground = np.where(on1, g1, g2)
            bad = ~self._may_touch_ground[other] | ((ground == self._pit) & (other >= 0))
            if bad.any():
                i = int(np.argmax(bad))
                hit, what = int(other[i]), int(ground[i])
                where = (
                    f"the pit's floor ({self._floor_z:.2f} m: off every foothold)"
                    if what == self._pit
                    else "the floor"
                    if what == self._floor
                    else mujoco.mj_id2name(self._m, mujoco.mjtObj.mjOBJ_GEOM, what)
                )
                self._record_fall(f"{geom_label(self._m, hit)} touched {where} at t={d.time:.3f} s")
                return True
        above = z - self._ground_z
        if above < FALL_HEIGHT_FRACTION * self._base_z0:
            self._record_fall(
                f"{self._layout.base_frame} {above:.3f} m above the stance ground, below "
                f"{FALL_HEIGHT_FRACTION:.0%} of its initial height, at t={d.time:.3f} s"
            )
            return True
        # A sum is non-finite exactly when a term is (no state is near overflow).
        if not math.isfinite(float(d.qpos.sum())):
            self._record_fall(f"simulation diverged at t={d.time:.3f} s")
            return True
        return False

    def _new_stance(self, landed: Footstep, other: Footstep, t: float) -> None:
        """The CoM path of the stance that starts on ``landed``: its rear plane is the one
        the last stance sloped to it; level between both feet, blended, when the robot
        stops."""
        assert self._com_path is not None
        self._path_aim = None
        z0 = self._robot.com_height_m
        if not landed.is_stop:
            self._ground_z = landed.height_m
            self._com_path = landed_path(
                self._com_path, (*landed.pos_world, landed.height_m), landed.heading_rad, z0
            )
            return
        mid = 0.5 * (np.array(landed.pos_world) + np.array(other.pos_world))
        self._ground_z = 0.5 * (landed.height_m + other.height_m)
        self._com_path = stopped_path(
            self._com_path,
            t,
            self._com()[0][:2].copy(),
            (float(mid[0]), float(mid[1]), self._ground_z),
            landed.heading_rad,
            z0,
            landed.stance_s,
        )

    def _aim_com_path(self, target: Footstep, t: float) -> None:
        """Slope the CoM path's front plane from the stance foot to the swing target when
        the target's height is new (the first target of a swing, or another block)."""
        assert self._com_path is not None
        if self._path_aim is not None and abs(self._path_aim - target.height_m) < 1e-9:
            return
        self._path_aim = target.height_m
        stance = self._feet[other_side(self._swing_side)]
        slope = slope_between(
            (*stance.pos_world, stance.height_m),
            (*target.pos_world, target.height_m),
            self._com_path.heading_rad,
        )
        self._com_path = aimed_path(
            self._com_path, t, self._com()[0][:2].copy(), slope, stance.stance_s
        )

    def _check_landing(self, side: FootSide, landed: Footstep, t: float) -> None:
        """A fall if a landed model foot's centre is over no foothold (it stands on an edge
        it cannot hold; the LIPM simulator asks the whole sole, MuJoCo's contacts decide
        the rest). With a floor around the blocks, a foot beside them is on it."""
        if self._floor_between:
            return
        xpos = self._d.site_xpos
        for f in self._layout.feet[side]:
            sid = self._site[f.site]
            centre = (float(xpos[sid, 0]), float(xpos[sid, 1]))
            if not any(h.polygon.contains(centre) for h in self._footholds):
                self._record_fall(
                    f"{f.site} landed at ({centre[0]:.3f}, {centre[1]:.3f}) m, over no "
                    f"foothold, at t={t:.3f} s"
                )
                return

    def _advance_fallen(self) -> None:
        self._d.time += self._dt_ctrl


def _mismatch_plant(m: mujoco.MjModel, plant: PlantFaults, layout: LegLayout) -> None:
    """Scale every body's mass and inertia, and move the base's mass centre so the robot's
    CoM moves by the offset (base frame), in the MuJoCo model only."""
    m.body_mass[1:] *= plant.mass_scale
    m.body_inertia[1:] *= plant.mass_scale
    ox, oy = plant.com_offset_base_m
    if ox or oy:
        base = m.body(layout.base_frame).id
        total = float(m.body_mass[1:].sum())
        m.body_ipos[base, 0] += ox * total / float(m.body_mass[base])
        m.body_ipos[base, 1] += oy * total / float(m.body_mass[base])
    d = mujoco.MjData(m)
    mujoco.mj_setConst(m, d)
