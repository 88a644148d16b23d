"""The stepping-stone generator: walking order, files, ranges, seed."""

import pytest

from mpc.config.terrain import SteppingStonesConfig, TerrainConfig
from mpc.terrain.layout import footholds_of


def _stones(**kw):
    cfg = SteppingStonesConfig(**kw)
    cfg.validate()
    return footholds_of(TerrainConfig(stepping_stones=cfg, ground=False), "left")


def test_pads_and_stones_come_in_walking_order_alternating_files():
    holds = _stones(count=12, seed=5)
    assert len(holds) == 14
    assert [f.index for f in holds] == list(range(14))
    assert holds[0].name == "start pad" and holds[-1].name == "end pad"
    stones = holds[1:-1]
    ys = [f.polygon.centroid()[1] for f in stones]
    assert all((y > 0) == (k % 2 == 0) for k, y in enumerate(ys))  # left file first
    for a in holds:
        for b in holds:
            if a is not b:
                assert not a.polygon.overlaps(b.polygon)


def test_lengths_and_gaps_lie_in_their_ranges_and_the_seed_repeats_them():
    cfg = dict(count=20, length_m=[0.25, 0.35], gap_m=[0.10, 0.25], seed=11)
    holds = _stones(**cfg)
    stones = holds[1:-1]
    for k, f in enumerate(stones):
        xs = [v[0] for v in f.polygon.vertices]
        assert 0.25 - 1e-12 <= max(xs) - min(xs) <= 0.35 + 1e-12
        if k >= 2:  # the gap to the previous stone of the same file
            prev = stones[k - 2]
            gap = min(xs) - max(v[0] for v in prev.polygon.vertices)
            assert 0.10 - 1e-12 <= gap <= 0.25 + 1e-12
    again = _stones(**cfg)
    assert [f.polygon for f in again] == [f.polygon for f in holds]
    other = _stones(**{**cfg, "seed": 12})
    assert [f.polygon for f in other] != [f.polygon for f in holds]


def test_stone_heights_lie_in_their_range_and_keep_the_layout():
    flat = _stones(count=16, seed=4)
    raised = _stones(count=16, seed=4, height_m=[-0.05, 0.08])
    assert [f.polygon for f in raised] == [f.polygon for f in flat]  # a stream of its own
    tops = [f.height_m for f in raised[1:-1]]
    assert all(-0.05 <= h <= 0.08 for h in tops)
    assert len(set(tops)) == len(tops)  # drawn per stone
    assert raised[0].height_m == raised[-1].height_m == 0.0  # the pads
    assert all(f.height_m == 0.0 for f in flat)
    again = _stones(count=16, seed=4, height_m=[-0.05, 0.08])
    assert [f.height_m for f in again] == [f.height_m for f in raised]


def test_the_files_must_not_overlap():
    from mpc.errors import ConfigError

    with pytest.raises(ConfigError, match="file_offset_m"):
        SteppingStonesConfig(width_m=0.3, file_offset_m=0.1).validate()


def test_stairs_rise_by_the_rise_per_tread_up_to_the_landing():
    from mpc.config.terrain import StairsConfig

    for rise in (0.1, -0.1):
        cfg = StairsConfig(count=6, rise_m=rise, run_m=0.3)
        cfg.validate()
        holds = footholds_of(TerrainConfig(stairs=cfg, ground=False), "left")
        assert [f.name for f in holds] == ["approach"] + [f"tread {k}" for k in range(1, 6)] + [
            "landing"
        ]
        assert [f.height_m for f in holds] == pytest.approx([k * rise for k in range(7)])
        for f in holds[1:-1]:
            xs = [v[0] for v in f.polygon.vertices]
            assert max(xs) - min(xs) == pytest.approx(0.3)
        assert min(v[0] for v in holds[1].polygon.vertices) == pytest.approx(cfg.start_x_m)
