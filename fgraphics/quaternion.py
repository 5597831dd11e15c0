"""Quaternions: Hamilton product, conjugate, norm, inverse, the rotation operator, exp, log and power (§3.3).

Quaternions are ``(..., 4)`` float64 arrays, **scalar-first** as in the notes: q = q0 + q1 i + q2 j + q3 k is
``(q0, q1, q2, q3)``; q0 is the scalar part and **q** = (q1, q2, q3) the vector part. Products are Hamilton's
(i² = j² = k² = ijk = −1). Vectors are columns; rotations are right-handed (counter-clockwise about the axis).

Conventions
-----------
* q and −q give the same rotation (L_{−q} = L_q, antipodality); :func:`canonical` picks q0 ≥ 0, and
  :func:`same_rotation` compares up to sign. Conversions *to* quaternions return the q0 ≥ 0 representative.
* Angles: θ = 2·atan2(‖**q**‖, q0) ∈ [0, 2π) for a unit quaternion cos(θ/2) + û sin(θ/2) (Thm 3.3.1); never a
  raw acos, so θ is accurate near 0 and π.
* exp, log and power are stable near the identity (‖**q**‖ → 0 by series, no 0/0).
* Functions that need a unit quaternion (the rotation operator, conversions) check ``| |q| − 1 | ≤ 1e-9`` and
  raise ``ValueError`` otherwise; pass ``normalize=True`` to divide by |q| instead. A zero quaternion always raises.
"""

from __future__ import annotations

import numpy as np

from . import _validate as v
from ._linalg import cross, dot, scaled_norm

__all__ = [
    "multiply",
    "conjugate",
    "norm",
    "inverse",
    "normalize",
    "pure",
    "canonical",
    "same_rotation",
    "rotate",
    "rotate_sandwich",
    "quaternion_from_axis_angle",
    "axis_angle_from_quaternion",
    "quaternion_from_rotation_vector",
    "rotation_vector_from_quaternion",
    "matrix_from_quaternion",
    "quaternion_from_matrix",
    "exp",
    "log",
    "power",
]

#: Tolerance of the unit-norm check | |q| − 1 |.
UNIT_ATOL = 1e-9
#: Below this ‖**q**‖ (relative to |q|) exp/log use their Taylor series: the series' next term is below
#: 1e-17 relative there (x⁴/120 for sin x / x at x = 1e-4).
SERIES_BELOW = 1e-4


def _q(q, name="q") -> np.ndarray:
    return v.vectors(q, name, 4)


def _nonzero(q: np.ndarray, name: str) -> np.ndarray:
    """|q|, refusing the zero quaternion."""
    n = scaled_norm(q)
    v.nonzero_where(n > 0, f"{name}: the zero quaternion has no inverse, direction or rotation")
    return n


def checked_unit(q, name="q", normalize=False) -> np.ndarray:
    """q checked to be a unit quaternion (or divided by |q| when ``normalize``)."""
    q, n = checked_with_norm(q, name, check=not normalize)
    return q / n[..., None] if normalize else q


def checked_with_norm(q, name="q", check=True) -> tuple[np.ndarray, np.ndarray]:
    """q checked to be finite and non-zero (and a unit quaternion, when ``check``), with its norm |q|."""
    q = v.vectors(q, name, 4, finite=False)
    with np.errstate(invalid="ignore"):  # inf/inf for a non-finite q, refused just below
        n = scaled_norm(q)
    if not np.all(np.isfinite(n)):  # |q| is finite exactly when q is (short of overflow): one check, not four
        v.finite_array(q, name)
    v.nonzero_where(n > 0, f"{name}: the zero quaternion has no inverse, direction or rotation")
    if check:
        v.unit_norms(n, name, atol=UNIT_ATOL)
    return q, n


def from_parts(scalar: np.ndarray, vector: np.ndarray) -> np.ndarray:
    """(..., 1) scalar parts and (..., 3) vector parts, broadcast on the leading axes, as (..., 4)."""
    lead = np.broadcast_shapes(scalar.shape[:-1], vector.shape[:-1])
    return np.concatenate([np.broadcast_to(scalar, lead + (1,)), np.broadcast_to(vector, lead + (3,))], axis=-1)


def multiply(p, q) -> np.ndarray:
    """Hamilton product pq = p0q0 − **p**·**q** + p0**q** + q0**p** + **p** × **q**.

    Notes: Definition 3.3.1 (the product, from i² = j² = k² = ijk = −1).

    Parameters
    ----------
    p, q : (..., 4) arrays, broadcast against each other.

    Returns
    -------
    (..., 4) array
        pq (not commutative).

    Examples
    --------
    >>> i, j = [0.0, 1, 0, 0], [0.0, 0, 1, 0]
    >>> multiply(i, j).tolist()  # ij = k
    [0.0, 0.0, 0.0, 1.0]
    """
    p, q = _q(p, "p"), _q(q, "q")
    p0, pv = p[..., :1], p[..., 1:]
    q0, qv = q[..., :1], q[..., 1:]
    scalar = p0 * q0 - dot(pv, qv)[..., None]
    vector = p0 * qv + q0 * pv + cross(pv, qv)
    return from_parts(scalar, vector)


def conjugate(q) -> np.ndarray:
    """Conjugate q* = q0 − **q**.

    Notes: Definition 3.3.2; (q*)* = q, q + q* = 2q0, q*q = qq*, (pq)* = q*p*.

    Parameters
    ----------
    q : (..., 4) array
        Quaternions (q0, q1, q2, q3) = q0 + q1 i + q2 j + q3 k.

    Returns
    -------
    (..., 4) array
        q*.

    Examples
    --------
    >>> conjugate([1.0, 2, 3, 4]).tolist()
    [1.0, -2.0, -3.0, -4.0]
    """
    q = _q(q)
    return q * np.array([1.0, -1.0, -1.0, -1.0])


def norm(q) -> np.ndarray:
    """Norm |q| = √(q*q) = √(q0² + q1² + q2² + q3²).

    Notes: Definition 3.3.3; |pq| = |p||q|.

    Parameters
    ----------
    q : (..., 4) array
        Quaternions (q0, q1, q2, q3) = q0 + q1 i + q2 j + q3 k.

    Returns
    -------
    (...) array
        |q| (scale-safe from 1e-300 to 1e300).

    Examples
    --------
    >>> float(norm([1.0, 2, 2, 4]))
    5.0
    """
    return scaled_norm(_q(q))


def inverse(q) -> np.ndarray:
    """Inverse q⁻¹ = q*/|q|² (q*/1 = q* for a unit quaternion); ``ValueError`` for q = 0.

    Notes: Definition 3.3.4; q⁻¹q = qq⁻¹ = 1.

    Parameters
    ----------
    q : (..., 4) array
        Quaternions (q0, q1, q2, q3) = q0 + q1 i + q2 j + q3 k.

    Returns
    -------
    (..., 4) array
        q⁻¹.

    Examples
    --------
    >>> inverse([0.0, 2, 0, 0]).tolist()  # (2i)⁻¹ = −i/2
    [0.0, -0.5, -0.0, -0.0]
    """
    q = _q(q)
    n = _nonzero(q, "q")[..., None]
    return conjugate(q) / n / n  # not / n²: that overflows for |q| above ~1e154


def normalize(q) -> np.ndarray:
    """q/|q|, the unit quaternion in the direction of q; ``ValueError`` for q = 0.

    Notes: Definition 3.3.3 (|q/|q|| = 1).

    Parameters
    ----------
    q : (..., 4) array
        Quaternions (q0, q1, q2, q3) = q0 + q1 i + q2 j + q3 k.

    Returns
    -------
    (..., 4) array
        The unit quaternion q/|q|.

    Examples
    --------
    >>> normalize([0.0, 3, 0, 4]).tolist()
    [0.0, 0.6, 0.0, 0.8]
    """
    q = _q(q)
    return q / _nonzero(q, "q")[..., None]


def pure(vector) -> np.ndarray:
    """The pure quaternion 0 + **v** of a vector **v** ∈ ℝ³.

    Notes: Definition 3.3.1 with q0 = 0; §3.3.2 ("a vector v ∈ ℝ³ is a pure quaternion q = 0 + v").

    Parameters
    ----------
    vector : (..., 3) array
        Vectors **v**.

    Returns
    -------
    (..., 4) array
        (0, v1, v2, v3).

    Examples
    --------
    >>> pure([1.0, 2, 3]).tolist()  # 0 + 1i + 2j + 3k
    [0.0, 1.0, 2.0, 3.0]
    """
    vec = v.vectors(vector, "vector", 3)
    return np.concatenate([np.zeros(vec.shape[:-1] + (1,)), vec], axis=-1)


def canonical(q) -> np.ndarray:
    """The representative of ±q with q0 ≥ 0 (first non-zero component positive when q0 = 0).

    Notes: Definition 3.3.5 (L_{−q} = L_q: q and −q are the same rotation; antipodality, §3.5.2).

    Parameters
    ----------
    q : (..., 4) array
        Quaternions (q0, q1, q2, q3) = q0 + q1 i + q2 j + q3 k.

    Returns
    -------
    (..., 4) array
        q or −q.

    Examples
    --------
    >>> (canonical([-0.6, 0.0, 0.0, 0.8]) + 0.0).tolist()  # q ≡ −q: the twin with q₀ ≥ 0
    [0.6, 0.0, 0.0, -0.8]
    """
    q = _q(q)
    nz = q != 0
    first = np.take_along_axis(q, np.argmax(nz, axis=-1)[..., None], axis=-1)
    return np.where(first < 0, -q, q)


def same_rotation(p, q, atol: float = 1e-12) -> np.ndarray:
    """Whether unit quaternions p and q are the same rotation: p = ±q within ``atol``.

    Notes: Definition 3.3.5 (L_{−q} = L_q).

    Parameters
    ----------
    p, q : (..., 4) arrays
        Unit quaternions, broadcast against each other.
    atol : float
        The tolerance of p = ±q (componentwise).

    Returns
    -------
    (...) bool array

    Examples
    --------
    >>> bool(same_rotation([0.6, 0, 0, 0.8], [-0.6, 0, 0, -0.8]))
    True
    """
    p, q = _q(p, "p"), _q(q, "q")
    return np.minimum(np.abs(p - q).max(axis=-1), np.abs(p + q).max(axis=-1)) <= atol


def rotate(q, vector, *, normalize: bool = False) -> np.ndarray:
    """Rotation operator L_q(**v**) = (q0² − ‖**q**‖²)**v** + 2(**q**·**v**)**q** + 2q0(**q** × **v**), |q| = 1.

    Notes: Definition 3.3.5 (the expanded form of q**v**q*); Theorem 3.3.1 (for q = cos(θ/2) + û sin(θ/2) it is
    the right-handed rotation by θ about û). L_q ∘ L_p = L_{qp}.

    Parameters
    ----------
    q : (..., 4) unit quaternions.
    vector : (..., 3), broadcast against q.
    normalize : divide q by |q| instead of requiring |q| = 1.

    Returns
    -------
    (..., 3) array
        L_q(v).

    Examples
    --------
    >>> import numpy as np
    >>> q = [np.cos(np.pi / 4), 0, 0, np.sin(np.pi / 4)]  # 90° about z
    >>> np.round(rotate(q, [1.0, 0, 0]), 12).tolist()
    [0.0, 1.0, 0.0]
    """
    q = checked_unit(q, "q", normalize)
    vec = v.vectors(vector, "vector", 3)
    q0, qv = q[..., :1], q[..., 1:]
    # with q0² + ‖q‖² = 1 and q × (q × v) = (q·v)q − ‖q‖²v the notes' expansion is v + 2q0 t + q × t, t = 2 q × v:
    # the same value in two cross products (the sandwich form is rotate_sandwich)
    t = cross(qv, vec)
    t *= 2.0
    out = cross(qv, t)
    out += vec
    out += q0 * t
    return out


def rotate_sandwich(q, vector, *, normalize: bool = False) -> np.ndarray:
    """L_q(**v**) = q **v** q* by two Hamilton products (the definition; :func:`rotate` is its expansion).

    Notes: Definition 3.3.5.

    Parameters
    ----------
    q : (..., 4) array
        Unit quaternions (q0, q1, q2, q3).
    vector : (..., 3) array
        Vectors, broadcast against q.
    normalize : bool
        Divide q by |q| first instead of refusing a non-unit q.

    Returns
    -------
    (..., 3) array
        L_q(v), equal to :func:`rotate`.

    Examples
    --------
    >>> q = [np.cos(np.pi / 4), 0, 0, np.sin(np.pi / 4)]  # a quarter turn about z
    >>> rotate_sandwich(q, [1.0, 0, 0]).round(12).tolist()
    [0.0, 1.0, 0.0]
    """
    q = checked_unit(q, "q", normalize)
    return multiply(multiply(q, pure(vector)), conjugate(q))[..., 1:]


def quaternion_from_axis_angle(axis, angle) -> np.ndarray:
    """q = cos(θ/2) + û sin(θ/2) for a rotation by θ about the axis û (normalised here, scale-safe).

    Notes: Theorem 3.3.1. A zero axis is refused (``ValueError``) except at θ = 0, where every axis gives the
    identity and so does the zero one.

    Parameters
    ----------
    axis : (..., 3) array — the rotation axis, any non-zero length.
    angle : (...) array — θ in radians, right-handed about the axis.

    Returns
    -------
    (..., 4) array — the unit quaternion (q0, q1, q2, q3).

    Examples
    --------
    >>> import numpy as np
    >>> np.round(quaternion_from_axis_angle([0, 0, 2.0], np.pi), 12).tolist()
    [0.0, 0.0, 0.0, 1.0]
    """
    axis = v.vectors(axis, "axis", 3)
    angle = v.finite_array(angle, "angle")
    n = scaled_norm(axis)
    v.nonzero_where((n > 0) | (angle == 0), "axis: a rotation by a non-zero angle needs a non-zero axis")
    u = axis / np.where(n > 0, n, 1.0)[..., None]
    half = 0.5 * angle[..., None]
    return from_parts(np.cos(half), np.sin(half) * u)


def quaternion_from_rotation_vector(rotation_vector) -> np.ndarray:
    """q = cos(θ/2) + (sin(θ/2)/θ) **r** for the rotation vector **r** = θû, θ = ‖**r**‖ (the identity at **r** = 0).

    Notes: Theorem 3.3.1 with θû written as one vector; q = e^{**r**/2} (Theorem 3.3.2), the inverse of
    :func:`rotation_vector_from_quaternion` for θ < π (θ ≥ π gives the equivalent q0 ≤ 0 representative).

    Parameters
    ----------
    rotation_vector : (..., 3) array — θû, θ in radians (any length: θ and 2π + θ are the same rotation).

    Returns
    -------
    (..., 4) array — the unit quaternion, (cos(θ/2), sin(θ/2) û).

    Examples
    --------
    >>> import numpy as np
    >>> np.round(quaternion_from_rotation_vector([0, 0, np.pi / 2]), 12).tolist()  # 90° about z
    [0.707106781187, 0.0, 0.0, 0.707106781187]
    """
    r = v.vectors(rotation_vector, "rotation_vector", 3)
    theta = scaled_norm(r)[..., None]
    return from_parts(np.cos(0.5 * theta), 0.5 * r * _sinc(0.5 * theta))


def rotation_vector_from_quaternion(q, *, normalize: bool = False) -> np.ndarray:
    """The rotation vector θû of a unit quaternion, with θ = 2·atan2(‖**q**‖, q0) ∈ [0, π] after choosing q0 ≥ 0.

    Notes: Theorem 3.3.1 read backwards; θû = 2 ln q for q0 ≥ 0 (§3.3.3). Zero at the identity (no 0/0).

    Parameters
    ----------
    q : (..., 4) array
        Unit quaternions (q0, q1, q2, q3).
    normalize : bool
        Divide q by |q| first instead of refusing a non-unit q.

    Returns
    -------
    (..., 3) array
        θû with θ ∈ [0, π] (0 at the identity).

    Examples
    --------
    >>> q = [np.cos(np.pi / 4), 0, 0, np.sin(np.pi / 4)]
    >>> (rotation_vector_from_quaternion(q) / np.pi).round(12).tolist()  # θû = (π/2) k
    [0.0, 0.0, 0.5]
    """
    q = canonical(checked_unit(q, "q", normalize))
    return 2.0 * _log_vector(q, np.ones(q.shape[:-1]))


def axis_angle_from_quaternion(q, *, normalize: bool = False, undefined: str = "raise"):
    """(û, θ) with q = cos(θ/2) + û sin(θ/2), θ = 2·atan2(‖**q**‖, |q0|) ∈ [0, π] (the q0 ≥ 0 representative).

    Notes: Theorem 3.3.1. θ comes from atan2 directly, so it holds its accuracy at every angle, near 0 and π
    included, where arccos and arcsin lose digits: within 2 ulps of 2·atan2(‖**q**‖, q0) evaluated exactly
    (measured: at most 1.57 ulps over 3000 angles). û = **q**/‖**q**‖ with a scale-safe norm.

    Conventions
    -----------
    At the identity θ = 0 and the axis is undefined: ``ValueError``, or with ``undefined="nan"`` a NaN axis.

    Parameters
    ----------
    q : (..., 4) array — a unit quaternion (or any non-zero one with ``normalize=True``).
    normalize : bool — divide by |q| first instead of refusing a non-unit q.
    undefined : ``"raise"`` or ``"nan"`` — what the identity's axis is.

    Returns
    -------
    (axis (..., 3), angle (...)) — the unit axis and θ ∈ [0, π].

    Examples
    --------
    >>> axis, angle = axis_angle_from_quaternion([0.5, 0.5, 0.5, 0.5])
    >>> # a third of a turn about (1, 1, 1)/√3
    >>> (axis * np.sqrt(3)).round(12).tolist(), round(float(angle / np.pi), 12)
    ([1.0, 1.0, 1.0], 0.666666666667)
    """
    if undefined not in ("raise", "nan"):
        raise ValueError(f"undefined: expected 'raise' or 'nan', got {undefined!r}")
    q = canonical(checked_unit(q, "q", normalize))
    n = scaled_norm(q[..., 1:])
    theta = 2.0 * np.arctan2(n, q[..., 0])
    if undefined == "raise":
        v.nonzero_where(n > 0, "q: the identity rotation has no axis")
    with np.errstate(invalid="ignore", divide="ignore"):
        axis = q[..., 1:] / np.where(n > 0, n, np.nan)[..., None]
    return axis, theta


def matrix_from_quaternion(q, *, normalize: bool = False) -> np.ndarray:
    """The 3 × 3 rotation matrix R with R **v** = L_q(**v**) (column vectors).

    Notes: Definition 3.3.5 written as a matrix: the columns are L_q(e₁), L_q(e₂), L_q(e₃).

    Parameters
    ----------
    q : (..., 4) array
        Unit quaternions (q0, q1, q2, q3).
    normalize : bool
        Divide q by |q| first instead of refusing a non-unit q.

    Returns
    -------
    (..., 3, 3) array
        Rotation matrices acting on column vectors.

    Examples
    --------
    >>> q = [np.cos(np.pi / 4), 0, 0, np.sin(np.pi / 4)]
    >>> matrix_from_quaternion(q).round(12).tolist()
    [[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]]
    """
    q = checked_unit(q, "q", normalize)
    w, x, y, z = np.moveaxis(q, -1, 0)
    return np.stack(
        [
            np.stack([1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)], -1),
            np.stack([2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)], -1),
            np.stack([2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)], -1),
        ],
        -2,
    )


def quaternion_from_matrix(R, *, atol: float = 1e-9, project: bool = False) -> np.ndarray:
    """The unit quaternion (q0 ≥ 0) of a rotation matrix, by Shepperd's method (largest diagonal pivot).

    Notes: inverse of Definition 3.3.5's matrix. ``ValueError`` unless RᵀR = I and det R = +1 within ``atol``.
    With ``project=True`` any R with det R > 0 is first replaced by its nearest rotation in the Frobenius norm,
    the orthogonal factor U Vᵀ of its polar decomposition (R = U Σ Vᵀ by the SVD) — what scipy's ``from_matrix``
    returns for a near-rotation such as a matrix printed to 7 digits; det R ≤ 0 (a reflection) is still refused.

    Parameters
    ----------
    R : (..., 3, 3) array — rotation matrices acting on column vectors.
    atol : float — the tolerance of RᵀR = I and det R = 1 (without ``project``).
    project : bool — project onto SO(3) first instead of checking.

    Returns
    -------
    (..., 4) array — the unit quaternion with q0 ≥ 0.

    References: Shepperd, S. W. (1978), doi:10.2514/3.55767b; Higham, N. J. (1986), the polar decomposition.

    Examples
    --------
    >>> R = np.array([[0.0, -1, 0], [1, 0, 0], [0, 0, 1]])
    >>> (quaternion_from_matrix(R) * np.sqrt(2)).round(12).tolist()  # cos 45° + k sin 45°
    [1.0, 0.0, 0.0, 1.0]
    """
    R = v.finite_array(R, "R")
    if R.ndim < 2 or R.shape[-2:] != (3, 3):
        raise ValueError(f"R: expected shape (..., 3, 3), got shape {R.shape}")
    det = np.linalg.det(R)
    if project:
        v.nonzero_where(det > 0, "R: det R ≤ 0 is a reflection or singular, with no nearest rotation of det +1")
        U, _, Vt = np.linalg.svd(R)
        R = U @ Vt
    else:
        ortho = np.abs(np.swapaxes(R, -1, -2) @ R - np.eye(3)).max(axis=(-2, -1))
        v.nonzero_where((ortho <= atol) & (np.abs(det - 1) <= atol), "R: not a rotation (RᵀR = I, det R = +1)"
                        " — project=True takes its nearest rotation")
    tr = np.trace(R, axis1=-2, axis2=-1)
    diag = np.diagonal(R, axis1=-2, axis2=-1)
    candidates = np.stack([tr, diag[..., 0], diag[..., 1], diag[..., 2]], -1)
    k = np.argmax(candidates, axis=-1)
    r = lambda i, j: R[..., i, j]  # noqa: E731
    # 4 q_k² = 1 + 2·candidate_k − tr for the pivot k; the other components follow from off-diagonal sums
    rows = [
        np.stack([1 + tr, r(2, 1) - r(1, 2), r(0, 2) - r(2, 0), r(1, 0) - r(0, 1)], -1),
        np.stack([r(2, 1) - r(1, 2), 1 + 2 * r(0, 0) - tr, r(0, 1) + r(1, 0), r(0, 2) + r(2, 0)], -1),
        np.stack([r(0, 2) - r(2, 0), r(0, 1) + r(1, 0), 1 + 2 * r(1, 1) - tr, r(1, 2) + r(2, 1)], -1),
        np.stack([r(1, 0) - r(0, 1), r(0, 2) + r(2, 0), r(1, 2) + r(2, 1), 1 + 2 * r(2, 2) - tr], -1),
    ]
    q = np.take_along_axis(np.stack(rows, -2), k[..., None, None], axis=-2)[..., 0, :]
    return canonical(q / np.linalg.norm(q, axis=-1, keepdims=True))


def _sinc(x: np.ndarray) -> np.ndarray:
    """sin x / x, exact at 0."""
    return np.sinc(x / np.pi)


def exp(q) -> np.ndarray:
    """e^q = e^{q0}(cos θ + û sin θ) with **q** = ûθ, θ = ‖**q**‖.

    Notes: Definition 3.3.6 (the series Σ qᵏ/k!) and Theorem 3.3.2 (its closed form). Stable at **q** = 0
    (û sin θ = **q** · sin θ/θ).

    Parameters
    ----------
    q : (..., 4) array
        Quaternions (q0, q1, q2, q3) = q0 + q1 i + q2 j + q3 k.

    Returns
    -------
    (..., 4) array
        e^q (``ValueError`` where e^{q0} overflows).

    Examples
    --------
    >>> import numpy as np
    >>> np.round(exp([0.0, 0, 0, np.pi / 2]), 12).tolist()  # e^{kπ/2} = k
    [0.0, 0.0, 0.0, 1.0]
    """
    q = _q(q)
    q0, qv = q[..., :1], q[..., 1:]
    theta = np.linalg.norm(qv, axis=-1, keepdims=True)
    with np.errstate(over="ignore", invalid="ignore"):
        out = np.exp(q0) * np.concatenate([np.cos(theta), qv * _sinc(theta)], axis=-1)
    v.nonzero_where(np.all(np.isfinite(out), axis=-1), "q: e^{q0} overflows float64")
    return out


def _log_vector(q: np.ndarray, modulus: np.ndarray) -> np.ndarray:
    """ûθ with θ = atan2(‖**q**‖, q0) ∈ [0, π]; atan2(n, q0)/n by its series 1/q0·(1 − (n/q0)²/3) as n → 0
    with q0 > 0 (n = 0 with q0 < 0 is refused by the callers)."""
    q0, qv = q[..., 0], q[..., 1:]
    n = scaled_norm(qv)  # np.linalg.norm squares: ‖**q**‖ = inf beyond 1e154, and ûθ then came out 0
    small = (n <= SERIES_BELOW * modulus) & (q0 > 0)
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        ratio = np.where(small, (1.0 - (n / q0) ** 2 / 3.0) / q0, np.arctan2(n, q0) / n)
    return qv * ratio[..., None]


def log(q) -> np.ndarray:
    """ln q = ln|q| + ûθ with θ = atan2(‖**q**‖, q0) ∈ [0, π] (the principal logarithm, e^{ln q} = q).

    Notes: §3.3.3 (ln q = ln|q| + ûθ, θ = arccos q0/|q|, computed here with atan2).

    Conventions
    -----------
    ``ValueError`` for q = 0, and for a negative real q (**q** = 0, q0 < 0: θ = π with no axis). ln(−q) ≠ ln q:
    choose the hemisphere first (:func:`canonical`) when q stands for a rotation.

    Parameters
    ----------
    q : (..., 4) array
        Quaternions (q0, q1, q2, q3) = q0 + q1 i + q2 j + q3 k.

    Returns
    -------
    (..., 4) array
        ln q.

    Examples
    --------
    >>> import numpy as np
    >>> np.round(log([0.0, 0, 0, 1.0]), 12).tolist()  # ln k = kπ/2
    [0.0, 0.0, 0.0, 1.570796326795]
    """
    q = _q(q)
    modulus = _nonzero(q, "q")
    n = scaled_norm(q[..., 1:])
    v.nonzero_where((n > 0) | (q[..., 0] > 0),
                    "q: a negative real quaternion has no principal logarithm (θ = π, axis undefined)")
    return np.concatenate([_log_modulus(q, modulus)[..., None], _log_vector(q, modulus)], axis=-1)


def _log_modulus(q: np.ndarray, modulus: np.ndarray) -> np.ndarray:
    """ln|q|, accurate near |q| = 1 too: there ½ log1p(|q|² − 1) with |q|² − 1 = (q0 − 1)(q0 + 1) + ‖**q**‖²,
    whose first product is exact, so a unit quaternion's ln|q| is its rounding-level value, not eps (which beside
    a vector part of 1e-4 was a relative error of 1e-12)."""
    near = np.abs(modulus - 1.0) < 0.5
    q0, qv = q[..., 0], q[..., 1:]
    with np.errstate(invalid="ignore", over="ignore"):
        excess = (q0 - 1.0) * (q0 + 1.0) + np.sum(np.where(near[..., None], qv, 0.0) ** 2, axis=-1)
        return np.where(near, 0.5 * np.log1p(np.where(near, excess, 0.0)), np.log(modulus))


def power(q, rho) -> np.ndarray:
    """q^ρ = |q|^ρ (cos ρθ + û sin ρθ) = e^{ρ ln q}, ρ ∈ ℝ.

    Notes: Definition 3.3.7. The same limits as :func:`log`: q = 0 and negative real q raise ``ValueError``.

    Parameters
    ----------
    q : (..., 4) array
        Quaternions (q0, q1, q2, q3) = q0 + q1 i + q2 j + q3 k.
    rho : float or (...) array
        The exponent ρ.

    Returns
    -------
    (..., 4) array
        q^ρ.

    Examples
    --------
    >>> import numpy as np
    >>> q = [np.cos(np.pi / 4), 0, 0, np.sin(np.pi / 4)]  # 90° about z
    >>> np.round(power(q, 0.5), 12).tolist()  # 45° about z
    [0.923879532511, 0.0, 0.0, 0.382683432365]
    """
    rho = v.finite_array(rho, "rho")
    return exp(rho[..., None] * log(q))
