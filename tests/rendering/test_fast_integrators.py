"""The rendering fast path: our estimators as Mitsuba integrators (fg_path, fg_direct, fg_ao, fg_recursive) and
the notes' lobe as a Mitsuba BSDF (fg_lobe), against the numpy reference."""

import numpy as np
import pytest
from numpy.testing import assert_allclose

from fgraphics.rendering import brdf
from fgraphics.rendering import integrators as ig
from fgraphics.rendering import scene as sc
from fgraphics.rendering import validation as V

from .mitsuba_setup import mitsuba


@pytest.fixture
def mi(fast_backend):
    return mitsuba(jit_only=True)


def test_fg_lobe_evaluates_the_notes_lobe(mi):
    rng = np.random.default_rng(0)
    bsdf = mi.load_dict({"type": "fg_lobe", "rho": 0.9, "exponent": 6.0})
    wr = np.array([0.3, -0.2, np.sqrt(1 - 0.13)])
    wi = rng.normal(size=(200, 3))
    wi[:, 2] = np.abs(wi[:, 2])
    wi /= np.linalg.norm(wi, axis=1, keepdims=True)
    si = mi.SurfaceInteraction3f()
    si.wi = mi.Vector3f(*(float(c) for c in wr))
    value = np.array(bsdf.eval(mi.BSDFContext(), si, mi.Vector3f(wi[:, 0], wi[:, 1], wi[:, 2])))[0]
    # Mitsuba's eval includes cos θ_i; float32 arithmetic: 1e-6 relative
    assert_allclose(value, brdf.lobe(0.9, 6.0, wi, np.broadcast_to(wr, wi.shape)) * wi[:, 2], rtol=2e-5, atol=1e-7)
    u = rng.uniform(size=(200, 2))
    bs, weight = bsdf.sample(mi.BSDFContext(), si, mi.Float(0.5), mi.Point2f(u[:, 0], u[:, 1]))
    wo = np.array(bs.wo).T
    f = bsdf.eval(mi.BSDFContext(), si, bs.wo)
    ok = np.array(bs.pdf) > 0
    assert_allclose(np.array(weight)[0][ok], (np.array(f)[0] / np.array(bs.pdf))[ok], rtol=1e-4)
    assert_allclose(np.array(bsdf.pdf(mi.BSDFContext(), si, bs.wo))[ok], np.array(bs.pdf)[ok], rtol=1e-4)
    assert np.all(np.abs(np.linalg.norm(wo, axis=1) - 1) < 1e-5)


def _compare(mi, scene_dict, ours: dict, theirs: dict, spp=128, mitsuba_spp=2048, same_estimator=False):
    from fgraphics.oracles.mitsuba import render as mr

    image = ig.render(sc.scene_from_mitsuba(scene_dict), spp=spp, color="xyz", **ours)
    fast = mr.render_moments(scene_dict, theirs, mitsuba_spp, seed=3)
    return V.welch_test(image.mean, image.variance, fast.mean, fast.variance, n_a=spp, n_b=mitsuba_spp,
                        same_estimator=same_estimator)


@pytest.mark.notes("sec-4.2.2-path-tracing")
@pytest.mark.parametrize("strategy", ["emitter", "mis"])
def test_fg_path_matches_the_reference(mi, strategy):
    from fgraphics.rendering import scenes as ms

    result = _compare(mi, ms.cornell_box(12), dict(integrator="path", max_depth=4, strategy=strategy),
                      {"type": "fg_path", "max_depth": 4, "strategy": strategy})
    assert result.passed, result.summary()


@pytest.mark.notes("def-4.2.1")
def test_fg_direct_matches_the_reference_on_the_lobe(mi):
    from fgraphics.rendering import scenes as ms

    result = _compare(mi, ms.lobe_box(12), dict(integrator="direct"), {"type": "fg_direct"})
    assert result.passed, result.summary()


@pytest.mark.notes("def-4.2.3")
def test_fg_ao_matches_the_reference(mi):
    from fgraphics.rendering import scenes as ms

    result = _compare(mi, ms.cornell_box(16), dict(integrator="ao"), {"type": "fg_ao"})
    assert result.passed, result.summary()


def test_fg_path_in_the_glowing_box_is_exact(mi):
    from fgraphics.oracles.mitsuba import render as mr
    from fgraphics.rendering import scenes as ms

    image = mr.render_moments(ms.glowing_box(4, 0.6, 0.5), {"type": "fg_path", "max_depth": 4, "strategy": "bsdf",
                                                            "rr_depth": -1}, 16)
    exact = ms.glowing_box_radiance(0.6, 0.5, 4)
    assert_allclose(image.mean, V.xyz_from_rgb(np.full(3, exact)) * np.ones((4, 4, 1)), rtol=2e-5)  # float32


@pytest.mark.notes("sec-4.2.2-recursive-ray-tracing")
@pytest.mark.parametrize("N,max_depth", [(3, 3), (2, 4)])
def test_fg_recursive_in_the_glowing_box_is_exact(mi, N, max_depth):
    # every branch of the tree gathers L_e ρ^k at depth k: the average of the N^(M−1) leaves is the closed form
    from fgraphics.oracles.mitsuba import render as mr
    from fgraphics.rendering import scenes as ms

    image = mr.render_moments(ms.glowing_box(4, 0.6, 0.5), {"type": "fg_recursive", "max_depth": max_depth, "N": N,
                                                            "strategy": "bsdf"}, 16)
    exact = ms.glowing_box_radiance(0.6, 0.5, max_depth)
    assert_allclose(image.mean, V.xyz_from_rgb(np.full(3, exact)) * np.ones((4, 4, 1)), rtol=2e-5)  # float32


@pytest.mark.notes("sec-4.2.2-recursive-ray-tracing")
@pytest.mark.parametrize("strategy", ["bsdf", "emitter"])
def test_fg_recursive_matches_the_reference(mi, strategy):
    from fgraphics.rendering import scenes as ms

    # the same estimator on both sides: without a light-sampling strategy most samples of a dim pixel miss the
    # light, and 64 samples estimate its variance far too low; fg_recursive's 1024 samples give the floor
    result = _compare(mi, ms.cornell_box(10), dict(integrator="recursive", max_depth=3, N=2, strategy=strategy),
                      {"type": "fg_recursive", "max_depth": 3, "N": 2, "strategy": strategy}, spp=64,
                      mitsuba_spp=1024, same_estimator=True)
    assert result.passed, result.summary()


def test_bad_plugin_parameters_raise(mi):
    with pytest.raises(Exception, match="strategy"):
        mi.load_dict({"type": "fg_path", "strategy": "nee"})
    with pytest.raises(Exception, match="strategy"):
        mi.load_dict({"type": "fg_recursive", "strategy": "mis"})
    with pytest.raises(Exception, match="at most"):
        mi.load_dict({"type": "fg_recursive", "N": 4, "max_depth": 6})
    with pytest.raises(Exception, match="ρ ≥ 0"):
        mi.load_dict({"type": "fg_lobe", "rho": -1.0})
