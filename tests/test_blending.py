"""§3.5 blending: the notes' property table proven both ways, skinning, limits and bad input."""

import numpy as np
import pytest
from hypothesis import assume, given
from hypothesis import strategies as st
from numpy.testing import assert_allclose
from strategies import rigid_motions as rigid
from strategies import unit_quaternions as unit_q

from fgraphics import blending as B
from fgraphics import dualquat as DQ
from fgraphics import quaternion as Q

TAUS = np.linspace(0, 1, 11)


def _angle(p, q):
    """Rotation angle between unit quaternions (the geodesic distance on SO(3))."""
    return 2 * np.arctan2(np.linalg.norm(Q.multiply(Q.conjugate(p), q)[..., 1:], axis=-1),
                          np.abs(Q.multiply(Q.conjugate(p), q)[..., 0]))


# ------------------------------------------------------------------------------------------------ closed forms


@pytest.mark.notes("sec-3.5.2-slerp")
def test_slerp_of_a_quarter_turn():
    r = B.slerp([1.0, 0, 0, 0], Q.quaternion_from_axis_angle([0, 0, 1.0], np.pi / 2), TAUS)
    assert_allclose(r, Q.quaternion_from_axis_angle([0, 0, 1.0], TAUS * np.pi / 2), atol=1e-15)


@pytest.mark.notes("sec-3.5.3-sclerp")
def test_sclerp_of_a_screw():
    # 90° about z with a slide of 2 along z: halfway is 45° and a slide of 1
    s2 = DQ.dualquat_from_rotation_translation(Q.quaternion_from_axis_angle([0, 0, 1.0], np.pi / 2), [0, 0, 2.0])
    half = B.sclerp(np.eye(8)[0], s2, 0.5)
    assert_allclose(half, DQ.dualquat_from_rotation_translation(
        Q.quaternion_from_axis_angle([0, 0, 1.0], np.pi / 4), [0, 0, 1.0]), atol=1e-15)


@pytest.mark.notes("sec-3.5.1-linear-blend-skinning", "sec-3.5.3-dual-quaternion-skinning")
def test_one_bone_dqs_equals_lbs():
    rng = np.random.default_rng(1)
    s = DQ.dualquat_from_rotation_translation(Q.normalize(rng.normal(size=4)), rng.normal(size=3))
    V = rng.normal(size=(10, 3))
    W = np.ones((10, 1))
    assert_allclose(B.dual_quaternion_skinning(V, W, s[None]), B.linear_blend_skinning(V, W, DQ.matrix_from_dualquat(s)[None]),
                    atol=1e-14)


# ------------------------------------------------------------------------------ the property table of §3.5


@pytest.mark.notes("sec-3.5.2-slerp")
@given(unit_q(), unit_q())
def test_slerp_constant_speed_and_shortest_path(r1, r2):
    path = B.slerp(r1, r2, TAUS)
    steps = _angle(path[:-1], path[1:])
    assert_allclose(steps, steps.mean(), atol=1e-9)  # constant angular speed
    assert_allclose(path, B.slerp_power(r1, r2, TAUS), atol=1e-9)  # the two forms agree
    # shortest path: the total angle travelled is the geodesic angle between the keys (≤ π)
    assert steps.sum() == pytest.approx(_angle(r1, r2), abs=1e-9)
    assert steps.sum() <= np.pi + 1e-9


@pytest.mark.notes("sec-3.5.2-slerp")
def test_antipodality_artefact_without_the_sign_rule():
    # r2 and −r2 are the same rotation 20° from r1; without the sign rule slerp goes the long way: 340°
    r1 = np.array([1.0, 0, 0, 0])
    r2 = -Q.quaternion_from_axis_angle([0, 0, 1.0], np.radians(20))
    short = _angle(B.slerp(r1, r2, TAUS)[:-1], B.slerp(r1, r2, TAUS)[1:]).sum()
    long = B.slerp(r1, r2, TAUS, shortest=False)
    assert short == pytest.approx(np.radians(20))
    assert _angle(long[:-1], long[1:]).sum() == pytest.approx(np.radians(340))


@pytest.mark.notes("sec-3.5.3-sclerp")
@given(rigid(), rigid())
def test_sclerp_constant_speed_and_coordinate_invariance(s1, s2):
    # a relative half turn (r1·r2 = 0) has two shortest screws, and rounding picks either: not compared
    assume(abs(s1[:4] @ s2[:4]) > 1e-6)
    path = B.sclerp(s1, s2, TAUS)
    # constant speed: consecutive relative motions are all the same screw step
    steps = DQ.multiply(DQ.quaternion_conjugate(path[:-1]), path[1:])
    steps = np.where(steps[:, :1] < 0, -steps, steps)
    assert_allclose(steps, np.broadcast_to(steps[0], steps.shape), atol=1e-8)
    # coordinate invariance: ScLERP(σσ₁, σσ₂) = σ ScLERP(σ₁, σ₂), and on the right
    sigma = DQ.dualquat_from_rotation_translation(Q.normalize([0.3, -1, 2, 0.5]), [1.0, -2, 0.5])
    assert_allclose(B.sclerp(DQ.multiply(sigma, s1), DQ.multiply(sigma, s2), TAUS), DQ.multiply(sigma, path),
                    atol=1e-8)
    assert_allclose(B.sclerp(DQ.multiply(s1, sigma), DQ.multiply(s2, sigma), TAUS), DQ.multiply(path, sigma),
                    atol=1e-8)


@pytest.mark.notes("sec-3.5.3-dlb")
@given(rigid(), rigid())
def test_dlb_is_coordinate_invariant_shortest_and_only_nearly_constant_speed(s1, s2):
    assume(abs(s1[:4] @ s2[:4]) > 1e-6)  # as for ScLERP: a relative half turn has no unique shortest blend
    path = B.dlb(s1, s2, TAUS)
    assert np.all(DQ.is_unit(path, atol=1e-9))
    sigma = DQ.dualquat_from_rotation_translation(Q.normalize([0.3, -1, 2, 0.5]), [1.0, -2, 0.5])
    sp = DQ.dualquat_from_rotation_translation(Q.normalize([1, 0.2, 0, -0.4]), [0.0, 1, 1])
    lhs = B.dlb(DQ.multiply(DQ.multiply(sigma, s1), sp), DQ.multiply(DQ.multiply(sigma, s2), sp), TAUS)
    assert_allclose(lhs, DQ.multiply(DQ.multiply(sigma, path), sp), atol=1e-9)
    # same end points and same screw axis as ScLERP; the speed deviates (measured, bounded below)
    angles = _angle(path[:-1, :4], path[1:, :4])
    total = _angle(s1[:4], s2[:4])
    assert angles.sum() == pytest.approx(total, abs=1e-9)
    if total > 1e-3:
        # DLB's angular speed 2s/((1 − τ + τc)² + τ²s²), s, c = sin, cos(θ/2), peaks at τ = ½ at most 4/π ≈ 1.27
        # times its mean (θ = π); the 10-step discretisation stays below that
        assert angles.max() / angles.mean() - 1 < 4 / np.pi - 1 + 1e-9


@pytest.mark.notes("sec-3.5.3-dlb")
def test_dlb_speed_deviation_is_measurable():
    # a half turn: ScLERP's angular speed is constant, DLB's is not
    s2 = DQ.dualquat_from_rotation_translation(Q.quaternion_from_axis_angle([0, 0, 1.0], np.pi * 0.999), [0, 0, 0.0])
    taus = np.linspace(0, 1, 101)
    d = B.dlb(np.eye(8)[0], s2, taus)
    s = B.sclerp(np.eye(8)[0], s2, taus)
    rd, rs = _angle(d[:-1, :4], d[1:, :4]), _angle(s[:-1, :4], s[1:, :4])
    assert rs.max() / rs.min() - 1 < 1e-9
    # DLB: speed 2s at the ends and 4s/(1 + c) in the middle (s, c = sin, cos(θ/2)): twice as fast near θ = π
    c = np.cos(0.999 * np.pi / 2)
    assert rd.max() / rd.min() == pytest.approx(2 / (1 + c), rel=0.03)  # 0.03: 101 finite steps


@pytest.mark.notes("sec-3.5.2-slerp", "sec-3.5.2-qlb")
def test_quaternion_blending_is_not_coordinate_invariant():
    # blending rotations and translations separately: a change of coordinates M does not commute with it
    r1, t1 = np.array([1.0, 0, 0, 0]), np.array([1.0, 0, 0])
    r2, t2 = Q.quaternion_from_axis_angle([0, 0, 1.0], np.pi / 2), np.array([0.0, 1, 0])

    def blend(ra, ta, rb, tb, tau=0.5):
        return DQ.matrix_from_dualquat(DQ.dualquat_from_rotation_translation(B.slerp(ra, rb, tau),
                                                                             (1 - tau) * ta + tau * tb))

    M = DQ.matrix_from_dualquat(DQ.dualquat_from_rotation_translation([1.0, 0, 0, 0], [5.0, 0, 0]))
    Minv = np.linalg.inv(M)

    def conj(r, t):
        T = M @ DQ.matrix_from_dualquat(DQ.dualquat_from_rotation_translation(r, t)) @ Minv
        return Q.quaternion_from_matrix(T[:3, :3]), T[:3, 3]

    in_new_coordinates = blend(*conj(r1, t1), *conj(r2, t2))
    assert np.abs(in_new_coordinates - M @ blend(r1, t1, r2, t2) @ Minv).max() > 1.0  # a counterexample
    # ScLERP of the same keys is invariant
    s1, s2 = (DQ.dualquat_from_rotation_translation(r, t) for r, t in ((r1, t1), (r2, t2)))
    ms = DQ.dualquat_from_matrix(M)
    lhs = DQ.matrix_from_dualquat(B.sclerp(DQ.multiply(DQ.multiply(ms, s1), DQ.inverse(ms)),
                                           DQ.multiply(DQ.multiply(ms, s2), DQ.inverse(ms)), 0.5))
    assert_allclose(lhs, M @ DQ.matrix_from_dualquat(B.sclerp(s1, s2, 0.5)) @ Minv, atol=1e-12)


@pytest.mark.notes("sec-3.5.1-matrix-blending", "sec-3.5.1-linear-blend-skinning",
                   "sec-3.5.3-dual-quaternion-skinning")
def test_candy_wrapper():
    # a cylinder of radius 1 along x, the end bone twisted about x by up to π, weights ramping along the length:
    # LBS collapses the middle (radius → |cos(θ/2)| at the half-weight), DQS keeps the radius 1
    n_rings, n_around = 21, 16
    x = np.linspace(-1, 1, n_rings)
    a = np.linspace(0, 2 * np.pi, n_around, endpoint=False)
    V = np.array([[xi, np.cos(ai), np.sin(ai)] for xi in x for ai in a])
    w_end = np.clip((V[:, 0] + 1) / 2, 0, 1)
    W = np.stack([1 - w_end, w_end], -1)
    for twist in (np.pi / 2, 0.99 * np.pi):
        bones = DQ.dualquat_from_rotation_translation(
            np.stack([[1.0, 0, 0, 0], Q.quaternion_from_axis_angle([1.0, 0, 0], twist)]), np.zeros((2, 3)))
        lbs = B.linear_blend_skinning(V, W, DQ.matrix_from_dualquat(bones))
        dqs = B.dual_quaternion_skinning(V, W, bones)
        middle = np.abs(V[:, 0]) < 1e-12
        r_lbs = np.linalg.norm(lbs[middle][:, 1:], axis=-1)
        r_dqs = np.linalg.norm(dqs[middle][:, 1:], axis=-1)
        assert_allclose(r_dqs, 1.0, atol=1e-12)
        assert_allclose(r_lbs, abs(np.cos(twist / 2)), atol=1e-12)  # 0.71 at π/2, 0.016 at 0.99π
        stretch, det = B.rigidity_defect(B.matrix_blend(W[middle][0], DQ.matrix_from_dualquat(bones)))
        assert det == pytest.approx(np.cos(twist / 2) ** 2, rel=1e-9) and stretch > 0.29


@pytest.mark.notes("sec-3.5.2-qlb")
@given(st.lists(unit_q(), min_size=2, max_size=5), st.integers(0, 2**32 - 1))
def test_qlb_is_a_unit_rotation_and_pivot_sign_matters(keys, seed):
    R = np.array(keys)
    w = np.random.default_rng(seed).random(len(keys)) + 0.01
    w /= w.sum()
    q = B.qlb(w, R)
    assert Q.norm(q) == pytest.approx(1.0)
    # flipping any key's sign does not change the blend (the hemisphere rule)
    R2 = R.copy()
    R2[-1] *= -1
    assert Q.same_rotation(B.qlb(w, R2), q, atol=1e-12)


@pytest.mark.notes("sec-3.5.2-naive-interpolation")
@given(unit_q(), unit_q())
def test_naive_interpolation_angle_is_linear(r1, r2):
    (u1, t1), (u2, t2) = (Q.axis_angle_from_quaternion(r, undefined="nan") for r in (r1, r2))
    assume(t1 > 1e-3 and t2 > 1e-3 and u1 @ u2 > -0.99)
    path = B.naive_interpolation(r1, r2, TAUS)
    theta = Q.axis_angle_from_quaternion(path)[1]
    assert_allclose(theta, (1 - TAUS) * t1 + TAUS * t2, atol=1e-9)


# ------------------------------------------------------------------------------------------------- bad input


@pytest.mark.parametrize("call, message", [
    (lambda: B.slerp([1.0, 0, 0, 0], [1.0, 0, 0, 0], 1.5), r"tau: expected values in \[0, 1\]"),
    (lambda: B.slerp([2.0, 0, 0, 0], [1.0, 0, 0, 0], 0.5), "r1: expected unit norm"),
    (lambda: B.slerp([1.0, 0, 0, 0], [-1.0, 0, 0, 0], 0.5, shortest=False), "not unique"),
    (lambda: B.qlb([0.5, 0.6], np.eye(4)[:2]), "summing to 1"),
    (lambda: B.qlb([1.5, -0.5], np.eye(4)[:2]), "non-negative"),
    (lambda: B.qlb([1.0], np.eye(4)[:2]), "one per key"),
    (lambda: B.qlb([0.5, 0.5], [[1.0, 0, 0, 0], [0.0, 1, 0, 0]], pivot=7), "pivot"),
    (lambda: B.matrix_blend([1.0], np.eye(3)[None]), r"expected shape \(n, 4, 4\)"),
    (lambda: B.linear_blend_skinning(np.zeros((3, 3)), np.ones((2, 1)), np.eye(4)[None]), "one row per vertex"),
    (lambda: B.dlb(np.eye(8)[0], np.r_[1.0, 0, 0, 0, 1, 0, 0, 0], 0.5), "not a unit dual quaternion"),
])
def test_bad_input(call, message):
    with pytest.raises(ValueError, match=message):
        call()


def test_extrapolation_on_request():
    r = B.slerp([1.0, 0, 0, 0], Q.quaternion_from_axis_angle([0, 0, 1.0], 0.5), 2.0, extrapolate=True)
    assert_allclose(r, Q.quaternion_from_axis_angle([0, 0, 1.0], 1.0), atol=1e-15)


@pytest.mark.notes("sec-3.5.3-dual-quaternion-skinning")
def test_libigl_251_dqs_blends_without_hemisphere_alignment():
    """igl.dqs (libigl 2.5.1, its own environment) equals our DQS when the bones share a hemisphere; negating one
    bone's σ (the same motion) leaves ours unchanged — the pivot rule — but not libigl's, which blends as given."""
    from fgraphics.oracles.libigl import dqs as libigl_dqs
    from fgraphics.registry.core import Oracle, Tolerance

    why = libigl_dqs.unavailable()
    assert Oracle("x", libigl_dqs.dqs_case, Tolerance(1, "-"), needs=libigl_dqs.unavailable).unavailable() == why
    if why:
        pytest.skip(why)
    rng = np.random.default_rng(3)
    r = Q.quaternion_from_axis_angle([[0.0, 0, 1], [1.0, 1, 0]], [0.3, 1.2])
    sigmas = DQ.dualquat_from_rotation_translation(r, rng.normal(size=(2, 3)))
    x, w = rng.normal(size=(10, 3)), rng.dirichlet([1.0, 1.0], 10)
    ours = B.dual_quaternion_skinning(x, w, sigmas)
    assert_allclose(libigl_dqs.dqs(x, w, sigmas), ours, atol=1e-12)
    flipped = sigmas * np.array([[1.0], [-1.0]])
    assert_allclose(B.dual_quaternion_skinning(x, w, flipped), ours, atol=1e-12)
    assert np.abs(libigl_dqs.dqs(x, w, flipped) - ours).max() > 0.1


@pytest.mark.notes("sec-3.5.2-slerp", "sec-3.5.2-qlb", "sec-3.5.3-sclerp", "sec-3.5.3-dlb",
                   "sec-3.5.3-dual-quaternion-skinning")
@given(unit_q(), unit_q(), rigid(), rigid(), st.floats(0, 1), st.floats(0.5, 2.0))
def test_normalize_accepts_keys_rounded_or_scaled_and_means_dividing_by_the_norm(r1, r2, s1, s2, tau, k):
    # keys written to 4 digits and scaled by k: refused as they are, and with normalize=True the same as the
    # functions of the exactly normalised keys
    rq1, rq2 = k * np.round(r1, 4), np.round(r2, 4)
    rs1, rs2 = k * np.round(s1, 4), np.round(s2, 4)
    assume(Q.norm(rq1) > 0.1 and Q.norm(rq2) > 0.1 and np.linalg.norm(rs1[:4]) > 0.1 and np.linalg.norm(rs2[:4]) > 0.1)
    assume(abs(np.dot(r1, r2)) < 0.999)
    n1, n2 = Q.normalize(rq1), Q.normalize(rq2)
    d1, d2 = DQ.normalize(rs1), DQ.normalize(rs2)
    w = np.array([1 - tau, tau])
    x = np.array([[0.2, 0.4, -1.0]])
    pairs = [(lambda **o: B.slerp(rq1, rq2, tau, **o), lambda: B.slerp(n1, n2, tau)),
             (lambda **o: B.slerp_power(rq1, rq2, tau, **o), lambda: B.slerp_power(n1, n2, tau)),
             (lambda **o: B.sclerp(rs1, rs2, tau, **o), lambda: B.sclerp(d1, d2, tau)),
             (lambda **o: B.dlb(rs1, rs2, tau, **o), lambda: B.dlb(d1, d2, tau)),
             (lambda **o: B.dlb_n(w, np.stack([rs1, rs2]), **o), lambda: B.dlb_n(w, np.stack([d1, d2]))),
             (lambda **o: B.dual_quaternion_skinning(x, w[None], np.stack([rs1, rs2]), **o),
              lambda: B.dual_quaternion_skinning(x, w[None], np.stack([d1, d2])))]
    if abs(np.dot(n1, n2)) > 1e-3:  # QLB of two keys 90° apart in 4-D vanishes at some τ
        pairs.append((lambda **o: B.qlb(w, np.stack([rq1, rq2]), **o), lambda: B.qlb(w, np.stack([n1, n2]))))
    for given_keys, exact in pairs:
        with pytest.raises(ValueError, match="unit|norm"):
            given_keys()
        assert_allclose(given_keys(normalize=True), exact(), atol=1e-12)


@pytest.mark.notes("sec-3.5.1-linear-blend-skinning", "sec-3.5.3-dual-quaternion-skinning")
@given(unit_q(), st.integers(0, 1000))
def test_skinned_normals_turn_with_the_surface_and_unweighted_vertices_stay(r, seed):
    rng = np.random.default_rng(seed)
    x, n = rng.normal(size=(6, 3)), rng.normal(size=(6, 3))
    t = rng.normal(size=3)
    # one rigid bone: both skin the normals by its rotation R (lengths kept)
    R = Q.matrix_from_quaternion(r)
    T = np.eye(4)
    T[:3, :3], T[:3, 3] = R, t
    w = np.ones((6, 1))
    for skin, key in ((B.linear_blend_skinning, T[None]), (B.dual_quaternion_skinning,
                                                            DQ.dualquat_from_rotation_translation(r, t)[None])):
        moved, normals = skin(x, w, key, normals=n)
        assert_allclose(moved, x @ R.T + t, atol=1e-12)
        assert_allclose(normals, n @ R.T, atol=1e-12)
    # a non-rigid LBS blend A: a normal stays perpendicular to every tangent A·e with e ⟂ n (inverse transpose)
    A = np.eye(4)
    A[:3, :3] = np.diag([2.0, 0.5, 1.5]) @ R
    _, normals = B.linear_blend_skinning(x, w, A[None], normals=n)
    tangent = np.cross(n, rng.normal(size=(6, 3)))
    assert_allclose(np.sum(normals * (tangent @ A[:3, :3].T), axis=1), 0, atol=1e-10)
    assert_allclose(np.linalg.norm(normals, axis=1), np.linalg.norm(n, axis=1), rtol=1e-12)
    # unweighted vertices: refused by default, left where they are with unweighted="identity"
    w0 = w.copy()
    w0[2] = 0
    for skin, key in ((B.linear_blend_skinning, T[None]), (B.dual_quaternion_skinning,
                                                            DQ.dualquat_from_rotation_translation(r, t)[None])):
        with pytest.raises(ValueError, match="unweighted='identity'"):
            skin(x, w0, key)
        moved, normals = skin(x, w0, key, normals=n, unweighted="identity")
        assert_allclose(moved[2], x[2], atol=1e-15) and assert_allclose(normals[2], n[2], atol=1e-15)
        assert_allclose(moved[3], x[3] @ R.T + t, atol=1e-12)


@pytest.mark.notes("sec-3.5.1-linear-blend-skinning", "sec-3.5.3-dual-quaternion-skinning", "sec-3.5.3-sclerp",
                   "sec-3.5.3-dlb", "def-3.2.2")
@given(unit_q(), st.integers(-300, 300))
def test_skinning_blends_and_kinematics_scale_with_the_translations(r, e):
    # vertices and translations × s (rotations as they are) give every skinned vertex, interpolated translation and
    # joint position × s
    from fgraphics import kinematics as K

    s = 10.0**e
    x, w = np.array([[0.3, 0.2, 1.0], [1.0, 1.0, 1.0]]), np.array([[0.3, 0.7], [1.0, 0.0]])
    t = np.array([1.0, 2.0, 3.0])
    T = np.stack([np.eye(4), np.eye(4)])
    T[1, :3, :3], T[1, :3, 3] = Q.matrix_from_quaternion(r), t
    Ts = T.copy()
    Ts[1, :3, 3] = t * s
    keys = np.stack([DQ.dualquat_from_rotation_translation([1.0, 0, 0, 0], np.zeros(3)),
                     DQ.dualquat_from_rotation_translation(r, t)])
    keys_s = np.stack([keys[0], DQ.dualquat_from_rotation_translation(r, t * s)])
    assert_allclose(B.linear_blend_skinning(x * s, w, Ts) / s, B.linear_blend_skinning(x, w, T), atol=1e-12)
    assume(np.dot(keys[0, :4], keys[1, :4]) > -0.99)  # DLB's blended real part stays away from 0
    assert_allclose(B.dual_quaternion_skinning(x * s, w, keys_s) / s, B.dual_quaternion_skinning(x, w, keys),
                    atol=1e-12)
    for blend in (B.sclerp, B.dlb):
        assert_allclose(DQ.rotation_translation_from_dualquat(blend(keys_s[0], keys_s[1], 0.3))[1] / s,
                        DQ.rotation_translation_from_dualquat(blend(keys[0], keys[1], 0.3))[1], atol=1e-12)
    offsets, parents = np.array([[0.0, 0, 0], [1, 0, 0], [1, 0.5, 0]]), np.array([-1, 0, 1])
    rotations = np.stack([r, r, np.array([1.0, 0, 0, 0])])
    assert_allclose(K.joint_positions(parents, offsets * s, rotations) / s,
                    K.joint_positions(parents, offsets, rotations), atol=1e-12)
