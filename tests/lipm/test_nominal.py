"""The four closed-form offsets against a simulated periodic step."""

import math

import pytest
from hypothesis import given
from hypothesis import strategies as st

from mpc.lipm.model import omega, propagate_cp
from mpc.lipm.nominal import nominal_offsets

TOL = 1e-9


@given(
    stride=st.floats(0.0, 0.5),
    width=st.floats(0.05, 0.4),
    period=st.floats(0.25, 1.0),
    height=st.floats(0.5, 1.2),
)
def test_offsets_make_a_periodic_gait(stride, width, period, height):
    w = omega(height)
    off = nominal_offsets(stride, width, period, w)
    # Forward: start offset grows to the end offset over T with the CoP fixed.
    assert propagate_cp(off.forward_start_m, 0.0, w, period) == pytest.approx(
        off.forward_end_m, abs=TOL
    )
    # The next step starts one stride ahead: end offset minus stride is the start offset.
    assert off.forward_end_m - stride == pytest.approx(off.forward_start_m, abs=TOL)
    # Lateral: start at +W/(1+E) toward the swing side, end at +W E/(1+E); the next CoP is W
    # over on that side, so the CP starts the next step at W - end = W/(1+E) on the far side.
    assert propagate_cp(off.lateral_start_m, 0.0, w, period) == pytest.approx(
        off.lateral_end_m, abs=TOL
    )
    assert width - off.lateral_end_m == pytest.approx(off.lateral_start_m, abs=TOL)


def test_patent_form_with_erratum():
    """Patent [0081]: -v T / (1 - exp(w T)) (the exponent fixed to w T)."""
    w, v, t = omega(0.85), 0.5, 0.5
    off = nominal_offsets(v * t, 0.2, t, w)
    assert off.forward_start_m == pytest.approx(-v * t / (1 - math.exp(w * t)))
    assert off.forward_end_m == pytest.approx(-v * t * math.exp(w * t) / (1 - math.exp(w * t)))
    assert off.lateral_end_m == pytest.approx(0.2 * math.exp(w * t) / (1 + math.exp(w * t)))
