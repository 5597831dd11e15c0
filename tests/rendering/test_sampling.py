"""Samplers: χ² goodness of fit with Mitsuba's harness (and a wrong pdf that must fail), inverses, normalisation,
equality with Mitsuba's warps, bad input."""

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st
from numpy.testing import assert_allclose

from fgraphics import fast
from fgraphics.rendering import sampling as S


def chi2(sample, pdf, tmp_path, monkeypatch, **options):
    """Mitsuba's ChiSquareTest (SphericalDomain) on numpy sampler/pdf; needs an LLVM variant (checked first)."""
    ok, why = fast.available()
    if not ok:
        pytest.skip(f"Mitsuba's χ² harness needs a JIT variant: {why}")
    mi = pytest.importorskip("mitsuba")
    mi.set_variant("llvm_ad_rgb")
    from mitsuba.chi2 import ChiSquareTest, SphericalDomain

    monkeypatch.chdir(tmp_path)  # a rejection writes chi2_data.py

    def sample_func(u):
        U = np.clip(np.stack([np.array(u.x), np.array(u.y)], -1).astype(np.float64), 0, 1)
        w = sample(U)
        return mi.Vector3f(w[:, 0], w[:, 1], w[:, 2])

    def pdf_func(w):
        W = np.stack([np.array(w.x), np.array(w.y), np.array(w.z)], -1).astype(np.float64)
        W /= np.linalg.norm(W, axis=1, keepdims=True)
        return mi.Float(pdf(W))

    test = ChiSquareTest(domain=SphericalDomain(), sample_func=sample_func, pdf_func=pdf_func, sample_dim=2,
                         **options)
    return test.run(), test.messages


AXIS = np.array([0.3, -0.2, np.sqrt(1 - 0.13)])

SAMPLERS = {
    "uniform hemisphere": (S.sample_uniform_hemisphere, S.uniform_hemisphere_pdf, {}),
    "cosine hemisphere": (S.sample_cosine_hemisphere, S.cosine_hemisphere_pdf, {}),
    "uniform sphere": (S.sample_uniform_sphere, S.uniform_sphere_pdf, {}),
    "lobe n = 4": (lambda u: S.sample_lobe(u, AXIS, 4.0), lambda w: S.lobe_pdf(w, AXIS, 4.0), {}),
    "lobe n = 40 (peaked)": (lambda u: S.sample_lobe(u, AXIS, 40.0), lambda w: S.lobe_pdf(w, AXIS, 40.0),
                             {"ires": 16}),
}


@pytest.mark.notes("sec-4.2.1-hemisphere-sampling", "sec-4.2.1-uniform-hemisphere-sampling",
                   "sec-4.2.1-sphere-sampling")
@pytest.mark.parametrize("name", SAMPLERS)
def test_samplers_pass_the_chi2_test(name, tmp_path, monkeypatch):
    sample, pdf, options = SAMPLERS[name]
    ok, messages = chi2(sample, pdf, tmp_path, monkeypatch, **options)
    assert ok, messages


@pytest.mark.notes("sec-4.2.1-hemisphere-sampling")
def test_a_wrong_pdf_fails_the_same_test(tmp_path, monkeypatch):
    # the test of the test: cosine samples against the uniform pdf must be rejected
    ok, _ = chi2(S.sample_cosine_hemisphere, S.uniform_hemisphere_pdf, tmp_path, monkeypatch)
    assert not ok


@pytest.mark.notes("sec-4.2.1-hemisphere-sampling", "sec-4.2.1-sphere-sampling")
@given(st.lists(st.tuples(st.floats(0, 1), st.floats(0, 1)), min_size=1, max_size=20))
def test_inverses(us):
    u = np.array(us)
    u = u[(u[:, 0] > 1e-9) & (u[:, 0] < 1 - 1e-9) & (u[:, 1] > 1e-9) & (u[:, 1] < 1 - 1e-9)]
    if len(u) == 0:
        return
    for warp, inverse in ((S.sample_uniform_hemisphere, S.invert_uniform_hemisphere),
                          (S.sample_cosine_hemisphere, S.invert_cosine_hemisphere),
                          (S.sample_uniform_sphere, S.invert_uniform_sphere),
                          (lambda x: S.sample_lobe(x, AXIS, 7.0), lambda w: S.invert_lobe(w, AXIS, 7.0))):
        assert_allclose(inverse(warp(u)), u, atol=1e-9)
        assert_allclose(np.linalg.norm(warp(u), axis=1), 1, atol=1e-12)


@pytest.mark.notes("sec-4.2.1-hemisphere-sampling", "sec-4.1.3-area-sampling")
def test_pdfs_integrate_to_one():
    # midpoint quadrature over (cos θ, φ) of each pdf over the sphere (dω = d cos θ dφ)
    m = 400
    c = (np.arange(m) + 0.5) / m * 2 - 1
    phi = (np.arange(m) + 0.5) / m * 2 * np.pi
    C, P = np.meshgrid(c, phi, indexing="ij")
    s = np.sqrt(1 - C * C)
    W = np.stack([s * np.cos(P), s * np.sin(P), C], -1).reshape(-1, 3)
    dw = (2 / m) * (2 * np.pi / m)
    for name, (_, pdf, _) in SAMPLERS.items():
        tol = 2e-2 if "40" in name else 2e-3  # midpoint rule on a peaked lobe
        assert_allclose(np.sum(pdf(W)) * dw, 1.0, atol=tol, err_msg=name)
    # the triangle's area pdf, converted to solid angle, integrates to the solid angle's measure: ∫ p_ω dω = 1
    rng = np.random.default_rng(0)
    p0, p1, p2 = np.array([-1.0, -1, 2]), np.array([1.0, -1, 2]), np.array([0.0, 1, 2])
    y = S.sample_uniform_triangle(rng.uniform(size=(200_000, 2)), p0, p1, p2)
    n_y = np.array([0, 0, -1.0])
    p_w = S.solid_angle_pdf(S.uniform_triangle_pdf(p0, p1, p2), np.zeros(3), y, n_y)
    # E[1/p_ω] over area samples = the solid angle Ω of the triangle seen from the origin (van Oosterom–Strackee)
    a, b, cc = (p / np.linalg.norm(p) for p in (p0, p1, p2))
    omega = 2 * np.arctan2(abs(np.dot(a, np.cross(b, cc))), 1 + a @ b + b @ cc + cc @ a)
    assert_allclose(np.mean(1 / p_w), omega, rtol=5e-3)  # MC: relative standard error ≈ 1e-3


@pytest.mark.notes("sec-4.1.3-area-sampling")
def test_area_samplers_stay_on_their_shapes():
    rng = np.random.default_rng(1)
    u = rng.uniform(size=(1000, 2))
    x = S.sample_parallelogram(u, np.zeros(3), [2.0, 0, 0], [0.5, 1.0, 0])
    assert np.all(x[:, 2] == 0) and np.all((x[:, 1] >= 0) & (x[:, 1] <= 1))
    assert_allclose(S.parallelogram_pdf([2.0, 0, 0], [0.5, 1.0, 0]), 0.5)
    t = S.sample_uniform_triangle(u, [0, 0, 0.0], [1.0, 0, 0], [0, 1.0, 0])
    assert np.all(t[:, 0] + t[:, 1] <= 1 + 1e-15) and np.all(t >= -1e-15)
    assert_allclose(np.mean(t, axis=0), [1 / 3, 1 / 3, 0], atol=0.02)  # the centroid


@pytest.mark.notes("sec-4.2.1-hemisphere-sampling")
def test_stratified_samples_fill_every_cell():
    u = S.stratified_samples(4, 5, np.random.default_rng(2))
    cells = {(int(a * 4), int(b * 5)) for a, b in u}
    assert len(u) == 20 and len(cells) == 20


@pytest.mark.notes("sec-4.2.1-hemisphere-sampling")
def test_bad_input():
    with pytest.raises(ValueError, match=r"\[0, 1\]"):
        S.sample_cosine_hemisphere([1.5, 0.2])
    with pytest.raises(ValueError, match="unit"):
        S.cosine_hemisphere_pdf([0, 0, 2.0])
    with pytest.raises(ValueError, match="≥ 0"):
        S.sample_lobe([0.1, 0.2], AXIS, -1.0)
    with pytest.raises(ValueError, match="degenerate"):
        S.uniform_triangle_pdf(np.zeros(3), np.ones(3), 2 * np.ones(3))
    with pytest.raises(ValueError, match="edge-on"):
        S.solid_angle_pdf(1.0, np.zeros(3), [1.0, 0, 0], [0, 0, 1.0])
    with pytest.raises(ValueError, match="positive"):
        S.stratified_samples(0, 3, np.random.default_rng(0))


@pytest.mark.notes("sec-4.2.1-hemisphere-sampling", "sec-4.2.1-sphere-sampling")
def test_fast_warps_agree(fast_backend):
    from fgraphics.fast import sampling as F

    u = np.random.default_rng(3).uniform(size=(10_000, 2))
    for name in ("sample_uniform_hemisphere", "sample_cosine_hemisphere", "sample_uniform_sphere"):
        assert_allclose(getattr(F, name)(u), getattr(S, name)(u), atol=1e-12, err_msg=name)
        # float32: √(1 − z²) near the poles and the horizon keeps only half the digits: ≈ √(6e-8) = 2.4e-4
        assert_allclose(getattr(F, name)(u, precision="float32"), getattr(S, name)(u), atol=5e-4, err_msg=name)
    with pytest.raises(ValueError, match=r"\[0, 1\]"):
        F.sample_uniform_sphere([2.0, 0.5])


@pytest.mark.notes("sec-4.2.1-lobe-estimator", "sec-4.2.1-emitter-estimator", "sec-4.1.3-area-sampling")
def test_fast_lobe_parallelogram_and_triangle_warps_agree(fast_backend):
    from fgraphics.fast import sampling as F

    rng = np.random.default_rng(4)
    u = rng.uniform(size=(10_000, 2))
    axes = rng.normal(size=(10_000, 3))
    axes /= np.linalg.norm(axes, axis=1, keepdims=True)  # per-sample axes, both hemispheres (the frame's branch)
    for axis in (AXIS, np.array([0.0, 0, -1]), axes):
        for n in (0.0, 7.0, 200.0):
            assert_allclose(F.sample_lobe(u, axis, n), S.sample_lobe(u, axis, n), atol=1e-12)
    corner, e1, e2 = np.array([0.0, 0, 1]), np.array([2.0, 0, 0]), np.array([0.5, 1.0, 0])
    assert_allclose(F.sample_parallelogram(u, corner, e1, e2), S.sample_parallelogram(u, corner, e1, e2), atol=1e-14)
    p = (np.zeros(3), np.array([1.0, 0, 0]), np.array([0.2, 1.5, 0.3]))
    assert_allclose(F.sample_uniform_triangle(u, *p), S.sample_uniform_triangle(u, *p), atol=1e-14)
    with pytest.raises(ValueError, match="degenerate"):
        F.sample_uniform_triangle(u, p[0], p[1], 2 * p[1])
    with pytest.raises(ValueError, match="exponent"):
        F.sample_lobe(u, AXIS, -1.0)


@pytest.mark.notes("sec-4.1.3-area-sampling")
@given(st.integers(0, 10_000))
def test_invert_uniform_triangle_inverts_the_warp(seed):
    rng = np.random.default_rng(seed)
    p = rng.normal(size=(3, 3))
    u = rng.uniform([0, 0], [0.99, 1], (200, 2))  # t = √(1 − u_x) ≥ 0.1: u_y = b₂/t keeps its digits
    x = S.sample_uniform_triangle(u, *p)
    assert_allclose(S.invert_uniform_triangle(x, *p), u, atol=1e-12)
    assert_allclose(S.sample_uniform_triangle(S.invert_uniform_triangle(x, *p), *p), x, atol=1e-13)
    # the corner p1 (t = 0) maps back to u = (1, 0); points off the triangle or its plane are refused
    assert_allclose(S.invert_uniform_triangle(p[1], *p), [1, 0], atol=1e-12)
    normal = np.cross(p[1] - p[0], p[2] - p[0])
    for outside in (p[0] + 1.5 * (p[1] - p[0]), p.mean(0) + 1e-3 * normal / np.linalg.norm(normal)):
        with pytest.raises(ValueError, match="not a point of the triangle"):
            S.invert_uniform_triangle(outside, *p)
