"""Leg layouts: the planner's two feet as groups of model feet."""

import math

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from mpc.errors import MpcError
from mpc.multibody.legs import ContactFoot, LegLayout
from mpc.robots.robot import load_robot

QUADRUPED = load_robot("quadruped").layout


def test_registered_layouts_validate():
    for name in ("biped", "quadruped", "g1", "spot"):
        load_robot(name).layout.validate()
    assert not load_robot("biped").layout.point_feet and QUADRUPED.point_feet


def test_a_trot_pairs_diagonal_legs():
    """Left: front-left and rear-right (offsets ahead-left and behind-right)."""
    for name in ("quadruped", "spot"):
        layout = load_robot(name).layout
        (fl, rr), (fr, rl) = layout.feet["left"], layout.feet["right"]
        signs = [tuple(np.sign(f.offset_foot)) for f in (fl, rr, fr, rl)]
        assert signs == [(1, 1), (-1, -1), (1, -1), (-1, 1)]


def test_offsets_must_average_to_zero():
    bad = LegLayout(
        model="x",
        feet={
            "left": (ContactFoot("a", (1,), (0.1, 0.0)),),
            "right": (ContactFoot("b", (2,)),),
        },
        sole_half_m=None,
        pushed_body="t",
        base_frame="t",
        standing_joints_rad={},
    )
    with pytest.raises(MpcError, match="average to zero"):
        bad.validate()


@given(
    x=st.floats(-5, 5),
    y=st.floats(-5, 5),
    heading=st.floats(-math.pi, math.pi),
)
def test_model_feet_are_the_offsets_rotated_about_the_footstep(x, y, heading):
    """Each foot keeps its distance from the footstep centre, and the feet's centre is the
    footstep (the planner's virtual foot)."""
    for side in ("left", "right"):
        places = QUADRUPED.foot_positions_world(side, (x, y), heading)
        cx = sum(p[0] for p in places) / len(places)
        cy = sum(p[1] for p in places) / len(places)
        assert cx == pytest.approx(x, abs=1e-9) and cy == pytest.approx(y, abs=1e-9)
        for f, p in zip(QUADRUPED.feet[side], places, strict=True):
            assert math.hypot(p[0] - x, p[1] - y) == pytest.approx(
                math.hypot(*f.offset_foot), abs=1e-9
            )
