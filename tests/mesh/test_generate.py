"""Generated meshes: closed, consistently oriented, converging to the surface they sample; files round-trip."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from numpy.testing import assert_allclose

from fgraphics.mesh import generate


def _euler_characteristic(V, F):
    edges = np.unique(np.sort(np.concatenate([F[:, [0, 1]], F[:, [1, 2]], F[:, [2, 0]]]), axis=1), axis=0)
    return len(V) - len(edges) + len(F)


def _volume(V, F):
    a, b, c = V[F[:, 0]], V[F[:, 1]], V[F[:, 2]]
    return np.einsum("ij,ij->", a, np.cross(b, c)) / 6


@pytest.mark.notes("def-2.1.3")
def test_sphere_and_torus_are_closed_and_outward():
    V, F = generate.uv_sphere(1.5, 24, 48)
    assert _euler_characteristic(V, F) == 2
    assert_allclose(_volume(V, F), 4 / 3 * np.pi * 1.5**3, rtol=1e-2)  # inscribed polyhedron: O(h²) short
    assert _volume(V, F) < 4 / 3 * np.pi * 1.5**3
    V, F = generate.torus(2.0, 0.5, 64, 32)
    assert _euler_characteristic(V, F) == 0
    assert_allclose(_volume(V, F), 2 * np.pi**2 * 2.0 * 0.5**2, rtol=1e-2)
    V, F = generate.bumpy_torus()
    assert _euler_characteristic(V, F) == 0 and _volume(V, F) > 0


@pytest.mark.notes("def-2.1.3")
def test_cube_is_closed_either_way_round():
    V, F = generate.cube(0.5)
    assert _euler_characteristic(V, F) == 2 and len(F) == 12
    assert_allclose(_volume(V, F), 1.0, rtol=1e-15)  # outward: the signed volume is +1
    V, F = generate.cube(0.5, inward=True)
    assert_allclose(_volume(V, F), -1.0, rtol=1e-15)
    with pytest.raises(ValueError, match="half"):
        generate.cube(0.0)


@pytest.mark.notes("def-2.1.3")
def test_open_grid_patch():
    V, F = generate.grid_mesh(lambda u, v: np.stack([u, v, u * v], -1), (0, 1), (0, 2), 4, 5)
    assert V.shape == (20, 3) and F.shape == (2 * 3 * 4, 3)
    assert _euler_characteristic(V, F) == 1  # a disk
    assert_allclose(V[-1], [1, 2, 2])


@pytest.mark.notes("def-2.1.3")
def test_bad_arguments():
    for bad in (lambda: generate.uv_sphere(-1.0), lambda: generate.torus(1.0, 2.0), lambda: generate.uv_sphere(1.0, 1),
                lambda: generate.grid_mesh(lambda u, v: np.stack([u, v], -1), (0, 1), (0, 1), 3, 3)):
        with pytest.raises(ValueError):
            bad()


# the solids' closed forms: (V, E, F of the triangulation, the volume of the solid inscribed in the unit sphere)
_A_ICOSAHEDRON = 4 / np.sqrt(10 + 2 * np.sqrt(5))  # the edge of each solid in the unit sphere
_A_DODECAHEDRON = 4 / (np.sqrt(3) * (1 + np.sqrt(5)))
PLATONIC = {"tetrahedron": (4, 6, 4, 8 / (9 * np.sqrt(3))), "cube": (8, 18, 12, 8 / (3 * np.sqrt(3))),
            "octahedron": (6, 12, 8, 4 / 3),
            "icosahedron": (12, 30, 20, 5 / 12 * (3 + np.sqrt(5)) * _A_ICOSAHEDRON**3),
            "dodecahedron": (20, 54, 36, (15 + 7 * np.sqrt(5)) / 4 * _A_DODECAHEDRON**3)}


@pytest.mark.notes("def-2.1.3")
@pytest.mark.parametrize("name", PLATONIC)
def test_platonic_solids_are_closed_outward_and_regular(name):
    n_vertices, n_edges, n_faces, volume = PLATONIC[name]
    V, F = generate.platonic(name)
    edges = np.unique(np.sort(np.concatenate([F[:, [0, 1]], F[:, [1, 2]], F[:, [2, 0]]]), axis=1), axis=0)
    assert (len(V), len(edges), len(F)) == (n_vertices, n_edges, n_faces) and _euler_characteristic(V, F) == 2
    assert_allclose(np.linalg.norm(V, axis=1), 1.0, rtol=1e-15)  # inscribed in the unit sphere
    assert_allclose(_volume(V, F), volume, rtol=1e-12)  # outward faces: the signed volume is the solid's
    lengths = np.linalg.norm(V[edges[:, 0]] - V[edges[:, 1]], axis=1)
    shortest = lengths.min()  # the solid's edges all have one length; the diagonals that split faces are longer
    assert np.sum(np.isclose(lengths, shortest, rtol=1e-12)) == {"cube": 12, "dodecahedron": 30}.get(name, len(edges))


@settings(max_examples=20, deadline=None)
@given(st.sampled_from(sorted(PLATONIC)), st.floats(1e-3, 1e3))
def test_a_platonic_solid_scales_with_its_radius(name, radius):
    V1, F1 = generate.platonic(name)
    V, F = generate.platonic(name, radius)
    assert np.array_equal(F, F1) and np.allclose(V, radius * V1, rtol=1e-14, atol=0)


def test_platonic_refuses_an_unknown_solid():
    with pytest.raises(ValueError, match="icosahedron"):
        generate.platonic("icosahedra")


def test_fgraphics_mesh_re_exports_every_public_function_of_its_modules():
    import fgraphics.mesh as mesh

    for module in (mesh.curvature, mesh.generate, mesh.io, mesh.laplacian, mesh.normals, mesh.topology):
        for name in module.__all__:
            assert getattr(mesh, name) is getattr(module, name) and name in mesh.__all__
