"""Def 2.1.3 topology: closed forms, non-manifold configurations, self-intersections, χ and genus."""

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from fgraphics.mesh import generate, topology

TETRA_F = np.array([[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]])


@pytest.mark.notes("def-2.1.3")
def test_tetrahedron_and_torus():
    assert len(topology.edges(TETRA_F)) == 6 and topology.euler_characteristic(TETRA_F) == 2
    assert topology.genus(TETRA_F) == 0 and topology.boundary_loops(TETRA_F) == []
    assert len(topology.boundary_vertices(TETRA_F)) == 0
    # one triangle: all three vertices; two triangles sharing edge {1, 2}: still all four
    assert topology.boundary_vertices([[0, 1, 2]]).tolist() == [0, 1, 2]
    assert topology.boundary_vertices([[0, 1, 2], [2, 1, 3]]).tolist() == [0, 1, 2, 3]
    V, F = generate.torus(2.0, 0.5, 10, 6)
    assert topology.euler_characteristic(F) == 0 and topology.genus(F) == 1
    assert topology.is_manifold(V, F).is_manifold


@pytest.mark.notes("def-2.1.3")
@given(st.integers(3, 12), st.integers(3, 12))
def test_generated_grids(nu, nv):
    V, F = generate.torus(2.0, 0.5, nu, nv)
    assert topology.euler_characteristic(F) == 0 and topology.genus(F) == 1
    V, F = generate.grid_mesh(lambda u, v: np.stack([u, v, u * v], -1), (0, 1), (0, 1), nu, nv)
    (loop,) = topology.boundary_loops(F)
    assert len(loop) == 2 * (nu - 1) + 2 * (nv - 1)  # the rim of the patch, once around
    assert topology.boundary_vertices(F).tolist() == sorted(loop.tolist())
    assert topology.euler_characteristic(F) == 1 and topology.genus(F) == 0
    E, counts, incidence = topology.edge_faces(F)
    assert np.sum(counts == 1) == len(loop) and incidence.shape == F.shape and np.all(counts <= 2)


@pytest.mark.notes("def-2.1.3")
def test_non_manifold_configurations():
    bowtie = np.array([[0, 1, 2], [0, 3, 4]])  # two fans meet at vertex 0
    assert list(topology.non_manifold_vertices(bowtie)) == [0]
    fin = np.r_[TETRA_F, [[0, 1, 4]]]  # edge {0, 1} in three faces
    assert topology.non_manifold_edges(fin).tolist() == [[0, 1]]
    V = np.r_[np.eye(3), [[0.0, 0, 0], [1.0, 1, 1]]][[3, 0, 1, 2, 4]]
    report = topology.is_manifold(V, fin)
    assert not report.is_manifold and "more than two faces" in report.reasons[0]
    with pytest.raises(ValueError, match="manifold"):
        topology.genus(fin)


@pytest.mark.notes("def-2.1.3")
def test_self_intersections():
    crossing = np.array([[0, 0, 0], [2, 0, 0], [0, 2, 0], [0.5, 0.5, -1], [0.5, 0.5, 1], [3, 3, 0.0]])
    assert topology.self_intersections(crossing, [[0, 1, 2], [3, 4, 5]]).tolist() == [[0, 1]]
    apart = crossing + np.r_[np.zeros((3, 3)), np.tile([0.0, 0, 5], (3, 1))]
    assert len(topology.self_intersections(apart, [[0, 1, 2], [3, 4, 5]])) == 0
    V, F = generate.uv_sphere(1.0, 8, 12)
    assert len(topology.self_intersections(V, F)) == 0  # neighbours share vertices: not intersections
    # two interpenetrating spheres: every crossing pair is found
    W = np.r_[V, V + [1.0, 0, 0]]
    G = np.r_[F, F + len(V)]
    pairs = topology.self_intersections(W, G)
    assert len(pairs) > 0 and np.all((pairs[:, 0] < len(F)) & (pairs[:, 1] >= len(F)))
    assert not topology.is_manifold(W, G).is_manifold


@pytest.mark.notes("def-2.1.3")
def test_bad_faces():
    with pytest.raises(ValueError, match=r"\[0, 3\)"):
        topology.is_manifold(np.eye(3), [[0, 1, 3]])
    with pytest.raises(ValueError, match="shape"):
        topology.edges([[0, 1]])
    with pytest.raises(ValueError, match="integer"):
        topology.edges([[0, 1, 2.5]])


@pytest.mark.notes("def-2.1.3")
def test_self_intersections_match_pymeshlab_in_general_position():
    # pymeshlab's self-intersecting face selection flags the faces of our crossing pairs exactly, for two spheres and
    # two tori overlapping in general position (no coincident vertices)
    pymeshlab = pytest.importorskip("pymeshlab")
    for V, F, shift in ((*generate.uv_sphere(1.0, 8, 12), [0.7, 0.2, 0.1]),
                        (*generate.torus(2.0, 0.6, 16, 8), [0.3, 0.5, 0.2])):
        W, G = np.r_[V, V + shift], np.r_[F, F + len(V)]
        ms = pymeshlab.MeshSet()
        ms.add_mesh(pymeshlab.Mesh(W, G.astype(np.int32)))
        ms.compute_selection_by_self_intersections_per_face()
        theirs = np.flatnonzero(ms.current_mesh().face_selection_array())
        assert len(theirs) > 50 and np.array_equal(np.unique(topology.self_intersections(W, G)), theirs)
