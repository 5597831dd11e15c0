"""render_cornell: the Cornell box at 256², 64 spp, depth 5 and depth 2 (Notes §4.2.2) — our estimators as Mitsuba
integrators (``fg_path``, MIS) against Mitsuba's own ``path`` at the same depth (the anchor), both on
``llvm_ad_rgb``; and the numpy reference on a 64², 16 spp version (the work per sample is the same, so its
samples per second compare across sizes)."""

import numpy as np

from fgraphics import fast

from . import Benchmark, Implementation, requires

SIZE, SPP = 256, 64


def available():
    ok, why = requires("mitsuba")()
    return (ok, why) if not ok else fast.available()


def setup():
    return ()


def mitsuba_renderer(integrator: dict, size=SIZE, spp=SPP):
    def run():
        import mitsuba as mi

        mi.set_variant("llvm_ad_rgb")
        from fgraphics.fast import integrators
        from fgraphics.rendering import scenes as mitsuba_scenes

        integrators.register()
        scene = mi.load_dict({**mitsuba_scenes.cornell_box(size), "integrator": integrator}, optimize=False)
        return np.asarray(mi.render(scene, spp=spp, seed=0))

    return run


def numpy_renderer(max_depth: int, size=64, spp=16):
    def run():
        import mitsuba as mi

        mi.set_variant("scalar_rgb")
        from fgraphics.rendering import integrators, scene
        from fgraphics.rendering import scenes as mitsuba_scenes

        s = scene.scene_from_mitsuba(mitsuba_scenes.cornell_box(size))
        return integrators.render(s, "path", spp, max_depth=max_depth, strategy="mis", rr_depth=5).mean

    return run


def _bench(depth):
    samples = SIZE * SIZE * SPP
    return Benchmark(f"render_cornell_depth{depth}", samples, setup, (
        Implementation("mitsuba", "anchor", mitsuba_renderer({"type": "path", "max_depth": depth}), available),
        Implementation("fgraphics.fast", "ours", mitsuba_renderer({"type": "fg_path", "max_depth": depth, "strategy": "mis"}),
                       available)), f"Cornell box {SIZE}², {SPP} spp, max_depth {depth}")


def _bench_numpy(depth):
    return Benchmark(f"render_cornell_numpy_depth{depth}", 64 * 64 * 16, setup, (
        Implementation("mitsuba", "anchor", mitsuba_renderer({"type": "path", "max_depth": depth}, 64, 16), available),
        Implementation("fgraphics", "ours", numpy_renderer(depth), requires("mitsuba"))),
        f"Cornell box 64², 16 spp, max_depth {depth}: the numpy reference's samples per second", memory=True)


BENCHMARKS = (_bench(5), _bench(2), _bench_numpy(5))
