"""BRDFs (Def 4.1.6): diffuse, the notes' specular lobe, and the perfect mirror as a sampled (delta) event.

Conventions: directions in the local frame (n̂ = +z), both pointing **away** from the surface (ω_i towards the
light, ω_r towards the viewer); f_r is zero unless both are above the horizon. Units sr⁻¹. R(ω) = 2(ω·n̂)n̂ − ω is
the mirror direction.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

from .. import _validate as v

__all__ = ["reflect", "diffuse", "lobe", "lobe_albedo_bound", "sample_mirror", "MirrorSample"]


def _albedo(rho):
    rho = v.finite_array(rho, "rho")
    if np.any((rho < 0) | (rho > 1)):
        raise ValueError(f"rho: expected an albedo in [0, 1], got {rho}")
    return rho


def _pair(wi, wr):
    wi = v.unit_vectors(wi, "wi", 3, atol=1e-6)
    wr = v.unit_vectors(wr, "wr", 3, atol=1e-6)
    return wi, wr, (wi[..., 2] > 0) & (wr[..., 2] > 0)


def reflect(w) -> np.ndarray:
    """R(ω) = 2(ω·n̂)n̂ − ω = (−ω_x, −ω_y, ω_z) in the local frame.

    Notes: Definition 4.1.6 (the reflection operator of the specular lobe and the mirror).

    Parameters
    ----------
    w : (..., 3) array
        Unit directions in the local frame (n̂ = +z).

    Returns
    -------
    (..., 3) array
        R(ω).

    Examples
    --------
    >>> (reflect([0.6, 0.0, 0.8]) + 0.0).tolist()  # (−x, −y, z) about n̂ = +z
    [-0.6, 0.0, 0.8]
    """
    w = v.vectors(w, "w", 3)
    return w * np.array([-1.0, -1.0, 1.0])


def diffuse(rho, wi, wr) -> np.ndarray:
    """f_r = ρ/π (Lambertian), ρ ∈ [0, 1]; reciprocal and energy conserving: ∫ f_r cos θ_i dω_i = ρ.

    Notes: Definition 4.1.6 (diffuse example).

    Parameters
    ----------
    rho : float or (...) array
        The albedo ρ ∈ [0, 1].
    wi, wr : (..., 3) arrays
        Unit incident and reflected directions in the local frame (n̂ = +z).

    Returns
    -------
    (...) array
        f_r per steradian (0 where either direction is below the surface).

    Examples
    --------
    >>> float(diffuse(0.5, [0.0, 0, 1], [0.6, 0, 0.8]) * np.pi)  # ρ/π, whatever the directions
    0.5
    """
    rho = _albedo(rho)
    wi, wr, up = _pair(wi, wr)
    return np.where(up, rho / np.pi, 0.0)


def lobe(rho, n, wi, wr) -> np.ndarray:
    """The notes' specular lobe f_r = ρ (R(ω_i)·ω_r)ⁿ where the dot is positive (0 elsewhere), n ≥ 0.

    Notes: Definition 4.1.6 (specular example). Reciprocal (R(ω_i)·ω_r = ω_i·R(ω_r)); energy conserving for every
    ω_r iff ρ ≤ (n + 2)/(2π) (:func:`lobe_albedo_bound`). ρ here is a lobe scale in sr⁻¹, not an albedo.

    Parameters
    ----------
    rho : float or (...) array
        The lobe scale ρ ≥ 0, in sr⁻¹.
    n : float
        The exponent n ≥ 0.
    wi, wr : (..., 3) arrays
        Unit incident and reflected directions in the local frame (n̂ = +z).

    Returns
    -------
    (...) array
        f_r per steradian.

    Examples
    --------
    >>> # ρ cosⁿ α: ρ along the mirror direction, ρ cos² 60° = ρ/4 at 60° from it
    >>> float(lobe(0.5, 2.0, [0.0, 0, 1], [0.0, 0, 1])), float(lobe(0.5, 2.0, [np.sqrt(3) / 2, 0, 0.5], [0.0, 0, 1]))
    (0.5, 0.125)
    """
    rho = v.finite_array(rho, "rho")
    n = v.finite_scalar(n, "n")
    if n < 0 or np.any(rho < 0):
        raise ValueError(f"lobe: expected ρ ≥ 0 and n ≥ 0, got ρ = {rho}, n = {n}")
    wi, wr, up = _pair(wi, wr)
    c = np.sum(reflect(wi) * wr, -1)
    return np.where(up & (c > 0), rho * np.maximum(c, 0.0) ** n, 0.0)


def lobe_albedo_bound(n) -> float:
    """The largest ρ for which the lobe conserves energy in every direction: (n + 2)/(2π).

    Notes: Definition 4.1.6 (energy conservation ∫ f_r cos θ_i dω_i ≤ 1). The albedo ρ ∫ (R(ω_i)·ω_r)ⁿ cos θ_i
    dω_i is largest at ω_r = n̂, where it is ρ ∫ cos^(n+1) θ dω = 2πρ/(n + 2).

    Parameters
    ----------
    n : float
        The exponent n ≥ 0.

    Returns
    -------
    float
        (n + 2)/(2π).

    Examples
    --------
    >>> float(lobe_albedo_bound(2.0) * np.pi)  # ρ ≤ (n + 2)/(2π) = 2/π
    2.0
    """
    n = v.finite_scalar(n, "n")
    if n < 0:
        raise ValueError(f"n: expected n ≥ 0, got {n}")
    return (n + 2) / (2 * np.pi)


class MirrorSample(NamedTuple):
    """The reflected direction and the sample weight f_r cos θ_i / pdf = ρ (a delta event: pdf "1")."""

    direction: np.ndarray
    weight: np.ndarray


def sample_mirror(rho, wr) -> MirrorSample:
    """The perfect mirror f_r = ρ δ(ω_i − R(ω_r)) / cos θ_i, sampled: ω_i = R(ω_r) with weight ρ.

    Notes: Definition 4.1.6. The notes print ρ δ(ω_i − ω_r), which reflects back towards the viewer and, through
    the cos θ_i of the reflection integral, dims the image of the mirror by cos θ (docs/errata.md, E4.1-1).

    Parameters
    ----------
    rho : float or (...) array
        The mirror's reflectance ρ ∈ [0, 1].
    wr : (..., 3) array
        Unit reflected (outgoing) directions, z > 0.

    Returns
    -------
    MirrorSample
        ``direction`` (..., 3), ω_i = R(ω_r), and ``weight`` (...) = ρ.

    Examples
    --------
    >>> s = sample_mirror(0.9, [0.6, 0.0, 0.8])
    >>> (s.direction + 0.0).tolist(), float(s.weight)  # ω_i = (−x, −y, z), weight ρ
    ([-0.6, 0.0, 0.8], 0.9)
    """
    rho = _albedo(rho)
    wr = v.unit_vectors(wr, "wr", 3, atol=1e-6)
    v.nonzero_where(wr[..., 2] > 0, "wr: the viewing direction is below the mirror")
    return MirrorSample(reflect(wr), np.broadcast_to(rho, wr.shape[:-1]).astype(np.float64))
