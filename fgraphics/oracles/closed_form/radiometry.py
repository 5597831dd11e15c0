"""Closed forms for §4.1–§4.2: Lambert's (1760) irradiance from a uniformly bright planar polygon, written here edge
by edge for the checks of §4.1.3 and the emitter/MIS estimators of §4.2.1 (the reference's ``polygon_irradiance``
is not used); a point source seen through a small patch; ambient occlusion of a cap; the band integral of a
linear spectral density."""

from __future__ import annotations

import math

import numpy as np


def lambert_polygon_irradiance(radiance: float, corners, x, n) -> float:
    """H(x) = (L/2) |Σₖ Θₖ n̂·Γ̂ₖ| for a polygon wholly above x's horizon: for each edge (vₖ, vₖ₊₁), Θₖ is the angle
    it subtends at x and Γ̂ₖ the unit normal of the plane through x and the edge."""
    x = np.asarray(x, dtype=np.float64)
    n = np.asarray(n, dtype=np.float64)
    corners = [np.asarray(c, dtype=np.float64) - x for c in corners]
    total = 0.0
    for k, a in enumerate(corners):
        b = corners[(k + 1) % len(corners)]
        a_hat, b_hat = a / math.sqrt(a @ a), b / math.sqrt(b @ b)
        theta = math.acos(max(-1.0, min(1.0, float(a_hat @ b_hat))))
        gamma = np.cross(a_hat, b_hat)
        total += theta * float(n @ gamma) / math.sqrt(gamma @ gamma)
    return 0.5 * float(radiance) * abs(total)


def area_form_parallelogram(case) -> float:
    """Lambert's irradiance of the case's parallelogram light (corner, e1, e2) at x with normal n."""
    c, a, b = case.inputs["corner"], case.inputs["e1"], case.inputs["e2"]
    polygon = np.array([c, c + b, c + a + b, c + a])  # counter-clockwise seen from below
    return lambert_polygon_irradiance(case.inputs["radiance"], polygon, case.inputs["x"], case.inputs["n"])


def point_source_small_patch(case) -> float:
    """I·Ω(patch)/A(patch) for a 1e-4·d square patch tilted by θ: the flux density through it (→ I cos θ / d²)."""
    i = case.inputs
    d, c = float(i["distance"]), float(i["cos_theta"])
    s = 1e-4 * d
    normal = np.array([np.sqrt(1 - c * c), 0.0, c])
    e1 = np.cross(normal, [0.0, 1.0, 0.0])
    e1 /= np.linalg.norm(e1)
    e2 = np.cross(normal, e1)
    centre = np.array([0.0, 0.0, d])
    corners = [centre + s / 2 * (a * e1 + b * e2) for a, b in ((-1, -1), (1, -1), (1, 1), (-1, 1))]

    def triangle_solid_angle(a, b, cc):
        a, b, cc = (x / np.linalg.norm(x) for x in (a, b, cc))
        return 2 * np.arctan2(abs(a @ np.cross(b, cc)), 1 + a @ b + b @ cc + cc @ a)

    omega = triangle_solid_angle(*corners[:3]) + triangle_solid_angle(corners[0], corners[2], corners[3])
    return float(i["intensity"]) * omega / s**2


def ambient_occlusion(case) -> float:
    """A for an opening beyond θ > α (the cosine-weighted measure of the cap θ > α: cos²α), or 1/2 for a half
    space occluded (α < 0 in the cases)."""
    alpha = case.inputs["alpha"]
    return 0.5 if alpha < 0 else np.cos(alpha) ** 2


def linear_spectrum_band(case) -> float:
    """Q[λ₀, λ₁] = ∫ (a + bλ) dλ = a(λ₁ − λ₀) + b(λ₁² − λ₀²)/2 over the case's sampled band (a, b in ``case.data``)."""
    lam = np.asarray(case.inputs["wavelengths"], dtype=np.float64)
    lo, hi = lam[0], lam[-1]
    return case.data["a"] * (hi - lo) + case.data["b"] * (hi * hi - lo * lo) / 2
