"""The capturability ceiling of a push: the largest push any controller could survive.

From the state at the push's start (the unpushed run's, at the same step and phase),
a push of ``dv = F dt / m`` (or an impulse ``dv``) is survivable only if some sequence of
footsteps (alternating legs, each inside the previous foot's reach range), stance times
(each a swing of the other leg, between the minimum and maximum swing time; the first
what is left of the current swing, and no sooner than a touchdown commanded at the push
can make contact: the robot's latency, or the swing foot's descent from its measured
height) and CoPs (inside each foot) brings the CP, at the
last of ``N`` touchdowns, into the last foot's infinite-step capturable box:
``half foot + reach / (e^{w t_min} - 1)`` per direction (capture-point note section 6,
with the quickest steps and the largest step in either lateral direction: a relaxation,
so every state a controller can still capture lies in it). With the stance times fixed
that is a linear program in the CoPs, the feet and ``dv``, whose optimum is the largest
``dv`` (one CoP per stance: the CP at the end of a stance depends on the CoP only
through a weighted average, which lies in the sole). The simulator's fall rule (the CoM
within ``sqrt(l^2 - z0^2)`` of the stance foot) enters at sampled times of each stance
as a polygon that contains that disc, so the problem stays linear. The stance times are
searched (``box_search``): the first four one by one, the rest as one. Each ``N`` gives
an upper bound, and a larger ``N`` a tighter one: ``N`` grows until the ceiling falls by
less than ``CONVERGED_MPS``.

Where the backend measures the swing foot's motion (MuJoCo), the first foot must also
be one the swing foot can get to by the first touchdown: within ``v0 T +- a T^2 / 2`` of
its position per axis, at ``a = robot.swing_max_accel_mps2`` (a double integrator that
need not stop, so a relaxation of any real swing). Without it the bound let G1's foot,
swinging forward at phase 0.75, land 0.4 m behind where it was at the instant of a push.
"""

from __future__ import annotations

import copy
import math
from dataclasses import dataclass

import numpy as np
from scipy.optimize import linprog

from mpc.analysis.box_search import maximise_in_box
from mpc.analysis.push_limit import DV_RESOLUTION_MPS, PushTrial
from mpc.config.schema import RobotConfig, Scenario
from mpc.control.controller import Phase
from mpc.geometry.frames import Vec2
from mpc.geometry.swing_reach import descent_time_s
from mpc.lipm.model import omega
from mpc.pattern.footstep import Footstep, other_side, side_sign
from mpc.run.runner import build_simulation

# Bisection bracket of the ceiling: above any controller's (push_limit.DV_MAX_MPS). [m/s]
CEILING_DV_MAX_MPS = 6.0
# Capture steps: the ceiling is computed with N = FIRST, FIRST + STEP, ... up to MAX,
# until it falls by less than CONVERGED_MPS from one N to the next. [-], [m/s]
CAPTURE_STEPS_FIRST = 4
CAPTURE_STEPS_STEP = 2
CAPTURE_STEPS_MAX = 40
CONVERGED_MPS = 0.5 * DV_RESOLUTION_MPS
# The fall rule's disc is replaced by the polygon of this many tangent half-planes around it.
LEAN_POLYGON_SIDES = 16
_LEAN_ANGLES = 2 * np.pi * np.arange(LEAN_POLYGON_SIDES) / LEAN_POLYGON_SIDES
LEAN_NORMALS = np.column_stack((np.cos(_LEAN_ANGLES), np.sin(_LEAN_ANGLES)))
# CoM samples per stance for the fall rule (at these fractions of the stance).
LEAN_SAMPLE_FRACTIONS = (0.5, 1.0)
# Stance times: the first (what is left of the current swing) and this many more are
# searched one by one; the rest share one time. [-]
FREE_LATER_STANCES = 3
# Seeds of the stance-time search: first-step times, and later times shared by all. [-]
FIRST_STEP_CANDIDATES = 8
LATER_SEEDS = 5
# The stance-time search refines each time to this. [s]
TIMING_RESOLUTION_S = 0.002


@dataclass(frozen=True)
class PushState:
    """The robot at the start of a push."""

    cp_world: tuple[float, float]
    com_world: tuple[float, float]
    stance: Footstep
    swing_elapsed_s: float
    heading_rad: float
    # Soonest a touchdown commanded at the push makes contact: the robot's latency, or
    # the swing foot's descent from its height if longer. [s]
    first_contact_min_s: float = 0.0
    # The swing foot's sole centre and velocity [m, m/s, world]; None where the backend
    # does not model the swing foot's motion (the LIPM simulator).
    swing_pos_world: Vec2 | None = None
    swing_vel_world: Vec2 | None = None


def state_at_push(scenario: Scenario, trial: PushTrial) -> PushState:
    """Run the unpushed scenario to the trial's push time and read the state."""
    sc = copy.deepcopy(scenario)
    sc.pushes = []
    sim = build_simulation(sc)
    ctrl, backend = sim.controller, sim.backend
    st = ctrl.status
    half = 0.5 * backend.control_period_s
    for _ in range(round(sc.duration_s / backend.control_period_s)):
        meas = backend.measure()
        cmd = ctrl.step(meas)
        if (
            st.phase is Phase.WALKING
            and st.step_index == trial.step
            and st.swing_elapsed_s + half >= trial.phase * st.nominal_swing_s
        ):
            robot = sc.robot
            swing = meas.foot(other_side(ctrl.stance.side))
            descent = descent_time_s(swing.height_m, robot.swing_max_accel_mps2)
            return PushState(
                backend.true_cp_world,
                meas.com_world,
                ctrl.stance,
                st.swing_elapsed_s,
                ctrl.stance.heading_rad,
                max(robot.touchdown_latency_s, descent),
                swing.pos_world if swing.vel_world is not None else None,
                swing.vel_world,
            )
        for ev in backend.step(cmd):
            ctrl.on_touchdown(ev)
    raise ValueError(f"the scenario never reaches step {trial.step} phase {trial.phase}")


def _com_after(w, tau, M, k, Mc, kc, pj, t0, push_s, S):
    """CoM after ``tau`` into a stance that starts at ``t0``: ``(Mc, kc)`` of ``Mc x + kc``.

    ``M x + k`` and ``Mc x + kc`` are the CP and CoM at the stance's start, ``pj`` picks its
    CoP and ``S`` the push's CoP shift per unit ``dv`` (the push is the CoP shifted by
    ``-S dv`` while it acts). With the CoP held at ``p``:
    ``c(t) = p + (c0 - p) e^{-wt} + (xi0 - p) sinh(wt)``, exact on each of the two pieces,
    pushed and not, that the push's end cuts the interval into.
    """
    split = push_s - t0
    pieces = (
        ((split, 1.0), (tau - split, 0.0)) if 0.0 < split < tau else ((tau, float(t0 < push_s)),)
    )
    for dt, on in pieces:
        em, sh, ep = math.exp(-w * dt), math.sinh(w * dt), math.exp(w * dt)
        p_eff = pj - on * S
        Mc = p_eff + (Mc - p_eff) * em + (M - p_eff) * sh
        kc = kc * em + k * sh
        M = ep * M + (1.0 - ep) * p_eff
        k = ep * k
    return Mc, kc


def _push_gain(w: float, seg_start: float, seg_end: float, push_end: float) -> float:
    """CP displacement per unit ``F / (m w^2)`` a push over ``[0, push_end]`` adds by the
    end of the segment ``[seg_start, seg_end]`` (times from push start) [-]."""
    a, b = seg_start, min(seg_end, push_end)
    if b <= a:
        return 0.0
    return math.exp(w * (seg_end - a)) - math.exp(w * (seg_end - b))


def capturable(
    scenario: Scenario,
    state: PushState,
    direction_deg: float,
    dv_mps: float,
    duration_s: float,
    n_steps: int = CAPTURE_STEPS_FIRST,
) -> bool:
    """Whether some plan of ``n_steps`` footsteps, stance times and CoPs takes the state,
    pushed by ``dv_mps``, into the last foot's infinite-step capturable box."""
    return dv_mps <= max_capturable_dv(scenario, state, direction_deg, duration_s, n_steps)


def max_capturable_dv(
    scenario: Scenario,
    state: PushState,
    direction_deg: float,
    duration_s: float,
    n_steps: int = CAPTURE_STEPS_FIRST,
    dv_max_mps: float = CEILING_DV_MAX_MPS,
) -> float:
    """Largest push [m/s] (``dv``; ``duration_s`` 0: an impulse, the CP jumps by ``dv / w``)
    after which some plan of ``n_steps`` footsteps, stance times and CoPs reaches the last
    foot's infinite-step box: an LP per set of stance times (``dv`` one of its variables),
    maximised over the stance times (``stance_time_box``, by ``maximise_in_box``); 0 if
    even no push can be captured."""
    robot = scenario.robot
    lower, upper = stance_time_box(scenario, state, n_steps)
    seeds = stance_time_seeds(scenario, lower, upper)

    def best_dv(free: tuple[float, ...]) -> float:
        stance_s = expand_stance_times(free, n_steps)
        return capture_plan(robot, state, direction_deg, duration_s, stance_s, dv_max_mps).dv_mps

    return maximise_in_box(best_dv, lower, upper, seeds, TIMING_RESOLUTION_S).value


def stance_time_box(
    scenario: Scenario, state: PushState, n_steps: int
) -> tuple[list[float], list[float]]:
    """Bounds of the free stance times [s]: the first (what is left of the current swing),
    ``FREE_LATER_STANCES`` more, and one shared by the rest (if ``n_steps`` leaves any).
    Every stance lasts a swing of the other leg: between the minimum and maximum swing."""
    robot = scenario.robot
    first_lo = max(robot.min_swing_s - state.swing_elapsed_s, state.first_contact_min_s)
    first_hi = max(robot.max_swing_s - state.swing_elapsed_s, first_lo)
    n_free = min(n_steps, 1 + FREE_LATER_STANCES + 1)
    lower = [first_lo] + [robot.min_swing_s] * (n_free - 1)
    upper = [first_hi] + [robot.max_swing_s] * (n_free - 1)
    return lower, upper


def expand_stance_times(free: tuple[float, ...], n_steps: int) -> list[float]:
    """All ``n_steps`` stance times [s] from the free ones (the last free one is shared by
    every stance after the explicitly free ones)."""
    return list(free) + [free[-1]] * (n_steps - len(free))


def stance_time_seeds(scenario: Scenario, lower, upper) -> list[list[float]]:
    """Seeds of the search: each first-step time with every later stance alike, quickest
    to slowest (the nominal swing among them)."""
    robot = scenario.robot
    spread = np.linspace(robot.min_swing_s, robot.max_swing_s, LATER_SEEDS)
    laters = sorted({*spread, scenario.gait.swing_period_s})
    return [
        [t0] + [tl] * (len(lower) - 1)
        for t0 in np.linspace(lower[0], upper[0], FIRST_STEP_CANDIDATES)
        for tl in laters
    ]


@dataclass(frozen=True)
class CapturePlan:
    """The LP's answer for fixed stance times: the largest push and a plan that captures it
    (``cops_world[j]`` is stance ``j``'s CoP, ``feet_world[j]`` the foot that lands at its
    end); no plan (empty arrays, ``dv_mps`` 0) when even no push can be captured."""

    dv_mps: float
    cops_world: np.ndarray  # (n, 2) [m]
    feet_world: np.ndarray  # (n, 2) [m]


def capture_plan(
    robot: RobotConfig,
    state: PushState,
    direction_deg: float,
    push_s: float,
    stance_s: list[float],
    dv_max_mps: float = CEILING_DV_MAX_MPS,
) -> CapturePlan:
    """LP for fixed stance times [s]: the largest ``dv`` [m/s] (a push of ``push_s``, or an
    impulse for 0) after which the plan reaches the last foot's infinite-step box.
    Variables: CoPs p_0..p_{n-1}, feet f_1..f_n (2 each per axis, world frame), then dv."""
    w = omega(robot.com_height_m)
    n = len(stance_s)
    reach = robot.reach
    hl, hw = 0.5 * robot.foot_length_m, 0.5 * robot.foot_width_m
    c, s = math.cos(state.heading_rad), math.sin(state.heading_rad)
    rot_t = np.array([[c, s], [-s, c]])  # world -> walking frame (heading fixed)
    n_var = 2 * n + 2 * n + 1
    DV = n_var - 1
    P = lambda j: slice(2 * j, 2 * j + 2)  # noqa: E731  CoP of stance j (0: current foot)
    F = lambda j: slice(2 * n + 2 * (j - 1), 2 * n + 2 * j)  # noqa: E731  foot j = 1..n
    ang = math.radians(direction_deg) + state.heading_rad
    unit = np.array([math.cos(ang), math.sin(ang)])
    # CP at the end of stance j as  xi_j = M_j x + k_j; the CoM at its start likewise.
    M = np.zeros((2, n_var))
    k = np.array(state.cp_world, dtype=float)
    S = np.zeros((2, n_var))  # the push's CoP shift F / (m w^2) per unit dv
    if push_s <= 0.0:
        M[:, DV] = unit / w  # an impulse: the CP jumps by dv / w
    else:
        S[:, DV] = unit / (push_s * w * w)
    Mc = np.zeros((2, n_var))
    kc = np.array(state.com_world, dtype=float)
    lean = math.sqrt(robot.leg_length_m**2 - robot.com_height_m**2)
    t = 0.0
    rows, rhs = [], []

    def box(sel_var, centre_var, centre_const, lo, hi):
        # lo <= R^T (v - centre) <= hi  for v = sel_var x (2 x n_var) etc.
        A_rel = rot_t @ (sel_var - centre_var)
        b_rel = rot_t @ centre_const
        for i in range(2):
            rows.append(A_rel[i])
            rhs.append(hi[i] + b_rel[i])
            rows.append(-A_rel[i])
            rhs.append(-(lo[i] + b_rel[i]))

    def pick(sl):
        m = np.zeros((2, n_var))
        m[0, sl.start], m[1, sl.start + 1] = 1.0, 1.0
        return m

    zero = np.zeros((2, n_var))
    stance_pos = np.array(state.stance.pos_world)
    side = state.stance.side
    for j in range(n):
        pj = pick(P(j))
        foot_var, foot_const = (zero, stance_pos) if j == 0 else (pick(F(j)), np.zeros(2))
        # The CoM stays within the leg's reach of the stance foot (sampled in the stance).
        for frac in LEAN_SAMPLE_FRACTIONS:
            Mct, kct = _com_after(w, frac * stance_s[j], M, k, Mc, kc, pj, t, push_s, S)
            rows.extend(LEAN_NORMALS @ (Mct - foot_var))
            rhs.extend(lean - LEAN_NORMALS @ (kct - foot_const))
        Mc, kc = _com_after(w, stance_s[j], M, k, Mc, kc, pj, t, push_s, S)
        e = math.exp(w * stance_s[j])
        # xi_end = e xi_start + (1 - e) p_j + g * shift
        M = e * M + (1.0 - e) * pj + _push_gain(w, t, t + stance_s[j], push_s) * S
        k = e * k
        # p_j inside foot j (foot 0 is the fixed stance foot).
        if j == 0:
            box(pick(P(0)), zero, stance_pos, (-hl, -hw), (hl, hw))
        else:
            box(pick(P(j)), pick(F(j)), np.zeros(2), (-hl, -hw), (hl, hw))
        # foot j + 1 inside the reach box of foot j.
        sgn = -side_sign(side)
        y_lo, y_hi = sorted((sgn * reach.lateral_min_m, sgn * reach.lateral_max_m))
        prev_var, prev_const = (zero, stance_pos) if j == 0 else (pick(F(j)), np.zeros(2))
        box(
            pick(F(j + 1)), prev_var, prev_const, (-reach.backward_m, y_lo), (reach.forward_m, y_hi)
        )
        side = "right" if side == "left" else "left"
        t += stance_s[j]
    if state.swing_pos_world is not None and state.swing_vel_world is not None:
        # The first foot where the swing foot can get to by the first touchdown.
        t0 = stance_s[0]
        reach_m = 0.5 * robot.swing_max_accel_mps2 * t0 * t0
        for i in range(2):
            coast = state.swing_pos_world[i] + state.swing_vel_world[i] * t0
            row = np.zeros(n_var)
            row[F(1).start + i] = 1.0
            rows.extend((row, -row))
            rhs.extend((coast + reach_m, -(coast - reach_m)))
    # Captured: the CP at the last touchdown lies in the last foot's infinite-step box.
    lo, hi = infinite_step_box(robot, w, side)  # side: the last foot's, after the loop
    box(M, pick(F(n)), -k, lo, hi)
    objective = np.zeros(n_var)
    objective[DV] = -1.0
    res = linprog(
        objective,
        A_ub=np.array(rows),
        b_ub=np.array(rhs),
        bounds=[(None, None)] * DV + [(0.0, dv_max_mps)],
        method="highs",
    )
    if res.status != 0:
        return CapturePlan(0.0, np.empty((0, 2)), np.empty((0, 2)))
    return CapturePlan(
        float(res.x[DV]), res.x[: 2 * n].reshape(n, 2), res.x[2 * n : 4 * n].reshape(n, 2)
    )


def infinite_step_box(
    robot, w: float, side: str
) -> tuple[tuple[float, float], tuple[float, float]]:
    """Where the CP may be at the touchdown of a foot on ``side``, relative to it in the
    walking frame, and still be captured by further steps (any number, the quickest ones;
    the fall rule ignored, so a relaxation) [m].

    Forward and backward, the fixed point of the capture recursion,
    ``half length + reach / (e^{w t_min} - 1)``. Sideways the legs alternate: with ``E =
    e^{w t_min}``, the next foot ``u`` in ``[lateral_min, lateral_max]`` toward this foot's
    inside and the CoP within half the width, the CP's inward offset ``eta`` maps to
    ``u + c (E - 1) - eta E`` from the next foot; the interval that maps into itself is
    centred at ``(l_min + l_max) / (2 (E + 1))`` inward with half-width
    ``(l_max - l_min) / (2 (E - 1)) + half width``.
    """
    reach = robot.reach
    e = math.exp(w * robot.min_swing_s)
    hl, hw = 0.5 * robot.foot_length_m, 0.5 * robot.foot_width_m
    x_lo, x_hi = -(hl + reach.backward_m / (e - 1.0)), hl + reach.forward_m / (e - 1.0)
    centre = (reach.lateral_min_m + reach.lateral_max_m) / (2.0 * (e + 1.0))
    half = (reach.lateral_max_m - reach.lateral_min_m) / (2.0 * (e - 1.0)) + hw
    inward = -side_sign(side)  # +y is inward for a right foot
    y_lo, y_hi = sorted((inward * (centre - half), inward * (centre + half)))
    return (x_lo, y_lo), (x_hi, y_hi)


def capturability_ceiling(
    scenario: Scenario, trial: PushTrial, dv_max_mps: float = CEILING_DV_MAX_MPS
) -> float:
    """Largest capturable ``dv`` [m/s] for the trial's push: the ceiling with ``N`` capture
    steps, ``N`` grown until it falls by less than ``CONVERGED_MPS`` (each ``N`` bounds
    every controller; the smallest is returned). NaN for a run (``gait.flight_s > 0``):
    the capture LP models walking."""
    if scenario.gait.flight_s > 0.0:
        return math.nan
    state = state_at_push(scenario, trial)
    best = math.inf
    for n in range(CAPTURE_STEPS_FIRST, CAPTURE_STEPS_MAX + 1, CAPTURE_STEPS_STEP):
        ceiling = max_capturable_dv(
            scenario, state, trial.direction_deg, trial.push_s, n, min(dv_max_mps, best)
        )
        converged = best - ceiling < CONVERGED_MPS
        best = min(best, ceiling)
        if converged:
            break
    return best
