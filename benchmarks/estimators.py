"""estimators: 10⁷-sample uniform and cosine estimates of a diffuse BRDF under a smooth sky (Notes §4.2.1) — the
numpy reference (the anchor) against the fast path (drjit warps; the integrand stays numpy)."""

import numpy as np

from fgraphics import fast
from fgraphics.fast import estimators as fast_estimators
from fgraphics.rendering import brdf
from fgraphics.rendering import estimators

from . import Benchmark, Implementation

SIZE = 10_000_000


def setup():
    f = lambda wi: brdf.diffuse(0.5, wi, np.broadcast_to([0.0, 0, 1], wi.shape))  # noqa: E731
    sky = lambda wi: 1 + 4 * wi[..., 0] ** 2  # noqa: E731
    return f, sky


def _run(estimator):
    return lambda f, sky: estimator(f, sky, SIZE, np.random.default_rng(0))


BENCHMARKS = tuple(
    Benchmark(f"estimator_{name}", SIZE, setup, (
        Implementation("fgraphics", "anchor", _run(getattr(estimators, f"estimate_{name}"))),
        Implementation("fgraphics.fast", "ours", _run(getattr(fast_estimators, f"estimate_{name}")), fast.available),
    ), f"the {name} estimator, 10⁷ samples")
    for name in ("uniform", "cosine")
)
