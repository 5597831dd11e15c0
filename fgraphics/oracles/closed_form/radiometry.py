"""Lambert's (1760) irradiance from a uniformly bright planar polygon, written here edge by edge for the checks
of §4.1.3 and the emitter/MIS estimators of §4.2.1 (the reference's ``polygon_irradiance`` is not used)."""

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
