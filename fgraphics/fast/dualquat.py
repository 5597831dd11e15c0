"""drjit fast path of :func:`fgraphics.dualquat.transform`: L_σ(v) = L_r(v) + t for batches of points.

Same checks as the reference (shapes in numpy; finite values, |p| = 1 and p·q = 0 in the kernel in float64, the
float64 input in numpy for float32), same formula: t = 2 q r* and v + r0 u + **r** × u, u = 2 **r** × v, plus t.
"""

from __future__ import annotations

import numpy as np

from .. import _validate as v
from .. import dualquat as reference
from . import Batch, falls_back_to

__all__ = ["transform"]


@falls_back_to(reference.transform)
def transform(sigma, points, *, normalize: bool = False, precision: str = "float64") -> np.ndarray:
    """Fast :func:`fgraphics.dualquat.transform` (Notes: Definition 3.4.8, Theorem 3.4.1)."""
    if normalize:  # the dual-number normalisation stays in numpy
        return reference.transform(sigma, points, normalize=True)
    import drjit as dr

    batch = Batch(precision, np.asarray(sigma), np.asarray(points))
    w, x, y, z, qw, qx, qy, qz = batch.columns(sigma, "sigma", 8)
    a, b, c = batch.columns(points, "points", 3)
    if precision == "float32":
        reference._unit(sigma)  # the 1e-9 unit test needs the float64 input
        v.vectors(points, "points", 3)
    n2 = w * w + x * x + y * y + z * z
    ok = dr.isfinite(n2 + qw + qx + qy + qz + a + b + c)
    if precision == "float64":
        ok &= (dr.abs(dr.sqrt(n2) - 1) <= reference.UNIT_ATOL) & (
            dr.abs(w * qw + x * qx + y * qy + z * qz) <= reference.UNIT_ATOL)
    # t = 2 q r* (vector part): 2(−qw r + w q_vec − q_vec × r_vec)
    tx = 2 * (-qw * x + w * qx - (qy * z - qz * y))
    ty = 2 * (-qw * y + w * qy - (qz * x - qx * z))
    tz = 2 * (-qw * z + w * qz - (qx * y - qy * x))
    ux, uy, uz = 2 * (y * c - z * b), 2 * (z * a - x * c), 2 * (x * b - y * a)
    out = batch.result([a + w * ux + (y * uz - z * uy) + tx, b + w * uy + (z * ux - x * uz) + ty,
                        c + w * uz + (x * uy - y * ux) + tz], ok)
    return reference.transform(sigma, points) if out is None else out
