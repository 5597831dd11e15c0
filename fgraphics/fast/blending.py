"""drjit fast paths of :mod:`fgraphics.blending`: slerp of batches of pairs and dual quaternion skinning.

Validation is the reference's (unit keys, τ range, convex weights) before the kernels run; the kernels evaluate
the reference's formulas: slerp's sin form with the same series below φ = 1e-6, and DQS as the pivot-aligned
weighted sum, the dual-number normalisation and L_σ(v) = L_r(v) + t.
"""

from __future__ import annotations

import numpy as np

from .. import _validate as v
from .. import blending as reference
from .. import dualquat
from .. import quaternion as quat
from . import Batch, falls_back_to

__all__ = ["slerp", "dual_quaternion_skinning"]


@falls_back_to(reference.slerp)
def slerp(r1, r2, tau, *, shortest: bool = True, extrapolate: bool = False, precision: str = "float64"):
    """Fast :func:`fgraphics.blending.slerp` (Notes: §3.5.2)."""
    import drjit as dr

    r1 = v.vectors(r1, "r1", 4, finite=False)
    r2 = v.vectors(r2, "r2", 4, finite=False)
    tau = np.asarray(tau, dtype=np.float64)
    if not shortest:  # the antipodal refusal is the reference's
        return reference.slerp(r1, r2, tau, shortest=False, extrapolate=extrapolate)
    batch = Batch(precision, r1, r2, tau[..., None])
    a = batch.columns(r1, "r1", 4)
    b = batch.columns(r2, "r2", 4)
    (t,) = batch.columns(tau[..., None], "tau", 1)
    # the reference's input checks, in the kernel: unit keys (|r|² within 2·UNIT_ATOL of 1), finite τ in [0, 1];
    # a failure reruns the reference, which raises its message
    norm_a = a[0] * a[0] + a[1] * a[1] + a[2] * a[2] + a[3] * a[3]
    norm_b = b[0] * b[0] + b[1] * b[1] + b[2] * b[2] + b[3] * b[3]
    valid = (dr.abs(norm_a - 1) <= 2 * quat.UNIT_ATOL) & (dr.abs(norm_b - 1) <= 2 * quat.UNIT_ATOL) & dr.isfinite(t)
    if not extrapolate:
        valid &= (t >= 0) & (t <= 1)
    c = a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3]
    sign = dr.select(c < 0, -1.0, 1.0)
    b = [sign * x for x in b]
    c = dr.minimum(dr.abs(c), 1.0)
    d = [x - c * y for x, y in zip(a, b)]
    s = dr.sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2] + d[3] * d[3])
    phi = dr.atan2(s, c)
    small = phi < 1e-6
    # s = sin φ; sin((1 − τ)φ) = sin φ cos τφ − cos φ sin τφ: one sincos instead of three sines
    sin_t, cos_t = dr.sincos(t * phi)
    wa = dr.select(small, (1 - t) * (1 + (1 - (1 - t) * (1 - t)) * phi * phi / 6), cos_t - c * sin_t / s)
    wb = dr.select(small, t * (1 + (1 - t * t) * phi * phi / 6), sin_t / s)
    out = [wa * x + wb * y for x, y in zip(a, b)]
    n = dr.sqrt(out[0] * out[0] + out[1] * out[1] + out[2] * out[2] + out[3] * out[3])
    result = batch.result([x / n for x in out], valid)
    return reference.slerp(r1, r2, tau, extrapolate=extrapolate) if result is None else result


@falls_back_to(reference.dual_quaternion_skinning)
def dual_quaternion_skinning(vertices, weights, sigmas, *, pivot="heaviest", precision: str = "float64"):
    """Fast :func:`fgraphics.blending.dual_quaternion_skinning` (Notes: §3.5.3): one kernel per call — the pivot
    (heaviest bone, first on ties, as numpy's argmax), the aligned blend, the dual-number normalisation and the
    motion of the vertex; the weights and vertices are checked in the kernel too, and any failure reruns the
    reference, which raises its own message (or handles the vanishing blend)."""
    import drjit as dr

    x = v.vectors(vertices, "vertices", 3, finite=False)
    S = dualquat.checked_unit(sigmas, "sigmas")
    if S.ndim != 2:
        raise ValueError(f"sigmas: expected shape (n, 8), got shape {S.shape}")
    w = v.vectors(weights, "weights", None, finite=False)
    if w.shape[-1] != S.shape[0] or w.shape[:-1] != x.shape[:-1]:
        return reference.dual_quaternion_skinning(x, w, S, pivot=pivot)  # the reference's shape messages
    if pivot != "heaviest":
        reference.pivot_index(w[..., :1, :], pivot)  # validates a fixed pivot index
    batch = Batch(precision, x, w)
    px = batch.columns(x, "vertices", 3)
    wc = batch.columns(w, "weights", w.shape[-1])
    # the bones as opaque scalars: kernel parameters, not constants baked into the program — so a new pose reuses
    # the compiled kernel (as literals every new pose cost a compilation: measured 48 ms a call against 2.4 ms)
    bones = [[dr.opaque(batch.Float, float(value)) for value in s] for s in S]
    m = len(S)
    # sgn(p_j·p_pivot) depends on the pair of bones only: an m × m table (row: the pivot) of the reference's signs,
    # gathered by each vertex's pivot index — instead of a 4-D dot and four selects per bone and vertex
    real = S[:, :4]
    signs = batch.Float(np.where(real @ real.T < 0, -1.0, 1.0).ravel())
    if pivot == "heaviest":
        best, pv = wc[0], dr.zeros(batch.index, batch.n)
        for j in range(1, m):
            better = wc[j] > best
            best, pv = dr.select(better, wc[j], best), dr.select(better, j, pv)
    else:
        pv = dr.full(batch.index, pivot, batch.n)
    total, lowest = dr.zeros(batch.Float, batch.n), wc[0]
    acc = [dr.zeros(batch.Float, batch.n) for _ in range(8)]
    for j, s in enumerate(bones):
        coeff = dr.gather(batch.Float, signs, pv * m + j) * wc[j]
        acc = [dr.fma(coeff, s[k], acc[k]) for k in range(8)]
        total, lowest = total + wc[j], dr.minimum(lowest, wc[j])
    # a NaN or infinite weight makes the total NaN or infinite, so |total − 1| ≤ atol also checks finiteness
    valid = dr.isfinite(px[0] + px[1] + px[2]) & (lowest >= 0) & (dr.abs(total - 1) <= reference.WEIGHT_ATOL)
    p, q = acc[:4], acc[4:]
    a = dr.sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2] + p[3] * p[3])
    b = (p[0] * q[0] + p[1] * q[1] + p[2] * q[2] + p[3] * q[3]) / a
    ok = a > 1e-12
    r = [pk / a for pk in p]
    d = [qk / a - b * pk / (a * a) for qk, pk in zip(q, p)]
    w0, r1, r2, r3 = r
    d0, d1, d2, d3 = d
    # t = 2 d r* (vector part), then v + r0 u + r × u with u = 2 r × v, plus t
    tx = 2 * (-d0 * r1 + w0 * d1 - (d2 * r3 - d3 * r2))
    ty = 2 * (-d0 * r2 + w0 * d2 - (d3 * r1 - d1 * r3))
    tz = 2 * (-d0 * r3 + w0 * d3 - (d1 * r2 - d2 * r1))
    vx, vy, vz = px
    ux, uy, uz = 2 * (r2 * vz - r3 * vy), 2 * (r3 * vx - r1 * vz), 2 * (r1 * vy - r2 * vx)
    out = batch.result([vx + w0 * ux + (r2 * uz - r3 * uy) + tx, vy + w0 * uy + (r3 * ux - r1 * uz) + ty,
                        vz + w0 * uz + (r1 * uy - r2 * ux) + tz], ok & valid)
    return reference.dual_quaternion_skinning(x, w, S, pivot=pivot) if out is None else out
