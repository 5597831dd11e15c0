"""The per-pixel Welch z-test: it passes on equal means, fails on a shift, and its false-alarm rate is α."""

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from fgraphics.rendering import validation as V


def _pair(rng, shift=0.0, shape=(32, 32, 3), spp=64):
    truth = rng.uniform(0.1, 1.0, size=shape)
    sigma_a, sigma_b = rng.uniform(0.2, 1.0, size=shape), rng.uniform(0.2, 1.0, size=shape)
    a = truth + sigma_a / np.sqrt(spp) * rng.normal(size=shape)
    b = truth * (1 + shift) + sigma_b / np.sqrt(spp) * rng.normal(size=shape)
    return a, sigma_a**2 / spp, b, sigma_b**2 / spp


@given(st.integers(0, 2**31))
def test_equal_means_pass(seed):
    # with exact variances the whole image passes with probability (1 − α) = 0.99
    result = V.welch_test(*_pair(np.random.default_rng(seed)))
    assert result.pass_fraction >= 0.9975


@pytest.mark.parametrize("seed", range(5))
def test_a_shift_of_a_few_sigma_fails(seed):
    # a 30% shift of a mean in [0.1, 1] against √(σ²_a + σ²_b) ∈ [0.035, 0.18]: |z| runs from 0.2 to 8.5, so a
    # sizeable share of the pixels exceeds the Šidák bound |z| > 4.1 (about 10% here; the bar allows 0.25%)
    result = V.welch_test(*_pair(np.random.default_rng(seed), shift=0.3))
    assert not result.passed and result.pass_fraction < 0.95


def test_false_alarm_rate_is_alpha():
    # 400 independent equal-mean images: the Šidák-corrected test rejects an image (any pixel) ~1% of the time
    rng = np.random.default_rng(7)
    any_fail = [V.welch_test(*_pair(rng, shape=(16, 16, 1)), min_pass_fraction=1.0).passed for _ in range(400)]
    assert 0.97 <= np.mean(any_fail) <= 1.0


def _sampled_pair(rng, n_a, n_b, shape=(16, 16, 1), shift=0.0):
    """Means and estimated variances of the mean from n_a and n_b normal samples of unequal spread."""
    xa = rng.normal(1.0, 2.0, size=(n_a,) + shape)
    xb = rng.normal(1.0 + shift, 0.5, size=(n_b,) + shape)
    return xa.mean(0), xa.var(0, ddof=1) / n_a, xb.mean(0), xb.var(0, ddof=1) / n_b


def test_few_samples_need_student_t():
    # 32 and 128 samples per pixel with estimated variances (the noisy side has the fewer samples, ν ≈ 31): the
    # normal approximation rejects 6.6% of the images at α = 1% (measured over 1000), Student's t with the
    # Welch–Satterthwaite ν 0.9%. Of 600 images here ~40 and ~5.4 are expected to fail; the bounds sit > 3σ away.
    # (At 8 and 32 samples the measured rate is 2.8%: Welch–Satterthwaite is an approximation, least good in the
    # far tails that a Šidák level over 256 pixels reaches.) A shift of 4 (z ≈ 5.6) is still found.
    rng = np.random.default_rng(3)
    pairs = [_sampled_pair(rng, 32, 128) for _ in range(600)]
    normal = np.mean([not V.welch_test(*p, min_pass_fraction=1.0).passed for p in pairs])
    student = np.mean([not V.welch_test(*p, min_pass_fraction=1.0, n_a=32, n_b=128).passed for p in pairs])
    assert normal > 21 / 600 and student < 15 / 600, (normal, student)
    assert not V.welch_test(*_sampled_pair(rng, 8, 32, shift=4.0), n_a=8, n_b=32).passed
    with pytest.raises(ValueError, match="both"):
        V.welch_test(*pairs[0], n_a=8)
    with pytest.raises(ValueError, match="at least 2"):
        V.welch_test(*pairs[0], n_a=1, n_b=32)


def test_same_estimator_borrows_the_reference_variance():
    # skewed (exponential) pixels, 32 samples against 4096 of the same estimator: a's own variance estimate is
    # often too small, and the test false-alarms; with b's per-sample variance as a floor it holds its level, and
    # a's mean shifted by 1.5 (z ≈ 1.5 √32 = 8.5, past the Šidák bound 4.1) is still found
    rng = np.random.default_rng(5)

    def pair(shift=0.0):
        xa = rng.exponential(size=(32, 16, 16, 1)) + shift
        xb = rng.exponential(size=(4096, 16, 16, 1))
        return xa.mean(0), xa.var(0, ddof=1) / 32, xb.mean(0), xb.var(0, ddof=1) / 4096

    pairs = [pair() for _ in range(100)]
    own = np.mean([not V.welch_test(*p, min_pass_fraction=1.0, n_a=32, n_b=4096).passed for p in pairs])
    floored = np.mean([not V.welch_test(*p, min_pass_fraction=1.0, n_a=32, n_b=4096, same_estimator=True).passed
                       for p in pairs])
    assert own > 0.1 and floored < 0.05, (own, floored)
    assert not V.welch_test(*pair(1.5), n_a=32, n_b=4096, same_estimator=True).passed
    with pytest.raises(ValueError, match="same_estimator"):
        V.welch_test(*pairs[0], same_estimator=True)


def test_constant_pixels_and_errors():
    ones = np.ones((2, 2, 3))
    zero = np.zeros((2, 2, 3))
    assert V.welch_test(ones, zero, ones, zero).passed
    assert not V.welch_test(ones, zero, 1.01 * ones, zero, min_pass_fraction=1.0).passed
    with pytest.raises(ValueError, match="shape"):
        V.welch_test(ones, zero, ones[0], zero[0])
    with pytest.raises(ValueError, match="variances"):
        V.welch_test(ones, -ones, ones, zero)
    assert np.allclose(V.xyz_from_rgb([1.0, 1.0, 1.0]), [0.950456, 1.0, 1.088754], atol=1e-6)  # D65 white


def test_a_pixel_with_zero_sample_variance_borrows_the_other_sides():
    # 16 AO samples that all saw the sky (σ̂² = 0) against Mitsuba's 64 that saw a little occlusion: the same
    # estimator, so the zero is no evidence of certainty; before, |z| = 0.05/√(σ²_b) counted as a rejection
    a = np.full((1, 1, 3), 1.0)
    b = np.full((1, 1, 3), 0.95)
    vb = np.full((1, 1, 3), 0.95 * 0.05 / 64)
    borrowed = V.welch_test(a, np.zeros_like(a), b, vb, n_a=16, n_b=64, alpha=0.2)
    assert borrowed.passed
    # without sample counts nothing is borrowed (and a real difference still fails with the borrowed variance)
    assert not V.welch_test(a, np.zeros_like(a), b, vb, alpha=0.2).passed
    assert not V.welch_test(a, np.zeros_like(a), np.full((1, 1, 3), 0.5), vb, n_a=16, n_b=64).passed



def test_tile_means_average_the_pixels_and_their_variances():
    # a 4 × 4 image in 2 × 2 tiles: each tile's mean is the average of its 4 pixels, the variance of that mean is
    # the sum of their variances over 4² (independent pixels); (H, W) is the whole image as one tile
    mean = np.arange(16.0).reshape(4, 4, 1)
    variance = np.full((4, 4, 1), 2.0)
    m, v = V.tile_means(mean, variance, 2)
    np.testing.assert_allclose(m[..., 0], [[2.5, 4.5], [10.5, 12.5]])
    np.testing.assert_allclose(v, 0.5)
    m, v = V.tile_means(mean, variance, (4, 4))
    np.testing.assert_allclose(m, 7.5)
    np.testing.assert_allclose(v, 2.0 / 16)
    for bad in (3, 0, True, (2, 3)):
        with pytest.raises(ValueError, match="k:"):
            V.tile_means(mean, variance, bad)


def test_tiles_see_a_five_percent_change_that_sixteen_sample_pixels_cannot():
    # per-sample σ = 0.4 at 16 spp: a pixel's mean has σ = 0.1, so a 5% darker image is 0.5σ off in each pixel
    # and passes the per-pixel test; an 8 × 8 tile's mean has σ = 0.1/8 and the same 5% is 4σ there: it fails.
    # The unshifted image passes both.
    rng = np.random.default_rng(4)
    shape = (32, 32, 3)
    b = 1.0 + rng.normal(0, 0.1 / 4, shape)  # a 256-spp reference
    vb = np.full(shape, (0.1 / 4) ** 2)
    va = np.full(shape, 0.1**2)
    for shift, tiles_pass in ((0.0, True), (-0.05, False)):
        a = 1.0 + shift + rng.normal(0, 0.1, shape)
        assert V.welch_test(a, va, b, vb, n_a=16, n_b=256).passed
        tiled = V.welch_test(*V.tile_means(a, va, 8), *V.tile_means(b, vb, 8), n_a=16 * 64, n_b=256 * 64)
        assert tiled.passed == tiles_pass, (shift, tiled.summary())


@given(st.integers(0, 2**31), st.sampled_from([1, 2, 4, 8]), st.sampled_from([1, 2, 4]))
def test_tile_means_keep_the_image_mean_and_shrink_the_variance_as_one_over_n(seed, ky, kx):
    # the tiles' means average to the image's mean, and the variance of the mean of all tile means is the same
    # Σσ²/P² as the image's: tiling moves no sample and loses none
    rng = np.random.default_rng(seed)
    mean, variance = rng.normal(size=(8, 8, 3)), rng.uniform(0, 1, (8, 8, 3))
    m, v = V.tile_means(mean, variance, (ky, kx))
    assert m.shape == (8 // ky, 8 // kx, 3)
    np.testing.assert_allclose(m.mean(axis=(0, 1)), mean.mean(axis=(0, 1)), atol=1e-14)
    np.testing.assert_allclose(v.sum(axis=(0, 1)) / m[..., 0].size ** 2, variance.sum(axis=(0, 1)) / 64**2, rtol=1e-12)
