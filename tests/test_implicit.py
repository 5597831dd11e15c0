"""§2.1.1 implicit curves and surfaces: sign test, tangent planes, combination, curvature against the parametric
form."""

import numpy as np
import pytest
from hypothesis import assume, given
from hypothesis import strategies as st
from numpy.testing import assert_allclose
from strategies import rotations

from fgraphics import implicit, surfaces
from fgraphics.registry.cases.surfaces import numeric


def sphere(x, r=2.0):
    """f = ‖x‖² − r², ∇f = 2x, H_f = 2I."""
    x = np.asarray(x, dtype=np.float64)
    return np.sum(x * x, -1) - r * r, 2 * x, 2 * np.broadcast_to(np.eye(3), x.shape[:-1] + (3, 3))


def ellipsoid(x, axes=(2.0, 1.5, 1.0)):
    d = 1 / np.asarray(axes) ** 2
    return np.sum(d * x * x, -1) - 1, 2 * d * x, 2 * np.diag(d)


def torus(x, R=2.0, r=1.0):
    """f = (ρ − R)² + z² − r², ρ = √(x² + y²)."""
    X, Y, Z = x
    rho = np.hypot(X, Y)
    f = (rho - R) ** 2 + Z**2 - r * r
    grad = np.array([2 * (rho - R) * X / rho, 2 * (rho - R) * Y / rho, 2 * Z])
    a = 2 * (1 - R / rho)  # ∂/∂x of 2(ρ − R)x/ρ = 2(1 − R/ρ) + 2R x²/ρ³
    Hf = np.array([[a + 2 * R * X * X / rho**3, 2 * R * X * Y / rho**3, 0],
                   [2 * R * X * Y / rho**3, a + 2 * R * Y * Y / rho**3, 0], [0, 0, 2.0]])
    return f, grad, Hf


@pytest.mark.notes("def-2.1.1")
def test_sphere_closed_forms():
    f, g, H = sphere([0.0, 0.0, 2.0])
    assert f == 0 and implicit.classify(f, g) == 0
    assert_allclose(implicit.implicit_normal(g), [0, 0, 1])
    assert_allclose(implicit.implicit_gaussian_curvature(g, H), 0.25)
    assert_allclose(implicit.implicit_mean_curvature(g, H), -0.5)  # N̂ = ∇f/‖∇f‖ outward: as the parametric sphere
    assert_allclose(implicit.implicit_principal_curvatures(g, H), (-0.5, -0.5))
    # the tangent plane z = 2: (r − p)·∇f = 0 for r = (5, −3, 2), not for r = (0, 0, 3)
    assert implicit.tangent_plane_residual([5.0, -3, 2], [0, 0, 2.0], g) == 0
    assert implicit.tangent_plane_residual([0.0, 0, 3], [0, 0, 2.0], g) == 4.0
    assert list(implicit.classify([-1.0, 0.0, 1e-15, 2.0])) == [-1, 0, 0, 1]


@pytest.mark.notes("def-2.1.1")
def test_circle_curvature():
    # f = x² + y² − r²: κ = div(∇f/‖∇f‖) = 1/r (the counter-clockwise circle's signed curvature)
    for r, p in ((2.0, [2.0, 0.0]), (0.5, [0.3, 0.4])):
        assert_allclose(implicit.implicit_curve_curvature(2 * np.array(p), 2 * np.eye(2)), 1 / r)


@pytest.mark.notes("def-2.1.1")
@pytest.mark.parametrize("name, f, chart", [
    ("sphere", sphere, "sphere r = 2"),
    ("torus", torus, "torus R = 2, r = 1"),
])
def test_implicit_curvature_equals_the_parametric_one(name, f, chart):
    rng = np.random.default_rng(0)
    for u, v in rng.uniform([0.3, -3], [2.8, 3], (20, 2)):
        jet = numeric(chart).jet(u, v)
        value, g, H = f(jet.psi)
        assert abs(value) < 1e-12
        side = np.sign(surfaces.gauss_map(jet.psi_u, jet.psi_v) @ g)  # orient the chart's normal like ∇f
        assert_allclose(implicit.implicit_gaussian_curvature(g, H), surfaces.gaussian_curvature(*jet.second),
                        atol=1e-12)
        assert_allclose(implicit.implicit_mean_curvature(g, H), side * surfaces.mean_curvature(*jet.second),
                        atol=1e-12)


@pytest.mark.notes("def-2.1.1")
@given(rotations(), st.floats(0.1, 3.0), st.floats(0.1, 3.0))
def test_ellipsoid_curvature_is_invariant_under_rotation(R, theta, phi):
    # f_R(x) = f(Rᵀx) describes the rotated ellipsoid: ∇f_R = R ∇f, H_{f_R} = R H_f Rᵀ; K and H do not change
    p = np.array([2.0 * np.sin(theta) * np.cos(phi), 1.5 * np.sin(theta) * np.sin(phi), np.cos(theta)])
    _, g, H = ellipsoid(p)
    K = implicit.implicit_gaussian_curvature(g, H)
    assert K > 0  # convex
    assert_allclose(implicit.implicit_gaussian_curvature(R @ g, R @ H @ R.T), K, rtol=1e-10)
    assert_allclose(implicit.implicit_mean_curvature(R @ g, R @ H @ R.T), implicit.implicit_mean_curvature(g, H),
                    rtol=1e-10)
    # scaling f by c > 0 describes the same surface
    assert_allclose(implicit.implicit_gaussian_curvature(3 * g, 3 * H), K, rtol=1e-12)


@pytest.mark.notes("def-2.1.1")
@given(st.lists(st.floats(-5, 5, allow_nan=False), min_size=3, max_size=3))
def test_combinations_are_set_operations(x):
    x = np.array(x)
    a = sphere(x - [1.0, 0, 0], 1.5)[0]
    b = sphere(x + [1.0, 0, 0], 1.5)[0]
    assume(abs(a) > 1e-9 and abs(b) > 1e-9)
    assert (implicit.union(a, b) < 0) == ((a < 0) or (b < 0))
    assert (implicit.intersection(a, b) < 0) == ((a < 0) and (b < 0))
    assert (implicit.difference(a, b) < 0) == ((a < 0) and not (b < 0))


@pytest.mark.notes("def-2.1.1")
def test_erratum_adding_implicit_functions_is_not_a_union():
    # notes: "easy to combine implicit curves/surfaces by simply adding them". Two unit spheres 4 apart: a point
    # on the first, (−1, 0, 0) + … , has f = 0 but f + g = 8 ≠ 0; the point (0, 0, 0) between them, inside
    # neither, has f + g = 6 > 0 — and f + g < 0 nowhere, so f + g = 0 is empty: no union, no intersection.
    f = lambda x: sphere(np.asarray(x) - [2.0, 0, 0], 1.0)[0]  # noqa: E731
    g = lambda x: sphere(np.asarray(x) + [2.0, 0, 0], 1.0)[0]  # noqa: E731
    on_first = np.array([1.0, 0, 0])
    assert f(on_first) == 0 and f(on_first) + g(on_first) == 8.0
    grid = np.stack(np.meshgrid(*[np.linspace(-4, 4, 41)] * 3, indexing="ij"), -1).reshape(-1, 3)
    total = f(grid) + g(grid)
    assert np.min(total) > 0  # f + g = (x² − 4 + …) sums to 2‖x‖² + 6 > 0: the zero set is empty
    assert implicit.union(f(on_first), g(on_first)) == 0  # min keeps the point on the union's boundary


@pytest.mark.notes("def-2.1.1")
def test_bad_input():
    with pytest.raises(ValueError, match="singular"):
        implicit.implicit_normal([0.0, 0, 0])
    with pytest.raises(ValueError, match="shape"):
        implicit.implicit_gaussian_curvature([1.0, 0, 0], np.eye(2))
    with pytest.raises(ValueError, match="finite"):
        implicit.classify([np.nan])
    with pytest.raises(ValueError):
        implicit.classify([1.0], atol=0)
    with pytest.raises(ValueError):
        implicit.union()


@pytest.mark.notes("def-2.1.1")
@given(st.integers(-300, 300), st.integers(-100, 100))
def test_implicit_curvatures_do_not_depend_on_the_scale_of_f(e, f_):
    # f and c·f have one zero set: ∇f and H_f scaled together by c = 10^e leave N̂, K, H and κ as they are; a change
    # of length unit (∇f by 1/s, H_f by 1/s², s = 10^f_) scales the curvatures by 1/s
    gradient = np.array([[0.3, -1.2, 0.8]])
    hessian = np.array([[[2, 0.1, 0], [0.1, 1, 0.3], [0, 0.3, -0.5]]])
    c, s = 10.0**e, 10.0**f_
    assume(abs(e - f_) <= 300 and abs(e - 2 * f_) <= 300)
    for fn, units in ((implicit.implicit_normal, 0), (implicit.implicit_gaussian_curvature, 2),
                      (implicit.implicit_mean_curvature, 1)):
        base = fn(gradient) if units == 0 else fn(gradient, hessian)
        scaled = fn(c * gradient) if units == 0 else fn(c / s * gradient, c / s / s * hessian) * s**units
        assert_allclose(scaled, base, rtol=1e-12)
