"""Mitsuba 3's own warp test vectors (mitsuba-renderer/mitsuba3, src/core/tests/test_warp.py): fgraphics's warps
are Mitsuba's (concentric disk, lifted to the hemisphere; z up), so the values carry over unchanged. Mitsuba
compares with drjit's allclose (rtol 1e-5, atol 1e-8, or the atol given); its float32 warps set that, float64 here
holds them to rounding."""

import numpy as np
import pytest

from fgraphics.rendering import sampling as S
from peers.vectors import EXACT, Vector, close

FILE = "mitsuba-renderer/mitsuba3: src/core/tests/test_warp.py"
P0, P1, P2 = np.array([0.0, 0, 0]), np.array([1.0, 0, 0]), np.array([0.0, 1, 0])


def v(test, name, check):
    return Vector("Mitsuba 3", f"{FILE}::{test}", name, check)


def _inverse(forward, inverse):
    """Mitsuba's check_inverse: the 10 × 10 grid of linspace(1e-6, 1 − 1e-6) maps back to itself (its atol 1e-5
    is for float32; here 1e-9, the conditioning of the inverse at the grid's edge)."""
    g = np.linspace(1e-6, 1 - 1e-6, 10)
    u = np.stack(np.meshgrid(g, g, indexing="ij"), -1).reshape(-1, 2)
    return lambda: close(inverse(forward(u)), u, 1e-9)


VECTORS = [
    v("test_square_to_uniform_disk_concentric", "(0, 0) ↦ (−1/√2, −1/√2)",
      lambda: close(S.square_to_disk_concentric([0.0, 0]), [-1 / np.sqrt(2), -1 / np.sqrt(2)], EXACT)),
    v("test_square_to_uniform_disk_concentric", "(½, ½) ↦ 0",
      lambda: close(S.square_to_disk_concentric([0.5, 0.5]), [0, 0], 0)),
    v("test_square_to_uniform_disk_concentric", "inverse on the grid",
      _inverse(S.square_to_disk_concentric, S.disk_concentric_to_square)),
    *[v("test_square_to_uniform_triangle", f"{u} ↦ {x}",
        (lambda u=u, x=x: close(S.sample_uniform_triangle(np.array(u, float), P0, P1, P2), x + [0], EXACT)))
      for u, x in (([0, 0], [0, 0]), ([0, 0.1], [0, 0.1]), ([0, 1], [0, 1]), ([1, 0], [1, 0]), ([1, 0.5], [1, 0]),
                   ([1, 1], [1, 0]))],
    v("test_square_to_uniform_triangle", "inverse on the grid",
      _inverse(lambda u: S.sample_uniform_triangle(u, P0, P1, P2),
               lambda x: S.invert_uniform_triangle(x, P0, P1, P2))),
    *[v("test_square_to_uniform_sphere_vec", f"{u} ↦ {w}",
        (lambda u=u, w=w: close(S.sample_uniform_sphere(np.array(u, float)), w, EXACT)))
      for u, w in (([0, 0], [0, 0, 1]), ([0, 1], [0, 0, -1]), ([0.5, 0.5], [-1, 0, 0]))],
    v("test_square_to_uniform_sphere_vec", "inverse on the grid",
      _inverse(S.sample_uniform_sphere, S.invert_uniform_sphere)),
    *[v("test_square_to_uniform_hemisphere", f"{u} ↦ {w}",
        (lambda u=u, w=w: close(S.sample_uniform_hemisphere(np.array(u, float)), w, EXACT)))
      for u, w in (([0.5, 0.5], [0, 0, 1]), ([0, 0.5], [-1, 0, 0]))],
    v("test_square_to_uniform_hemisphere", "inverse on the grid",
      _inverse(S.sample_uniform_hemisphere, S.invert_uniform_hemisphere)),
    *[v("test_square_to_cosine_hemisphere", f"{u} ↦ {w}",
        (lambda u=u, w=w: close(S.sample_cosine_hemisphere(np.array(u, float)), w, EXACT)))
      for u, w in (([0.5, 0.5], [0, 0, 1]), ([0.5, 0], [0, -1, 0]))],
    v("test_square_to_cosine_hemisphere", "inverse on the grid",
      _inverse(S.sample_cosine_hemisphere, S.invert_cosine_hemisphere)),
]


@pytest.mark.parametrize("vector", VECTORS, ids=lambda x: x.name)
def test_mitsuba_vector(vector):
    vector.check()
