"""Fast estimators of §4.2.1: the reference estimators with the drjit warps (:mod:`fgraphics.fast.sampling`) —
the same samples from the same seed, so the same estimate to rounding; the integrand callables stay numpy."""

from __future__ import annotations

from ..rendering import estimators as reference
from . import falls_back_to
from . import sampling as fast_sampling

__all__ = ["estimate_uniform", "estimate_cosine"]


@falls_back_to(reference.estimate_uniform)
def estimate_uniform(brdf, radiance, n, rng):
    """Fast :func:`fgraphics.rendering.estimators.estimate_uniform` (Notes: §4.2.1)."""
    return reference.uniform_with(fast_sampling.sample_uniform_hemisphere, brdf, radiance, n, rng)


@falls_back_to(reference.estimate_cosine)
def estimate_cosine(brdf, radiance, n, rng):
    """Fast :func:`fgraphics.rendering.estimators.estimate_cosine` (Notes: §4.2.1)."""
    return reference.cosine_with(fast_sampling.sample_cosine_hemisphere, brdf, radiance, n, rng)
