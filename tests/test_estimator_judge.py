"""An estimator written by someone else is judged by its runs' statistics (fgraphics.conformance.statistics), and
the reference's own estimates by their z against the closed form: right estimators pass, biased, noisy and
under-sampled ones fail."""

import numpy as np
import pytest

from fgraphics import conformance, registry
from fgraphics.conformance import compare, statistics
from fgraphics.rendering import estimators

ITEM = "sec-4.2.1-uniform-estimator"


def _judged(function, seed=0, item=ITEM):
    (r,) = conformance.run_derivation(registry.get(item), n_cases=5, seed=seed, subject=function)
    return r


def noise(brdf, radiance, n, rng):  # right mean, a huge variance that a test of the mean alone cannot see
    return estimators.estimate_uniform(brdf, radiance, n, rng).value + rng.normal(0, 1e3)


def two_samples(brdf, radiance, n, rng):  # the estimator of 2 samples whatever n is
    return estimators.estimate_uniform(brdf, radiance, 2, rng)


def stratified(brdf, radiance, n, rng):  # right and less noisy than the item's estimator: passes
    side = int(np.sqrt(n))
    return estimators.estimate_stratified(brdf, radiance, side, side, rng)


@pytest.mark.parametrize("seed", [0, 1, *(pytest.param(s, marks=pytest.mark.slow) for s in (2, 3))])
def test_noise_and_too_few_samples_fail_at_every_seed_and_right_estimators_pass(seed):
    for wrong in (noise, two_samples):
        r = _judged(wrong, seed)
        assert r.status == "fail" and "too noisy" in r.detail, (wrong.__name__, r.detail)
    for right in (estimators.estimate_uniform, stratified):
        assert _judged(right, seed).status == "pass"


def test_the_spread_test_is_one_sided_and_its_level_holds():
    mc = registry.get(ITEM).monte_carlo
    rng = np.random.default_rng(0)
    reference = [statistics.Outcome(value=0.7 + 0.01 * x) for x in rng.standard_normal(32)]
    same = [statistics.Outcome(value=0.7 + 0.01 * x) for x in rng.standard_normal(32)]
    quiet = [statistics.Outcome(value=0.7 + 0.001 * x) for x in rng.standard_normal(32)]
    loud = [statistics.Outcome(value=0.7 + 0.03 * x) for x in rng.standard_normal(32)]  # 9× the variance
    assert statistics.verdict(same, 0.7, mc, 1e-3, reference)[0] is None
    assert statistics.verdict(quiet, 0.7, mc, 1e-3, reference)[0] is None
    assert "too noisy" in statistics.verdict(loud, 0.7, mc, 1e-3, reference)[0]


def test_a_z_tolerance_judges_each_estimate_by_its_own_standard_error():
    e = estimators.Estimate(value=1.0, variance=1e-6, n=10**6)
    assert compare.z_score(1.002, e) == pytest.approx(2.0)
    assert compare.z_score(1.0, e._replace(variance=0.0)) == 0.0  # an exact zero-variance estimate
    assert compare.z_score(1.1, e._replace(variance=0.0)) == np.inf
    assert compare.z_score("1", object()) == np.inf
    assert compare.z_bound(1e-4, 1) == pytest.approx(3.8906, abs=1e-3)  # Φ⁻¹(1 − 5e-5)
    assert compare.z_bound(1e-4, 10) > compare.z_bound(1e-4, 1)  # Šidák over more cases: a wider bound


@pytest.mark.parametrize("item", ["def-4.2.3", "sec-4.2.1-stratified-estimator"])
def test_the_oracle_row_fails_a_reference_biased_by_a_few_of_its_standard_errors(item, monkeypatch):
    """The flat 3e-3 relative bound this replaced was 1.9 standard errors on AO (it failed right estimates) and
    1300 on the stratified estimator (it passed wrong ones)."""
    import dataclasses

    d = registry.get(item)
    (right,) = conformance.run_derivation(d, n_cases=10, seed=0, against=["closed-form"])
    assert right.status == "pass" and right.max_error < right.tolerance

    def biased(**inputs):
        e = d.reference(**inputs)
        return e._replace(value=e.value + 8 * np.sqrt(e.variance))

    (wrong,) = conformance.run_derivation(dataclasses.replace(d, reference=biased), n_cases=10, seed=0,
                                          against=["closed-form"])
    assert wrong.status == "fail", wrong.detail
