"""Oracles for §4.1.1: scipy's physical constants and adaptive quadrature (``scipy.integrate``) of the
definitions — irradiance as ∫ L cos θ dω over the source's solid angle, radiosity as ∫ L cos θ dω over Ω."""

from __future__ import annotations

import numpy as np


def photon_energy(case):
    from scipy.constants import c, h

    return h * c / np.asarray(case.inputs["wavelength"], dtype=np.float64)


def stefan_boltzmann_radiance(case):
    """∫ B_λ(T) dλ = σT⁴/π for the Planck spectrum the case samples."""
    from scipy.constants import Stefan_Boltzmann

    return Stefan_Boltzmann * case.data["T"] ** 4 / np.pi


def trapezoid(case):
    from scipy.integrate import trapezoid

    return float(trapezoid(case.inputs["values"], case.inputs["wavelengths"]))


def radiosity_quadrature(case):
    """E = ∫₀^{2π} ∫₀^{π/2} L cos θ sin θ dθ dφ."""
    from scipy.integrate import dblquad

    L = np.atleast_1d(np.asarray(case.inputs["radiance"], dtype=np.float64))
    unit = dblquad(lambda t, p: np.cos(t) * np.sin(t), 0, 2 * np.pi, 0, np.pi / 2, epsabs=1e-13, epsrel=1e-13)[0]
    return (L * unit).reshape(np.shape(case.inputs["radiance"]))


def cone_irradiance(case):
    """On the axis of a disk (or facing a sphere): ∫ L cos θ dω over the cone of half-angle α."""
    from scipy.integrate import dblquad

    i = case.inputs
    if "radius" in i and case.data == "sphere":
        alpha = np.arcsin(i["radius"] / i["distance"])
    else:
        alpha = np.arctan2(i["radius"], i["distance"])
    return float(i["radiance"]) * dblquad(lambda t, p: np.cos(t) * np.sin(t), 0, 2 * np.pi, 0, float(alpha),
                                          epsabs=1e-13, epsrel=1e-13)[0]


def polygon_irradiance_quadrature(case):
    """∫∫ L cos θ_i cos θ_s / r² dA over the polygon (a fan of triangles from vertex 0), adaptive quadrature."""
    from scipy.integrate import dblquad

    i = case.inputs
    P = np.asarray(i["vertices"], dtype=np.float64)
    x, n = np.asarray(i["x"], dtype=np.float64), np.asarray(i["n"], dtype=np.float64)
    normal = np.cross(P[1] - P[0], P[2] - P[0])
    normal /= np.linalg.norm(normal)
    total = 0.0
    for k in range(1, len(P) - 1):
        a, b, c = P[0], P[k], P[k + 1]
        area2 = np.linalg.norm(np.cross(b - a, c - a))

        def integrand(t, s, a=a, b=b, c=c, area2=area2):
            y = a + s * (b - a) + t * (c - a)
            d = y - x
            r2 = d @ d
            return max(d @ n, 0.0) * abs(d @ normal) / r2**2 * area2

        total += dblquad(integrand, 0, 1, 0, lambda s: 1 - s, epsabs=1e-12, epsrel=1e-11)[0]
    return float(i["radiance"]) * total
