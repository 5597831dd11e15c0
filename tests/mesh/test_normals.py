"""Face areas, face normals and vertex normals: closed forms, invariances, oracles' conventions, bad input."""

import numpy as np
import pytest
from hypothesis import given
from numpy.testing import assert_allclose
from strategies import rotations

from fgraphics.mesh import generate, normals

TETRA = (np.array([[0.0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]]),
         np.array([[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]]))


@pytest.mark.notes("sec-1.6.1-vertex-normals")
def test_unit_tetrahedron():
    # faces: three right triangles of area ½ with normals −x, −y, −z and the slanted face of area √3/2, (1,1,1)/√3
    V, F = TETRA
    assert_allclose(normals.face_areas(V, F), [0.5, 0.5, 0.5, np.sqrt(3) / 2])
    assert_allclose(normals.face_normals(V, F), [[0, 0, -1], [0, -1, 0], [-1, 0, 0], np.ones(3) / np.sqrt(3)],
                    atol=1e-16)
    # the origin touches the three right triangles, all weights equal: −(1, 1, 1)/√3 for every weighting
    for w in ("area", "angle", "uniform"):
        assert_allclose(normals.vertex_normals(V, F, w)[0], -np.ones(3) / np.sqrt(3), atol=1e-15)
    # vertex (1, 0, 0): faces −z (angle π/4), −y (π/4) and the slanted one (π/3); area weights ½, ½, √3/2
    n = np.array([0, -0.5, -0.5]) + np.sqrt(3) / 2 * np.ones(3) / np.sqrt(3)
    assert_allclose(normals.vertex_normals(V, F, "area")[1], n / np.linalg.norm(n), atol=1e-15)
    n = np.pi / 4 * np.array([0, -1.0, -1.0]) + np.pi / 3 * np.ones(3) / np.sqrt(3)
    assert_allclose(normals.vertex_normals(V, F, "angle")[1], n / np.linalg.norm(n), atol=1e-15)


@pytest.mark.notes("sec-1.6.1-vertex-normals")
def test_sphere_normals_converge_to_the_radial_direction():
    errors = []
    for k in (8, 16, 32):
        V, F = generate.uv_sphere(2.0, k, 2 * k)
        errors.append(np.max(np.linalg.norm(normals.vertex_normals(V, F, "angle") - V / 2.0, axis=1)))
    assert errors[0] > errors[1] > errors[2] and errors[2] < 1e-2  # second order on the symmetric rings


@pytest.mark.notes("sec-1.6.1-vertex-normals")
@given(rotations())
def test_normals_rotate_with_the_mesh(R):
    V, F = generate.bumpy_torus(10, 6)
    for w in ("area", "angle", "uniform"):
        assert_allclose(normals.vertex_normals(V @ R.T, F, w), normals.vertex_normals(V, F, w) @ R.T, atol=1e-12)
    assert_allclose(normals.face_areas(V @ R.T + 3.0, F), normals.face_areas(V, F), rtol=1e-12)


@pytest.mark.notes("sec-1.6.1-vertex-normals")
def test_closed_surfaces_have_zero_total_vector_area():
    # Σ A_f n_f = 0 on a closed surface (divergence theorem), so the face normals are consistently oriented
    for V, F in (generate.uv_sphere(1.0, 7, 11), generate.torus(2.0, 0.7, 13, 9), generate.bumpy_torus(12, 7)):
        total = normals.face_areas(V, F) @ normals.face_normals(V, F)
        assert np.linalg.norm(total) < 1e-12 * normals.face_areas(V, F).sum()


@pytest.mark.notes("sec-1.6.1-vertex-normals")
def test_bad_meshes():
    V = np.array([[0.0, 0, 0], [1, 0, 0], [2, 0, 0], [5, 5, 5]])
    with pytest.raises(ValueError, match="degenerate"):
        normals.face_normals(V, [[0, 1, 2]])
    with pytest.raises(ValueError, match="in no face"):
        normals.vertex_normals(np.r_[TETRA[0], [[9.0, 9, 9]]], TETRA[1])
    with pytest.raises(ValueError, match="weighting"):
        normals.vertex_normals(*TETRA, "cotangent")
    with pytest.raises(ValueError, match=r"\[0, 4\)"):
        normals.face_areas(TETRA[0], [[0, 1, 7]])
    with pytest.raises(ValueError, match="finite"):
        normals.face_areas(np.full((3, 3), np.nan), [[0, 1, 2]])
