"""Ray casting: Möller–Trumbore on closed-form cases, the BVH against brute force, shadow rays."""

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st
from numpy.testing import assert_allclose

from fgraphics.rendering import raycast as rc

TRIANGLE = np.array([[[0, 0, 0], [1, 0, 0], [0, 1, 0.0]]])


def _brute(triangles):
    """One leaf holding every triangle: the traversal reduces to testing them all."""
    b = rc.build_bvh(triangles, leaf_size=len(triangles))
    assert b.lo.shape == (3, 1)
    return b


@pytest.mark.notes("sec-4.2.2-recursive-ray-tracing")
def test_single_triangle_closed_form():
    b = rc.build_bvh(TRIANGLE)
    o = np.array([[0.25, 0.25, 2.0], [0.25, 0.25, -3.0], [0.8, 0.8, 1.0], [0.25, 0.25, 1.0]])
    d = np.array([[0, 0, -1.0], [0, 0, 1.0], [0, 0, -1.0], [0, 0, 1.0]])
    h = rc.intersect(b, o, d)
    # from above (λ = 2) and from below (λ = 3: two-sided), outside the hypotenuse (miss), pointing away (miss)
    assert_allclose(h.t[:2], [2.0, 3.0], rtol=1e-15)
    assert list(h.triangle) == [0, 0, -1, -1] and np.isinf(h.t[2:]).all()
    assert list(rc.occluded(b, o, d, t_max=[1.5, 5.0, 5.0, 5.0])) == [False, True, False, False]
    assert not rc.intersect(b, o[:1], d[:1], ignore=0).valid[0]  # the triangle a ray leaves is skipped


def _soup(seed, n):
    rng = np.random.default_rng(seed)
    centres = rng.uniform(-2, 2, size=(n, 1, 3))
    return centres + 0.4 * rng.normal(size=(n, 3, 3))


@given(st.integers(0, 10_000), st.integers(1, 300), st.integers(1, 8))
def test_bvh_equals_brute_force(seed, n, leaf):
    tri = _soup(seed, n)
    rng = np.random.default_rng(seed + 1)
    o = rng.uniform(-3, 3, size=(200, 3))
    d = rng.normal(size=(200, 3))
    d /= np.linalg.norm(d, axis=1, keepdims=True)
    fast, slow = rc.intersect(rc.build_bvh(tri, leaf), o, d), rc.intersect(_brute(tri), o, d)
    assert np.array_equal(fast.triangle, slow.triangle)
    assert np.array_equal(fast.t, slow.t)
    assert np.array_equal(rc.occluded(rc.build_bvh(tri, leaf), o, d), slow.valid)


def test_hit_points_lie_on_their_triangles():
    tri = _soup(3, 500)
    b = rc.build_bvh(tri)
    rng = np.random.default_rng(4)
    o = rng.uniform(-3, 3, size=(2000, 3))
    d = rng.normal(size=(2000, 3))
    d /= np.linalg.norm(d, axis=1, keepdims=True)
    h = rc.intersect(b, o, d)
    x = o[h.valid] + h.t[h.valid, None] * d[h.valid]
    p = tri[h.triangle[h.valid]]
    n = np.cross(p[:, 1] - p[:, 0], p[:, 2] - p[:, 0])
    assert np.abs(np.einsum("ij,ij->i", x - p[:, 0], n / np.linalg.norm(n, axis=1, keepdims=True))).max() < 1e-12


def test_bad_rays_raise():
    b = rc.build_bvh(TRIANGLE)
    with pytest.raises(ValueError, match="directions"):
        rc.intersect(b, np.zeros((1, 3)), np.array([[0, 0, 2.0]]))
    with pytest.raises(ValueError, match="origins"):
        rc.intersect(b, np.array([[np.nan, 0, 0]]), np.array([[0, 0, 1.0]]))
    with pytest.raises(ValueError, match="t_max"):
        rc.intersect(b, np.zeros((1, 3)), np.array([[0, 0, 1.0]]), t_max=0.0)
    with pytest.raises(ValueError, match="leaf_size"):
        rc.build_bvh(TRIANGLE, leaf_size=0)


def test_default_leaf_size():
    # one leaf (every triangle tested against every ray) up to ONE_LEAF triangles, leaves of 4 above
    small, large = _soup(0, rc.ONE_LEAF), _soup(0, rc.ONE_LEAF + 1)
    assert rc.build_bvh(small).lo.shape == (3, 1) and rc.build_bvh(small).count[0] == rc.ONE_LEAF
    assert rc.build_bvh(large).count.max() <= 4


@pytest.mark.notes("sec-4.2.2-recursive-ray-tracing")
@given(st.integers(-300, 300), st.floats(0.05, 0.45), st.floats(0.05, 0.45))
def test_hits_scale_with_the_scene_from_1e_minus_300_to_1e300(e, a, b):
    # the BVH stores the scene at size 1 and maps rays into it: a scene × s gives the same hits at distances × s
    # (before, λ_min = 1e-9 (1 + ‖x‖) swallowed every hit of a 1e-200 scene and the tests overflowed at 1e200)
    tri = np.array([[[0.0, 0, 0], [1, 0, 0], [0, 1, 0]], [[0.0, 0, 2], [1, 0, 2], [0, 1, 2]]])
    s = 10.0**e
    o, d = np.array([[a, b, 1.0], [a, b, 3.0]]), np.array([[0, 0, -1.0], [0, 0, -1.0]])
    one, scaled = rc.intersect(rc.build_bvh(tri), o, d), rc.intersect(rc.build_bvh(tri * s), o * s, d)
    assert one.triangle.tolist() == scaled.triangle.tolist() == [0, 1]
    assert_allclose(scaled.t / s, one.t, rtol=1e-12)
    assert rc.occluded(rc.build_bvh(tri * s), o * s, d, t_max=2.5 * s).tolist() == [True, True]
    assert rc.occluded(rc.build_bvh(tri * s), o * s, d, t_max=0.5 * s).tolist() == [False, False]
