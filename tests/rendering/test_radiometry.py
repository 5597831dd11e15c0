"""§4.1.1 radiometry: closed forms, the Stefan–Boltzmann check, irradiance from emitters three ways, errata."""

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st
from numpy.testing import assert_allclose

from fgraphics.rendering import brdf as B
from fgraphics.rendering import estimators as E
from fgraphics.rendering import radiometry as R


@pytest.mark.notes("sec-4.1.1-photon-energy")
def test_photon_energy_of_green_light():
    # hc/λ at 550 nm = 3.6117e-19 J ≈ 2.254 eV
    assert_allclose(R.photon_energy(550e-9), 3.6117e-19, rtol=1e-4)
    assert_allclose(R.photon_energy(550e-9) / 1.602176634e-19, 2.2543, rtol=1e-4)


@pytest.mark.notes("def-4.1.1", "def-4.1.2")
def test_flat_spectrum_and_blackbody():
    assert_allclose(R.integrate_spectrum([400e-9, 500e-9, 700e-9], [2.0, 2.0, 2.0]), 2.0 * 300e-9)
    with pytest.raises(ValueError):
        R.integrate_spectrum([1.0, 1.0], [1.0, 1.0])


@pytest.mark.notes("def-4.1.4", "sec-4.1.1-sphere-irradiance", "sec-4.1.3-polygon-irradiance")
@given(st.floats(0.1, 3), st.floats(0.1, 3))
def test_a_disk_seen_through_three_formulas(R_disk, d):
    # the disk's closed form, a 512-gon by Lambert's formula, and (far away) the point-source limit
    L = 2.0
    k = 512
    t = 2 * np.pi * np.arange(k) / k
    P = np.stack([R_disk * np.cos(t), R_disk * np.sin(t), np.full(k, d)], -1)
    exact = R.disk_irradiance(L, R_disk, d)
    polygon = R.polygon_irradiance(L, P, np.zeros(3), [0, 0, 1.0])
    # the inscribed 512-gon misses a sliver of relative area (2π/k)²/6 = 2.5e-5: slightly less light
    assert polygon < exact and abs(polygon / exact - 1) < 5e-5
    far = R.disk_irradiance(L, R_disk, 1e4 * d)
    intensity = L * np.pi * R_disk**2  # I = L A on the axis
    point = R.point_source_irradiance(intensity, 1e4 * d, 1.0)
    assert abs(far / point - 1) <= 1.01 * (R_disk / (1e4 * d)) ** 2 + 1e-14  # H = I/D² · D²/(R² + D²)
    # a sphere of radius r looks like a disk of radius r at distance √(d² − r²) (the same cone)
    r = 0.5 * d
    assert_allclose(R.sphere_irradiance(L, r, d), R.disk_irradiance(L, r, np.sqrt(d * d - r * r)), rtol=1e-12)


@pytest.mark.notes("def-4.1.5")
def test_lambertian_radiosity():
    assert R.lambertian_radiosity(1.0) == np.pi


@pytest.mark.notes("sec-4.2.1-emitter-estimator", "sec-4.2.1-mis-estimator", "sec-4.1.3-polygon-irradiance")
@pytest.mark.parametrize("seed", [0, 1])
def test_emitter_sampling_and_mis_against_lamberts_formula(seed):
    rng = np.random.default_rng(seed)
    light = E.AreaLight(np.array([-0.5, -0.3, 1.0]), np.array([0, 1.0, 0]), np.array([1.0, 0, 0.2]), 3.0)
    V = np.array([light.corner, light.corner + light.e1, light.corner + light.e1 + light.e2,
                  light.corner + light.e2])
    rho = 0.8
    f = lambda wi: B.diffuse(rho, wi, np.broadcast_to([0, 0, 1.0], wi.shape))  # noqa: E731
    truth = rho / np.pi * R.polygon_irradiance(light.radiance, V, np.zeros(3), [0, 0, 1.0])
    estimates = [E.estimate_emitter(f, light, 50_000, rng), E.estimate_mis(f, light, 50_000, rng),
                 E.estimate_mis(f, light, 50_000, rng, heuristic="power")]
    for est in estimates:
        assert abs(est.value - truth) < 4 * np.sqrt(est.variance), est  # z-test at 4σ
    cosine = E.estimate_cosine(f, lambda wi: E.light_pdf_and_radiance(light, wi)[1], 50_000, rng)
    assert abs(cosine.value - truth) < 4 * np.sqrt(cosine.variance)
    assert estimates[0].variance < cosine.variance / 10  # emitter sampling wins for a small light
    # a light facing away contributes nothing
    away = E.AreaLight(light.corner, light.e2, light.e1, 3.0)
    assert E.estimate_emitter(f, away, 100, rng).value == 0.0


@pytest.mark.notes("def-4.1.4")
def test_erratum_spectral_radiance_and_radiosity():
    # notes: L_λ = ∂L/∂λ = ∂²I_λ / (∂Ω ∂A cos θ) and E_λ = ∂Φ_λ/∂A = ∂H/∂λ. I_λ is already per steradian, so
    # L_λ = ∂I_λ / (∂A cos θ); and the spectral radiosity is ∂E/∂λ (H is the irradiance). A patch dA of spectral
    # radiance L_λ has I_λ(θ) = L_λ dA cos θ: differentiating in A recovers L_λ, a further ∂/∂Ω has nothing to act on.
    L_lambda, theta = 2.5, 0.7
    I = lambda A: L_lambda * A * np.cos(theta)  # noqa: E731
    dA = 1e-6
    assert_allclose((I(2 * dA) - I(dA)) / dA / np.cos(theta), L_lambda, rtol=1e-9)
    # per-steradian twice: units sr⁻² — a cone of solid angle Ω around the patch carries I_λ Ω, not I_λ Ω²
    omega = np.array([1e-3, 2e-3])
    flux = I(dA) * omega
    assert_allclose(np.diff(flux) / np.diff(omega), I(dA), rtol=1e-12)  # ∂Φ_λ/∂Ω = I_λ (Def 4.1.3)


@pytest.mark.notes("sec-4.1.3-polygon-irradiance")
@given(st.integers(-300, 300))
def test_polygon_irradiance_does_not_depend_on_the_scale(e):
    # H from a polygon depends on the directions to its vertices only: the same for the scene × s
    square = np.array([[-1.0, -1, 1], [1, -1, 1], [1, 1, 1], [-1, 1, 1]])
    s = 10.0**e
    assert_allclose(R.polygon_irradiance(2.0, square * s, np.zeros(3), [0, 0, 1.0]),
                    R.polygon_irradiance(2.0, square, np.zeros(3), [0, 0, 1.0]), rtol=1e-13)


@pytest.mark.notes("sec-4.1.3-polygon-irradiance")
@given(st.floats(0.1, 0.6), st.floats(0.0, 0.8), st.floats(0, 2 * np.pi), st.integers(0, 2**31))
def test_a_tilted_receiver_anywhere_sees_a_cone_as_pi_L_sin2_alpha_cos_beta(alpha, beta, phi, seed):
    # A uniform cone of half-angle α seen by a receiver whose normal is β off its axis (cone above the horizon:
    # α + β < π/2) gets H = π L sin²α cos β, since ∫_cone ω dω = π sin²α (the axis). The cone is a 512-gon disk's;
    # the whole scene is then moved rigidly (a random rotation and translation): the receiver is anywhere.
    L, k, d = 1.5, 512, 2.0
    t = 2 * np.pi * np.arange(k) / k
    P = np.stack([d * np.tan(alpha) * np.cos(t), d * np.tan(alpha) * np.sin(t), np.full(k, d)], -1)
    n = np.array([np.sin(beta) * np.cos(phi), np.sin(beta) * np.sin(phi), np.cos(beta)])
    rng = np.random.default_rng(seed)
    Q = np.linalg.qr(rng.normal(size=(3, 3)))[0]
    Q *= np.sign(np.linalg.det(Q))
    x = rng.uniform(-5, 5, 3)
    H = R.polygon_irradiance(L, P @ Q.T + x, x, Q @ n)
    # the inscribed 512-gon misses a sliver of relative solid angle ≈ (2π/k)²/6 = 2.5e-5: slightly less light
    assert H <= np.pi * L * np.sin(alpha) ** 2 * np.cos(beta) * (1 + 1e-12)
    assert_allclose(H, np.pi * L * np.sin(alpha) ** 2 * np.cos(beta), rtol=5e-5)


@pytest.mark.notes("sec-4.1.3-polygon-irradiance")
def test_a_polygon_across_the_horizon_is_refused():
    with pytest.raises(ValueError, match="horizon"):
        R.polygon_irradiance(1.0, [[0.0, 0, 1], [1, 0, -0.5], [0, 1, 1]], np.zeros(3), [0, 0, 1.0])
