"""drjit fast path of :func:`fgraphics.surfaces.principal_curvatures` for large batches of surface points.

The reference solves the symmetric 2 × 2 eigenproblem C⁻¹LC⁻ᵀ with LAPACK; the kernel uses the closed form of the
same eigen-pairs: with S = g⁻¹L, H = ½ tr S, ((κ1 − κ2)/2)² = ((S₁₁ − S₂₂)/2)² + S₁₂S₂₁ (no H² − K cancellation),
κ1,2 = H ± that root, and the eigenvector of κ from the better-conditioned row of (L − κ g) x = 0. Same checks as
the reference (shapes, finiteness, singular charts in numpy; umbilics from the kernel's κ1 − κ2), same signs
(e1·ψ_u > 0, e2 = N̂ × e1). Agreement: rounding, amplified by 1/(κ1 − κ2) in the directions.
"""

from __future__ import annotations

import importlib

import numpy as np

from .. import _validate as v
from .. import surfaces as reference
from . import Batch, backend, falls_back_to

__all__ = ["principal_curvatures"]


@falls_back_to(reference.principal_curvatures)
def principal_curvatures(psi_u, psi_v, psi_uu, psi_uv, psi_vv, *, umbilic="raise", precision: str = "float64"):
    """Fast :func:`fgraphics.surfaces.principal_curvatures` (Notes: Definition 1.4.2)."""
    import drjit as dr

    if umbilic not in ("raise", "nan"):
        raise ValueError(f"umbilic: expected 'raise' or 'nan', got {umbilic!r}")
    a, b, _, (uu, uv, vv) = reference.checked_second_order(psi_u, psi_v, psi_uu, psi_uv, psi_vv)
    Vector = importlib.import_module(f"drjit.{backend().name}").Array3f64 if precision == "float64" else \
        importlib.import_module(f"drjit.{backend().name}").Array3f
    batch = Batch(precision, a, b, uu, uv, vv)
    pu, pv, puu, puv, pvv = (Vector(*batch.columns(x, name, 3)) for x, name in
                             ((a, "psi_u"), (b, "psi_v"), (uu, "psi_uu"), (uv, "psi_uv"), (vv, "psi_vv")))
    n = dr.cross(pu, pv)
    N = n / dr.norm(n)
    E, F, G = dr.dot(pu, pu), dr.dot(pu, pv), dr.dot(pv, pv)
    e, f, g = dr.dot(N, puu), dr.dot(N, puv), dr.dot(N, pvv)
    det = E * G - F * F
    H = (e * G - 2 * f * F + g * E) / (2 * det)
    half_gap = dr.sqrt(dr.maximum(((G * e - E * g) / (2 * det)) ** 2 + (G * f - F * g) * (E * f - F * e) / (det * det),
                                  0))
    k1, k2 = H + half_gap, H - half_gap
    # (L − κ1 g) x = 0: x ⟂ the larger row of L − κ1 g
    r1a, r1b = e - k1 * E, f - k1 * F
    r2a, r2b = f - k1 * F, g - k1 * G
    first = r1a * r1a + r1b * r1b >= r2a * r2a + r2b * r2b
    x1 = dr.select(first, r1b, r2b)
    x2 = dr.select(first, -r1a, -r2a)
    d = pu * x1 + pv * x2
    e1 = d / dr.norm(d)
    s = dr.dot(e1, pu)
    s = dr.select(dr.abs(s) > 1e-12 * dr.norm(pu), s, dr.dot(e1, pv))
    e1 = dr.select(s < 0, -e1, e1)
    e2 = dr.cross(N, e1)
    out = batch.results([k1, k2, [e1.x, e1.y, e1.z], [e2.x, e2.y, e2.z]])
    kappa1, kappa2, d1, d2 = out
    is_umbilic = kappa1 - kappa2 <= reference.UMBILIC_RTOL * np.maximum(1.0, np.maximum(abs(kappa1), abs(kappa2)))
    if umbilic == "raise":
        v.nonzero_where(~is_umbilic, "umbilic point (κ1 = κ2): every tangent direction is principal")
    else:
        d1 = np.where(is_umbilic[..., None], np.nan, d1)
        d2 = np.where(is_umbilic[..., None], np.nan, d2)
    return reference.PrincipalCurvatures(kappa1, kappa2, d1, d2)
