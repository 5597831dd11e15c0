"""Estimators of the reflection integral and AO: unbiasedness (z-tests at fixed seeds), variance ordering,
convergence rates, errata."""

import numpy as np
import pytest
from numpy.testing import assert_allclose

from fgraphics.rendering import brdf as B
from fgraphics.rendering import estimators as E

UP = np.array([0, 0, 1.0])


def furnace(rho=0.7):
    return (lambda wi: B.diffuse(rho, wi, np.broadcast_to(UP, wi.shape)), lambda wi: np.ones(wi.shape[:-1]))


def sky(rho=0.5):
    """L_f = 1 + sin²θ cos²φ · 4 — smooth, not constant: L_r = ρ (1 + 4 · ¼ · … ) computed below."""
    return (lambda wi: B.diffuse(rho, wi, np.broadcast_to(UP, wi.shape)), lambda wi: 1 + 4 * wi[..., 0] ** 2)


# ∫ (ρ/π)(1 + 4x²) cos θ dω = ρ (1 + 4 · ∫ x² cos θ dω / π) and ∫ sin²θ cos²φ cos θ dω = π/4: L_r = 2ρ
SKY = 2 * 0.5


def z(estimate, truth):
    return abs(estimate.value - truth) / np.sqrt(estimate.variance)


@pytest.mark.notes("sec-4.2.1-uniform-estimator", "sec-4.2.1-importance-estimator", "sec-4.2.1-stratified-estimator")
@pytest.mark.parametrize("seed", [0, 1, 2])
def test_unbiased_against_closed_forms(seed):
    rng = np.random.default_rng(seed)
    f, L = sky()
    for est in (E.estimate_uniform(f, L, 20_000, rng), E.estimate_cosine(f, L, 20_000, rng),
                E.estimate_stratified(f, L, 140, 140, rng)):
        assert z(est, SKY) < 4.0, est  # a z-test at 4σ (two-sided p ≈ 6e-5 per test)
    f, L = furnace()
    assert_allclose(E.estimate_cosine(f, L, 100, rng).value, 0.7, rtol=1e-14)  # zero variance: the white furnace


@pytest.mark.notes("sec-4.2.1-importance-estimator", "sec-4.2.1-lobe-estimator")
def test_lobe_importance_sampling_beats_uniform():
    rng = np.random.default_rng(3)
    wr = np.array([0.4, 0.0, np.sqrt(1 - 0.16)])
    n = 30.0
    f = lambda wi: B.lobe(B.lobe_albedo_bound(n), n, wi, np.broadcast_to(wr, wi.shape))  # noqa: E731
    L = lambda wi: 1 + wi[..., 2]  # noqa: E731
    a, b = E.estimate_lobe(f, L, wr, n, 50_000, rng), E.estimate_uniform(f, L, 50_000, rng)
    assert abs(a.value - b.value) < 4 * np.sqrt(a.variance + b.variance)
    assert a.variance < b.variance / 20
    f, L = sky()
    c, u = E.estimate_cosine(f, L, 50_000, rng), E.estimate_uniform(f, L, 50_000, rng)
    assert c.variance < u.variance  # cosine ≤ uniform for a diffuse BRDF


@pytest.mark.notes("def-4.2.3")
def test_ambient_occlusion_closed_forms():
    rng = np.random.default_rng(4)
    for alpha in (0.5, 1.1):  # the cone θ < α blocked: A = cos²α
        est = E.ambient_occlusion(lambda w, a=alpha: np.arccos(np.clip(w[..., 2], -1, 1)) > a, 50_000, rng)
        assert z(est, np.cos(alpha) ** 2) < 4.0
    assert E.ambient_occlusion(lambda w: np.ones(len(w)), 100, rng).value == 1.0
    half = E.ambient_occlusion(lambda w: w[..., 0] >= 0, 50_000, rng, sampling_kind="uniform")
    assert z(half, 0.5) < 4.0


@pytest.mark.notes("sec-4.2.1-uniform-estimator", "sec-4.2.1-stratified-estimator")
def test_erratum_convergence_rates():
    # notes: "Var converges with O(√N); stratified with O(N)". The variance of the uniform estimate falls like 1/N
    # (so the standard error like N^-½); stratified over a 2-D domain with a smooth integrand like N^-2.
    f, L = sky()
    sizes = [16, 64, 256, 1024]
    uniform, stratified = [], []
    for N in sizes:
        side = int(np.sqrt(N))
        values_u = [E.estimate_uniform(f, L, N, np.random.default_rng(s)).value for s in range(400)]
        values_s = [E.estimate_stratified(f, L, side, side, np.random.default_rng(s)).value for s in range(400)]
        uniform.append(np.var(values_u))
        stratified.append(np.var(values_s))
    slope_u = np.polyfit(np.log(sizes), np.log(uniform), 1)[0]
    slope_s = np.polyfit(np.log(sizes), np.log(stratified), 1)[0]
    assert -1.15 < slope_u < -0.85, slope_u  # measured ≈ −1
    assert -2.3 < slope_s < -1.7, slope_s  # measured ≈ −2


@pytest.mark.notes("sec-4.2.1-uniform-estimator")
def test_erratum_uniform_estimator_normalisation():
    # notes: L_e + 1/(2πN) Σ f_r L_s cos θ_i. The pdf is 1/2π, so the weight is 2π/N: the printed form is low by 4π².
    f, L = furnace(0.7)
    est = E.estimate_uniform(f, L, 200_000, np.random.default_rng(5))
    printed = est.value / (2 * np.pi) ** 2
    assert z(est, 0.7) < 4.0 and abs(printed - 0.7) > 0.6


@pytest.mark.notes("sec-4.2.1-uniform-estimator")
def test_bad_input():
    f, L = furnace()
    with pytest.raises(ValueError, match="≥ 2"):
        E.estimate_uniform(f, L, 1, np.random.default_rng(0))
    with pytest.raises(ValueError, match="finite"):
        E.estimate_uniform(f, lambda w: np.full(len(w), np.nan), 10, np.random.default_rng(0))
    with pytest.raises(ValueError, match="sampling_kind"):
        E.ambient_occlusion(lambda w: w[..., 2] > 0, 10, np.random.default_rng(0), sampling_kind="qmc")


@pytest.mark.notes("sec-4.2.1-uniform-estimator", "sec-4.2.1-importance-estimator")
def test_complex_radiance_is_refused_not_truncated():
    f, _ = furnace()
    for estimate in (E.estimate_uniform, E.estimate_cosine):
        with pytest.raises(ValueError, match="radiance.*complex"):
            estimate(f, lambda w: 1 + 1j * w[..., 0], 10, np.random.default_rng(0))
    # a complex array whose imaginary parts are all 0 is the real array
    value = E.estimate_cosine(f, lambda w: np.ones(len(w)) + 0j, 10, np.random.default_rng(0)).value
    assert_allclose(value, 0.7, rtol=1e-14)


@pytest.mark.notes("sec-4.2.1-uniform-estimator", "sec-4.2.1-stratified-estimator")
@pytest.mark.parametrize("scale", [1e-150, 1e154, 1e300])
def test_estimates_rescale_with_the_radiance(scale):
    # L_f × s gives the estimate × s and the variance × s² from the same samples, until σ²/N itself leaves float64:
    # then the variance is reported as inf (not nan, not a silent 0 from an overflow of the squares)
    f, L = sky()
    for estimate in (lambda L: E.estimate_uniform(f, L, 64, np.random.default_rng(1)),
                     lambda L: E.estimate_stratified(f, L, 8, 8, np.random.default_rng(1))):
        one, scaled = estimate(L), estimate(lambda w: scale * L(w))
        assert_allclose(scaled.value, scale * one.value, rtol=1e-14)
        expected = scale * one.variance * scale
        assert (scaled.variance == np.inf) if expected == np.inf else np.isclose(scaled.variance, expected,
                                                                                   rtol=1e-12)
