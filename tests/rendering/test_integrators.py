"""The numpy reference renderer: closed forms (the glowing box, the furnace), the geometry term, and Mitsuba 3
side by side under the per-pixel Welch test (docs/errata.md E4.2-1, E4.2-4..6 for the notes' slips)."""

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st
from numpy.testing import assert_allclose

from fgraphics.rendering import integrators as ig
from fgraphics.rendering import scene as sc
from fgraphics.rendering import validation as V

from .mitsuba_setup import mitsuba

RHO, LE = 0.6, 0.5


def _scenes():
    mitsuba()
    from fgraphics.rendering import scenes as ms

    return ms


@pytest.mark.notes("sec-4.1.3-rendering-equation")
def test_geometry_term_closed_form():
    # two patches facing each other at distance 2: cos θ_i = cos θ_s = 1, G = 1/4; tilted by 60°: G = ½ · ¼
    x, n = np.zeros(3), np.array([0, 0, 1.0])
    y, m = np.array([0, 0, 2.0]), np.array([0, 0, -1.0])
    assert_allclose(ig.geometry_term(x, n, y, m), 0.25)
    tilted = np.array([np.sin(np.pi / 3), 0, -np.cos(np.pi / 3)])
    assert_allclose(ig.geometry_term(x, n, y, tilted), 0.125)
    assert ig.geometry_term(x, n, y, -m) == 0.0  # the far patch faces away
    assert ig.geometry_term(x, n, y, m, visible=0.0) == 0.0
    with pytest.raises(ValueError, match="coincide"):
        ig.geometry_term(x, n, x, m)


unit = st.tuples(*[st.floats(-1, 1)] * 3).filter(lambda t: 0.1 < np.linalg.norm(t))


@given(unit, unit, unit, unit)
def test_geometry_term_is_symmetric(a, b, na, nb):
    # G(x, x') = G(x', x): the area form is reciprocal (§4.1.3)
    x, y = np.array(a) * 2, np.array(b) * 2 + np.array([5.0, 0, 0])
    na, nb = np.array(na) / np.linalg.norm(na), np.array(nb) / np.linalg.norm(nb)
    assert_allclose(ig.geometry_term(x, na, y, nb), ig.geometry_term(y, nb, x, na), rtol=1e-14)


@pytest.mark.notes("def-4.2.1", "def-4.2.2", "sec-4.2.2-path-tracing", "sec-4.2.2-recursive-ray-tracing")
@pytest.mark.parametrize("max_depth", [1, 2, 4])
def test_glowing_box_is_exact_with_cosine_sampling(max_depth):
    # every wall emits L_e and reflects ρ: each vertex adds β L_e with β = ρ^k exactly (cosine sampling's weight
    # is ρ), so every sample of every pixel is L_e Σ ρ^k: zero variance, for path tracing and the recursive tracer
    ms = _scenes()
    s = sc.scene_from_mitsuba(ms.glowing_box(4, RHO, LE))
    rho = float(s.reflectance[0, 0])  # Mitsuba stores ρ in float32
    exact = ms.glowing_box_radiance(rho, LE, max_depth)
    for image in (ig.render(s, "path", 4, max_depth=max_depth, strategy="bsdf"),
                  ig.render(s, "recursive", 2, max_depth=max_depth, N=3, strategy="bsdf")):
        assert_allclose(image.mean, exact, rtol=1e-12)
        assert np.all(image.variance < 1e-24)


@pytest.mark.parametrize("strategy", ["emitter", "mis"])
def test_glowing_box_with_shadow_rays_is_unbiased(strategy):
    ms = _scenes()
    s = sc.scene_from_mitsuba(ms.glowing_box(4, RHO, LE))
    exact = ms.glowing_box_radiance(float(s.reflectance[0, 0]), LE, 3)
    image = ig.render(s, "path", 512, max_depth=3, strategy=strategy, seed=3)
    mean, se = image.mean.mean(), np.sqrt(image.variance.sum() / 3) / 16
    assert abs(mean - exact) < 4 * se, (mean, se, exact)  # a 4σ z-test on the image mean


def test_furnace_shows_the_albedo():
    # a convex diffuse sphere in a unit environment: every scattered ray escapes, L = ρ at every depth
    ms = _scenes()
    albedo = (0.3, 0.5, 0.7)
    s = sc.scene_from_mitsuba(ms.furnace(16, albedo))
    image = ig.render(s, "path", 8, max_depth=6, strategy="bsdf")
    centre = image.mean[6:10, 6:10]  # fully covered by the sphere
    assert_allclose(centre, np.broadcast_to(np.array(albedo, dtype=np.float32), centre.shape), rtol=1e-6)
    assert_allclose(image.mean[0, 0], 1.0)  # the corner sees the environment


def test_seeded_and_tiled_render_is_reproducible():
    ms = _scenes()
    s = sc.scene_from_mitsuba(ms.cornell_box(8))
    a = ig.render(s, "path", 4, seed=5, max_depth=3)
    b = ig.render(s, "path", 4, seed=5, max_depth=3)
    assert np.array_equal(a.mean, b.mean) and np.array_equal(a.variance, b.variance)
    assert np.all(np.isfinite(a.mean)) and np.all(a.variance >= 0)
    assert np.isinf(ig.render(s, "direct", 1).variance).all()  # one sample: no variance estimate


def test_bad_arguments_raise():
    ms = _scenes()
    s = sc.scene_from_mitsuba(ms.cornell_box(4))
    for kwargs, match in ((dict(spp=0), "spp"), (dict(integrator="photon"), "integrator"),
                          (dict(strategy="nee"), "strategy"), (dict(N=2), "recursive"),
                          (dict(integrator="recursive", N=8, max_depth=8), "max_rays"),
                          (dict(integrator="recursive", strategy="mis"), "recursive tracer"),
                          (dict(color="hsv"), "color"), (dict(ao_distance=0.0), "ao_distance")):
        with pytest.raises(ValueError, match=match):
            ig.render(s, **kwargs)
    with pytest.raises(ValueError, match="Scene"):
        ig.render(ms.cornell_box(4))


# ------------------------------------------------------------------------------------- against Mitsuba 3


def _against_mitsuba(scene_dict, ours: dict, theirs: dict, spp=256, mitsuba_spp=2048, seed=0, floor=False):
    from fgraphics.oracles.mitsuba import render as mr

    image = ig.render(sc.scene_from_mitsuba(scene_dict), spp=spp, color="xyz", seed=seed, **ours)
    reference = mr.render_moments(scene_dict, theirs, mitsuba_spp, seed=seed + 1)
    # Mitsuba's direct and path are our direct and our path with MIS: the same estimators, whose per-sample
    # variance at Mitsuba's spp is a floor of ours (skewed pixels underestimate their own at a few hundred spp)
    same = (ours["integrator"], theirs["type"]) == ("direct", "direct") or (
        ours["integrator"] == "path" and ours.get("strategy") == "mis" and theirs["type"] == "path")
    return V.welch_test(image.mean, image.variance, reference.mean, reference.variance, n_a=spp, n_b=mitsuba_spp,
                        same_estimator=floor or same)


@pytest.mark.notes("def-4.2.1")
def test_direct_illumination_matches_mitsuba_direct():
    ms = _scenes()
    result = _against_mitsuba(ms.cornell_box(16), dict(integrator="direct"), {"type": "direct"})
    assert result.passed, result.summary()


@pytest.mark.notes("def-4.2.2", "sec-4.2.2-path-tracing")
def test_path_tracing_matches_mitsuba_path():
    ms = _scenes()
    # Mitsuba's path: NEE + MIS, Russian roulette from depth 5; max_depth 4 = three bounces on both sides
    result = _against_mitsuba(ms.cornell_box(12), dict(integrator="path", max_depth=4, strategy="mis"),
                              {"type": "path", "max_depth": 4}, spp=128)
    assert result.passed, result.summary()


@pytest.mark.notes("def-4.2.3")
def test_ambient_occlusion_matches_mitsuba_direct_in_a_white_world():
    # all surfaces two-sided white diffuse, a unit constant environment: Mitsuba's direct renders A(x) exactly
    ms = _scenes()
    # AO samples are Bernoulli: where A is small, 256 samples that happen to see few sky rays estimate a variance
    # too small (one pixel: 19/256 against A = 0.145, |z| = 4.3 with our own σ̂). Mitsuba's per-sample variance is
    # taken as a floor of ours — it can only widen the test (the harness's power is shown below)
    result = _against_mitsuba(ms.ao_box(16), dict(integrator="ao"), {"type": "direct"}, floor=True)
    assert result.passed, result.summary()


def test_the_comparison_has_power():
    # a 5% brighter red wall must be detected: Mitsuba against itself at high spp (JIT: fast), then ours
    mi = mitsuba(jit_only=True)
    del mi
    from fgraphics.oracles.mitsuba import render as mr
    from fgraphics.rendering import scenes as ms

    base = mr.render_moments(ms.cornell_box(8), {"type": "direct"}, 16384, seed=1)
    same = mr.render_moments(ms.cornell_box(8), {"type": "direct"}, 16384, seed=2)
    brighter = mr.render_moments(ms.cornell_box(8, red_wall_scale=1.05), {"type": "direct"}, 16384, seed=2)
    assert V.welch_test(same.mean, same.variance, base.mean, base.variance).passed
    assert not V.welch_test(brighter.mean, brighter.variance, base.mean, base.variance).passed


# (id, scene, ours, Mitsuba's, the notes items, spp and Mitsuba's spp at 12² pixels in the default suite — None:
# the slow tier only). The slow tier runs every row again at 24², 512/4096 spp. False failures over 10 seeds at the
# default sizes (measured): 0/10 each; the recursive tracer 0/30 at 512/2048 (2/20 at 256/2048: its emitter-sampled
# pixels are skewed, and few samples underestimate their σ).
_MORE_SCENES = [
    ("cornell-path-rr", "cornell", dict(integrator="path", max_depth=6, strategy="mis", rr_depth=5),
     {"type": "path", "max_depth": 6}, ("def-4.2.2", "sec-4.2.2-path-tracing"), (128, 1024)),
    # the notes' accurate direct lighting alone, without MIS's BSDF half: its 1/r² tails false-fail 1 seed in 10
    # at 12² and 512 spp. The recursive tracer below samples the emitter the same way in the default suite.
    ("cornell-path-emitter-rr", "cornell", dict(integrator="path", max_depth=6, strategy="emitter", rr_depth=5),
     {"type": "path", "max_depth": 6}, ("def-4.2.2", "sec-4.2.2-path-tracing"), None),
    ("cornell-recursive", "cornell", dict(integrator="recursive", max_depth=3, N=3, strategy="emitter"),
     {"type": "path", "max_depth": 3}, ("sec-4.2.2-recursive-ray-tracing",), (512, 2048)),
    # the mirror seen directly and its reflections of the lit room (longer paths add caustics — floor → mirror →
    # light, found only by BSDF sampling — whose heavy-tailed pixel estimates the z-test cannot judge at this spp)
    ("mirror-direct", "mirror", dict(integrator="direct"), {"type": "direct"}, ("sec-4.1.2-mirror-brdf", "def-4.2.1"),
     (128, 1024)),
    # the lobe on Mitsuba's side is the oracle's own BSDF (oracle_lobe: the notes' f_r, cosine-sampled)
    ("lobe-path", "lobe", dict(integrator="path", max_depth=5, strategy="mis"), {"type": "path", "max_depth": 5},
     ("def-4.1.6", "def-4.2.2"), (128, 1024)),
    ("furnace-path", "furnace", dict(integrator="path", max_depth=5, strategy="mis"), {"type": "path", "max_depth": 5},
     ("def-4.2.2",), (128, 1024)),
]


def _more_scenes():
    for id, name, ours, theirs, notes, default in _MORE_SCENES:
        if default is not None:
            yield pytest.param(name, ours, theirs, 12, *default, id=f"{id}-12", marks=pytest.mark.notes(*notes))
        # 24²: at 16² Mitsuba's 99.75% bar lets no pixel fail, and the mirror's heavy-tailed direct light put one
        # pixel 3σ high on our side and 3σ low on Mitsuba's (|z| = 4.25; at 16384 and 65536 spp both agree there)
        yield pytest.param(name, ours, theirs, 24, 512, 4096, id=f"{id}-24", marks=pytest.mark.slow)


@pytest.mark.parametrize("name,ours,theirs,size,spp,mitsuba_spp", list(_more_scenes()))
def test_more_scenes_match_mitsuba(name, ours, theirs, size, spp, mitsuba_spp):
    mitsuba(jit_only=name == "lobe")
    from fgraphics.oracles.mitsuba import lobe
    from fgraphics.rendering import scenes as ms

    if name == "lobe":
        lobe.register()
    d = ms.lobe_box(size, bsdf="oracle_lobe") if name == "lobe" else ms.SCENES[name](size)
    result = _against_mitsuba(d, ours, theirs, spp=spp, mitsuba_spp=mitsuba_spp)
    assert result.passed, result.summary()


@pytest.mark.slow
def test_ours_detects_a_brighter_wall():
    mitsuba(jit_only=True)
    from fgraphics.oracles.mitsuba import render as mr
    from fgraphics.rendering import scenes as ms

    image = ig.render(sc.scene_from_mitsuba(ms.cornell_box(8, red_wall_scale=1.05)), "direct", 8192, color="xyz")
    reference = mr.render_moments(ms.cornell_box(8), {"type": "direct"}, 16384)
    assert not V.welch_test(image.mean, image.variance, reference.mean, reference.variance).passed


# ------------------------------------------------------------------------ errata of §4.2 and §4.2.2 (docs/errata.md)


@pytest.mark.notes("def-4.2.1")
def test_erratum_direct_illumination_needs_the_cosine():
    # E4.2-1: the notes' ∫ f_r L_e dω_i has no cos θ_i. Under a unit environment a diffuse surface would then
    # reflect ∫ (ρ/π) dω = 2ρ — more light than arrives. The renderer (with the cosine) shows ρ, exactly.
    from scipy import integrate

    ms = _scenes()
    albedo = (0.3, 0.5, 0.7)
    s = sc.scene_from_mitsuba(ms.furnace(16, albedo))
    image = ig.render(s, "direct", 8, strategy="bsdf")
    rho = float(np.float32(albedo[0]))  # Mitsuba stores ρ in float32
    printed, _ = integrate.dblquad(lambda t, p: rho / np.pi * np.sin(t), 0, 2 * np.pi, 0, np.pi / 2)
    assert_allclose(printed, 2 * rho, rtol=1e-10)
    assert_allclose(image.mean[8, 8, 0], rho, rtol=1e-6)


@pytest.mark.notes("def-4.1.6", "sec-4.2.2-path-tracing")
@pytest.mark.parametrize("theta_o", [0.0, 1.0])
def test_the_lobe_s_sampled_weight_has_the_lobe_s_albedo(theta_o):
    # the renderer's lobe sampling (around R(ω_r), weight 2πρ cos θ_i/(n + 1)) averages to the directional albedo
    # ∫ ρ (R(ω_i)·ω_r)ⁿ cos θ_i dω_i: 2πρ/(n + 2) at normal incidence, by quadrature (written here) at 57°. The
    # image comparisons cannot see a lobe error (a halved weight passes the golden and live lobe renders)
    from scipy import integrate

    rho, n_lobe = 1.2, 7.0
    camera = sc.Camera(np.eye(4), 40.0, 2, 2)
    s = sc.Scene(np.array([[[-1.0, -1, 0], [1, -1, 0], [0, 1, 0]]]), [0], ("lobe",), [sc.MATERIALS.index("lobe")],
                 [[rho] * 3], [n_lobe], [False], [[0.0] * 3], [0.0] * 3, camera)
    P = 200_000
    normal = np.tile([0.0, 0, 1], (P, 1))
    wo = np.tile([np.sin(theta_o), 0, np.cos(theta_o)], (P, 1))
    _, weight, _, _ = ig.Renderer(s).sample_bsdf(np.zeros(P, dtype=int), normal, wo,
                                                 np.random.default_rng(1).uniform(size=(P, 2)))
    mean, se = weight[:, 0].mean(), weight[:, 0].std() / np.sqrt(P)
    r = np.array([-np.sin(theta_o), 0, np.cos(theta_o)])  # R(ω_r): the mirror direction

    def f_cos(t, p):  # ρ max(ω_i·R(ω_r), 0)ⁿ cos θ_i sin θ_i (the solid angle's sin θ)
        w = np.array([np.sin(t) * np.cos(p), np.sin(t) * np.sin(p), np.cos(t)])
        return rho * max(w @ r, 0.0) ** n_lobe * np.cos(t) * np.sin(t)

    albedo, _ = integrate.dblquad(f_cos, 0, 2 * np.pi, 0, np.pi / 2, epsabs=1e-11)
    if theta_o == 0:
        assert_allclose(albedo, 2 * np.pi * rho / (n_lobe + 2), rtol=1e-9)
    assert abs(mean - albedo) < 4 * se, (mean, se, albedo)  # a 4σ z-test


def _floor_point(renderer, n_rays, rng):
    """Cosine-sampled scatter rays from the centre of the glowing box's floor: ω, their hits and the normals."""
    s = renderer.scene
    x = np.tile([0.0, -1.0 + 1e-9, 0.0], (n_rays, 1))
    n = np.tile([0.0, 1.0, 0.0], (n_rays, 1))
    floor = int(np.flatnonzero(np.abs(s.triangles[:, :, 1] + 1).max(axis=1) < 1e-9)[0])
    tri = np.full(n_rays, floor)
    wi, weight, pdf, _ = renderer.sample_bsdf(tri, n, n.copy(), rng.uniform(size=(n_rays, 2)))
    from fgraphics.rendering import raycast

    hit = raycast.intersect(renderer.bvh, x, wi, ignore=tri)
    assert hit.valid.all()  # the box is closed
    return x, n, wi, weight, pdf, s.normals[hit.triangle]


@pytest.mark.notes("sec-4.2.2-recursive-ray-tracing")
def test_erratum_recursive_cosine_is_taken_at_the_scattering_point():
    # E4.2-4: the pseudocode weighs each scatter ray by n̂·ω_i with n̂ returned by scene.intersect — the normal at
    # the next hit x', which faces back towards x, so n̂(x')·ω_i < 0. One bounce in the glowing box from the floor:
    # the correct term f_r L cos θ_i / p = ρ L_e; the printed one has the wrong sign and the wrong size.
    ms = _scenes()
    renderer = ig.Renderer(sc.scene_from_mitsuba(ms.glowing_box(4, RHO, LE)))
    rng = np.random.default_rng(0)
    x, n, wi, weight, pdf, n_next = _floor_point(renderer, 20_000, rng)
    rho = renderer.scene.reflectance[0, 0]
    correct = np.mean(rho / np.pi * LE * np.einsum("ij,ij->i", n, wi) / pdf)
    printed = np.mean(rho / np.pi * LE * np.einsum("ij,ij->i", n_next, wi) / pdf)
    assert_allclose(correct, rho * LE, rtol=1e-12)  # cosine sampling: every term is ρ L_e
    assert printed < 0 and abs(printed - rho * LE) > 0.5


@pytest.mark.notes("sec-4.2.2-recursive-ray-tracing", "sec-4.2.2-path-tracing")
def test_erratum_emitters_reflect_and_the_sky_shines():
    # E4.2-5: "if (M = 0 || is_emissive(O)) return L_e" stops at an emitter, and "if (O' = null) continue" drops
    # rays that escape. In the glowing box (every wall emits) the printed recursion returns L_e at any depth; the
    # rendering equation (and Mitsuba) gives L_e Σ ρ^k. In the furnace the printed form would render the sphere
    # black; the environment lights it to ρ.
    ms = _scenes()
    s = sc.scene_from_mitsuba(ms.glowing_box(4, RHO, LE))
    rho = float(s.reflectance[0, 0])
    deep = ig.render(s, "recursive", 2, max_depth=4, N=2, strategy="bsdf")
    assert_allclose(deep.mean, ms.glowing_box_radiance(rho, LE, 4), rtol=1e-12)
    assert not np.allclose(deep.mean, LE)
    furnace = ig.render(sc.scene_from_mitsuba(ms.furnace(16)), "recursive", 2, max_depth=3, N=2, strategy="bsdf")
    assert_allclose(furnace.mean[8, 8], np.float32([0.3, 0.5, 0.7]), rtol=1e-6)


@pytest.mark.notes("sec-4.2.2-recursive-ray-tracing", "def-4.2.1")
def test_erratum_shadow_rays_weigh_the_light_by_brdf_and_geometry():
    # E4.2-6: the accurate-direct-lighting loop adds L_e(ℓ.x, ·) for every light — the light's radiance itself,
    # the same at every point and for every BRDF. The direct light is ∫ f_r L_e G V dA: it depends on where x is.
    # On the Cornell box's floor (ρ ≈ 0.89 red) the reflected direct light is ~0.5, not the light's 18.4, and it
    # falls off from the floor's centre to its corner.
    ms = _scenes()
    renderer = ig.Renderer(sc.scene_from_mitsuba(ms.cornell_box(4)))
    rng = np.random.default_rng(1)
    s = renderer.scene
    floor = int(np.flatnonzero(s.shape == s.shape_ids.index("floor"))[0])
    values = []
    for point in ([0.0, -1.0, 0.0], [0.9, -1.0, 0.9]):
        x = np.tile(point, (40_000, 1))
        n = np.tile([0.0, 1.0, 0.0], (40_000, 1))
        tri = np.full(40_000, floor)
        wl, pl, Ll, visible = renderer.sample_emitter(x, tri, rng)
        f = renderer.bsdf(tri, n, wl, n)
        cos_i = np.maximum(np.einsum("ij,ij->i", n, wl), 0)
        values.append(np.mean(np.where((visible & (pl > 0))[:, None], f * Ll * (cos_i / np.maximum(pl, 1e-300))[:, None],
                                       0.0), axis=0)[0])
    printed = s.emission[s.shape_ids.index("light"), 0]
    assert values[0] < 0.1 * printed and values[1] < 0.7 * values[0]


def test_peak_memory_is_bounded_by_the_tile():
    # the renderer's numpy allocations (tracemalloc sees them) grow with max_rays, not with the image: a quarter
    # of the tile, a quarter of the peak, give or take the scene's fixed arrays; about 4 KB per ray
    import tracemalloc

    s = sc.scene_from_mitsuba(_scenes().cornell_box(32))  # 16 384 camera rays: several tiles of either size
    peaks = {}
    for max_rays in (2**11, 2**13):
        tracemalloc.start()
        ig.render(s, "path", 16, max_depth=4, max_rays=max_rays)
        peaks[max_rays] = tracemalloc.get_traced_memory()[1]
        tracemalloc.stop()
    assert peaks[2**13] > 2.5 * peaks[2**11]
    assert peaks[2**13] < 8192 * 2**13  # under 8 KB per ray of the tile


@pytest.mark.notes("sec-4.2.2-path-tracing", "def-4.2.1", "def-4.2.3")
@pytest.mark.parametrize("integrator", ["direct", "path", "ao"])
def test_a_scaled_scene_renders_the_same_image(integrator):
    # radiance does not depend on the scene's size: the Cornell box × s (camera and clip distances with it) gives
    # the same image from the same seed, for s from 1e-140 to 1e140 — as far as its areas (∝ s², in the emitter
    # pdf) stay float64. Before, the scene's normals came out 0 past 1e±100 (‖e1 × e2‖ overflowed): a black image
    import dataclasses

    s = sc.scene_from_mitsuba(_scenes().cornell_box(8))
    one = ig.render(s, integrator, 4, seed=5, max_depth=3)
    for k in (1e-140, 1e140):
        M = np.array(s.camera.to_world, float)
        M[:3, 3] *= k
        camera = dataclasses.replace(s.camera, to_world=M, near_clip=s.camera.near_clip * k,
                                     far_clip=s.camera.far_clip * k)
        scaled = ig.render(dataclasses.replace(s, triangles=s.triangles * k, camera=camera), integrator, 4, seed=5,
                           max_depth=3)
        assert_allclose(scaled.mean, one.mean, atol=1e-13)
