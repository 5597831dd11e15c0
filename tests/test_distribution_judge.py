"""A sampler written by someone else is judged by the distribution of its directions
(fgraphics.conformance.distribution): the cells, the χ² and its level, and the verdicts."""

import numpy as np
import pytest

from fgraphics import conformance, registry
from fgraphics.conformance import distribution
from fgraphics.rendering import sampling


def test_the_cells_partition_the_domain_with_the_density_s_mass():
    for domain, pdf in (("hemisphere", lambda w: np.maximum(w[..., 2], 0) / np.pi),
                        ("sphere", lambda w: np.full(w.shape[:-1], 1 / (4 * np.pi)))):
        f = distribution.expected_fractions(pdf, domain)
        assert f.shape == (distribution.Z_CELLS, distribution.PHI_CELLS)
        assert f.sum() == pytest.approx(1.0, abs=1e-6)  # a density integrates to 1 over its domain
    # ∫ cos θ/π over z ∈ [0, 0.05] is 0.05²: the first ring of the hemisphere's cells
    f = distribution.expected_fractions(lambda w: w[..., 2] / np.pi, "hemisphere")
    assert f[0].sum() == pytest.approx(0.05**2, rel=1e-3)


def test_the_chi_square_level_holds_and_its_power_shows():
    rng = np.random.default_rng(0)
    pdf = lambda w: np.maximum(w[..., 2], 0) / np.pi  # noqa: E731
    fractions = distribution.expected_fractions(pdf, "hemisphere")
    p = [distribution.chi_square(distribution.histogram(sampling.sample_cosine_hemisphere(
        rng.uniform(size=(20_000, 2))), "hemisphere"), fractions)[2] for _ in range(40)]
    assert sum(x < 1e-3 for x in p) <= 1 and 0.2 < np.median(p) < 0.8  # p-values of a right sampler: uniform
    wrong = sampling.sample_uniform_hemisphere(rng.uniform(size=(20_000, 2)))
    assert distribution.chi_square(distribution.histogram(wrong, "hemisphere"), fractions)[2] < 1e-12
    on_sphere = distribution.expected_fractions(pdf, "sphere")  # 0 in every cell below the horizon
    below = sampling.sample_uniform_sphere(rng.uniform(size=(20_000, 2)))
    assert distribution.chi_square(distribution.histogram(below, "sphere"), on_sphere)[2] == 0.0


def polar(u):
    u = np.asarray(u, float)
    r, phi = np.sqrt(u[..., 0]), 2 * np.pi * u[..., 1]
    return np.stack([r * np.cos(phi), r * np.sin(phi), np.sqrt(np.maximum(0, 1 - u[..., 0]))], -1)


@pytest.mark.parametrize("seed", range(3))
def test_another_right_map_passes_and_a_wrong_density_fails(seed):
    d = registry.get("sec-4.2.1-hemisphere-sampling")
    (r,) = conformance.run_derivation(d, subject=polar, seed=seed)
    assert r.status == "pass", r.detail  # it failed at 1.87 when the item compared the map
    (r,) = conformance.run_derivation(d, subject=sampling.sample_uniform_hemisphere, seed=seed)
    assert r.status == "fail" and "density" in r.detail
    (r,) = conformance.run_derivation(registry.get("sec-4.2.1-uniform-hemisphere-sampling"), subject=polar, seed=seed)
    assert r.status == "fail"


def test_directions_off_the_domain_or_not_unit_fail_with_the_reason():
    d = registry.get("sec-4.2.1-hemisphere-sampling")
    (r,) = conformance.run_derivation(d, subject=lambda u: polar(u) * [1, 1, -1])
    assert "below the horizon" in r.detail
    (r,) = conformance.run_derivation(d, subject=lambda u: 2 * polar(u))
    assert "unit vectors" in r.detail
    (r,) = conformance.run_derivation(d, subject=lambda u: polar(u)[:10])
    assert "shape" in r.detail
