"""Registration: Horn's closed-form absolute orientation and the iterative closest point loop (§2.2).

Conventions
-----------
* Points are rows of ``(n, 3)`` arrays; the motion T(x) = R x + t (column vectors, :mod:`fgraphics.rigid`)
  maps the **source P onto the target Q**: T(pᵢ) ≈ qᵢ.
* Quaternions are scalar-first (q0, q1, q2, q3) with the Hamilton product; R = L_q, x ↦ q x q*; the optimal q is
  returned with q0 ≥ 0 (q and −q are the same rotation).
* Weights wᵢ ≥ 0 enter Λ, the centroids and the error alike: p̄ = Σ wᵢ pᵢ / Σ wᵢ. The notes weight Λ and E but
  take unweighted centroids, which is not optimal for the weighted error (docs/errata.md, E2.2-3).
* Degeneracy: when the top two eigenvalues of Λ are closer than ``GAP_RTOL`` times the scale
  s = ½ Σ wᵢ (‖p'ᵢ‖² + ‖q'ᵢ‖²) — collinear or coincident points, fewer than three points with weight — the rotation
  is not determined and a ``ValueError`` says so; no arbitrary rotation is returned as "the optimum".
* Scale: :func:`icp` divides every length by the power of two nearest the target's extent before it searches
  (exact: the same neighbours and the same rounding), so it holds from 1e-300 to 1e300; the errors E are given in
  the caller's units, 0 or inf where E itself lies beyond float64.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from . import _validate as v
from . import quaternion
from ._linalg import dot, extents
from .rigid import RigidTransform

__all__ = [
    "centroid",
    "correspondence_matrices",
    "horn_matrix",
    "lambda_from_cross_covariance",
    "optimal_quaternion",
    "horn",
    "registration_error",
    "correspondence_weights",
    "icp",
    "ICPResult",
]

#: Relative eigen-gap (λ1 − λ2)/s below which the optimal rotation is refused as not unique. The eigenvector's
#: error is about (rounding of Λ)/(λ1 − λ2) ≈ 1e-16 s / gap, so at this gap q is still known to ~1e-8.
GAP_RTOL = 1e-8


def _pairs(p, q, w, minimum: int = 3):
    p = v.vectors(p, "p", 3)
    q = v.vectors(q, "q", 3)
    if p.ndim != 2:
        raise ValueError(f"p: expected shape (n, 3), got shape {p.shape}")
    v.same_leading_shape(p=p, q=q)
    if w is None:
        w = np.ones(len(p))
    else:
        w = v.finite_array(w, "w")
        if w.shape != (len(p),):
            raise ValueError(f"w: expected shape ({len(p)},), got shape {w.shape}")
        v.nonzero_where(w >= 0, "w: expected non-negative weights, got a negative weight")
    if np.count_nonzero(w) < minimum:
        raise ValueError(f"p, q: a rotation needs at least {minimum} corresponding points with positive weight, "
                         f"got {np.count_nonzero(w)}")
    return p, q, w


def centroid(x, w=None) -> np.ndarray:
    """The (weighted) centroid x̄ = Σ wᵢ xᵢ / Σ wᵢ of ``(n, d)`` points; w = 1 gives the notes' (1/n) Σ xᵢ.

    Notes: §2.2.1 step 2 (p̄ and q̄; with weights, the weighted mean makes Thm 2.2.1's cross term vanish).

    Parameters
    ----------
    x : (n, d) array
        Points, n ≥ 1.
    w : (n,) array or None
        Non-negative weights with a positive sum (None: all 1).

    Returns
    -------
    (d,) array
        x̄.

    Examples
    --------
    >>> centroid([[0.0, 0, 0], [3, 0, 0], [0, 6, 0]]).tolist()
    [1.0, 2.0, 0.0]
    """
    x = v.vectors(x, "x", None)
    if x.ndim != 2 or len(x) == 0:
        raise ValueError(f"x: expected shape (n, d) with n ≥ 1, got shape {x.shape}")
    w = np.ones(len(x)) if w is None else v.finite_array(w, "w")
    if w.shape != (len(x),) or np.any(w < 0) or not np.sum(w) > 0:
        raise ValueError(f"w: expected {len(x)} non-negative weights with a positive sum")
    return w @ x / np.sum(w)


def correspondence_matrices(p_prime, q_prime) -> tuple[np.ndarray, np.ndarray]:
    """The 4 × 4 matrices Pᵢ and Qᵢ of Thm 2.2.1's proof: Pᵢ q = q p'ᵢ and Qᵢ q = q'ᵢ q (Hamilton products,
    p'ᵢ and q'ᵢ as pure quaternions).

    Notes: Theorem 2.2.1 (proof). For p' = (p1, p2, p3) and q' = (r1, r2, r3)::

        P = [[0, −p1, −p2, −p3], [p1, 0, p3, −p2], [p2, −p3, 0, p1], [p3, p2, −p1, 0]]
        Q = [[0, −r1, −r2, −r3], [r1, 0, −r3, r2], [r2, r3, 0, −r1], [r3, −r2, r1, 0]]

    Both are skew-symmetric and commute, so Pᵢᵀ Qᵢ is symmetric with trace 0. Inputs ``(..., 3)``, outputs
    ``(..., 4, 4)``.

    Parameters
    ----------
    p_prime, q_prime : (..., 3) arrays
        Centred points p'ᵢ and q'ᵢ.

    Returns
    -------
    (P, Q) : two (..., 4, 4) arrays
    """
    p = v.vectors(p_prime, "p_prime", 3)
    r = v.vectors(q_prime, "q_prime", 3)
    v.same_leading_shape(p_prime=p, q_prime=r)
    (p1, p2, p3), (r1, r2, r3), z = np.moveaxis(p, -1, 0), np.moveaxis(r, -1, 0), np.zeros(p.shape[:-1])
    P = np.stack([np.stack(row, -1) for row in
                  ((z, -p1, -p2, -p3), (p1, z, p3, -p2), (p2, -p3, z, p1), (p3, p2, -p1, z))], -2)
    Q = np.stack([np.stack(row, -1) for row in
                  ((z, -r1, -r2, -r3), (r1, z, -r3, r2), (r2, r3, z, -r1), (r3, -r2, r1, z))], -2)
    return P, Q


def horn_matrix(p, q, w=None) -> np.ndarray:
    """Λ = Σᵢ wᵢ Pᵢᵀ Qᵢ built from the centred points p'ᵢ = pᵢ − p̄, q'ᵢ = qᵢ − q̄ (weighted centroids).

    Notes: Theorem 2.2.1 and §2.2.1 step 3. Λ is symmetric with trace 0 and in general indefinite;
    qᵀ Λ q = Σ wᵢ L_q(p'ᵢ) · q'ᵢ for a unit q.

    Parameters
    ----------
    p, q : (n, 3) arrays
        Corresponding points, n ≥ 3.
    w : (n,) array or None
        Weights ≥ 0 (None: all 1).

    Returns
    -------
    (4, 4) array
        Λ, symmetric with trace 0.

    Examples
    --------
    >>> # identical point sets: Λ's largest eigenvector is the identity quaternion
    >>> p = np.array([[1.0, 0, 0], [0, 1, 0], [0, 0, 1], [1, 1, 1]])
    >>> Lam = horn_matrix(p, p)
    >>> np.abs(np.linalg.eigh(Lam)[1][:, -1]).round(12).tolist()
    [1.0, 0.0, 0.0, 0.0]
    """
    _, _, p_c, q_c, w = _centred(p, q, w)
    return lambda_from_cross_covariance((w[:, None] * p_c).T @ q_c)


def _centred(p, q, w):
    """Validated pairs and weights about their weighted centroids: (p̄, q̄, p − p̄, q − q̄, w)."""
    p, q, w = _pairs(p, q, w)
    p_bar, q_bar = centroid(p, w), centroid(q, w)
    return p_bar, q_bar, p - p_bar, q - q_bar, w


def lambda_from_cross_covariance(S) -> np.ndarray:
    """Σᵢ wᵢ Pᵢᵀ Qᵢ written entry by entry with the nine sums S_ab = Σᵢ wᵢ p'ᵢ_a q'ᵢ_b (Horn 1987, eq. 40): each
    entry of Pᵢᵀ Qᵢ is a ± sum of products p'_a q'_b, so the sum over i needs only S — ``(..., 3, 3)`` →
    ``(..., 4, 4)``, symmetric by construction (tests check it against the literal sum of the notes' matrices).

    Notes: Theorem 2.2.1 (proof: the matrices Pᵢ, Qᵢ of :func:`correspondence_matrices`).

    Parameters
    ----------
    S : (..., 3, 3) array
        The cross-covariance sums S_ab.

    Returns
    -------
    (..., 4, 4) array
        Λ.
    """
    (xx, xy, xz), (yx, yy, yz), (zx, zy, zz) = np.moveaxis(np.asarray(S), (-2, -1), (0, 1))
    rows = ((xx + yy + zz, yz - zy, zx - xz, xy - yx),
            (yz - zy, xx - yy - zz, xy + yx, zx + xz),
            (zx - xz, xy + yx, -xx + yy - zz, yz + zy),
            (xy - yx, zx + xz, yz + zy, -xx - yy + zz))
    return np.stack([np.stack(row, -1) for row in rows], -2)


def optimal_quaternion(Lam, *, scale: float | None = None) -> tuple[np.ndarray, np.ndarray]:
    """The unit quaternion maximising qᵀ Λ q: the eigenvector of Λ's **largest algebraic** eigenvalue λ1.

    Notes: Theorem 2.2.1 (q = v₁). The notes' §2.2.1 says "use SVD": Λ is indefinite (trace 0), and the top
    singular vector belongs to the eigenvalue of largest *magnitude*, a different vector whenever −λ4 > λ1
    (docs/errata.md, E2.2-2). A symmetric eigensolver (``numpy.linalg.eigh``) is used instead.

    Returns ``(q, eigenvalues)`` with q0 ≥ 0 and λ1 ≥ λ2 ≥ λ3 ≥ λ4. Raises ``ValueError`` when λ1 − λ2 ≤
    ``GAP_RTOL`` · scale (the maximiser is not unique); ``scale`` defaults to max |λ|.

    Parameters
    ----------
    Lam : (4, 4) array
        A symmetric Λ.
    scale : float or None
        The size the eigen-gap test is relative to (None: max |λ|).

    Returns
    -------
    (q, eigenvalues) : (4,) and (4,) arrays
        The unit maximiser with q0 ≥ 0, and λ1 ≥ λ2 ≥ λ3 ≥ λ4.

    Examples
    --------
    >>> q, lam = optimal_quaternion(np.diag([4.0, 1.0, 0.0, -1.0]))  # the largest eigenvalue's eigenvector
    >>> (np.abs(q) + 0.0).tolist(), lam.tolist()
    ([1.0, 0.0, 0.0, 0.0], [4.0, 1.0, 0.0, -1.0])
    """
    Lam = v.finite_array(Lam, "Lambda")
    if Lam.shape != (4, 4):
        raise ValueError(f"Lambda: expected shape (4, 4), got shape {Lam.shape}")
    if np.max(np.abs(Lam - Lam.T)) > 1e-12 * max(1.0, np.max(np.abs(Lam))):
        raise ValueError("Lambda: expected a symmetric matrix")
    lam, V = np.linalg.eigh(Lam)
    lam, V = lam[::-1], V[:, ::-1]
    s = float(np.max(np.abs(lam))) if scale is None else scale
    if not lam[0] - lam[1] > GAP_RTOL * s:
        raise ValueError(
            f"Lambda: the two largest eigenvalues coincide (λ1 − λ2 = {lam[0] - lam[1]:.3g}, scale {s:.3g}): the "
            "optimal rotation is not unique — the points are collinear, coincident or too few")
    return quaternion.canonical(V[:, 0]), lam


def horn(p, q, w=None, *, centre: bool = True) -> RigidTransform:
    """The rigid motion T(x) = R x + t minimising Σ wᵢ ‖T(pᵢ) − qᵢ‖² (P onto Q), in closed form.

    Notes: Theorem 2.2.1. R = L_q with q the top eigenvector of Λ (:func:`optimal_quaternion`) and
    t = q̄ − R p̄, i.e. T(x) = L_q(x − p̄) + q̄. The notes print t = R p̄ − q̄, which moves the centroid to
    2 R p̄ − q̄ instead of q̄ (docs/errata.md, E2.2-1). With ``centre=False`` the rotation about the origin
    minimising Σ wᵢ ‖R pᵢ − qᵢ‖² (t = 0: Λ from the uncentred Σ wᵢ pᵢ qᵢᵀ), the problem of aligning directions.

    Parameters
    ----------
    p, q : (n, 3) arrays — corresponding points, n ≥ 3 with positive weight and not collinear (with
        ``centre=False``: not all on one line through the origin, n ≥ 2).
    w : (n,) array of weights ≥ 0, or None for 1.
    centre : bool — fit a translation (the notes' problem) or only a rotation about the origin.

    Returns
    -------
    RigidTransform — R ``(3, 3)`` and t ``(3,)``; ``ValueError`` where the optimal rotation is not unique.

    Examples
    --------
    >>> p = np.array([[1.0, 0, 0], [0, 1, 0], [0, 0, 1], [1, 1, 1]])
    >>> R = np.array([[0.0, -1, 0], [1, 0, 0], [0, 0, 1]])  # a quarter turn about z
    >>> T = horn(p, p @ R.T + [1.0, 2, 3])  # q = R p + t exactly
    >>> (T.R.round(12) + 0.0).tolist(), T.t.round(12).tolist()
    ([[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]], [1.0, 2.0, 3.0])
    """
    if centre:
        p_bar, q_bar, p_c, q_c, w = _centred(p, q, w)
    else:
        p_c, q_c, w = _pairs(p, q, w, minimum=2)
        p_bar = q_bar = np.zeros(3)
    size = max(float(np.abs(p_c).max()), float(np.abs(q_c).max()))
    if size > 0:  # R does not depend on the size: Λ at size 1 (its entries are products of coordinates)
        p_c, q_c = p_c / size, q_c / size
    scale = 0.5 * float(dot(w, dot(p_c, p_c) + dot(q_c, q_c)))
    r, _ = optimal_quaternion(lambda_from_cross_covariance((w[:, None] * p_c).T @ q_c), scale=scale)
    R = quaternion.matrix_from_quaternion(r, normalize=True)
    return RigidTransform(R, q_bar - R @ p_bar)


def registration_error(R, t, p, q, w=None) -> float:
    """E(T) = Σᵢ wᵢ ‖T(pᵢ) − qᵢ‖² over corresponding points, T(x) = R x + t.

    Notes: Definition 2.2.1 and §2.2.1 step 5. With w = 1 this is d_{‖·‖²}(T(P), Q) summed over the
    *correspondences* (pᵢ, qᵢ): the notes write a double sum over all pairs, Σ_{p∈P} Σ_{q∈Q}, which depends on the
    rotation only through R p̄ and so cannot register anything (docs/errata.md, E2.2-4).

    Parameters
    ----------
    R : (3, 3) array
        The rotation of T.
    t : (3,) array
        Its translation.
    p, q : (n, 3) arrays
        Corresponding points.
    w : (n,) array or None
        Weights (None: all 1).

    Returns
    -------
    float
        E(T), in units of length².

    Examples
    --------
    >>> p = np.array([[0.0, 0, 0], [1, 0, 0]])
    >>> float(registration_error(np.eye(3), [0.0, 0, 1], p, p))  # each point off by 1: E = 1 + 1
    2.0
    """
    T = RigidTransform(R, t)
    p = v.vectors(p, "p", 3)
    q = v.vectors(q, "q", 3)
    v.same_leading_shape(p=p, q=q)
    if p.ndim != 2:
        raise ValueError(f"p: expected shape (n, 3), got shape {p.shape}")
    w = np.ones(len(p)) if w is None else v.finite_array(w, "w")
    if w.shape != (len(p),):
        raise ValueError(f"w: expected shape ({len(p)},), got shape {w.shape}")
    return float(dot(w, np.sum((T(p) - q) ** 2, -1)))


def correspondence_weights(d) -> np.ndarray:
    """The notes' weights wᵢ = 1 − dᵢ² / maxⱼ dⱼ² for correspondence distances dᵢ = ‖pᵢ − qᵢ‖.

    Notes: §2.2.1 step 1. The farthest pair gets weight 0. Limits: all dᵢ = 0 (already aligned) gives wᵢ = 1;
    all dᵢ equal and positive makes every notes weight 0, and uniform weights wᵢ = 1 are returned instead.

    Parameters
    ----------
    d : (n,) array
        Correspondence distances ≥ 0, n ≥ 1.

    Returns
    -------
    (n,) array
        wᵢ ∈ [0, 1].

    Examples
    --------
    >>> correspondence_weights([0.0, 1.0, 3.0]).round(12).tolist()  # 1 − dᵢ²/max dⱼ²: 1, 1 − 1/9, 0
    [1.0, 0.888888888889, 0.0]
    """
    d = v.finite_array(d, "d")
    if d.ndim != 1 or len(d) == 0 or np.any(d < 0):
        raise ValueError(f"d: expected a non-empty (n,) array of distances ≥ 0, got shape {d.shape}")
    d2 = d * d
    top = np.max(d2)
    w = 1.0 - d2 / top if top > 0 else np.ones_like(d)
    return w if np.sum(w) > 0 else np.ones_like(d)


@dataclass(frozen=True)
class ICPResult:
    """Outcome of :func:`icp`: the motion (source → target), the notes' error E after each iteration, the
    number of iterations, why it stopped (``"threshold"``, ``"relative change"`` or ``"max iterations"``), and the
    final correspondences (target index per source point, −1 where rejected by distance or trimming)."""

    transform: RigidTransform
    errors: np.ndarray
    iterations: int
    converged: bool
    reason: str
    correspondences: np.ndarray = field(repr=False)


def _points(x, name: str) -> np.ndarray:
    """Vertices of a mesh (an object with ``.vertices``, or a ``(V, F)`` pair) or an ``(n, 3)`` point array."""
    if hasattr(x, "vertices"):
        x = x.vertices
    elif isinstance(x, tuple) and len(x) == 2:
        x = x[0]
    a = v.vectors(x, name, 3)
    if a.ndim != 2 or len(a) < 3:
        raise ValueError(f"{name}: expected an (n, 3) point array with n ≥ 3, got shape {a.shape}")
    return a


def point_to_plane_step(x, q, n, w) -> RigidTransform:
    """Linearised point-to-plane update (Chen–Medioni; Low 2004) about the centroid c of the xᵢ: minimise
    Σ wᵢ ((R (xᵢ − c) + c + t' − qᵢ)·nᵢ)² with R ≈ I + [α]×, the 6 × 6 weighted least squares
    [(xᵢ − c) × nᵢ, nᵢ] (α, t') = (qᵢ − xᵢ)·nᵢ (:func:`plane_increment`); x, q, n ``(k, 3)``, w ``(k,)``."""
    c = centroid(x, w)
    sw = np.sqrt(w)[:, None]
    A = np.concatenate([np.cross(x - c, n), n], axis=1) * sw
    b = np.sum((q - x) * n, axis=1) * sw[:, 0]
    return plane_increment(A, b, c)


def plane_increment(A, b, c) -> RigidTransform:
    """The least-squares ξ = (α, t') of A ξ = b, A ``(k, 6)``, b ``(k,)`` (one SVD-based solve, LAPACK's gelss,
    which also gives A's singular values), and its motion x ↦ R (x − c) + c + t', R the exact rotation by the
    vector α (not I + [α]×). ``ValueError`` when the smallest singular value is ≤ ``GAP_RTOL`` times the largest:
    a plane, a sphere or a surface of revolution slides on itself and ξ is not determined."""
    from scipy.linalg import lstsq

    xi, _, _, sv = lstsq(A, b, lapack_driver="gelss", check_finite=False)
    if not sv[-1] > GAP_RTOL * sv[0]:
        raise ValueError("point-to-plane: the correspondences do not constrain all six degrees of freedom "
                         "(a plane, a sphere or a surface of revolution slides on itself)")
    angle = float(np.linalg.norm(xi[:3]))
    axis = xi[:3] if angle > 0 else np.array([1.0, 0.0, 0.0])
    R = quaternion.matrix_from_quaternion(quaternion.quaternion_from_axis_angle(axis, angle))
    return RigidTransform(R, c + xi[3:] - R @ c)


class _PrunedSearch:
    """Exact nearest neighbours in Q of the rows of X within ``max_distance`` (inf and len(Q) beyond it), by
    ``scipy.spatial.cKDTree`` (built once, without compact nodes, which answer the far-off queries of early
    iterations faster, and with 32 points per leaf; the measurements are in docs/fast-paths.md).

    Pruned by the last iteration's matches (−1: none): uᵢ = ‖Xᵢ − Q[previousᵢ]‖ bounds the nearest distance from
    above, so a first query bounded by the 90th percentile of u answers most points and the rest are asked again with
    their largest uᵢ — the same neighbours as one unbounded query, found with less search.
    """

    def __init__(self, Q):
        from scipy.spatial import cKDTree

        self.Q = Q
        self.tree = cKDTree(Q, leafsize=32, compact_nodes=False)

    def __call__(self, X, previous, max_distance, workers):
        if np.all(previous < 0):
            return self.tree.query(X, workers=workers, distance_upper_bound=max_distance)
        u = np.where(previous >= 0, np.linalg.norm(X - self.Q[previous], axis=1) * (1 + 1e-12) + 1e-300, np.inf)
        first = min(float(np.quantile(u, 0.9)), max_distance)
        d, j = self.tree.query(X, workers=workers, distance_upper_bound=first)
        miss = ~np.isfinite(d)
        second = min(float(np.max(u[miss], initial=0.0)), max_distance)
        if np.any(miss) and second > first:
            d[miss], j[miss] = self.tree.query(X[miss], workers=workers, distance_upper_bound=second)
        return d, j


@dataclass(frozen=True)
class ICPProblem:
    """A validated :func:`icp` call (:func:`icp_problem`), and the rules every ICP loop shares — this module's and
    the fast path's (:mod:`fgraphics.fast.icp`): which pairs count and with what weight (:meth:`pairs`), when to
    stop (:meth:`stop`), and the result in the caller's units (:meth:`result`).

    Every length is divided by ``scale``, the power of two nearest the target's extent: the division is exact, so
    the loops see the same neighbours and round the same way as on the caller's points, while distances and sums
    of squares neither overflow nor underflow for coordinates from 1e-300 to 1e300 (``scipy``'s k-d tree squares
    coordinates: unscaled, its distances are 0 below ~1e-160 and inf above ~1e150). ``max_distance`` is inf where
    none was given; ``threshold`` stays in the caller's units."""

    P: np.ndarray
    Q: np.ndarray
    N: np.ndarray | None
    weights: str
    max_iterations: int
    threshold: float | None
    relative_tolerance: float
    max_distance: float
    trim: float | None
    initial: RigidTransform
    method: str
    rms_floor: float  # 1e-12 · D, D the diagonal of the target's bounding box: an RMS residual at rounding level
    scale: float

    def pairs(self, d) -> tuple[np.ndarray, np.ndarray]:
        """(keep, w) for the nearest distances ``d`` ``(n,)`` (inf beyond ``max_distance``): the pairs kept (within
        the ``trim`` quantile) and their weights ``(k,)``; ``ValueError`` when fewer than three are left."""
        keep = np.isfinite(d)
        if self.trim is not None:
            keep &= d <= np.quantile(d[keep], self.trim) if np.any(keep) else keep
        k = np.count_nonzero(keep)
        if k < 3:
            raise ValueError(f"icp: only {k} correspondences left (max_distance {self.max_distance}, trim "
                             f"{self.trim}): the point sets do not overlap")
        return keep, correspondence_weights(d[keep]) if self.weights == "notes" else np.ones(k)

    def stop(self, errors: list[float], n_pairs: int) -> str | None:
        """Why to stop after the (scaled) errors so far, the last from ``n_pairs`` pairs: ``"threshold"`` (E ≤
        threshold; by default n · (1e-12 · D)², D the target's bounding-box diagonal), ``"relative change"``,
        ``"max iterations"``, or None to go on."""
        if self.threshold is None:
            reached = errors[-1] <= n_pairs * self.rms_floor**2
        else:
            with np.errstate(over="ignore", under="ignore"):  # E s² saturates: inf above any threshold, 0 below
                reached = bool(np.float64(errors[-1]) * self.scale * self.scale <= self.threshold)
        if reached:
            return "threshold"
        if len(errors) > 1 and abs(errors[-2] - errors[-1]) <= self.relative_tolerance * errors[-2]:
            return "relative change"
        return "max iterations" if len(errors) >= self.max_iterations else None

    def result(self, T: RigidTransform, errors: list[float], reason: str, index: np.ndarray) -> ICPResult:
        """The :class:`ICPResult` in the caller's units: T's translation times ``scale``, E times scale² (inf or
        0 where E itself is beyond float64, for coordinates near 1e±300)."""
        with np.errstate(over="ignore", under="ignore"):
            E = np.array(errors) * self.scale * self.scale
        return ICPResult(RigidTransform(T.R, T.t * self.scale), E, len(errors), reason != "max iterations",
                         reason, index)


def icp_problem(source, target, *, weights="notes", max_iterations=100, threshold=None, relative_tolerance=1e-10,
                max_distance=None, trim=None, initial=None, method="point-to-point",
                target_normals=None) -> ICPProblem:
    """The arguments of :func:`icp` (same names, same meaning) validated into an :class:`ICPProblem`: P and Q as
    ``(n, 3)`` and ``(m, 3)`` float64 arrays (mesh vertices taken out), the target's unit normals ``(m, 3)`` for
    point-to-plane (or None), the initial motion (identity when None); ``ValueError`` for anything else.

    Notes: §2.2.1 (the loop's inputs and its stopping rule)."""
    P = _points(source, "source")
    Q = _points(target, "target")
    if weights not in ("notes", "uniform"):
        raise ValueError(f"weights: expected 'notes' or 'uniform', got {weights!r}")
    if method not in ("point-to-point", "point-to-plane"):
        raise ValueError(f"method: expected 'point-to-point' or 'point-to-plane', got {method!r}")
    if isinstance(max_iterations, bool) or not isinstance(max_iterations, (int, np.integer)) or max_iterations < 1:
        raise ValueError(f"max_iterations: expected a positive integer, got {max_iterations!r}")
    lo, hi = extents(Q)
    s = _exact_scale(float(np.max(hi - lo)))
    threshold = None if threshold is None else v.finite_scalar(threshold, "threshold")
    relative_tolerance = v.finite_scalar(relative_tolerance, "relative_tolerance")
    max_distance = np.inf if max_distance is None else v.positive_scalar(max_distance, "max_distance") / s
    if trim is not None and not (v.finite_scalar(trim, "trim") > 0 and trim <= 1):
        raise ValueError(f"trim: expected a fraction in (0, 1], got {trim}")
    N = None
    if method == "point-to-plane":
        if target_normals is None and hasattr(target, "vertex_normals"):
            target_normals = target.vertex_normals
        if target_normals is None:
            raise ValueError("target_normals: point-to-plane needs one normal per target point")
        N = v.unit_vectors(target_normals, "target_normals", 3, atol=1e-6)
        if N.shape != Q.shape:
            raise ValueError(f"target_normals: expected shape {Q.shape}, got shape {N.shape}")
    T = RigidTransform.identity() if initial is None else initial
    if not isinstance(T, RigidTransform):
        raise ValueError(f"initial: expected a RigidTransform, got {type(T).__name__}")
    Q = Q / s
    return ICPProblem(P / s, Q, N, weights, int(max_iterations), threshold, relative_tolerance, max_distance, trim,
                      RigidTransform(T.R, T.t / s), method, 1e-12 * float(np.linalg.norm((hi - lo) / s)), s)


def _exact_scale(extent: float) -> float:
    """2ᵏ nearest a largest extent (1 where it is 0 or not finite)."""
    return float(2.0 ** np.round(np.log2(extent))) if 0 < extent < np.inf else 1.0


def icp(source, target, *, weights: str = "notes", max_iterations: int = 100, threshold: float | None = None,
        relative_tolerance: float = 1e-10, max_distance: float | None = None, trim: float | None = None,
        initial: RigidTransform | None = None, method: str = "point-to-point", target_normals=None,
        workers: int = -1) -> ICPResult:
    """Iterative closest point: find T (source P → target Q) by alternating correspondences and Horn's step.

    Notes: §2.2.1. Each iteration: (1) for every pᵢ the nearest qᵢ ∈ Q (``scipy.spatial.cKDTree`` on Q, built
    once), with weights wᵢ (``weights="notes"``: 1 − dᵢ²/max d², :func:`correspondence_weights`; ``"uniform"``:
    1); (2–3) the optimal increment by Thm 2.2.1 (:func:`horn`); (4) apply it; (5) E(T) = Σ wᵢ ‖T pᵢ − qᵢ‖².
    Stops when E ≤ ``threshold`` (the notes' rule; by default n · (1e-12 · D)², D the diagonal of the target's
    bounding box: an RMS residual at rounding level, where the relative change is noise), when
    |ΔE| ≤ ``relative_tolerance`` · E_prev, or after ``max_iterations``.

    Beyond the notes: ``max_distance`` rejects pairs farther apart; ``trim`` ∈ (0, 1] keeps that fraction of the
    closest pairs (partial overlap); ``initial`` starts from a given motion; ``method="point-to-plane"``
    minimises Σ wᵢ ((T pᵢ − qᵢ)·nᵢ)² with ``target_normals`` (taken from the target's ``vertex_normals`` when it
    is a mesh object). ``source`` and ``target`` are ``(n, 3)`` arrays, ``(V, F)`` pairs or mesh objects.

    With uniform weights and no rejection the error never increases from one iteration to the next.
    Raises ``ValueError`` for fewer than three matched pairs (no overlap), degenerate (collinear) matches and bad
    input.

    Parameters
    ----------
    source, target : (n, 3) arrays, (V, F) pairs or mesh objects
        P, moved onto Q.
    weights : {"notes", "uniform"}
        The correspondence weights.
    max_iterations : int
        At most this many iterations.
    threshold : float or None
        Stop when E ≤ threshold (None: rounding level).
    relative_tolerance : float
        Stop when |ΔE| ≤ this · E_prev.
    max_distance : float or None
        Reject pairs farther apart.
    trim : float or None
        Keep this fraction of the closest pairs.
    initial : RigidTransform or None
        The starting motion.
    method : {"point-to-point", "point-to-plane"}
        The error minimised.
    target_normals : (m, 3) array or None
        Unit normals of the target (point-to-plane).
    workers : int
        Threads of the nearest-neighbour queries (−1: all).

    Returns
    -------
    ICPResult
        transform (RigidTransform), errors per iteration, iterations, converged, reason, correspondences.

    Examples
    --------
    >>> from fgraphics.mesh import generate
    >>> V, _ = generate.platonic('icosahedron')
    >>> result = icp(V, V + [0.01, 0.0, 0.0])  # a copy moved by 0.01 along x
    >>> result.transform.t.round(9).tolist(), bool(np.allclose(result.transform.R, np.eye(3)))
    ([0.01, 0.0, 0.0], True)
    """
    problem = icp_problem(source, target, weights=weights, max_iterations=max_iterations, threshold=threshold,
                          relative_tolerance=relative_tolerance, max_distance=max_distance, trim=trim,
                          initial=initial, method=method, target_normals=target_normals)
    P, Q, T = problem.P, problem.Q, problem.initial
    search = _PrunedSearch(Q)
    errors: list[float] = []
    matched = np.full(len(P), -1)
    while True:
        X = T(P)
        d, j = search(X, matched, problem.max_distance, workers)
        keep, w = problem.pairs(d)
        x, y = X[keep], Q[j[keep]]
        if problem.method == "point-to-point":
            step = horn(x, y, w)
            residual = step(x) - y
            error = float(dot(w, dot(residual, residual)))  # E(T), as registration_error
        else:
            n = problem.N[j[keep]]
            step = point_to_plane_step(x, y, n, w)
            error = float(dot(w, dot(step(x) - y, n) ** 2))
        T = step @ T
        matched = np.where(np.isfinite(d), j, -1)
        errors.append(error)
        reason = problem.stop(errors, len(x))
        if reason is not None:
            return problem.result(T, errors, reason, np.where(keep, j, -1))
