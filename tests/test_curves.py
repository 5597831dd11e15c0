"""§1.1 curves: closed forms, properties that could fail, bad input."""

import numpy as np
import pytest
from hypothesis import assume, example, given
from hypothesis import strategies as st
from numpy.testing import assert_allclose
from strategies import curves as curve_strategy
from strategies import jet, parameters, rotations, well_conditioned

from fgraphics import curves
from fgraphics.registry.cases.curves import TrigPolyCurve, circle, helix

# Property tests compare quantities recomputed from transformed derivative arrays. Conditioning: κ loses
# ~eps/sin∠(γ', γ''), τ ~eps/sin²; with sin ≥ 1e-3 (strategies.well_conditioned) 1e-7 relative is ample.
PROPERTY_RTOL = 1e-7


# ------------------------------------------------------------------------------------------------ closed forms


@pytest.mark.notes("sec-1.1.3-curvature", "def-1.1.8", "sec-1.1.3-frenet-serret")
@pytest.mark.parametrize("a, b", [(2.0, 1.0), (1.0, -0.5), (0.3, 4.0)])
def test_helix_curvature_and_torsion(a, b):
    # (a cos t, a sin t, b t): κ = a/(a² + b²), τ = b/(a² + b²), speed √(a² + b²), for every t
    t = np.linspace(-3, 3, 11)
    f = curves.frenet_frame(*jet(helix(a, b), t))
    assert_allclose(f.kappa, a / (a**2 + b**2), rtol=1e-14)
    assert_allclose(f.tau, b / (a**2 + b**2), rtol=1e-14)
    assert_allclose(f.speed, np.hypot(a, b), rtol=1e-15)
    # N̂ points to the axis: −(cos t, sin t, 0)
    assert_allclose(f.N, -np.stack([np.cos(t), np.sin(t), 0 * t], -1), atol=1e-15)


@pytest.mark.notes("def-1.1.6", "sec-1.1.3-curvature")
@pytest.mark.parametrize("R", [0.5, 1.0, 3.0])
def test_circle_curvature_is_one_over_radius(R):
    t = np.linspace(0, 2 * np.pi, 9)
    d1, d2 = jet(circle(R, dim=2), t, (1, 2))
    assert_allclose(curves.curvature(d1, d2), 1 / R, rtol=1e-14)
    assert_allclose(curves.signed_curvature(d1, d2), 1 / R, rtol=1e-14)
    d1, d2 = jet(circle(R, dim=2, clockwise=True), t, (1, 2))
    assert_allclose(curves.signed_curvature(d1, d2), -1 / R, rtol=1e-14)


@pytest.mark.notes("def-1.1.8", "sec-1.1.3-curvature")
def test_twisted_cubic_at_one():
    # (t, t², t³) at t = 1: γ' = (1, 2, 3), γ'' = (0, 2, 6), γ''' = (0, 0, 6), γ' × γ'' = (6, −6, 2)
    # κ = √76 / 14^{3/2}, τ = (γ' × γ'')·γ''' / ‖γ' × γ''‖² = 12/76 = 3/19
    d = ([1.0, 2.0, 3.0], [0.0, 2.0, 6.0], [0.0, 0.0, 6.0])
    assert_allclose(curves.curvature(d[0], d[1]), np.sqrt(76) / 14**1.5, rtol=1e-15)
    assert_allclose(curves.torsion(*d), 3 / 19, rtol=1e-15)


@pytest.mark.notes("sec-1.1.3-curvature", "def-1.1.6")
def test_ellipse_curvature_at_vertices():
    # (a cos t, b sin t): κ(0) = a/b² at the end of the major axis, κ(π/2) = b/a²
    a, b = 3.0, 1.0
    e = TrigPolyCurve("ellipse", ((0, 0),), ((a, 0),), ((0, b),), (1.0,))
    d1, d2 = jet(e, np.array([0.0, np.pi / 2]), (1, 2))
    assert_allclose(curves.signed_curvature(d1, d2), [a / b**2, b / a**2], rtol=1e-14)


@pytest.mark.notes("def-1.1.2", "def-1.1.3", "def-1.1.4", "def-1.1.7")
def test_unit_circle_frame():
    # (cos t, sin t, 0) at t = 0: T̂ = ŷ, N̂ = −x̂, B̂ = ẑ
    d1, d2 = [0.0, 1.0, 0.0], [-1.0, 0.0, 0.0]
    assert curves.speed(d1) == 1.0
    assert_allclose(curves.unit_tangent(d1), [0, 1, 0])
    assert_allclose(curves.unit_normal(d1, d2), [-1, 0, 0])
    assert_allclose(curves.binormal(d1, d2), [0, 0, 1])


@pytest.mark.notes("sec-1.1.3-osculating-circle")
def test_osculating_circle_of_a_helix():
    # helix a = 2, b = 1: radius (a² + b²)/a = 2.5, centre γ + 2.5 N̂ at t = 0 is (2, 0, 0) + 2.5(−1, 0, 0)
    g, d1, d2 = jet(helix(2.0, 1.0), 0.0, (0, 1, 2))
    c = curves.osculating_circle(g, d1, d2)
    assert_allclose(c.radius, 2.5, rtol=1e-15)
    assert_allclose(c.center, [-0.5, 0.0, 0.0], atol=1e-15)
    assert_allclose(c.normal, curves.binormal(d1, d2))


@pytest.mark.notes("sec-1.1.1-arc-length")
def test_arc_length_of_a_helix_turn():
    # one turn of (a cos t, a sin t, b t): 2π √(a² + b²)
    assert curves.arc_length(lambda t: helix(2.0, 1.0).derivative(t, 1), 0, 2 * np.pi) == pytest.approx(
        2 * np.pi * np.sqrt(5), rel=1e-13)


@pytest.mark.notes("def-1.1.5")
def test_unit_speed_reparameterisation_of_a_parabola():
    # (t, t²) on [0, 1]: s(t) = (2t√(1+4t²) + asinh 2t)/4
    phi = curves.unit_speed_reparameterization(lambda t: np.stack([np.ones_like(t), 2 * t], -1), 0.0, 1.0)
    t = np.linspace(0, 1, 7)
    s_exact = (2 * t * np.sqrt(1 + 4 * t**2) + np.arcsinh(2 * t)) / 4
    assert_allclose(phi.arc_length(t), s_exact, rtol=1e-14, atol=1e-15)
    assert_allclose(phi.parameter(s_exact), t, atol=1e-13)


# ----------------------------------------------------------------------------------------------- properties


def tau_rounding(d1, d2, d3) -> float:
    """τ's absolute rounding error: each component of γ′ × γ″ is rounded by ~2ε‖γ′‖‖γ″‖, which the triple product
    carries as ~ε‖γ′‖‖γ″‖‖γ‴‖ over ‖γ′ × γ″‖² (large where γ′ and γ″ are near parallel, or where τ is 0 only
    because a component cancels exactly) — with a factor 8 for the three products and the division."""
    cross = np.linalg.norm(np.cross(d1, d2))
    return 8 * np.finfo(float).eps * np.linalg.norm(d1) * np.linalg.norm(d2) * np.linalg.norm(d3) / cross**2


@pytest.mark.notes("sec-1.1.3-curvature", "def-1.1.8")
@given(curve_strategy(), parameters, rotations(), st.tuples(*[st.floats(-5, 5)] * 3))
def test_curvature_and_torsion_invariant_under_rigid_motion(c, t, R, shift):
    # x ↦ R x + shift changes every derivative by R only; κ and τ are unchanged, the frame rotates with R
    d = jet(c, t)
    assume(well_conditioned(d[0], d[1]))
    moved = [R @ x for x in d]
    f, g = curves.frenet_frame(*d), curves.frenet_frame(*moved)
    assert_allclose(g.kappa, f.kappa, rtol=PROPERTY_RTOL)
    assert_allclose(g.tau, f.tau, rtol=PROPERTY_RTOL, atol=1e-12 * abs(f.kappa))
    assert_allclose(g.B, R @ f.B, atol=1e-9)


@pytest.mark.notes("def-1.1.8")
@given(curve_strategy(), parameters)
def test_reflection_flips_torsion_not_curvature(c, t):
    # a mirror is not a rigid motion (det −1): κ stays, τ changes sign
    d = jet(c, t)
    assume(well_conditioned(d[0], d[1]))
    M = np.diag([1.0, 1.0, -1.0])
    f, g = curves.frenet_frame(*d), curves.frenet_frame(*[M @ x for x in d])
    assert_allclose(g.kappa, f.kappa, rtol=PROPERTY_RTOL)
    assert_allclose(g.tau, -f.tau, rtol=PROPERTY_RTOL, atol=1e-12 * abs(f.kappa))


@pytest.mark.notes("def-1.1.5", "sec-1.1.3-curvature", "def-1.1.8", "def-1.1.3")
@given(curve_strategy(), parameters, st.floats(0.2, 3.0), st.floats(-2.0, 2.0), st.floats(0.0, 1.0),
       st.sampled_from([1.0, -1.0]))
# a plane curve whose τ = 0 comes from an exact cancellation in γ′ × γ″ (found by hypothesis in CI: −5e-13)
@example(TrigPolyCurve("plane", ((0.0, 0.0, 0.0), (0.0, 1.0, 0.75), (0.125, 0.0, 0.0), (0.0, 0.0, 0.0)), (),
                       (), ()), 0.0, 0.2, 1.0, 0.0, 1.0)
def test_invariance_under_reparameterisation(c, u, alpha, beta, gamma3, orientation):
    # γ̃(u) = γ(φ(u)), φ(u) = ±(αu + βu²/2... ) via its derivatives at u: φ' = ±α, φ'' = β, φ''' = γ3;
    # chain rule: γ̃' = γ'φ', γ̃'' = γ''φ'² + γ'φ'', γ̃''' = γ'''φ'³ + 3γ''φ'φ'' + γ'φ'''.
    # κ and τ do not depend on the parameterisation; T̂ flips with the orientation (φ' < 0).
    d1, d2, d3 = jet(c, u)
    assume(well_conditioned(d1, d2))
    p1, p2, p3 = orientation * alpha, beta, gamma3
    e1 = d1 * p1
    e2 = d2 * p1**2 + d1 * p2
    e3 = d3 * p1**3 + 3 * d2 * p1 * p2 + d1 * p3
    assume(well_conditioned(e1, e2))
    f, g = curves.frenet_frame(d1, d2, d3), curves.frenet_frame(e1, e2, e3)
    assert_allclose(g.kappa, f.kappa, rtol=PROPERTY_RTOL)
    assert_allclose(g.tau, f.tau, rtol=PROPERTY_RTOL,
                    atol=1e-12 * abs(f.kappa) + tau_rounding(d1, d2, d3) + tau_rounding(e1, e2, e3))
    assert_allclose(g.T, orientation * f.T, atol=1e-12)
    assert_allclose(g.N, f.N, atol=1e-7)


@pytest.mark.notes("sec-1.1.3-frenet-serret")
@given(curve_strategy(), parameters)
def test_frame_is_orthonormal_and_right_handed(c, t):
    d = jet(c, t)
    assume(well_conditioned(d[0], d[1]))
    f = curves.frenet_frame(*d)
    F = np.stack([f.T, f.N, f.B])
    assert_allclose(F @ F.T, np.eye(3), atol=1e-12)
    assert np.linalg.det(F) == pytest.approx(1.0, abs=1e-12)
    assert f.kappa >= 0


@pytest.mark.notes("sec-1.1.3-frenet-serret", "sec-1.1.3-frenet-serret-matrix")
@given(curve_strategy(), parameters)
def test_frenet_serret_equations_hold(c, t):
    # analytic frame derivatives (independent of κ, τ) satisfy F' = A F; A is skew-symmetric
    d = jet(c, t)
    assume(well_conditioned(d[0], d[1], min_sine=1e-2))
    scale = np.linalg.norm(d[0]) * (1 + np.linalg.norm(d[1]) + np.linalg.norm(d[2]))
    assert np.abs(curves.frenet_serret_residual(*d)).max() <= 1e-9 * scale / 1e-2**2
    A = curves.frenet_serret_matrix(*d)
    assert_allclose(A, -A.T, atol=0)


@pytest.mark.notes("sec-1.1.3-frenet-serret")
@given(curve_strategy(), st.floats(-0.8, 0.8))
def test_frenet_serret_by_finite_differences(c, t):
    # an independent check of the equations: central differences D(h) of the frame along t converge to A F at
    # the rate O(h²) — halving h divides the error by ~4. A wrong A (say, without the speed) leaves an error
    # that does not shrink.
    def frame_at(ts):
        f = curves.frenet_frame(*jet(c, ts))
        return np.stack([f.T, f.N, f.B], axis=-2)

    d0 = jet(c, t)
    assume(well_conditioned(d0[0], d0[1], min_sine=5e-2))
    # the frame turns smoothly over [t - h, t + h] only if the turning acceleration |gamma''_perp| dominates
    # h |gamma'''| (near an inflection N flips inside the stencil)
    turning = np.linalg.norm(np.cross(d0[0], d0[1])) / np.linalg.norm(d0[0])
    assume(turning >= 1e-2 * (1 + np.linalg.norm(d0[2])))
    AF = curves.frenet_serret_matrix(*d0) @ frame_at(t)
    errors = []
    for h in (1e-3, 5e-4):
        ts = np.array([t - h, t + h])
        d1, d2 = jet(c, ts, (1, 2))
        assume(all(well_conditioned(d1[i], d2[i], min_sine=5e-2) for i in range(2)))
        F = frame_at(ts)
        errors.append(np.abs((F[1] - F[0]) / (2 * h) - AF).max())
    assert errors[1] <= errors[0] / 3 or errors[1] < 1e-8 * (1 + np.abs(AF).max())


@pytest.mark.notes("sec-1.1.1-arc-length")
@given(curve_strategy(), st.floats(-1, 0), st.floats(0, 0.5), st.floats(0.5, 1))
def test_arc_length_is_additive_and_signed(c, a, b, e):
    gp = lambda t: c.derivative(t, 1)  # noqa: E731
    whole = curves.arc_length(gp, a, e)
    assert whole == pytest.approx(curves.arc_length(gp, a, b) + curves.arc_length(gp, b, e), rel=1e-10, abs=1e-12)
    assert curves.arc_length(gp, e, a) == pytest.approx(-whole, rel=1e-12, abs=1e-15)


@pytest.mark.notes("def-1.1.5")
@given(curve_strategy(), st.floats(0.3, 2.0))
def test_unit_speed_curve_has_speed_one(c, length):
    gp = lambda t: c.derivative(t, 1)  # noqa: E731
    grid = np.linspace(0, length, 201)
    assume(np.linalg.norm(gp(grid), axis=-1).min() > 1e-2)
    phi = curves.unit_speed_reparameterization(gp, 0.0, length)
    # γ̃(σ) = γ(φ(σ)): central differences of γ̃ have length 1 up to O(h²) truncation
    h = 1e-5
    sigma = np.linspace(0.1, 0.9, 5) * phi.length
    speed = np.linalg.norm(c.derivative(phi.parameter(sigma + h)) - c.derivative(phi.parameter(sigma - h)),
                           axis=-1) / (2 * h)
    assert_allclose(speed, 1.0, atol=1e-6)
    # round trip s(φ(σ)) = σ
    assert_allclose(phi.arc_length(phi.parameter(sigma)), sigma, rtol=1e-12)


@pytest.mark.notes("def-1.1.6")
@given(curve_strategy(dim=2), parameters)
def test_signed_curvature_is_the_rate_of_the_tangential_angle(c, t):
    # κₛ = dφ/ds with φ = atan2(y', x'): central difference of φ over s' (independent of the closed form)
    h = 1e-5
    d1 = c.derivative(np.array([t - h, t, t + h]), 1)
    d2 = c.derivative(t, 2)
    assume(np.linalg.norm(d1, axis=-1).min() > 1e-1)
    phi = np.unwrap(np.arctan2(d1[:, 1], d1[:, 0]))
    rate = (phi[2] - phi[0]) / (2 * h) / np.linalg.norm(d1[1])
    k = curves.signed_curvature(d1[1], d2)
    assert k == pytest.approx(rate, rel=1e-5, abs=1e-5 * (1 + np.linalg.norm(d2)))
    assert abs(k) == pytest.approx(curves.curvature(d1[1], d2), rel=1e-12, abs=1e-15)


@pytest.mark.notes("sec-1.1.3-curvature")
@given(curve_strategy(), parameters)
def test_curvature_in_n_dimensions_agrees_with_the_cross_product(c, t):
    # κ = ‖γ''⊥‖/s'² (any n) equals ‖γ' × γ''‖/s'³ in ℝ³, and embedding in ℝ⁵ changes nothing
    d1, d2 = jet(c, t, (1, 2))
    assume(np.linalg.norm(d1) > 1e-2)
    k = curves.curvature(d1, d2)
    assert k == pytest.approx(np.linalg.norm(np.cross(d1, d2)) / np.linalg.norm(d1) ** 3, rel=1e-9, abs=1e-12)
    pad = np.zeros(2)
    assert curves.curvature(np.r_[d1, pad], np.r_[d2, pad]) == pytest.approx(k, rel=1e-14, abs=1e-300)


@pytest.mark.notes("sec-1.1.3-osculating-circle")
@given(curve_strategy(), parameters)
def test_osculating_circle_touches_to_second_order(c, t):
    # the curve stays on the circle to O(h³): | ‖γ(t ± h) − centre‖ − R | ≪ h² for small h
    g, d1, d2 = jet(c, t, (0, 1, 2))
    assume(well_conditioned(d1, d2, min_sine=1e-1))
    circ = curves.osculating_circle(g, d1, d2)
    assume(circ.radius < 50)
    h = 1e-3
    near = c.derivative(np.array([t - h, t + h]))
    gap = np.abs(np.linalg.norm(near - circ.center, axis=-1) - circ.radius)
    assert gap.max() <= 1e-6 * (1 + np.linalg.norm(c.derivative(t, 3))) * (1 + circ.radius) ** 2


# ------------------------------------------------------------------------------------------------- bad input


@pytest.mark.notes("def-1.1.3")
def test_zero_speed_is_reported_with_the_parameter():
    with pytest.raises(ValueError, match=r"zero speed.*at t = 0\.0"):
        curves.unit_tangent([0.0, 0.0, 0.0], t=0.0)
    with pytest.raises(ValueError, match=r"at t = 2\.0"):
        curves.curvature([[1.0, 0, 0], [0.0, 0, 0]], [[0, 1.0, 0], [0, 1.0, 0]], t=[1.0, 2.0])
    with pytest.raises(ValueError, match=r"at index \(1,\)"):
        curves.frenet_frame([[1.0, 0, 0], [0.0, 0, 0]], [[0, 1.0, 0]] * 2, [[0, 0, 1.0]] * 2)


@pytest.mark.notes("def-1.1.4", "def-1.1.7", "def-1.1.8")
def test_zero_curvature_raises_or_gives_nan():
    line = ([2.0, 3.0, -1.0], [0.0, 0.0, 0.0], [0.0, 0.0, 0.0])
    for f in (curves.unit_normal, curves.binormal):
        with pytest.raises(ValueError, match="zero curvature"):
            f(*line[:2])
    with pytest.raises(ValueError, match="zero curvature"):
        curves.torsion(*line)
    assert curves.curvature(*line[:2]) == 0.0  # κ = 0 is an answer, not an error
    assert np.all(np.isnan(curves.unit_normal(*line[:2], undefined="nan")))
    assert np.isnan(curves.torsion(*line, undefined="nan"))
    circ = curves.osculating_circle([0.0, 0, 0], *line[:2], undefined="nan")
    assert circ.radius == np.inf and np.all(np.isnan(circ.center))
    # γ'' parallel to γ' (accelerating along a line) is zero curvature too
    with pytest.raises(ValueError, match="zero curvature"):
        curves.unit_normal([1.0, 2.0, 3.0], [2.0, 4.0, 6.0])


@pytest.mark.parametrize(
    "call, message",
    [
        (lambda: curves.curvature([np.nan, 0, 1], [0, 1, 0]), "gamma_prime: expected finite values"),
        (lambda: curves.curvature([1.0, 0, 0], [0, np.inf, 0]), "gamma_second: expected finite values"),
        (lambda: curves.torsion([1.0, 0], [0, 1.0], [0, 0.0]), r"expected shape \(\.\.\., 3\)"),
        (lambda: curves.signed_curvature([1.0, 0, 0], [0, 1.0, 0]), r"expected shape \(\.\.\., 2\)"),
        (lambda: curves.curvature([[1.0, 0, 0]], [[0, 1.0, 0]] * 2), "expected the same shape"),
        (lambda: curves.unit_tangent("abc"), "gamma_prime: expected a real numeric array"),
        (lambda: curves.unit_tangent([1.0, 0, 0], undefined="zero"), "undefined: expected 'raise' or 'nan'"),
        (lambda: curves.arc_length([1, 2, 3], 0, 1), "gamma_prime: expected a callable"),
        (lambda: curves.arc_length(lambda t: [np.nan, 1.0], 0, 1), "expected finite values"),
        (lambda: curves.arc_length(lambda t: [1.0, 0.0], 0, np.inf), "b: expected a finite number"),
        (lambda: curves.unit_speed_reparameterization(lambda t: np.ones((np.size(t), 2)), 1, 0), "b > a"),
        (lambda: curves.unit_speed_reparameterization(lambda t: np.zeros((np.size(t), 2)), 0, 1), "does not move"),
    ],
)
def test_bad_input_gets_a_clear_value_error(call, message):
    with pytest.raises(ValueError, match=message):
        call()


def test_overflow_is_reported_not_returned():
    # κ = ‖γ''⊥‖/s'² with s' = 1e-170: s'² underflows and κ ~ 1e340 exceeds float64; 1e-120 is still fine
    with pytest.raises(ValueError, match="not representable"):
        curves.curvature([1e-170, 0, 0], [0, 1.0, 0])
    assert np.isinf(curves.curvature([1e-170, 0, 0], [0, 1.0, 0], undefined="nan"))
    assert curves.curvature([1e-120, 0, 0], [0, 1.0, 0]) == pytest.approx(1e240)


def test_batched_shapes():
    t = np.linspace(0, 1, 12).reshape(3, 4)
    d = jet(helix(1.0, 1.0), t)
    f = curves.frenet_frame(*d)
    assert f.T.shape == (3, 4, 3) and f.kappa.shape == (3, 4)
    assert curves.frenet_serret_matrix(*d).shape == (3, 4, 3, 3)


@pytest.mark.notes("def-1.1.3", "def-1.1.4", "def-1.1.7", "def-1.1.8", "sec-1.1.3-curvature")
@given(curve_strategy(), parameters, st.integers(-300, 300), st.integers(-100, 100), st.integers(-100, 100))
def test_the_frenet_apparatus_holds_from_1e_minus_300_to_1e300(curve, t, e, f, g):
    # γ' → aγ', γ'' → bγ'', γ''' → cγ''' (a = 10^e, b = 10^(e+f), c = 10^(e+g): any space scale and time rates)
    # leave T̂, N̂, B̂ as they are and give κ → (b/a²)κ, τ → (c/(ab))τ, s' → a s'; the unscaled formulas gave 0,
    # inf or NaN past 1e±154 (a cube of the speed, a cross product). Exponents are kept where the answers stay
    # floats: |e − f| ≤ 300 for κ, |g − e − f| ≤ 300 for τ
    d1, d2, d3 = jet(curve, t)
    assume(well_conditioned(d1, d2))
    assume(abs(e - f) <= 300 and abs(g - e - f) <= 300 and abs(e + f) <= 300 and abs(e + g) <= 300)
    a, b, c = 10.0**e, 10.0 ** (e + f), 10.0 ** (e + g)
    one, scaled = curves.frenet_frame(d1, d2, d3), curves.frenet_frame(a * d1, b * d2, c * d3)
    # τ and a projection's κₛ may be 0 (a planar curve): compared to within their rounding, relative to the
    # sizes they are made of
    cross = np.linalg.norm(np.cross(d1, d2))
    tau_atol = PROPERTY_RTOL * (c / a) / b * np.linalg.norm(d3) * np.linalg.norm(d1) * np.linalg.norm(d2) / cross**2
    assume(np.linalg.norm(d1[:2]) > 1e-2 * np.linalg.norm(d1))  # the projection to the plane still moves
    kappa_atol = PROPERTY_RTOL * (b / a) / a * np.linalg.norm(d2) / np.linalg.norm(d1[:2]) ** 2
    for field in ("T", "N", "B"):
        assert_allclose(getattr(scaled, field), getattr(one, field), atol=PROPERTY_RTOL)
    assert_allclose(scaled.kappa, one.kappa * (b / a) / a, rtol=PROPERTY_RTOL)
    assert_allclose(scaled.tau, one.tau * (c / a) / b, rtol=PROPERTY_RTOL, atol=tau_atol)
    assert_allclose(scaled.speed, one.speed * a, rtol=1e-15)
    assert_allclose(curves.curvature(a * d1, b * d2), one.kappa * (b / a) / a, rtol=PROPERTY_RTOL)
    assert_allclose(curves.torsion(a * d1, b * d2, c * d3), one.tau * (c / a) / b, rtol=PROPERTY_RTOL, atol=tau_atol)
    assert_allclose(curves.binormal(a * d1, b * d2), one.B, atol=PROPERTY_RTOL)
    assert_allclose(curves.signed_curvature(a * d1[:2], b * d2[:2]),
                    curves.signed_curvature(d1[:2], d2[:2]) * (b / a) / a, rtol=PROPERTY_RTOL, atol=kappa_atol)
