"""libigl's own cotangent-matrix test vectors (libigl/libigl, tests/include/igl/cotmatrix.cpp), on the unit cube
and the regular tetrahedron of its alternate corners, at the sizes libigl tests (1, 1e8, 1e-8). libigl's
``cotmatrix`` is fgraphics's stiffness C (negative semi-definite), as docs/conventions.md records."""

import numpy as np
import pytest

from fgraphics.mesh import generate, laplacian
from peers.vectors import Vector, close

FILE = "libigl/libigl: tests/include/igl/cotmatrix.cpp"
EPSILON = 1e-15  # libigl's own epsilon for these entries


def v(test, name, check):
    return Vector("libigl", f"{FILE}::{test}", name, check)


def _cube(scale):
    # every cube edge has two opposite 45° angles (½ cot = ½ each): weight 1; a face diagonal two 90° angles:
    # weight 0. Each corner has three cube edges, so C_ii = −3, and rows and columns sum to 0
    V, F = generate.cube(1.0)
    C = laplacian.cotangent_laplacian(V * scale, F).toarray()
    close(np.diag(C), -3.0, EPSILON)
    close(C.sum(axis=0), 0, EPSILON)
    close(C.sum(axis=1), 0, EPSILON)


def _tetrahedron(scale):
    # the regular tetrahedron of side √2 on alternate cube corners: every angle 60°, C_ii = −3/tan 60° = −√3; a
    # vertex in no face has C_ii = 0
    V = np.array([[0.0, 0, 0], [1, 1, 0], [1, 0, 1], [0, 1, 1], [1, 1, 1]]) * scale
    F = np.array([[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]])
    C = laplacian.cotangent_laplacian(V, F).toarray()
    close(np.diag(C), [-3 / np.tan(np.pi / 3)] * 4 + [0], EPSILON * 4)
    close(C.sum(axis=1), 0, EPSILON * 4)


VECTORS = [
    *[v("TEST(cotmatrix, cube)", f"cube × {s:g}", (lambda s=s: _cube(s))) for s in (1.0, 1e8, 1e-8)],
    *[v("TEST(cotmatrix, tetrahedron)", f"tetrahedron × {s:g}", (lambda s=s: _tetrahedron(s)))
      for s in (1.0, 1e8, 1e-8)],
]


@pytest.mark.parametrize("vector", VECTORS, ids=lambda x: x.name)
def test_libigl_vector(vector):
    vector.check()
