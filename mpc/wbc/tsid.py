"""Task-space inverse dynamics as one QP per tick, for a robot with flat or point feet.

Variables ``x = [a, f]``: the generalised accelerations ``a`` (nv) and a 3-D force at each
contact point: the 4 corners of a flat sole, or the centre of a point foot. Torques follow
from the actuated rows of the dynamics, so they are not variables; their limits are
constraints. Every tick:

- floating-base dynamics ``M_u a + h_u = J_c,u^T f`` (equality, 6 rows);
- torque limits ``|M_a a + h_a - J_c,a^T f| <= tau_max``;
- a stance foot does not accelerate (``J a + Jdot v = -K_d v``; 6 rows for a sole, which
  must not tilt either, 3 for a point foot);
- friction pyramids ``|f_x|, |f_y| <= mu f_z``, ``f_z >= f_min`` (so the CoP stays in the
  sole); a swing foot's forces are zero;
- weighted tasks: CoM acceleration (from the commanded CoP via the LIPM, plus height),
  torso orientation, swing feet (position, and a sole's orientation), posture; a small
  force regulariser.

The patterns of ``P`` and ``A`` are dense and fixed, so the solver (DAQP, warm-started
from the previous active set; OSQP as a backup) is set up once and updated with new values
every tick.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
import pinocchio as pin
from scipy import sparse

from mpc.errors import SolverError
from mpc.lipm.model import omega
from mpc.multibody.model import MultibodyRobot
from mpc.qp.solvers import OsqpSolver, QpSolver, make_solver

LWA = pin.ReferenceFrame.LOCAL_WORLD_ALIGNED
INF = 1e20
# DAQP solves this dense ~40-variable QP several times faster than OSQP, which must
# refactorise every tick (measured: benchmarks/realtime_factor.py --sim mujoco).
WBC_DEFAULT_SOLVER = "daqp"
# OSQP takes over a solve DAQP fails (tolerance and iterations for that backup).
BACKUP_EPS = 1e-4
BACKUP_MAX_ITER = 2000


@dataclass
class TsidGains:
    """Task gains [1/s^2 for kp, 1/s for kd] and weights [-]."""

    com_kp: float = 100.0
    com_kd: float = 20.0
    torso_kp: float = 300.0
    torso_kd: float = 35.0
    swing_kp: float = 900.0
    swing_kd: float = 60.0
    posture_kp: float = 60.0
    posture_kd: float = 12.0
    contact_kd: float = 20.0  # stance sole velocity damping [1/s]
    w_com: float = 10000.0
    # Torso orientation: at 0.1 the torso swung after a push and the biped's mechanical
    # timing fell backward from 0.75 m/s; at 1.0 every backward push to 0.95 m/s was
    # survived (measured: docs/mujoco.md).
    w_torso: float = 1.0
    w_swing: float = 100.0
    w_posture: float = 0.01
    w_force: float = 1e-5
    friction: float = 0.7  # pyramid coefficient (inside the model's 1.0) [-]
    min_normal_n: float = 15.0  # least normal force per stance corner (keeps soles flat) [N]


# Per robot model: the biped's gains are the defaults. A 16 kg quadruped on point feet
# carries about 40-80 N per foot, so it asks less least normal force; its trunk is half
# its mass and point feet give it no ankle torque, so its orientation weighs 100 (at 0.1
# the trunk rolled and yawed up to 0.17 rad after a push and the trot never settled).
MODEL_GAINS: dict[str, TsidGains] = {
    "biped": TsidGains(),
    "quadruped": TsidGains(min_normal_n=5.0, w_torso=100.0),
}


def wbc_gains(model: str) -> TsidGains:
    """The whole-body gains tuned for a shipped robot model (defaults for others)."""
    return MODEL_GAINS.get(model, TsidGains())


@dataclass
class TsidTargets:
    """What the WBC tracks this tick (world frame)."""

    cop_world: np.ndarray  # (2,) desired CoP [m]
    com_height_m: float  # [m]
    torso_yaw_rad: float
    stance: dict[str, bool]  # per foot name: bears weight
    swing_pos: dict[str, np.ndarray] = field(default_factory=dict)  # (3,) [m]
    swing_vel: dict[str, np.ndarray] = field(default_factory=dict)  # (3,) [m/s]
    swing_acc: dict[str, np.ndarray] = field(default_factory=dict)  # (3,) [m/s^2]
    swing_yaw_rad: dict[str, float] = field(default_factory=dict)


@dataclass(frozen=True)
class TsidResult:
    tau: np.ndarray  # joint torques, pinocchio's joint order [N m]
    forces: np.ndarray  # (contact points, 3) forces, foot by foot [N]
    accelerations: np.ndarray  # generalised accelerations, pinocchio's order
    solve_time_s: float


def _yaw_rotation(yaw: float) -> np.ndarray:
    c, s = math.cos(yaw), math.sin(yaw)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


class Tsid:
    """The QP for one robot. ``feet``: foot frame names; ``sole_half``: half length and
    width of a flat sole [m], or None for point feet; ``torso``: frame whose orientation is
    held upright."""

    def __init__(
        self,
        robot: MultibodyRobot,
        feet: tuple[str, ...],
        sole_half: tuple[float, float] | None,
        torso: str,
        q_posture: np.ndarray,
        tau_max: np.ndarray,
        gains: TsidGains | None = None,
        solver: QpSolver | None = None,
    ) -> None:
        self.robot = robot
        self.g = gains or TsidGains()
        pm = robot.pin_model
        self.model, self.data = pm, pm.createData()
        self.nv = pm.nv
        self.na = pm.nv - 6
        self.feet = feet
        self.foot_ids = [pm.getFrameId(f) for f in feet]
        self.torso_id = pm.getFrameId(torso)
        if sole_half is None:
            self.corners_local = np.zeros((1, 3))
        else:
            hl, hw = sole_half
            self.corners_local = np.array(
                [[hl, hw, 0], [hl, -hw, 0], [-hl, -hw, 0], [-hl, hw, 0]], dtype=float
            )
        # Rows a stance foot fixes: position and orientation of a sole, position of a point.
        self.foot_dof = 3 if sole_half is None else 6
        self.nc = len(self.corners_local)  # contact points per foot
        self.nf = 3 * self.nc * len(feet)
        self.n = self.nv + self.nf
        self.q_posture = np.asarray(q_posture, dtype=float)
        self.tau_max = np.asarray(tau_max, dtype=float)
        self._build_constraint_layout()
        self._solver = solver or make_solver(WBC_DEFAULT_SOLVER)
        self._backup: QpSolver | None = (
            OsqpSolver(BACKUP_EPS, BACKUP_EPS, BACKUP_MAX_ITER) if solver is None else None
        )
        self._is_setup: set = set()
        self.backup_solves = 0  # solves the backup solver took over
        self.relaxed_solves = 0  # solves without torque limits (torques clipped after)
        self._P_mask = np.triu(np.ones((self.n, self.n), dtype=bool))
        self.last_solve_s = 0.0
        # Posture task: the joint accelerations, a constant selection of ``a``.
        self._J_posture = np.zeros((self.na, self.nv))
        self._J_posture[:, 6:] = np.eye(self.na)

    # -- layout ---------------------------------------------------------------------------
    def _build_constraint_layout(self) -> None:
        nv, na, nf = self.nv, self.na, self.nf
        n_corners = nf // 3
        self.rows_dyn = slice(0, 6)
        self.rows_tau = slice(6, 6 + na)
        r = 6 + na
        self.rows_contact = slice(r, r + self.foot_dof * len(self.feet))
        r += self.foot_dof * len(self.feet)
        self.rows_fric = slice(r, r + 4 * n_corners)
        r += 4 * n_corners
        self.rows_fbox = slice(r, r + nf)
        r += nf
        self.m = r
        # Constant part: friction pyramid rows and the force box (identity).
        A_const = np.zeros((self.m, self.n))
        mu = self.g.friction
        for k in range(n_corners):
            ix, iy, iz = nv + 3 * k, nv + 3 * k + 1, nv + 3 * k + 2
            base = self.rows_fric.start + 4 * k
            A_const[base, [ix, iz]] = (1.0, -mu)
            A_const[base + 1, [ix, iz]] = (-1.0, -mu)
            A_const[base + 2, [iy, iz]] = (1.0, -mu)
            A_const[base + 3, [iy, iz]] = (-1.0, -mu)
        A_const[self.rows_fbox, nv:] = np.eye(nf)
        self._A_const = A_const
        # Pattern: everything the varying blocks may fill, plus the constant entries.
        mask = A_const != 0.0
        mask[self.rows_dyn, :] = True
        mask[self.rows_tau, :] = True
        mask[self.rows_contact, :nv] = True
        self._A_mask = mask

    # -- per tick -------------------------------------------------------------------------
    def solve(self, q: np.ndarray, v: np.ndarray, targets: TsidTargets) -> TsidResult:
        """Torques for this tick from the pinocchio state ``q, v``; raises SolverError."""
        pm, data, g = self.model, self.data, self.g
        nv = self.nv
        pin.computeAllTerms(pm, data, q, v)
        M = np.triu(data.M) + np.triu(data.M, 1).T
        h = data.nle.copy()
        Jcom = data.Jcom.copy()
        com, vcom = data.com[0].copy(), data.vcom[0].copy()
        pin.forwardKinematics(pm, data, q, v, np.zeros(nv))
        pin.updateFramePlacements(pm, data)
        pin.centerOfMass(pm, data, q, v, np.zeros(nv))
        com_drift = data.acom[0].copy()

        H = np.zeros((self.n, self.n))
        c = np.zeros(self.n)

        def task(J, drift, acc_des, w):
            # w |J a + drift - acc_des|^2 on the accelerations.
            H[:nv, :nv] += w * J.T @ J
            c[:nv] += w * J.T @ (drift - acc_des)

        # CoM: horizontal from the LIPM with the commanded CoP, vertical to the height.
        w0 = omega(targets.com_height_m)
        acc_com = np.zeros(3)
        acc_com[:2] = w0 * w0 * (com[:2] - targets.cop_world)
        acc_com[2] = g.com_kp * (targets.com_height_m - com[2]) - g.com_kd * vcom[2]
        task(Jcom, com_drift, acc_com, g.w_com)

        # Torso upright at the wanted yaw.
        J_t = pin.getFrameJacobian(pm, data, self.torso_id, LWA)
        a_t = pin.getFrameClassicalAcceleration(pm, data, self.torso_id, LWA).angular
        R = data.oMf[self.torso_id].rotation
        err = pin.log3(_yaw_rotation(targets.torso_yaw_rad) @ R.T)
        torso_rate = J_t[3:] @ v
        task(J_t[3:], a_t, g.torso_kp * err - g.torso_kd * torso_rate, g.w_torso)

        # Feet: contact rows for stance, tracking tasks for swing.
        A = self._A_const.copy()
        lo = np.full(self.m, -INF)
        hi = np.full(self.m, INF)
        Jc_all = np.zeros((self.nf, nv))  # corner Jacobians (linear, world aligned)
        nc, dof = self.nc, self.foot_dof
        for i, (name, fid) in enumerate(zip(self.feet, self.foot_ids, strict=True)):
            J = pin.getFrameJacobian(pm, data, fid, LWA)[:dof]
            acc = pin.getFrameClassicalAcceleration(pm, data, fid, LWA)
            drift = np.concatenate([acc.linear, acc.angular])[:dof]
            Rf = data.oMf[fid].rotation
            for k, corner in enumerate(self.corners_local):
                rows_k = slice(3 * (nc * i + k), 3 * (nc * i + k) + 3)
                Jc_all[rows_k] = J[:3] if dof == 3 else J[:3] - pin.skew(Rf @ corner) @ J[3:]
            rows = slice(self.rows_contact.start + dof * i, self.rows_contact.start + dof * (i + 1))
            fbox = slice(self.rows_fbox.start + 3 * nc * i, self.rows_fbox.start + 3 * nc * (i + 1))
            fric = slice(self.rows_fric.start + 4 * nc * i, self.rows_fric.start + 4 * nc * (i + 1))
            if targets.stance[name]:
                A[rows, :nv] = J
                vel = J @ v
                lo[rows] = hi[rows] = -g.contact_kd * vel - drift
                lo[fric], hi[fric] = -INF, 0.0
                lo[fbox] = np.tile([-INF, -INF, g.min_normal_n], nc)
                hi[fbox] = INF
            else:
                lo[fbox] = hi[fbox] = 0.0
                lo[fric], hi[fric] = -INF, INF
                p_des = targets.swing_pos[name]
                v_des = targets.swing_vel[name]
                a_ff = targets.swing_acc[name]
                pos = data.oMf[fid].translation
                vel = J @ v
                a_des = a_ff + g.swing_kp * (p_des - pos) + g.swing_kd * (v_des - vel[:3])
                if dof == 6:  # a sole also holds its heading, flat
                    e_rot = pin.log3(_yaw_rotation(targets.swing_yaw_rad[name]) @ Rf.T)
                    a_ang = g.swing_kp * e_rot - g.swing_kd * vel[3:]
                    a_des = np.concatenate([a_des, a_ang])
                task(J, drift, a_des, g.w_swing)

        # Posture of the joints.
        dq = pin.difference(pm, q, self.q_posture)[6:]
        acc_posture = g.posture_kp * dq - g.posture_kd * v[6:]
        task(self._J_posture, np.zeros(self.na), acc_posture, g.w_posture)
        H[nv:, nv:] += g.w_force * np.eye(self.nf)
        H[:nv, :nv] += 1e-6 * np.eye(nv)

        # Dynamics: M a + h = S^T tau + Jc^T f.
        A[self.rows_dyn, :nv] = M[:6]
        A[self.rows_dyn, nv:] = -Jc_all.T[:6]
        lo[self.rows_dyn] = hi[self.rows_dyn] = -h[:6]
        A[self.rows_tau, :nv] = M[6:]
        A[self.rows_tau, nv:] = -Jc_all.T[6:]
        lo[self.rows_tau] = -self.tau_max - h[6:]
        hi[self.rows_tau] = self.tau_max - h[6:]

        x = self._qp(H, c, A, lo, hi)
        a, f = x[:nv], x[nv:]
        tau = M[6:] @ a + h[6:] - Jc_all.T[6:] @ f
        return TsidResult(
            np.clip(tau, -self.tau_max, self.tau_max), f.reshape(-1, 3), a, self.last_solve_s
        )

    def _qp(self, H, c, A, lo, hi) -> np.ndarray:
        Px = H.T[self._P_mask.T]  # column-major upper triangle
        Ax = A.T[self._A_mask.T]
        sol = self._run(self._solver, Px, c, Ax, lo, hi)
        if not sol.ok:
            # Infeasible within the torque limits (a leg near full extension holding the
            # body): solve without them; the torques are clipped to the limits afterwards.
            lo, hi = lo.copy(), hi.copy()
            lo[self.rows_tau], hi[self.rows_tau] = -INF, INF
            sol = self._run(self._solver, Px, c, Ax, lo, hi)
            self.relaxed_solves += 1
        if not sol.ok and self._backup is not None:
            # The active-set solver can still fail on a degenerate problem; the first-order
            # solver returns a usable answer.
            sol = self._run(self._backup, Px, c, Ax, lo, hi)
            self.backup_solves += 1
        self.last_solve_s = sol.solve_time_s
        if not sol.usable:
            raise SolverError(f"whole-body QP not solved: {sol.status}")
        return sol.x

    def _run(self, solver: QpSolver, Px, c, Ax, lo, hi):
        if solver not in self._is_setup:
            P = sparse.csc_matrix(np.where(self._P_mask, 1.0, 0.0))
            P.data[:] = Px
            Am = sparse.csc_matrix(np.where(self._A_mask, 1.0, 0.0))
            Am.data[:] = Ax
            solver.setup(P, c, Am, lo, hi)
            self._is_setup.add(solver)
        else:
            solver.update(c, Px, Ax, lo, hi)
        return solver.solve()
