"""Conversions to and from the layouts of other libraries (scipy, drjit, numpy-quaternion, pytransform3d).

fgraphics is scalar-first (q0, q1, q2, q3) and writes screw motions as (l̂, m, θ, d) with d the translation along
the axis (the notes' "pitch"). The adapters below are exact re-orderings or the closed-form changes of
parameters; the optional libraries are imported only by the functions that return their objects.
"""

from __future__ import annotations

import numpy as np

from . import _validate as v
from . import dualquat
from ._linalg import cross

__all__ = [
    "quaternion_to_scalar_last",
    "quaternion_from_scalar_last",
    "to_scipy_rotation",
    "from_scipy_rotation",
    "to_numpy_quaternion",
    "from_numpy_quaternion",
    "screw_to_pytransform3d",
    "screw_from_pytransform3d",
]


def quaternion_to_scalar_last(q) -> np.ndarray:
    """(q0, q1, q2, q3) → (q1, q2, q3, q0): the layout of scipy's ``Rotation.as_quat()`` and of drjit's storage.

    Notes: Definition 3.3.1 (q = q0 + q1 i + q2 j + q3 k); the convention table is in ``docs/conventions.md``.

    Parameters
    ----------
    q : (..., 4) array
        Quaternions (q0, q1, q2, q3) = q0 + q1 i + q2 j + q3 k.

    Returns
    -------
    (..., 4) array
        (q1, q2, q3, q0).

    Examples
    --------
    >>> quaternion_to_scalar_last([1.0, 2, 3, 4]).tolist()  # (q1, q2, q3, q0): scipy's and Eigen's order
    [2.0, 3.0, 4.0, 1.0]
    """
    q = v.vectors(q, "q", 4)
    return np.concatenate([q[..., 1:], q[..., :1]], axis=-1)


def quaternion_from_scalar_last(xyzw) -> np.ndarray:
    """(x, y, z, w) → (w, x, y, z).

    Notes: Definition 3.3.1.

    Parameters
    ----------
    xyzw : (..., 4) array
        Quaternions with the scalar last.

    Returns
    -------
    (..., 4) array
        (w, x, y, z).

    Examples
    --------
    >>> quaternion_from_scalar_last([2.0, 3, 4, 1]).tolist()
    [1.0, 2.0, 3.0, 4.0]
    """
    a = v.vectors(xyzw, "xyzw", 4)
    return np.concatenate([a[..., 3:], a[..., :3]], axis=-1)


def to_scipy_rotation(q):
    """A ``scipy.spatial.transform.Rotation`` of unit quaternions q (scalar-first here, scalar-last in scipy).

    Notes: Definition 3.3.5 (L_q and scipy's ``apply`` are the same rotation; scipy normalises its input).

    Parameters
    ----------
    q : (..., 4) array
        Unit quaternions (q0, q1, q2, q3).

    Returns
    -------
    scipy.spatial.transform.Rotation

    Examples
    --------
    >>> r = [np.cos(np.pi / 4), 0, 0, np.sin(np.pi / 4)]  # a quarter turn about z
    >>> to_scipy_rotation(r).apply([1.0, 0, 0]).round(12).tolist()
    [0.0, 1.0, 0.0]
    """
    from scipy.spatial.transform import Rotation

    from .quaternion import checked_unit

    return Rotation.from_quat(quaternion_to_scalar_last(checked_unit(q)))


def from_scipy_rotation(rotation) -> np.ndarray:
    """The unit quaternions (scalar-first, q0 ≥ 0) of a scipy ``Rotation``.

    Notes: Definition 3.3.5.

    Parameters
    ----------
    rotation : scipy.spatial.transform.Rotation
        One rotation or a stack.

    Returns
    -------
    (4,) or (n, 4) array
        Unit quaternions, q0 ≥ 0.

    Examples
    --------
    >>> from scipy.spatial.transform import Rotation
    >>> (from_scipy_rotation(Rotation.from_rotvec([0.0, 0, np.pi / 2])) * np.sqrt(2)).round(12).tolist()
    [1.0, 0.0, 0.0, 1.0]
    """
    from .quaternion import canonical

    return canonical(quaternion_from_scalar_last(rotation.as_quat()))


def to_numpy_quaternion(q):
    """A numpy-quaternion array (dtype ``quaternion``, scalar-first like us).

    Notes: Definition 3.3.1.

    Parameters
    ----------
    q : (..., 4) array
        Quaternions (q0, q1, q2, q3) = q0 + q1 i + q2 j + q3 k.

    Returns
    -------
    numpy array of dtype quaternion, shape (...)
    """
    import quaternion as npq

    return npq.from_float_array(v.vectors(q, "q", 4))


def from_numpy_quaternion(h) -> np.ndarray:
    """Float array (..., 4) of a numpy-quaternion array.

    Notes: Definition 3.3.1.

    Parameters
    ----------
    h : numpy array of dtype quaternion
        Quaternions of numpy-quaternion.

    Returns
    -------
    (..., 4) float array
    """
    import quaternion as npq

    return npq.as_float_array(h).astype(np.float64)


def screw_to_pytransform3d(l_hat, m, theta, d):
    """(l̂, m, θ, d) → pytransform3d's (q, s, h, θ): the axis point nearest the origin q = l̂ × m, direction s = l̂,
    pitch h = d/θ; a pure translation (θ = 0) becomes h = ∞ with the distance d in θ, as pytransform3d writes it.

    Notes: Theorem 3.4.2 (d = t·l̂ is what the notes call the pitch) and Definition 3.4.9 (m = p × l̂).

    Parameters
    ----------
    l_hat : (3,) array
        The unit axis direction.
    m : (3,) array
        The moment.
    theta : float
        The angle.
    d : float
        The slide along the axis.

    Returns
    -------
    (q, s, h, theta) : (3,), (3,), float, float
        pytransform3d's screw parameters.
    """
    l_hat = v.unit_vectors(l_hat, "l_hat", 3, atol=dualquat.UNIT_ATOL)
    m = v.vectors(m, "m", 3)
    theta = v.finite_scalar(theta, "theta")
    d = v.finite_scalar(d, "d")
    if theta == 0:
        return np.zeros(3), l_hat, np.inf, d
    return cross(l_hat, m), l_hat, d / theta, theta


def screw_from_pytransform3d(q, s, h, theta):
    """pytransform3d's (q, s, h, θ) → (l̂, m, θ, d) with m = q × ŝ and d = hθ (h = ∞: θ = 0, d = the given θ).

    Notes: Theorem 3.4.2 and Definition 3.4.9.

    Parameters
    ----------
    q : (3,) array
        A point on the axis.
    s : (3,) array
        The unit axis direction.
    h : float
        The pitch (∞: a pure translation).
    theta : float
        The angle (the distance when h = ∞).

    Returns
    -------
    (l_hat, m, theta, d) : (3,), (3,), float, float
    """
    q = v.vectors(q, "q", 3)
    l_hat = v.unit_vectors(s, "s", 3, atol=dualquat.UNIT_ATOL)
    theta = v.finite_scalar(theta, "theta")
    h = float(h)
    if np.isinf(h):
        return l_hat, np.zeros(3), 0.0, theta
    if not np.isfinite(h):
        raise ValueError(f"h: expected a finite pitch or inf (pure translation), got {h}")
    return l_hat, cross(q, l_hat), theta, h * theta
