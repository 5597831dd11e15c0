"""Monte Carlo estimators of the reflection integral L_r(ω_r) = ∫_Ω f_r(ω_i, ω_r) L_f(ω_i) cos θ_i dω_i at a
point (§4.2.1), and ambient occlusion (Def 4.2.3). Each returns the estimate and the variance of that estimate.

Conventions: the integrand is given by callables of the local incident directions ω_i ``(N, 3)`` (n̂ = +z):
``brdf(wi)`` (ω_r fixed) and ``radiance(wi)`` = L_f. An estimator with pdf p averages f L cos θ_i / p; the uniform
one is (2π/N) Σ f L cos θ_i (the notes print 1/(2πN), E4.2-2); its variance falls like 1/N (the notes say
O(√N), E4.2-3).
"""

from __future__ import annotations

from typing import Callable, NamedTuple

import numpy as np

from .. import _validate as v
from .._linalg import scaled_norm
from . import sampling

__all__ = ["Estimate", "AreaLight", "estimate_uniform", "estimate_cosine", "estimate_stratified", "estimate_lobe",
           "estimate_emitter", "estimate_mis", "ambient_occlusion"]


class Estimate(NamedTuple):
    """The estimate, the estimated variance of it (σ²/N, ``inf`` where that exceeds float64), and the number of
    samples."""

    value: float
    variance: float
    n: int


def _count(n, name="n"):
    if isinstance(n, bool) or not isinstance(n, (int, np.integer)) or n < 2:
        raise ValueError(f"{name}: expected an integer ≥ 2 samples, got {n!r}")
    return int(n)


def _mean(values) -> Estimate:
    """The sample mean and σ²/N, computed in units of the largest |value| s, so that neither overflows before the
    result does (the variance is s · (var(u)/N) · s, ``inf`` only when σ²/N itself exceeds float64)."""
    values = v.finite_array(values, "integrand")
    n = len(values)
    s = float(np.max(np.abs(values)))
    if s == 0:
        return Estimate(0.0, 0.0, n)
    u = values / s
    with np.errstate(over="ignore"):
        return Estimate(float(s * u.mean()), float(s * (u.var(ddof=1) / n) * s), n)


def _integrand(brdf, radiance, wi):
    f = np.broadcast_to(v.finite_array(brdf(wi), "brdf(wi)"), wi.shape[:-1])
    L = np.broadcast_to(v.finite_array(radiance(wi), "radiance(wi)"), wi.shape[:-1])
    return f * L * np.maximum(wi[..., 2], 0.0)


def estimate_uniform(brdf: Callable, radiance: Callable, n: int, rng: np.random.Generator) -> Estimate:
    """L̂_r = (2π/N) Σ f_r L_f cos θ_i with ω_i uniform on the hemisphere (pdf 1/2π).

    Notes: §4.2.1 (the uniform estimator; the notes' 1/(2πN) should be 2π/N: docs/errata.md, E4.2-2).

    Parameters
    ----------
    brdf : callable
        f_r(ω_i) for local incident directions ``(N, 3)`` (ω_r fixed), returning ``(N,)``.
    radiance : callable
        L_f(ω_i), likewise.
    n : int
        Samples N ≥ 2.
    rng : numpy.random.Generator
        The random stream.

    Returns
    -------
    Estimate
        (value, variance of the estimate σ²/N, samples N).

    Examples
    --------
    >>> # ∫ f_r L cos θ dω with f_r = ρ/π, L = 1 is ρ; uniform samples estimate it with a variance
    >>> rng = np.random.default_rng(0)
    >>> brdf, sky = lambda wi: np.full(wi.shape[:-1], 0.5 / np.pi), lambda wi: np.ones(wi.shape[:-1])
    >>> e = estimate_uniform(brdf, sky, 100_000, rng)
    >>> bool(abs(e.value - 0.5) < 5 * np.sqrt(e.variance))  # within 5 standard errors
    True
    """
    return uniform_with(sampling.sample_uniform_hemisphere, brdf, radiance, n, rng)


def uniform_with(warp, brdf, radiance, n, rng) -> Estimate:
    """:func:`estimate_uniform` with the hemisphere warp as a parameter (the fast path passes drjit's).

    Notes: §4.2.1.
    """
    wi = warp(rng.uniform(size=(_count(n), 2)))
    return _mean(2 * np.pi * _integrand(brdf, radiance, wi))


def estimate_cosine(brdf: Callable, radiance: Callable, n: int, rng: np.random.Generator) -> Estimate:
    """L̂_r = (π/N) Σ f_r L_f with ω_i cosine-distributed (pdf cos θ/π): the cosine cancels.

    Notes: §4.2.1 (importance sampling); zero variance for a diffuse BRDF under constant radiance.

    Parameters
    ----------
    brdf : callable
        f_r(ω_i) for local incident directions ``(N, 3)`` (ω_r fixed), returning ``(N,)``.
    radiance : callable
        L_f(ω_i), likewise.
    n : int
        Samples N ≥ 2.
    rng : numpy.random.Generator
        The random stream.

    Returns
    -------
    Estimate
        (value, variance of the estimate σ²/N, samples N).

    Examples
    --------
    >>> # the white furnace, f_r = ρ/π and L = 1: each cosine sample weighs f_r L cos θ / (cos θ/π) = ρ exactly
    >>> rng = np.random.default_rng(0)
    >>> brdf, sky = lambda wi: np.full(wi.shape[:-1], 0.5 / np.pi), lambda wi: np.ones(wi.shape[:-1])
    >>> e = estimate_cosine(brdf, sky, 100, rng)
    >>> round(float(e.value), 12), round(float(e.variance), 12), e.n
    (0.5, 0.0, 100)
    """
    return cosine_with(sampling.sample_cosine_hemisphere, brdf, radiance, n, rng)


def cosine_with(warp, brdf, radiance, n, rng) -> Estimate:
    """:func:`estimate_cosine` with the cosine warp as a parameter (the fast path passes drjit's).

    Notes: §4.2.1.
    """
    wi = warp(rng.uniform(size=(_count(n), 2)))
    values = _integrand(brdf, radiance, wi) / np.maximum(sampling.cosine_hemisphere_pdf(wi), 1e-300)
    return _mean(values)


def estimate_stratified(brdf: Callable, radiance: Callable, n_u: int, n_v: int,
                        rng: np.random.Generator) -> Estimate:
    """One jittered sample per cell of an n_u × n_v grid on [0, 1)², warped to the hemisphere uniformly.

    Notes: §4.2.1 (stratified sampling). The variance of the estimate is Σ_cells Var(cell) / N², estimated from the
    differences of neighbouring cells (paired along u): Σ (g_2k − g_2k+1)² / (2 N²) — conservative.
    Var ∝ N⁻² for smooth integrands in 2-D (the notes say O(N): E4.2-3).

    Parameters
    ----------
    brdf : callable
        f_r(ω_i) for local incident directions ``(N, 3)`` (ω_r fixed), returning ``(N,)``.
    radiance : callable
        L_f(ω_i), likewise.
    n_u, n_v : int
        The grid's cells (N = n_u n_v ≥ 2).
    rng : numpy.random.Generator
        The random stream.

    Returns
    -------
    Estimate
        (value, variance of the estimate σ²/N, samples N).
    """
    return stratified_with(sampling.sample_uniform_hemisphere, brdf, radiance, n_u, n_v, rng)


def stratified_with(warp, brdf, radiance, n_u, n_v, rng) -> Estimate:
    """:func:`estimate_stratified` with the hemisphere warp as a parameter (the fast path passes drjit's).

    Notes: §4.2.1.
    """
    _count(n_u * n_v, "n_u · n_v")
    u = sampling.stratified_samples(n_u, n_v, rng)
    g = 2 * np.pi * _integrand(brdf, radiance, warp(u))
    N = len(g)
    s = float(np.max(np.abs(g)))  # in units of the largest value, as in _mean: no overflow before the result's
    if s == 0:
        return Estimate(0.0, 0.0, N)
    pairs = g[: N - N % 2].reshape(-1, 2) / s
    variance = float(np.sum((pairs[:, 0] - pairs[:, 1]) ** 2) / (2 * N * N) * (N / (2 * len(pairs))))
    with np.errstate(over="ignore"):
        return Estimate(float(s * np.mean(g / s)), float(s * variance * s), N)


def estimate_lobe(brdf: Callable, radiance: Callable, wr, n_lobe: float, n: int,
                  rng: np.random.Generator) -> Estimate:
    """BRDF importance sampling of the notes' lobe: ω_i ∝ (ω_i·R(ω_r))ⁿ (:func:`sampling.sample_lobe`).

    Notes: §4.2.1 (importance sampling) with Definition 4.1.6. Samples below the horizon contribute 0.

    Parameters
    ----------
    brdf : callable
        f_r(ω_i) for local incident directions ``(N, 3)`` (ω_r fixed), returning ``(N,)``.
    radiance : callable
        L_f(ω_i), likewise.
    wr : (3,) array
        The unit reflected direction ω_r.
    n_lobe : float
        The lobe exponent sampled.
    n : int
        Samples N ≥ 2.
    rng : numpy.random.Generator
        The random stream.

    Returns
    -------
    Estimate
        (value, variance of the estimate σ²/N, samples N).
    """
    return lobe_with(sampling.sample_lobe, brdf, radiance, wr, n_lobe, n, rng)


def lobe_with(warp, brdf, radiance, wr, n_lobe, n, rng) -> Estimate:
    """:func:`estimate_lobe` with the lobe warp as a parameter (the fast path passes drjit's).

    Notes: §4.2.1 with Definition 4.1.6.
    """
    from .brdf import reflect

    axis = reflect(v.unit_vectors(wr, "wr", 3, atol=1e-6))
    wi = warp(rng.uniform(size=(_count(n), 2)), axis, n_lobe)
    pdf = sampling.lobe_pdf(wi, axis, n_lobe)
    values = np.where(pdf > 0, _integrand(brdf, radiance, wi) / np.maximum(pdf, 1e-300), 0.0)
    return _mean(values)


def ambient_occlusion(visible: Callable, n: int, rng: np.random.Generator, *,
                      sampling_kind: str = "cosine") -> Estimate:
    """A = (1/π) ∫_Ω V(ω) cos θ dω: 1 when nothing occludes, 0 when everything does.

    Notes: Definition 4.2.3. ``visible(wi)`` returns 1 (or True) for unoccluded directions. Cosine sampling
    averages V; uniform sampling averages 2 V cos θ.

    Parameters
    ----------
    visible : callable
        V(ω) for local directions ``(N, 3)``: 1 (True) where unoccluded, 0 (False) where occluded.
    n : int
        Samples N ≥ 2.
    rng : numpy.random.Generator
        The random stream.
    sampling_kind : {"cosine", "uniform"}
        The hemisphere warp.

    Returns
    -------
    Estimate
        (value, variance of the estimate σ²/N, samples N).

    Examples
    --------
    >>> # nothing occludes: A = 1 exactly
    >>> rng = np.random.default_rng(0)
    >>> float(ambient_occlusion(lambda wi: np.ones(wi.shape[:-1], bool), 1000, rng).value)
    1.0
    """
    warps = {"cosine": sampling.sample_cosine_hemisphere, "uniform": sampling.sample_uniform_hemisphere}
    return ambient_occlusion_with(warps, visible, n, rng, sampling_kind=sampling_kind)


def ambient_occlusion_with(warps: dict, visible: Callable, n: int, rng: np.random.Generator, *,
                           sampling_kind: str = "cosine") -> Estimate:
    """:func:`ambient_occlusion` with the ``{"cosine": warp, "uniform": warp}`` hemisphere warps as a parameter
    (the fast path passes drjit's).

    Notes: Definition 4.2.3.
    """
    if sampling_kind not in ("cosine", "uniform"):
        raise ValueError(f"sampling_kind: expected 'cosine' or 'uniform', got {sampling_kind!r}")
    u = rng.uniform(size=(_count(n), 2))
    wi = warps[sampling_kind](u)
    if sampling_kind == "cosine":
        return _mean(np.asarray(visible(wi), dtype=np.float64))
    return _mean(2 * np.asarray(visible(wi), dtype=np.float64) * wi[..., 2])


class AreaLight(NamedTuple):
    """A one-sided Lambertian parallelogram emitter {corner + a e1 + b e2 : a, b ∈ [0, 1]} of radiance L_e, emitting
    on the side of e1 × e2 (local frame of the shading point, which sits at the origin with n̂ = +z)."""

    corner: np.ndarray
    e1: np.ndarray
    e2: np.ndarray
    radiance: float


def _light(light: AreaLight):
    c, a, b = (v.vectors(x, name, 3) for x, name in ((light.corner, "corner"), (light.e1, "e1"), (light.e2, "e2")))
    L = v.finite_scalar(light.radiance, "radiance")
    normal = np.cross(a, b)
    v.nonzero_where(np.linalg.norm(normal) > 0, "light: a degenerate parallelogram")
    return c, a, b, L, normal / np.linalg.norm(normal)


def light_pdf_and_radiance(light: AreaLight, wi):
    """For directions ω_i from the origin: the solid-angle pdf of emitter sampling and L_e where the ray hits the
    light's emitting side (0 elsewhere), by solving t ω = c + a e1 + b e2."""
    c, a, b, L, normal = _light(light)
    M = np.stack([np.broadcast_to(a, wi.shape), np.broadcast_to(b, wi.shape), -wi], -1)  # (N, 3, 3)
    det = np.linalg.det(M)
    ok = np.abs(det) > 1e-14
    solution = np.zeros(wi.shape)
    solution[ok] = np.linalg.solve(M[ok], np.broadcast_to(-c, wi.shape)[ok][..., None])[..., 0]
    alpha, beta, t = solution[:, 0], solution[:, 1], solution[:, 2]
    facing = wi @ normal < 0  # the light's emitting side faces the point
    hit = ok & (t > 0) & (alpha >= 0) & (alpha <= 1) & (beta >= 0) & (beta <= 1) & facing
    area = float(scaled_norm(np.cross(a, b)))
    cos_s = np.abs(wi @ normal)
    pdf = np.where(hit, t**2 / (area * np.maximum(cos_s, 1e-300)), 0.0)
    return pdf, np.where(hit, L, 0.0)


def _sample_light(light: AreaLight, n: int, rng, warp=sampling.sample_parallelogram):
    c, a, b, L, normal = _light(light)
    y = warp(rng.uniform(size=(n, 2)), c, a, b)
    r = np.linalg.norm(y, axis=1)
    v.nonzero_where(r > 0, "light: a sampled point coincides with the shading point")
    wi = y / r[:, None]
    facing = wi @ normal < 0
    pdf = np.where(facing, sampling.solid_angle_pdf(sampling.parallelogram_pdf(a, b), np.zeros(3), y, normal), 0.0)
    return wi, pdf, np.where(facing, L, 0.0)


def estimate_emitter(brdf: Callable, light: AreaLight, n: int, rng: np.random.Generator) -> Estimate:
    """Emitter sampling of the direct light from an area light: y uniform on the light, p_ω = p_A ‖y‖²/|cos θ_s|,
    L̂ = (1/N) Σ f_r L_e cos θ_i / p_ω (unoccluded).

    Notes: §4.2.1 (importance sampling ∝ the emissive surfaces) with §4.1.3's area form.

    Parameters
    ----------
    brdf : callable
        f_r(ω_i) for local incident directions ``(N, 3)``, returning ``(N,)``.
    light : AreaLight
        The parallelogram emitter (corner, e1, e2, radiance) in the shading point's local frame.
    n : int
        Samples N ≥ 2.
    rng : numpy.random.Generator
        The random stream.

    Returns
    -------
    Estimate
        (value, variance of the estimate σ²/N, samples N).
    """
    return emitter_with(sampling.sample_parallelogram, brdf, light, n, rng)


def emitter_with(warp, brdf, light, n, rng) -> Estimate:
    """:func:`estimate_emitter` with the parallelogram warp as a parameter (the fast path passes drjit's).

    Notes: §4.2.1 with §4.1.3's area form.
    """
    wi, pdf, Le = _sample_light(light, _count(n), rng, warp)
    f = np.broadcast_to(v.finite_array(brdf(wi), "brdf(wi)"), wi.shape[:-1])
    values = np.where(pdf > 0, f * Le * np.maximum(wi[:, 2], 0.0) / np.maximum(pdf, 1e-300), 0.0)
    return _mean(values)


def estimate_mis(brdf: Callable, light: AreaLight, n: int, rng: np.random.Generator, *,
                 heuristic: str = "balance") -> Estimate:
    """Multiple importance sampling of the direct light: n cosine-hemisphere samples and n emitter samples,
    weighted by the balance heuristic wₜ = pₜ / Σ p or the power heuristic wₜ = pₜ² / Σ p² (Veach 1997).

    Notes: §4.2.1 (importance sampling), combined beyond the notes as renderers do (Mitsuba's direct integrator).
    The variance is the sum of the two techniques' variances of their weighted means.

    Parameters
    ----------
    brdf : callable
        f_r(ω_i) for local incident directions ``(N, 3)``, returning ``(N,)``.
    light : AreaLight
        The parallelogram emitter (corner, e1, e2, radiance) in the shading point's local frame.
    n : int
        Samples per technique (≥ 2).
    rng : numpy.random.Generator
        The random stream.
    heuristic : {"balance", "power"}
        The MIS weights.

    Returns
    -------
    Estimate
        (value, variance of the estimate σ²/N, samples N).
    """
    return mis_with(sampling.sample_cosine_hemisphere, sampling.sample_parallelogram, brdf, light, n, rng,
                    heuristic=heuristic)


def mis_with(cosine_warp, parallelogram_warp, brdf, light, n, rng, *, heuristic: str = "balance") -> Estimate:
    """:func:`estimate_mis` with the cosine and parallelogram warps as parameters (the fast path passes drjit's).

    Notes: §4.2.1 (importance sampling, combined).
    """
    if heuristic not in ("balance", "power"):
        raise ValueError(f"heuristic: expected 'balance' or 'power', got {heuristic!r}")
    beta = 1 if heuristic == "balance" else 2
    n = _count(n)
    total, variance = 0.0, 0.0
    w_b = cosine_warp(rng.uniform(size=(n, 2)))
    p_b = sampling.cosine_hemisphere_pdf(w_b)
    p_l, Le = light_pdf_and_radiance(light, w_b)
    w_l, q_l, Le_l = _sample_light(light, n, rng, parallelogram_warp)
    q_b = sampling.cosine_hemisphere_pdf(w_l)
    for wi, p_own, p_other, radiance in ((w_b, p_b, p_l, Le), (w_l, q_l, q_b, Le_l)):
        f = np.broadcast_to(v.finite_array(brdf(wi), "brdf(wi)"), wi.shape[:-1])
        weight = np.where(p_own > 0, p_own**beta / np.maximum(p_own**beta + p_other**beta, 1e-300), 0.0)
        g = np.where(p_own > 0, weight * f * radiance * np.maximum(wi[:, 2], 0.0) / np.maximum(p_own, 1e-300), 0.0)
        part = _mean(g)
        total += part.value
        variance += part.variance
    return Estimate(total, variance, 2 * n)
