"""Shared test helpers."""

from mpc.pattern.footstep import Footstep
from mpc.run.runner import RunResult


def touchdowns_with_stance(result: RunResult):
    """Each touchdown with the footstep the robot stood on when it was made."""
    feet = {f.side: f for f in result.initial_feet}
    for td in result.touchdowns:
        yield td, feet["right" if td.foot == "left" else "left"]
        feet[td.foot] = Footstep(
            tuple(td.actual_xy), td.heading_rad, td.foot, feet[td.foot].cop_offset_foot
        )
