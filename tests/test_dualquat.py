"""§3.4.2–§3.4.5 dual quaternions: the identities of the notes as properties, screw motion, limits."""

import numpy as np
import pytest
from hypothesis import assume, given
from hypothesis import strategies as st
from numpy.testing import assert_allclose
from strategies import rigid_motions as rigid
from strategies import unit_quaternions as rotations

from fgraphics import dualquat as DQ
from fgraphics import quaternion as Q

finite = st.floats(-3, 3, allow_nan=False)
vec3 = st.tuples(finite, finite, finite).map(np.array)
dq_general = st.lists(finite, min_size=8, max_size=8).map(np.array)


def matrix(s):
    return DQ.matrix_from_dualquat(s)


# ------------------------------------------------------------------------------------------------ closed forms


@pytest.mark.notes("thm-3.4.1", "def-3.4.8")
def test_quarter_turn_then_lift():
    s = DQ.dualquat_from_rotation_translation(Q.quaternion_from_axis_angle([0, 0, 1.0], np.pi / 2), [0, 0, 1.0])
    assert_allclose(DQ.transform(s, [1.0, 0, 0]), [0, 1, 1], atol=1e-15)
    assert_allclose(DQ.transform_sandwich(s, [1.0, 0, 0]), [0, 1, 1], atol=1e-15)
    r, t = DQ.rotation_translation_from_dualquat(s)
    assert_allclose(t, [0, 0, 1], atol=1e-15)


@pytest.mark.notes("def-3.4.9", "thm-3.4.2", "thm-3.4.3")
def test_screw_of_a_rotation_about_an_offset_axis():
    # rotation by 90° about the vertical line through (1, 0, 0), then 2 up: R(x − c) + c + 2ẑ, c = (1, 0, 0)
    r = Q.quaternion_from_axis_angle([0, 0, 1.0], np.pi / 2)
    c = np.array([1.0, 0, 0])
    t = c - Q.rotate(r, c) + [0, 0, 2.0]
    l_hat, m, theta, d = DQ.screw_from_transform(r, t)
    assert_allclose(l_hat, [0, 0, 1], atol=1e-15)
    assert_allclose(m, np.cross(c, [0, 0, 1.0]), atol=1e-15)  # the line's moment c × l̂ = (0, −1, 0)
    assert theta == pytest.approx(np.pi / 2) and d == pytest.approx(2.0)
    assert_allclose(DQ.dualquat_from_screw(l_hat, m, theta, d), DQ.dualquat_from_rotation_translation(r, t),
                    atol=1e-15)


@pytest.mark.notes("thm-3.4.2")
def test_pure_translation_and_identity_limits():
    l_hat, m, theta, d = DQ.screw_from_transform([1.0, 0, 0, 0], [0.0, 3.0, 4.0])
    assert_allclose(l_hat, [0, 0.6, 0.8]) and np.all(m == 0) and theta == 0 and d == pytest.approx(5.0)
    with pytest.raises(ValueError, match="identity transformation has no screw axis"):
        DQ.screw_from_transform([1.0, 0, 0, 0], [0.0, 0, 0])
    s = DQ.dualquat_from_rotation_translation([1.0, 0, 0, 0], [1.0, 2, 3])
    assert_allclose(DQ.log(s), [0, 0, 0, 0, 0, 0.5, 1.0, 1.5])  # ln(1 + ε t/2) = ε t/2
    assert_allclose(DQ.power(s, 0.5), DQ.dualquat_from_rotation_translation([1.0, 0, 0, 0], [0.5, 1, 1.5]))
    identity = np.eye(8)[0]
    assert_allclose(DQ.log(identity), 0.0) and np.all(DQ.power(identity, 0.3) == identity)


# ----------------------------------------------------------------------------------------------- properties


@pytest.mark.notes("def-3.4.5", "def-3.4.7")
@given(rigid())
def test_unit_dual_quaternions(s):
    assert_allclose(DQ.multiply(s, DQ.quaternion_conjugate(s)), np.eye(8)[0], atol=1e-12)  # σσ* = 1
    assert DQ.is_unit(s)
    assert_allclose(DQ.norm(s), [1.0, 0.0], atol=1e-12)
    assert_allclose(DQ.inverse(s), DQ.quaternion_conjugate(s), atol=1e-12)


@pytest.mark.notes("def-3.4.4", "def-3.4.5", "def-3.4.6")
@given(dq_general, dq_general)
def test_conjugates_of_products(a, b):
    ab = DQ.multiply(a, b)
    assert_allclose(DQ.dual_conjugate(ab), DQ.multiply(DQ.dual_conjugate(a), DQ.dual_conjugate(b)), atol=1e-10)
    assert_allclose(DQ.quaternion_conjugate(ab),
                    DQ.multiply(DQ.quaternion_conjugate(b), DQ.quaternion_conjugate(a)), atol=1e-10)
    assert_allclose(DQ.composite_conjugate(ab),
                    DQ.multiply(DQ.composite_conjugate(b), DQ.composite_conjugate(a)), atol=1e-10)
    assert_allclose(DQ.composite_conjugate(DQ.composite_conjugate(a)), a)
    # σσ* = |p|² + 2ε(p0q0 + p·q) (Def 3.4.5)
    p, q = a[:4], a[4:]
    assert_allclose(DQ.multiply(a, DQ.quaternion_conjugate(a)), np.r_[p @ p, 0, 0, 0, 2 * p @ q, 0, 0, 0],
                    atol=1e-10)


@pytest.mark.notes("sec-3.4.2-inverse", "def-3.4.7")
@given(dq_general)
def test_inverse_and_normalisation(a):
    assume(np.linalg.norm(a[:4]) > 1e-2)
    assert_allclose(DQ.multiply(DQ.inverse(a), a), np.eye(8)[0], atol=1e-8)
    assert DQ.is_unit(DQ.normalize(a), atol=1e-9)


@pytest.mark.notes("def-3.4.8", "thm-3.4.1")
@given(rotations(), vec3, vec3)
def test_operator_is_rotation_then_translation(r, t, x):
    s = DQ.dualquat_from_rotation_translation(r, t)
    expected = Q.matrix_from_quaternion(r) @ x + t
    assert_allclose(DQ.transform(s, x), expected, atol=1e-11)
    assert_allclose(DQ.transform_sandwich(s, x), expected, atol=1e-11)
    assert_allclose(DQ.transform(-s, x), expected, atol=1e-11)  # σ and −σ: the same motion
    assert_allclose(matrix(s) @ np.r_[x, 1.0], np.r_[expected, 1.0], atol=1e-11)


@pytest.mark.notes("def-3.4.8")
@given(rigid(), rigid(), vec3)
def test_composition_order(s1, s2, x):
    # L_{σ₂σ₁} = L_σ₂ ∘ L_σ₁: σ₁ acts first
    assert_allclose(DQ.transform(DQ.multiply(s2, s1), x), DQ.transform(s2, DQ.transform(s1, x)), atol=1e-10)
    assert_allclose(matrix(DQ.multiply(s2, s1)), matrix(s2) @ matrix(s1), atol=1e-11)


@pytest.mark.notes("sec-3.4.3-homogeneous-matrix")
@given(rigid())
def test_matrix_round_trip(s):
    back = DQ.dualquat_from_matrix(matrix(s))
    assert np.allclose(back, s, atol=1e-11) or np.allclose(back, -s, atol=1e-11)


@pytest.mark.notes("thm-3.4.2", "thm-3.4.3", "def-3.4.9")
@given(rotations(), vec3, st.floats(-2, 2))
def test_screw_reconstruction(r, t, along):
    s = DQ.dualquat_from_rotation_translation(r, t)
    rv = Q.rotation_vector_from_quaternion(r)
    assume(np.linalg.norm(rv) > 1e-6)
    l_hat, m, theta, d = DQ.screw_from_transform(r, t)
    # points on the axis p = l̂ × m + λ l̂ move along it by d l̂: R p + t = p + d l̂
    p = np.cross(l_hat, m) + along * l_hat
    assert_allclose(Q.rotate(r, p) + t, p + d * l_hat, atol=1e-8 * (1 + np.linalg.norm(t)) / min(1, theta))
    assert abs(l_hat @ m) < 1e-9 * (1 + np.linalg.norm(m))
    # σ equals its screw form, up to the sign ±σ (the same motion)
    screw_form = DQ.dualquat_from_screw(l_hat, m, theta, d)
    tol = 1e-8 / min(1, theta)
    assert np.allclose(screw_form, s, atol=tol) or np.allclose(screw_form, -s, atol=tol)


@pytest.mark.notes("def-3.4.10", "thm-3.4.4", "sec-3.4.5-logarithm", "def-3.4.11")
@given(rigid(), st.floats(-2, 2), st.floats(-2, 2))
def test_exp_log_power(s, a, b):
    assume(s[0] > -0.99)  # away from r = −1, where ln has no principal value
    assert_allclose(DQ.exp(DQ.log(s)), s, atol=1e-10)
    assert_allclose(DQ.power(s, 1.0), s, atol=1e-10)
    assert_allclose(DQ.multiply(DQ.power(s, a), DQ.power(s, b)), DQ.power(s, a + b), atol=1e-9)
    assert DQ.is_unit(DQ.power(s, a), atol=1e-9)


@pytest.mark.notes("def-3.4.11", "thm-3.4.2")
@given(rotations(), vec3, st.floats(0.01, 1.0))
def test_power_scales_the_screw(r, t, a):
    # σ^ρ moves along the same screw: ρθ and ρd (for the q0 ≥ 0 sign; −σ's logarithm goes the long way round)
    r = Q.canonical(r)
    assume(0.05 < np.linalg.norm(Q.rotation_vector_from_quaternion(r)) < 3.0)
    s = DQ.dualquat_from_rotation_translation(r, t)
    l1, m1, th1, d1 = DQ.screw_from_dualquat(s)
    l2, m2, th2, d2 = DQ.screw_from_dualquat(DQ.power(s, a))
    assert th2 == pytest.approx(a * th1, rel=1e-9) and d2 == pytest.approx(a * d1, rel=1e-8, abs=1e-10)
    assert_allclose(m2, m1, atol=1e-8)
    assert_allclose(l2, l1, atol=1e-10)


@pytest.mark.notes("def-3.4.10", "sec-3.4.5-logarithm")
@given(st.floats(1e-15, 1e-4), vec3, vec3)
def test_stable_near_the_identity(theta, axis, t):
    assume(np.linalg.norm(axis) > 1e-3)
    s = DQ.dualquat_from_rotation_translation(Q.quaternion_from_axis_angle(axis, theta), t)
    assert np.all(np.isfinite(DQ.log(s)))
    assert_allclose(DQ.exp(DQ.log(s)), s, atol=1e-14 * (1 + np.linalg.norm(t)))
    assert_allclose(DQ.log(s)[5:], 0.5 * t, atol=1e-4 * (1 + np.linalg.norm(t)) * theta / 1e-4)


# ------------------------------------------------------------------------------------------------- bad input


@pytest.mark.parametrize("call, message", [
    (lambda: DQ.transform([1.0, 0, 0, 0, 0, 0, 0], [0, 0, 0.0]), r"expected shape \(\.\.\., 8\)"),
    (lambda: DQ.transform([2.0, 0, 0, 0, 0, 0, 0, 0], [0, 0, 0.0]), "expected unit norm"),
    (lambda: DQ.transform([1.0, 0, 0, 0, 1, 0, 0, 0], [0, 0, 0.0]), "not a unit dual quaternion"),
    (lambda: DQ.norm(np.r_[np.zeros(4), 1.0, 0, 0, 0]), "real part is zero"),
    (lambda: DQ.inverse(np.r_[np.zeros(4), 1.0, 0, 0, 0]), "zero quaternion"),
    (lambda: DQ.log(np.r_[-1.0, 0, 0, 0, 0, 0, 0, 0]), "negative real"),
    (lambda: DQ.screw_coordinates([0, 0, 0.0], [0, 0, 0.0]), "non-zero direction"),
    (lambda: DQ.dualquat_from_screw([0, 0, 1.0], [0, 0, 1.0], 1.0, 0.0), "perpendicular"),
    (lambda: DQ.dualquat_from_matrix(np.eye(3)), r"expected shape \(\.\.\., 4, 4\)"),
    (lambda: DQ.dualquat_from_matrix(np.diag([1.0, 1, 1, 2])), "last row"),
])
def test_bad_input(call, message):
    with pytest.raises(ValueError, match=message):
        call()


def test_normalize_on_request_and_batches():
    s = 2 * DQ.dualquat_from_rotation_translation([1.0, 0, 0, 0], [1.0, 0, 0])
    assert_allclose(DQ.transform(s, [0, 0, 0.0], normalize=True), [1, 0, 0])
    batch = DQ.dualquat_from_rotation_translation(np.tile([1.0, 0, 0, 0], (5, 1)), np.eye(3)[[0, 1, 2, 0, 1]])
    assert DQ.transform(batch, [0, 0, 0.0]).shape == (5, 3)
    assert DQ.power(batch, 0.5).shape == (5, 8)


@pytest.mark.notes("sec-3.4.5-logarithm", "def-3.4.10")
@pytest.mark.parametrize("theta", [1e-3, 1e-2, 0.0999, 0.1001, 0.7])
def test_log_and_exp_keep_full_accuracy_at_small_angles(theta):
    # the dual part w of ln σ against 40-digit arithmetic: no cancellation in (½ − ¼θcot(θ/2))/θ² or in S'
    mpmath = pytest.importorskip("mpmath")
    u = np.array([1.0, 2.0, 2.0]) / 3
    t = np.array([0.3, -1.0, 2.0])
    s = DQ.dualquat_from_rotation_translation(Q.quaternion_from_axis_angle(u, theta), t)
    with mpmath.workdps(40):
        th = mpmath.mpf(theta)
        k = th * mpmath.cot(th / 2)
        c = (mpmath.mpf(1) / 2 - k / 4) / th**2
        om = [th * mpmath.mpf(x) for x in u]
        tt = [mpmath.mpf(x) for x in t]
        td = sum(a * b for a, b in zip(tt, om))
        cr = [tt[1] * om[2] - tt[2] * om[1], tt[2] * om[0] - tt[0] * om[2], tt[0] * om[1] - tt[1] * om[0]]
        w = [float(cr[i] / 4 + k / 4 * tt[i] + c * td * om[i]) for i in range(3)]
    assert_allclose(DQ.log(s)[5:], w, rtol=1e-14, atol=1e-15)
    assert_allclose(DQ.exp(DQ.log(s)), s, atol=2e-15)


@pytest.mark.notes("def-3.4.7")
@given(rigid(), st.sampled_from([1e-300, 1e-160, 1.0, 1e160, 1e300]))
def test_the_dual_norm_and_normalisation_rescale_from_1e_300_to_1e300(sigma, s):
    """‖s σ‖ = s ‖σ‖ (both parts) and (s σ)/‖s σ‖ = σ for a unit σ, at every scale float64 holds."""
    assert_allclose(DQ.norm(s * sigma), [s, 0.0], rtol=1e-14, atol=1e-14 * s)
    assert_allclose(DQ.normalize(s * sigma), sigma, rtol=0, atol=1e-14)


@pytest.mark.notes("def-3.4.8")
@given(rigid())
def test_canonical_picks_the_p0_positive_sign_of_the_same_motion(sigma):
    x = np.array([[0.3, -1.0, 2.0], [1.0, 0.5, 0.0]])
    for s in (sigma, -sigma):
        c = DQ.canonical(s)
        assert c[0] >= 0 and (np.array_equal(c, s) or np.array_equal(c, -s))
        assert_allclose(DQ.transform(c, x), DQ.transform(s, x), atol=1e-12)
        assert np.array_equal(DQ.canonical(c), c)
    # p0 = 0: the first non-zero component of p decides (a half turn about −z becomes one about +z)
    assert DQ.canonical([0, 0, 0, -1.0, 0, 1, 0, 0]).tolist() == [0, 0, 0, 1, 0, -1, 0, 0]


@pytest.mark.notes("def-3.4.8", "thm-3.4.1")
@given(rotations(), st.integers(-300, 300))
def test_motions_with_translations_from_1e_minus_300_to_1e300(r, e):
    # a translation and points × s move together: the unit check p·q = 0 is relative to ‖q‖ = ‖t‖/2 (absolute
    # 1e-9, it refused σ = r + ε t r/2 for ‖t‖ ≳ 1e7: the rounding of p·q grows with t)
    s = 10.0**e
    t, x = np.array([1.0, -2.0, 0.5]), np.array([[0.3, 0.2, -1.0], [2.0, 1.0, 0.0]])
    sigma, scaled = DQ.dualquat_from_rotation_translation(r, t), DQ.dualquat_from_rotation_translation(r, t * s)
    assert_allclose(DQ.transform(scaled, x * s) / s, DQ.transform(sigma, x), atol=1e-12)
    assert_allclose(DQ.rotation_translation_from_dualquat(scaled)[1] / s, t, rtol=1e-13)


@pytest.mark.notes("sec-3.4.5-logarithm", "def-3.4.11")
@given(rigid(), st.floats(0.2, 5.0), st.floats(-3, 3), st.floats(-2, 2))
def test_log_and_power_of_a_non_unit_dual_quaternion(sigma, a, b, rho):
    # σ = (a + εb) σ̂ with σ̂ unit: ln σ = ln a + ε b/a + ln σ̂ (the dual scalar commutes), e^{ln σ} = σ, and σ^ρ is
    # (a + εb)^ρ σ̂^ρ = (a^ρ + ε ρ a^{ρ−1} b) σ̂^ρ
    scalar = np.array([a, 0, 0, 0, b, 0, 0, 0])
    s = DQ.multiply(scalar, sigma)
    assume(sigma[0] > -0.99)  # away from θ = 2π (no principal logarithm)
    assert_allclose(DQ.exp(DQ.log(s, unit=False)), s, atol=1e-11 * max(1, np.abs(s).max()))
    expected = DQ.multiply(np.array([a**rho, 0, 0, 0, rho * a ** (rho - 1) * b, 0, 0, 0]), DQ.power(sigma, rho))
    assert_allclose(DQ.power(s, rho, unit=False), expected, atol=1e-10 * max(1, np.abs(expected).max()))
    with pytest.raises(ValueError, match="unit"):  # a non-unit σ needs unit=False (or normalize=True)
        DQ.log(DQ.multiply([2.0, 0, 0, 0, 0, 0, 0, 0], sigma))
