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
from . import sampling

__all__ = ["Estimate", "estimate_uniform", "estimate_cosine", "estimate_stratified", "estimate_lobe",
           "ambient_occlusion"]


class Estimate(NamedTuple):
    """The estimate, the estimated variance of it (σ²/N), and the number of samples."""

    value: float
    variance: float
    n: int


def _count(n, name="n"):
    if isinstance(n, bool) or not isinstance(n, (int, np.integer)) or n < 2:
        raise ValueError(f"{name}: expected an integer ≥ 2 samples, got {n!r}")
    return int(n)


def _mean(values) -> Estimate:
    values = v.finite_array(values, "integrand")
    n = len(values)
    return Estimate(float(values.mean()), float(values.var(ddof=1) / n), n)


def _integrand(brdf, radiance, wi):
    f = np.broadcast_to(v.finite_array(brdf(wi), "brdf(wi)"), wi.shape[:-1])
    L = np.broadcast_to(v.finite_array(radiance(wi), "radiance(wi)"), wi.shape[:-1])
    return f * L * np.maximum(wi[..., 2], 0.0)


def estimate_uniform(brdf: Callable, radiance: Callable, n: int, rng: np.random.Generator) -> Estimate:
    """L̂_r = (2π/N) Σ f_r L_f cos θ_i with ω_i uniform on the hemisphere (pdf 1/2π).

    Notes: §4.2.1 (the uniform estimator; the notes' 1/(2πN) should be 2π/N: docs/errata.md, E4.2-2).
    """
    wi = sampling.sample_uniform_hemisphere(rng.uniform(size=(_count(n), 2)))
    return _mean(2 * np.pi * _integrand(brdf, radiance, wi))


def estimate_cosine(brdf: Callable, radiance: Callable, n: int, rng: np.random.Generator) -> Estimate:
    """L̂_r = (π/N) Σ f_r L_f with ω_i cosine-distributed (pdf cos θ/π): the cosine cancels.

    Notes: §4.2.1 (importance sampling); zero variance for a diffuse BRDF under constant radiance.
    """
    wi = sampling.sample_cosine_hemisphere(rng.uniform(size=(_count(n), 2)))
    values = _integrand(brdf, radiance, wi) / np.maximum(sampling.cosine_hemisphere_pdf(wi), 1e-300)
    return _mean(values)


def estimate_stratified(brdf: Callable, radiance: Callable, n_u: int, n_v: int,
                        rng: np.random.Generator) -> Estimate:
    """One jittered sample per cell of an n_u × n_v grid on [0, 1)², warped to the hemisphere uniformly.

    Notes: §4.2.1 (stratified sampling). The variance of the estimate is Σ_cells Var(cell) / N², estimated from the
    differences of neighbouring cells (paired along u): Σ (g_2k − g_2k+1)² / (2 N²) — conservative.
    Var ∝ N⁻² for smooth integrands in 2-D (the notes say O(N): E4.2-3).
    """
    _count(n_u * n_v, "n_u · n_v")
    u = sampling.stratified_samples(n_u, n_v, rng)
    g = 2 * np.pi * _integrand(brdf, radiance, sampling.sample_uniform_hemisphere(u))
    N = len(g)
    pairs = g[: N - N % 2].reshape(-1, 2)
    variance = float(np.sum((pairs[:, 0] - pairs[:, 1]) ** 2) / (2 * N * N) * (N / (2 * len(pairs))))
    return Estimate(float(g.mean()), variance, N)


def estimate_lobe(brdf: Callable, radiance: Callable, wr, n_lobe: float, n: int,
                  rng: np.random.Generator) -> Estimate:
    """BRDF importance sampling of the notes' lobe: ω_i ∝ (ω_i·R(ω_r))ⁿ (:func:`sampling.sample_lobe`).

    Notes: §4.2.1 (importance sampling) with Definition 4.1.6. Samples below the horizon contribute 0.
    """
    from .brdf import reflect

    axis = reflect(v.unit_vectors(wr, "wr", 3, atol=1e-6))
    wi = sampling.sample_lobe(rng.uniform(size=(_count(n), 2)), axis, n_lobe)
    pdf = sampling.lobe_pdf(wi, axis, n_lobe)
    values = np.where(pdf > 0, _integrand(brdf, radiance, wi) / np.maximum(pdf, 1e-300), 0.0)
    return _mean(values)


def ambient_occlusion(visible: Callable, n: int, rng: np.random.Generator, *,
                      sampling_kind: str = "cosine") -> Estimate:
    """A = (1/π) ∫_Ω V(ω) cos θ dω: 1 when nothing occludes, 0 when everything does.

    Notes: Definition 4.2.3. ``visible(wi)`` returns 1 (or True) for unoccluded directions. Cosine sampling
    averages V; uniform sampling averages 2 V cos θ.
    """
    if sampling_kind not in ("cosine", "uniform"):
        raise ValueError(f"sampling_kind: expected 'cosine' or 'uniform', got {sampling_kind!r}")
    u = rng.uniform(size=(_count(n), 2))
    if sampling_kind == "cosine":
        wi = sampling.sample_cosine_hemisphere(u)
        return _mean(np.asarray(visible(wi), dtype=np.float64))
    wi = sampling.sample_uniform_hemisphere(u)
    return _mean(2 * np.asarray(visible(wi), dtype=np.float64) * wi[..., 2])
