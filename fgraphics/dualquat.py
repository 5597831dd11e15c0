"""Dual quaternions, rigid transformations and screw motion (§3.4.2–§3.4.5).

A dual quaternion σ = p + εq is a ``(..., 8)`` float64 array ``(p0, p1, p2, p3, q0, q1, q2, q3)``: the real part p
first, then the dual part q, each scalar-first (the layout pytransform3d uses too). Products are Hamilton's.

Conventions
-----------
* A rigid transformation x ↦ R x + t is σ = r + (ε/2) t r with r the unit quaternion of R (Thm 3.4.1); σ and −σ
  are the same transformation. t = 2 q r* recovers the translation.
* L_σ(v) = 𝔇⁻¹(σ 𝔇(v) σ°), 𝔇(v) = 1 + εv (Def 3.4.8). L_{σ₂σ₁} = L_σ₂ ∘ L_σ₁: in a product the right factor acts
  first.
* Screw motion (Thm 3.4.2): rotation by θ about the line (l̂, m) — l̂ its direction, m = p × l̂ its moment — then a
  translation d l̂ along it. d is the translation along the axis (the notes call it the pitch; pytransform3d's pitch
  is h = d/θ). θ ∈ [0, 2π) from the real part as given (θ ∈ [0, π] for its q0 ≥ 0 sign).
* Limits: θ = 0 with t ≠ 0 is a pure translation, l̂ = t/‖t‖, m = 0, d = ‖t‖; the identity has no screw axis
  (``ValueError``); the unit check |p| = 1, p·q = 0 uses the tolerance 1e-9 (``normalize=True`` divides by the
  dual-number norm instead).
"""

from __future__ import annotations

import numpy as np

from . import _validate as v
from . import quaternion as quat
from ._linalg import cross, dot, scaled_norm

__all__ = [
    "multiply",
    "dual_conjugate",
    "quaternion_conjugate",
    "composite_conjugate",
    "norm",
    "is_unit",
    "normalize",
    "canonical",
    "inverse",
    "dualquat_from_rotation_translation",
    "rotation_translation_from_dualquat",
    "dualquat_from_matrix",
    "matrix_from_dualquat",
    "transform",
    "transform_sandwich",
    "screw_coordinates",
    "screw_from_transform",
    "screw_from_dualquat",
    "dualquat_from_screw",
    "exp",
    "log",
    "power",
]

UNIT_ATOL = 1e-9


def _dq(sigma, name="sigma") -> np.ndarray:
    return v.vectors(sigma, name, 8)


def _parts(sigma: np.ndarray):
    return sigma[..., :4], sigma[..., 4:]


_cat = quat.from_parts  # (..., 1) scalar and (..., 3) vector parts → a quaternion


def from_parts(p: np.ndarray, q: np.ndarray) -> np.ndarray:
    """Real and dual parts (..., 4) → (..., 8), broadcast on the leading axes."""
    lead = np.broadcast_shapes(p.shape[:-1], q.shape[:-1])
    return np.concatenate([np.broadcast_to(p, lead + (4,)), np.broadcast_to(q, lead + (4,))], axis=-1)


def multiply(sigma1, sigma2) -> np.ndarray:
    """σ₁σ₂ = p₁p₂ + ε(p₁q₂ + q₁p₂).

    Notes: Definition 3.4.3 (the dual number product with quaternion coefficients).

    Examples
    --------
    >>> e = [0.0, 0, 0, 0, 1, 0, 0, 0]  # ε
    >>> multiply(e, e).tolist()  # ε² = 0
    [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]

    Parameters
    ----------
    sigma1, sigma2 : (..., 8) arrays
        Dual quaternions, broadcast against each other.

    Returns
    -------
    (..., 8) array
        σ₁σ₂ (not commutative).
    """
    p1, q1 = _parts(_dq(sigma1, "sigma1"))
    p2, q2 = _parts(_dq(sigma2, "sigma2"))
    return from_parts(quat.multiply(p1, p2), quat.multiply(p1, q2) + quat.multiply(q1, p2))


def dual_conjugate(sigma) -> np.ndarray:
    """σ• = p − εq.

    Notes: Definition 3.4.4; (σ₁σ₂)• = σ₁•σ₂•, (σ•)• = σ.

    Parameters
    ----------
    sigma : (..., 8) array
        Dual quaternions p + εq as (p0, p1, p2, p3, q0, q1, q2, q3).

    Returns
    -------
    (..., 8) array
        σ•.

    Examples
    --------
    >>> dual_conjugate([1.0, 2, 3, 4, 5, 6, 7, 8]).tolist()  # p − εq
    [1.0, 2.0, 3.0, 4.0, -5.0, -6.0, -7.0, -8.0]
    """
    return _dq(sigma) * np.r_[np.ones(4), -np.ones(4)]


def quaternion_conjugate(sigma) -> np.ndarray:
    """σ* = p* + εq*.

    Notes: Definition 3.4.5; (σ₁σ₂)* = σ₂*σ₁*, σσ* = |p|² + 2ε(p0q0 + **p**·**q**).

    Parameters
    ----------
    sigma : (..., 8) array
        Dual quaternions p + εq as (p0, p1, p2, p3, q0, q1, q2, q3).

    Returns
    -------
    (..., 8) array
        σ* (σ⁻¹ for a unit σ).

    Examples
    --------
    >>> quaternion_conjugate([1.0, 2, 3, 4, 5, 6, 7, 8]).tolist()  # p* + εq*
    [1.0, -2.0, -3.0, -4.0, 5.0, -6.0, -7.0, -8.0]
    """
    return _dq(sigma) * np.r_[1.0, -1, -1, -1, 1, -1, -1, -1]


def composite_conjugate(sigma) -> np.ndarray:
    """σ° = (σ*)• = p* − εq*.

    Notes: Definition 3.4.6; (σ₁σ₂)° = σ₂°σ₁°.

    Parameters
    ----------
    sigma : (..., 8) array
        Dual quaternions p + εq as (p0, p1, p2, p3, q0, q1, q2, q3).

    Returns
    -------
    (..., 8) array
        σ°.

    Examples
    --------
    >>> composite_conjugate([1.0, 2, 3, 4, 5, 6, 7, 8]).tolist()  # p* − εq*
    [1.0, -2.0, -3.0, -4.0, -5.0, 6.0, 7.0, 8.0]
    """
    return _dq(sigma) * np.r_[1.0, -1, -1, -1, -1, 1, 1, 1]


def norm(sigma) -> np.ndarray:
    """The dual-number norm ‖σ‖ = √(σσ*) = |p| + ε (p0q0 + **p**·**q**)/|p|, as ``(..., 2)`` (real, dual).

    Notes: Definitions 3.4.5 and 3.4.7 (σσ* is the dual number |p|² + 2ε(p0q0 + **p**·**q**), equal to 1 for a
    unit σ) and the square root of a dual number (§3.4.1). ``ValueError`` when p = 0 (√ of a dual number with zero real part is undefined).

    Parameters
    ----------
    sigma : (..., 8) array
        Dual quaternions p + εq as (p0, p1, p2, p3, q0, q1, q2, q3).

    Returns
    -------
    (..., 2) array
        (a, b) with ‖σ‖ = a + εb; (1, 0) for a unit σ.

    Examples
    --------
    >>> norm([0.0, 3, 0, 4, 0, 0, 0, 0]).tolist()  # (‖p‖, p·q/‖p‖)
    [5.0, 0.0]
    """
    p, q = _parts(_dq(sigma))
    n = scaled_norm(p)  # scaled: neither overflows nor underflows from 1e-300 to 1e300
    v.nonzero_where(n > 0, "sigma: the real part is zero, the dual norm is undefined")
    return np.stack([n, dot(p / n[..., None], q)], axis=-1)


def is_unit(sigma, atol: float = UNIT_ATOL) -> np.ndarray:
    """σσ* = 1, i.e. |p| = 1 and p0q0 + **p**·**q** = 0 (within ``atol``).

    Notes: Definition 3.4.7 (printed "σ × σ*": the product is meant).

    Parameters
    ----------
    sigma : (..., 8) array
        Dual quaternions p + εq as (p0, p1, p2, p3, q0, q1, q2, q3).
    atol : float
        The tolerance of both conditions.

    Returns
    -------
    (...) bool array

    Examples
    --------
    >>> r = [np.cos(np.pi / 4), 0, 0, np.sin(np.pi / 4)]  # a quarter turn about z, then 2 along x
    >>> sigma = dualquat_from_rotation_translation(r, [2.0, 0, 0])
    >>> bool(is_unit(sigma)), bool(is_unit(2 * np.asarray(sigma)))
    (True, False)
    """
    p, q = _parts(_dq(sigma))
    return (np.abs(dot(p, p) - 1) <= 2 * atol) & (np.abs(dot(p, q)) <= atol)


def normalize(sigma) -> np.ndarray:
    """σ/‖σ‖ with the dual-number norm, which makes σσ* = 1 exactly (in exact arithmetic).

    Notes: Definition 3.4.7; (p + εq)/(a + εb) = p/a + ε(q/a − b p/a²).

    Parameters
    ----------
    sigma : (..., 8) array
        Dual quaternions p + εq as (p0, p1, p2, p3, q0, q1, q2, q3).

    Returns
    -------
    (..., 8) array
        The unit dual quaternion σ/‖σ‖ (``ValueError`` where p = 0).

    Examples
    --------
    >>> normalize([2.0, 0, 0, 0, 0, 2, 0, 0]).tolist()  # σ/‖σ‖: the translation by (2, 0, 0)
    [1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0]
    """
    sigma = _dq(sigma)
    p, q = _parts(sigma)
    ab = norm(sigma)
    a, b = ab[..., :1], ab[..., 1:]
    return from_parts(p / a, q / a - b * (p / a) / a)


def canonical(sigma) -> np.ndarray:
    """The representative of ±σ whose real part has p0 ≥ 0 (its first non-zero component positive when p0 = 0).

    Notes: Definition 3.4.8 (L_σ = L_{−σ}: σ and −σ are the same rigid motion, as ±q are the same rotation, §3.5.2
    antipodality), the dual-quaternion counterpart of :func:`fgraphics.quaternion.canonical`.

    Parameters
    ----------
    sigma : (..., 8) array — dual quaternions p + εq as (p0, p1, p2, p3, q0, q1, q2, q3).

    Returns
    -------
    (..., 8) array — σ or −σ, the whole of it negated (both parts) where the real part's sign says so.

    Examples
    --------
    >>> (canonical([-1.0, 0, 0, 0, 0, -1, 0, 0]) + 0.0).tolist()  # σ ≡ −σ: the twin with p₀ ≥ 0
    [1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0]
    """
    sigma = _dq(sigma)
    p = sigma[..., :4]
    first = np.take_along_axis(p, np.argmax(p != 0, axis=-1)[..., None], axis=-1)
    return np.where(first < 0, -sigma, sigma)


def checked_unit(sigma, name="sigma", normalize_input=False) -> np.ndarray:
    sigma = _dq(sigma, name)
    if normalize_input:
        return normalize(sigma)
    p, q = _parts(sigma)
    v.unit_norms(np.sqrt(dot(p, p)), f"{name} (real part)", atol=UNIT_ATOL)
    # p·q = 0 to UNIT_ATOL relative to ‖q‖ = ‖t‖/2 once the translation is longer than 2: its rounding grows with it
    v.nonzero_where(np.abs(dot(p, q)) <= UNIT_ATOL * np.maximum(1.0, scaled_norm(q)),
                    f"{name}: not a unit dual quaternion (p0q0 + p·q ≠ 0; pass normalize=True to project)")
    return sigma


def inverse(sigma) -> np.ndarray:
    """σ⁻¹ = p⁻¹(1 − ε q p⁻¹) = p⁻¹ − ε p⁻¹ q p⁻¹, for p ≠ 0 (``ValueError`` otherwise).

    Notes: §3.4.2 (the inverse after Def 3.4.3). For a unit σ it is σ*.

    Parameters
    ----------
    sigma : (..., 8) array
        Dual quaternions p + εq as (p0, p1, p2, p3, q0, q1, q2, q3).

    Returns
    -------
    (..., 8) array
        σ⁻¹, with σσ⁻¹ = σ⁻¹σ = 1.

    Examples
    --------
    >>> (inverse([1.0, 0, 0, 0, 0, 1, 0, 0]) + 0.0).tolist()  # the translation by (2, 0, 0) undone
    [1.0, 0.0, 0.0, 0.0, 0.0, -1.0, 0.0, 0.0]
    """
    p, q = _parts(_dq(sigma))
    p_inv = quat.inverse(p)
    return from_parts(p_inv, -quat.multiply(quat.multiply(p_inv, q), p_inv))


def dualquat_from_rotation_translation(r, t, *, normalize: bool = False) -> np.ndarray:
    """σ = r + (ε/2) t r for the rigid transformation x ↦ L_r(x) + t.

    Notes: Theorem 3.4.1.

    Examples
    --------
    >>> dualquat_from_rotation_translation([1.0, 0, 0, 0], [2.0, 0, 0]).tolist()
    [1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0]

    Parameters
    ----------
    r : (..., 4) array
        Unit quaternions of the rotations.
    t : (..., 3) array
        Translations, applied after the rotation.
    normalize : bool
        Divide r by its norm first.

    Returns
    -------
    (..., 8) array
        The unit dual quaternions r + (ε/2) t r.
    """
    r = quat.checked_unit(r, "r", normalize)
    t = v.vectors(t, "t", 3)
    return from_parts(r, 0.5 * quat.multiply(quat.pure(t), r))


def rotation_translation_from_dualquat(sigma, *, normalize: bool = False):
    """(r, t) with σ = r + (ε/2) t r: r the real part, t = 2 q r* (vector part).

    Notes: Theorem 3.4.1 read backwards.

    Parameters
    ----------
    sigma : (..., 8) array
        Unit dual quaternions (σσ* = 1), as (p0, p1, p2, p3, q0, q1, q2, q3).
    normalize : bool
        Divide σ by its dual-number norm first instead of refusing a non-unit σ.

    Returns
    -------
    (r, t) : (..., 4) and (..., 3) arrays
        The rotation's unit quaternion and the translation.

    Examples
    --------
    >>> r = [np.cos(np.pi / 4), 0, 0, np.sin(np.pi / 4)]  # a quarter turn about z, then 2 along x
    >>> sigma = dualquat_from_rotation_translation(r, [2.0, 0, 0])
    >>> r2, t = rotation_translation_from_dualquat(sigma)
    >>> (r2 * np.sqrt(2)).round(12).tolist(), t.round(12).tolist()
    ([1.0, 0.0, 0.0, 1.0], [2.0, 0.0, 0.0])
    """
    p, q = _parts(checked_unit(sigma, normalize_input=normalize))
    return p, 2.0 * quat.multiply(q, quat.conjugate(p))[..., 1:]


def dualquat_from_matrix(T, *, atol: float = 1e-9) -> np.ndarray:
    """σ (real part q0 ≥ 0) of a 4 × 4 homogeneous rigid transformation [[R, t], [0, 1]].

    Notes: Theorem 3.4.1 with r from R (column vectors).

    Parameters
    ----------
    T : (..., 4, 4) array
        Homogeneous rigid transformations acting on column vectors.
    atol : float
        The tolerance of the rotation check and of the last row (0, 0, 0, 1).

    Returns
    -------
    (..., 8) array
        Unit dual quaternions with q0 ≥ 0 in the real part.

    Examples
    --------
    >>> T = np.eye(4); T[:3, 3] = [0.0, 0, 4]  # a pure translation by 4 along z
    >>> dualquat_from_matrix(T).tolist()  # 1 + ε (0, 0, 0, 2)
    [1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 2.0]
    """
    T = v.finite_array(T, "T")
    if T.ndim < 2 or T.shape[-2:] != (4, 4):
        raise ValueError(f"T: expected shape (..., 4, 4), got shape {T.shape}")
    v.nonzero_where(np.abs(T[..., 3, :] - np.array([0, 0, 0, 1.0])).max(axis=-1) <= atol,
                    "T: the last row of a homogeneous rigid transformation must be (0, 0, 0, 1)")
    r = quat.quaternion_from_matrix(T[..., :3, :3], atol=atol)
    return dualquat_from_rotation_translation(r, T[..., :3, 3])


def matrix_from_dualquat(sigma, *, normalize: bool = False) -> np.ndarray:
    """The 4 × 4 homogeneous matrix [[R, t], [0, 1]] of a unit dual quaternion.

    Notes: Theorem 3.4.1.

    Parameters
    ----------
    sigma : (..., 8) array
        Unit dual quaternions (σσ* = 1), as (p0, p1, p2, p3, q0, q1, q2, q3).
    normalize : bool
        Divide σ by its dual-number norm first instead of refusing a non-unit σ.

    Returns
    -------
    (..., 4, 4) array
        [[R, t], [0, 1]].

    Examples
    --------
    >>> r = [np.cos(np.pi / 4), 0, 0, np.sin(np.pi / 4)]  # a quarter turn about z, then 2 along x
    >>> sigma = dualquat_from_rotation_translation(r, [2.0, 0, 0])
    >>> matrix_from_dualquat(sigma).round(12).tolist()
    [[0.0, -1.0, 0.0, 2.0], [1.0, 0.0, 0.0, 0.0], [0.0, 0.0, 1.0, 0.0], [0.0, 0.0, 0.0, 1.0]]
    """
    r, t = rotation_translation_from_dualquat(sigma, normalize=normalize)
    lead = r.shape[:-1]
    T = np.zeros(lead + (4, 4))
    T[..., :3, :3] = quat.matrix_from_quaternion(r)
    T[..., :3, 3] = t
    T[..., 3, 3] = 1.0
    return T


def transform(sigma, points, *, normalize: bool = False) -> np.ndarray:
    """L_σ(v) = L_r(v) + t for σ = r + (ε/2) t r: rotate, then translate.

    Notes: Definition 3.4.8 and Theorem 3.4.1 (the operator evaluated in closed form; see
    :func:`transform_sandwich` for 𝔇⁻¹(σ 𝔇(v) σ°) itself).

    Examples
    --------
    >>> import numpy as np
    >>> s = dualquat_from_rotation_translation([np.cos(np.pi / 4), 0, 0, np.sin(np.pi / 4)], [0, 0, 1.0])
    >>> np.round(transform(s, [1.0, 0, 0]), 12).tolist()  # 90° about z, then up by 1
    [0.0, 1.0, 1.0]

    Parameters
    ----------
    sigma : (..., 8) array
        Unit dual quaternions (σσ* = 1), as (p0, p1, p2, p3, q0, q1, q2, q3).
    points : (..., 3) array
        Points, broadcast against σ.
    normalize : bool
        Divide σ by its dual-number norm first instead of refusing a non-unit σ.

    Returns
    -------
    (..., 3) array
        L_σ(v) = L_r(v) + t.
    """
    r, t = rotation_translation_from_dualquat(sigma, normalize=normalize)
    return quat.rotate(r, v.vectors(points, "points", 3)) + t


def transform_sandwich(sigma, points, *, normalize: bool = False) -> np.ndarray:
    """L_σ(v) = 𝔇⁻¹(σ ⊗ 𝔇(v) ⊗ σ°) with 𝔇(v) = 1 + εv, by three dual quaternion products.

    Notes: Definition 3.4.8.

    Parameters
    ----------
    sigma : (..., 8) array
        Unit dual quaternions (σσ* = 1), as (p0, p1, p2, p3, q0, q1, q2, q3).
    points : (..., 3) array
        Points, broadcast against σ.
    normalize : bool
        Divide σ by its dual-number norm first instead of refusing a non-unit σ.

    Returns
    -------
    (..., 3) array
        L_σ(v), equal to :func:`transform`.

    Examples
    --------
    >>> r = [np.cos(np.pi / 4), 0, 0, np.sin(np.pi / 4)]  # a quarter turn about z, then 2 along x
    >>> sigma = dualquat_from_rotation_translation(r, [2.0, 0, 0])
    >>> transform_sandwich(sigma, [1.0, 0, 0]).round(12).tolist()  # the same as transform: (2, 1, 0)
    [2.0, 1.0, 0.0]
    """
    sigma = checked_unit(sigma, normalize_input=normalize)
    pts = v.vectors(points, "points", 3)
    lead = np.broadcast_shapes(sigma.shape[:-1], pts.shape[:-1])
    d = np.zeros(lead + (8,))
    d[..., 0] = 1.0
    d[..., 5:] = pts
    return multiply(multiply(sigma, d), composite_conjugate(sigma))[..., 5:]


def screw_coordinates(point, direction):
    """Screw (Plücker) coordinates (l̂, m) of the line through ``point`` along ``direction``: m = p × l̂.

    Notes: Definition 3.4.9; ‖m‖ is the distance of the line from the origin, reached at l̂ × m.

    Examples
    --------
    >>> l, m = screw_coordinates([0.0, 1, 0], [0, 0, 2.0])
    >>> l.tolist(), m.tolist()
    ([0.0, 0.0, 1.0], [1.0, 0.0, 0.0])

    Parameters
    ----------
    point : (..., 3) array
        A point p on the line.
    direction : (..., 3) array
        Its direction (normalised here; ``ValueError`` if zero).

    Returns
    -------
    (l_hat, m) : two (..., 3) arrays
        The unit direction and the moment p × l̂ (the same for every point of the line).
    """
    p = v.vectors(point, "point", 3)
    d = v.vectors(direction, "direction", 3)
    n = np.linalg.norm(d, axis=-1)
    v.nonzero_where(n > 0, "direction: a line needs a non-zero direction")
    l_hat = d / n[..., None]
    return l_hat, cross(p, l_hat)


def _cot_half_series(theta: np.ndarray) -> np.ndarray:
    """θ cot(θ/2), exact at θ = 0 (value 2) by its series below 1e-4."""
    small = np.abs(theta) < 1e-4
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.where(small, 2.0 - theta**2 / 6.0, theta / np.tan(0.5 * theta))


def screw_from_transform(r, t, *, normalize: bool = False):
    """Screw parameters (l̂, m, θ, d) of x ↦ L_r(x) + t: l̂ = û, m = ½(t × l̂ − l̂ × (l̂ × t) cot(θ/2)), d = t·l̂.

    Notes: Theorem 3.4.2 — the statement's minus sign; the proof's last line prints +, which is wrong
    (``docs/errata.md``).

    Conventions
    -----------
    θ ∈ (0, π] about the axis of the q0 ≥ 0 representative of r. θ = 0: a pure translation, l̂ = t/‖t‖, m = 0,
    d = ‖t‖; the identity (θ = 0, t = 0) has no axis: ``ValueError``.

    Parameters
    ----------
    r : (..., 4) array
        Unit quaternions of the rotations.
    t : (..., 3) array
        Translations.
    normalize : bool
        Divide r by its norm first.

    Returns
    -------
    (l_hat, m, theta, d) : (..., 3), (..., 3), (...), (...) arrays
        Axis direction, moment, angle θ and slide d along the axis (the conventions above).

    Examples
    --------
    >>> # a quarter turn about z, then 2 along x: the screw axis is the vertical line through (1, 1, 0)
    >>> r = [np.cos(np.pi / 4), 0, 0, np.sin(np.pi / 4)]
    >>> l_hat, m, theta, d = screw_from_transform(r, [2.0, 0, 0])
    >>> (l_hat + 0.0).round(12).tolist(), (m + 0.0).round(12).tolist(), round(float(theta / np.pi), 12)
    ([0.0, 0.0, 1.0], [1.0, -1.0, 0.0], 0.5)
    """
    r = quat.canonical(quat.checked_unit(r, "r", normalize))
    t = v.vectors(t, "t", 3)
    rotvec = quat.rotation_vector_from_quaternion(r)
    theta = np.linalg.norm(rotvec, axis=-1)
    t_norm = np.linalg.norm(t, axis=-1)
    rotating = theta > 0
    v.nonzero_where(rotating | (t_norm > 0), "the identity transformation has no screw axis")
    with np.errstate(divide="ignore", invalid="ignore"):
        l_hat = np.where(rotating[..., None], rotvec / theta[..., None], t / t_norm[..., None])
        cot_half = np.where(rotating, 1.0 / np.tan(0.5 * np.where(rotating, theta, 1.0)), 0.0)
    m = 0.5 * (cross(t, l_hat) - cross(l_hat, cross(l_hat, t)) * cot_half[..., None])
    m = np.where(rotating[..., None], m, 0.0)
    d = dot(t, l_hat)
    return l_hat, m, theta, d


def screw_from_dualquat(sigma, *, normalize: bool = False):
    """Screw parameters (l̂, m, θ, d) of a unit dual quaternion, with σ = cos(θ̄/2) + sin(θ̄/2) l.

    Notes: Theorems 3.4.2 and 3.4.3 (θ̄ = θ + εd, l = l̂ + εm). Conventions and limits as
    :func:`screw_from_transform`; σ is taken with real part q0 ≥ 0.

    Parameters
    ----------
    sigma : (..., 8) array
        Unit dual quaternions (σσ* = 1), as (p0, p1, p2, p3, q0, q1, q2, q3).
    normalize : bool
        Divide σ by its dual-number norm first instead of refusing a non-unit σ.

    Returns
    -------
    (l_hat, m, theta, d) : (..., 3), (..., 3), (...), (...) arrays
        As :func:`screw_from_transform`.

    Examples
    --------
    >>> r = [np.cos(np.pi / 4), 0, 0, np.sin(np.pi / 4)]  # a quarter turn about z, then 2 along x
    >>> sigma = dualquat_from_rotation_translation(r, [2.0, 0, 0])
    >>> l_hat, m, theta, d = screw_from_dualquat(sigma)
    >>> # a quarter turn about the vertical line through (1, 1, 0): m = (1, 1, 0) × ẑ
    >>> (l_hat + 0.0).round(12).tolist(), (m + 0.0).round(12).tolist()
    ([0.0, 0.0, 1.0], [1.0, -1.0, 0.0])
    >>> round(float(theta / np.pi), 12), round(float(d), 12)  # θ = π/2, no slide
    (0.5, 0.0)
    """
    r, t = rotation_translation_from_dualquat(sigma, normalize=normalize)
    return screw_from_transform(r, t)


def dualquat_from_screw(l_hat, m, theta, d) -> np.ndarray:
    """σ = cos(θ̄/2) + sin(θ̄/2) l with θ̄ = θ + εd, l = l̂ + εm:
    (cos(θ/2) + l̂ sin(θ/2)) + ε(−(d/2) sin(θ/2) + m sin(θ/2) + (d/2) cos(θ/2) l̂).

    Notes: Theorem 3.4.3 (the dual-number Taylor expansions of sin and cos). l̂ must be a unit vector and m ⊥ l̂.

    Parameters
    ----------
    l_hat : (..., 3) array
        Unit axis directions.
    m : (..., 3) array
        Moments, perpendicular to l̂.
    theta : (...) array
        Angles in radians.
    d : (...) array
        Slides along the axis.

    Returns
    -------
    (..., 8) array
        Unit dual quaternions.

    Examples
    --------
    >>> sigma = dualquat_from_screw([0.0, 0, 1], [0.0, 0, 0], np.pi, 0.0)  # a half turn about the z axis
    >>> (sigma + 0.0).round(12).tolist()
    [0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0]
    """
    l_hat = v.unit_vectors(l_hat, "l_hat", 3, atol=UNIT_ATOL)
    m = v.vectors(m, "m", 3)
    v.nonzero_where(np.abs(dot(l_hat, m)) <= 1e-9 * (1 + np.linalg.norm(m, axis=-1)),
                    "m: the moment of a line is perpendicular to its direction (l̂·m = 0)")
    theta = v.finite_array(theta, "theta")[..., None]
    d = v.finite_array(d, "d")[..., None]
    s, c = np.sin(0.5 * theta), np.cos(0.5 * theta)
    real = _cat(c, s * l_hat)
    dual = _cat(-0.5 * d * s, s * m + 0.5 * d * c * l_hat)
    return from_parts(real, dual)


def exp(sigma) -> np.ndarray:
    """e^σ = e^{s̄}(cos θ̄ + v̄ sin θ̄/θ̄) for σ = s̄ + v̄ (dual scalar s̄, dual vector v̄, θ̄² = v̄·v̄).

    Notes: Definition 3.4.10 (the series Σ σᵏ/k!) and Theorem 3.4.4 (for σ = (θ̄/2) l it is
    cos(θ̄/2) + sin(θ̄/2) l). The dual scalar commutes with everything, and cos θ̄, sin θ̄/θ̄ are even functions of
    θ̄, evaluated as functions of x̄ = θ̄² = |**p**|² + 2ε **p**·**q** with their series near 0 — so a pure
    translation (**p** = 0) has no 0/0.

    Examples
    --------
    >>> exp([0.0, 0, 0, 0, 0, 1, 0, 0]).tolist()  # e^{ε i} = 1 + ε i: a translation by (2, 0, 0)
    [1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0]

    Parameters
    ----------
    sigma : (..., 8) array
        Dual quaternions p + εq as (p0, p1, p2, p3, q0, q1, q2, q3).

    Returns
    -------
    (..., 8) array
        e^σ (``ValueError`` where e^{p0} overflows).
    """
    p, q = _parts(_dq(sigma))
    s_a, s_b = p[..., 0], q[..., 0]
    pv, qv = p[..., 1:], q[..., 1:]
    x = dot(pv, pv)
    dx = 2.0 * dot(pv, qv)
    theta = np.sqrt(x)
    small = theta < 1e-4
    # C(x) = cos √x, S(x) = sin √x / √x and their derivatives in x. S' = (C − S)/(2x) cancels as √x → 0 (relative
    # error ε/x), so it takes its series below √x = 0.1, where the first omitted term x⁴/3991680 is < 3e-15 x⁰.
    with np.errstate(divide="ignore", invalid="ignore"):
        C = np.cos(theta)
        S = np.where(small, 1 - x / 6 + x**2 / 120, np.sin(theta) / theta)
        dC = np.where(small, -0.5 + x / 24, -np.sin(theta) / (2 * theta))
        dS = np.where(theta < 0.1, -1 / 6 + x / 60 - x**2 / 1680 + x**3 / 90720, (np.cos(theta) - S) / (2 * x))
    # e^{v̄} = C(x̄) + v̄ S(x̄), with f(x̄) = f(x) + ε dx f'(x)
    real = _cat(C[..., None], pv * S[..., None])
    dual = _cat((dC * dx)[..., None], qv * S[..., None] + pv * (dS * dx)[..., None])
    with np.errstate(over="ignore"):
        es = np.exp(s_a)
    v.nonzero_where(np.isfinite(es), "sigma: e^{p0} overflows float64")
    # e^{s̄} = e^{s_a}(1 + ε s_b)
    return from_parts(es[..., None] * real, es[..., None] * (dual + s_b[..., None] * real))


def log(sigma, *, normalize: bool = False, unit: bool = True) -> np.ndarray:
    """ln σ = (θ̄/2) l for a unit σ = cos(θ̄/2) + sin(θ̄/2) l: real part (θ/2) û = ln r, dual part
    w = ¼ t × ω + ¼ θcot(θ/2) t + (½ − ¼ θcot(θ/2))(t·ω)ω/θ² with ω = θû the rotation vector.

    Notes: §3.4.5 (ln σ = (θ̄/2) l, from Theorem 3.4.4), with Theorem 3.4.2's m written through ω so that θ → 0
    is a limit (w → t/2, the pure translation), not a 0/0.

    Conventions
    -----------
    θ/2 = atan2(‖**r**‖, r0) ∈ [0, π) from σ as given (not its q0 ≥ 0 sign); ``ValueError`` when r = −1
    (θ = 2π: no principal logarithm), as for quaternions. With ``unit=False`` σ is any dual quaternion with a
    non-zero real part: σ = ‖σ‖ σ̂ with the dual-number norm ‖σ‖ = a + εb (Def 3.4.7), a dual scalar that commutes
    with everything, so ln σ = ln‖σ‖ + ln σ̂ with ln(a + εb) = ln a + ε b/a, and e^{ln σ} = σ.
    (``normalize=True`` instead drops the norm: the logarithm of σ̂.)

    Parameters
    ----------
    sigma : (..., 8) array
        Dual quaternions p + εq as (p0, p1, p2, p3, q0, q1, q2, q3).
    normalize : bool
        Divide σ by its dual-number norm first instead of refusing a non-unit σ.
    unit : bool
        Require a unit σ (``False``: any σ with p ≠ 0, the norm's logarithm included).

    Returns
    -------
    (..., 8) array
        ln σ, with e^{ln σ} = σ.

    Examples
    --------
    >>> log([1.0, 0, 0, 0, 0, 1, 0, 0]).tolist()  # the translation by (2, 0, 0): ln σ = ε (0, 1, 0, 0)
    [0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0]
    """
    if not unit:
        ab = norm(sigma)
        scalar = np.zeros(ab.shape[:-1] + (8,))
        scalar[..., 0], scalar[..., 4] = np.log(ab[..., 0]), ab[..., 1] / ab[..., 0]
        return scalar + log(sigma, normalize=True)
    r, t = rotation_translation_from_dualquat(sigma, normalize=normalize)
    half = quat.log(r)  # (0, θ/2 û)
    omega = 2.0 * half[..., 1:]
    theta = np.linalg.norm(omega, axis=-1)
    k = _cot_half_series(theta)
    # c = (½ − ¼θcot(θ/2))/θ² cancels as θ → 0 (relative error ε/θ²): its series below θ = 0.1, where the first
    # omitted term θ⁸/95800320 is < 1e-16
    t2 = theta**2
    c = np.where(theta < 0.1, 1 / 24 + t2 / 1440 + t2**2 / 60480 + t2**3 / 2419200,
                 (0.5 - 0.25 * k) / np.where(theta > 0, t2, 1.0))
    w = 0.25 * cross(t, omega) + 0.25 * k[..., None] * t + (c * dot(t, omega))[..., None] * omega
    return from_parts(_cat(np.zeros(theta.shape + (1,)), half[..., 1:]), _cat(np.zeros(theta.shape + (1,)), w))


def power(sigma, rho, *, normalize: bool = False, unit: bool = True) -> np.ndarray:
    """σ^ρ = cos(ρθ̄/2) + sin(ρθ̄/2) l = e^{ρ ln σ}: the screw motion with ρθ and ρd about the same axis.

    Notes: Definition 3.4.11. Defined at the identity (σ^ρ = 1) and for pure translations (ρ t). With
    ``unit=False``, any σ with a non-zero real part: e^{ρ ln σ} = ‖σ‖^ρ σ̂^ρ (:func:`log`), so σ² = σσ.

    Parameters
    ----------
    sigma : (..., 8) array
        Dual quaternions p + εq as (p0, p1, p2, p3, q0, q1, q2, q3).
    rho : float or (...) array
        The exponent ρ.
    normalize : bool
        Divide σ by its dual-number norm first instead of refusing a non-unit σ.
    unit : bool
        As in :func:`log`.

    Returns
    -------
    (..., 8) array
        σ^ρ.

    Examples
    --------
    >>> power([1.0, 0, 0, 0, 0, 1, 0, 0], 0.5).tolist()  # half the translation by (2, 0, 0)
    [1.0, 0.0, 0.0, 0.0, 0.0, 0.5, 0.0, 0.0]
    """
    rho = v.finite_array(rho, "rho")
    return exp(rho[..., None] * log(sigma, normalize=normalize, unit=unit))
