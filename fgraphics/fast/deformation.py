"""drjit fast path of 3-D mean value coordinates (§3.1): one kernel over every (point, face) pair computes Ju,
Schaefer and Warren's three corner weights and scatter-adds them into the points' rows, float64.

The cage is checked by the reference (:func:`fgraphics.deformation.check_cage`); points at a vertex or on a face
— the limits, rare — are handed to the reference, which owns those formulas. Agreement: rounding (the same closed
forms, summed in another order).
"""

from __future__ import annotations

import importlib

import numpy as np

from .. import _validate as v
from .. import deformation as reference
from . import backend, falls_back_to

__all__ = ["mean_value_coordinates_3d"]

#: (point, face) pairs per kernel launch: the weights of a block of points stay near 64 MB for a 1k-vertex cage
PAIRS_PER_LAUNCH = 8_000_000


def _block(m, V, F, X, eps, n_vertices):
    """Raw weights (c, n) and the points that lie on a face, for one block of points."""
    import drjit as dr

    n_faces = len(F)
    vertices = m.Float64(np.ascontiguousarray(V).reshape(-1))
    faces = m.UInt32(np.ascontiguousarray(F, dtype=np.uint32).reshape(-1))
    points = m.Float64(np.ascontiguousarray(X).reshape(-1))
    pair = dr.arange(m.UInt32, len(X) * n_faces)
    point = pair // n_faces
    face = pair - point * n_faces
    x = m.Array3f64(*(dr.gather(m.Float64, points, 3 * point + k) for k in range(3)))
    corner = [dr.gather(m.UInt32, faces, 3 * face + i) for i in range(3)]
    p = [m.Array3f64(*(dr.gather(m.Float64, vertices, 3 * j + k) for k in range(3))) for j in corner]
    d = [dr.norm(q - x) for q in p]
    u = [(q - x) / r for q, r in zip(p, d)]
    theta = [2 * dr.asin(dr.minimum(dr.norm(u[(i + 1) % 3] - u[(i + 2) % 3]) / 2, 1.0)) for i in range(3)]
    h = (theta[0] + theta[1] + theta[2]) / 2
    on_face = np.pi - h < eps
    sin_t = [dr.sin(t) for t in theta]
    c = [2 * dr.sin(h) * dr.sin(h - theta[i]) / (sin_t[(i + 1) % 3] * sin_t[(i + 2) % 3]) - 1 for i in range(3)]
    sign = dr.sign(dr.dot(u[0], dr.cross(u[1], u[2])))
    s = [sign * dr.sqrt(dr.maximum(1 - ci * ci, 0.0)) for ci in c]
    skip = on_face
    for i in range(3):
        skip |= (dr.abs(s[i]) <= eps) | ~dr.isfinite(c[i])  # x in the face's plane: the face is skipped
    W = dr.zeros(m.Float64, len(X) * n_vertices)
    for i in range(3):
        nxt, prv = (i + 1) % 3, (i + 2) % 3
        w = (theta[i] - c[nxt] * theta[prv] - c[prv] * theta[nxt]) / (d[i] * sin_t[nxt] * s[prv])
        dr.scatter_reduce(dr.ReduceOp.Add, W, dr.select(skip, 0.0, w), point * n_vertices + corner[i])
    flagged = dr.zeros(m.UInt32, len(X))
    dr.scatter_reduce(dr.ReduceOp.Max, flagged, dr.select(on_face, m.UInt32(1), m.UInt32(0)), point)
    return np.asarray(W, dtype=np.float64).reshape(len(X), n_vertices), np.asarray(flagged).astype(bool)


@falls_back_to(reference.mean_value_coordinates_3d)
def mean_value_coordinates_3d(V, F, points, *, atol: float = 1e-12):
    """Fast :func:`fgraphics.deformation.mean_value_coordinates_3d` (Notes: §3.1): the per-pair weights in drjit."""
    V, F = reference.check_cage(V, F)
    X = v.vectors(points, "points", 3)
    flat = X.reshape(-1, 3)
    m = importlib.import_module(f"drjit.{backend().name}")
    eps_length, eps = reference.mvc_tolerances(V, atol)
    chunk = max(1, min(PAIRS_PER_LAUNCH // len(F), PAIRS_PER_LAUNCH // 8 // len(V)))
    blocks = []
    for start in range(0, len(flat), chunk):
        block = flat[start:start + chunk]
        W, on_face = _block(m, V, F, block, eps, len(V))
        distance = np.linalg.norm(V[None, :, :] - block[:, None, :], axis=-1)
        limits = on_face | np.any(distance <= eps_length, axis=1)
        if limits.any():  # on the cage: the reference's limits
            W[limits] = reference.mean_value_coordinates_3d(V, F, block[limits], atol=atol)
        blocks.append(W)
    W = np.concatenate(blocks) if blocks else np.zeros((0, len(V)))
    return reference.normalized_coordinates(W, X.shape[:-1])
