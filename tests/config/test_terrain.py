"""Bad terrain input exits 2 naming the field; the shipped terrain scenarios validate."""

import pytest

from mpc.cli import main
from mpc.config.loader import load_scenario

STONES = "terrain:\n  ground: false\n"
PAD = "    - {vertices: [[-0.3, -0.2], [0.2, -0.2], [0.2, 0.2], [-0.3, 0.2]]}\n"
BLOCKS = "terrain:\n  ground: true\n  footholds:\n"


def _block(height: float, x0: float, x1: float) -> str:
    return (
        f"    - {{height_m: {height}, vertices: [[{x0}, -0.4], [{x1}, -0.4], [{x1}, 0.4], "
        f"[{x0}, 0.4]]}}\n"
    )


@pytest.mark.parametrize(
    "text, field, needle",
    [
        (  # two footholds overlap
            STONES + "  footholds:\n" + PAD
            + "    - {vertices: [[0.1, -0.2], [0.5, -0.2], [0.5, 0.2], [0.1, 0.2]]}\n",
            "terrain.footholds[1]",
            "overlaps",
        ),
        (  # the robot does not start on a foothold
            STONES + "  footholds:\n"
            + "    - {vertices: [[0.5, -0.2], [0.9, -0.2], [0.9, 0.2], [0.5, 0.2]]}\n",
            "terrain",
            "starts with a foot",
        ),
        (  # a stone smaller than the sole
            STONES + "  footholds:\n" + PAD
            + "    - {vertices: [[0.4, -0.05], [0.5, -0.05], [0.5, 0.05], [0.4, 0.05]]}\n",
            "terrain.footholds[1]",
            "too small for the sole",
        ),
        (  # a concave or repeated-corner foothold
            STONES + "  footholds:\n"
            + "    - {vertices: [[0, 0], [1, 0], [1, 0], [0, 1]]}\n",
            "terrain.footholds[0].vertices",
            "convex",
        ),
        (STONES + "  stepping_stones: {count: 0}\n", "terrain.stepping_stones.count", "[1, 200]"),
        (
            STONES + "  stepping_stones: {gap_m: [0.3, 0.1]}\n",
            "terrain.stepping_stones.gap_m",
            "low <= high",
        ),
        (STONES + "  stones: {}\n", "terrain", "stepping_stones"),  # unknown key lists the allowed
        ("terrain:\n  ground: false\n", "terrain.ground", "needs footholds"),
        (  # on MuJoCo the body is the model's: the standing biped (CoM 0.80 m, leg 0.89 m)
            # cannot span a 0.10 m rise (biped_low can)
            STONES + "  stairs: {rise_m: 0.1}\nsimulator: {backend: mujoco, model: biped}\n",
            "terrain.stairs.rise_m",
            "beyond the robot's reach",
        ),
        (  # a rise the leg cannot span: CoM 0.85 m + 0.2 m > leg 1.0 m
            STONES + "  stairs: {rise_m: 0.2}\n",
            "terrain.stairs.rise_m",
            "beyond the robot's reach",
        ),
        (  # a tread deeper than a rising step reaches (0.267 m at 0.1 m up)
            STONES + "  stairs: {rise_m: 0.1, run_m: 0.3}\n",
            "terrain.stairs.run_m",
            "beyond the reach of a step that rises",
        ),
        (  # the second foothold is out of a step's reach of the first
            STONES + "  footholds:\n" + PAD
            + "    - {vertices: [[1.2, -0.2], [1.6, -0.2], [1.6, 0.2], [1.2, 0.2]]}\n",
            "terrain.footholds[1]",
            "beyond a step's reach",
        ),
        (  # a stone 0.2 m above the pad: CoM 0.85 m + 0.2 m > leg 1.0 m
            STONES + "  stepping_stones: {height_m: [0.2, 0.2]}\n",
            "terrain.stepping_stones",
            "in height, beyond the robot's reach",
        ),
        (
            STONES + "  stepping_stones: {height_m: [0.1, -0.1]}\n",
            "terrain.stepping_stones.height_m",
            "low <= high",
        ),
        (  # blocks on the floor stand above it
            BLOCKS + _block(0.0, 0.5, 0.9),
            "terrain.footholds[0].height_m",
            "must be above it",
        ),
        (  # a flight down needs a pit, not a floor
            "terrain:\n  ground: true\n  stairs: {rise_m: -0.1}\n",
            "terrain.stairs.rise_m",
            "must be above it",
        ),
        (  # a standing foot over a block's edge
            BLOCKS + _block(0.05, 0.05, 0.5),
            "terrain.footholds[0]",
            "on the edge of",
        ),
        (  # a block the leg cannot step onto: CoM 0.85 m + 0.2 m > leg 1.0 m
            BLOCKS + _block(0.2, 0.5, 0.9),
            "terrain.footholds[0]",
            "beyond the robot's reach",
        ),
        (
            STONES + "  stairs: {}\n  stepping_stones: {}\n",
            "terrain.stairs",
            "not both",
        ),
    ],
)  # fmt: skip
def test_bad_terrain_exits_2_naming_the_field(tmp_path, capsys, text, field, needle):
    path = tmp_path / "bad.yaml"
    path.write_text(text)
    out = tmp_path / "out"
    assert main(["run", str(path), "--out", str(out), "--no-plots"]) == 2
    err = capsys.readouterr().err
    assert f"field '{field}" in err and needle in err, err
    assert "Traceback" not in err
    assert not out.exists()


@pytest.mark.parametrize("name", ["stepping_stones", "stones_push", "stairs_up", "stairs_down"])
def test_the_terrain_scenarios_load(name):
    sc = load_scenario(name)
    assert sc.terrain.has_footholds and sc.terrain.ground is False


@pytest.mark.parametrize("name", ["blocks", "biped_blocks"])
def test_the_blocks_scenarios_load_with_ground(name):
    sc = load_scenario(name)
    assert sc.terrain.has_footholds and sc.terrain.ground is True
