"""BRDFs: closed forms, reciprocity and energy conservation by quadrature, the mirror as a sampled event, errata."""

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st
from numpy.testing import assert_allclose

from fgraphics.rendering import brdf as B
from fgraphics.rendering import sampling as S

unit = st.tuples(st.floats(0.01, 0.99), st.floats(0.01, 0.99)).map(lambda u: S.sample_cosine_hemisphere(np.array(u)))


def _grid(m=300):
    """Midpoint quadrature nodes of the upper hemisphere in (cos θ, φ): directions and dω."""
    c = (np.arange(m) + 0.5) / m
    phi = (np.arange(2 * m) + 0.5) / (2 * m) * 2 * np.pi
    C, P = np.meshgrid(c, phi, indexing="ij")
    s = np.sqrt(1 - C * C)
    return np.stack([s * np.cos(P), s * np.sin(P), C], -1).reshape(-1, 3), (1 / m) * (np.pi / m)


@pytest.mark.notes("def-4.1.6")
@given(unit, unit, st.floats(0, 1), st.floats(0, 50))
def test_reciprocity(wi, wr, rho, n):
    assert B.diffuse(rho, wi, wr) == B.diffuse(rho, wr, wi)
    assert_allclose(B.lobe(rho, n, wi, wr), B.lobe(rho, n, wr, wi), rtol=1e-12)


@pytest.mark.notes("def-4.1.6")
@pytest.mark.parametrize("n", [0.0, 1.0, 10.0, 60.0])
def test_energy_conservation(n):
    # diffuse: ∫ f_r cos θ_i dω_i = ρ exactly; the lobe at ρ = (n + 2)/2π: albedo 1 at normal viewing, < 1 elsewhere
    W, dw = _grid()
    cos = W[:, 2]
    assert_allclose(np.sum(B.diffuse(0.8, W, np.broadcast_to([0, 0, 1.0], W.shape)) * cos) * dw, 0.8, rtol=1e-4)
    bound = B.lobe_albedo_bound(n)
    albedos = []
    for theta in (0.0, 0.5, 1.0, 1.4):
        wr = np.array([np.sin(theta), 0, np.cos(theta)])
        albedos.append(np.sum(B.lobe(bound, n, W, np.broadcast_to(wr, W.shape)) * cos) * dw)
    tol = 2e-3 if n < 60 else 3e-2  # midpoint rule on a narrow lobe
    assert_allclose(albedos[0], 1.0, atol=tol)
    assert all(a <= 1 + tol for a in albedos) and albedos[-1] < albedos[0]
    # beyond the bound the lobe creates energy at normal viewing
    assert np.sum(B.lobe(1.1 * bound, n, W, np.broadcast_to([0, 0, 1.0], W.shape)) * cos) * dw > 1.05


@pytest.mark.notes("def-4.1.6")
def test_range_and_horizon():
    up, down = np.array([0, 0, 1.0]), np.array([0, 0, -1.0])
    assert B.diffuse(0.5, up, up) == 0.5 / np.pi and B.diffuse(0.5, down, up) == 0.0
    assert B.lobe(2.0, 3.0, up, up) == 2.0  # R(n̂) = n̂
    with pytest.raises(ValueError, match=r"\[0, 1\]"):
        B.diffuse(1.5, up, up)
    with pytest.raises(ValueError, match="n ≥ 0"):
        B.lobe(1.0, -2.0, up, up)
    with pytest.raises(ValueError, match="unit"):
        B.diffuse(0.5, [0, 0, 2.0], up)


@pytest.mark.notes("def-4.1.6")
def test_erratum_mirror_brdf():
    # notes: f_r = ρ δ(ω_i − ω_r). Smooth the delta into a normalised narrow kernel K_κ(ω, ω₀) on S² and evaluate
    # L_r(ω_r) = ∫ f_r L_f(ω_i) cos θ_i dω_i. With the printed form the mirror reflects L_f(ω_r) — the light *behind
    # the viewer* — scaled by cos θ_r; with ρ δ(ω_r − R(ω_i)) / cos θ_i it shows ρ L_f(R(ω_r)), undimmed.
    kappa = 2000.0
    W, dw = _grid(600)

    def kernel(w, w0):  # von Mises–Fisher, ∫ K dω = 1
        return kappa / (2 * np.pi * (1 - np.exp(-2 * kappa))) * np.exp(kappa * (w @ w0 - 1))

    theta = 1.2
    wr = np.array([np.sin(theta), 0, np.cos(theta)])
    L = lambda w: 1 + 3 * w[:, 0]  # noqa: E731  — brighter towards +x
    rho = 0.9
    printed = np.sum(rho * kernel(W, wr) * L(W) * W[:, 2]) * dw
    correct = np.sum(rho * kernel(W, B.reflect(wr)) / W[:, 2] * L(W) * W[:, 2]) * dw
    assert_allclose(correct, rho * (1 + 3 * (-np.sin(theta))), rtol=2e-3)  # L_f at R(ω_r) = (−sin θ, 0, cos θ)
    assert_allclose(printed, rho * (1 + 3 * np.sin(theta)) * np.cos(theta), rtol=2e-2)
    s = B.sample_mirror(rho, wr)
    assert_allclose(s.direction, B.reflect(wr)) and s.weight == rho


@pytest.mark.notes("def-4.1.6")
def test_erratum_the_lobe_exponent_measures_smoothness_not_roughness():
    # notes: f_r = ρ (R(ω_i)·ω_r)ⁿ "where n is the 'roughness coefficient'". The lobe narrows as n grows — a
    # larger n is a smoother, more mirror-like surface — so n is a shininess (Phong) exponent: the mean cosine
    # between ω_r and the mirror direction, (n + 1)/(n + 2) for the normalised lobe, rises towards 1
    from scipy.integrate import quad

    def mean_cosine(n):
        # ∫ cos α (cos α)ⁿ dω / ∫ (cos α)ⁿ dω around the mirror direction (the lobe alone, ω_i = +z)
        top = quad(lambda a: np.cos(a) ** (n + 1) * np.sin(a), 0, np.pi / 2)[0]
        return top / quad(lambda a: np.cos(a) ** n * np.sin(a), 0, np.pi / 2)[0]

    means = [mean_cosine(n) for n in (1, 10, 100)]
    assert_allclose(means, [(n + 1) / (n + 2) for n in (1, 10, 100)], rtol=1e-10)
    assert means[0] < means[1] < means[2]  # narrower with n: smoother, not rougher
    # and fgraphics's lobe, looked at 20° off the mirror direction, falls with n
    up = np.array([0.0, 0, 1])
    off = np.array([np.sin(np.radians(20)), 0, np.cos(np.radians(20))])
    values = [float(B.lobe(1.0, n, up, off)) for n in (1, 10, 100)]
    assert values[0] > values[1] > values[2]
