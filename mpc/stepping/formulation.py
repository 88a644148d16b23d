"""The footstep MPC as a parametric sparse QP, formulated once with CasADi.

Decision variables (world frame, [m]):
    f_j,  j = 1..N     foot centres of the next N footsteps
    d_j,  j = 1..N     CoP offsets from those foot centres
    xi_j, j = 1..N+1   CP at each touchdown and at the end of the horizon
    s                  slack of the terminal capturability box

CP dynamics, exact under a constant CoP per stance (``c_j = f_j + d_j``), as equality
constraints (the sparse form: condensing would multiply the exponentials together and
ruin the conditioning a first-order solver needs):
    xi_1     = c_0 + (xi_now - c_0) E_0,   E_0 = exp(omega r)   (r: time to touchdown)
    xi_{j+1} = c_j + (xi_j - c_j) E_j,     E_j = exp(omega T_j)

The current stance CoP ``c_0`` is not a variable of its own: ``xi_1`` is, and
``c_0 = (xi_1 - E_0 xi_now) / (1 - E_0)``; "``c_0`` inside the stance foot" becomes
bounds on ``R_0^T xi_1`` that scale with ``1 - E_0``. That keeps ``E_0``, which changes
every tick, out of the matrices: per tick only ``q``, ``l`` and ``u`` change and the
solver never refactorises; ``P`` and ``A`` change only when the plan does.

Cost: track the pattern's footsteps; at every touchdown keep the CP at the pattern's
offset from the new CoP (``xi_j - c_j = b_j``, the target trajectory); keep each future
CoP near its target in the foot, and the current one near its target through the CP
shift it causes (``|xi_1 - xi_1^ref|``, ``xi_1^ref`` the CP at touchdown with the CoP on
target); smooth footstep changes between ticks; penalise the slack. Constraints: each
footstep in the reach box of the previous footstep's frame (rotated with its heading),
the first one also where the swing foot can still get to by contact (a world box that
depends on ``r``: bounds only) and within its leg's reach of the CoM at contact (a
polygon inscribed in that disc: bounds only), each CoP inside its foot (rotated), each
footstep inside a convex free region (``M`` half-planes, unused rows inactive), and the
final CP offset inside the capturable box (soft).

The problem's sparsity never changes. CasADi evaluates ``q``, the values of ``P``
(upper triangle) and ``A``, and ``l``, ``u`` into numpy buffers.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import casadi as ca
import numpy as np
import scipy.sparse as sp

from mpc.stepping.layout import Layout

# Bound used for "no bound" in l/u (OSQP treats >= 1e20 as infinite).
INFINITE_BOUND = 1e20
# Sides of the polygon that stands for the leg's reach disc around the CoM at contact.
LEG_POLYGON_SIDES = 16


def leg_polygon_normals() -> list[tuple[float, float]]:
    """Outward unit normals of the leg-reach polygon's sides (evenly around the circle)."""
    return [
        (
            math.cos(2.0 * math.pi * k / LEG_POLYGON_SIDES),
            math.sin(2.0 * math.pi * k / LEG_POLYGON_SIDES),
        )
        for k in range(LEG_POLYGON_SIDES)
    ]


def leg_polygon_radius(disc_radius_m: float) -> float:
    """The polygon's inradius that keeps it inside a disc of ``disc_radius_m`` [m]."""
    return disc_radius_m * math.cos(math.pi / LEG_POLYGON_SIDES)


@dataclass
class QpStructure:
    """A parametric QP ``min 1/2 x'Px + q'x  s.t.  l <= Ax <= u``."""

    n: int  # decision variables
    m: int  # constraints
    variables: Layout
    params: Layout
    P_pattern: sp.csc_matrix  # upper triangle, values filled per tick
    A_pattern: sp.csc_matrix
    evaluate: ca.Function  # params -> [q, P values, A values, l, u]
    xi_of_x: ca.Function  # (x, params) -> CP at each touchdown, (2, N + 1)


def _rot_t(cs: ca.SX, v: ca.SX) -> ca.SX:
    """``R(theta)^T v`` for ``cs = [cos, sin]``."""
    c, s = cs[0], cs[1]
    return ca.vertcat(c * v[0] + s * v[1], -s * v[0] + c * v[1])


def _pattern(sparsity: ca.Sparsity) -> sp.csc_matrix:
    """The scipy CSC matrix of a CasADi sparsity. CasADi stores nonzeros column-major with
    sorted rows (CCS), the same order as CSC, so values copy over one to one."""
    rows, cols = sparsity.get_triplet()
    shape = (sparsity.size1(), sparsity.size2())
    pattern = sp.csc_matrix((np.ones(len(rows)), (rows, cols)), shape=shape)
    pattern.sort_indices()
    return pattern


def build_structure(horizon: int, free_halfspaces: int) -> QpStructure:
    """Formulate the QP for ``horizon`` footsteps and ``free_halfspaces`` rows per footstep."""
    n_steps, n_free = horizon, free_halfspaces
    var = Layout()
    var.add("f", 2, n_steps)
    var.add("d", 2, n_steps)
    var.add("xi", 2, n_steps + 1)
    var.add("s", 2)
    par = Layout()
    par.add("xi_now", 2)
    par.add("f0", 2)
    par.add("E", n_steps + 1)  # E_0 = exp(omega r), E_j = exp(omega T_j)
    par.add("heading", 2, n_steps + 1)  # [cos, sin] of footsteps 0..N
    par.add("f_ref", 2, n_steps)
    par.add("d_ref", 2, n_steps + 1)  # target CoP offsets, stance first
    par.add("b", 2, n_steps)  # desired xi_j - c_j at touchdown j
    par.add("f_prev", 2, n_steps)
    par.add("reach_lo", 2, n_steps)  # reach box in the previous footstep's frame
    par.add("reach_hi", 2, n_steps)
    par.add("foot_half", 2, n_steps + 1)  # CoP box half-sizes (sole; double support at a stop)
    par.add("free_a", 2 * n_free, n_steps)  # half-plane normals, stacked [a1x a1y a2x ...]
    par.add("free_b", n_free, n_steps)
    par.add("term_half", 2)  # capturable box half-sizes in the last footstep's frame
    par.add("weights", 5)  # track, cp, cop, smooth, slack
    par.add("push_d", 2)  # CP added by a push still acting after the first contact
    par.add("leg_com", 2)  # CoM at the first contact, world [m]
    par.add("leg_radius", 1)  # the first footstep within this of leg_com [m]
    par.add("swing_lo", 2)  # where the swing foot can still land, world box [m]
    par.add("swing_hi", 2)

    x, v = var.symbols("x")
    p, q = par.symbols("p")
    f, d, s = v["f"], v["d"], v["s"]
    w_track, w_cp, w_cop, w_smooth, w_slack = (q["weights"][i] for i in range(5))

    E = q["E"]
    feet = [q["f0"]] + [f[:, j] for j in range(n_steps)]
    cops = [None] + [feet[j + 1] + d[:, j] for j in range(n_steps)]  # cops[0]: derived
    xis = [v["xi"][:, j] for j in range(n_steps + 1)]  # xis[j]: CP when footstep j + 1 lands
    cop0_ref = q["f0"] + q["d_ref"][:, 0]
    xi1_ref = cop0_ref + (q["xi_now"] - cop0_ref) * E[0]

    cost = 0
    for j in range(n_steps):
        cost += w_track * ca.sumsqr(f[:, j] - q["f_ref"][:, j])
        cost += w_smooth * ca.sumsqr(f[:, j] - q["f_prev"][:, j])
        cost += w_cp * ca.sumsqr(xis[j] - cops[j + 1] - q["b"][:, j])
    for j in range(n_steps):
        cost += w_cop * ca.sumsqr(d[:, j] - q["d_ref"][:, j + 1])
    cost += w_cop * ca.sumsqr(xis[0] - xi1_ref)
    cost += w_slack * ca.sumsqr(s)

    g, lo, hi = [], [], []
    zero2 = ca.SX.zeros(2)
    # Stance CoP in its foot: R_0^T (xi_1 - E_0 xi_now - (1 - E_0) f_0) in (1 - E_0) box.
    shrink = 1.0 - E[0]  # < 0
    g.append(_rot_t(q["heading"][:, 0], xis[0] - E[0] * q["xi_now"] - shrink * q["f0"]))
    lo.append(shrink * q["foot_half"][:, 0])
    hi.append(-shrink * q["foot_half"][:, 0])
    for j in range(1, n_steps + 1):
        push = q["push_d"] if j == 1 else zero2
        g.append(xis[j] - (cops[j] + (xis[j - 1] - cops[j]) * E[j]) - push)
        lo.append(zero2)
        hi.append(zero2)
    for j in range(n_steps):
        rel = _rot_t(q["heading"][:, j], feet[j + 1] - feet[j])
        g.append(rel)
        lo.append(q["reach_lo"][:, j])
        hi.append(q["reach_hi"][:, j])
    # The first footstep where the swing foot can still get to by contact (world box).
    g.append(f[:, 0])
    lo.append(q["swing_lo"])
    hi.append(q["swing_hi"])
    # The first footstep where its leg can hold the CoM at contact: inside the polygon of
    # LEG_POLYGON_SIDES half-planes n_k . (f_1 - c) <= radius around the CoM c (constant
    # normals, so only u changes with c and the radius).
    for normal in leg_polygon_normals():
        g.append(normal[0] * f[0, 0] + normal[1] * f[1, 0])
        lo.append(ca.SX(-INFINITE_BOUND))
        hi.append(q["leg_radius"] + normal[0] * q["leg_com"][0] + normal[1] * q["leg_com"][1])
    for j in range(n_steps):
        g.append(_rot_t(q["heading"][:, j + 1], d[:, j]))
        lo.append(-q["foot_half"][:, j + 1])
        hi.append(q["foot_half"][:, j + 1])
    for j in range(n_steps):
        for k in range(n_free):
            a = q["free_a"][2 * k : 2 * k + 2, j]
            g.append(ca.dot(a, f[:, j]))
            lo.append(ca.SX(-INFINITE_BOUND))
            hi.append(q["free_b"][k, j])
    term = _rot_t(q["heading"][:, n_steps], xis[n_steps] - cops[n_steps]) - s
    g.append(term)
    lo.append(-q["term_half"])
    hi.append(q["term_half"])
    g, lo, hi = ca.vertcat(*g), ca.vertcat(*lo), ca.vertcat(*hi)

    hess, grad = ca.hessian(cost, x)
    hess_upper = ca.triu(hess)
    lin = ca.substitute(grad, x, ca.DM.zeros(var.size))
    jac = ca.jacobian(g, x)
    offset = ca.substitute(g, x, ca.DM.zeros(var.size))
    P_pattern = _pattern(hess_upper.sparsity())
    A_pattern = _pattern(jac.sparsity())
    evaluate = ca.Function(
        "footstep_qp",
        [p],
        [lin, _nonzeros(hess_upper), _nonzeros(jac), lo - offset, hi - offset],
        ["p"],
        ["q", "Px", "Ax", "l", "u"],
    )
    xi_of_x = ca.Function("footstep_qp_xi", [x, p], [ca.horzcat(*xis)])
    return QpStructure(
        n=var.size,
        m=g.shape[0],
        variables=var,
        params=par,
        P_pattern=P_pattern,
        A_pattern=A_pattern,
        evaluate=evaluate,
        xi_of_x=xi_of_x,
    )


def _nonzeros(expr: ca.SX) -> ca.SX:
    """Structural nonzeros of a sparse expression, column-major (CSC order)."""
    return ca.vertcat(*[expr.nz[i] for i in range(expr.nnz())])
