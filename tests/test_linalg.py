"""The small batched kernels of layer 0 (fgraphics._linalg): the values of numpy's own routines, norms that hold
from 1e-300 to 1e300, and bounding boxes that map any cloud to size 1."""

import numpy as np
from hypothesis import given
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays
from numpy.testing import assert_allclose, assert_array_equal

from fgraphics._linalg import bounding_box, cross, dot, extents, scaled_norm, unit_size

finite = st.floats(-1e3, 1e3, allow_nan=False)
vectors = arrays(np.float64, st.tuples(st.integers(1, 6), st.just(3)), elements=finite)


def test_closed_forms():
    assert dot(np.array([1.0, 2, 3]), np.array([4.0, -5, 6])) == 12.0  # 4 − 10 + 18
    assert_array_equal(cross(np.array([1.0, 0, 0]), np.array([0.0, 1, 0])), [0, 0, 1])  # x̂ × ŷ = ẑ, right-handed
    assert scaled_norm(np.array([3.0, 4.0])) == 5.0
    lo, hi = extents(np.array([[0.0, 5], [2, -1], [1, 3]]))
    assert lo.tolist() == [0, -1] and hi.tolist() == [2, 5]
    c, s = bounding_box(np.array([[0.0, 5], [2, -1], [1, 3]]))
    assert c.tolist() == [1, 2] and s == 6.0  # the centre of [0, 2] × [−1, 5]; the larger extent


@given(vectors, vectors)
def test_dot_and_cross_are_numpys(a, b):
    n = min(len(a), len(b))
    a, b = a[:n], b[:n]
    assert_allclose(dot(a, b), np.einsum("ij,ij->i", a, b), rtol=1e-12, atol=1e-9)
    assert_allclose(cross(a, b), np.cross(a, b), rtol=1e-12, atol=1e-9)


@given(vectors, st.integers(-300, 300))
def test_the_norm_scales_exactly_from_1e_minus_300_to_1e300(a, e):
    # a power of two scales without rounding, so ‖2ᵏ a‖ = 2ᵏ ‖a‖ exactly where ‖a‖ is representable
    k = int(e * np.log2(10))
    expected = np.ldexp(np.linalg.norm(a, axis=-1), k)
    got = scaled_norm(np.ldexp(a, k))
    finite_rows = np.isfinite(expected) & (expected > 1e-307)
    assert_allclose(got[finite_rows], expected[finite_rows], rtol=1e-14)


@given(vectors, st.integers(-300, 300))
def test_unit_size_maps_any_cloud_into_the_unit_box(V, e):
    V = V * 10.0**e
    U, s = unit_size(V)
    lo, hi = extents(U)
    assert np.all(np.isfinite(U))
    if s != 1.0 or np.any(bounding_box(V)[0]):
        assert np.max(hi - lo) <= 1 + 1e-12 and np.all(np.abs(U) <= 0.5 + 1e-12)
