"""Closed forms for the estimators and the renderer of §4.2, from the parameters each case carries in ``case.data``
(its albedo, sky, light or scene arrays), written without fgraphics's estimators:

- a diffuse f_r = ρ/π under a sky L_f(ω): L_r = (ρ/π) ∫ L_f cos θ dω, which is ρ for L_f = 1 (∫ cos θ dω = π) and
  ρ (1 + 2/3) for L_f = 1 + cos θ (∫ cos² θ dω = 2π/3);
- the notes' lobe seen from the normal under a unit sky: L_r = ρ ∫ cos^(n+1) θ dω = 2πρ/(n + 2);
- a diffuse ρ under a parallelogram light of radiance L_e: L_r = (ρ/π) H with Lambert's polygon irradiance H;
- the glowing box (every wall emits L_e and reflects ρ): L = L_e Σ_{j < M} ρʲ in every direction at depth M.
"""

from __future__ import annotations

import numpy as np

from ...rendering.integrators import Image
from .radiometry import lambert_polygon_irradiance

#: linear sRGB → CIE XYZ row sums (Mitsuba's srgb_to_xyz): the XYZ of a grey radiance L is L times these
GREY_XYZ = np.array([0.950456, 1.0, 1.088754])
# (1/π) ∫ L_f cos θ dω over the hemisphere: ∫ cos²θ dω = 2π/3; the odd terms ω_x, ω_y integrate to 0
_SKY_INTEGRAL = {"constant": 1.0, "1 + cos θ": 1.0 + 2.0 / 3.0, "1 + (ω_x + ω_y)/2": 1.0}


def diffuse_under_sky(case) -> float:
    """L_r = (ρ/π) ∫ L_f(ω) cos θ dω for ``case.data`` = {"rho": ρ, "sky": "constant", "1 + cos θ" or
    "1 + (ω_x + ω_y)/2"}."""
    return case.data["rho"] * _SKY_INTEGRAL[case.data["sky"]]


def lobe_from_the_normal(case) -> float:
    """L_r = 2πρ/(n + 2): the lobe ρ (R(ω_i)·ω_r)ⁿ seen from ω_r = n̂ under a unit sky (ρ in ``case.data``, n the
    case's ``exponent``)."""
    return 2.0 * np.pi * case.data["rho"] / (case.inputs["exponent"] + 2.0)


def diffuse_under_parallelogram(case) -> float:
    """(ρ/π) × Lambert's irradiance at the origin (n̂ = z) of the parallelogram light (corner, e1, e2) of radiance
    L_e in ``case.data``, its vertices ordered counter-clockwise as seen from the origin."""
    d = case.data
    c, a, b = (np.asarray(d[k], dtype=np.float64) for k in ("corner", "e1", "e2"))
    corners = np.array([c, c + b, c + a + b, c + a])
    if np.cross(a, b) @ c < 0:
        corners = corners[::-1]
    return d["rho"] / np.pi * lambert_polygon_irradiance(d["L_e"], corners, np.zeros(3), np.array([0.0, 0, 1]))


def glowing_box(case) -> Image:
    """L_e Σ_{j < M} ρʲ at every pixel, grey, in XYZ (M = ``max_depth``; direct lighting sees two terms: L_e and one
    reflection of it), known exactly (variance 0). ρ and L_e are the box's reflectance and emission in the case's
    scene arrays (``case.data``)."""
    i, d = case.inputs, case.data
    (rho,), (L_e,) = (np.unique(np.asarray(d[k], dtype=np.float64)) for k in ("reflectance", "emission"))
    L = L_e * sum(rho**j for j in range(i["max_depth"] if i["integrator"] != "direct" else 2))
    n = int(d["resolution"])
    return Image(np.broadcast_to(L * GREY_XYZ, (n, n, 3)).copy(), np.zeros((n, n, 3)), 0)
