"""Blending rigid transformations and skinning (§3.5): matrices, naive, slerp, QLB, ScLERP, DLB, LBS and DQS.

Quaternions are scalar-first ``(..., 4)``, dual quaternions ``(..., 8)`` (real part first), homogeneous matrices
``(..., 4, 4)`` acting on column vectors — as in :mod:`fgraphics.quaternion` and :mod:`fgraphics.dualquat`.

Conventions
-----------
* τ ∈ [0, 1] (``ValueError`` outside, unless ``extrapolate=True``); τ = 0 gives the first key.
* **Shortest path** (the notes' sgn rule, §3.5.2): before interpolating, the second key is replaced by its
  antipode when r₁·r₂ < 0 (for dual quaternions: when the real parts have a negative 4-D dot product). Pass
  ``shortest=False`` to interpolate the keys exactly as given and see the antipodality artefact.
* **n-way blends** (QLB, DLB) align every key to the hemisphere of a **pivot** before summing: the key of largest
  weight by default (``pivot="heaviest"``), or the index given. The rule changes the answer when keys lie on both
  sides; Kavan et al. (2008) use the same choice.
* Weights are validated: finite, ≥ 0, summing to 1 within 1e-9 (``ValueError`` otherwise).

References
----------
Shoemake, K. (1985), doi:10.1145/325165.325242. Kavan, L. et al. (2008), doi:10.1145/1409625.1409627.
"""

from __future__ import annotations

import numpy as np

from . import _validate as v
from . import dualquat as dq
from . import quaternion as quat
from ._linalg import dot

__all__ = [
    "matrix_blend",
    "rigidity_defect",
    "naive_interpolation",
    "slerp",
    "slerp_power",
    "qlb",
    "sclerp",
    "dlb",
    "dlb_n",
    "linear_blend_skinning",
    "dual_quaternion_skinning",
]

WEIGHT_ATOL = 1e-9


def _tau(tau, extrapolate: bool) -> np.ndarray:
    tau = v.finite_array(tau, "tau")
    if not extrapolate and np.any((tau < 0) | (tau > 1)):
        raise ValueError(f"tau: expected values in [0, 1] (or extrapolate=True), got [{tau.min()}, {tau.max()}]")
    return tau


def _weights(w, n_keys: int | None = None, *, allow_unweighted: bool = False) -> np.ndarray:
    """(..., n) convex weights: finite, non-negative, summing to one (or, with ``allow_unweighted``, all zero)."""
    w = v.vectors(w, "weights", None)
    if n_keys is not None and w.shape[-1] != n_keys:
        raise ValueError(f"weights: expected {n_keys} weights per row (one per key), got {w.shape[-1]}")
    if w.size and w.min() < 0:  # one pass over all the weights; the row-wise test only to name the row
        v.nonzero_where(np.all(w >= 0, axis=-1), "weights: expected non-negative weights")
    total = w @ np.ones(w.shape[-1])
    ok = np.abs(total - 1) <= WEIGHT_ATOL
    if allow_unweighted:
        ok |= total == 0
    v.nonzero_where(ok, "weights: expected weights summing to 1" + (" (or all 0: unweighted)" if allow_unweighted
                                                                      else " (unweighted='identity' allows all 0)"))
    return w


UNWEIGHTED = ("raise", "identity")


def _unweighted_rows(w: np.ndarray, unweighted: str) -> np.ndarray:
    """Whether each row of weights is all zero (a vertex bound to no bone), for ``unweighted="identity"``."""
    if unweighted not in UNWEIGHTED:
        raise ValueError(f"unweighted: expected 'raise' or 'identity', got {unweighted!r}")
    return np.all(w == 0, axis=-1)


def matrix_blend(weights, matrices) -> np.ndarray:
    """T = Σ wᵢ Tᵢ for homogeneous 4 × 4 matrices (the blend need not be rigid: see :func:`rigidity_defect`).

    Notes: §3.5 and §3.5.1 (homogeneous matrices; coordinate invariant, not shortest-path, candy-wrapper).

    Parameters
    ----------
    weights : (..., n) convex weights.
    matrices : (n, 4, 4) key transformations.

    Returns
    -------
    (..., 4, 4) array
        The blended matrices, one per row of weights.

    Examples
    --------
    >>> T = np.eye(4); T[:3, 3] = [2.0, 0, 0]
    >>> matrix_blend([0.5, 0.5], [np.eye(4), T])[:3, 3].tolist()  # Σ wᵢ Tᵢ
    [1.0, 0.0, 0.0]
    """
    T = v.finite_array(matrices, "matrices")
    if T.ndim != 3 or T.shape[1:] != (4, 4):
        raise ValueError(f"matrices: expected shape (n, 4, 4), got shape {T.shape}")
    w = _weights(weights, T.shape[0])
    return np.einsum("...i,ijk->...jk", w, T)


def rigidity_defect(T) -> tuple[np.ndarray, np.ndarray]:
    """How far a 4 × 4 (or 3 × 3) blend is from rigid: the polar decomposition A = U P of its linear part gives
    the stretch P; returns (‖P − I‖₂, det P) — (0, 1) exactly for a rotation.

    Notes: §3.5.1 (the blended matrix "may contain scale / shear factors").

    Parameters
    ----------
    T : (..., 4, 4) or (..., 3, 3) array
        Blended transformations (their linear parts are used).

    Returns
    -------
    (stretch, det) : two (...) arrays
        ‖P − I‖₂ and det P of the polar decomposition's stretch P: (0, 1) for a rotation.

    Examples
    --------
    >>> # a blend that stretches x by 2: the stretch P = diag(2, 1, 1), ‖P − I‖₂ = 1 and det P = 2
    >>> stretch, det = rigidity_defect(np.diag([2.0, 1, 1, 1]))
    >>> round(float(stretch), 12), round(float(det), 12)
    (1.0, 2.0)
    """
    T = v.finite_array(T, "T")
    if T.ndim < 2 or T.shape[-2:] not in ((4, 4), (3, 3)):
        raise ValueError(f"T: expected shape (..., 4, 4) or (..., 3, 3), got shape {T.shape}")
    A = T[..., :3, :3]
    # P = (AᵀA)^½ via the symmetric eigen-decomposition (the polar factor of A)
    evals, evecs = np.linalg.eigh(np.swapaxes(A, -1, -2) @ A)
    s = np.sqrt(np.clip(evals, 0, None))
    stretch = np.abs(s - 1).max(axis=-1)
    return stretch, np.prod(s, axis=-1)


def _align(q: np.ndarray, reference: np.ndarray) -> np.ndarray:
    """±q, whichever has a non-negative 4-D dot product with ``reference`` (the shortest-path sign)."""
    return q * np.where(dot(q, reference) < 0, -1.0, 1.0)[..., None]


def naive_interpolation(r1, r2, tau, *, extrapolate: bool = False) -> np.ndarray:
    """r(τ) = cos(θ(τ)/2) + û(τ) sin(θ(τ)/2) with θ(τ) = (1 − τ)θ₁ + τθ₂ and û(τ) the slerp of the axes on S².

    Notes: §3.5.2 ("naive interpolation"; the axes move on the sphere S² of directions — the notes say S³).

    Conventions: each key's (û, θ) is its q0 ≥ 0 axis–angle (θ ∈ [0, π]); an identity key (no axis) takes the
    other key's axis. Two identity keys give the identity.

    Parameters
    ----------
    r1, r2 : (..., 4) arrays
        Unit quaternions (q0, q1, q2, q3), the keys at τ = 0 and τ = 1.
    tau : float or (...) array
        τ ∈ [0, 1] (any real with ``extrapolate=True``).
    extrapolate : bool
        Allow τ outside [0, 1].

    Returns
    -------
    (..., 4) array
        The unit quaternion r(τ).

    Examples
    --------
    >>> r = [np.cos(np.pi / 4), 0, 0, np.sin(np.pi / 4)]  # a quarter turn about z
    >>> q = naive_interpolation([1.0, 0, 0, 0], r, 0.5)  # (1 − τ) r₁ + τ r₂, then normalised
    >>> (q / [np.cos(np.pi / 8), 1, 1, np.sin(np.pi / 8)]).round(12).tolist()  # the same as slerp at τ = ½
    [1.0, 0.0, 0.0, 1.0]
    """
    tau = _tau(tau, extrapolate)[..., None]
    (u1, t1), (u2, t2) = (quat.axis_angle_from_quaternion(r, undefined="nan") for r in (r1, r2))
    u1 = np.where(np.isnan(u1), u2, u1)
    u2 = np.where(np.isnan(u2), u1, u2)
    v.nonzero_where(~(dot(u1, u2) <= -1 + 1e-12), "the rotation axes are opposite: their slerp on S² is not unique")
    both_identity = np.isnan(u1[..., 0])
    u1 = np.where(both_identity[..., None], np.array([1.0, 0, 0]), u1)
    u2 = np.where(both_identity[..., None], np.array([1.0, 0, 0]), u2)
    u = _slerp_unit(u1, u2, tau)
    theta = (1 - tau[..., 0]) * t1 + tau[..., 0] * t2
    return quat.from_parts(np.cos(0.5 * theta)[..., None], np.sin(0.5 * theta)[..., None] * u)


def _slerp_unit(a: np.ndarray, b: np.ndarray, tau: np.ndarray, c: np.ndarray | None = None,
                sign: np.ndarray | None = None, norms: tuple | None = None) -> np.ndarray:
    """sin((1 − τ)φ)/sin φ a + sin(τφ)/sin φ b for unit vectors of any length, φ = angle(a, b) by atan2; the
    limit φ → 0 (weights 1 − τ, τ) by the series of sin(xφ)/sin φ; antipodal a = −b is refused by the callers.
    ``tau`` is ``(..., 1)``; ``c`` = a·b when the caller has it; ``sign`` (±1 per row), when given, stands for
    b → sign·b (with ``c`` already the aligned a·(sign·b)) without copying b; ``norms`` = (|a|, |b|) when the
    caller has them. The result is renormalised against rounding drift through the weights:
    |wₐa + w_b b|² = wₐ²|a|² + w_b²|b|² + 2wₐw_b a·b, so no pass over the rows is spent on it."""
    shape = np.broadcast_shapes(a.shape, b.shape, tau.shape[:-1] + (1,))
    flat = (-1, shape[-1])  # one row per interpolation, so that rows can be corrected in place
    a, b = np.broadcast_to(a, shape).reshape(flat), np.broadcast_to(b, shape).reshape(flat)
    t = np.broadcast_to(tau[..., 0], shape[:-1]).reshape(-1)
    exact_c = dot(a, b) if c is None else np.broadcast_to(c, shape[:-1]).reshape(-1)
    c = np.clip(exact_c, -1.0, 1.0)
    sign = np.ones_like(c) if sign is None else np.broadcast_to(sign, shape[:-1]).reshape(-1)
    na, nb = ((np.sqrt(dot(a, a)), np.sqrt(dot(b, b))) if norms is None else
              (np.broadcast_to(n, shape[:-1]).reshape(-1) for n in norms))
    sin_phi = np.sqrt(np.maximum(1 - c * c, 0.0))
    near = c > 0.99  # φ < 8°: √(1 − c²) loses digits there; ‖a − (a·b)b‖ = sin φ keeps them
    if np.any(near):
        perp = a[near] - (c[near] * sign[near])[:, None] * b[near]
        sin_phi[near] = np.sqrt(dot(perp, perp))
    phi = np.arctan2(sin_phi, c)
    with np.errstate(divide="ignore", invalid="ignore"):
        wa = np.sin((1 - t) * phi) / sin_phi
        wb = np.sin(t * phi) / sin_phi
    small = phi < 1e-6
    if np.any(small):  # sin(xφ)/sin φ = x(1 + (1 − x²)φ²/6 + O(φ⁴)) below φ = 1e-6, where φ⁴ < 1e-24
        ts, ps = t[small], phi[small]
        wa[small] = (1 - ts) * (1 + (1 - (1 - ts) ** 2) * ps**2 / 6)
        wb[small] = ts * (1 + (1 - ts**2) * ps**2 / 6)
    length = np.sqrt((wa * na) ** 2 + (wb * nb) ** 2 + 2 * wa * wb * exact_c)
    out = a.T * (wa / length) + b.T * (wb * sign / length)  # coordinates-first rows: no (n, 1) broadcasting
    return out.T.reshape(shape)


def slerp(r1, r2, tau, *, shortest: bool = True, extrapolate: bool = False, normalize: bool = False) -> np.ndarray:
    """Slerp(τ; r₁, r₂) = sin((1 − τ)φ)/sin φ r₁ + sin(τφ)/sin φ r₂, cos φ = r₁·r₂ (the sin form).

    Notes: §3.5.2 (spherical linear interpolation on the unit 3-sphere, shortest path by the sign of r₂).

    Conventions
    -----------
    Identical keys (φ = 0) give r₁ (the series limit, no 0/0). Antipodal keys r₂ = −r₁ are the same rotation and
    give r₁ with ``shortest=True``; with ``shortest=False`` the great circle between them is not unique:
    ``ValueError``.

    Examples
    --------
    >>> import numpy as np
    >>> r = slerp([1.0, 0, 0, 0], [np.cos(np.pi / 4), 0, 0, np.sin(np.pi / 4)], 0.5)  # half of 90° about z
    >>> np.round(r, 12).tolist()
    [0.923879532511, 0.0, 0.0, 0.382683432365]

    Parameters
    ----------
    r1, r2 : (..., 4) arrays
        Unit quaternions (q0, q1, q2, q3), the keys at τ = 0 and τ = 1.
    tau : float or (...) array
        τ ∈ [0, 1] (any real with ``extrapolate=True``).
    shortest : bool
        Flip the second key to the first's hemisphere first (the shorter path).
    extrapolate : bool
        Allow τ outside [0, 1].
    normalize : bool
        Divide the keys by their norms instead of refusing non-unit ones.

    Returns
    -------
    (..., 4) array
        The unit quaternion Slerp(τ; r₁, r₂).
    """
    r1, n1 = quat.checked_with_norm(r1, "r1", check=not normalize)
    r2, n2 = quat.checked_with_norm(r2, "r2", check=not normalize)
    if normalize:
        r1, r2 = r1 / n1[..., None], r2 / n2[..., None]
        n1, n2 = np.sqrt(dot(r1, r1)), np.sqrt(dot(r2, r2))
    tau = _tau(tau, extrapolate)[..., None]
    c = dot(r1, r2)
    if shortest:  # the shortest-path sign (_align, with c at hand), applied to r2's weight
        return _slerp_unit(r1, r2, tau, np.abs(c), np.where(c < 0, -1.0, 1.0), norms=(n1, n2))
    v.nonzero_where(c > -1 + 1e-15, "r2: antipodal to r1: the slerp path is not unique")
    return _slerp_unit(r1, r2, tau, c, norms=(n1, n2))


def slerp_power(r1, r2, tau, *, shortest: bool = True, extrapolate: bool = False,
                normalize: bool = False) -> np.ndarray:
    """Slerp(τ; r₁, r₂) = r₁ (r₁⁻¹ r₂)^τ (the power form; equal to :func:`slerp`).

    Notes: §3.5.2 ("Slerp may be written as r₁(r₁⁻¹r₂)^τ = (r₂r₁⁻¹)^τ r₁").

    Parameters
    ----------
    r1, r2 : (..., 4) arrays
        Unit quaternions (q0, q1, q2, q3), the keys at τ = 0 and τ = 1.
    tau : float or (...) array
        τ ∈ [0, 1] (any real with ``extrapolate=True``).
    shortest : bool
        Flip the second key to the first's hemisphere first (the shorter path).
    extrapolate : bool
        Allow τ outside [0, 1].
    normalize : bool
        Divide the keys by their norms instead of refusing non-unit ones.

    Returns
    -------
    (..., 4) array
        r₁ (r₁⁻¹ r₂)^τ.

    Examples
    --------
    >>> r = [np.cos(np.pi / 4), 0, 0, np.sin(np.pi / 4)]  # a quarter turn about z
    >>> # r₁ (r₁* r₂)^τ: halfway, an eighth of a turn
    >>> (slerp_power([1.0, 0, 0, 0], r, 0.5) / [np.cos(np.pi / 8), 1, 1, np.sin(np.pi / 8)]).round(12).tolist()
    [1.0, 0.0, 0.0, 1.0]
    """
    r1 = quat.checked_unit(r1, "r1", normalize)
    r2 = quat.checked_unit(r2, "r2", normalize)
    tau = _tau(tau, extrapolate)
    if shortest:
        r2 = _align(r2, r1)
    relative = quat.multiply(quat.conjugate(r1), r2)
    if not shortest:
        v.nonzero_where(relative[..., 0] > -1 + 1e-15, "r2: antipodal to r1: the slerp path is not unique")
    return quat.multiply(r1, quat.power(relative, tau))


def pivot_index(w: np.ndarray, pivot) -> np.ndarray:
    if pivot == "heaviest":
        return np.argmax(w, axis=-1)
    if isinstance(pivot, (int, np.integer)) and 0 <= pivot < w.shape[-1]:
        return np.full(w.shape[:-1], int(pivot))
    raise ValueError(f"pivot: expected 'heaviest' or a key index in [0, {w.shape[-1]}), got {pivot!r}")


def qlb(weights, rotations, *, pivot="heaviest", normalize: bool = False) -> np.ndarray:
    """QLB(w; r₁, …, rₙ) = Σ wᵢ rᵢ / ‖Σ wᵢ rᵢ‖, every rᵢ first aligned to the pivot's hemisphere.

    Notes: §3.5.2 (QLB). The notes omit the normalisation; without it L_q scales vectors by |Σ wᵢrᵢ|²
    (``docs/errata.md``). ``ValueError`` where the sum vanishes.

    Parameters
    ----------
    weights : (..., n) array
        Convex weights, one per key.
    rotations : (n, 4) array
        Unit quaternion keys.
    pivot : "heaviest" or int
        The key whose hemisphere the others are aligned to.
    normalize : bool
        Divide the keys by their norms instead of refusing non-unit ones.

    Returns
    -------
    (..., 4) array
        The normalised blend.

    Examples
    --------
    >>> r = [np.cos(np.pi / 4), 0, 0, np.sin(np.pi / 4)]  # a quarter turn about z
    >>> (qlb([0.5, 0.5], [[1.0, 0, 0, 0], r]) / [np.cos(np.pi / 8), 1, 1, np.sin(np.pi / 8)]).round(12).tolist()
    [1.0, 0.0, 0.0, 1.0]
    """
    R = quat.checked_unit(rotations, "rotations", normalize)
    if R.ndim != 2:
        raise ValueError(f"rotations: expected shape (n, 4), got shape {R.shape}")
    w = _weights(weights, R.shape[0])
    ref = R[pivot_index(w, pivot)]
    aligned = _align(R, ref[..., None, :])  # (..., n, 4)
    s = np.einsum("...i,...ij->...j", w, aligned)
    n = np.linalg.norm(s, axis=-1)
    v.nonzero_where(n > 1e-12, "the weighted quaternion sum vanishes: QLB is undefined")
    return s / n[..., None]


def _dual_keys(sigma1, sigma2, shortest: bool, normalize: bool):
    """The two checked (or normalised) unit dual quaternion keys, σ₂ flipped to σ₁'s hemisphere when
    ``shortest`` (real parts with a negative 4-D dot product)."""
    s1 = dq.checked_unit(sigma1, "sigma1", normalize)
    s2 = dq.checked_unit(sigma2, "sigma2", normalize)
    if shortest:
        s2 = np.where((dot(s1[..., :4], s2[..., :4]) < 0)[..., None], -s2, s2)
    return s1, s2


def sclerp(sigma1, sigma2, tau, *, shortest: bool = True, extrapolate: bool = False,
           normalize: bool = False) -> np.ndarray:
    """ScLERP(τ; σ₁, σ₂) = σ₁ (σ₁⁻¹ σ₂)^τ: the screw motion from σ₁ to σ₂ at constant speed.

    Notes: §3.5.3. With ``shortest`` σ₂ is replaced by −σ₂ when their real parts point apart.

    Parameters
    ----------
    sigma1, sigma2 : (..., 8) arrays
        Unit dual quaternions (p0, p1, p2, p3, q0, q1, q2, q3), the keys at τ = 0 and τ = 1.
    tau : float or (...) array
        τ ∈ [0, 1] (any real with ``extrapolate=True``).
    shortest : bool
        Flip the second key to the first's hemisphere first (the shorter path).
    extrapolate : bool
        Allow τ outside [0, 1].
    normalize : bool
        Divide the keys by their dual-number norms instead of refusing non-unit ones.

    Returns
    -------
    (..., 8) array
        The unit dual quaternion σ₁ (σ₁⁻¹ σ₂)^τ.

    Examples
    --------
    >>> t1, t2 = [1.0, 0, 0, 0, 0, 0, 0, 0], [1.0, 0, 0, 0, 0, 1, 0, 0]  # no motion; the translation by (2, 0, 0)
    >>> sclerp(t1, t2, 0.25).tolist()  # a quarter of the way: by (0.5, 0, 0)
    [1.0, 0.0, 0.0, 0.0, 0.0, 0.25, 0.0, 0.0]
    """
    s1, s2 = _dual_keys(sigma1, sigma2, shortest, normalize)
    tau = _tau(tau, extrapolate)
    relative = dq.multiply(dq.quaternion_conjugate(s1), s2)  # σ₁⁻¹ = σ₁* for a unit σ₁
    return dq.multiply(s1, dq.power(relative, tau))


def dlb(sigma1, sigma2, tau, *, shortest: bool = True, extrapolate: bool = False,
        normalize: bool = False) -> np.ndarray:
    """DLB(τ; σ₁, σ₂) = ((1 − τ)σ₁ + τσ₂) / ‖(1 − τ)σ₁ + τσ₂‖ with the dual-number norm √(σσ*).

    Notes: §3.5.3. The notes write |·|; only the dual-number norm makes the result a unit dual quaternion
    (``docs/errata.md``).

    Parameters
    ----------
    sigma1, sigma2 : (..., 8) arrays
        Unit dual quaternions (p0, p1, p2, p3, q0, q1, q2, q3), the keys at τ = 0 and τ = 1.
    tau : float or (...) array
        τ ∈ [0, 1] (any real with ``extrapolate=True``).
    shortest : bool
        Flip the second key to the first's hemisphere first (the shorter path).
    extrapolate : bool
        Allow τ outside [0, 1].
    normalize : bool
        Divide the keys by their dual-number norms instead of refusing non-unit ones.

    Returns
    -------
    (..., 8) array
        The unit dual quaternion DLB(τ; σ₁, σ₂).

    Examples
    --------
    >>> t1, t2 = [1.0, 0, 0, 0, 0, 0, 0, 0], [1.0, 0, 0, 0, 0, 1, 0, 0]  # no motion; the translation by (2, 0, 0)
    >>> dlb(t1, t2, 0.25).tolist()
    [1.0, 0.0, 0.0, 0.0, 0.0, 0.25, 0.0, 0.0]
    """
    s1, s2 = _dual_keys(sigma1, sigma2, shortest, normalize)
    tau = _tau(tau, extrapolate)[..., None]
    return _normalized((1 - tau) * s1 + tau * s2)


def _normalized(s: np.ndarray) -> np.ndarray:
    n = np.linalg.norm(s[..., :4], axis=-1)
    v.nonzero_where(n > 1e-12, "the blended dual quaternion has a vanishing real part: DLB is undefined")
    return dq.normalize(s)


def dlb_n(weights, sigmas, *, pivot="heaviest", normalize: bool = False) -> np.ndarray:
    """n-way DLB(w; σ₁, …, σₙ) = Σ wᵢσᵢ / ‖Σ wᵢσᵢ‖ (dual-number norm), keys aligned to the pivot's hemisphere.

    Notes: §3.5.3 (DLB for n transformations, as in dual quaternion skinning).

    Parameters
    ----------
    weights : (..., n) array
        Convex weights, one per key.
    sigmas : (n, 8) array
        Unit dual quaternion keys.
    pivot : "heaviest" or int
        The key whose hemisphere the others are aligned to.
    normalize : bool
        Divide the keys by their dual-number norms instead of refusing non-unit ones.

    Returns
    -------
    (..., 8) array
        The normalised blend.

    Examples
    --------
    >>> t = [1.0, 0, 0, 0, 0, 1, 0, 0]  # the translation by (2, 0, 0)
    >>> dlb_n([0.5, 0.5], [[1.0, 0, 0, 0, 0, 0, 0, 0], t]).tolist()  # halfway: by (1, 0, 0)
    [1.0, 0.0, 0.0, 0.0, 0.0, 0.5, 0.0, 0.0]
    """
    w, S = _dlb_inputs(weights, sigmas, normalize)
    return _normalized(_aligned_weights(w, S, pivot) @ S)


def _dlb_inputs(weights, sigmas, normalize: bool) -> tuple[np.ndarray, np.ndarray]:
    S = dq.checked_unit(sigmas, "sigmas", normalize)
    if S.ndim != 2:
        raise ValueError(f"sigmas: expected shape (n, 8), got shape {S.shape}")
    return _weights(weights, S.shape[0]), S


def _aligned_weights(w: np.ndarray, S: np.ndarray, pivot) -> np.ndarray:
    """wᵢ · sgn(pᵢ·p_pivot): aligning key i to the pivot's hemisphere negates σᵢ where the real parts' 4-D dot
    product is negative, so Σ wᵢ(±σᵢ) = (w ∘ sign) @ S."""
    real = S[:, :4]
    side = real[pivot_index(w, pivot)] @ real.T  # pᵢ·p_pivot per row: (..., n), a matmul, not an (n, n) gather
    return np.where(side < 0, -w, w)


def linear_blend_skinning(vertices, weights, transforms, *, normals=None, unweighted: str = "raise"):
    """LBS: x' = (Σⱼ wᵢⱼ Tⱼ) xᵢ for each vertex i with its bone weights; normals by the inverse transpose of the
    blended linear part A, n' = cof(A) n rescaled to ‖n‖ (cof(A) = det(A) A⁻ᵀ, so a reflection-free blend keeps
    the side, and a singular A, the candy-wrapper's pinch, still has one).

    Notes: §3.5 (T = Σ wᵢ Tᵢ applied to p ∈ M) and §3.5.1.

    Parameters
    ----------
    vertices : (m, 3) array
        Rest positions.
    weights : (m, n) array
        Convex bone weights per vertex.
    transforms : (n, 4, 4) array
        The bones' skinning transforms (column vectors).
    normals : (m, 3) array or None
        Vertex normals to skin with the vertices.
    unweighted : ``"raise"`` (weights must sum to 1) or ``"identity"`` (a row of zeros leaves its vertex and normal
        where they are, as if bound to an identity bone).

    Returns
    -------
    (m, 3) skinned vertices; with ``normals``, (vertices, normals).

    Examples
    --------
    >>> T = np.eye(4); T[:3, 3] = [2.0, 0, 0]
    >>> linear_blend_skinning([[0.0, 0, 0]], [[0.5, 0.5]], [np.eye(4), T]).tolist()  # Σ wᵢ Tᵢ x
    [[1.0, 0.0, 0.0]]
    """
    x = v.vectors(vertices, "vertices", 3)
    Tk = v.finite_array(transforms, "transforms")
    if Tk.ndim != 3 or Tk.shape[1:] != (4, 4):
        raise ValueError(f"transforms: expected shape (n, 4, 4), got shape {Tk.shape}")
    w = _weights(weights, Tk.shape[0], allow_unweighted=True)
    rest = _unweighted_rows(w, unweighted)
    if unweighted == "raise":
        _weights(w, Tk.shape[0])
    T = np.einsum("...i,ijk->...jk", w, Tk)
    T[rest] = np.eye(4)
    if T.shape[:-2] != x.shape[:-1]:
        raise ValueError(f"weights: expected one row per vertex ({x.shape[:-1]}), got {T.shape[:-2]}")
    moved = np.einsum("...ij,...j->...i", T[..., :3, :3], x) + T[..., :3, 3]
    if normals is None:
        return moved
    n = v.vectors(normals, "normals", 3)
    if n.shape != x.shape:
        raise ValueError(f"normals: expected shape {x.shape}, got {n.shape}")
    A = T[..., :3, :3]
    cof = np.stack([np.cross(A[..., 1, :], A[..., 2, :]), np.cross(A[..., 2, :], A[..., 0, :]),
                    np.cross(A[..., 0, :], A[..., 1, :])], -2)  # rows of cof(A) = columns of det(A) A⁻¹
    turned = np.einsum("...ij,...j->...i", cof, n)
    length = np.linalg.norm(turned, axis=-1)
    v.nonzero_where((length > 0) | (np.linalg.norm(n, axis=-1) == 0),
                    "normals: the blended transform flattens this normal to 0 (cof(A) n = 0)")
    with np.errstate(invalid="ignore", divide="ignore"):
        return moved, turned * (np.linalg.norm(n, axis=-1) / np.where(length > 0, length, 1.0))[..., None]


def dual_quaternion_skinning(vertices, weights, sigmas, *, pivot="heaviest", normalize: bool = False, normals=None,
                             unweighted: str = "raise"):
    """DQS: x' = L_σ(x) with σ = DLB(w; σ₁, …, σₙ) per vertex.

    Notes: §3.5.3 (DLB used for skinning) with Def 3.4.7 (the dual-number norm) and Thm 3.4.1. One bone with
    weight 1 equals LBS with that bone.

    With σ̂ = p + εq = Σ wᵢ(±σᵢ) and a = ‖p‖, the normalised σ = p/a + ε(q/a − (p·q) p/a³) moves x by
    L_σ(x) = L_{p/a}(x) + 2((q/a − (p·q)p/a³)(p/a)*)_vec = L_{p/a}(x) + 2(q p*)_vec / a², since (p p*)_vec = 0; with
    the rotation expanded (Def 3.3.5) this is Kavan et al.'s closed form
    x' = x + (2/a²) [ **p** × (p₀x + **p** × x + **q**) + p₀**q** − q₀**p** ],
    evaluated here coordinates-first (rows of all vertices), which is what makes the reference fast.
    ``ValueError`` where the blended real part vanishes. Normals are turned by the blend's rotation alone,
    n' = L_{p/a}(n) = n + (2/a²) **p** × (p₀n + **p** × n) (the closed form above with **q** = 0).

    Parameters
    ----------
    vertices : (m, 3) array
        Rest positions.
    weights : (m, n) array
        Convex bone weights per vertex.
    sigmas : (n, 8) array
        Unit dual quaternions of the bones.
    pivot : "heaviest" or int
        The key whose hemisphere the others are aligned to.
    normalize : bool
        Divide the keys by their dual-number norms instead of refusing non-unit ones.
    normals : (m, 3) array or None
        Vertex normals to skin with the vertices.
    unweighted : ``"raise"`` (weights must sum to 1) or ``"identity"`` (a row of zeros leaves its vertex and normal
        where they are, as OpenCV's ``dqs`` does for a vertex with no bones).

    Returns
    -------
    (m, 3) skinned vertices; with ``normals``, (vertices, normals).

    Examples
    --------
    >>> t = [1.0, 0, 0, 0, 0, 1, 0, 0]  # the translation by (2, 0, 0)
    >>> dual_quaternion_skinning([[0.0, 0, 0]], [[0.5, 0.5]], [[1.0, 0, 0, 0, 0, 0, 0, 0], t]).tolist()  # halfway
    [[1.0, 0.0, 0.0]]
    """
    x = v.vectors(vertices, "vertices", 3)
    S = dq.checked_unit(sigmas, "sigmas", normalize)
    if S.ndim != 2:
        raise ValueError(f"sigmas: expected shape (n, 8), got shape {S.shape}")
    w = _weights(weights, S.shape[0], allow_unweighted=unweighted == "identity")
    if w.shape[:-1] != x.shape[:-1]:
        raise ValueError(f"weights: expected one row per vertex ({x.shape[:-1]}), got {w.shape[:-1]}")
    rest = _unweighted_rows(w, unweighted).reshape(-1)
    lead = x.shape[:-1]
    blend = S.T @ _aligned_weights(w, S, pivot).reshape(-1, len(S)).T  # σ̂ coordinates-first: (8, m)
    blend[0, rest] = 1.0  # an unweighted vertex: the identity 1 + ε0
    p0, p, q0, q = blend[0], blend[1:4], blend[4], blend[5:]
    a2 = p0 * p0 + np.einsum("im,im->m", p, p)
    v.nonzero_where(a2 > 1e-24, "the blended dual quaternion has a vanishing real part: DLB is undefined")
    X = x.reshape(-1, 3).T  # (3, m)
    inner = p0 * X + _cross_rows(p, X) + q
    moved = (X + (2.0 / a2) * (_cross_rows(p, inner) + p0 * q - q0 * p)).T.reshape(lead + (3,))
    if normals is None:
        return moved
    n = v.vectors(normals, "normals", 3)
    if n.shape != x.shape:
        raise ValueError(f"normals: expected shape {x.shape}, got {n.shape}")
    N = n.reshape(-1, 3).T
    turned = N + (2.0 / a2) * _cross_rows(p, p0 * N + _cross_rows(p, N))
    return moved, turned.T.reshape(lead + (3,))


def _cross_rows(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """a × b for coordinates-first ``(3, m)`` rows."""
    return np.stack([a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]])
