"""Leg layouts: the planner's two feet as groups of model feet."""

import math

import pytest
from hypothesis import given
from hypothesis import strategies as st

from mpc.errors import MpcError
from mpc.multibody.legs import BIPED, QUADRUPED, ContactFoot, LegLayout, leg_layout


def test_shipped_layouts_validate():
    for layout in (BIPED, QUADRUPED):
        layout.validate()
    assert not BIPED.point_feet and QUADRUPED.point_feet


def test_a_trot_pairs_diagonal_legs():
    left = {f.site for f in QUADRUPED.feet["left"]}
    right = {f.site for f in QUADRUPED.feet["right"]}
    assert left == {"fl_foot", "rr_foot"} and right == {"fr_foot", "rl_foot"}


def test_offsets_must_average_to_zero():
    bad = LegLayout(
        model="x",
        feet={
            "left": (ContactFoot("a", "a", "a", (0.1, 0.0)),),
            "right": (ContactFoot("b", "b", "b"),),
        },
        sole_half_m=None,
        pushed_body="t",
        base_frame="t",
        standing_joints_rad={},
    )
    with pytest.raises(MpcError, match="average to zero"):
        bad.validate()


def test_unknown_model_lists_the_layouts():
    with pytest.raises(MpcError, match="available: biped, quadruped"):
        leg_layout("hexapod")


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
