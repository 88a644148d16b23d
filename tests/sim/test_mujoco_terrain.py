"""The MuJoCo biped on terrain built into the scene (issue 14): up and down a flight of
stairs and over stepping stones with no ground between, every foot on a block at the
block's height, nothing but a foot touching anything, no whole-body QP failure."""

import itertools

import mujoco
import pytest

from mpc.config.loader import load_scenario
from mpc.run.runner import build_simulation, run_scenario
from mpc.sim.backend import Command
from mpc.sim.terrain_scene import PIT_DEPTH_M
from tests.helpers import (
    assert_clean_run,
    assert_every_footstep_on_a_block_or_the_floor,
    assert_every_footstep_on_a_foothold,
    foothold_of,
    scenario_footholds,
)

# The flights' treads rise (or fall) this much each. [m]
RISE_M = 0.10
TREADS = 6


def _run(name: str, overrides: list[str] | None = None):
    sc = load_scenario(name, overrides)
    result = run_scenario(sc)
    assert not result.fell, result.fall_reason
    assert result.extra["wbc_failures"] == 0
    assert_clean_run(sc, result)
    assert_every_footstep_on_a_foothold(sc, result)
    return sc, result


def _sole_heights(sc, result) -> list[tuple[int, float, float]]:
    """Per touchdown: the foothold under the sole, its top and the touchdown's height [m]."""
    holds = scenario_footholds(sc)
    out = []
    for td in result.touchdowns:
        f = foothold_of(sc, holds, td.actual_xy, td.heading_rad)
        out.append((f.index, f.height_m, td.height_m))
    return out


@pytest.mark.parametrize("name,sign", [("biped_stairs_up", 1.0), ("biped_stairs_down", -1.0)])
def test_the_biped_walks_the_flight_and_stops_on_the_landing(name, sign):
    sc, result = _run(name)
    on = _sole_heights(sc, result)
    # Each footstep's height is the block it stands on.
    for _, top, height in on:
        assert height == pytest.approx(top)
    # Every tread is stepped on, never a step back down (up) the flight, and the robot
    # stands on the landing at the end.
    indices = [i for i, _, _ in on]
    assert set(range(1, TREADS + 1)) <= set(indices)
    assert all(b >= a for a, b in itertools.pairwise(indices))
    assert on[-1][1] == pytest.approx(sign * TREADS * RISE_M)
    assert on[-2][1] == pytest.approx(sign * TREADS * RISE_M)


def test_the_biped_crosses_the_stepping_stones():
    sc, result = _run("biped_stepping_stones")
    holds = scenario_footholds(sc)
    on = [foothold_of(sc, holds, td.actual_xy, td.heading_rad).index for td in result.touchdowns]
    assert on[: len(holds) - 1] == list(range(1, len(holds)))
    assert on[-1] == len(holds) - 1
    assert result.extra["fallbacks"] == 0


def test_a_push_on_the_stones_is_answered_on_another_stone_in_mujoco():
    sc, result = _run("biped_stones_push")
    holds = scenario_footholds(sc)
    push_t = result.pushes[0].t_s
    after = [td for td in result.touchdowns if td.t >= push_t]
    planned = foothold_of(sc, holds, after[0].planned_xy, after[0].heading_rad)
    actual = foothold_of(sc, holds, after[0].actual_xy, after[0].heading_rad)
    assert planned is not None and actual is not None
    assert actual.index < planned.index  # backward push: onto a stone behind
    last = foothold_of(sc, holds, result.touchdowns[-1].actual_xy, 0.0)
    assert last.index == len(holds) - 1


def _standing_on_stones():
    sc = load_scenario("biped_stepping_stones")
    return sc, build_simulation(sc).backend


def _fall_after_moving(dx_m: float, dz_m: float) -> str:
    """Move the standing robot by (dx, dz) [m], step it, and return why it fell."""
    _, backend = _standing_on_stones()
    d = backend.data
    d.qpos[0] += dx_m
    d.qpos[2] += dz_m
    mujoco.mj_forward(backend.model, d)
    for _ in range(20):
        backend.step(Command(cop_world=(float(d.qpos[0]), 0.0)))
        if backend.fell:
            return backend.fall_reason
    raise AssertionError("no fall")


def test_the_biped_walks_over_blocks_on_the_floor():
    sc = load_scenario("biped_blocks")
    result = run_scenario(sc)
    assert not result.fell, result.fall_reason  # nothing but a foot touched anything
    assert result.extra["wbc_failures"] == 0
    assert_clean_run(sc, result)
    on = assert_every_footstep_on_a_block_or_the_floor(sc, result)
    assert {f.name for f in on if f is not None} == {"low box", "step", "box"}
    assert None in on


def test_a_foot_in_the_pit_is_a_fall():
    # Behind the start pad, over the pit, the soles 1 cm into its floor (0.5 m down).
    reason = _fall_after_moving(-2.0, -PIT_DEPTH_M - 0.01)
    assert "sole touched the pit's floor" in reason, reason


def test_a_leg_against_a_block_is_a_fall():
    # Sunk 0.3 m into the start pad: the shins are inside the block with the soles.
    reason = _fall_after_moving(0.0, -0.3)
    what = reason.split(" touched")[0]
    assert "touched mpc_foothold_0" in reason and "sole" not in what, reason


def test_the_scene_has_a_block_per_foothold_over_the_pit():
    sc, backend = _standing_on_stones()
    m = backend.model
    names = [mujoco.mj_id2name(m, mujoco.mjtObj.mjOBJ_GEOM, g) for g in range(m.ngeom)]
    n_blocks = sum(1 for n in names if n and n.startswith("mpc_foothold_"))
    assert n_blocks == len(scenario_footholds(sc))
    assert m.geom_pos[m.geom("floor").id][2] == pytest.approx(-PIT_DEPTH_M)
