"""The LIPM simulator's swing foot over terrain.

The point-mass simulator has no leg, so on footholds it moves a sole along the swing
trajectory a multibody robot's swing controller tracks (:mod:`mpc.wbc.swing`, aimed as
the MuJoCo backend aims it: landing at the target's top, clearance counted from the
highest block on the way), and checks it against the blocks every control tick: a sole
over a block and below its top has run into it, a trip (a fall).
"""

from __future__ import annotations

import math

import numpy as np

from mpc.geometry.frames import Vec2, wrap_angle
from mpc.geometry.polygon import ConvexPolygon
from mpc.pattern.footstep import Footstep
from mpc.terrain.foothold import PASS_OVER_M, Foothold, highest_top_along
from mpc.wbc.swing import SwingSettings, SwingTrajectory

# A sole this little below a block's top is on it, not in it (the reference arrives at a
# landing with a small downward speed; rounding). [m]
BLOCK_CLEARANCE_TOLERANCE_M = 1e-3


def block_hit(
    footholds: tuple[Foothold, ...] | list[Foothold],
    sole_world: ConvexPolygon,
    sole_z_m: float,
    tol_m: float = BLOCK_CLEARANCE_TOLERANCE_M,
) -> Foothold | None:
    """The highest block whose top is more than ``tol_m`` above the sole's height
    ``sole_z_m`` [m, world] and which the sole ``sole_world`` overlaps by more than
    ``PASS_OVER_M`` (a toe that stops at a riser's face is not in it), or None."""
    cx, cy = sole_world.centroid()
    extent = max(math.hypot(v[0] - cx, v[1] - cy) for v in sole_world.vertices)
    if sole_world.is_degenerate:  # a point foot
        inner: ConvexPolygon | None = sole_world
    else:
        inner = sole_world.shrunk([PASS_OVER_M] * len(sole_world.vertices))
    if inner is None:
        return None
    hit = None
    for f in footholds:
        if f.height_m <= sole_z_m + tol_m or f.distance_lower_bound_m((cx, cy)) > extent:
            continue
        if inner.overlaps(f.polygon) and (hit is None or f.height_m > hit.height_m):
            hit = f
    return hit


class SwingClearance:
    """One swing sole at a time: lifted off, aimed at the controller's target, put down,
    and checked against the blocks."""

    def __init__(
        self,
        footholds: tuple[Foothold, ...],
        half_length_m: float,
        half_width_m: float,
        settings: SwingSettings,
    ) -> None:
        self._footholds = footholds
        self._sole = ConvexPolygon.rectangle(
            -half_length_m, half_length_m, -half_width_m, half_width_m
        )
        self._half = (half_length_m, half_width_m)
        self._settings = settings
        # The highest top: a sole above it cannot be in any block (the check's fast path).
        self._highest_top_m = max((f.height_m for f in footholds), default=-math.inf)
        self._swing: SwingTrajectory | None = None
        self._start: Footstep | None = None
        self._target: Footstep | None = None
        self.checks = 0  # ticks the sole was checked

    def lift_off(self, t_s: float, foot: Footstep, nominal_s: float) -> None:
        """The sole leaves ``foot`` (on its block's top) at ``t_s`` [s]."""
        x, y = foot.pos_world
        self._swing = SwingTrajectory(
            t_s, np.array([x, y, foot.height_m]), nominal_s, self._settings
        )
        self._start = foot
        self._target = None
        self._top_key: tuple[float, float] | None = None
        self._top_m: float | None = None

    def aim(self, t_s: float, target: Footstep) -> None:
        """Toward ``target`` (re-planned only when it moves)."""
        if self._swing is None or self._start is None:
            return
        if self._target is not None and self._target.pos_world == target.pos_world:
            return
        self._target = target
        # The highest block on the way, recomputed when the target moves by a millimetre
        # (the MPC moves it by micrometres every tick), as the MuJoCo backend does.
        key = (round(target.pos_world[0], 3), round(target.pos_world[1], 3))
        if self._top_key != key:
            hl, hw = self._half
            self._top_key = key
            self._top_m = highest_top_along(
                self._footholds,
                self._start.pos_world,
                self._start.heading_rad,
                target.pos_world,
                target.heading_rad,
                hl,
                hw,
            )
        self._swing.set_target(t_s, np.array(target.pos_world), target.height_m, self._top_m)

    def touch_down(self, t_s: float, contact_in_s: float) -> None:
        """Contact is due ``contact_in_s`` [s] from ``t_s``: the sole starts down."""
        if self._swing is not None:
            self._swing.touch_down(t_s, contact_in_s)

    def landed(self) -> None:
        self._swing = None

    def check(self, t_s: float) -> str | None:
        """Why the sole, where its trajectory has it at ``t_s`` [s], is inside a block
        (None: clear, or no swing)."""
        if self._swing is None or self._start is None:
            return None
        self.checks += 1
        pos, _, _ = self._swing.reference(t_s)
        if float(pos[2]) + BLOCK_CLEARANCE_TOLERANCE_M >= self._highest_top_m:
            return None  # above every block
        heading = self._heading_at((float(pos[0]), float(pos[1])))
        sole = self._sole.transformed((float(pos[0]), float(pos[1])), heading)
        hit = block_hit(self._footholds, sole, float(pos[2]))
        if hit is None:
            return None
        return (
            f"the swing sole ran into {hit.name or 'a foothold'} (top {hit.height_m:.3f} m) "
            f"at ({pos[0]:.3f}, {pos[1]:.3f}, {pos[2]:.3f}) m, t={t_s:.3f} s"
        )

    def _heading_at(self, pos_world: Vec2) -> float:
        """The sole's yaw [rad]: turned from lift-off to target in proportion to the way
        covered."""
        start = self._start
        assert start is not None
        target = self._target
        if target is None:
            return start.heading_rad
        (ax, ay), (bx, by) = start.pos_world, target.pos_world
        way = math.hypot(bx - ax, by - ay)
        done = math.hypot(pos_world[0] - ax, pos_world[1] - ay)
        covered = 1.0 if way <= 0.0 else min(done / way, 1.0)
        return start.heading_rad + covered * wrap_angle(target.heading_rad - start.heading_rad)
