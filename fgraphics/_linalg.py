"""Small batched vector helpers on the last axis (faster than ``np.cross`` for ``(..., 3)`` arrays)."""

from __future__ import annotations

import numpy as np


def dot(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """a · b over the last axis, broadcast on the leading axes (also Σ wᵢ xᵢ of two vectors: einsum, where
    ``w @ x`` would call OpenBLAS's threaded ddot, whose threads then spin and halve the speed of the next
    OpenMP or kd-tree work on two cores: docs/fast-paths.md)."""
    return np.einsum("...i,...i->...", a, b)


def scaled_norm(a: np.ndarray) -> np.ndarray:
    """‖a‖ over the last axis, neither overflowing nor underflowing from 1e-300 to 1e300 (√(a·a) is 0 below
    ~1e-154 and inf above ~1e154): √(a·a) where a·a lies in [1e-290, 1e290] (where it is as accurate), and the
    rows outside — tiny, huge, zero or not finite — scaled by their largest |component| first."""
    n2 = dot(a, a)
    rescale = ~((n2 >= 1e-290) & (n2 <= 1e290))
    if not np.any(rescale):
        return np.sqrt(n2)
    out = np.sqrt(np.atleast_1d(n2))
    rows = np.atleast_2d(a)[np.atleast_1d(rescale)]
    s = np.max(np.abs(rows), axis=-1)
    scaled = rows / np.where(s > 0, s, 1.0)[..., None]
    out[np.atleast_1d(rescale)] = s * np.sqrt(dot(scaled, scaled))
    return out.reshape(np.shape(n2))


def extents(V: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(lo, hi): the smallest and largest value of each coordinate of points ``(n, d)``, one column at a time
    (``V.min(axis=0)`` on an ``(n, 3)`` array reduces three values per step, many times slower than a column at a
    time: docs/fast-paths.md)."""
    columns = V.T
    return np.array([c.min() for c in columns]), np.array([c.max() for c in columns])


def bounding_box(V: np.ndarray) -> tuple[np.ndarray, float]:
    """(c, s): the centre of the bounding box of points ``(n, d)`` and its largest extent; (0, 1.0) where the
    extent is 0 or not finite (every point the same: nothing to scale by)."""
    if not len(V):
        return np.zeros(V.shape[1:]), 1.0
    lo, hi = extents(V)
    s = float(np.max(hi - lo))
    if not 0 < s < np.inf:
        return np.zeros(V.shape[1:]), 1.0
    return 0.5 * hi + 0.5 * lo, s


def unit_size(V: np.ndarray) -> tuple[np.ndarray, float]:
    """(U, s): points ``(n, d)`` moved and scaled to U = (V − c)/s (:func:`bounding_box`), so that geometry
    computed on U neither underflows nor overflows (V from 1e-300 to 1e300); (V, 1.0) where there is nothing to
    scale by."""
    c, s = bounding_box(V)
    return ((V - c) / s, s) if s != 1.0 or np.any(c) else (V, 1.0)


def cross(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """a × b for (..., 3) arrays, component by component (right-handed)."""
    out = np.empty(np.broadcast_shapes(a.shape, b.shape), dtype=np.result_type(a, b))
    a0, a1, a2 = a[..., 0], a[..., 1], a[..., 2]
    b0, b1, b2 = b[..., 0], b[..., 1], b[..., 2]
    np.subtract(a1 * b2, a2 * b1, out=out[..., 0])
    np.subtract(a2 * b0, a0 * b2, out=out[..., 1])
    np.subtract(a0 * b1, a1 * b0, out=out[..., 2])
    return out
