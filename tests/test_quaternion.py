"""§3.3 quaternions: closed forms, the identities of the notes as properties, limits and bad input."""

import numpy as np
import pytest
from hypothesis import assume, given
from hypothesis import strategies as st
from numpy.testing import assert_allclose
from strategies import unit_quaternions

from fgraphics import quaternion as Q

finite = st.floats(-3, 3, allow_nan=False)
quaternions = st.tuples(finite, finite, finite, finite).map(np.array)
vectors3 = st.tuples(finite, finite, finite).map(np.array)


I, J, K, ONE = (np.eye(4)[i] for i in (1, 2, 3, 0))


# ------------------------------------------------------------------------------------------------ closed forms


@pytest.mark.notes("def-3.3.1")
def test_fundamental_identity():
    # i² = j² = k² = ijk = −1, ij = k, jk = i, ki = j, ji = −k
    for x in (I, J, K):
        assert_allclose(Q.multiply(x, x), -ONE)
    assert_allclose(Q.multiply(Q.multiply(I, J), K), -ONE)
    assert_allclose(Q.multiply(I, J), K)
    assert_allclose(Q.multiply(J, K), I)
    assert_allclose(Q.multiply(K, I), J)
    assert_allclose(Q.multiply(J, I), -K)


@pytest.mark.notes("def-3.3.1", "def-3.3.2", "def-3.3.3", "def-3.3.4")
def test_small_worked_example():
    # p = 1 + 2i + 3j + 4k, q = 5 − i + 2k: pq = (5 + 2 − 8) + (10 − 1 + 6)i + ... by the notes' formula
    # p0q0 − p·q = 5 − (−2 + 0 + 8) = −1; p0q + q0p + p × q = (−1, 0, 2) + (10, 15, 20) + (6, −8, 3)
    p, q = np.array([1.0, 2, 3, 4]), np.array([5.0, -1, 0, 2])
    assert_allclose(Q.multiply(p, q), [-1.0, 15.0, 7.0, 25.0])
    assert_allclose(Q.conjugate(p), [1.0, -2, -3, -4])
    assert Q.norm(p) == pytest.approx(np.sqrt(30))
    assert_allclose(Q.inverse(p), np.array([1.0, -2, -3, -4]) / 30)


@pytest.mark.notes("def-3.3.5", "thm-3.3.1")
def test_quarter_turn_about_z():
    q = Q.quaternion_from_axis_angle([0, 0, 1.0], np.pi / 2)
    assert_allclose(Q.rotate(q, [1.0, 0, 0]), [0, 1, 0], atol=1e-15)  # right-handed: x → y
    assert_allclose(Q.rotate_sandwich(q, [1.0, 0, 0]), [0, 1, 0], atol=1e-15)
    assert_allclose(Q.matrix_from_quaternion(q), [[0, -1, 0], [1, 0, 0], [0, 0, 1]], atol=1e-15)
    axis, angle = Q.axis_angle_from_quaternion(q)
    assert_allclose(axis, [0, 0, 1]) and angle == pytest.approx(np.pi / 2)


@pytest.mark.notes("def-3.3.6", "thm-3.3.2", "sec-3.3.3-logarithm", "def-3.3.7")
def test_exp_log_power_closed_forms():
    assert_allclose(Q.exp([1.0, 0, 0, 0]), [np.e, 0, 0, 0])
    assert_allclose(Q.exp([0.0, np.pi, 0, 0]), [-1.0, 0, 0, 0], atol=1e-15)  # e^{iπ} = −1
    assert_allclose(Q.log([2.0, 0, 0, 0]), [np.log(2), 0, 0, 0])
    assert_allclose(Q.log([0.0, 0, 3.0, 0]), [np.log(3), 0, np.pi / 2, 0])
    assert_allclose(Q.power([0.0, 0, 0, 1.0], 2), [-1.0, 0, 0, 0], atol=1e-15)  # k² = −1
    assert_allclose(Q.power([4.0, 0, 0, 0], 0.5), [2.0, 0, 0, 0])


# ----------------------------------------------------------------------------------------------- properties


@pytest.mark.notes("def-3.3.3")
@given(quaternions, quaternions)
def test_norm_is_multiplicative(p, q):
    assert Q.norm(Q.multiply(p, q)) == pytest.approx(Q.norm(p) * Q.norm(q), rel=1e-13, abs=1e-13)


@pytest.mark.notes("def-3.3.2")
@given(quaternions, quaternions)
def test_conjugate_of_a_product_reverses(p, q):
    assert_allclose(Q.conjugate(Q.multiply(p, q)), Q.multiply(Q.conjugate(q), Q.conjugate(p)), atol=1e-12)
    assert_allclose(Q.multiply(Q.conjugate(q), q), Q.multiply(q, Q.conjugate(q)), atol=1e-12)
    assert_allclose(Q.conjugate(Q.conjugate(q)), q)


@pytest.mark.notes("def-3.3.1")
@given(quaternions, quaternions, quaternions)
def test_product_is_associative_and_not_commutative(p, q, r):
    assert_allclose(Q.multiply(Q.multiply(p, q), r), Q.multiply(p, Q.multiply(q, r)), atol=1e-11)
    # pq − qp = 2 p × q (vector parts)
    assert_allclose((Q.multiply(p, q) - Q.multiply(q, p))[1:], 2 * np.cross(p[1:], q[1:]), atol=1e-12)


@pytest.mark.notes("def-3.3.4")
@given(quaternions)
def test_inverse(q):
    assume(Q.norm(q) > 1e-3)
    assert_allclose(Q.multiply(Q.inverse(q), q), ONE, atol=1e-12)
    assert_allclose(Q.multiply(q, Q.inverse(q)), ONE, atol=1e-12)


@pytest.mark.notes("def-3.3.5", "thm-3.3.1")
@given(unit_quaternions(), vectors3)
def test_rotation_operator_is_a_rotation(q, vec):
    R = Q.matrix_from_quaternion(q)
    assert_allclose(R.T @ R, np.eye(3), atol=1e-13)
    assert np.linalg.det(R) == pytest.approx(1.0, abs=1e-13)
    assert_allclose(Q.rotate(q, vec), R @ vec, atol=1e-12)
    assert_allclose(Q.rotate(q, vec), Q.rotate_sandwich(q, vec), atol=1e-12)
    assert np.linalg.norm(Q.rotate(q, vec)) == pytest.approx(np.linalg.norm(vec), rel=1e-13, abs=1e-13)
    assert_allclose(Q.rotate(q, 2.5 * q[1:]), 2.5 * q[1:], atol=1e-12)  # the axis is fixed
    assert_allclose(Q.rotate(-q, vec), Q.rotate(q, vec), atol=1e-12)  # L_{−q} = L_q


@pytest.mark.notes("sec-3.3.2-composition")
@given(unit_quaternions(), unit_quaternions(), vectors3)
def test_composition(q, p, vec):
    # (L_q ∘ L_p)(v) = L_qp(v): p is applied first
    assert_allclose(Q.rotate(q, Q.rotate(p, vec)), Q.rotate(Q.multiply(q, p), vec), atol=1e-12)


@pytest.mark.notes("thm-3.3.1")
@given(vectors3, st.floats(-2 * np.pi, 2 * np.pi))
def test_axis_angle_rotation_is_rodrigues(axis, theta):
    # Theorem 3.3.1: L_q(v) = v cos θ + (û × v) sin θ + û(û·v)(1 − cos θ) (Rodrigues)
    assume(np.linalg.norm(axis) > 1e-3)
    u = axis / np.linalg.norm(axis)
    q = Q.quaternion_from_axis_angle(axis, theta)
    vec = np.array([0.3, -1.2, 2.0])
    rodrigues = vec * np.cos(theta) + np.cross(u, vec) * np.sin(theta) + u * (u @ vec) * (1 - np.cos(theta))
    assert_allclose(Q.rotate(q, vec), rodrigues, atol=1e-12)
    axis_back, angle_back = Q.axis_angle_from_quaternion(q, undefined="nan")
    if angle_back > 1e-6:
        assert_allclose(Q.rotate(Q.quaternion_from_axis_angle(axis_back, angle_back), vec), rodrigues, atol=1e-10)


@pytest.mark.notes("sec-3.3.2-rotation-matrix", "sec-3.3.2-quaternion-from-matrix")
@given(unit_quaternions())
def test_matrix_round_trip(q):
    back = Q.quaternion_from_matrix(Q.matrix_from_quaternion(q))
    assert Q.same_rotation(back, q, atol=1e-12) and back[0] >= 0


@pytest.mark.notes("def-3.3.6", "sec-3.3.3-logarithm")
@given(quaternions)
def test_exp_of_log_is_the_identity(q):
    assume(Q.norm(q) > 1e-3 and (np.linalg.norm(q[1:]) > 1e-9 or q[0] > 0))
    assert_allclose(Q.exp(Q.log(q)), q, rtol=1e-12, atol=1e-12 * Q.norm(q))


@pytest.mark.notes("def-3.3.6")
@given(quaternions)
def test_exp_is_the_series(q):
    # Definition 3.3.6 summed term by term (|q| ≤ 6: 60 terms leave < 1e-30)
    term, total = ONE.copy(), ONE.copy()
    for k in range(1, 60):
        term = Q.multiply(term, q) / k
        total = total + term
    assert_allclose(Q.exp(q), total, rtol=1e-12, atol=1e-12 * np.abs(total).max())


@pytest.mark.notes("def-3.3.7")
@given(unit_quaternions(), st.floats(-2, 2), st.floats(-2, 2))
def test_powers_add(q, a, b):
    assume(np.linalg.norm(q[1:]) > 1e-6 or q[0] > 0)
    assert_allclose(Q.multiply(Q.power(q, a), Q.power(q, b)), Q.power(q, a + b), atol=1e-12)
    assert_allclose(Q.power(q, 1.0), q, atol=1e-12)
    assert_allclose(Q.power(q, -1.0), Q.inverse(q), atol=1e-12)


@pytest.mark.notes("def-3.3.6", "sec-3.3.3-logarithm")
@given(st.floats(1e-15, 1e-3), vectors3)
def test_stable_near_the_identity(theta, axis):
    # tiny rotations: log/exp/power keep full relative accuracy (no 1/sin blow-up, no acos)
    assume(np.linalg.norm(axis) > 1e-3)
    u = axis / np.linalg.norm(axis)
    q = Q.quaternion_from_axis_angle(u, theta)
    tiny = 1e-13 * theta  # relative to the size of the result; components may be subnormal
    assert_allclose(Q.log(q)[1:], 0.5 * theta * u, rtol=1e-12, atol=tiny)
    assert_allclose(Q.rotation_vector_from_quaternion(q), theta * u, rtol=1e-12, atol=tiny)
    assert_allclose(Q.power(q, 0.5)[1:], np.sin(theta / 4) * u, rtol=1e-12, atol=tiny)
    assert_allclose(Q.exp(np.r_[0.0, 0.5 * theta * u]), q, rtol=1e-15, atol=tiny)


# ------------------------------------------------------------------------------------------------- limits and bad input


@pytest.mark.notes("def-3.3.4", "sec-3.3.3-logarithm")
def test_undefined_points_raise():
    with pytest.raises(ValueError, match="zero quaternion"):
        Q.inverse([0.0, 0, 0, 0])
    with pytest.raises(ValueError, match="zero quaternion"):
        Q.log([0.0, 0, 0, 0])
    with pytest.raises(ValueError, match="negative real"):
        Q.log([-2.0, 0, 0, 0])
    with pytest.raises(ValueError, match="identity rotation has no axis"):
        Q.axis_angle_from_quaternion([1.0, 0, 0, 0])
    axis, angle = Q.axis_angle_from_quaternion([1.0, 0, 0, 0], undefined="nan")
    assert angle == 0 and np.all(np.isnan(axis))
    assert_allclose(Q.rotation_vector_from_quaternion([1.0, 0, 0, 0]), 0.0)  # the limit value
    with pytest.raises(ValueError, match="axis: a rotation by a non-zero angle needs a non-zero axis"):
        Q.quaternion_from_axis_angle([0.0, 0, 0], 1.0)  # pytransform3d returns the identity here


@pytest.mark.parametrize(
    "call, message",
    [
        (lambda: Q.rotate([1.0, 1, 0, 0], [1.0, 0, 0]), "q: expected unit norm"),
        (lambda: Q.rotate([np.nan, 0, 0, 0], [1.0, 0, 0]), "q: expected finite values"),
        (lambda: Q.rotate([1.0, 0, 0], [1.0, 0, 0]), r"q: expected shape \(\.\.\., 4\)"),
        (lambda: Q.multiply([1.0, 0, 0, 0], [1.0, 0, 0]), r"q: expected shape \(\.\.\., 4\)"),
        (lambda: Q.quaternion_from_matrix(np.diag([1.0, 1, -1])), "R: not a rotation"),
        (lambda: Q.quaternion_from_matrix(np.eye(4)), r"R: expected shape \(\.\.\., 3, 3\)"),
        (lambda: Q.exp([800.0, 0, 0, 0]), "overflows"),
        (lambda: Q.power([1.0, 0, 0, 0], np.inf), "rho: expected finite values"),
    ],
)
def test_bad_input(call, message):
    with pytest.raises(ValueError, match=message):
        call()


def test_normalize_on_request():
    assert_allclose(Q.rotate([2.0, 0, 0, 0], [1.0, 2, 3], normalize=True), [1.0, 2, 3])
    assert_allclose(Q.normalize([0.0, 3, 0, 4]), [0, 0.6, 0, 0.8])


def test_batches_broadcast():
    q = Q.quaternion_from_axis_angle([0, 0, 1.0], np.linspace(0, np.pi, 5))
    assert Q.rotate(q, [1.0, 0, 0]).shape == (5, 3)
    assert Q.multiply(q, q[0]).shape == (5, 4)
    assert Q.matrix_from_quaternion(q).shape == (5, 3, 3)
    assert Q.power(q, 0.5).shape == (5, 4)
    assert Q.canonical(-q)[..., 0].min() >= 0


scales = st.sampled_from([1e-300, 1e-200, 1e-160, 1e-100, 1.0, 1e100, 1e160, 1e200, 1e300])


@pytest.mark.notes("def-3.3.3", "def-3.3.4")
@given(unit_quaternions(), scales)
def test_norms_normalisation_and_inverses_rescale_from_1e_300_to_1e300(q, s):
    """|s q| = s |q|, (s q)/|s q| = q, (s q)⁻¹ = q⁻¹/s and the rotation of s q (normalised) is q's: √(q·q) alone
    gives 0 below ~1e-154 and inf above ~1e154 (then q/|q| was 0 and rotate returned v unrotated)."""
    x = s * q
    assert Q.norm(x) == pytest.approx(s, rel=1e-15)
    assert_allclose(Q.normalize(x), q, rtol=0, atol=1e-15)
    assert_allclose(Q.inverse(x) * s, Q.inverse(q), rtol=0, atol=1e-15)
    assert_allclose(Q.rotate(x, [1.0, 2, 3], normalize=True), Q.rotate(q, [1.0, 2, 3]), rtol=0, atol=1e-14)
    # ln(s q) = ln s + ln q: the vector part ûθ does not depend on the scale (it came out 0 above ~1e154, where
    # ‖**q**‖ = inf by np.linalg.norm; found by tests/cli/test_fuzz.py through `fgraphics quat log`)
    assume(np.linalg.norm(q[1:]) > 1e-6 or q[0] > 0)
    assert_allclose(Q.log(x)[1:], Q.log(q)[1:], rtol=0, atol=1e-14)
    assert Q.log(x)[0] == pytest.approx(np.log(s), rel=1e-14, abs=1e-14)


# ------------------------------------------------------------------------------ rotation vectors, angles, matrices
@pytest.mark.notes("thm-3.3.1", "thm-3.3.2")
@given(vectors3)
def test_rotation_vectors_round_trip_and_agree_with_scipy(r):
    from scipy.spatial.transform import Rotation

    q = Q.quaternion_from_rotation_vector(r)
    assert_allclose(Q.norm(q), 1, rtol=1e-15)
    assert_allclose(q, Q.exp(np.r_[0.0, r / 2]), atol=1e-15)  # q = e^{r/2}
    assert_allclose(Q.canonical(q), Rotation.from_rotvec(r).as_quat(canonical=True)[[3, 0, 1, 2]], atol=1e-15)
    theta = np.linalg.norm(r)
    assume(theta < np.pi - 1e-6)  # θ ≥ π comes back as the equivalent 2π − θ about −û
    assert_allclose(Q.rotation_vector_from_quaternion(q), r, atol=1e-14)


@pytest.mark.notes("thm-3.3.1")
def test_rotation_vector_and_axis_closed_forms_and_limits():
    assert_allclose(Q.quaternion_from_rotation_vector([0, 0, np.pi / 2]), [np.sqrt(0.5), 0, 0, np.sqrt(0.5)],
                    rtol=1e-15)
    assert Q.quaternion_from_rotation_vector([0.0, 0, 0]).tolist() == [1, 0, 0, 0]
    tiny = Q.quaternion_from_rotation_vector([1e-300, 0, 0])  # sin(θ/2)/θ → ½, no 0/0 and no underflow of θ
    assert tiny[1] == 5e-301 and tiny[0] == 1
    # a zero axis is only an axis of the identity: allowed at θ = 0, refused otherwise
    assert Q.quaternion_from_axis_angle([0.0, 0, 0], 0.0).tolist() == [1, 0, 0, 0]
    with pytest.raises(ValueError, match="non-zero axis"):
        Q.quaternion_from_axis_angle([0.0, 0, 0], 0.1)
    assert_allclose(Q.quaternion_from_axis_angle([0, 0, 1e-300], np.pi), [0, 0, 0, 1], atol=1e-16)


@pytest.mark.notes("thm-3.3.1")
@given(st.floats(0, np.pi), st.sampled_from([1.0, 1e-8, 1e-15]))
def test_axis_angle_recovers_theta_to_two_ulps(theta, scale):
    import mpmath

    # θ as 2·atan2(‖q‖, q0) of the float quaternion, evaluated in 40 digits; near 0 and π included
    theta = theta * scale if scale < 1 else theta
    q = Q.quaternion_from_axis_angle([0.3, -0.5, 0.8], theta)
    _, got = Q.axis_angle_from_quaternion(q, undefined="nan")
    with mpmath.workdps(40):
        n = mpmath.sqrt(sum(mpmath.mpf(float(x)) ** 2 for x in q[1:]))
        exact = float(2 * mpmath.atan2(n, mpmath.mpf(float(q[0]))))
    assert abs(got - exact) <= 2 * np.spacing(max(exact, 1e-300))


@pytest.mark.notes("def-3.3.5")
def test_quaternion_from_matrix_projects_near_rotations_as_scipy_does():
    from scipy.spatial.transform import Rotation

    R = Rotation.random(50, random_state=3).as_matrix()
    rng = np.random.default_rng(0)
    for near in (np.round(R, 7), R + 1e-3 * rng.normal(size=R.shape)):  # printed to 7 digits; visibly off
        with pytest.raises(ValueError, match="project=True"):
            Q.quaternion_from_matrix(near)
        expected = Rotation.from_matrix(near).as_quat(canonical=True)[:, [3, 0, 1, 2]]
        assert_allclose(Q.quaternion_from_matrix(near, project=True), expected, atol=1e-15)
    # an exact rotation is its own projection; a reflection has none
    assert_allclose(Q.quaternion_from_matrix(R, project=True), Q.quaternion_from_matrix(R), atol=1e-15)
    with pytest.raises(ValueError, match="reflection"):
        Q.quaternion_from_matrix(np.diag([1.0, 1, -1]), project=True)


@pytest.mark.notes("sec-3.3.3-logarithm")
@pytest.mark.parametrize("t", [1e-2, 1.1e-4, 0.9e-4, 1e-8])
def test_the_log_of_a_unit_quaternion_near_the_identity_is_accurate_in_every_component(t):
    # ln|q| of a unit q is rounding-level; taken as log(‖q‖) it was eps, 1e-12 relative beside a vector part of 1e-4
    mp = pytest.importorskip("mpmath")
    mp.mp.dps = 40
    u = np.array([2.0, -1.0, 2.0]) / 3.0
    q = np.r_[np.cos(t), np.sin(t) * u]
    x = [mp.mpf(float(c)) for c in q]
    n = mp.sqrt(x[1] ** 2 + x[2] ** 2 + x[3] ** 2)
    exact = np.array([float(mp.log(mp.sqrt(sum(c * c for c in x))))] + [float(c * mp.atan2(n, x[0]) / n) for c in x[1:]])
    assert np.max(np.abs(Q.log(q) - exact)) <= 4e-16 * np.max(np.abs(exact))
