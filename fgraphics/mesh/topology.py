"""Topology of a triangle mesh (Def 2.1.3): edges, edge–face incidence, boundary loops, non-manifold edges and
vertices, self-intersections, the Euler characteristic and the genus.

Conventions: faces are int index triples into V (:func:`fgraphics._validate.faces` checks the range); an edge is
an unordered pair (i < j); a boundary edge has one face, a manifold interior edge two, a non-manifold edge more.
A vertex is non-manifold when its faces form more than one fan (edge-connected around it) — the notes' "incident
to two fans". Self-intersections are reported for pairs of faces that share no vertex and cross transversally
(an edge of one passes through the other); coplanar overlaps are not detected.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .. import _validate as v

__all__ = [
    "edges",
    "edge_faces",
    "boundary_vertices",
    "boundary_loops",
    "non_manifold_edges",
    "non_manifold_vertices",
    "self_intersections",
    "euler_characteristic",
    "genus",
    "is_manifold",
    "ManifoldReport",
]


def _half_edges(F: np.ndarray):
    """(face, a, b) for the three directed edges a → b of each face, and the unordered edge as one int64 code
    min · n + max (n = the largest index + 1), which sorts and compares ten times faster than index pairs."""
    a = F.reshape(-1)
    b = F[:, [1, 2, 0]].reshape(-1)
    face = np.repeat(np.arange(len(F)), 3)
    n = int(F.max()) + 1 if F.size else 1
    return face, a, b, np.minimum(a, b) * n + np.maximum(a, b)


def _decode(code: np.ndarray, F: np.ndarray) -> np.ndarray:
    n = int(F.max()) + 1 if F.size else 1
    return np.stack([code // n, code % n], -1)


def edges(F) -> np.ndarray:
    """The unique undirected edges {i, j}, i < j, as an ``(m, 2)`` int array in lexicographic order.

    Notes: Definition 2.1.3 (E ⊂ V², the edges of the mesh graph).
    """
    F = v.faces(F, "F")
    return _decode(np.unique(_half_edges(F)[3]), F)


def edge_faces(F) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(E, counts, incidence): the edges, how many faces each has, and for each face corner-edge (f, k) — the
    edge from corner k to corner k+1 — the index of its edge in E, ``(n_faces, 3)``.

    Notes: Definition 2.1.3 (edge–face incidence).
    """
    F = v.faces(F, "F")
    _, _, _, key = _half_edges(F)
    codes, inverse, counts = np.unique(key, return_inverse=True, return_counts=True)
    return _decode(codes, F), counts, inverse.reshape(-1, 3)


def _single(k: np.ndarray) -> np.ndarray:
    """Whether each entry of the sorted ``k`` occurs once: it differs from both neighbours."""
    single = np.ones(len(k), dtype=bool)
    single[1:] &= k[1:] != k[:-1]
    single[:-1] &= k[:-1] != k[1:]
    return single


def _occurs_once(key: np.ndarray) -> np.ndarray:
    """Whether each entry of ``key`` occurs exactly once in it: an argsort and :func:`_single` (``np.unique``'s
    inverse costs several times as much)."""
    order = np.argsort(key)
    out = np.empty(len(key), dtype=bool)
    out[order] = _single(key[order])
    return out


def boundary_vertices(F) -> np.ndarray:
    """The sorted vertices on a boundary edge (an edge with one incident face).

    Notes: Definition 2.1.3 (boundary edges); the vertices where §1.6.1's angle deficit takes π − Σθ.
    """
    F = v.faces(F, "F")
    k = np.sort(_half_edges(F)[3])
    return np.unique(_decode(k[_single(k)], F))


def boundary_half_edges(F: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(start, end) of the boundary edges, each directed as its one face runs; ``ValueError`` when a vertex starts
    two of them (the boundary is then not a set of simple loops). ``F`` already checked."""
    _, a, b, key = _half_edges(F)
    boundary = _occurs_once(key)
    start, end = a[boundary], b[boundary]
    if len(np.unique(start)) != len(start):
        raise ValueError("F: a vertex has two outgoing boundary edges (the boundary is not a set of simple loops)")
    return start, end


def boundary_loops(F) -> list[np.ndarray]:
    """The boundary as closed vertex loops, each in the direction of its faces' orientation.

    Notes: Definition 2.1.3; an edge with one incident face is a boundary edge. ``ValueError`` when the boundary
    is not a set of simple loops (a vertex with more than one outgoing boundary edge: non-manifold boundary).
    """
    start, end = boundary_half_edges(v.faces(F, "F"))
    following = dict(zip(start.tolist(), end.tolist()))
    loops, seen = [], set()
    for s in start.tolist():
        if s in seen:
            continue
        loop = [s]
        seen.add(s)
        while following[loop[-1]] != s:
            loop.append(following[loop[-1]])
            seen.add(loop[-1])
        loops.append(np.array(loop))
    return loops


def non_manifold_edges(F) -> np.ndarray:
    """Edges with more than two incident faces, ``(k, 2)``.

    Notes: Definition 2.1.3 ("a non-manifold edge has more than two incident triangles").
    """
    E, counts, _ = edge_faces(F)
    return E[counts > 2]


def non_manifold_vertices(F, n_vertices: int | None = None) -> np.ndarray:
    """Vertices whose incident faces form more than one fan (edge-connected component around the vertex).

    Notes: Definition 2.1.3 ("a non-manifold vertex is incident to two fans of triangles"). Corners (f, v) of one
    vertex are joined when their faces share an edge through v; a vertex with several components is non-manifold.
    """
    F = v.faces(F, "F", n_vertices)
    label = _corner_fans(F)
    pairs = np.unique(np.stack([F.reshape(-1), label], -1), axis=0)
    fans = np.bincount(pairs[:, 0], minlength=int(F.max()) + 1 if F.size else 0)
    return np.flatnonzero(fans > 1)


def _corners(F: np.ndarray):
    """The corners (3f + k) of the start and the end vertex of each half-edge of :func:`_half_edges`."""
    face = np.repeat(np.arange(len(F)), 3)
    return face * 3 + np.tile(np.arange(3), len(F)), face * 3 + np.tile([1, 2, 0], len(F))


def _corner_fans(F: np.ndarray) -> np.ndarray:
    """A fan label for each corner (3f + k): corners of one vertex are in one fan when their faces are joined,
    around the vertex, by edges through it."""
    from scipy.sparse import coo_matrix
    from scipy.sparse.csgraph import connected_components

    face, a, b, key = _half_edges(F)
    corner_a, corner_b = _corners(F)
    order = np.argsort(key, kind="stable")
    k_sorted = key[order]
    same = k_sorted[1:] == k_sorted[:-1]
    first, second = order[:-1][same], order[1:][same]

    def corner_at(h, vertex):
        """The corner of ``vertex`` in the face of half-edge h (its start a or its end b)."""
        return np.where(a[h] == vertex, corner_a[h], corner_b[h])

    # half-edges first and second share the edge {x, y}: join the corners of x in both faces, and of y in both
    x, y = np.minimum(a[first], b[first]), np.maximum(a[first], b[first])
    rows = np.concatenate([corner_at(first, x), corner_at(first, y)])
    cols = np.concatenate([corner_at(second, x), corner_at(second, y)])
    n = 3 * len(F)
    return connected_components(coo_matrix((np.ones(len(rows)), (rows, cols)), shape=(n, n)), directed=False)[1]


def boundary_turns(F: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(v, w, u) for each boundary edge v → w (directed as its face runs): u → v is the boundary edge that enters
    v in the same fan — so a vertex where several boundary fans meet has one turn per fan. ``F`` already checked;
    ``ValueError`` where a fan's faces disagree in orientation (two boundary edges leave v in it)."""
    _, a, b, key = _half_edges(F)
    h = np.flatnonzero(_occurs_once(key))
    corner_a, corner_b = _corners(F)
    label = _corner_fans(F)
    leaving, entering = label[corner_a[h]], label[corner_b[h]]  # the fan of v on v → w, and on u → v
    if len(np.unique(leaving)) != len(leaving) or len(np.unique(entering)) != len(entering):
        raise ValueError("F: faces around a boundary vertex disagree in orientation (two boundary edges leave it "
                         "in one fan)")
    start_of_entering = np.full(len(label), -1)
    start_of_entering[entering] = a[h]
    return a[h], b[h], start_of_entering[leaving]


def _segments_cross_triangles(p, q, A, B, C, eps=1e-12):
    """Whether the segment p → q meets the triangle ABC in its interior (Möller–Trumbore), vectorised."""
    d = q - p
    e1, e2 = B - A, C - A
    h = np.cross(d, e2)
    det = np.sum(e1 * h, -1)
    ok = np.abs(det) > eps * np.linalg.norm(e1, axis=-1) * np.linalg.norm(e2, axis=-1) * np.linalg.norm(d, axis=-1)
    inv = np.where(ok, 1.0 / np.where(ok, det, 1.0), 0.0)
    s = p - A
    u = np.sum(s * h, -1) * inv
    qv = np.cross(s, e1)
    w = np.sum(d * qv, -1) * inv
    t = np.sum(e2 * qv, -1) * inv
    return ok & (u >= 0) & (w >= 0) & (u + w <= 1) & (t >= 0) & (t <= 1)


def self_intersections(V, F) -> np.ndarray:
    """Pairs of faces (i < j) that share no vertex and intersect transversally, ``(k, 2)``.

    Notes: Definition 2.1.3 (a 2-manifold mesh has no self-intersections). Candidate pairs come from a KD-tree on
    the face centroids (radius: twice the largest centroid-to-corner distance), then an AABB overlap test, then
    segment–triangle tests of each face's three edges against the other face: O(F log F), not O(F²).
    """
    from scipy.spatial import cKDTree

    V = v.vectors(V, "V", 3)
    F = v.faces(F, "F", len(V))
    if len(F) < 2:
        return np.zeros((0, 2), dtype=np.int64)
    T = V[F]  # (n, 3, 3)
    centroid = T.mean(1)
    reach = np.max(np.linalg.norm(T - centroid[:, None], axis=-1))
    pairs = cKDTree(centroid).query_pairs(2 * reach, output_type="ndarray")
    if len(pairs) == 0:
        return np.zeros((0, 2), dtype=np.int64)
    i, j = pairs[:, 0], pairs[:, 1]
    lo, hi = T.min(1), T.max(1)
    overlap = np.all((lo[i] <= hi[j]) & (lo[j] <= hi[i]), axis=1)
    shared = (F[i][:, :, None] == F[j][:, None, :]).any(axis=(1, 2))
    i, j = i[overlap & ~shared], j[overlap & ~shared]
    hit = np.zeros(len(i), dtype=bool)
    for first, other in ((i, j), (j, i)):
        for k in range(3):
            p, q = T[first, k], T[first, (k + 1) % 3]
            hit |= _segments_cross_triangles(p, q, T[other, 0], T[other, 1], T[other, 2])
    out = np.stack([i[hit], j[hit]], -1)
    return out[np.lexsort((out[:, 1], out[:, 0]))] if len(out) else np.zeros((0, 2), dtype=np.int64)


def euler_characteristic(F) -> int:
    """χ = V − E + F, counting the vertices the faces reference.

    Notes: Definition 2.1.3 (the mesh graph); χ = 2 − 2g − b for a connected orientable surface.
    """
    F = v.faces(F, "F")
    return int(len(np.unique(F)) - len(edges(F)) + len(F))


def genus(F) -> int:
    """g = (2c − χ − b)/2 with c connected components and b boundary loops (orientable manifold meshes).

    Notes: Definition 2.1.3; sphere 0, torus 1. ``ValueError`` for a non-manifold mesh.
    """
    from scipy.sparse import coo_matrix
    from scipy.sparse.csgraph import connected_components

    F = v.faces(F, "F")
    if len(non_manifold_edges(F)) or len(non_manifold_vertices(F)):
        raise ValueError("F: the genus is defined here for manifold meshes (non-manifold edges or vertices found)")
    E = edges(F)
    n = int(F.max()) + 1
    c = connected_components(coo_matrix((np.ones(len(E)), (E[:, 0], E[:, 1])), shape=(n, n)), directed=False)[1]
    components = len(np.unique(c[np.unique(F)]))
    twice = 2 * components - euler_characteristic(F) - len(boundary_loops(F))
    return twice // 2


@dataclass(frozen=True)
class ManifoldReport:
    """Whether (V, F) is a 2-manifold, and the offending edges, vertices and face pairs."""

    is_manifold: bool
    non_manifold_edges: np.ndarray
    non_manifold_vertices: np.ndarray
    self_intersections: np.ndarray

    @property
    def reasons(self) -> list[str]:
        out = []
        if len(self.non_manifold_edges):
            out.append(f"{len(self.non_manifold_edges)} edge(s) in more than two faces")
        if len(self.non_manifold_vertices):
            out.append(f"{len(self.non_manifold_vertices)} vertex(es) joining several fans")
        if len(self.self_intersections):
            out.append(f"{len(self.self_intersections)} pair(s) of intersecting faces")
        return out


def is_manifold(V, F) -> ManifoldReport:
    """The notes' test: no non-manifold edges, no non-manifold vertices, no self-intersections.

    Notes: Definition 2.1.3 ("a mesh is a 2-manifold iff it doesn't contain any non-manifold edges, non-manifold
    vertices or self-intersections"); boundaries are allowed (a manifold with boundary).
    """
    V = v.vectors(V, "V", 3)
    F = v.faces(F, "F", len(V))
    ne, nv, si = non_manifold_edges(F), non_manifold_vertices(F, len(V)), self_intersections(V, F)
    return ManifoldReport(not (len(ne) or len(nv) or len(si)), ne, nv, si)
