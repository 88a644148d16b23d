"""The box search finds maxima inside the box and on its bounds, and stays in the box."""

import math

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from mpc.analysis.box_search import maximise_in_box

RESOLUTION = 1e-3


@settings(max_examples=30, deadline=None)
@given(
    centre=st.lists(st.floats(-2.0, 2.0), min_size=1, max_size=4),
    scale=st.floats(0.2, 5.0),
)
def test_finds_a_concave_maximum_inside_or_on_the_box(centre, scale):
    """A separable concave quadratic over [-1, 1]^n: the maximum is the centre clipped to
    the box, a closed form the search must reach to its resolution."""
    n = len(centre)
    seen: dict[tuple[float, ...], float] = {}

    def f(x):
        seen[x] = -scale * sum((a - c) ** 2 for a, c in zip(x, centre, strict=True))
        return seen[x]

    seeds = [[-1.0] * n, [1.0] * n]
    out = maximise_in_box(f, [-1.0] * n, [1.0] * n, seeds, RESOLUTION)
    expected = [min(max(c, -1.0), 1.0) for c in centre]
    assert out.x == pytest.approx(expected, abs=RESOLUTION)
    assert all(-1.0 <= a <= 1.0 for x in seen for a in x)
    assert out.value == max(seen.values())  # the best point evaluated
    assert out.evaluations == len(seen)  # each point once


def test_a_seed_keeps_the_search_off_a_worse_local_maximum():
    """Two peaks on a line; seeded near the higher one, the search ends there."""

    def f(x):
        return math.exp(-((x[0] - 0.2) ** 2) / 0.001) + 2.0 * math.exp(-((x[0] - 0.8) ** 2) / 0.001)

    out = maximise_in_box(f, [0.0], [1.0], [[0.19], [0.79]], RESOLUTION, refined_seeds=1)
    assert out.x[0] == pytest.approx(0.8, abs=RESOLUTION)


def test_an_empty_box_is_an_error():
    with pytest.raises(ValueError, match="empty"):
        maximise_in_box(lambda x: 0.0, [1.0], [0.0], [[0.5]], RESOLUTION)
