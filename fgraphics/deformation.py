"""Free-form deformation (§3.1; Sederberg and Parry 1986): a trivariate Bernstein lattice around the points.

Conventions: the lattice box is origin + s S + t T + u U with (s, t, u) ∈ [0, 1]³ for three independent edge
vectors S, T, U; a lattice of degrees (l, m, n) has (l+1)(m+1)(n+1) control points P_ijk, ``(l+1, m+1, n+1, 3)``;
the rest lattice P_ijk = origin + (i/l) S + (j/m) T + (k/n) U reproduces every point. Points outside the box:
``ValueError`` (the Bernstein form extrapolates, which is not what a deformation cage means).
"""

from __future__ import annotations

import numpy as np
from scipy.special import comb

from . import _validate as v

__all__ = ["ffd_coordinates", "ffd_lattice", "ffd_deform"]


def _box(origin, S, T, U):
    o, a, b, c = (v.vectors(x, name, 3) for x, name in ((origin, "origin"), (S, "S"), (T, "T"), (U, "U")))
    M = np.stack([a, b, c], -1)
    if not abs(np.linalg.det(M)) > 1e-12 * np.linalg.norm(a) * np.linalg.norm(b) * np.linalg.norm(c):
        raise ValueError("S, T, U: the lattice edges are linearly dependent (a flat box)")
    return o, M


def ffd_coordinates(points, origin, S, T, U, *, atol: float = 1e-12) -> np.ndarray:
    """(s, t, u) with X = origin + s S + t T + u U, for each point; ``ValueError`` outside [0, 1]³ (to ``atol``).

    Notes: §3.1 (free-form deformation: the points' coordinates in the lattice's frame).
    """
    o, M = _box(origin, S, T, U)
    X = v.vectors(points, "points", 3)
    stu = np.linalg.solve(M, (X - o).reshape(-1, 3).T).T.reshape(X.shape)
    outside = np.any((stu < -atol) | (stu > 1 + atol), axis=-1)
    v.nonzero_where(~outside, "points: a point lies outside the deformation lattice")
    return np.clip(stu, 0.0, 1.0)


def ffd_lattice(origin, S, T, U, degrees=(3, 3, 3)) -> np.ndarray:
    """The rest lattice P_ijk = origin + (i/l) S + (j/m) T + (k/n) U, ``(l+1, m+1, n+1, 3)``.

    Notes: §3.1.
    """
    o, M = _box(origin, S, T, U)
    l, m, n = (int(d) for d in degrees)
    if min(l, m, n) < 1:
        raise ValueError(f"degrees: expected three integers ≥ 1, got {degrees}")
    i, j, k = np.meshgrid(np.linspace(0, 1, l + 1), np.linspace(0, 1, m + 1), np.linspace(0, 1, n + 1),
                          indexing="ij")
    return o + np.stack([i, j, k], -1) @ M.T


def _bernstein(d: int, x: np.ndarray) -> np.ndarray:
    """B_i^d(x) = C(d, i) xⁱ (1 − x)^(d−i), ``(..., d + 1)``."""
    i = np.arange(d + 1)
    return comb(d, i) * x[..., None] ** i * (1 - x[..., None]) ** (d - i)


def ffd_deform(points, lattice, origin, S, T, U) -> np.ndarray:
    """X' = Σ_ijk B_i^l(s) B_j^m(t) B_k^n(u) P_ijk: the points carried by the (moved) lattice.

    Notes: §3.1 (free-form deformation: "modifying the positions of vertices … interpolated to produce the
    modified geometry"). With the rest lattice of :func:`ffd_lattice` this is the identity.
    """
    P = v.finite_array(lattice, "lattice")
    if P.ndim != 4 or P.shape[-1] != 3 or min(P.shape[:3]) < 2:
        raise ValueError(f"lattice: expected shape (l+1, m+1, n+1, 3) with l, m, n ≥ 1, got {P.shape}")
    stu = ffd_coordinates(points, origin, S, T, U)
    l, m, n = (d - 1 for d in P.shape[:3])
    Bs, Bt, Bu = _bernstein(l, stu[..., 0]), _bernstein(m, stu[..., 1]), _bernstein(n, stu[..., 2])
    return np.einsum("...i,...j,...k,ijkx->...x", Bs, Bt, Bu, P)
