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

References: Meyer, Desbrun, Schröder & Barr 2003 (mixed Voronoi areas); Pinkall & Polthier 1993 (cotangents).
"""

from __future__ import annotations

import numpy as np

from .. import _validate as v
from .._linalg import cross, dot
from .topology import edges

__all__ = ["uniform_laplacian", "cotangent_weights", "cotangent_laplacian", "mass_matrix",
           "cotangent_laplace_beltrami"]


def _mesh(V, F):
    V = v.vectors(V, "V", 3)
    if V.ndim != 2:
        raise ValueError(f"V: expected shape (n, 3), got shape {V.shape}")
    F = v.faces(F, "F", len(V))
    if len(F) == 0:
        raise ValueError("F: expected at least one face")
    return V, F


def check_faces(V, doubled_area) -> None:
    """``ValueError`` at the first face whose area is zero to rounding (2A ≤ 1e-14 · size²): no cotangents."""
    scale = np.max(np.ptp(V, axis=0)) if len(V) > 1 else 1.0
    v.nonzero_where(doubled_area > 1e-14 * scale * scale, "F: a degenerate (zero-area) face has no cotangent weights:"
                                                           " face")


def _face_geometry(V, F):
    """The edges dₖ opposite corner k (d₀ = x₂ − x₁, d₁ = x₀ − x₂, d₂ = x₁ − x₀), twice the area 2A = ‖d₁ × d₂‖
    and the corner cotangents cot θₖ = −dₖ₊₁·dₖ₊₂ / 2A, ``(n_faces, 3)``; ``ValueError`` at a zero-area face."""
    x0, x1, x2 = V[F[:, 0]], V[F[:, 1]], V[F[:, 2]]
    d = (x2 - x1, x0 - x2, x1 - x0)
    normal = cross(d[1], d[2])
    doubled_area = np.sqrt(dot(normal, normal))
    check_faces(V, doubled_area)
    cot = -np.stack([dot(d[(k + 1) % 3], d[(k + 2) % 3]) for k in range(3)], -1) / doubled_area[:, None]
    return d, doubled_area, cot


def _corner_cotangents(V, F) -> np.ndarray:
    """cot of the angle at corner k of each face, ``(n_faces, 3)`` (see :func:`_face_geometry`)."""
    return _face_geometry(V, F)[2]


def uniform_laplacian(V, F):
    """The notes' uniform Laplacian L_u = D⁻¹A − I as a sparse ``(n, n)`` matrix: (L_u f)(v) is the mean of f
    over the 1-ring N(v) minus f(v).

    Notes: §1.6.1 (the uniform discrete Laplacian). It has no area scaling: ½‖L_u x‖ is not |H| (it shrinks
    like the squared edge length under refinement; docs/errata.md, E1.6-2). ``ValueError`` for a vertex in no face.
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
    """
    V, F = _mesh(V, F)
    C = cotangent_laplacian(V, F)
    E = edges(F)
    return E, np.asarray(C[E[:, 0], E[:, 1]]).ravel()


def cotangent_laplacian(V, F):
    """The cotangent stiffness matrix C: C_ij = ½(cot αᵢⱼ + cot βᵢⱼ), C_ii = −Σⱼ C_ij (negative semi-definite).

    Notes: §1.6.1 (the cotangent discrete Laplacian, weak form: L_cot = M⁻¹ C). Equal to libigl's ``cotmatrix``.
    """
    V, F = _mesh(V, F)
    return assemble_stiffness(F, len(V), 0.5 * _corner_cotangents(V, F))


def assemble_stiffness(F, n: int, half_cot) -> "scipy.sparse.csr_matrix":  # noqa: F821
    """C from the half cotangents ``(n_faces, 3)`` of the corners: the angle at corner k is opposite the edge
    (k+1, k+2), so its ½ cot goes to (i, j) and (j, i); then C_ii = −Σⱼ C_ij. (Off-diagonal CSR first, the
    diagonal subtracted after: measured 150 ms against 230–260 ms for one COO holding the diagonal too, at 449k
    vertices.)

    Notes: §1.6.1 (shared by the reference and the fast path, which computes the cotangents in drjit).
    """
    from scipy.sparse import coo_matrix, diags

    i = F[:, [1, 2, 0]].T.reshape(-1)
    j = F[:, [2, 0, 1]].T.reshape(-1)
    w = np.asarray(half_cot).T.reshape(-1)
    off = coo_matrix((np.r_[w, w], (np.r_[i, j], np.r_[j, i])), shape=(n, n)).tocsr()
    return (off - diags(np.asarray(off.sum(axis=1)).ravel())).tocsr()


def mass_matrix(V, F, kind: str = "voronoi"):
    """The diagonal mass matrix M = diag(A(v)): mixed Voronoi areas (``"voronoi"``) or a third of each incident
    face (``"barycentric"``). Both sum to the surface area.

    Notes: §1.6.1 (A(v), the Voronoi area around v). Mixed rule (Meyer et al. 2003): in a non-obtuse triangle
    the vertex gets its Voronoi part ⅛(|PR|² cot Q + |PQ|² cot R); in an obtuse one, half the area if its own
    angle is obtuse, a quarter otherwise. Same as libigl's ``MASSMATRIX_TYPE_VORONOI``.
    """
    from scipy.sparse import diags

    V, F = _mesh(V, F)
    if kind not in ("voronoi", "barycentric"):
        raise ValueError(f"kind: expected 'voronoi' or 'barycentric', got {kind!r}")
    if kind == "barycentric":
        x0, x1, x2 = V[F[:, 0]], V[F[:, 1]], V[F[:, 2]]
        normal = cross(x2 - x0, x1 - x0)
        area = 0.5 * np.sqrt(dot(normal, normal))
        corner = np.repeat(area[:, None] / 3, 3, axis=1)
    else:
        d, doubled_area, cot = _face_geometry(V, F)  # dₖ: the edge opposite corner k
        area = 0.5 * doubled_area
        squared = np.stack([dot(x, x) for x in d], -1)
        # Voronoi part of corner k: ⅛ Σ over its two edges |e|² cot(the angle opposite e)
        voronoi = np.stack([(squared[:, (k + 1) % 3] * cot[:, (k + 1) % 3]
                             + squared[:, (k + 2) % 3] * cot[:, (k + 2) % 3]) / 8 for k in range(3)], -1)
        obtuse = cot < 0
        any_obtuse = obtuse.any(axis=1, keepdims=True)
        corner = np.where(any_obtuse, np.where(obtuse, area[:, None] / 2, area[:, None] / 4), voronoi)
    values = np.bincount(F.reshape(-1), weights=corner.reshape(-1), minlength=len(V))
    return diags(values, format="csr")


def cotangent_laplace_beltrami(V, F, f=None) -> np.ndarray:
    """The notes' pointwise L_cot f(v) = 1/(2A(v)) Σ (cot αᵢ + cot βᵢ)(f(vᵢ) − f(v)) = (M⁻¹ C f)(v), Voronoi A.

    Notes: §1.6.1. ``f`` is ``(n,)`` or ``(n, d)`` vertex values; the positions V when omitted (then the result is
    the mean-curvature normal 2H N̂ of Thm 1.6.1). ``ValueError`` for a vertex with zero area.
    """
    V, F = _mesh(V, F)
    f = V if f is None else v.finite_array(f, "f")
    if f.shape[0] != len(V):
        raise ValueError(f"f: expected one value per vertex ({len(V)}), got shape {f.shape}")
    A = mass_matrix(V, F).diagonal()
    v.nonzero_where(A > 0, "V: a vertex with zero area (in no face) has no Laplacian: vertex")
    Cf = cotangent_laplacian(V, F) @ f
    return Cf / (A[:, None] if Cf.ndim == 2 else A)
