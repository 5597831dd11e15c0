"""drjit fast path of Horn's registration (:mod:`fgraphics.icp`): Λ accumulated in drjit, for one problem or a
batch of equal-size problems, then the symmetric eigen-solve (in drjit for a batch; LAPACK's for one problem).

Λ is accumulated from the 3 × 3 weighted cross-covariance S = Σ wᵢ p'ᵢ q'ᵢᵀ (two block sums: the centroids,
then S about them, so no large-offset cancellation) and assembled in closed form (Horn 1987's N matrix,
identical to the notes' Σ wᵢ Pᵢᵀ Qᵢ — 9 sums per point instead of 64 products). The 4 × 4 symmetric eigen-solve
is a cyclic Jacobi iteration in drjit, vectorised over the batch (8 sweeps: it converges quadratically and reaches
rounding after 5, measured 1.2e-14 against LAPACK). The fast ICP finds its correspondences with ``pykdtree``.
"""

from __future__ import annotations

import warnings

import numpy as np

from .. import _validate as v
from .. import icp as reference
from .. import quaternion
from ..rigid import RigidTransform
from . import Batch, FastPathUnavailable, falls_back_to

__all__ = ["horn_matrix", "horn", "icp"]


def _problems(p, q, w):
    """Shapes checked in numpy: ``(..., n, 3)`` pairs, ``(..., n)`` weights ≥ 0 (1 when omitted)."""
    p = v.vectors(p, "p", 3)
    q = v.vectors(q, "q", 3)
    if p.ndim < 2:
        raise ValueError(f"p: expected shape (..., n, 3), got shape {p.shape}")
    v.same_leading_shape(p=p, q=q)
    w = np.ones(p.shape[:-1]) if w is None else v.finite_array(w, "w")
    if w.shape != p.shape[:-1]:
        raise ValueError(f"w: expected shape {p.shape[:-1]}, got shape {w.shape}")
    v.nonzero_where(w >= 0, "w: expected non-negative weights, got a negative weight")
    v.nonzero_where(np.count_nonzero(w, axis=-1) >= 3, "p, q: a rotation needs at least 3 corresponding points "
                                                       "with positive weight")
    return p, q, w


def _cross_covariance(p, q, w, precision):
    """Per problem: Σw, the weighted centroids p̄, q̄ and S = Σ wᵢ (pᵢ − p̄)(qᵢ − q̄)ᵀ, by drjit block sums."""
    import drjit as dr

    n = p.shape[-2]
    batch = Batch(precision, p, q, w[..., None])
    p1, p2, p3 = batch.columns(p, "p", 3)
    q1, q2, q3 = batch.columns(q, "q", 3)
    (wi,) = batch.columns(w[..., None], "w", 1)
    sums = [dr.block_sum(x, n) for x in (wi, wi * p1, wi * p2, wi * p3, wi * q1, wi * q2, wi * q3)]
    W = sums[0]
    block = batch.i // n
    pb = [dr.gather(batch.Float, s / W, block) for s in sums[1:4]]
    qb = [dr.gather(batch.Float, s / W, block) for s in sums[4:7]]
    pc = [p1 - pb[0], p2 - pb[1], p3 - pb[2]]
    qc = [q1 - qb[0], q2 - qb[1], q3 - qb[2]]
    S = [dr.block_sum(wi * a * b, n) for a in pc for b in qc]
    dr.eval(W, *sums, *S)
    lead = p.shape[:-2]
    out = [np.asarray(x, dtype=np.float64).reshape(lead) for x in (W, *sums[1:], *S)]
    W, centroids, S = out[0], np.stack(out[1:7], -1) / out[0][..., None], np.stack(out[7:], -1)
    return W, centroids[..., :3], centroids[..., 3:], S.reshape(lead + (3, 3))


@falls_back_to(reference.horn_matrix)
def horn_matrix(p, q, w=None, *, precision: str = "float64") -> np.ndarray:
    """Fast :func:`fgraphics.icp.horn_matrix` (Notes: Theorem 2.2.1), batched: ``(..., n, 3)`` → ``(..., 4, 4)``."""
    p, q, w = _problems(p, q, w)
    return reference.lambda_from_cross_covariance(_cross_covariance(p, q, w, precision)[3])


JACOBI_SWEEPS = 8


def symmetric_eigen4(Lam, precision):
    """Eigenvalues and eigenvectors (columns) of a batch of symmetric 4 × 4 matrices by cyclic Jacobi rotations:
    for each pair (p, q), t = sign(θ)/(|θ| + √(θ² + 1)) with θ = (a_qq − a_pp)/(2 a_pq), c = 1/√(t² + 1), s = tc,
    A ← Jᵀ A J and V ← V J."""
    import drjit as dr

    batch = Batch(precision, Lam.reshape(Lam.shape[:-2] + (16,)))
    entries = batch.columns(Lam.reshape(Lam.shape[:-2] + (16,)), "Lambda", 16)
    a = [[entries[4 * i + j] for j in range(4)] for i in range(4)]
    V = [[dr.full(batch.Float, 1.0 if i == j else 0.0, batch.n) for j in range(4)] for i in range(4)]
    for _ in range(JACOBI_SWEEPS):
        for p in range(3):
            for q in range(p + 1, 4):
                small = dr.abs(a[p][q]) <= 1e-300
                theta = (a[q][q] - a[p][p]) / (2 * dr.select(small, 1.0, a[p][q]))
                t = dr.select(small, 0.0, dr.sign(theta) / (dr.abs(theta) + dr.sqrt(theta * theta + 1)))
                c = 1 / dr.sqrt(t * t + 1)
                s = t * c
                for k in range(4):
                    a[k][p], a[k][q] = c * a[k][p] - s * a[k][q], s * a[k][p] + c * a[k][q]
                for k in range(4):
                    a[p][k], a[q][k] = c * a[p][k] - s * a[q][k], s * a[p][k] + c * a[q][k]
                for k in range(4):
                    V[k][p], V[k][q] = c * V[k][p] - s * V[k][q], s * V[k][p] + c * V[k][q]
        dr.eval(a, V)
    lam, vectors = batch.results([[a[i][i] for i in range(4)], [V[i][j] for i in range(4) for j in range(4)]])
    return lam, vectors.reshape(vectors.shape[:-1] + (4, 4))


def _batched_horn(p, q, w, precision):
    """(R, t) of every problem of the batch, with the reference's eigen-gap check per problem."""
    p, q, w = _problems(p, q, w)
    W, p_bar, q_bar, S = _cross_covariance(p, q, w, precision)
    Lam = reference.lambda_from_cross_covariance(S)
    scale = 0.5 * np.einsum("...n,...n->...", w, np.sum((p - p_bar[..., None, :]) ** 2, -1)
                            + np.sum((q - q_bar[..., None, :]) ** 2, -1))
    if Lam.ndim == 2:  # one problem: LAPACK's eigh (the reference's solve); tracing the Jacobi sweeps costs more
        r, _ = reference.optimal_quaternion(Lam, scale=float(scale))
        R = quaternion.matrix_from_quaternion(r, normalize=True)
        return R, q_bar - R @ p_bar
    lam, V = symmetric_eigen4(Lam, precision)
    order = np.argsort(lam, axis=-1)
    lam = np.take_along_axis(lam, order, -1)
    V = np.take_along_axis(V, order[..., None, :], -1)
    v.nonzero_where(lam[..., 3] - lam[..., 2] > reference.GAP_RTOL * scale,
                    "Lambda: the two largest eigenvalues coincide: the optimal rotation is not unique — the points "
                    "are collinear, coincident or too few, problem")
    R = quaternion.matrix_from_quaternion(V[..., :, 3], normalize=True)
    return R, q_bar - np.einsum("...ij,...j->...i", R, p_bar)


@falls_back_to(reference.horn)
def horn(p, q, w=None, *, precision: str = "float64"):
    """Fast :func:`fgraphics.icp.horn` (Notes: Theorem 2.2.1): a ``RigidTransform`` for ``(n, 3)`` inputs, and
    ``(R, t)`` arrays of shapes ``(..., 3, 3)`` and ``(..., 3)`` for a batch ``(..., n, 3)`` of problems."""
    R, t = _batched_horn(p, q, w, precision)
    return RigidTransform(R, t) if R.ndim == 2 else (R, t)


class CertifiedSearch:
    """Exact nearest neighbours in Q by ``pykdtree`` (k-d tree queries in parallel with OpenMP), re-using the last
    iteration's match wherever a bound proves it unchanged.

    A query asks for the two nearest points: the match jᵢ at dᵢ and Lᵢ, the distance to the second (or
    ``max_distance`` where that lies beyond it). When Xᵢ then moves by δᵢ = ‖Xᵢ' − Xᵢ‖, every point of Q but jᵢ
    stays at least Lᵢ − δᵢ away, so ‖Xᵢ' − Q_jᵢ‖ < Lᵢ − δᵢ proves that jᵢ is still the nearest (Lᵢ ← Lᵢ − δᵢ);
    only the other points are asked again. The answer is that of a full query — the same neighbours as
    ``cKDTree`` (a tie is always asked again) — with the search shrinking as ICP converges. ``previous`` and
    ``workers`` are not needed (OpenMP takes the cores: ``OMP_NUM_THREADS``).
    """

    MARGIN = 1e-12  # relative slack on both sides of the bound: rounding of the float64 distances

    def __init__(self, Q):
        from pykdtree.kdtree import KDTree

        self.Q = np.ascontiguousarray(Q, dtype=np.float64)
        self.tree = KDTree(self.Q)
        self.X = None

    def _ask(self, X, max_distance):
        bound = float(max_distance) if np.isfinite(max_distance) else None
        d, j = self.tree.query(np.ascontiguousarray(X), k=2, distance_upper_bound=bound)
        return d[:, 0], j[:, 0].astype(np.intp), np.minimum(d[:, 1], max_distance)

    def __call__(self, X, previous, max_distance, workers):
        n = len(self.Q)
        if self.X is None:
            self.d, self.j, self.L = self._ask(X, max_distance)
        else:
            delta = np.linalg.norm(X - self.X, axis=1)
            matched = self.j < n
            d_match = np.linalg.norm(X - self.Q[np.where(matched, self.j, 0)], axis=1)
            L = self.L - delta * (1 + self.MARGIN)
            kept = matched & (d_match * (1 + self.MARGIN) < L * (1 - self.MARGIN))
            self.d[kept], self.L[kept] = d_match[kept], L[kept]
            ask = ~kept
            if np.any(ask):
                self.d[ask], self.j[ask], self.L[ask] = self._ask(X[ask], max_distance)
        self.X = X.copy()
        return self.d.copy(), self.j.copy()  # a kept match is nearer than L ≤ max_distance: never beyond the bound


def icp(source, target, **options) -> reference.ICPResult:
    """Fast :func:`fgraphics.icp.icp` (Notes: §2.2.1): the reference loop, its correspondences found by
    ``pykdtree`` and kept where a bound proves them unchanged (:class:`CertifiedSearch`: the same exact nearest
    neighbours as ``cKDTree``), its Horn step the reference's numpy one — measured faster for one problem than the drjit Horn (bunny, 28k pairs: 3.8 ms against
    5.3 ms), and it leaves no drjit thread pool to contend with OpenMP's. Without pykdtree (the ``fast`` extra)
    it warns (:class:`~fgraphics.fast.FastPathUnavailable`) and runs the reference."""
    try:
        import pykdtree.kdtree  # noqa: F401
    except ImportError:
        warnings.warn("pykdtree is not installed (pip install 'fgraphics[fast]'): the fast ICP runs the reference",
                      FastPathUnavailable, stacklevel=2)
        return reference.icp(source, target, **options)
    return reference.iterate(reference.horn, source, target, nearest=CertifiedSearch, **options)
