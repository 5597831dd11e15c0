"""Point set surfaces and the moving least squares (MLS) projection (§2.1.4).

Conventions
-----------
* θ(d) = exp(−d²/h²), the Gaussian weight with bandwidth h; neighbours within 3h (θ < 1.3e-4 beyond, dropped)
  found with ``scipy.spatial.cKDTree``.
* One projection step from a point r, as the notes build it: (1) the reference plane H: (x − a)·n̂ = 0 minimising
  Σ ((pᵢ − a)·n̂)² θ(‖pᵢ − r‖) — through the weighted centroid, n̂ the least-variance direction of the weighted
  covariance; a is the foot of r on H; (2) a bivariate polynomial g of degree ``degree`` fitted in H's frame,
  Σ (g(xᵢ, yᵢ) − zᵢ)² θ(‖pᵢ − a‖) with zᵢ = n̂·(pᵢ − a); (3) r' = a + g(0, 0) n̂. The step is repeated from r'
  until it moves less than ``tol`` · h: the fixed point is the projection F(r), so F(F(r)) = F(r) to that tolerance.
* Fewer neighbours than the polynomial has coefficients (6 for degree 2), or neighbours on a line: ``ValueError``.
"""

from __future__ import annotations

import numpy as np

from . import _validate as v
from ._linalg import bounding_box

__all__ = ["mls_step", "mls_project"]

_CUTOFF = 3.0


def _frame(n):
    """Two unit vectors completing n̂ to a right-handed orthonormal frame."""
    helper = np.where(abs(n[0]) < 0.9, np.array([1.0, 0.0, 0.0]), np.array([0.0, 1.0, 0.0]))
    e1 = np.cross(n, helper)
    e1 /= np.linalg.norm(e1)
    return e1, np.cross(n, e1)


def _monomials(x, y, degree):
    return np.stack([x**i * y**j for i in range(degree + 1) for j in range(degree + 1 - i)], -1)


def _step(P, tree, r, h, degree):
    index = tree.query_ball_point(r, _CUTOFF * h)
    q = P[index]
    needed = (degree + 1) * (degree + 2) // 2
    if len(q) < max(needed, 3):
        raise ValueError(f"points: {len(q)} neighbours within {_CUTOFF}h of r = {r}; the degree-{degree} fit needs "
                         f"{needed} (increase h)")
    w = np.exp(-np.sum((q - r) ** 2, axis=1) / h**2)
    c = w @ q / np.sum(w)
    cov = (w[:, None] * (q - c)).T @ (q - c)
    values, vectors = np.linalg.eigh(cov)
    if not values[1] > 1e-12 * max(values[2], 1e-300):
        raise ValueError(f"points: the neighbours of r = {r} are collinear: no reference plane")
    n = vectors[:, 0]
    a = r - ((r - c) @ n) * n
    e1, e2 = _frame(n)
    d = q - a
    x, y, z = d @ e1, d @ e2, d @ n
    wa = np.exp(-np.sum(d**2, axis=1) / h**2)
    A = _monomials(x, y, degree) * np.sqrt(wa)[:, None]
    coefficients = np.linalg.lstsq(A, z * np.sqrt(wa), rcond=None)[0]
    return a + coefficients[0] * n, n  # g(0, 0) is the constant coefficient


def mls_step(points, r, h: float, *, degree: int = 2) -> np.ndarray:
    """One projection step r ↦ a + g(0, 0) n̂ (steps 1–3 of the notes' projection procedure) for each r.

    Notes: Definition 2.1.4 and §2.1.4 (projection procedure). ``points`` ``(N, 3)``; ``r`` ``(..., 3)``.

    Parameters
    ----------
    points : (N, 3) array
        The point set P.
    r : (..., 3) array
        Points to project.
    h : float
        The Gaussian weight's width, h > 0.
    degree : int
        The local polynomial's degree.

    Returns
    -------
    (..., 3) array
        The points after one step.
    """
    from scipy.spatial import cKDTree

    P, R, h, degree, centre, size = _inputs(points, r, h, degree)
    tree = cKDTree(P)
    return np.stack([_step(P, tree, x, h, degree)[0] for x in R.reshape(-1, 3)]).reshape(R.shape) * size + centre


def _inputs(points, r, h, degree):
    """Checked inputs moved and scaled to the point set's size 1 — the projection commutes with similarities, and
    its k-d tree, weights e^{−d²/h²} and fits neither under- nor overflow there — with (centre, size) to undo it."""
    P = v.vectors(points, "points", 3)
    if P.ndim != 2 or len(P) < 3:
        raise ValueError(f"points: expected an (N, 3) array with N ≥ 3, got shape {P.shape}")
    R = v.vectors(r, "r", 3)
    h = v.positive_scalar(h, "h")
    if isinstance(degree, bool) or not isinstance(degree, (int, np.integer)) or not 0 <= degree <= 4:
        raise ValueError(f"degree: expected an integer in [0, 4], got {degree!r}")
    centre, size = bounding_box(P)
    return (P - centre) / size, (R - centre) / size, h / size, int(degree), centre, size


def mls_project(points, r, h: float, *, degree: int = 2, tol: float = 1e-10, max_iterations: int = 100):
    """The MLS projection F(r) onto the point set surface S_P: the fixed point of :func:`mls_step` from r.

    Notes: Definition 2.1.4 and §2.1.4 (F(r) = F(F(r))). Returns ``(projected, normals)``, each ``(..., 3)``;
    the normal is the reference plane's n̂ at the fixed point (its sign is arbitrary). ``ValueError`` if the steps do
    not settle within ``max_iterations``.

    Parameters
    ----------
    points : (N, 3) array
        The point set P.
    r : (..., 3) array
        Points to project.
    h : float
        The Gaussian weight's width, h > 0.
    degree : int
        The local polynomial's degree.
    tol : float
        Stop when a step moves less than this (relative to h).
    max_iterations : int
        At most this many steps.

    Returns
    -------
    (projected, normals) : two (..., 3) arrays
        F(r) and the reference plane's unit normal there (its sign is arbitrary).
    """
    from scipy.spatial import cKDTree

    P, R, h, degree, centre, size = _inputs(points, r, h, degree)
    tol = v.positive_scalar(tol, "tol")
    tree = cKDTree(P)
    out, normals = [], []
    for x in R.reshape(-1, 3):
        for _ in range(max_iterations):
            y, n = _step(P, tree, x, h, degree)
            moved = np.linalg.norm(y - x)
            x = y
            if moved <= tol * h:
                break
        else:
            raise ValueError(f"mls_project: no fixed point within {max_iterations} steps (last move {moved:.3g})")
        out.append(x)
        normals.append(n)
    return np.stack(out).reshape(R.shape) * size + centre, np.stack(normals).reshape(R.shape)
