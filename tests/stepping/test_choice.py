"""The step choosers' terrain queries (:class:`mpc.stepping.choice.Terrain`) against a
brute-force search over every foothold."""

import math

from hypothesis import given, settings
from hypothesis import strategies as st

from mpc.config.schema import ReachConfig
from mpc.geometry.polygon import ConvexPolygon
from mpc.geometry.regions import clip_to_reach
from mpc.pattern.footstep import Footstep
from mpc.stepping.choice import Terrain
from mpc.terrain.foothold import Foothold

HALF_L, HALF_W = 0.11, 0.05
REACH = ReachConfig()


def _brute_force(terrain: Terrain, foot, heading, stance):
    """Per foothold (every one): its usable region's point nearest ``foot``, clipped to
    reach; the nearest of those the foothold still holds."""
    best, best_d = None, math.inf
    for f in terrain.footholds:
        inner = f.inner(heading, HALF_L, HALF_W)
        if inner is None:
            continue
        on, _ = clip_to_reach(REACH, stance, inner.closest_point(foot))
        d = math.hypot(on[0] - foot[0], on[1] - foot[1])
        if f.holds(on, heading, HALF_L, HALF_W) and d < best_d:
            best, best_d = on, d
    return best


@settings(max_examples=150, deadline=None)
@given(
    st.lists(
        st.tuples(st.floats(-0.8, 1.2), st.floats(-0.8, 0.8), st.floats(0.25, 0.4)),
        min_size=1,
        max_size=8,
    ),
    st.tuples(st.floats(-0.5, 1.0), st.floats(-0.6, 0.6)),
    st.sampled_from(["left", "right"]),
)
def test_the_pruned_foothold_search_finds_what_searching_every_foothold_finds(blocks, foot, side):
    footholds = tuple(
        Foothold(ConvexPolygon.rectangle(x, x + size, y, y + 0.8 * size), 0.0, f"b{i}", i)
        for i, (x, y, size) in enumerate(blocks)
    )
    terrain = Terrain(half_length_m=HALF_L, half_width_m=HALF_W, footholds=footholds)
    stance = Footstep(
        (0.0, 0.1 if side == "right" else -0.1), 0.0, "right" if side == "left" else "left"
    )
    found, ok = terrain.free(foot, 0.0, REACH, stance)
    expected = _brute_force(terrain, foot, 0.0, stance)
    if expected is None:
        assert not ok
    else:
        assert ok
        assert (
            math.hypot(found[0] - foot[0], found[1] - foot[1])
            <= math.hypot(expected[0] - foot[0], expected[1] - foot[1]) + 1e-9
        )
