"""warps: 10⁷ uniform [0, 1)² samples warped to directions (Notes §4.2.1) — the numpy reference and the drjit fast
path against Mitsuba 3's own ``mi.warp`` in its LLVM variant (the anchor; conversions from numpy included)."""

import numpy as np

from fgraphics import fast
from fgraphics.fast import sampling as fast_sampling
from fgraphics.rendering import sampling

from . import Benchmark, Implementation, requires

SIZE = 10_000_000


def setup():
    return (np.random.default_rng(0).uniform(size=(SIZE, 2)),)


def _mitsuba_available():
    ok, why = requires("mitsuba")()
    return (ok, why) if not ok else fast.available()


def _mitsuba(name):
    def run(u):
        import mitsuba as mi

        if mi.variant() != "llvm_ad_rgb":
            mi.set_variant("llvm_ad_rgb")
        w = getattr(mi.warp, name)(mi.Point2f(u[:, 0].astype(np.float32), u[:, 1].astype(np.float32)))
        return np.stack([np.asarray(w.x), np.asarray(w.y), np.asarray(w.z)], -1)

    return run


def _bench(name, ours, fast_ours, mitsuba_name):
    return Benchmark(name, SIZE, setup, (
        Implementation("mitsuba", "anchor", _mitsuba(mitsuba_name), _mitsuba_available),
        Implementation("fgraphics", "ours", ours),
        Implementation("fgraphics.fast", "ours", fast_ours, fast.available),
        Implementation("fgraphics.fast[float32]", "ours", lambda u: fast_ours(u, precision="float32"),
                       fast.available)), f"{name}: 10⁷ directions")


BENCHMARKS = (
    _bench("warp_cosine_hemisphere", sampling.sample_cosine_hemisphere, fast_sampling.sample_cosine_hemisphere,
           "square_to_cosine_hemisphere"),
    _bench("warp_uniform_sphere", sampling.sample_uniform_sphere, fast_sampling.sample_uniform_sphere,
           "square_to_uniform_sphere"),
)
