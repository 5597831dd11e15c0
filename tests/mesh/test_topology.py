"""Def 2.1.3 topology: closed forms, non-manifold configurations, self-intersections, χ and genus."""

import numpy as np
import pytest
from hypothesis import assume, event, given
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
def test_self_intersections_by_shared_corners():
    # no shared corner, coplanar: overlapping triangles meet, disjoint ones do not
    V = np.array([[0, 0, 0], [2, 0, 0], [0, 2, 0], [0.5, 0.5, 0], [3, 0.5, 0], [0.5, 3, 0], [5, 5, 0], [6, 5, 0],
                  [5, 6, 0.0]])
    assert topology.self_intersections(V, [[0, 1, 2], [3, 4, 5]]).tolist() == [[0, 1]]
    assert len(topology.self_intersections(V, [[0, 1, 2], [6, 7, 8]])) == 0
    # one shared corner: a face of the fan at the origin pierces another, and a flat fan does not
    V = np.array([[0, 0, 0], [2, 0, 0], [0, 2, 0], [1, 0.5, -1], [1, 0.5, 1], [-2, 0, 0], [0, -2, 0.0]])
    assert topology.self_intersections(V, [[0, 1, 2], [0, 3, 4]]).tolist() == [[0, 1]]
    assert len(topology.self_intersections(V, [[0, 1, 2], [0, 5, 6]])) == 0
    # two shared corners: folded onto each other (dihedral angle 0) meets, a flat hinge does not
    V = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0.2, 0.3, 0], [0.2, -0.3, 0.0]])
    assert topology.self_intersections(V, [[0, 1, 2], [1, 0, 3]]).tolist() == [[0, 1]]
    assert len(topology.self_intersections(V, [[0, 1, 2], [1, 0, 4]])) == 0
    # three: a duplicated face
    assert topology.self_intersections(V, [[0, 1, 2], [2, 0, 1]]).tolist() == [[0, 1]]
    V, F = generate.grid_mesh(lambda u, v: np.stack([u, v, 0 * u], -1), (0, 1), (0, 1), 5, 4)
    assert len(topology.self_intersections(V, F)) == 0


def _meet_margin(P, Q, shared=0):
    """Independent oracle (a linear programme): the largest s with a common point Σλ_a P_a = Σμ_b Q_b, Σλ = Σμ = 1,
    and every barycentric ≥ s, except those of the shared corner P[0] = Q[0] (≥ 0) when shared = 1. s > 0: they
    meet (beyond the shared corner); s < 0: they do not; s ≈ 0: touching, ill-conditioned."""
    from scipy.optimize import linprog

    A_eq = np.zeros((5, 7))
    A_eq[:3, :3], A_eq[:3, 3:6] = P.T, -Q.T
    A_eq[3, :3] = A_eq[4, 3:6] = 1
    A_ub = np.zeros((6, 7))
    A_ub[:, :6] = -np.eye(6)
    A_ub[:, 6] = 1
    if shared:
        A_ub[[0, 3], 6] = 0  # the shared corner's barycentrics only ≥ 0
    res = linprog(np.r_[np.zeros(6), -1.0], A_ub=A_ub, b_ub=np.zeros(6), A_eq=A_eq, b_eq=[0, 0, 0, 1, 1],
                  bounds=[(None, None)] * 6 + [(-1, 1)], method="highs")
    return -res.fun if res.status == 0 else -1.0


_corner = st.tuples(*[st.floats(-1, 1, allow_subnormal=False)] * 3)


@given(st.lists(_corner, min_size=6, max_size=6), st.integers(0, 1), st.booleans())
def test_self_intersections_agree_with_a_linear_programme(corners, shared, flat):
    # two random triangles, disjoint or sharing corner 0, in general position or in one plane (z = 0):
    # self_intersections says they meet iff the LP's common point exists with margin; touching configurations
    # (|margin| ≤ 1e-7) are ill-posed for both and skipped
    P, Q = np.array(corners[:3]), np.array(corners[3:])
    if flat:
        P[:, 2] = Q[:, 2] = 0.0
    if shared:
        Q[0] = P[0]
    for T in (P, Q):
        assume(np.linalg.norm(np.cross(T[1] - T[0], T[2] - T[0])) > 1e-3)
    margin = _meet_margin(P, Q, shared)
    assume(abs(margin) > 1e-7)
    V = np.r_[P, Q[shared:]]
    F = np.array([[0, 1, 2], [0, 3, 4] if shared else [3, 4, 5]])
    event(f"meet={margin > 0}, coplanar={np.linalg.svd(np.r_[P, Q] - P[0], compute_uv=False)[-1] < 1e-12}")
    assert (len(topology.self_intersections(V, F)) == 1) == (margin > 0)


@pytest.mark.notes("def-2.1.3")
def test_bad_faces():
    with pytest.raises(ValueError, match=r"\[0, 3\)"):
        topology.is_manifold(np.eye(3), [[0, 1, 3]])
    with pytest.raises(ValueError, match="shape"):
        topology.edges([[0, 1]])
    with pytest.raises(ValueError, match="integer"):
        topology.edges([[0, 1, 2.5]])
    # negative indices are refused everywhere (numpy would wrap them round to the last vertices)
    for f in (topology.euler_characteristic, topology.genus, topology.edges, topology.boundary_vertices,
              topology.non_manifold_vertices):
        with pytest.raises(ValueError, match="non-negative, got -1 in face 0"):
            f([[0, 1, -1]])
    with pytest.raises(ValueError, match="repeats a vertex"):
        topology.euler_characteristic([[0, 1, 2], [2, 3, 3]])
    for f in (topology.euler_characteristic, topology.genus):  # counts of nothing: refused, not 0
        with pytest.raises(ValueError, match="at least one face"):
            f(np.zeros((0, 3), dtype=int))
    assert topology.edges(np.zeros((0, 3), dtype=int)).shape == (0, 2)  # lists of nothing: empty


@pytest.mark.notes("def-2.1.3")
def test_self_intersections_match_pymeshlab_in_general_position():
    # pymeshlab's self-intersecting face selection flags the faces of our crossing pairs exactly, for two spheres and
    # two tori overlapping in general position (no coincident vertices)
    pymeshlab = pytest.importorskip("pymeshlab")
    # two spheres and two tori overlapping in general position (no coincident vertices), and a bumpy torus whose
    # faces pierce faces they share a corner with, alone and overlapping a rotated copy
    def selected(W, G):
        ms = pymeshlab.MeshSet()
        ms.add_mesh(pymeshlab.Mesh(W, G.astype(np.int32)))
        ms.compute_selection_by_self_intersections_per_face()
        return np.flatnonzero(ms.current_mesh().face_selection_array())

    quarter_turn = np.array([[1.0, 0, 0], [0, 0, -1], [0, 1, 0]])
    bumpy = generate.bumpy_torus(14, 8)
    for V, F, R, shift in ((*generate.uv_sphere(1.0, 8, 12), np.eye(3), [0.7, 0.2, 0.1]),
                           (*generate.torus(2.0, 0.6, 16, 8), np.eye(3), [0.3, 0.5, 0.2]),
                           (*bumpy, quarter_turn, [0.5, 0.1, 0.05])):
        W, G = np.r_[V, V @ R.T + shift], np.r_[F, F + len(V)]
        theirs = selected(W, G)
        assert len(theirs) > 50 and np.array_equal(np.unique(topology.self_intersections(W, G)), theirs)
    pairs = topology.self_intersections(*bumpy)
    assert len(pairs) == 6 and np.array_equal(np.unique(pairs), selected(*bumpy))
    # touching at coincident vertices (different indices): we count the contact; pymeshlab counts some of it (a face
    # touching others at one corner only is flagged in some processes and not in others: 64 or 65 faces)
    V, F = generate.uv_sphere(1.0, 8, 12)
    W, G = np.r_[V, V + [1.0, 0, 0]], np.r_[F, F + len(V)]
    pairs, theirs = topology.self_intersections(W, G), selected(W, G)
    extra = np.setdiff1d(np.unique(pairs), theirs)
    assert len(theirs) >= 64 and np.all(np.isin(theirs, pairs)) and len(extra) <= 1
    for a, b in pairs[np.isin(pairs, extra).any(1)]:
        assert len(np.unique(np.r_[W[G[a]], W[G[b]]].round(12), axis=0)) == 5  # they touch at one common corner
