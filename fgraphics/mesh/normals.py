"""Face areas, face normals and vertex normals of a triangle mesh (V, F).

Conventions: a face (i, j, k) is counter-clockwise seen from its normal, n = (vⱼ − vᵢ) × (vₖ − vᵢ) / ‖·‖
(right-hand rule). A degenerate (zero-area) face has no normal: ``ValueError`` naming it (2A below 1e-14 of the
mesh's squared size: the mesh is scaled to size 1 first, so that this holds from 1e-300 to 1e300). Vertex normals are
the normalised weighted sums of the normals of the faces around the vertex; a vertex in no face has none. At a
non-manifold edge or vertex the sum runs over every incident face, as libigl's ``per_vertex_normals`` does.
"""

from __future__ import annotations

import numpy as np

from .. import _validate as v
from .._linalg import unit_size

__all__ = ["face_areas", "face_normals", "vertex_normals"]


def _mesh(V, F):
    return v.mesh(V, F, nonempty=False)  # (n, 2) positions: a mesh in the plane z = 0


def _doubled_area_vectors(V, F) -> np.ndarray:
    """(vⱼ − vᵢ) × (vₖ − vᵢ) per face: the normal direction times twice the area."""
    a, b, c = V[F[:, 0]], V[F[:, 1]], V[F[:, 2]]
    return np.cross(b - a, c - a)


def face_areas(V, F) -> np.ndarray:
    """Aᶠ = ½ ‖(vⱼ − vᵢ) × (vₖ − vᵢ)‖ for each face (zero for a degenerate face).

    Notes: Definition 2.1.3 (the faces of a triangle mesh); the areas weight §1.6.1's discrete operators.

    Parameters
    ----------
    V : (n, 3) array
        Vertex positions ((n, 2): a mesh in the plane, embedded at z = 0).
    F : (m, 3) int array
        Faces: counter-clockwise vertex indices into V.

    Returns
    -------
    (m,) array
        Aᶠ ≥ 0, in units of length².

    Examples
    --------
    >>> # the unit right triangle
    >>> V = np.array([[0.0, 0, 0], [1, 0, 0], [0, 1, 0]]); F = np.array([[0, 1, 2]])
    >>> face_areas(V, F).tolist()  # half of the unit square
    [0.5]
    """
    V, F = _mesh(V, F)
    U, size = unit_size(V)  # at size 1, then × s²
    return 0.5 * np.linalg.norm(_doubled_area_vectors(U, F), axis=1) * size * size


def face_normals(V, F) -> np.ndarray:
    """Unit normals nᶠ = (vⱼ − vᵢ) × (vₖ − vᵢ) / ‖·‖; ``ValueError`` for a degenerate face.

    Notes: Definition 2.1.3; the discrete Gauss map (Definition 1.2.7) of a triangle mesh, constant per face.

    Parameters
    ----------
    V : (n, 3) array
        Vertex positions ((n, 2): a mesh in the plane, embedded at z = 0).
    F : (m, 3) int array
        Faces: counter-clockwise vertex indices into V.

    Returns
    -------
    (m, 3) array
        Unit normals, right-handed in the faces' vertex order.

    Examples
    --------
    >>> # the unit right triangle
    >>> V = np.array([[0.0, 0, 0], [1, 0, 0], [0, 1, 0]]); F = np.array([[0, 1, 2]])
    >>> face_normals(V, F).tolist()  # counter-clockwise about +z
    [[0.0, 0.0, 1.0]]
    """
    V, F = _mesh(V, F)
    U, _ = unit_size(V)  # normals do not depend on the size: at size 1 no cross product under/overflows
    x = _doubled_area_vectors(U, F)
    length = np.linalg.norm(x, axis=1)
    v.nonzero_where(length > 1e-14, "F: a degenerate (zero-area) face has no normal: face")
    return x / length[:, None]


def vertex_normals(V, F, weighting: str = "area") -> np.ndarray:
    """Unit vertex normals n_v ∝ Σ_{f ∋ v} ω_f nᶠ, with ω_f = Aᶠ (``"area"``), the interior angle of f at v
    (``"angle"``, Thürmer–Wüthrich) or 1 (``"uniform"``).

    Notes: Definition 2.1.3 with the discrete Gauss map of Definition 1.2.7 averaged at the vertices (used by
    point-to-plane ICP, §2.2.1). ``ValueError`` for a degenerate face, a vertex in no face, or weights that cancel.

    References: Thürmer & Wüthrich 1998 (angle weights).

    Parameters
    ----------
    V : (n, 3) array
        Vertex positions ((n, 2): a mesh in the plane, embedded at z = 0).
    F : (m, 3) int array
        Faces: counter-clockwise vertex indices into V.
    weighting : {"area", "angle", "uniform"}
        The face weights ω_f.

    Returns
    -------
    (n, 3) array
        Unit vertex normals.

    Examples
    --------
    >>> # a unit square in two triangles
    >>> V = np.array([[0.0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]]); F = np.array([[0, 1, 2], [0, 2, 3]])
    >>> vertex_normals(V, F).tolist()  # flat: +z everywhere
    [[0.0, 0.0, 1.0], [0.0, 0.0, 1.0], [0.0, 0.0, 1.0], [0.0, 0.0, 1.0]]
    """
    V, F = _mesh(V, F)
    if weighting not in ("area", "angle", "uniform"):
        raise ValueError(f"weighting: expected 'area', 'angle' or 'uniform', got {weighting!r}")
    V, _ = unit_size(V)  # the normals do not depend on the size (the area weights all scale by s²)
    n = face_normals(V, F)
    if weighting == "area":
        corner = np.repeat(face_areas(V, F)[:, None], 3, axis=1)
    elif weighting == "uniform":
        corner = np.ones(F.shape)
    else:
        corner = np.empty(F.shape)
        for k in range(3):
            e1 = V[F[:, (k + 1) % 3]] - V[F[:, k]]
            e2 = V[F[:, (k + 2) % 3]] - V[F[:, k]]
            corner[:, k] = np.arctan2(np.linalg.norm(np.cross(e1, e2), axis=1), np.sum(e1 * e2, axis=1))
    total = np.zeros_like(V)
    for k in range(3):
        np.add.at(total, F[:, k], corner[:, k, None] * n)
    length = np.linalg.norm(total, axis=1)
    v.nonzero_where(length > 0, "V: a vertex in no face (or whose face normals cancel) has no normal: vertex")
    return total / length[:, None]
