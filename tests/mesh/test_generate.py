"""Generated meshes: closed, consistently oriented, converging to the surface they sample; files round-trip."""

import numpy as np
import pytest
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


@pytest.mark.notes("def-2.1.3")
def test_files_round_trip_and_sample_meshes(tmp_path):
    pytest.importorskip("trimesh")
    from fgraphics.mesh import io

    V, F = generate.torus(2.0, 0.5, 8, 6)
    for suffix in (".obj", ".ply", ".off"):
        io.save_mesh(tmp_path / f"torus{suffix}", V, F)
        V2, F2 = io.load_mesh(tmp_path / f"torus{suffix}")
        assert_allclose(V2, V, atol=1e-6)  # OBJ writes decimals
        assert np.array_equal(F2, F)
    with pytest.raises(ValueError, match="no such"):
        io.load_mesh(tmp_path / "missing.obj")
    pytest.importorskip("pymeshlab")
    V, F = io.load_mesh(io.sample_mesh_path("bunny.obj"))
    assert V.shape == (28088, 3) and F.shape == (56172, 3)
    with pytest.raises(ValueError, match="no sample mesh"):
        io.sample_mesh_path("teapot.obj")
