"""The row-wise cross product against numpy's, on random rows (hypothesis)."""

import numpy as np
from hypothesis import given
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays

from mpc.estimation.vectors import cross_rows

finite = st.floats(-1e3, 1e3, allow_nan=False)


@given(arrays(float, (4, 3), elements=finite), arrays(float, (4, 3), elements=finite))
def test_rows_match_numpy(a: np.ndarray, b: np.ndarray) -> None:
    np.testing.assert_allclose(cross_rows(a, b), np.cross(a, b), rtol=1e-12, atol=1e-9)


@given(arrays(float, (3,), elements=finite), arrays(float, (5, 3), elements=finite))
def test_one_vector_against_rows_matches_numpy(a: np.ndarray, b: np.ndarray) -> None:
    np.testing.assert_allclose(cross_rows(a, b), np.cross(a, b), rtol=1e-12, atol=1e-9)
