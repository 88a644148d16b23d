"""Step adjustment inside the step constraint region (patent [0106]-[0113], figure 8).

For a touchdown after a further time ``r`` on the current CP ray the CP is at
``xi(r)``. Landing the next CoP at ``u(r) = xi(r) - b_start`` returns the CP to its
target trajectory in one nominal step (``b_start`` is the offset of the threshold from
the next CoP in the pattern, which moves with the footstep). Over the touchdown times
the timing rule can produce, ``u(r)`` sweeps a curve; its part inside the reach range is
the step constraint region. The chooser keeps the candidate that returns the CP best
and, among those, the one closest to the pattern; its ``xi(r)`` is the threshold.

This analytic chooser is the MPC's fallback (:mod:`mpc.stepping.mpc_chooser`, behind the
same interface, :mod:`mpc.stepping.choice`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

from mpc.config.schema import ReachConfig
from mpc.geometry.frames import Vec2, rotate
from mpc.geometry.regions import reach_box
from mpc.geometry.rise_reach import RiseReach
from mpc.lipm.estimator import PushedCpRay
from mpc.pattern.footstep import Footstep
from mpc.stepping.choice import (
    NO_TERRAIN,
    StepChoice,
    StepChooser,
    StepRequest,
    Terrain,
    adjusted_tolerance_m,
    reachable_footstep,
)

# Cost weights: returning the CP comes first, then closeness to the pattern, then a
# slight preference for the nominal touchdown time (breaks ties).
CP_ERROR_WEIGHT = 100.0  # [1/m^2]
PATTERN_DEVIATION_WEIGHT = 1.0  # [1/m^2]
TIMING_DEVIATION_WEIGHT = 1e-3  # [1/s^2]
# A candidate whose ideal footstep is this close to reachable lies in the region. [m]
REGION_TOLERANCE_M = 1e-9
# Added cost of a candidate that would still touch a keep-out patch. [-]
BLOCKED_PENALTY = 1e6


# Read-only by convention, not frozen: built every tick, and a frozen dataclass's
# __init__ takes about 6x as long (1.1 vs 0.17 us measured).
@dataclass(slots=True)
class StepCandidate:
    """One candidate touchdown time and the footstep it calls for."""

    remaining_s: float  # time to contact [s]
    threshold_world: Vec2  # CP at that contact [m]
    ideal_world: Vec2  # foot position that returns the CP in one step [m]
    foot_world: Vec2  # nearest reachable foot position [m]
    cp_error_m: float  # |ideal - reachable|: how far the CP misses [m]
    deviation_m: float  # distance of the reachable foot from the pattern's [m]
    cost: float
    free: bool = True  # off every keep-out patch

    @property
    def in_region(self) -> bool:
        """Inside the step constraint region: reachable, off keep-outs, and returns the CP
        in one step."""
        return self.free and self.cp_error_m <= REGION_TOLERANCE_M


def step_candidates(
    request: StepRequest,
    reach: ReachConfig,
    terrain: Terrain = NO_TERRAIN,
    rise: RiseReach | None = None,
) -> list[StepCandidate]:
    """Every candidate the request allows; those ``in_region`` sample region 811 (the
    reach range for the planned step's height change, given ``rise``)."""
    planned = request.planned
    if rise is not None:
        reach = rise.at(planned.height_m - request.stance.height_m)
    off = rotate(planned.cop_offset_foot, planned.heading_rad)
    bx, by = request.b_start_world
    ray = request.ray
    pushed = isinstance(ray, PushedCpRay)
    e_next = math.exp(request.w * planned.stance_s)
    box = reach_box(reach, request.stance)
    out: list[StepCandidate] = []
    for r in request.remaining_s:
        xi = ray.at(r, request.w)
        ideal = (xi[0] - bx - off[0], xi[1] - by - off[1])
        if pushed:
            # A push still on after contact moves the CP on: land where it takes it
            # (u = xi - b_start + D / E, D the push's share of the next step's CP).
            d = ray.after_contact(r, planned.stance_s, request.w)
            ideal = (ideal[0] + d[0] / e_next, ideal[1] + d[1] / e_next)
        foot = reachable_footstep(box, request, ideal, r)
        foot, free = terrain.free(foot, planned.heading_rad, reach, request.stance)
        err = math.hypot(ideal[0] - foot[0], ideal[1] - foot[1])
        dev = math.hypot(foot[0] - planned.pos_world[0], foot[1] - planned.pos_world[1])
        dt = r - request.nominal_remaining_s
        cost = (
            CP_ERROR_WEIGHT * err * err
            + PATTERN_DEVIATION_WEIGHT * dev * dev
            + TIMING_DEVIATION_WEIGHT * dt * dt
            + (0.0 if free else BLOCKED_PENALTY)
        )
        out.append(StepCandidate(r, xi, ideal, foot, err, dev, cost, free))
    return out


class AnalyticStepChooser(StepChooser):
    """Best of the touchdown times the timing rule allows, each footstep clipped to reach."""

    def __init__(
        self, reach: ReachConfig, terrain: Terrain = NO_TERRAIN, rise: RiseReach | None = None
    ) -> None:
        self._reach = reach
        self.terrain = terrain
        self._rise = rise

    def blocked(self, footstep: Footstep) -> bool:
        return self.terrain.blocks(footstep)

    def choose(self, request: StepRequest) -> StepChoice:
        cands = step_candidates(request, self._reach, self.terrain, self._rise)
        if not cands:
            raise ValueError("no candidate touchdown times")
        best = self._refined(request, cands)
        planned = request.planned
        return StepChoice(
            footstep=planned.moved_to(
                best.foot_world,
                self.terrain.height_at(best.foot_world, planned.heading_rad, planned.height_m),
            ),
            threshold_world=best.threshold_world,
            remaining_s=best.remaining_s,
            adjusted=best.deviation_m > adjusted_tolerance_m(self._reach),
        )

    def _refined(self, request: StepRequest, cands: list[StepCandidate]) -> StepCandidate:
        """The cheapest candidate, its time refined between its neighbours.

        The candidate times are a fixed grid in the swing's time, so the cheapest of them
        jumps from one grid time to the next as the CP moves: the threshold and the footstep
        would jump with it, a sawtooth the swing foot has to chase. The vertex of the
        parabola through the best cost and its neighbours' makes the choice continuous
        (kept only if it is indeed cheaper).
        """
        i = min(range(len(cands)), key=lambda k: cands[k].cost)
        best = cands[i]
        if i == 0 or i == len(cands) - 1:
            return best
        (r0, c0), (r1, c1), (r2, c2) = (
            (cands[k].remaining_s, cands[k].cost) for k in (i - 1, i, i + 1)
        )
        r = parabola_vertex(r0, c0, r1, c1, r2, c2)
        if r is None:
            return best
        refined = step_candidates(
            replace(request, remaining_s=(r,)), self._reach, self.terrain, self._rise
        )
        return refined[0] if refined[0].cost < best.cost else best


def parabola_vertex(
    x0: float, y0: float, x1: float, y1: float, x2: float, y2: float
) -> float | None:
    """Abscissa of the minimum of the parabola through three points with ``x0 < x1 < x2``
    and ``y1`` the least, inside ``[x0, x2]``; ``None`` if the points are collinear."""
    d0, d2 = x1 - x0, x2 - x1
    num = d0 * d0 * (y1 - y2) - d2 * d2 * (y1 - y0)
    den = d0 * (y1 - y2) + d2 * (y1 - y0)
    if not (den < 0.0) or not math.isfinite(num / den):
        return None
    return min(max(x1 - 0.5 * num / den, x0), x2)
