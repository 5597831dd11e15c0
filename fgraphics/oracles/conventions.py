"""Convention adapters and case readers shared by the oracles of several libraries."""

from __future__ import annotations

import numpy as np


def sign_as_half_angle(q: np.ndarray, axis: np.ndarray, angle: np.ndarray) -> np.ndarray:
    """The one of ±q that equals cos(θ/2) + û sin(θ/2): libraries return either (q ≡ −q as rotations)."""
    u = axis / np.linalg.norm(axis, axis=-1, keepdims=True)
    flip = (q[..., 0] * np.cos(0.5 * angle) < 0) | (
        (q[..., 0] == 0) & (np.sum(q[..., 1:] * u, -1) * np.sin(0.5 * angle) < 0))
    return np.where(flip[..., None], -q, q)


def same_hemisphere_as(r1, r2):
    r1, r2 = (np.asarray(x, dtype=np.float64) for x in (r1, r2))
    return np.where((np.sum(r1[..., :4] * r2[..., :4], -1) < 0)[..., None], -r2, r2)


def mesh_arrays(case):
    return np.asarray(case.inputs["V"], dtype=np.float64), np.asarray(case.inputs["F"], dtype=np.int64)


def point_weights(case):
    p = np.asarray(case.inputs["p"], dtype=np.float64)
    w = case.inputs.get("w")
    return np.ones(len(p)) if w is None else np.asarray(w, dtype=np.float64)


def centred_points(case):
    p, q = (np.asarray(case.inputs[k], dtype=np.float64) for k in ("p", "q"))
    w = point_weights(case)
    p_bar, q_bar = w @ p / w.sum(), w @ q / w.sum()
    return p - p_bar, q - q_bar, w, p_bar, q_bar


def lattice_coordinates(i):
    """(s, t, u) of the case's points in its lattice box, by least squares in numpy, and the lattice."""
    o = np.asarray(i["origin"], dtype=np.float64)
    M = np.stack([np.asarray(i[k], dtype=np.float64) for k in ("S", "T", "U")], -1)
    X = np.atleast_2d(np.asarray(i["points"], dtype=np.float64))
    return np.linalg.lstsq(M, (X - o).T, rcond=None)[0].T, np.asarray(i["lattice"], dtype=np.float64)
