"""The step chooser's interface: what it is asked at a tick (a request: the CP ray, the
stance foot, the pattern's next footsteps, the touchdown times the timing rule allows),
what it answers (a footstep, its threshold, when it lands), and the terrain it must keep
off. The analytic chooser (:mod:`mpc.stepping.analytic`) and the footstep MPC
(:mod:`mpc.stepping.mpc_chooser`) answer it."""

from __future__ import annotations

import math
from abc import ABC, abstractmethod
from collections.abc import Sequence
from dataclasses import dataclass, field

from mpc.config.schema import ReachConfig
from mpc.geometry.frames import Vec2
from mpc.geometry.keepout import KeepOut, push_out
from mpc.geometry.leg_reach import LegReach
from mpc.geometry.polygon import ConvexPolygon
from mpc.geometry.regions import FrameBox, clip_to_reach, reach_polygon_world
from mpc.geometry.swing_reach import SwingReach
from mpc.lipm.estimator import CpRay
from mpc.pattern.footstep import Footstep
from mpc.terrain.foothold import Foothold, block_keepouts, foothold_under
from mpc.terrain.sequence import GROUND_HEIGHT_M

# A footstep moved from the pattern by more than this fraction of the forward reach counts
# as adjusted: a step adjustment, not the few centimetres an optimiser moves a step on a
# multibody robot every step (measured: up to 3.4 cm on the biped, 1.4 cm on the
# quadruped; pushed steps 5-12 cm). [-]
ADJUSTED_REACH_FRACTION = 0.1
# Footholds whose usable region lies within this of a footstep are its candidates (a
# step's worth: beyond it the reach range excludes them). [m]
NEAR_FOOTHOLD_M = 0.6


def adjusted_tolerance_m(reach: ReachConfig) -> float:
    """How far from the pattern a footstep counts as adjusted [m]."""
    return ADJUSTED_REACH_FRACTION * reach.forward_m


# Read-only by convention, not frozen: built every tick, and a frozen dataclass's
# __init__ takes about 6x as long (1.1 vs 0.17 us measured).
@dataclass(slots=True)
class StepChoice:
    """The chosen next footstep, its threshold and when it lands."""

    footstep: Footstep  # where the swing foot goes
    threshold_world: Vec2  # CP position at touchdown [m]
    remaining_s: float  # from now to contact [s]
    adjusted: bool  # moved from the pattern beyond adjusted_tolerance_m
    cop_world: Vec2 | None = None  # CoP for the stance foot until touchdown (None: caller's law)
    fallback: bool = False  # an optimising chooser failed and the analytic choice stands


# Read-only by convention, not frozen (as StepChoice).
@dataclass(slots=True)
class StepRequest:
    """What a step chooser needs at a tick."""

    ray: CpRay  # current CP trajectory
    w: float  # [1/s]
    stance: Footstep
    planned: Footstep  # the pattern's next footstep
    b_start_world: Vec2  # threshold minus the next CoP in the pattern [m]
    remaining_s: Sequence[float]  # candidate times to contact [s]
    nominal_remaining_s: float  # time to the nominal touchdown [s]
    plan: Sequence[Footstep] = ()  # the pattern's next footsteps, ``planned`` first
    b_world: Sequence[Vec2] = ()  # per planned footstep: its threshold minus its CoP [m]
    swing: SwingReach | None = None  # where the swing foot can get to (None: anywhere)
    leg: LegReach | None = None  # where the new stance leg can hold the CoM (None: anywhere)


@dataclass(frozen=True)
class Terrain:
    """Keep-out patches, footholds and the sole's half-sizes [m] (to keep the whole sole
    off a patch, or on a foothold). Footholds without ``ground``: every footstep must lie
    on one; with ``ground``: they are blocks on a floor at ``GROUND_HEIGHT_M``, and a
    footstep lies wholly on one or wholly on the floor, never over a block's edge."""

    keepouts: tuple[KeepOut, ...] = ()
    half_length_m: float = 0.0
    half_width_m: float = 0.0
    footholds: tuple[Foothold, ...] = ()
    ground: bool = False
    _cache: dict = field(default_factory=dict, compare=False, repr=False)

    def blocks(self, footstep: Footstep) -> bool:
        pos, heading = footstep.pos_world, footstep.heading_rad
        hl, hw = self.half_length_m, self.half_width_m
        off_footholds = (
            self.footholds and foothold_under(self.footholds, pos, heading, hl, hw) is None
        )
        if off_footholds and (not self.ground or self.over_a_block(pos, heading)):
            return True
        return any(k.blocks(pos, heading, hl, hw) for k in self.keepouts)

    def height_at(self, pos_world: Vec2, heading_rad: float, default_m: float) -> float:
        """The height of the foothold a sole centred at ``pos_world`` stands on; off the
        footholds the floor's with ground, else ``default_m`` (also without footholds)
        [m]."""
        if not self.footholds:
            return default_m
        hold = foothold_under(
            self.footholds, pos_world, heading_rad, self.half_length_m, self.half_width_m
        )
        if hold is not None:
            return hold.height_m
        return GROUND_HEIGHT_M if self.ground else default_m

    @property
    def block_keepouts(self) -> tuple[KeepOut, ...]:
        """The footholds as patches a footstep on the floor keeps off (built once)."""
        cached = self._cache.get("block_keepouts")
        if cached is None:
            cached = self._cache["block_keepouts"] = block_keepouts(self.footholds)
        return cached

    def _near_a_block(self, pos_world: Vec2) -> bool:
        """Whether a sole centred at ``pos_world``, of any heading, may touch a block (a
        cheap bound: within the sole's half-diagonal of a block's bounding disc)."""
        radius = math.hypot(self.half_length_m, self.half_width_m)
        return any(f.distance_lower_bound_m(pos_world) < radius for f in self.footholds)

    def over_a_block(self, pos_world: Vec2, heading_rad: float) -> bool:
        """Whether a sole centred at ``pos_world`` would touch a foothold's block."""
        hl, hw = self.half_length_m, self.half_width_m
        return any(k.blocks(pos_world, heading_rad, hl, hw) for k in self.block_keepouts)

    def near_footholds(
        self, pos_world: Vec2, heading_rad: float, radius_m: float = NEAR_FOOTHOLD_M
    ) -> list[Foothold]:
        """Footholds within ``radius_m`` of a sole centre at ``pos_world``, nearest first."""
        hl, hw = self.half_length_m, self.half_width_m
        dist = [
            (f.distance_m(pos_world, heading_rad, hl, hw), f.index, f)
            for f in self.footholds
            if f.distance_lower_bound_m(pos_world) <= radius_m
        ]
        return [f for d, _, f in sorted(dist, key=lambda t: t[:2]) if d <= radius_m]

    def within_reach(
        self,
        footholds: list[Foothold],
        heading_rad: float,
        reach: ReachConfig,
        stance: Footstep,
    ) -> list[Foothold]:
        """Those of ``footholds`` whose usable region (a sole of this heading) meets the
        reach range of ``stance``: only they can hold a reachable footstep (order kept)."""
        box = reach_polygon_world(reach, stance)
        hl, hw = self.half_length_m, self.half_width_m
        return [
            f
            for f in footholds
            if (inner := f.inner(heading_rad, hl, hw)) is not None and inner.overlaps(box)
        ]

    def _near_stance(
        self, stance: Footstep, heading_rad: float, reach: ReachConfig
    ) -> tuple[list[tuple[Foothold, ConvexPolygon]], list[Foothold]]:
        """Footholds within the reach range's extent of the stance foot, split into those
        whose usable region meets the reach range, each with that intersection (where a
        sole of this heading may be centred on it within reach), and the rest. Cached for
        the last stance: the analytic chooser asks once per candidate time."""
        key = (stance.pos_world, stance.heading_rad, stance.side, heading_rad, reach)
        cached = self._cache.get("near_stance")
        if cached is None or cached[0] != key:
            radius = math.hypot(max(reach.forward_m, reach.backward_m), reach.lateral_max_m)
            near = self.near_footholds(stance.pos_world, heading_rad, radius)
            box = reach_polygon_world(reach, stance)
            hl, hw = self.half_length_m, self.half_width_m
            usable: list[tuple[Foothold, ConvexPolygon]] = []
            rest: list[Foothold] = []
            for f in near:
                inner = f.inner(heading_rad, hl, hw)
                both = None if inner is None else inner.intersection(box)
                if both is None:
                    rest.append(f)
                else:
                    usable.append((f, both))
            cached = (key, (usable, rest))
            self._cache["near_stance"] = cached
        return cached[1]

    def free(
        self, foot: Vec2, heading_rad: float, reach: ReachConfig, stance: Footstep
    ) -> tuple[Vec2, bool]:
        """A reachable foot position off every patch near ``foot`` (on a foothold, where
        there are footholds); False if none found."""
        if self.footholds:
            if self.ground and not self._near_a_block(foot):
                return foot, True  # on the floor, clear of every block
            on, on_ok = self._on_foothold(foot, heading_rad, reach, stance)
            if not self.ground:
                return on, on_ok
            # Blocks on the floor: the nearer of a point on a block and one on the floor.
            off, off_ok = self._off(self.block_keepouts, foot, heading_rad, reach, stance)
            if on_ok and (not off_ok or _dist2(on, foot) < _dist2(off, foot)):
                return on, True
            return off, off_ok
        if not self.keepouts:
            return foot, True
        return self._off(self.keepouts, foot, heading_rad, reach, stance)

    def _off(
        self,
        keepouts: tuple[KeepOut, ...],
        foot: Vec2,
        heading_rad: float,
        reach: ReachConfig,
        stance: Footstep,
    ) -> tuple[Vec2, bool]:
        """``foot`` pushed off the patches near it and back into reach; False if it still
        touches one."""
        hl, hw = self.half_length_m, self.half_width_m
        out, moved = push_out(list(keepouts), foot, heading_rad, hl, hw)
        if moved:
            out, _ = clip_to_reach(reach, stance, out)
        return out, not any(k.blocks(out, heading_rad, hl, hw) for k in keepouts)

    def _on_foothold(
        self, foot: Vec2, heading_rad: float, reach: ReachConfig, stance: Footstep
    ) -> tuple[Vec2, bool]:
        """The point nearest ``foot`` where a sole lies on a foothold within the stance
        foot's reach (the nearest point of each foothold's usable region cut by the reach
        range, a convex polygon); if no foothold meets the reach range, the nearest point
        of any nearby foothold, clipped to reach, and False."""
        usable, rest = self._near_stance(stance, heading_rad, reach)
        best, best_d2 = None, math.inf
        for _, region in usable:
            q = region.closest_point(foot)
            d2 = (q[0] - foot[0]) ** 2 + (q[1] - foot[1]) ** 2
            if d2 < best_d2:
                best, best_d2 = q, d2
        if best is not None:
            return best, True
        hl, hw = self.half_length_m, self.half_width_m
        nearest, nearest_d = None, math.inf
        for f in rest:
            inner = f.inner(heading_rad, hl, hw)
            if inner is None:
                continue
            q = inner.closest_point(foot)
            d = math.hypot(q[0] - foot[0], q[1] - foot[1])
            if d < nearest_d:
                nearest, nearest_d = q, d
        if nearest is not None:
            return clip_to_reach(reach, stance, nearest)[0], False
        return foot, False


NO_TERRAIN = Terrain()


def _dist2(a: Vec2, b: Vec2) -> float:
    return (a[0] - b[0]) ** 2 + (a[1] - b[1]) ** 2


def reachable_footstep(
    reach: FrameBox, request: StepRequest, foot_world: Vec2, remaining_s: float
) -> Vec2:
    """``foot_world`` moved where the swing foot can still get to in ``remaining_s`` and
    within the new stance leg's reach of the CoM then (if the request says), then into the
    reach range ``reach`` (:func:`reach_box` of the request's stance foot): the hard
    limit, so last."""
    if request.swing is not None:
        foot_world = request.swing.clip(foot_world, remaining_s)
    if request.leg is not None:
        foot_world = request.leg.clip(foot_world, remaining_s)
    return reach.clip(foot_world)[0]


class StepChooser(ABC):
    """Chooses the next footstep and its threshold.

    ``every_tick``: run at every tick, also when the CP follows its target trajectory
    (an optimiser that also sets the CoP); otherwise only on a disturbance.
    """

    every_tick: bool = False

    @abstractmethod
    def choose(self, request: StepRequest) -> StepChoice: ...

    def blocked(self, footstep: Footstep) -> bool:
        """Whether the terrain forbids this footstep (then the pattern's cannot be kept)."""
        return False

    def start_tick(self) -> None:  # noqa: B027  an optional hook: most choosers have no budget
        """A control tick begins (a chooser with a time budget starts its clock)."""

    @property
    def deadline_hits(self) -> int:
        """Ticks whose search the time budget cut short."""
        return 0


@dataclass(frozen=True, slots=True)
class DisturbedTick:
    """A tick whose step was adjusted or pushed: the chooser's question and answer."""

    t_s: float
    step_index: int
    request: StepRequest
    choice: StepChoice
    elapsed_s: float  # since lift-off [s]
    nominal_s: float  # nominal swing [s]
