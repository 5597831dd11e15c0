"""Radiometry (§4.1.1, Defs 4.1.1–4.1.5): photon energy, spectral ↔ total quantities, and the configurations with
closed forms that relate flux, intensity, radiance, irradiance and radiosity.

Conventions: SI units (J, W, m, sr); wavelengths in metres; radiance L in W m⁻² sr⁻¹, irradiance H and radiosity E
in W m⁻² (the notes' letters: H is received, E is emitted), intensity I in W sr⁻¹. Emitters are Lambertian
(constant radiance) unless said otherwise. Spectral radiance is L_λ = ∂I_λ/(∂A cos θ) and spectral radiosity
∂E/∂λ (the notes' forms have slips: docs/errata.md, E4.1-2).
"""

from __future__ import annotations

import numpy as np

from .. import _validate as v
from .._linalg import scaled_norm

__all__ = ["photon_energy", "integrate_spectrum", "lambertian_radiosity",
           "point_source_irradiance", "disk_irradiance", "sphere_irradiance", "polygon_irradiance"]

#: Planck's constant h in J s and the speed of light c in m/s (exact SI values).
PLANCK = 6.62607015e-34
LIGHT_SPEED = 299_792_458.0


def photon_energy(wavelength) -> np.ndarray:
    """q = h f = h c / λ (J) for wavelengths λ in metres.

    Notes: §4.1.1 (the energy of a photon).

    Parameters
    ----------
    wavelength : float or (...) array
        λ > 0 in metres.

    Returns
    -------
    (...) array
        q in joules.

    Examples
    --------
    >>> # q = hc/λ at λ = 500 nm (h, c exact in SI)
    >>> float(photon_energy(500e-9))
    3.972891714297857e-19
    """
    lam = v.finite_array(wavelength, "wavelength")
    v.nonzero_where(lam > 0, "wavelength: expected a positive wavelength")
    return PLANCK * LIGHT_SPEED / lam


def integrate_spectrum(wavelengths, values) -> float:
    """Q[λ₀, λ₁] = ∫ Q_λ dλ (likewise Φ = ∫ Φ_λ dλ, L = ∫ L_λ dλ) by the trapezoid rule on the given samples.

    Notes: Definitions 4.1.1 and 4.1.2 (spectral → total). ``wavelengths`` strictly increasing, ``values`` the
    spectral density at them.

    Parameters
    ----------
    wavelengths : (k,) array
        Strictly increasing sample wavelengths.
    values : (k,) or (k, ...) array
        The spectral density at them.

    Returns
    -------
    float
        The integral (units of the density × wavelength).

    Examples
    --------
    >>> # a flat spectrum Q_λ = 2 over [400, 700] nm: 2 × 300
    >>> float(integrate_spectrum([400.0, 550, 700], [2.0, 2, 2]))
    600.0
    """
    lam = v.finite_array(wavelengths, "wavelengths")
    q = v.finite_array(values, "values")
    if lam.ndim != 1 or q.shape != lam.shape or len(lam) < 2 or np.any(np.diff(lam) <= 0):
        raise ValueError("wavelengths, values: expected two (n,) arrays, n ≥ 2, wavelengths increasing")
    return float(np.sum(0.5 * (q[1:] + q[:-1]) * np.diff(lam)))


def lambertian_radiosity(radiance) -> np.ndarray:
    """E = ∫_Ω L cos θ dω = π L for a Lambertian surface of radiance L.

    Notes: Definition 4.1.5 (L_s = ∂E / ∂Ω cos θ, integrated over the hemisphere).

    Parameters
    ----------
    radiance : float or (...) array
        L ≥ 0.

    Returns
    -------
    (...) array
        E = πL.

    Examples
    --------
    >>> float(lambertian_radiosity(1.0) / np.pi)  # B = πL
    1.0
    """
    L = v.finite_array(radiance, "radiance")
    return np.pi * L


def point_source_irradiance(intensity, distance, cos_theta) -> np.ndarray:
    """H = I cos θ / d² from a point source of intensity I at distance d (the inverse square law).

    Notes: Definitions 4.1.3 and 4.1.4 (I = ∂Φ/∂Ω, dω = cos θ dA / d²).

    Parameters
    ----------
    intensity : float or (...) array
        I.
    distance : float or (...) array
        d > 0.
    cos_theta : float or (...) array
        The cosine at the receiver (clamped at 0).

    Returns
    -------
    (...) array
        H.

    Examples
    --------
    >>> float(point_source_irradiance(8.0, 2.0, 0.5))  # I cos θ / r² = 8 · ½ / 4
    1.0
    """
    I = v.finite_array(intensity, "intensity")
    d = v.finite_array(distance, "distance")
    c = v.finite_array(cos_theta, "cos_theta")
    v.nonzero_where(d > 0, "distance: expected a positive distance")
    return I * np.maximum(c, 0.0) / d**2


def disk_irradiance(radiance, radius, distance) -> np.ndarray:
    """H = π L R² / (R² + d²) on the axis of a Lambertian disk of radius R, facing it at distance d.

    Notes: Definition 4.1.4 (H = ∫ L cos θ dω over the disk's solid angle: π L sin²α, tan α = R/d).

    Parameters
    ----------
    radiance : float or (...) array
        L.
    radius : float or (...) array
        R > 0.
    distance : float or (...) array
        d > 0 along the axis.

    Returns
    -------
    (...) array
        H.

    Examples
    --------
    >>> # a disk of radius r = d seen on axis: E = πL r²/(r² + d²) = πL/2
    >>> float(disk_irradiance(1.0, 1.0, 1.0) / np.pi)
    0.5
    """
    L, R, d = (v.finite_array(x, name) for x, name in ((radiance, "radiance"), (radius, "radius"),
                                                       (distance, "distance")))
    v.nonzero_where((R > 0) & (d > 0), "radius, distance: expected positive values")
    return np.pi * L * R**2 / (R**2 + d**2)


def sphere_irradiance(radiance, radius, distance) -> np.ndarray:
    """H = π L (r/d)² facing a Lambertian sphere of radius r whose centre is at distance d > r.

    Notes: Definition 4.1.4 (the sphere subtends a cap of sin α = r/d: π L sin²α).

    Parameters
    ----------
    radiance : float or (...) array
        L.
    radius : float or (...) array
        r > 0.
    distance : float or (...) array
        d > r, to the centre.

    Returns
    -------
    (...) array
        H.

    Examples
    --------
    >>> # a sphere of radius 1 at distance 2, facing it: E = πL (r/d)²
    >>> float(sphere_irradiance(1.0, 1.0, 2.0) / np.pi)
    0.25
    """
    L, r, d = (v.finite_array(x, name) for x, name in ((radiance, "radiance"), (radius, "radius"),
                                                       (distance, "distance")))
    v.nonzero_where((r > 0) & (d > r), "radius, distance: expected 0 < r < d")
    return np.pi * L * (r / d) ** 2


def polygon_irradiance(radiance, vertices, x, n) -> float:
    """H at x (normal n̂) from a Lambertian planar polygon of radiance L above x's horizon (Lambert 1760):
    H = (L/2) Σ_k γ_k n̂·(uₖ × uₖ₊₁)/‖uₖ × uₖ₊₁‖, uₖ the unit directions to the vertices, γ_k the angle between them.

    Notes: Definition 4.1.4 and §4.1.3 (the area form of the reflection integral for a constant L). The vertices are
    counter-clockwise seen from x; the result is positive. A polygon reaching below the horizon of x raises
    ``ValueError``: the formula would count its part below with cos θ < 0.

    Parameters
    ----------
    radiance : float
        L of the polygon.
    vertices : (k, 3) array
        The polygon's vertices, counter-clockwise seen from x, k ≥ 3.
    x : (3,) array
        The receiving point.
    n : (3,) array
        Its unit normal.

    Returns
    -------
    float
        H ≥ 0.

    Examples
    --------
    >>> # a huge square over the receiver fills its hemisphere: E → πL
    >>> square = 1e6 * np.array([[-1.0, -1, 0], [1, -1, 0], [1, 1, 0], [-1, 1, 0]]) + [0, 0, 1]
    >>> round(float(polygon_irradiance(1.0, square, [0.0, 0, 0], [0.0, 0, 1]) / np.pi), 6)
    1.0
    """
    L = v.finite_scalar(radiance, "radiance")
    P = v.vectors(vertices, "vertices", 3)
    if P.ndim != 2 or len(P) < 3:
        raise ValueError(f"vertices: expected (k, 3) with k ≥ 3, got shape {P.shape}")
    x = v.vectors(x, "x", 3)
    n = v.unit_vectors(n, "n", 3, atol=1e-9)
    u = P - x
    dist = scaled_norm(u)  # the directions only matter: no under/overflow of ‖v − x‖² from 1e-300 to 1e300
    v.nonzero_where(dist > 0, "vertices: a vertex coincides with x")
    u = u / dist[:, None]
    if np.any(u @ n < -1e-12):
        raise ValueError("vertices: the polygon reaches below the receiver's horizon; Lambert's formula holds for a "
                         "polygon above it (clip it to the horizon first)")
    w = np.roll(u, -1, axis=0)
    c = np.cross(u, w)
    s = np.linalg.norm(c, axis=1)
    gamma = np.arctan2(s, np.sum(u * w, axis=1))
    return float(abs(0.5 * L * np.sum(gamma * (c @ n) / np.where(s > 0, s, 1.0))))
