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
