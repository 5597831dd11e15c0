"""drjit fast path of Horn's registration (:mod:`fgraphics.icp`): Λ accumulated in drjit, for one problem or a
batch of equal-size problems, then the symmetric eigen-solve (in drjit for a batch; LAPACK's for one problem).

Λ is accumulated from the 3 × 3 weighted cross-covariance S = Σ wᵢ p'ᵢ q'ᵢᵀ (two block sums: the centroids,
then S about them, so no large-offset cancellation) and assembled in closed form (Horn 1987's N matrix,
identical to the notes' Σ wᵢ Pᵢᵀ Qᵢ — 9 sums per point instead of 64 products). The 4 × 4 symmetric eigen-solve
is a cyclic Jacobi iteration in drjit, vectorised over the batch (8 sweeps: it converges quadratically and reaches
rounding after 5, measured 1.2e-14 against LAPACK).

The fast ICP is a loop of its own on the reference's validated problem and rules (:class:`fgraphics.icp.
ICPProblem`): nanoflann's exact k-d tree for the correspondences and Horn's step on (3, n) columns written in
place, no BLAS call on the long axis (OpenBLAS's spinning threads slow the next query: see ``_linalg.dot``).
"""

from __future__ import annotations

import os
import warnings

import numpy as np

from .. import _validate as v
from .. import icp as reference
from .. import quaternion
from .._linalg import dot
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


#: Points per nanoflann leaf (the fastest of 8–32 on the bunny's queries: docs/fast-paths.md).
LEAF_SIZE = 16


class _Nearest:
    """Exact nearest neighbours in Q by nanoflann's k-d tree (``pynanoflann``, the engine of Open3D's KDTreeFlann;
    queries on ``workers`` threads): the same neighbours as scipy's cKDTree (every index equal, tested), found
    faster than by pykdtree or cKDTree (docs/fast-paths.md)."""

    def __init__(self, Q, workers: int):
        from pynanoflann import KDTree

        self.m = len(Q)
        self.tree = KDTree(n_neighbors=1, metric="L2", leaf_size=LEAF_SIZE)
        self.tree.fit(Q)
        self.jobs = (os.cpu_count() or 1) if workers == -1 else max(int(workers), 1)

    def __call__(self, X, max_distance):
        """(d, j) ``(n,)``: the distance to the nearest point of Q and its index; inf and m where it is not nearer
        than ``max_distance`` (as scipy's bounded query)."""
        d, j = self.tree.kneighbors(X, n_jobs=self.jobs)
        d, j = d[:, 0], j[:, 0].astype(np.intp)
        far = ~(d < max_distance)
        if np.any(far):
            d[far], j[far] = np.inf, self.m
        return d, j


class _Columns:
    """One ICP run's (3, n) coordinate rows and the buffers it writes in place every iteration: a fresh numpy
    array of this size is new pages from the system each time (an order of magnitude slower than writing in place:
    docs/fast-paths.md), and the (3, n) layout makes each sum one contiguous pass."""

    def __init__(self, P, Q, N=None):
        n = len(P)
        self.P, self.Q = np.ascontiguousarray(P.T), np.ascontiguousarray(Q.T)
        self.X, self.Y, self.x_c, self.y_c, self.E = (np.empty((3, n)) for _ in range(5))
        self.rows = np.empty((n, 3))
        if N is not None:  # point-to-plane: the target's normals, those of the matches, and Aᵀ
            self.N, self.n, self.A = np.ascontiguousarray(N.T), np.empty((3, n)), np.empty((6, n))

    def moved(self, R, t) -> np.ndarray:
        """X = R P + t, and its rows (the kd-tree's queries) — einsum, not a BLAS product: see _linalg.dot."""
        np.einsum("ij,jn->in", R, self.P, out=self.X)
        self.X += t[:, None]
        self.rows[...] = self.X.T
        return self.X

    def matched(self, j) -> np.ndarray:
        """Y = the target points Q[j] as columns (an index beyond Q, no match, gives the last point: unused)."""
        return np.take(self.Q, j, axis=1, out=self.Y, mode="clip")

    def normals(self, j) -> np.ndarray:
        """The target's normals N[j] as columns (as :meth:`matched`)."""
        return np.take(self.N, j, axis=1, out=self.n, mode="clip")


def _centroid(x, w):
    """Σ wᵢ xᵢ / Σ wᵢ of the columns of x ``(3, k)`` (w None: the plain mean) — ``x @ w`` is a BLAS gemv, which
    leaves no threads spinning (measured)."""
    return x.sum(1) / x.shape[1] if w is None else x @ w / float(np.sum(w))


def _horn_step(x, y, w, columns):
    """Thm 2.2.1 on columns: the (R, t) minimising Σ wᵢ ‖R xᵢ + t − yᵢ‖² for x, y ``(3, k)`` and w ``(k,)`` (None:
    all 1), and that minimum E. Weighted centroids x̄, ȳ; S = Σ wᵢ x'ᵢ y'ᵢᵀ; Λ(S) and its top eigenvector (the
    reference's :func:`~fgraphics.icp.lambda_from_cross_covariance` and :func:`~fgraphics.icp.optimal_quaternion`,
    with its eigen-gap test at s = ½ Σ wᵢ (‖x'ᵢ‖² + ‖y'ᵢ‖²)); t = ȳ − R x̄; E = Σ wᵢ ‖R x'ᵢ − y'ᵢ‖². It
    overwrites the buffers of ``columns``."""
    k = x.shape[1]
    x_c, y_c, E = columns.x_c[:, :k], columns.y_c[:, :k], columns.E[:, :k]
    x_bar, y_bar = _centroid(x, w), _centroid(y, w)
    np.subtract(x, x_bar[:, None], out=x_c)
    np.subtract(y, y_bar[:, None], out=y_c)
    wx = x_c if w is None else np.multiply(x_c, w, out=E)  # E's buffer until E is computed

    def weighted(a):  # Σ wᵢ ‖aᵢ‖² over the columns of a
        return float(np.einsum("in,in->", a, a)) if w is None else float(dot(w, np.einsum("in,in->n", a, a)))

    S = np.einsum("in,jn->ij", wx, y_c)
    scale = 0.5 * (float(np.einsum("in,in->", wx, x_c)) + weighted(y_c))
    r, _ = reference.optimal_quaternion(reference.lambda_from_cross_covariance(S), scale=scale)
    R = quaternion.matrix_from_quaternion(r, normalize=True)
    np.einsum("ij,jn->in", R, x_c, out=E)
    E -= y_c
    return R, y_bar - R @ x_bar, weighted(E)


def _plane_step(x, y, n, w, columns):
    """The reference's point-to-plane step (:func:`~fgraphics.icp.point_to_plane_step`) on columns: x, y and the
    unit normals n ``(3, k)``, w ``(k,)`` (None: all 1). c the weighted centroid of x, Aᵀ = [(x − c) × n; n] √w
    ``(6, k)`` and b = ((y − x)·n) √w, solved by :func:`~fgraphics.icp.plane_increment`; returns (R, t) and
    E = Σ wᵢ ((R xᵢ + t − yᵢ)·nᵢ)²."""
    k = x.shape[1]
    x_c, A, E = columns.x_c[:, :k], columns.A[:, :k], columns.E[:, :k]
    c = _centroid(x, w)
    np.subtract(x, c[:, None], out=x_c)
    for i in range(3):  # (x − c) × n, a row at a time
        a, b_ = (i + 1) % 3, (i + 2) % 3
        np.subtract(x_c[a] * n[b_], x_c[b_] * n[a], out=A[i])
    A[3:] = n
    np.subtract(y, x, out=E)
    b = np.einsum("in,in->n", E, n)
    if w is not None:
        sw = np.sqrt(w)
        A *= sw
        b *= sw
    step = reference.plane_increment(A.T, b, c)
    np.einsum("ij,jn->in", step.R, x, out=E)
    E += step.t[:, None]
    E -= y
    r = np.einsum("in,in->n", E, n)
    return step.R, step.t, float(dot(r, r) if w is None else dot(w, r * r))


def icp(source, target, *, workers: int = -1, **options) -> reference.ICPResult:
    """Fast :func:`fgraphics.icp.icp` (Notes: §2.2.1): the same arguments, rules and result (:func:`~fgraphics.icp.
    icp_problem`), its nearest neighbours found by nanoflann (:class:`_Nearest`) and its Horn step computed on
    (3, n) columns in place (:func:`_horn_step`), or the point-to-plane step on columns (:func:`_plane_step`).
    Without pynanoflann (the ``fast`` extra) it warns
    (:class:`~fgraphics.fast.FastPathUnavailable`) and runs the reference.

    Parameters
    ----------
    source, target : (n, 3) arrays, (V, F) pairs or mesh objects
        P, moved onto Q.
    workers : int
        Threads of the nearest-neighbour queries (−1: one per core).
    **options
        The keyword arguments of :func:`fgraphics.icp.icp`.

    Returns
    -------
    ICPResult
        As :func:`fgraphics.icp.icp`'s: the same transforms to rounding of the sums, the same correspondences.
    """
    problem = reference.icp_problem(source, target, **options)
    try:
        nearest = _Nearest(problem.Q, workers)
    except ImportError:
        warnings.warn("pynanoflann is not installed (pip install 'fgraphics[fast]'): the fast ICP runs the "
                      "reference", FastPathUnavailable, stacklevel=2)
        return reference.icp(source, target, workers=workers, **options)
    columns = _Columns(problem.P, problem.Q, problem.N)
    R, t = problem.initial.R, problem.initial.t
    errors: list[float] = []
    while True:
        X = columns.moved(R, t)
        d, j = nearest(columns.rows, problem.max_distance)
        keep, w = problem.pairs(d)
        Y = columns.matched(j)
        x, y = (X, Y) if len(w) == X.shape[1] else (X[:, keep], Y[:, keep])
        w_step = None if problem.weights == "uniform" else w
        if problem.method == "point-to-point":
            R_step, t_step, error = _horn_step(x, y, w_step, columns)
        else:
            n = columns.normals(j) if len(w) == X.shape[1] else columns.normals(j)[:, keep]
            R_step, t_step, error = _plane_step(x, y, n, w_step, columns)
        R, t = R_step @ R, R_step @ t + t_step
        errors.append(error)
        reason = problem.stop(errors, len(w))
        if reason is not None:
            return problem.result(RigidTransform(R, t), errors, reason, np.where(keep, j, -1))
