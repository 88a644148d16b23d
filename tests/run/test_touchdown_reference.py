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
    if sim == "mujoco" and scenario == "walk":
        # Adjusted means moved by the planner beyond the tolerance: the pushed steps (8,
        # 16) and at most the step after each, not every step of the multibody walk; and
        # every foot lands within 3 cm of where it was sent.
        adjusted = [i for i, td in enumerate(result.touchdowns) if td.adjusted]
        assert {8, 16} <= set(adjusted) <= {8, 9, 16, 17}, adjusted
        assert all(td.landing_error_m < 0.03 for td in result.touchdowns)
    assert len(got) == len(expected), f"{len(got)} touchdowns, reference {len(expected)}"
    for i, (g, e) in enumerate(zip(got, expected, strict=True)):
        bad = [k for k in e if not _close(g[k], e[k])]
        assert not bad, f"touchdown {i}: {bad} differ: {[(g[k], e[k]) for k in bad]}"
