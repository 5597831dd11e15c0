"""drjit fast path of :func:`fgraphics.dualquat.transform`: L_σ(v) = L_r(v) + t for batches of points.

Same checks as the reference (shapes in numpy; finite values, |p| = 1 and p·q = 0 in the kernel in float64, the
float64 input in numpy for float32), same formula: t = 2 q r* and v + r0 u + **r** × u, u = 2 **r** × v, plus t.
"""

from __future__ import annotations

import numpy as np

from .. import _validate as v
from .. import dualquat as reference
from . import Batch, falls_back_to

__all__ = ["transform", "exp", "log"]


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
        reference.checked_unit(sigma)  # the 1e-9 unit test needs the float64 input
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


@falls_back_to(reference.exp)
def exp(sigma, *, precision: str = "float64") -> np.ndarray:
    """Fast :func:`fgraphics.dualquat.exp` (Notes: Definition 3.4.10, Theorem 3.4.4), with the reference's series
    (x = ‖**p**‖²)."""
    import drjit as dr

    batch = Batch(precision, np.asarray(sigma))
    sa, p1, p2, p3, sb, q1, q2, q3 = batch.columns(sigma, "sigma", 8)
    x = p1 * p1 + p2 * p2 + p3 * p3
    dx = 2 * (p1 * q1 + p2 * q2 + p3 * q3)
    theta = dr.sqrt(x)
    small = theta < 1e-4
    C = dr.cos(theta)
    S = dr.select(small, 1 - x / 6 + x * x / 120, dr.sin(theta) / theta)
    dC = dr.select(small, -0.5 + x / 24, -dr.sin(theta) / (2 * theta))
    dS = dr.select(theta < 0.1, -1 / 6 + x / 60 - x * x / 1680 + x * x * x / 90720, (dr.cos(theta) - S) / (2 * x))
    real = [C, p1 * S, p2 * S, p3 * S]
    dual = [dC * dx, q1 * S + p1 * dS * dx, q2 * S + p2 * dS * dx, q3 * S + p3 * dS * dx]
    es = dr.exp(sa)
    out = [es * r for r in real] + [es * (d + sb * r) for d, r in zip(dual, real)]
    ok = dr.isfinite(es)
    result = batch.result(out, ok)
    return reference.exp(sigma) if result is None else result


@falls_back_to(reference.log)
def log(sigma, *, precision: str = "float64") -> np.ndarray:
    """Fast :func:`fgraphics.dualquat.log` (Notes: §3.4.5): real part ln r = (θ/2)û, dual part
    w = ¼ t × ω + ¼ θcot(θ/2) t + (½ − ¼ θcot(θ/2))(t·ω)ω/θ², with the reference's series near θ = 0."""
    import drjit as dr

    if precision == "float32":
        reference.checked_unit(sigma)  # the 1e-9 unit test needs the float64 input
    batch = Batch(precision, np.asarray(sigma))
    w, x, y, z, qw, qx, qy, qz = batch.columns(sigma, "sigma", 8)
    n2 = w * w + x * x + y * y + z * z
    ok = dr.isfinite(n2 + qw + qx + qy + qz)
    if precision == "float64":
        ok &= (dr.abs(dr.sqrt(n2) - 1) <= reference.UNIT_ATOL) & (
            dr.abs(w * qw + x * qx + y * qy + z * qz) <= reference.UNIT_ATOL)
    n = dr.sqrt(x * x + y * y + z * z)
    ok &= (n > 0) | (w > 0)  # r = −1: no principal logarithm
    small = (n <= 1e-4) & (w > 0)
    ratio = dr.select(small, (1 - (n / w) * (n / w) / 3) / w, dr.atan2(n, w) / n)  # (θ/2)/‖r‖
    ox, oy, oz = 2 * ratio * x, 2 * ratio * y, 2 * ratio * z  # ω = θû
    theta = dr.sqrt(ox * ox + oy * oy + oz * oz)
    # t = 2 q r* (vector part)
    tx = 2 * (-qw * x + w * qx - (qy * z - qz * y))
    ty = 2 * (-qw * y + w * qy - (qz * x - qx * z))
    tz = 2 * (-qw * z + w * qz - (qx * y - qy * x))
    k = dr.select(theta < 1e-4, 2 - theta * theta / 6, theta / dr.tan(0.5 * theta))  # θ cot(θ/2)
    t2 = theta * theta
    c = dr.select(theta < 0.1, 1 / 24 + t2 / 1440 + t2 * t2 / 60480 + t2 * t2 * t2 / 2419200, (0.5 - 0.25 * k) / t2)
    td = tx * ox + ty * oy + tz * oz
    wx = 0.25 * (ty * oz - tz * oy) + 0.25 * k * tx + c * td * ox
    wy = 0.25 * (tz * ox - tx * oz) + 0.25 * k * ty + c * td * oy
    wz = 0.25 * (tx * oy - ty * ox) + 0.25 * k * tz + c * td * oz
    zero = dr.zeros(batch.Float, batch.n)
    result = batch.result([zero, 0.5 * ox, 0.5 * oy, 0.5 * oz, zero, wx, wy, wz], ok)
    return reference.log(sigma) if result is None else result
