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


@pytest.mark.notes("def-2.1.3")
@pytest.mark.parametrize("name, text, refusal", [
    ("index.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 1 2 9\n", "line 5: vertex index 9 does not exist"),
    ("zero.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n", "line 4: vertex index 0 does not exist"),
    ("truncated.obj", "v 0 0 0\nv 1 0 0\nv 0 1\n", "line 3: a vertex needs three finite numbers"),
    ("nan.obj", "v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n", "line 2: a vertex needs three finite numbers"),
    ("edge.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 1 2\n", "line 5: a face needs three or more"),
    ("letters.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 x 3\n", "line 4: a face needs three or more"),
    ("truncated.off", "OFF\n3 2 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", "truncated: the header announces 3 vertices"),
    ("index.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 5\n", "line 6: a face needs a count"),
    ("header.off", "3 1 0\n0 0 0\n", "line 1: an OFF file starts with 'OFF'"),
    ("points.txt", "0 0 0\n1 0 0\n", "not a mesh format read here .* a point file"),
])
def test_a_damaged_mesh_file_is_refused_naming_the_line_at_fault(tmp_path, name, text, refusal):
    pytest.importorskip("trimesh")
    from fgraphics.mesh import io

    (tmp_path / name).write_text(text, encoding="utf-8")
    with pytest.raises(ValueError, match=refusal):
        io.load_mesh(tmp_path / name)


def test_polygons_negative_indices_and_texture_indices_are_read(tmp_path):
    pytest.importorskip("trimesh")
    from fgraphics.mesh import io

    # a quad (two triangles) with v/vt/vn corners, and a triangle by negative (relative) indices
    text = ("v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nvt 0 0\nvn 0 0 1\n"
            "f 1/1/1 2/1/1 3/1/1 4/1/1\nf -5 -4 -1\n")
    (tmp_path / "mixed.obj").write_text(text, encoding="utf-8")
    V, F = io.load_mesh(tmp_path / "mixed.obj")
    assert V.shape == (5, 3) and len(F) == 3
    assert {tuple(sorted(f)) for f in F.tolist()} >= {(0, 1, 4)}
