"""Discrete Laplacians on a triangle mesh (§1.6.1): the uniform Laplacian, the cotangent stiffness matrix, mass
matrices, and the notes' pointwise cotangent operator.

Conventions
-----------
* The notes' operators act on vertex values f and return vertex values (pointwise, "per unit area"):
  L_u f(v) = (1/|N(v)|) Σ_{vᵢ∈N(v)} f(vᵢ) − f(v), and
  L_cot f(v) = 1/(2A(v)) Σ (cot αᵢ + cot βᵢ)(f(vᵢ) − f(v)).
* The weak form splits L_cot = M⁻¹ C: the **stiffness** C has C_ij = ½(cot αᵢⱼ + cot βᵢⱼ) off the diagonal and
  C_ii = −Σⱼ C_ij — symmetric, rows summing to 0, **negative semi-definite**, as libigl's ``cotmatrix``
  (gpytoolbox and geometry-central use −C). M is the diagonal mass matrix: ``"voronoi"`` (Meyer et al. 2003's
  mixed areas, the notes' A(v)) or ``"barycentric"`` (a third of each incident face).
* Matrices are ``scipy.sparse.csr_matrix``. Degenerate (zero-area) faces make the cotangents infinite:
  ``ValueError`` naming the first one.
* A mesh in the plane may be given with ``(n, 2)`` positions: it is embedded as z = 0 (every formula here holds
  in the plane; the angle defect and K are then 0 at interior vertices).
* Scale: every quantity is computed on the mesh moved and scaled to size 1 and then given its units (areas × s²,
  L_cot × 1/s²), so a mesh holds from 1e-300 to 1e300 wherever the answer itself is a float64.
* Non-manifold meshes are accepted by one rule, libigl's: every face adds its own terms, so an edge in k > 2 faces
  carries k half cotangents and a vertex where several fans meet sums the areas and angles of all of them
  (tested equal to ``igl.cotmatrix``, ``igl.massmatrix`` and ``igl.gaussian_curvature`` on such meshes). The
  values are then sums over faces, not a surface's curvature; :func:`fgraphics.mesh.topology.is_manifold` tells.

References: Meyer, Desbrun, Schröder & Barr 2003 (mixed Voronoi areas); Pinkall & Polthier 1993 (cotangents).
"""

from __future__ import annotations

import numpy as np

from .. import _validate as v
from .._linalg import cross, dot, unit_size
from .topology import edges

__all__ = ["uniform_laplacian", "cotangent_weights", "cotangent_laplacian", "mass_matrix",
           "cotangent_laplace_beltrami"]


def _mesh(V, F):
    return v.mesh(V, F)


def check_faces(V, doubled_area) -> None:
    """``ValueError`` at the first face whose area is zero to rounding (2A ≤ 1e-14 · size²): no cotangents."""
    scale = np.max(np.ptp(np.ascontiguousarray(V.T), axis=1)) if len(V) > 1 else 1.0  # rows: 5× np.ptp(V, 0)
    v.nonzero_where(doubled_area > 1e-14 * scale * scale, "F: a degenerate (zero-area) face has no cotangent weights:"
                                                           " face")


FACE_BLOCK = 16384
"""Faces per block in :func:`face_geometry`: the block's temporaries stay in the CPU cache (the measurement is on
docs/benchmarks.md, "Design measurements")."""


def face_geometry(V, F, *, lengths: bool = True):
    """Per face, coordinates-first ("planar") so that every operation runs on contiguous rows: the squared
    lengths sₖ = ‖dₖ‖² of the edges opposite corner k (d₀ = x₂ − x₁, d₁ = x₀ − x₂, d₂ = x₁ − x₀), ``(3, n_faces)``
    (``None`` unless ``lengths``); twice the area 2A = ‖d₁ × d₂‖, ``(n_faces,)``; the corner cotangents,
    ``(3, n_faces)``: cot θₖ = −dₖ₊₁·dₖ₊₂ / 2A = (sₖ₊₁ + sₖ₊₂ − sₖ) / (2 · 2A), since d₀ + d₁ + d₂ = 0 gives
    2 dₖ₊₁·dₖ₊₂ = sₖ − sₖ₊₁ − sₖ₊₂ (three dot products instead of six). ``ValueError`` at a zero-area face.
    """
    Vt = np.ascontiguousarray(V.T)
    squared = np.empty((3, len(F))) if lengths else None
    doubled_area, cot = np.empty(len(F)), np.empty((3, len(F)))
    for start in range(0, len(F), FACE_BLOCK):
        block = slice(start, start + FACE_BLOCK)
        corners = F[block].T
        # one coordinate row at a time: Vt[c][F[:, k]] gathers three times faster than V[F[:, k]]
        x = [[Vt[c][corners[k]] for c in range(3)] for k in range(3)]  # x[k][c]: coordinate c of corner k
        d = [[x[(k + 2) % 3][c] - x[(k + 1) % 3][c] for c in range(3)] for k in range(3)]
        s = np.stack([e[0] * e[0] + e[1] * e[1] + e[2] * e[2] for e in d])
        a, b = d[1], d[2]
        normal = (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])
        doubled_area[block] = np.sqrt(normal[0] * normal[0] + normal[1] * normal[1] + normal[2] * normal[2])
        with np.errstate(divide="ignore", invalid="ignore"):  # a zero-area face is refused below
            cot[:, block] = (s.sum(0) - 2 * s) * (0.5 / doubled_area[block])
        if lengths:
            squared[:, block] = s
    check_faces(Vt.T, doubled_area)
    return squared, doubled_area, cot


def uniform_laplacian(V, F):
    """The notes' uniform Laplacian L_u = D⁻¹A − I as a sparse ``(n, n)`` matrix: (L_u f)(v) is the mean of f
    over the 1-ring N(v) minus f(v).

    Notes: §1.6.1 (the uniform discrete Laplacian). It has no area scaling: ½‖L_u x‖ is not |H| (it shrinks
    like the squared edge length under refinement; docs/errata.md, E1.6-2). ``ValueError`` for a vertex in no face.

    Parameters
    ----------
    V : (n, 3) array
        Vertex positions ((n, 2): a mesh in the plane, embedded at z = 0).
    F : (m, 3) int array
        Faces: counter-clockwise vertex indices into V.

    Returns
    -------
    scipy.sparse.csr_matrix (n, n)
        L_u, rows summing to 0 (−1 on the diagonal).

    Examples
    --------
    >>> # the unit right triangle
    >>> V = np.array([[0.0, 0, 0], [1, 0, 0], [0, 1, 0]]); F = np.array([[0, 1, 2]])
    >>> uniform_laplacian(V, F).toarray().round(3).tolist()  # L f = mean of the neighbours − f
    [[-1.0, 0.5, 0.5], [0.5, -1.0, 0.5], [0.5, 0.5, -1.0]]
    """
    from scipy.sparse import coo_matrix, diags

    V, F = _mesh(V, F)
    E = edges(F)
    n = len(V)
    A = coo_matrix((np.ones(2 * len(E)), (np.r_[E[:, 0], E[:, 1]], np.r_[E[:, 1], E[:, 0]])), shape=(n, n)).tocsr()
    degree = np.asarray(A.sum(axis=1)).ravel()
    v.nonzero_where(degree > 0, "V: a vertex in no face has no neighbours: vertex")
    return (diags(1.0 / degree) @ A - diags(np.ones(n))).tocsr()


def cotangent_weights(V, F) -> tuple[np.ndarray, np.ndarray]:
    """The edges (i < j) and their weights wᵢⱼ = ½(cot αᵢⱼ + cot βᵢⱼ) (one cotangent on a boundary edge).

    Notes: §1.6.1 (α, β are the angles opposite the edge in its two faces).

    Parameters
    ----------
    V : (n, 3) array
        Vertex positions ((n, 2): a mesh in the plane, embedded at z = 0).
    F : (m, 3) int array
        Faces: counter-clockwise vertex indices into V.

    Returns
    -------
    E : (e, 2) int array
        The edges (i < j).
    w : (e,) array
        Their weights ½(cot α + cot β); dimensionless.

    Examples
    --------
    >>> # the unit right triangle
    >>> V = np.array([[0.0, 0, 0], [1, 0, 0], [0, 1, 0]]); F = np.array([[0, 1, 2]])
    >>> [w.round(12).tolist() for w in cotangent_weights(V, F)]
    [[[0, 1], [0, 2], [1, 2]], [0.5, 0.5, 0.0]]
    """
    V, F = _mesh(V, F)
    C = cotangent_laplacian(V, F)
    E = edges(F)
    return E, np.asarray(C[E[:, 0], E[:, 1]]).ravel()


def cotangent_laplacian(V, F):
    """The cotangent stiffness matrix C: C_ij = ½(cot αᵢⱼ + cot βᵢⱼ), C_ii = −Σⱼ C_ij (negative semi-definite).

    Notes: §1.6.1 (the cotangent discrete Laplacian, weak form: L_cot = M⁻¹ C). Equal to libigl's ``cotmatrix``.

    Parameters
    ----------
    V : (n, 3) array
        Vertex positions ((n, 2): a mesh in the plane, embedded at z = 0).
    F : (m, 3) int array
        Faces: counter-clockwise vertex indices into V.

    Returns
    -------
    scipy.sparse.csr_matrix (n, n)
        C: symmetric, negative semi-definite, rows summing to 0; dimensionless.

    Examples
    --------
    >>> # the unit right triangle
    >>> V = np.array([[0.0, 0, 0], [1, 0, 0], [0, 1, 0]]); F = np.array([[0, 1, 2]])
    >>> (cotangent_laplacian(V, F) @ np.ones(3)).round(12).tolist()  # L · 1 = 0
    [0.0, 0.0, 0.0]
    """
    V, F = _mesh(V, F)
    U, _ = unit_size(V)  # cotangents do not depend on the size; computed at size 1 they cannot under/overflow
    return assemble_stiffness(F, len(V), 0.5 * face_geometry(U, F, lengths=False)[2])


def assemble_stiffness(F, n: int, half_cot) -> "scipy.sparse.csr_matrix":  # noqa: F821
    """C from the half cotangents ``(3, n_faces)`` of the corners: the angle at corner k is opposite the edge
    (k+1, k+2), so its ½ cot goes to (i, j) and (j, i); then C_ii = −Σⱼ C_ij: the off-diagonal CSR first and the
    diagonal subtracted after (faster than one COO holding the diagonal too: docs/benchmarks.md).

    Notes: §1.6.1 (shared by the reference and the fast path, which computes the cotangents in drjit).
    """
    from scipy.sparse import csr_matrix, diags

    Ft = np.ascontiguousarray(F.T, dtype=np.int32 if n < 2**31 else np.int64)  # int32 sorts faster
    rows, cols = Ft[[1, 2, 0, 2, 0, 1]].reshape(-1), Ft[[2, 0, 1, 1, 2, 0]].reshape(-1)  # (i, j), then (j, i)
    w = np.asarray(half_cot).reshape(-1)
    off = csr_matrix((np.concatenate([w, w]), (rows, cols)), shape=(n, n))  # duplicates summed
    return (off - diags(np.asarray(off.sum(axis=1)).ravel())).tocsr()


def mass_matrix(V, F, kind: str = "voronoi"):
    """The diagonal mass matrix M = diag(A(v)): mixed Voronoi areas (``"voronoi"``) or a third of each incident
    face (``"barycentric"``). Both sum to the surface area.

    Notes: §1.6.1 (A(v), the Voronoi area around v). Mixed rule (Meyer et al. 2003): in a non-obtuse triangle
    the vertex gets its Voronoi part ⅛(|PR|² cot Q + |PQ|² cot R); in an obtuse one, half the area if its own
    angle is obtuse, a quarter otherwise. Same as libigl's ``MASSMATRIX_TYPE_VORONOI``.

    Parameters
    ----------
    V : (n, 3) array
        Vertex positions ((n, 2): a mesh in the plane, embedded at z = 0).
    F : (m, 3) int array
        Faces: counter-clockwise vertex indices into V.
    kind : {"voronoi", "barycentric"}
        The area rule.

    Returns
    -------
    scipy.sparse.csr_matrix (n, n)
        diag(A(v)), in units of length²; the diagonal sums to the surface area.

    Examples
    --------
    >>> # the unit right triangle
    >>> V = np.array([[0.0, 0, 0], [1, 0, 0], [0, 1, 0]]); F = np.array([[0, 1, 2]])
    >>> mass_matrix(V, F, kind='barycentric').diagonal().round(12).tolist()  # a third of the area each
    [0.166666666667, 0.166666666667, 0.166666666667]
    """
    from scipy.sparse import diags

    V, F = _mesh(V, F)
    U, size = unit_size(V)  # areas at size 1, then × s² (inf or 0 only where A(v) itself leaves float64)
    return diags(vertex_areas(U, F, kind) * size * size, format="csr")


def vertex_areas(V, F, kind: str = "voronoi") -> np.ndarray:
    """The diagonal of :func:`mass_matrix`, ``(n,)``, for a checked mesh (V, F)."""
    if kind not in ("voronoi", "barycentric"):
        raise ValueError(f"kind: expected 'voronoi' or 'barycentric', got {kind!r}")
    if kind == "barycentric":
        x0, x1, x2 = V[F[:, 0]], V[F[:, 1]], V[F[:, 2]]
        normal = cross(x2 - x0, x1 - x0)
        corner = np.repeat(np.sqrt(dot(normal, normal))[None] / 6, 3, axis=0)
    else:
        corner = mixed_corner_areas(*face_geometry(V, F))
    return corner_sum(F, corner, len(V))


def corner_sum(F, values, n: int) -> np.ndarray:
    """Σ over the corners of each vertex: out[v] = Σ_{(f, k): F[f, k] = v} values[k, f], for ``(3, n_faces)``
    corner values — one corner column at a time (no index array as large as all the corners)."""
    return sum(np.bincount(F[:, k], weights=values[k], minlength=n) for k in range(3))


def mixed_corner_areas(squared, doubled_area, cot) -> np.ndarray:
    """Meyer's mixed area of each corner, ``(3, n_faces)``: the Voronoi part ⅛(sₖ₊₁ cot θₖ₊₁ + sₖ₊₂ cot θₖ₊₂)
    (each of the corner's two edges, times the cotangent of the angle opposite it) in a non-obtuse face; A/2 at an
    obtuse corner and A/4 at the others of an obtuse face."""
    weighted = squared * cot
    voronoi = (weighted.sum(0) - weighted) / 8
    obtuse = cot < 0
    area = 0.5 * doubled_area
    return np.where(obtuse.any(axis=0), np.where(obtuse, area / 2, area / 4), voronoi)


def cotangent_laplace_beltrami(V, F, f=None) -> np.ndarray:
    """The notes' pointwise L_cot f(v) = 1/(2A(v)) Σ (cot αᵢ + cot βᵢ)(f(vᵢ) − f(v)) = (M⁻¹ C f)(v), Voronoi A.

    Notes: §1.6.1. ``f`` is ``(n,)`` or ``(n, d)`` vertex values; the positions V when omitted (then the result is
    the mean-curvature normal 2H N̂ of Thm 1.6.1). ``ValueError`` for a vertex with zero area.

    Summed face by face, C never assembled: corner k's ½ cot θₖ weighs its opposite edge (i, j) = corners
    (k+1, k+2), adding ½ cot θₖ (f(j) − f(i)) at i and the negative at j — each edge collects ½(cot α + cot β)
    from its two faces (twice as fast as assembling C and multiplying: docs/benchmarks.md).

    Parameters
    ----------
    V : (n, 3) array
        Vertex positions ((n, 2): a mesh in the plane, embedded at z = 0).
    F : (m, 3) int array
        Faces: counter-clockwise vertex indices into V.
    f : (n,) or (n, d) array, optional
        Vertex values; the positions V when omitted.

    Returns
    -------
    array of f's shape ((n, 3) without f)
        L_cot f = M⁻¹ C f, in f's units per length².
    """
    V, F = _mesh(V, F)
    U, size = unit_size(V)  # computed at size 1: (M⁻¹Cf)(V) = (M⁻¹Cf)(U)/s², and M⁻¹CV = M⁻¹CU/s (C·1 = 0)
    f, unit = (U, size) if f is None else (v.finite_array(f, "f"), size * size)
    if f.shape[0] != len(V):
        raise ValueError(f"f: expected one value per vertex ({len(V)}), got shape {f.shape}")
    n = len(V)
    squared, doubled_area, cot = face_geometry(U, F)
    A = corner_sum(F, mixed_corner_areas(squared, doubled_area, cot), n)
    v.nonzero_where(A > 0, "V: a vertex with zero area (in no face) has no Laplacian: vertex")
    del squared, doubled_area
    Ft = np.ascontiguousarray(F.T)
    i, j = Ft[[1, 2, 0]].reshape(-1), Ft[[2, 0, 1]].reshape(-1)
    half_cot = 0.5 * cot.reshape(-1)
    columns = f.reshape(n, -1).T
    out = np.empty((n, len(columns)))
    for c, values in enumerate(columns):
        values = np.ascontiguousarray(values)
        weighted = half_cot * (values[j] - values[i])
        out[:, c] = (np.bincount(i, weighted, n) - np.bincount(j, weighted, n)) / A
    return (out / unit).reshape(f.shape)
