"""Fast estimators of §4.2.1 and Def 4.2.3: the reference estimators with the drjit warps
(:mod:`fgraphics.fast.sampling`) — the same samples from the same seed, so the same estimate to rounding; the
integrand callables stay numpy."""

from __future__ import annotations

from ..rendering import estimators as reference
from . import falls_back_to
from . import sampling as fast_sampling

__all__ = ["estimate_uniform", "estimate_cosine", "estimate_stratified", "estimate_lobe", "estimate_emitter",
           "estimate_mis", "ambient_occlusion"]


@falls_back_to(reference.estimate_uniform)
def estimate_uniform(brdf, radiance, n, rng):
    """Fast :func:`fgraphics.rendering.estimators.estimate_uniform` (Notes: §4.2.1)."""
    return reference.uniform_with(fast_sampling.sample_uniform_hemisphere, brdf, radiance, n, rng)


@falls_back_to(reference.estimate_cosine)
def estimate_cosine(brdf, radiance, n, rng):
    """Fast :func:`fgraphics.rendering.estimators.estimate_cosine` (Notes: §4.2.1)."""
    return reference.cosine_with(fast_sampling.sample_cosine_hemisphere, brdf, radiance, n, rng)


@falls_back_to(reference.estimate_stratified)
def estimate_stratified(brdf, radiance, n_u, n_v, rng):
    """Fast :func:`fgraphics.rendering.estimators.estimate_stratified` (Notes: §4.2.1)."""
    return reference.stratified_with(fast_sampling.sample_uniform_hemisphere, brdf, radiance, n_u, n_v, rng)


@falls_back_to(reference.estimate_lobe)
def estimate_lobe(brdf, radiance, wr, n_lobe, n, rng):
    """Fast :func:`fgraphics.rendering.estimators.estimate_lobe` (Notes: §4.2.1, Definition 4.1.6)."""
    return reference.lobe_with(fast_sampling.sample_lobe, brdf, radiance, wr, n_lobe, n, rng)


@falls_back_to(reference.estimate_emitter)
def estimate_emitter(brdf, light, n, rng):
    """Fast :func:`fgraphics.rendering.estimators.estimate_emitter` (Notes: §4.2.1)."""
    return reference.emitter_with(fast_sampling.sample_parallelogram, brdf, light, n, rng)


@falls_back_to(reference.estimate_mis)
def estimate_mis(brdf, light, n, rng, *, heuristic="balance"):
    """Fast :func:`fgraphics.rendering.estimators.estimate_mis` (Notes: §4.2.1)."""
    return reference.mis_with(fast_sampling.sample_cosine_hemisphere, fast_sampling.sample_parallelogram, brdf,
                              light, n, rng, heuristic=heuristic)


@falls_back_to(reference.ambient_occlusion)
def ambient_occlusion(visible, n, rng, *, sampling_kind="cosine"):
    """Fast :func:`fgraphics.rendering.estimators.ambient_occlusion` (Notes: Definition 4.2.3)."""
    warps = {"cosine": fast_sampling.sample_cosine_hemisphere, "uniform": fast_sampling.sample_uniform_hemisphere}
    return reference.ambient_occlusion_with(warps, visible, n, rng, sampling_kind=sampling_kind)
