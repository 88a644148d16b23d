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
- optionally (``joint_limit_horizon_s`` > 0) joint accelerations that stop each joint at
  its position limit within that horizon;
- weighted tasks: CoM acceleration (from the commanded CoP via the LIPM, plus height),
  torso orientation, swing feet (position, and a sole's orientation), posture; a small
  force regulariser; optionally (``w_cop`` > 0) the contact forces' CoP on the commanded
  one, faded out near the sole's edge (:func:`cop_task_share`).

The patterns of ``P`` and ``A`` are dense and fixed, so the solver (DAQP, warm-started
from the previous active set; OSQP as a backup) is set up once and updated with new values
every tick.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
import pinocchio as pin
from scipy import sparse

from mpc.errors import SolverError
from mpc.lipm.model import GRAVITY_MPS2
from mpc.multibody.model import MultibodyRobot
from mpc.qp.solvers import BackedUpSolver, OsqpSolver, QpSolver, make_solver
from mpc.wbc.com_path import ComPath
from mpc.wbc.gains import TsidGains
from mpc.wbc.tasks import (
    LWA,
    ComTask,
    OrientationTask,
    PostureTask,
    SwingFootTask,
    WbcTick,
)

INF = 1e20
# Weight on the joint accelerations that keeps H positive definite. [-]
ACC_REGULARISATION = 1e-6
# DAQP solves this dense ~40-variable QP several times faster than OSQP, which must
# refactorise every tick (measured: benchmarks/realtime_factor.py --sim mujoco).
WBC_DEFAULT_SOLVER = "daqp"
# OSQP takes over a solve DAQP fails (tolerance and iterations for that backup).
BACKUP_EPS = 1e-4
BACKUP_MAX_ITER = 2000


@dataclass
class TsidTargets:
    """What the WBC tracks this tick (world frame)."""

    cop_world: np.ndarray  # (2,) desired CoP [m]
    com_height_m: float  # the LIPM's z0, above the stance foot [m]
    torso_yaw_rad: float
    stance: dict[str, bool]  # per foot name: bears weight
    swing_pos: dict[str, np.ndarray] = field(default_factory=dict)  # (3,) [m]
    swing_vel: dict[str, np.ndarray] = field(default_factory=dict)  # (3,) [m/s]
    swing_acc: dict[str, np.ndarray] = field(default_factory=dict)  # (3,) [m/s^2]
    swing_yaw_rad: dict[str, float] = field(default_factory=dict)
    landing: dict[str, bool] = field(default_factory=dict)  # swing foot told to touch down
    # The CoM height over terrain (None: com_height_m above z = 0) and the time it is
    # evaluated at [s].
    com_path: ComPath | None = None
    t_s: float = 0.0
    # The CoP task's share of its weight this tick, in [0, 1] (:func:`cop_task_share`).
    cop_task_share: float = 1.0


def cop_task_share(edge_distance_m: float, fade_m: float) -> float:
    """The CoP task's share of its weight [0, 1] for a commanded CoP ``edge_distance_m``
    beyond the edge of the polygon the CoP is clipped to (<= 0 inside): 1 deeper inside
    than ``fade_m``, falling linearly to 0 at the edge, 0 outside. A command at the edge
    asks for all the CoP the sole gives; holding the ground's CoP there would take from the
    QP the angular momentum that adds to it."""
    if fade_m <= 0.0:
        return 1.0 if edge_distance_m <= 0.0 else 0.0
    return min(1.0, max(0.0, -edge_distance_m / fade_m))


@dataclass(frozen=True)
class TsidResult:
    tau: np.ndarray  # joint torques, pinocchio's joint order [N m]
    forces: np.ndarray  # (contact points, 3) forces, foot by foot [N]
    accelerations: np.ndarray  # generalised accelerations, pinocchio's order
    solve_time_s: float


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
        posture_weights: np.ndarray | None = None,
        joint_damping: np.ndarray | None = None,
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
        # Position limits of the actuated joints, when bounded (each joint one coordinate:
        # revolute or prismatic); they decide whether the layout has rows for them.
        one_dof = pm.nq - 7 == self.na
        self._q_limits = (
            (pm.lowerPositionLimit[7:].copy(), pm.upperPositionLimit[7:].copy())
            if self.g.joint_limit_horizon_s > 0.0 and one_dof
            else None
        )
        self._build_constraint_layout()
        self._solver = BackedUpSolver(
            solver or make_solver(WBC_DEFAULT_SOLVER),
            (lambda: OsqpSolver(BACKUP_EPS, BACKUP_EPS, BACKUP_MAX_ITER))
            if solver is None
            else None,
        )
        self._is_setup = False
        self.relaxed_solves = 0  # solves without torque limits (torques clipped after)
        self._P_mask = np.triu(np.ones((self.n, self.n), dtype=bool))
        self._upper_nv = np.triu(np.ones((self.nv, self.nv), dtype=bool))
        # Diagonal entries of H: the contact forces' and the accelerations'.
        diag = np.arange(self.n)
        self._diag_f = (diag[self.nv :], diag[self.nv :])
        self._diag_v = (diag[: self.nv], diag[: self.nv])
        # Lower bounds of the stance corners' forces: free tangentially, a least normal force.
        self._force_floor = np.tile([-INF, -INF, self.g.min_normal_n], self.nc)
        self._weight_n = pin.computeTotalMass(self.model) * GRAVITY_MPS2  # the CoP task scale [N]
        self.last_solve_s = 0.0
        weights = (
            np.full(self.na, self.g.w_posture)
            if posture_weights is None
            else np.asarray(posture_weights, dtype=float)
        )
        # Passive joint damping the motors must overcome (pinocchio's model has none). [N m s]
        self.joint_damping = None if joint_damping is None else np.asarray(joint_damping, float)
        self.posture = PostureTask(self.q_posture, weights, self.nv, self.g)
        self.tasks: list = [
            ComTask(self.g),
            OrientationTask(self.torso_id, self.g),
            *(
                SwingFootTask(name, fid, self.foot_dof, self.g)
                for name, fid in zip(feet, self.foot_ids, strict=True)
            ),
            self.posture,
        ]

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
        # Joint accelerations within the position limits (rows only when the bounds are on).
        n_lim = na if self._q_limits is not None else 0
        self.rows_lim = slice(r, r + n_lim)
        r += n_lim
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
        if n_lim:
            A_const[self.rows_lim, 6:nv] = np.eye(na)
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
        # pinocchio fills the upper triangle of M: mirror it (a mask, not np.triu's copies).
        M = np.where(self._upper_nv, data.M, data.M.T)
        h = data.nle.copy()
        if self.joint_damping is not None:
            h[6:] += self.joint_damping * v[6:]
        Jcom = data.Jcom.copy()
        com, vcom = data.com[0].copy(), data.vcom[0].copy()
        pin.forwardKinematics(pm, data, q, v, np.zeros(nv))
        pin.updateFramePlacements(pm, data)
        pin.centerOfMass(pm, data, q, v, np.zeros(nv))
        tick = WbcTick(pm, data, q, v, targets, com, vcom, data.acom[0].copy(), Jcom)

        H = np.zeros((self.n, self.n))
        c = np.zeros(self.n)
        for task in self.tasks:
            rows = task.rows(tick)
            if rows is not None:
                H[:nv, :nv] += rows.weight * rows.J.T @ rows.J
                c[:nv] += rows.weight * rows.J.T @ (rows.drift - rows.acc_des)

        # Feet: contact rows for stance (swing feet are tasks, their forces zero).
        A = self._A_const.copy()
        lo = np.full(self.m, -INF)
        hi = np.full(self.m, INF)
        Jc_all = np.zeros((self.nf, nv))  # corner Jacobians (linear, world aligned)
        nc, dof = self.nc, self.foot_dof
        for i, (name, fid) in enumerate(zip(self.feet, self.foot_ids, strict=True)):
            J = pin.getFrameJacobian(pm, data, fid, LWA)[:dof]
            Rf = data.oMf[fid].rotation
            for k, corner in enumerate(self.corners_local):
                rows_k = slice(3 * (nc * i + k), 3 * (nc * i + k) + 3)
                Jc_all[rows_k] = J[:3] if dof == 3 else J[:3] - pin.skew(Rf @ corner) @ J[3:]
            rows = slice(self.rows_contact.start + dof * i, self.rows_contact.start + dof * (i + 1))
            fbox = slice(self.rows_fbox.start + 3 * nc * i, self.rows_fbox.start + 3 * nc * (i + 1))
            fric = slice(self.rows_fric.start + 4 * nc * i, self.rows_fric.start + 4 * nc * (i + 1))
            if targets.stance[name]:
                acc = pin.getFrameClassicalAcceleration(pm, data, fid, LWA)
                drift = np.concatenate([acc.linear, acc.angular])[:dof]
                A[rows, :nv] = J
                lo[rows] = hi[rows] = -g.contact_kd * (J @ v) - drift
                lo[fric], hi[fric] = -INF, 0.0
                lo[fbox] = self._force_floor
                hi[fbox] = INF
            else:
                lo[fbox] = hi[fbox] = 0.0
                lo[fric], hi[fric] = -INF, INF
        H[self._diag_f] += g.w_force
        H[self._diag_v] += ACC_REGULARISATION
        if g.w_cop * targets.cop_task_share > 0.0:
            self._add_cop_task(H, data, targets)

        # Dynamics: M a + h = S^T tau + Jc^T f.
        A[self.rows_dyn, :nv] = M[:6]
        A[self.rows_dyn, nv:] = -Jc_all.T[:6]
        lo[self.rows_dyn] = hi[self.rows_dyn] = -h[:6]
        A[self.rows_tau, :nv] = M[6:]
        A[self.rows_tau, nv:] = -Jc_all.T[6:]
        lo[self.rows_tau] = -self.tau_max - h[6:]
        hi[self.rows_tau] = self.tau_max - h[6:]

        if self._q_limits is not None:
            # Stop at the limit within h: q + v h + a h^2 / 2 inside [q_lo, q_hi].
            q_lo, q_hi = self._q_limits
            h_lim = g.joint_limit_horizon_s
            qa, va = q[7:], v[6:]
            scale = 2.0 / h_lim**2
            lo[self.rows_lim] = np.clip(scale * (q_lo - qa - va * h_lim), -INF, INF)
            hi[self.rows_lim] = np.clip(scale * (q_hi - qa - va * h_lim), -INF, INF)

        x = self._qp(H, c, A, lo, hi)
        a, f = x[:nv], x[nv:]
        tau = M[6:] @ a + h[6:] - Jc_all.T[6:] @ f
        return TsidResult(
            np.clip(tau, -self.tau_max, self.tau_max), f.reshape(-1, 3), a, self.last_solve_s
        )

    def _add_cop_task(self, H: np.ndarray, data: pin.Data, targets: TsidTargets) -> None:
        """``w_cop |sum_k (p_k - cop) f_z,k / (m g)|^2`` over the stance contact points
        (horizontal, world): the contact forces' CoP on the commanded one, in metres of
        error at the robot's weight."""
        B = np.zeros((2, self.n))
        cop = targets.cop_world
        nv, nc = self.nv, self.nc
        for i, (name, fid) in enumerate(zip(self.feet, self.foot_ids, strict=True)):
            if not targets.stance[name]:
                continue
            placement = data.oMf[fid]
            for k, corner in enumerate(self.corners_local):
                p = placement.translation + placement.rotation @ corner
                col = nv + 3 * (nc * i + k) + 2  # this point's normal force
                B[0, col] = (p[0] - cop[0]) / self._weight_n
                B[1, col] = (p[1] - cop[1]) / self._weight_n
        H += self.g.w_cop * targets.cop_task_share * (B.T @ B)

    def _qp(self, H, c, A, lo, hi) -> np.ndarray:
        sol = self._run(H, c, A, lo, hi, allow_backup=False)
        if not sol.ok:
            # Infeasible within the torque limits (a leg near full extension holding the
            # body): solve without them; the torques are clipped to the limits afterwards.
            # The active-set solver can still fail on a degenerate problem; the
            # first-order backup then returns a usable answer.
            lo, hi = lo.copy(), hi.copy()
            lo[self.rows_tau], hi[self.rows_tau] = -INF, INF
            lo[self.rows_lim], hi[self.rows_lim] = -INF, INF
            sol = self._run(H, c, A, lo, hi, allow_backup=True)
            self.relaxed_solves += 1
        self.last_solve_s = sol.solve_time_s
        if not sol.usable:
            raise SolverError(f"whole-body QP not solved: {sol.status}")
        return sol.x

    @property
    def backup_solves(self) -> int:
        """Solves the backup solver took over."""
        return self._solver.backup_solves

    def _run(self, H, c, A, lo, hi, allow_backup: bool):
        solver = self._solver
        if not self._is_setup:
            P = sparse.csc_matrix(np.where(self._P_mask, 1.0, 0.0))
            P.data[:] = H.T[self._P_mask.T]  # column-major upper triangle: CSC data order
            Am = sparse.csc_matrix(np.where(self._A_mask, 1.0, 0.0))
            Am.data[:] = A.T[self._A_mask.T]
            solver.setup(P, c, Am, lo, hi)
            self._is_setup = True
        else:
            solver.update_dense(c, H, A, lo, hi)
        return solver.solve(allow_backup=allow_backup)
