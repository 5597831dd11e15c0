"""Convention adapters shared by the oracles."""

from __future__ import annotations

import numpy as np


def sign_as_half_angle(q: np.ndarray, axis: np.ndarray, angle: np.ndarray) -> np.ndarray:
    """The one of ±q that equals cos(θ/2) + û sin(θ/2): libraries return either (q ≡ −q as rotations)."""
    u = axis / np.linalg.norm(axis, axis=-1, keepdims=True)
    flip = (q[..., 0] * np.cos(0.5 * angle) < 0) | (
        (q[..., 0] == 0) & (np.sum(q[..., 1:] * u, -1) * np.sin(0.5 * angle) < 0))
    return np.where(flip[..., None], -q, q)
