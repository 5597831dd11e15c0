"""Small batched vector helpers on the last axis (faster than ``np.cross`` for ``(..., 3)`` arrays)."""

from __future__ import annotations

import numpy as np


def dot(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """a · b over the last axis, broadcast on the leading axes."""
    return np.einsum("...i,...i->...", a, b)


def scaled_norm(a: np.ndarray) -> np.ndarray:
    """‖a‖ over the last axis, scaled by the largest |component| first, so that it neither overflows nor
    underflows from 1e-300 to 1e300 (√(a·a) is 0 below ~1e-154 and inf above ~1e154)."""
    s = np.max(np.abs(a), axis=-1)
    scaled = a / np.where(s > 0, s, 1.0)[..., None]
    return s * np.sqrt(dot(scaled, scaled))


def cross(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """a × b for (..., 3) arrays, component by component (right-handed)."""
    out = np.empty(np.broadcast_shapes(a.shape, b.shape), dtype=np.result_type(a, b))
    a0, a1, a2 = a[..., 0], a[..., 1], a[..., 2]
    b0, b1, b2 = b[..., 0], b[..., 1], b[..., 2]
    np.subtract(a1 * b2, a2 * b1, out=out[..., 0])
    np.subtract(a2 * b0, a0 * b2, out=out[..., 1])
    np.subtract(a0 * b1, a1 * b0, out=out[..., 2])
    return out
