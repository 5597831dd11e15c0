"""estimators: 10⁷-sample uniform, cosine, stratified, lobe, emitter, MIS and AO estimates (Notes §4.2.1,
Def 4.2.3) — the numpy reference (the anchor) against the fast path (drjit warps; the integrand stays numpy)."""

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

LIGHT = estimators.AreaLight(np.array([-0.2, -0.2, 1.0]), np.array([0, 0.4, 0]), np.array([0.4, 0, 0.0]), 10.0)
SIDE = 3162  # stratified: a 3162² grid, 10⁷ samples


def _others(module):
    f = lambda wi: brdf.diffuse(0.5, wi, np.broadcast_to([0.0, 0, 1], wi.shape))  # noqa: E731
    lobe = lambda wi: brdf.lobe(0.4, 10.0, wi, np.broadcast_to([0.0, 0, 1], wi.shape))  # noqa: E731
    sky = lambda wi: 1 + 4 * wi[..., 0] ** 2  # noqa: E731
    rng = lambda: np.random.default_rng(0)  # noqa: E731
    return {
        "stratified": lambda: module.estimate_stratified(f, sky, SIDE, SIDE, rng()),
        "lobe": lambda: module.estimate_lobe(lobe, sky, np.array([0.0, 0, 1]), 10.0, SIZE, rng()),
        "emitter": lambda: module.estimate_emitter(f, LIGHT, SIZE, rng()),
        "mis": lambda: module.estimate_mis(f, LIGHT, SIZE // 2, rng()),
        "ao": lambda: module.ambient_occlusion(lambda wi: wi[..., 0] > -0.5, SIZE, rng()),
    }


BENCHMARKS += tuple(
    Benchmark(f"estimator_{name}", SIZE, lambda: (), (
        Implementation("fgraphics", "anchor", _others(estimators)[name]),
        Implementation("fgraphics.fast", "ours", _others(fast_estimators)[name], fast.available),
    ), f"the {name} estimator, 10⁷ samples (MIS: 5·10⁶ per technique)")
    for name in ("stratified", "lobe", "emitter", "mis", "ao")
)
