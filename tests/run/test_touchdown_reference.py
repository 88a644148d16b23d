"""Refactor check: the controller still produces the stored touchdowns (issue 13)."""

from __future__ import annotations

import json
import math

import pytest

from tests.helpers import assert_clean_run
from tests.run.touchdown_reference import (
    REFERENCE_RUNS,
    reference_path,
    reference_run,
    touchdowns,
)

# Same code, same machine type: the runs repeat to rounding. [s], [m]
TOLERANCE = 1e-9


def _close(a, b) -> bool:
    if isinstance(a, str):
        return a == b
    if isinstance(a, list):
        return len(a) == len(b) and all(_close(x, y) for x, y in zip(a, b, strict=True))
    return math.isclose(a, b, rel_tol=0.0, abs_tol=TOLERANCE)


@pytest.mark.parametrize(("scenario", "sim"), REFERENCE_RUNS)
def test_touchdowns_match_the_stored_reference(scenario, sim):
    expected = json.loads(reference_path(scenario, sim).read_text())
    sc, result = reference_run(scenario, sim)
    got = touchdowns(result)
    assert not result.fell, result.fall_reason
    assert_clean_run(sc, result)  # on MuJoCo, the walk's only full run in the suite
    assert len(got) == len(expected), f"{len(got)} touchdowns, reference {len(expected)}"
    for i, (g, e) in enumerate(zip(got, expected, strict=True)):
        bad = [k for k in e if not _close(g[k], e[k])]
        assert not bad, f"touchdown {i}: {bad} differ: {[(g[k], e[k]) for k in bad]}"
