"""The LIPM simulator's swing sole over terrain (:mod:`mpc.sim.swing_clearance`): the
block test against a separating-axis test, and in closed loop on the stairs and the
stones: every swing checked and clear, and a swing that ignores the terrain caught."""

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from mpc.config.loader import load_scenario
from mpc.geometry.polygon import ConvexPolygon
from mpc.run.runner import build_simulation, run_simulation
from mpc.sim import swing_clearance
from mpc.sim.swing_clearance import BLOCK_CLEARANCE_TOLERANCE_M, block_hit
from mpc.terrain.foothold import PASS_OVER_M, Foothold

# Overlaps thinner than this are left out of the comparison (either answer is right). [m]
SAT_MARGIN_M = 1e-6


def _sat_overlap_m(a: ConvexPolygon, b: ConvexPolygon) -> float:
    """How deep two convex polygons overlap along the least separating of their edge
    normals (the separating axis theorem): > 0 overlap with area, <= 0 apart. [m]"""
    depth = math.inf
    for poly in (a, b):
        n = len(poly.vertices)
        for i in range(n):
            (x0, y0), (x1, y1) = poly.vertices[i], poly.vertices[(i + 1) % n]
            ax, ay = y1 - y0, x0 - x1
            norm = math.hypot(ax, ay)
            ax, ay = ax / norm, ay / norm
            pa = [ax * x + ay * y for x, y in a.vertices]
            pb = [ax * x + ay * y for x, y in b.vertices]
            depth = min(depth, min(max(pa), max(pb)) - max(min(pa), min(pb)))
    return depth


@settings(max_examples=300, deadline=None)
@given(
    st.lists(
        st.tuples(
            st.floats(-0.5, 0.5), st.floats(-0.5, 0.5), st.floats(0.1, 0.4), st.floats(-0.2, 0.3)
        ),
        min_size=1,
        max_size=6,
    ),
    st.tuples(st.floats(-0.4, 0.4), st.floats(-0.4, 0.4), st.floats(-1.0, 1.0)),
    st.floats(-0.1, 0.2),
)
def test_block_hit_is_the_highest_block_above_the_sole_that_it_overlaps(blocks, sole, z):
    footholds = [
        Foothold(ConvexPolygon.rectangle(x, x + size, y, y + size), h, f"b{i}", i)
        for i, (x, y, size, h) in enumerate(blocks)
    ]
    hl, hw = 0.11, 0.05
    x, y, yaw = sole
    sole_world = ConvexPolygon.rectangle(-hl, hl, -hw, hw).transformed((x, y), yaw)
    core = ConvexPolygon.rectangle(
        -hl + PASS_OVER_M, hl - PASS_OVER_M, -hw + PASS_OVER_M, hw - PASS_OVER_M
    ).transformed((x, y), yaw)
    depths = [_sat_overlap_m(core, f.polygon) for f in footholds]
    if any(abs(d) < SAT_MARGIN_M for d in depths):
        return  # touching: either answer is right
    above = [
        f
        for f, d in zip(footholds, depths, strict=True)
        if d > 0.0 and f.height_m > z + BLOCK_CLEARANCE_TOLERANCE_M
    ]
    hit = block_hit(footholds, sole_world, z)
    if not above:
        assert hit is None
    else:
        assert hit is not None and hit.height_m == max(f.height_m for f in above)


# (Every LIPM terrain run checks its swings; these two read the count as well.)
@pytest.mark.parametrize("name", ["stairs_down", "stones_push"])
def test_every_swing_on_the_lipm_terrain_scenarios_clears_the_blocks(name):
    sim = build_simulation(load_scenario(name))
    result = run_simulation(sim)
    assert not result.fell, result.fall_reason
    # Checked at every control tick of every swing: at least the swings' minimum time.
    min_swing_ticks = sim.scenario.robot.min_swing_s / sim.backend.control_period_s
    assert sim.backend.swing_sole_checks >= len(result.touchdowns) * min_swing_ticks


def test_a_swing_that_ignores_the_stairs_runs_into_a_riser(monkeypatch):
    """The check can fail: a swing aimed as on flat ground (landing at the lift-off
    height, clearance from it) moves the sole into the next riser."""
    flat = swing_clearance.SwingTrajectory.set_target

    def set_target_flat(self, t_s, target_xy, land_z_m=None, top_z_m=None):
        flat(self, t_s, np.asarray(target_xy))

    monkeypatch.setattr(swing_clearance.SwingTrajectory, "set_target", set_target_flat)
    sim = build_simulation(load_scenario("stairs_up"))
    result = run_simulation(sim)
    assert result.fell
    assert "swing sole ran into" in result.fall_reason
    assert "stair" in result.fall_reason or "tread" in result.fall_reason


def test_no_swing_check_on_flat_ground():
    sim = build_simulation(load_scenario("walk", ["simulator.backend=lipm"]))
    run_simulation(sim)
    assert sim.backend.swing_sole_checks == 0
