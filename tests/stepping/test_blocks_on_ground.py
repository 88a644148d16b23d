"""Blocks standing on the floor (``ground: true`` with footholds, issue 14): every
footstep wholly on a block at its top or wholly on the floor, never over an edge; the
pattern, both step choosers and the LIPM simulator agree on it."""

import copy
import math

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from mpc.config.loader import load_scenario
from mpc.config.schema import ReachConfig
from mpc.config.terrain import FootholdConfig
from mpc.geometry.polygon import ConvexPolygon
from mpc.geometry.regions import clip_to_reach
from mpc.pattern.footstep import Footstep
from mpc.run.runner import run_scenario
from mpc.stepping.choice import Terrain
from mpc.terrain.foothold import Foothold
from mpc.terrain.sequence import PATTERN_MARGIN_M, FootholdSequence
from tests.helpers import assert_every_footstep_on_a_block_or_the_floor

HALF_L, HALF_W = 0.11, 0.05


@pytest.mark.parametrize("chooser", ["mpc", "analytic"])
def test_the_biped_walks_over_the_blocks(chooser):
    sc = load_scenario("blocks", [f"controller.step_chooser={chooser}"])
    result = run_scenario(sc)
    assert not result.fell, result.fall_reason
    on = assert_every_footstep_on_a_block_or_the_floor(sc, result)
    names = {f.name for f in on if f is not None}
    assert names == {"low box", "step", "left block"}  # onto every block
    assert None in on  # and on the floor between them
    if chooser == "mpc":
        assert result.extra["fallbacks"] == 0


def _blocks(specs) -> tuple[Foothold, ...]:
    return tuple(
        Foothold(ConvexPolygon.rectangle(x, x + length, y, y + width), h, f"b{i}", i)
        for i, (x, y, length, width, h) in enumerate(specs)
    )


BLOCKS = st.lists(
    st.tuples(
        st.floats(-0.6, 1.2), st.floats(-0.6, 0.6), st.floats(0.25, 0.6), st.floats(0.15, 0.6),
        st.floats(0.02, 0.1),
    ),
    min_size=1,
    max_size=5,
)  # fmt: skip


def _clear_of_every_block(holds, pos, heading, margin_m=0.0) -> bool:
    sole = ConvexPolygon.rectangle(
        -HALF_L - margin_m, HALF_L + margin_m, -HALF_W - margin_m, HALF_W + margin_m
    ).transformed(pos, heading)
    return not any(sole.overlaps(f.polygon) for f in holds)


@settings(max_examples=200, deadline=None)
@given(BLOCKS, st.tuples(st.floats(-0.5, 1.0), st.floats(-0.6, 0.6)), st.floats(-0.6, 0.6))
def test_the_pattern_puts_a_footstep_on_a_block_or_clear_of_every_block(specs, pos, heading):
    holds = _blocks(specs)
    sequence = FootholdSequence(holds, HALF_L, HALF_W, ground=True)
    nominal = Footstep(pos, heading, "left")
    block = sequence.next_for(None, nominal)
    placed = sequence.place(nominal, block)
    if block is None:
        assert placed.height_m == 0.0
        # Pushed off the blocks near it (push-out moves off each in turn; two blocks
        # closer than a sole may leave it on another one's edge, which the choosers fix).
        near = [f for f in holds if f.distance_lower_bound_m(pos) < 0.3]
        if len(near) <= 1:
            assert _clear_of_every_block(holds, placed.pos_world, heading)
    else:
        assert placed.height_m == block.height_m
        assert block.holds(placed.pos_world, heading, HALF_L, HALF_W)
    if block is None and _clear_of_every_block(holds, pos, heading, PATTERN_MARGIN_M):
        assert placed.pos_world == pos  # a footstep clear of the blocks stays


@settings(max_examples=200, deadline=None)
@given(BLOCKS, st.tuples(st.floats(-0.5, 1.0), st.floats(-0.6, 0.6)), st.floats(-0.6, 0.6))
def test_the_step_choosers_terrain_query_is_on_a_block_or_clear_of_them(specs, foot, heading):
    holds = _blocks(specs)
    terrain = Terrain(half_length_m=HALF_L, half_width_m=HALF_W, footholds=holds, ground=True)
    reach = ReachConfig()
    stance = Footstep((0.0, -0.1), heading, "right")
    foot, _ = clip_to_reach(reach, stance, foot)  # the choosers ask with a reachable foot
    found, ok = terrain.free(foot, heading, reach, stance)
    assert all(math.isfinite(v) for v in found)
    if not ok:
        return
    clipped, _ = clip_to_reach(reach, stance, found)
    assert math.dist(clipped, found) <= 1e-7  # in reach
    on_block = any(f.holds(found, heading, HALF_L, HALF_W, 1e-7) for f in holds)
    assert on_block or _clear_of_every_block(holds, found, heading, -1e-6)
    assert terrain.blocks(Footstep(found, heading, "left")) is False
    if _clear_of_every_block(holds, foot, heading):
        assert found == foot  # a free foot stays where it is


@pytest.mark.slow  # five 10 s runs
@settings(max_examples=5, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(
    st.lists(
        st.tuples(st.floats(0.5, 3.0), st.floats(-0.3, 0.3), st.floats(0.3, 0.6),
                  st.floats(0.02, 0.08)),
        min_size=1,
        max_size=4,
    ),
)  # fmt: skip
def test_random_blocks_on_the_floor_are_walked_without_a_fall(specs):
    sc = copy.deepcopy(load_scenario("blocks"))
    sc.terrain.footholds = []
    for i, (x, y, size, h) in enumerate(specs):
        box = ConvexPolygon.rectangle(x, x + size, y - 0.5 * size, y + 0.5 * size)
        if any(box.overlaps(ConvexPolygon.from_points(f.vertices)) for f in sc.terrain.footholds):
            continue
        sc.terrain.footholds.append(
            FootholdConfig(vertices=[list(v) for v in box.vertices], height_m=h, name=f"b{i}")
        )
    sc.duration_s = 10.0
    sc.validate()
    result = run_scenario(sc)
    assert not result.fell, result.fall_reason
    assert_every_footstep_on_a_block_or_the_floor(sc, result)
