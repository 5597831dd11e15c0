"""Rigid-body transformations T(x) = R x + t (Def 3.1.1).

Conventions
-----------
* Column vectors: ``apply(R, t, x)`` is R x + t for each point, i.e. ``x @ R.T + t`` on an ``(..., n)`` array of
  points; R is ``(..., n, n)``, t is ``(..., n)``, n = 2 or 3, batches broadcast.
* **Proper rigid motions only** (SE(n)): R must be orthogonal with det R = +1. The notes' Def 3.1.1 says
  "R orthogonal" and so admits reflections (det −1), which are not motions of a rigid body and which Horn's
  quaternion method cannot produce; they are refused here (docs/errata.md, E3.1-1).
* Composition is of maps: ``compose(R1, t1, R2, t2)`` is T1 ∘ T2, x ↦ R1 (R2 x + t2) + t1.
* Homogeneous form: the (n+1) × (n+1) matrix [[R, t], [0, 1]] acting on columns (x, 1).
* Orthogonality is checked to ``ORTHOGONAL_ATOL`` in max |RᵀR − I|; the determinant to the same tolerance.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from . import _validate as v

__all__ = ["check_rigid", "apply", "compose", "inverse", "homogeneous", "from_homogeneous", "RigidTransform"]

#: Tolerance of the checks max |RᵀR − I| ≤ atol and |det R − 1| ≤ atol.
ORTHOGONAL_ATOL = 1e-9


def check_rigid(R, t, *, atol: float = ORTHOGONAL_ATOL) -> tuple[np.ndarray, np.ndarray]:
    """Validate a proper rigid motion (R, t): R orthogonal with det R = +1, t finite, n = 2 or 3.

    Notes: Definition 3.1.1 — T(x) = R(x) + t with R orthogonal; here det R = +1 as well (SE(n), no reflections).
    ``ValueError`` naming the first offending transform otherwise.

    Parameters
    ----------
    R : (..., n, n) array
        Rotations, n = 2 or 3.
    t : (..., n) array
        Translations, broadcast against R.
    atol : float
        The tolerance of RᵀR = I.

    Returns
    -------
    (R, t) : (..., n, n) and (..., n) float64 arrays

    Examples
    --------
    >>> check_rigid(np.diag([1.0, 1, -1]), np.zeros(3))  # a reflection is refused
    Traceback (most recent call last):
        ...
    ValueError: R: det R = −1 is a reflection, not a rigid motion (SE(n) needs det R = +1) at the given point
    """
    R = v.finite_array(R, "R")
    if R.ndim < 2 or R.shape[-1] != R.shape[-2] or R.shape[-1] not in (2, 3):
        raise ValueError(f"R: expected shape (..., 2, 2) or (..., 3, 3), got shape {R.shape}")
    n = R.shape[-1]
    t = v.vectors(t, "t", n)
    np.broadcast_shapes(R.shape[:-2], t.shape[:-1])
    defect = np.max(np.abs(np.swapaxes(R, -1, -2) @ R - np.eye(n)), axis=(-2, -1))
    v.nonzero_where(defect <= atol, f"R: expected an orthogonal matrix (max |RᵀR − I| ≤ {atol:g}), got defect "
                                    f"{float(np.max(defect)):.3g}")
    det = np.linalg.det(R)
    v.nonzero_where(det > 0, "R: det R = −1 is a reflection, not a rigid motion (SE(n) needs det R = +1)")
    return R, t


def apply(R, t, points) -> np.ndarray:
    """T(x) = R x + t for each point (column-vector convention: ``points @ R.T + t``).

    Notes: Definition 3.1.1. ``points`` is ``(..., n)``; R ``(..., n, n)`` and t ``(..., n)`` broadcast with it.

    Parameters
    ----------
    R : (..., n, n) array
        Rotations (n = 2 or 3).
    t : (..., n) array
        Translations.
    points : (..., n) array
        Points, broadcast against (R, t).

    Returns
    -------
    (..., n) array
        R x + t.

    Examples
    --------
    >>> R = np.array([[0.0, -1, 0], [1, 0, 0], [0, 0, 1]])  # a quarter turn about z
    >>> apply(R, [1.0, 0, 0], [1.0, 0, 0]).tolist()  # R x + t
    [1.0, 1.0, 0.0]
    """
    R, t = check_rigid(R, t)
    x = v.vectors(points, "points", R.shape[-1])
    return np.einsum("...ij,...j->...i", R, x) + t


def compose(R1, t1, R2, t2) -> tuple[np.ndarray, np.ndarray]:
    """T1 ∘ T2: x ↦ R1 (R2 x + t2) + t1 = (R1 R2) x + (R1 t2 + t1).

    Notes: Definition 3.1.1 (rigid motions form a group: the composition of two is rigid).

    Parameters
    ----------
    R1, t1 : (..., n, n) and (..., n) arrays
        The outer motion T1.
    R2, t2 : (..., n, n) and (..., n) arrays
        The inner motion T2.

    Returns
    -------
    (R, t) : (..., n, n) and (..., n) arrays
        T1 ∘ T2.

    Examples
    --------
    >>> R = np.array([[0.0, -1, 0], [1, 0, 0], [0, 0, 1]])
    >>> R2, t2 = compose(R, [1.0, 0, 0], R, [0.0, 0, 0])  # T₁ ∘ T₂
    >>> R2.round(12).tolist(), t2.tolist()
    ([[-1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, 1.0]], [1.0, 0.0, 0.0])
    """
    R1, t1 = check_rigid(R1, t1)
    R2, t2 = check_rigid(R2, t2)
    return R1 @ R2, np.einsum("...ij,...j->...i", R1, t2) + t1


def inverse(R, t) -> tuple[np.ndarray, np.ndarray]:
    """T⁻¹: x ↦ Rᵀ (x − t), i.e. (Rᵀ, −Rᵀ t).

    Notes: Definition 3.1.1 (the inverse of a rigid motion is rigid).

    Parameters
    ----------
    R : (..., n, n) array
        Rotations (n = 2 or 3).
    t : (..., n) array
        Translations.

    Returns
    -------
    (R, t) : (..., n, n) and (..., n) arrays
        T⁻¹.

    Examples
    --------
    >>> R = np.array([[0.0, -1, 0], [1, 0, 0], [0, 0, 1]])
    >>> Ri, ti = inverse(R, [1.0, 0, 0])  # (Rᵀ, −Rᵀ t)
    >>> Ri.tolist(), (ti + 0.0).tolist()
    ([[0.0, 1.0, 0.0], [-1.0, 0.0, 0.0], [0.0, 0.0, 1.0]], [0.0, 1.0, 0.0])
    """
    R, t = check_rigid(R, t)
    Rt = np.swapaxes(R, -1, -2)
    return Rt, -np.einsum("...ij,...j->...i", Rt, t)


def homogeneous(R, t) -> np.ndarray:
    """The (n+1) × (n+1) homogeneous matrix [[R, t], [0ᵀ, 1]] acting on columns (x, 1).

    Notes: Definition 3.1.1, written as one matrix so that composition is the matrix product.

    Parameters
    ----------
    R : (..., n, n) array
        Rotations (n = 2 or 3).
    t : (..., n) array
        Translations.

    Returns
    -------
    (..., n + 1, n + 1) array

    Examples
    --------
    >>> homogeneous(np.eye(3), [1.0, 2, 3])[:, 3].tolist()
    [1.0, 2.0, 3.0, 1.0]
    """
    R, t = check_rigid(R, t)
    n = R.shape[-1]
    batch = np.broadcast_shapes(R.shape[:-2], t.shape[:-1])
    T = np.zeros(batch + (n + 1, n + 1))
    T[..., :n, :n] = R
    T[..., :n, n] = t
    T[..., n, n] = 1.0
    return T


def from_homogeneous(T, *, atol: float = ORTHOGONAL_ATOL) -> tuple[np.ndarray, np.ndarray]:
    """(R, t) from a homogeneous matrix [[R, t], [0ᵀ, 1]]; the bottom row must be (0, …, 0, 1) to ``atol``.

    Notes: Definition 3.1.1.

    Parameters
    ----------
    T : (..., n + 1, n + 1) array
        Homogeneous rigid motions (n = 2 or 3).
    atol : float
        The tolerance of the bottom row and of the rotation check.

    Returns
    -------
    (R, t) : (..., n, n) and (..., n) arrays

    Examples
    --------
    >>> T = np.eye(4); T[:3, 3] = [1.0, 2, 3]
    >>> R, t = from_homogeneous(T)
    >>> t.tolist()
    [1.0, 2.0, 3.0]
    """
    T = v.finite_array(T, "T")
    if T.ndim < 2 or T.shape[-1] != T.shape[-2] or T.shape[-1] not in (3, 4):
        raise ValueError(f"T: expected shape (..., 3, 3) or (..., 4, 4), got shape {T.shape}")
    n = T.shape[-1] - 1
    bottom = np.zeros(n + 1)
    bottom[n] = 1.0
    row_error = np.max(np.abs(T[..., n, :] - bottom), axis=-1)
    v.nonzero_where(row_error <= atol, "T: expected the bottom row (0, …, 0, 1) of a homogeneous rigid motion")
    return check_rigid(T[..., :n, :n], T[..., :n, n], atol=atol)


@dataclass(frozen=True)
class RigidTransform:
    """A validated proper rigid motion x ↦ R x + t (the functions of this module as methods).

    ``T(x)`` applies it, ``T1 @ T2`` is T1 ∘ T2, ``T.inverse()``, ``T.matrix()`` and
    ``RigidTransform.from_matrix(M)`` convert. Fields are float64 arrays, R ``(n, n)``, t ``(n,)``.

    Examples
    --------
    >>> T = RigidTransform(np.array([[0.0, -1, 0], [1, 0, 0], [0, 0, 1]]), np.array([1.0, 0, 0]))
    >>> T([1.0, 0, 0]).tolist(), (T.inverse().t.round(12) + 0.0).tolist()  # R x + t; the inverse's −Rᵀ t
    ([1.0, 1.0, 0.0], [0.0, 1.0, 0.0])
    """

    R: np.ndarray
    t: np.ndarray

    def __post_init__(self):
        R, t = check_rigid(self.R, self.t)
        if R.ndim != 2 or t.ndim != 1:
            raise ValueError(f"RigidTransform: expected one transform, got R {R.shape} and t {t.shape}")
        object.__setattr__(self, "R", R)
        object.__setattr__(self, "t", t)

    @classmethod
    def identity(cls, n: int = 3) -> RigidTransform:
        return cls(np.eye(n), np.zeros(n))

    @classmethod
    def from_matrix(cls, T) -> RigidTransform:
        return cls(*from_homogeneous(T))

    def __call__(self, points) -> np.ndarray:
        return apply(self.R, self.t, points)

    def __matmul__(self, other: RigidTransform) -> RigidTransform:
        return RigidTransform(*compose(self.R, self.t, other.R, other.t))

    def inverse(self) -> RigidTransform:
        return RigidTransform(*inverse(self.R, self.t))

    def matrix(self) -> np.ndarray:
        return homogeneous(self.R, self.t)
