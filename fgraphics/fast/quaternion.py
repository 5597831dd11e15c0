"""drjit fast paths of :mod:`fgraphics.quaternion`: batched Hamilton product and rotation of vectors.

Same signatures as the reference plus ``precision`` ("float64", the default, or "float32"). The kernels evaluate
the reference's formulas on structure-of-arrays drjit types and, in the same pass, the input checks (finite
values, unit norms); when a check fails, the reference's own validation runs to raise its exact ``ValueError``.
Agreement with the reference: rounding only in float64; in float32 a relative error ~1e-6 (a few float32
operations, ε = 6e-8).
"""

from __future__ import annotations

import numpy as np

from .. import _validate as v
from .. import quaternion as reference
from . import Batch, falls_back_to

__all__ = ["multiply", "rotate", "exp", "log"]


@falls_back_to(reference.multiply)
def multiply(p, q, *, precision: str = "float64") -> np.ndarray:
    """Fast :func:`fgraphics.quaternion.multiply` (Notes: Definition 3.3.1)."""
    import drjit as dr

    batch = Batch(precision, np.asarray(p), np.asarray(q))
    p0, p1, p2, p3 = batch.columns(p, "p", 4)
    q0, q1, q2, q3 = batch.columns(q, "q", 4)
    ok = dr.isfinite(p0 + p1 + p2 + p3 + q0 + q1 + q2 + q3)
    out = batch.result([
        p0 * q0 - p1 * q1 - p2 * q2 - p3 * q3,
        p0 * q1 + q0 * p1 + p2 * q3 - p3 * q2,
        p0 * q2 + q0 * p2 + p3 * q1 - p1 * q3,
        p0 * q3 + q0 * p3 + p1 * q2 - p2 * q1,
    ], ok)
    return reference.multiply(p, q) if out is None else out  # the reference raises the precise error


@falls_back_to(reference.rotate)
def rotate(q, vector, *, normalize: bool = False, precision: str = "float64") -> np.ndarray:
    """Fast :func:`fgraphics.quaternion.rotate` (Notes: Definition 3.3.5): v + q0 t + **q** × t, t = 2 **q** × v."""
    import drjit as dr

    batch = Batch(precision, np.asarray(q), np.asarray(vector))
    w, x, y, z = batch.columns(q, "q", 4)
    a, b, c = batch.columns(vector, "vector", 3)
    if precision == "float32":
        # |q| − 1 within 1e-9 cannot be judged in float32: validate the float64 input as the reference does
        reference.checked_unit(q, "q", normalize)
        v.vectors(vector, "vector", 3)
    n = dr.sqrt(w * w + x * x + y * y + z * z)
    ok = dr.isfinite(n + a + b + c) & (n > 0)
    if normalize:
        w, x, y, z = w / n, x / n, y / n, z / n
    elif precision == "float64":
        ok &= dr.abs(n - 1) <= reference.UNIT_ATOL
    tx, ty, tz = 2 * (y * c - z * b), 2 * (z * a - x * c), 2 * (x * b - y * a)
    out = batch.result([a + w * tx + (y * tz - z * ty), b + w * ty + (z * tx - x * tz),
                        c + w * tz + (x * ty - y * tx)], ok)
    return reference.rotate(q, vector, normalize=normalize) if out is None else out


@falls_back_to(reference.exp)
def exp(q, *, precision: str = "float64") -> np.ndarray:
    """Fast :func:`fgraphics.quaternion.exp` (Notes: Definition 3.3.6, Theorem 3.3.2), with the same series
    sin θ/θ = 1 − θ²/6 below θ = 1e-4."""
    import drjit as dr

    batch = Batch(precision, np.asarray(q))
    w, x, y, z = batch.columns(q, "q", 4)
    theta = dr.sqrt(x * x + y * y + z * z)
    sinc = dr.select(theta < reference.SERIES_BELOW, 1 - theta * theta / 6, dr.sin(theta) / theta)
    scale = dr.exp(w)
    out = [scale * dr.cos(theta), scale * sinc * x, scale * sinc * y, scale * sinc * z]
    ok = dr.isfinite(out[0] + out[1] + out[2] + out[3])
    result = batch.result(out, ok)
    return reference.exp(q) if result is None else result


@falls_back_to(reference.log)
def log(q, *, precision: str = "float64") -> np.ndarray:
    """Fast :func:`fgraphics.quaternion.log` (Notes: §3.3.3): ln|q| + **q** atan2(‖**q**‖, q0)/‖**q**‖, with the
    reference's series near the identity; zero and negative real q get the reference's ``ValueError``."""
    import drjit as dr

    batch = Batch(precision, np.asarray(q))
    w, x, y, z = batch.columns(q, "q", 4)
    n = dr.sqrt(x * x + y * y + z * z)
    modulus = dr.sqrt(w * w + n * n)
    small = (n <= reference.SERIES_BELOW * modulus) & (w > 0)
    ratio = dr.select(small, (1 - (n / w) * (n / w) / 3) / w, dr.atan2(n, w) / n)
    ok = dr.isfinite(modulus) & (modulus > 0) & ((n > 0) | (w > 0))
    near = dr.abs(modulus - 1) < 0.5  # ln|q| = ½ log1p((q0 − 1)(q0 + 1) + ‖**q**‖²) there, as the reference
    excess = (w - 1) * (w + 1) + x * x + y * y + z * z
    u = 1 + excess  # log1p(e) = log(u) e/(u − 1), u = fl(1 + e) (Goldberg's trick: drjit has no log1p)
    log1p = dr.select(u == 1, excess, dr.log(u) * excess / (u - 1))
    log_modulus = dr.select(near, 0.5 * log1p, dr.log(modulus))
    result = batch.result([log_modulus, ratio * x, ratio * y, ratio * z], ok)
    return reference.log(q) if result is None else result
