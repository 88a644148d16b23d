"""Terrain in a scenario: footholds the feet may stand on, and a generator of stepping
stones (world frame, [m]).

A foothold is a block with a flat top: a convex polygon of at most
:data:`MAX_FOOTHOLD_VERTICES` corners at a height. With ``ground: false`` there is nothing
between the footholds: every footstep must lie, sole and all, inside one of them, and a
foot that lands off them is a fall. The checks that involve the robot or the gait (a sole
too large for a stone, a start pose off the footholds) are the scenario's
(:meth:`mpc.config.schema.Scenario.validate`).
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass, field

from mpc.config.ranges import REQUIRED, bounded, bounded_items, check_ranges
from mpc.errors import ConfigError

# A foothold's corners: the footstep MPC holds a footstep inside one with a row per edge,
# and it has this many rows per footstep (mpc.stepping.footstep_mpc.FREE_HALFSPACES).
MAX_FOOTHOLD_VERTICES = 6
# Largest stone count a generator makes (a long course, not a runaway list).
MAX_STONES = 200


def _require(cond: bool, field_name: str, reason: str, also: tuple[str, ...] = ()) -> None:
    if not cond:
        raise ConfigError(reason, field=field_name, also=also)


def _check_range_pair(values: list[float], name: str) -> None:
    _require(
        len(values) == 2 and values[0] <= values[1],
        name,
        f"must be a range [low, high] with low <= high, got {values}",
    )


def check_convex_vertices(vertices: list[list[float]], max_count: int, what: str) -> None:
    """``vertices`` (field ``vertices``): 3 to ``max_count`` corners ``[x, y]`` of a convex
    polygon with area, none repeated, collinear or inside."""
    _require(
        3 <= len(vertices) <= max_count and all(len(v) == 2 for v in vertices),
        "vertices",
        f"must be 3 to {max_count} points [x, y] in metres, got {vertices}",
    )
    from mpc.geometry.polygon import convex_hull

    hull = convex_hull((v[0], v[1]) for v in vertices)
    _require(
        len(hull) == len(vertices),
        "vertices",
        "must be the corners of a convex polygon with area (no repeated, collinear or "
        f"inner points); split a concave {what} into convex ones",
    )


@dataclass
class FootholdConfig:
    """A block with a flat top the feet may stand on."""

    vertices: list[list[float]] = bounded_items(-1e4, 1e4, default=REQUIRED)  # convex, world [m]
    height_m: float = bounded(0.0, -2.0, 2.0)  # top above the ground [m]
    name: str = ""

    def validate(self) -> None:
        check_ranges(self)
        check_convex_vertices(self.vertices, MAX_FOOTHOLD_VERTICES, "foothold")


@dataclass
class SteppingStonesConfig:
    """Stepping stones along +x in two files, one per foot (stone 0 in the file of the
    first swing foot, then alternating), between a start pad under the standing robot and
    an end pad. Each stone's length and the gap before it (to the previous stone of its
    file) are drawn uniformly from their ranges with ``seed``; the first stone of each file
    lies the least gap after the pad (the first steps start from standing). Each stone's
    top is drawn from ``height_m`` with the same seed, in a stream of its own (a layout
    keeps its stones when heights are added)."""

    count: int = bounded(12, 1, MAX_STONES)  # stones between the pads
    length_m: list[float] = bounded_items(0.05, 2.0, default=lambda: [0.25, 0.35])  # along x
    width_m: float = bounded(0.16, 0.02, 2.0)  # across the path [m]
    gap_m: list[float] = bounded_items(0.0, 2.0, default=lambda: [0.10, 0.25])  # in a file [m]
    # Each stone's top drawn from this range (the pads stay at 0) [m]
    height_m: list[float] = bounded_items(-0.5, 0.5, default=lambda: [0.0, 0.0])
    file_offset_m: float = bounded(0.10, 0.0, 1.0)  # each file's centre from the path's [m]
    lateral_jitter_m: float = bounded(0.0, 0.0, 0.5)  # stones' centres moved up to this [m]
    start_pad_end_m: float = bounded(0.15, 0.0, 10.0)  # x where the start pad ends [m]
    pad_length_m: float = bounded(0.6, 0.1, 20.0)  # the start and end pads' length [m]
    seed: int = bounded(0, 0, 2**32 - 1)  # draws the lengths, gaps and jitter

    def validate(self) -> None:
        check_ranges(self)
        _check_range_pair(self.length_m, "length_m")
        _check_range_pair(self.gap_m, "gap_m")
        _check_range_pair(self.height_m, "height_m")
        _require(
            2.0 * self.file_offset_m >= self.width_m + 2.0 * self.lateral_jitter_m,
            "file_offset_m",
            f"the two files overlap: 2 x file_offset_m ({2.0 * self.file_offset_m:g} m) must "
            f"be at least width_m + 2 x lateral_jitter_m "
            f"({self.width_m + 2.0 * self.lateral_jitter_m:g} m)",
            also=("width_m", "lateral_jitter_m"),
        )


@dataclass
class StairsConfig:
    """A straight flight along +x: an approach under the standing robot at height 0, then
    ``count`` risers of ``rise_m`` each (negative: down), the treads between them
    ``run_m`` deep, and a landing on top of the last riser."""

    count: int = bounded(6, 1, 50)  # risers
    rise_m: float = bounded(0.10, -0.5, 0.5)  # each step's height change (< 0: down) [m]
    run_m: float = bounded(0.30, 0.05, 2.0)  # tread depth along x [m]
    width_m: float = bounded(0.8, 0.1, 10.0)  # across the path [m]
    start_x_m: float = bounded(0.25, 0.0, 10.0)  # x of the first riser [m]
    approach_m: float = bounded(0.8, 0.1, 20.0)  # the approach's length before it [m]
    landing_m: float = bounded(1.2, 0.1, 20.0)  # the landing's length [m]

    def validate(self) -> None:
        check_ranges(self)
        _require(self.rise_m != 0.0, "rise_m", "must not be 0 (a flight with no rise)")


@dataclass
class TerrainConfig:
    """Where the feet may stand: explicit footholds, generated stones, and whether there
    is ground between them."""

    footholds: list[FootholdConfig] = field(default_factory=list)
    stepping_stones: SteppingStonesConfig | None = None
    stairs: StairsConfig | None = None
    # A floor at height 0 around the footholds (then blocks standing on it: the pads and
    # a flight's approach are the floor itself); false: a foot off every foothold is a fall
    ground: bool = True

    @property
    def has_footholds(self) -> bool:
        return bool(self.footholds) or self.stepping_stones is not None or self.stairs is not None

    def validate(self) -> None:
        for i, foothold in enumerate(self.footholds):
            try:
                foothold.validate()
            except ConfigError as err:
                raise err.with_context(field_prefix=f"footholds[{i}]") from None
        for name in ("stepping_stones", "stairs"):
            part = getattr(self, name)
            if part is None:
                continue
            try:
                part.validate()
            except ConfigError as err:
                raise err.with_context(field_prefix=name) from None
        _require(
            self.stepping_stones is None or self.stairs is None,
            "stairs",
            "one generated course per scenario: stepping_stones or stairs, not both (add "
            "more as explicit footholds)",
            also=("stepping_stones",),
        )
        _require(
            isinstance(self.ground, bool),
            "ground",
            f"must be true or false, got {self.ground!r}",
        )
        _require(
            self.ground or self.has_footholds,
            "ground",
            "ground: false needs footholds, stepping_stones or stairs to stand on",
            also=("footholds", "stepping_stones", "stairs"),
        )
        if self.ground and self.has_footholds:
            self._validate_blocks_on_ground()

    def _validate_blocks_on_ground(self) -> None:
        """With ground the footholds are blocks standing on it: their tops above it."""
        why = (
            "with ground: true the footholds are blocks standing on the ground, so {what} "
            "must be above it (> 0 m); give ground: false for a course at or below the ground"
        )
        for i, foothold in enumerate(self.footholds):
            _require(
                foothold.height_m > 0.0,
                f"footholds[{i}].height_m",
                why.format(what=f"its top ({foothold.height_m:g} m)"),
                also=("ground",),
            )
        if self.stairs is not None:
            _require(
                self.stairs.rise_m > 0.0,
                "stairs.rise_m",
                why.format(what=f"the treads ({self.stairs.rise_m:g} m a step)"),
                also=("ground",),
            )
        if self.stepping_stones is not None:
            _require(
                self.stepping_stones.height_m[0] > 0.0,
                "stepping_stones.height_m",
                why.format(what=f"the stones' tops ({self.stepping_stones.height_m} m)"),
                also=("ground",),
            )


def validate_terrain_fits(
    terrain: TerrainConfig,
    *,
    half_length_m: float,
    half_width_m: float,
    leg_length_m: float,
    com_height_m: float,
    forward_reach_m: float,
    reach_extent_m: float,
    start_feet_world: list[tuple[float, float]],
    first_swing: str,
    running: bool,
    has_obstacles: bool,
) -> None:
    """The checks of a terrain that involve the robot, its start and the simulator
    (fields named from the scenario's root)."""
    if not terrain.has_footholds:
        return
    from mpc.terrain.layout import footholds_of

    _require(not running, "terrain", "a run (gait.flight_s > 0) needs flat ground")
    _require(
        not has_obstacles,
        "obstacles",
        "keep-out patches and footholds do not mix: with footholds give the shapes the "
        "feet may stand on (with ground: true, the blocks on it)",
        also=("terrain",),
    )
    footholds = footholds_of(terrain, first_swing)  # type: ignore[arg-type]
    names = {f.index: _field_of(terrain, f.index) for f in footholds}
    for f in footholds:
        _require(
            f.inner(0.0, half_length_m, half_width_m) is not None,
            names[f.index],
            f"{f.name} is too small for the sole ({2 * half_length_m:g} x "
            f"{2 * half_width_m:g} m, robot.foot_length_m x foot_width_m)",
            also=("robot.foot_length_m", "robot.foot_width_m"),
        )
        for g in footholds[f.index + 1 :]:
            _require(
                not f.polygon.overlaps(g.polygon),
                names[g.index],
                f"{g.name} overlaps {f.name} ({names[f.index]}); footholds must not overlap",
            )
    if terrain.stairs is not None:
        _validate_stairs_reach(terrain.stairs, leg_length_m, com_height_m, forward_reach_m)
    if terrain.ground:
        _validate_blocks_reach(footholds, names, leg_length_m, com_height_m)
    else:
        _validate_steps_reach(
            footholds, names, half_length_m, half_width_m, reach_extent_m, leg_length_m,
            com_height_m,
        )  # fmt: skip
    for pos in start_feet_world:
        if terrain.ground:
            _validate_start_off_edges(pos, footholds, names, half_length_m, half_width_m)
            continue
        _require(
            any(f.holds(pos, 0.0, half_length_m, half_width_m) for f in footholds),
            "terrain",
            f"the robot starts with a foot at ({pos[0]:g}, {pos[1]:g}) m that no foothold "
            "holds (it stands at the origin facing +x, feet half gait.step_width_m to the "
            "sides); put a foothold under both feet",
            also=("gait.step_width_m",),
        )


def _validate_blocks_reach(footholds, names, leg_length_m, com_height_m) -> None:
    """Blocks on the ground: the leg spans each one's height from the ground."""
    for f in footholds:
        _require(
            com_height_m + f.height_m < leg_length_m,
            names[f.index],
            f"{f.name} stands {f.height_m:g} m above the ground, beyond the robot's reach: "
            f"the CoM {com_height_m:g} m above the stance foot plus that must be less than "
            f"the leg's length {leg_length_m:g} m",
            also=("robot.com_height_m", "robot.leg_length_m"),
        )


def _validate_start_off_edges(pos, footholds, names, half_length_m, half_width_m) -> None:
    """With ground, a standing foot is wholly on a block or wholly on the floor."""
    from mpc.geometry.polygon import ConvexPolygon

    sole = ConvexPolygon.rectangle(-half_length_m, half_length_m, -half_width_m, half_width_m)
    sole = sole.transformed(pos, 0.0)
    for f in footholds:
        _require(
            f.holds(pos, 0.0, half_length_m, half_width_m) or not sole.overlaps(f.polygon),
            names[f.index],
            f"the robot starts with a foot at ({pos[0]:g}, {pos[1]:g}) m on the edge of "
            f"{f.name} (it stands at the origin facing +x, feet half gait.step_width_m to "
            "the sides); move the block or the feet",
            also=("gait.step_width_m",),
        )


def _validate_steps_reach(
    footholds, names, half_length_m, half_width_m, extent_m, leg_length_m, com_height_m
) -> None:
    """Each foothold within a step of the one before it in walking order: the leg spans
    the height change, and the nearest points of their usable regions are no farther apart
    than the reach range's extent, shortened by that change (docs/math.md, "Steps up and
    down")."""
    from mpc.geometry.polygon import polygon_distance_m
    from mpc.geometry.rise_reach import horizontal_reach_scale

    for prev, nxt in itertools.pairwise(footholds):
        rise = nxt.height_m - prev.height_m
        _require(
            com_height_m + abs(rise) < leg_length_m,
            names[nxt.index],
            f"{nxt.name} is {rise:+.3f} m from {prev.name} in height, beyond the robot's "
            f"reach: the CoM {com_height_m:g} m above the stance foot plus the height change "
            f"must be less than the leg's length {leg_length_m:g} m",
            also=("robot.com_height_m", "robot.leg_length_m"),
        )
        a = prev.inner(0.0, half_length_m, half_width_m)
        b = nxt.inner(0.0, half_length_m, half_width_m)
        if a is None or b is None:
            continue  # too small: reported on its own
        gap = polygon_distance_m(a, b)
        reach = extent_m * horizontal_reach_scale(rise, leg_length_m, com_height_m)
        _require(
            gap <= reach,
            names[nxt.index],
            f"{nxt.name} is {gap:.3f} m from {prev.name} (sole centre to sole centre at the "
            f"nearest), beyond a step's reach {reach:.3f} m (robot.reach, shortened by the "
            f"height change {rise:+.3f} m); footholds in walking order must each be within a "
            "step of the one before",
            also=("robot.reach",),
        )


def _validate_stairs_reach(
    stairs: StairsConfig, leg_length_m: float, com_height_m: float, forward_reach_m: float
) -> None:
    """A step per tread: the leg must span the rise, and reach a tread's depth with it."""
    from mpc.geometry.rise_reach import horizontal_reach_scale

    rise = abs(stairs.rise_m)
    _require(
        com_height_m + rise < leg_length_m,
        "terrain.stairs.rise_m",
        f"a rise of {rise:g} m is beyond the robot's reach: the CoM {com_height_m:g} m above "
        f"the stance foot plus the rise must be less than the leg's length {leg_length_m:g} m",
        also=("robot.com_height_m", "robot.leg_length_m"),
    )
    reach = forward_reach_m * horizontal_reach_scale(rise, leg_length_m, com_height_m)
    _require(
        stairs.run_m <= reach,
        "terrain.stairs.run_m",
        f"a tread {stairs.run_m:g} m deep is beyond the reach of a step that rises "
        f"{rise:g} m: {reach:.3f} m (robot.reach.forward_m {forward_reach_m:g} m, shortened "
        "by the rise: docs/math.md, Steps up and down); use shallower treads, a lower CoM "
        "or a longer leg",
        also=("terrain.stairs.rise_m", "robot.reach.forward_m", "robot.com_height_m"),
    )


def _field_of(terrain: TerrainConfig, index: int) -> str:
    """The scenario field that gave the foothold of this walking-order index."""
    if index < len(terrain.footholds):
        return f"terrain.footholds[{index}]"
    return "terrain.stepping_stones" if terrain.stepping_stones is not None else "terrain.stairs"
