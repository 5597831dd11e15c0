"""Mesh and point files (fgraphics.mesh.io): OBJ, PLY and OFF round trips, pymeshlab's sample meshes, point files
read as written, and the refusals."""

import numpy as np
import pytest
from numpy.testing import assert_allclose

from fgraphics.mesh import generate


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


@pytest.mark.notes("def-2.1.4")
def test_point_files_are_read_as_written(tmp_path):
    pytest.importorskip("trimesh")
    from fgraphics.mesh import io

    X = np.array([[0.5, -1.0, 2.0], [1e-300, 3.0, -4.5], [1e300, 0.0, 1.0]])
    (tmp_path / "a.xyz").write_text("# x y z\n" + "".join(f"{a!r} {b!r} {c!r}\n" for a, b, c in X.tolist()))
    (tmp_path / "b.csv").write_text("".join(f"{a!r},{b!r},{c!r}\n" for a, b, c in X.tolist()))
    (tmp_path / "c.obj").write_text("".join(f"v {a!r} {b!r} {c!r}\n" for a, b, c in X.tolist()))  # vertices only
    for name in ("a.xyz", "b.csv", "c.obj"):
        assert np.array_equal(io.load_points(tmp_path / name), X), name
    (tmp_path / "bad.txt").write_text("1 2\n3 4\n")
    for bad in ("bad.txt", "missing.xyz"):
        with pytest.raises(ValueError):
            io.load_points(tmp_path / bad)
    (tmp_path / "nan.txt").write_text("1 2 nan\n")
    with pytest.raises(ValueError):
        io.load_points(tmp_path / "nan.txt")
