"""§2.2 registration: Horn's closed form (Thm 2.2.1) and the ICP loop — closed forms, properties, real scans,
degenerate input and the notes' errata."""

import warnings

import numpy as np
import pytest
from hypothesis import assume, given
from hypothesis import strategies as st
from numpy.testing import assert_allclose
from strategies import unit_quaternions, vec3

from fgraphics import icp, quaternion
from fgraphics.fast import icp as fast_icp
from fgraphics.mesh.generate import bumpy_torus as blob
from fgraphics.oracles.closed_form import icp as closed_form_icp
from fgraphics.registry.cases.icp import random_motion
from fgraphics.registry.core import Case
from fgraphics.rigid import RigidTransform

clouds = st.integers(3, 40).flatmap(
    lambda n: st.lists(st.floats(-3, 3, allow_nan=False), min_size=3 * n, max_size=3 * n)
).map(lambda x: np.array(x).reshape(-1, 3))


def _spread(p: np.ndarray) -> bool:
    """Not near collinear: the second singular value of the centred cloud is well away from zero."""
    s = np.linalg.svd(p - p.mean(0), compute_uv=False)
    return s[1] > 1e-2 * max(1.0, s[0])


def motion(r, t) -> RigidTransform:
    return RigidTransform(quaternion.matrix_from_quaternion(r), np.asarray(t))


# ------------------------------------------------------------------------------------------------ closed forms


@pytest.mark.notes("thm-2.2.1")
def test_square_turned_a_quarter_about_z():
    # p: the square (±1, 0, 0), (0, ±1, 0); q = Rz(90°) p + (1, 2, 3). Then q = cos 45° + k sin 45°, t = (1, 2, 3),
    # and λ1 = Σ L_q(p'ᵢ)·q'ᵢ = Σ ‖p'ᵢ‖² = 4 (a perfect fit).
    p = np.array([[1.0, 0, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 0]])
    Rz = np.array([[0.0, -1, 0], [1, 0, 0], [0, 0, 1]])
    q = p @ Rz.T + [1.0, 2, 3]
    T = icp.horn(p, q)
    assert_allclose(T.R, Rz, atol=1e-15)
    assert_allclose(T.t, [1, 2, 3], atol=1e-15)
    r, lam = icp.optimal_quaternion(icp.horn_matrix(p, q))
    assert_allclose(r, [np.sqrt(0.5), 0, 0, np.sqrt(0.5)], atol=1e-15)
    assert_allclose(lam[0], 4.0, rtol=1e-15)
    assert_allclose(np.sum(lam), 0.0, atol=1e-14)  # trace 0


@pytest.mark.notes("thm-2.2.1")
def test_correspondence_matrices_of_one_pair():
    # p' = (1, 2, 3), q' = (4, 5, 6): the notes' matrices entry by entry
    P, Q = icp.correspondence_matrices([1.0, 2, 3], [4.0, 5, 6])
    assert_allclose(P, [[0, -1, -2, -3], [1, 0, 3, -2], [2, -3, 0, 1], [3, 2, -1, 0]])
    assert_allclose(Q, [[0, -4, -5, -6], [4, 0, -6, 5], [5, 6, 0, -4], [6, -5, 4, 0]])


@pytest.mark.notes("sec-2.2.1-icp")
def test_notes_weights_and_their_limits():
    assert_allclose(icp.correspondence_weights([0.0, 1.0, 2.0]), [1.0, 0.75, 0.0])
    assert_allclose(icp.correspondence_weights([0.0, 0.0]), [1.0, 1.0])  # already aligned
    assert_allclose(icp.correspondence_weights([2.0, 2.0]), [1.0, 1.0])  # all notes weights 0: uniform instead
    with pytest.raises(ValueError):
        icp.correspondence_weights([-1.0, 1.0])


@pytest.mark.notes("def-2.2.1")
def test_registration_error_of_one_pair():
    # T = identity shifted by (1, 0, 0): ‖(0,0,0) + (1,0,0) − (0,2,0)‖² = 5, weighted by 3
    assert icp.registration_error(np.eye(3), [1.0, 0, 0], [[0.0, 0, 0]], [[0.0, 2, 0]], [3.0]) == 15.0


# ------------------------------------------------------------------------------------- properties (hypothesis)


@pytest.mark.notes("thm-2.2.1")
@given(vec3, vec3, unit_quaternions())
def test_the_notes_matrices_are_quaternion_products(p, r, q):
    # P q = q p' and Q q = q' q (Hamilton), Pᵀ Q symmetric with trace 0
    P, Q = icp.correspondence_matrices(p, r)
    assert_allclose(P @ q, quaternion.multiply(q, quaternion.pure(p)), atol=1e-12)
    assert_allclose(Q @ q, quaternion.multiply(quaternion.pure(r), q), atol=1e-12)
    assert_allclose(P.T @ Q, (P.T @ Q).T, atol=1e-12)
    assert abs(np.trace(P.T @ Q)) < 1e-12
    # qᵀ Pᵀ Q q = L_q(p')·q' (the step of the proof)
    assert_allclose(q @ P.T @ Q @ q, quaternion.rotate(q, p) @ r, atol=1e-11)


@pytest.mark.notes("thm-2.2.1")
@given(clouds, unit_quaternions(), vec3, st.booleans())
def test_exact_recovery(p, r, t, weighted):
    assume(_spread(p))
    w = np.linspace(0.2, 1.0, len(p)) if weighted else None
    T = icp.horn(p, motion(r, t)(p), w)
    assert_allclose(T.R, quaternion.matrix_from_quaternion(r), atol=1e-9)
    assert_allclose(T.t, t, atol=1e-8)
    assert np.linalg.det(T.R) > 0


@pytest.mark.notes("thm-2.2.1")
@given(clouds, unit_quaternions(), vec3, unit_quaternions(), vec3)
def test_moving_both_sets_conjugates_the_answer(p, ra, ta, rb, tb):
    # horn(A p, B q) = B ∘ horn(p, q) ∘ A⁻¹ for rigid A, B (q noisy, so the optimum is not exact)
    assume(_spread(p))
    rng = np.random.default_rng(len(p))
    q = p[::-1] + rng.normal(scale=0.3, size=p.shape)
    assume(_spread(q))
    A, B = motion(ra, ta), motion(rb, tb)
    try:
        T = icp.horn(p, q)
    except ValueError:
        assume(False)
    got = icp.horn(A(p), B(q))
    want = B @ T @ A.inverse()
    assert_allclose(got.R, want.R, atol=1e-7)
    assert_allclose(got.t, want.t, atol=1e-6)


@pytest.mark.notes("thm-2.2.1")
@given(clouds, unit_quaternions(), st.floats(0.01, 0.3))
def test_horn_is_the_minimum_and_equals_kabsch(p, r, step):
    # no other rigid motion (here: a nearby one) has a smaller error; the SVD solution is the same motion
    assume(_spread(p))
    rng = np.random.default_rng(len(p))
    q = p @ quaternion.matrix_from_quaternion(r).T + rng.normal(scale=0.2, size=p.shape)
    try:
        T = icp.horn(p, q)
    except ValueError:
        assume(False)
    E = icp.registration_error(T.R, T.t, p, q)
    nudge = motion(quaternion.quaternion_from_axis_angle(rng.normal(size=3), step), rng.normal(size=3) * step)
    U = nudge @ T
    assert E <= icp.registration_error(U.R, U.t, p, q) + 1e-9
    R_svd, t_svd = closed_form_icp.horn_kabsch(Case("h", {"p": p, "q": q}))
    assert_allclose(T.R, R_svd, atol=1e-7)
    assert_allclose(T.t, t_svd, atol=1e-6)


@pytest.mark.notes("sec-2.2.1-icp")
@given(st.integers(0, 10_000), st.floats(0.0, 0.6))
def test_uniform_icp_error_never_increases(seed, angle):
    rng = np.random.default_rng(seed)
    P = rng.normal(size=(60, 3)) * [3.0, 2.0, 1.0]
    Q = random_motion(rng, angle, 0.5)(P[rng.permutation(60)[:50]]) + rng.normal(scale=0.02, size=(50, 3))
    result = icp.icp(P, Q, weights="uniform", max_iterations=40)
    assert np.all(np.diff(result.errors) <= 1e-12 * result.errors[:-1] + 1e-15)
    assert np.linalg.det(result.transform.R) > 0


# ---------------------------------------------------------------------------------------------- the ICP loop


@pytest.mark.notes("sec-2.2.1-icp")
@pytest.mark.parametrize("options", [{"weights": "uniform"}, {"method": "point-to-plane"}],
                         ids=["point-to-point", "point-to-plane"])
def test_blob_is_registered_exactly(options):
    from fgraphics.mesh import normals

    V, F = blob()
    T = random_motion(np.random.default_rng(3), np.radians(5), 0.2)
    Q = T(V)
    if options.get("method"):
        options = {**options, "target_normals": normals.vertex_normals(Q, F)}
    result = icp.icp(V, Q, max_iterations=500, **options)
    assert result.converged, result.reason
    assert_allclose(result.transform.R, T.R, atol=1e-10)
    assert_allclose(result.transform.t, T.t, atol=1e-10)
    assert result.errors[-1] < 1e-20
    assert np.all(result.correspondences == np.arange(len(V)))  # each vertex found its own copy


@pytest.mark.notes("sec-2.2.1-icp")
def test_initial_transform_trim_and_max_distance():
    rng = np.random.default_rng(4)
    V, _ = blob()
    T = random_motion(rng, np.radians(40), 0.5)
    part = V[V[:, 0] > -0.5]  # the source sees only part of the target
    Q = T(V)
    start = random_motion(np.random.default_rng(9), np.radians(2), 0.01) @ T  # near the answer
    full = icp.icp(part, Q, initial=start, weights="uniform", trim=0.9, max_distance=1.0, max_iterations=300)
    assert_allclose(full.transform.R, T.R, atol=1e-9)
    assert np.all(full.correspondences[full.correspondences >= 0] < len(Q))
    assert np.count_nonzero(full.correspondences < 0) >= 0.09 * len(part)  # the trimmed tenth is flagged


@pytest.mark.notes("sec-2.2.1-icp")
def test_stopping_rules():
    V, _ = blob()
    far = random_motion(np.random.default_rng(5), np.radians(20), 0.1)(V)
    assert icp.icp(V, far, max_iterations=2).reason == "max iterations"
    assert not icp.icp(V, far, max_iterations=2).converged
    Q = random_motion(np.random.default_rng(5), np.radians(3), 0.1)(V)
    assert icp.icp(V, Q).reason == "threshold"  # every vertex finds its own copy: exact in one or two steps
    big = icp.icp(V, Q, threshold=1e6)
    assert (big.reason, big.iterations) == ("threshold", 1)
    first = icp.icp(V * 1e8, Q * 1e8, max_iterations=1).errors[0]  # the threshold is in the caller's units
    assert icp.icp(V * 1e8, Q * 1e8, threshold=1.01 * first).iterations == 1
    assert icp.icp(V * 1e8, Q * 1e8, threshold=0.99 * first, max_iterations=2).iterations == 2
    assert icp.icp(V, Q, weights="uniform", max_iterations=1000).reason in ("relative change", "threshold")


@pytest.mark.notes("sec-2.2.1-icp")
@given(seed=st.integers(0, 2**16), e=st.integers(-300, 300), method=st.sampled_from(["point-to-point",
                                                                                    "point-to-plane"]))
def test_icp_holds_from_1e_minus_300_to_1e300(seed, e, method):
    # the same motion at every scale (before: scipy's tree squares coordinates, and beyond ~1e±155 every distance
    # was 0 or inf — "only 0 correspondences left"); E scales by 10^2e and saturates to 0 or inf beyond float64
    rng = np.random.default_rng(seed)
    Q = rng.uniform(size=(200, 3))
    N = rng.normal(size=(200, 3))
    N /= np.linalg.norm(N, axis=1, keepdims=True)
    P = random_motion(rng, 0.2, 0.05)(Q[:150]) + rng.normal(scale=0.01, size=(150, 3))  # E stays above rounding
    options = dict(weights="uniform", max_iterations=4, threshold=-1.0, relative_tolerance=-1.0, method=method,
                   target_normals=N if method == "point-to-plane" else None)
    unit, scaled = icp.icp(P, Q, **options), icp.icp(P * 10.0**e, Q * 10.0**e, **options)
    assert np.array_equal(unit.correspondences, scaled.correspondences)
    assert_allclose(scaled.transform.R, unit.transform.R, atol=1e-12)  # the inputs' rounding, 1e-16, amplified
    assert_allclose(scaled.transform.t, unit.transform.t * 10.0**e, rtol=1e-10, atol=1e-12 * 10.0**e)
    with np.errstate(over="ignore", under="ignore"):
        assert_allclose(scaled.errors, unit.errors * 10.0**e * 10.0**e, rtol=1e-9, atol=1e-300)


@pytest.mark.notes("sec-2.2.1-icp")
@given(k=st.integers(-1000, 1000))
def test_icp_scaled_by_a_power_of_two_is_the_same_to_the_last_bit(k):
    # the loop divides by a power of two, which is exact: scaling the input by 2^k changes no bit of R
    V, _ = blob()
    Q = random_motion(np.random.default_rng(8), np.radians(20), 0.1)(V)
    options = dict(max_iterations=3, threshold=-1.0, relative_tolerance=-1.0)
    unit, scaled = icp.icp(V, Q, **options), icp.icp(V * 2.0**k, Q * 2.0**k, **options)
    assert np.array_equal(unit.transform.R, scaled.transform.R)
    assert np.array_equal(unit.transform.t * 2.0**k, scaled.transform.t)


@pytest.mark.notes("sec-2.2.1-icp")
@pytest.mark.parametrize("solver", [icp.icp, fast_icp.icp], ids=["reference", "fast"])
def test_point_to_plane_on_a_plane_is_refused(solver):
    # a plane slides on itself: the in-plane shift and the turn about the normal are not determined (A has three
    # zero singular values), and a step through them would be arbitrary
    g = np.stack(np.meshgrid(np.arange(10.0), np.arange(10.0)), -1).reshape(-1, 2)
    Q = np.column_stack([g, np.zeros(len(g))])
    N = np.tile([0.0, 0.0, 1.0], (len(Q), 1))
    with pytest.raises(ValueError, match="six degrees of freedom"):
        solver(Q + [0.3, 0.2, 0.5], Q, method="point-to-plane", target_normals=N, weights="uniform")


@pytest.mark.notes("sec-2.2.1-icp")
def test_meshes_as_input():
    V, F = blob()
    Q = random_motion(np.random.default_rng(6), np.radians(3), 0.1)(V)
    a = icp.icp((V, F), (Q, F), weights="uniform")
    b = icp.icp(V, Q, weights="uniform")
    assert_allclose(a.transform.R, b.transform.R, atol=0)


# ---------------------------------------------------------------------------------------------- bad input


@pytest.mark.notes("thm-2.2.1")
@pytest.mark.parametrize("p, q, match", [
    (np.outer(np.arange(5.0), [1, 2, 3]), np.outer(np.arange(5.0), [3, 2, 1]), "not unique"),
    (np.ones((4, 3)), np.ones((4, 3)), "not unique"),
    (np.eye(3)[:2], np.eye(3)[:2], "at least 3"),
    (np.array([[np.nan, 0, 0], [1, 0, 0], [0, 1, 0]]), np.eye(3), "finite"),
    (np.eye(3), np.eye(4)[:, :3], "shape"),
])
def test_degenerate_correspondences_are_refused(p, q, match):
    with pytest.raises(ValueError, match=match):
        icp.horn(p, q)
    with pytest.raises(ValueError, match=match), warnings.catch_warnings():
        warnings.simplefilter("ignore")  # without drjit the fast path warns and runs the reference
        fast_icp.horn(p, q)


@pytest.mark.notes("thm-2.2.1")
def test_weights_are_checked():
    p = np.random.default_rng(0).normal(size=(5, 3))
    with pytest.raises(ValueError, match="non-negative"):
        icp.horn(p, p, [1, 1, 1, 1, -1.0])
    with pytest.raises(ValueError, match="at least 3"):
        icp.horn(p, p, [1, 1, 0, 0, 0.0])


@pytest.mark.notes("sec-2.2.1-icp")
def test_icp_bad_input():
    V, _ = blob()
    with pytest.raises(ValueError, match="do not overlap"):
        icp.icp(V, V + 100.0, max_distance=1.0)
    with pytest.raises(ValueError, match="not unique"):
        line = np.outer(np.linspace(-1, 1, 9), [1.0, 2.0, 0.5])
        icp.icp(line, line + 0.1)
    for bad in ({"weights": "cauchy"}, {"method": "plane"}, {"trim": 1.5}, {"max_iterations": 0},
                {"max_distance": -1.0}, {"method": "point-to-plane"}, {"initial": np.eye(4)}):
        with pytest.raises(ValueError):
            icp.icp(V, V, **bad)


# ---------------------------------------------------------------------------------------------- fast path


@pytest.mark.notes("thm-2.2.1")
def test_fast_batch_equals_the_reference_problem_by_problem(fast_backend):
    rng = np.random.default_rng(7)
    p = rng.normal(size=(5, 30, 3))
    q = np.stack([random_motion(rng, np.pi, 2.0)(x) for x in p]) + rng.normal(scale=0.1, size=p.shape)
    w = rng.uniform(0.1, 1.0, (5, 30))
    R, t = fast_icp.horn(p, q, w)
    for k in range(5):
        T = icp.horn(p[k], q[k], w[k])
        assert_allclose(R[k], T.R, atol=1e-12)
        assert_allclose(t[k], T.t, atol=1e-12)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        L32 = fast_icp.horn_matrix(p[0], q[0], w[0], precision="float32")
    # float32 sums of 30 products of O(1) values: relative rounding ~ 30 · 6e-8
    assert_allclose(L32, icp.horn_matrix(p[0], q[0], w[0]), atol=1e-5 * np.abs(L32).max())


@pytest.mark.notes("sec-2.2.1-icp")
@given(seed=st.integers(0, 2**16), weights=st.sampled_from(["notes", "uniform"]), bound=st.sampled_from([None, 0.3]),
       trim=st.sampled_from([None, 0.8]), exponent=st.sampled_from([-300, -20, 0, 20, 300]),
       method=st.sampled_from(["point-to-point", "point-to-plane"]))
def test_fast_icp_takes_the_reference_steps(seed, weights, bound, trim, exponent, method):
    # every option of the loop, at every scale: the fast ICP (nanoflann, its Horn step on columns, coordinates
    # divided by a power of two) must find the reference's exact neighbours and take its steps, to rounding
    pytest.importorskip("pynanoflann")
    rng = np.random.default_rng(seed)
    Q = rng.uniform(size=(300, 3))
    P = random_motion(rng, 0.3, 0.1)(Q[rng.permutation(300)[:200]]) + rng.normal(scale=0.01, size=(200, 3))
    scale = 10.0**exponent
    N = rng.normal(size=(300, 3))
    options = dict(weights=weights, max_iterations=6, threshold=-1.0, relative_tolerance=-1.0, trim=trim,
                   max_distance=None if bound is None else bound * scale, method=method,
                   target_normals=N / np.linalg.norm(N, axis=1, keepdims=True) if method == "point-to-plane"
                   else None)  # six steps: no stop on a rounded ΔE
    fast, ref = fast_icp.icp(P * scale, Q * scale, **options), icp.icp(P * scale, Q * scale, **options)
    assert np.array_equal(fast.correspondences, ref.correspondences)
    assert_allclose(fast.transform.R, ref.transform.R, rtol=0, atol=1e-12)  # sums of 200 rounded products
    assert_allclose(fast.transform.t, ref.transform.t, rtol=0, atol=1e-12 * scale)
    assert_allclose(fast.errors, ref.errors, rtol=1e-9)


@pytest.mark.notes("sec-2.2.1-icp")
def test_fast_icp_takes_the_reference_steps_on_the_bunny():
    # the same exact neighbours and the same Horn step: the same ten transforms (to rounding of the sums)
    pytest.importorskip("pynanoflann")
    V, _ = _sample("bunny.obj")
    c = V.mean(0)
    R = quaternion.matrix_from_quaternion(quaternion.quaternion_from_axis_angle([1.0, 2.0, 0.5], np.radians(10)))
    Q = RigidTransform(R, c - R @ c + 0.05 * np.ptp(V, axis=0))(V)
    options = dict(weights="uniform", max_iterations=10, threshold=-1.0, relative_tolerance=0.0)
    fast, ref = fast_icp.icp(V, Q, **options), icp.icp(V, Q, **options)
    assert_allclose(fast.transform.matrix(), ref.transform.matrix(), rtol=0, atol=1e-12)
    assert_allclose(fast.errors, ref.errors, rtol=1e-10)
    assert np.array_equal(fast.correspondences, ref.correspondences)


def test_fast_icp_without_pynanoflann_warns_and_runs_the_reference(monkeypatch):
    import sys

    from fgraphics.fast import FastPathUnavailable

    monkeypatch.setitem(sys.modules, "pynanoflann", None)  # import fails
    p = blob(24, 12)[0]
    q = random_motion(np.random.default_rng(3), 0.3, 0.1)(p)
    with pytest.warns(FastPathUnavailable, match="pynanoflann"):
        result = fast_icp.icp(p, q, weights="uniform")
    assert_allclose(result.transform.matrix(), icp.icp(p, q, weights="uniform").transform.matrix(), atol=1e-12)


# ---------------------------------------------------------------------------------------------- real scans


def _sample(name):
    pytest.importorskip("pymeshlab")
    pytest.importorskip("trimesh")
    from fgraphics.mesh import io

    return io.load_mesh(io.sample_mesh_path(name))


@pytest.mark.notes("sec-2.2.1-icp")
@pytest.mark.parametrize("degrees, noise, crop", [(30, 0.0, False), (20, 0.002, False), (15, 0.0, True)],
                         ids=["30° exact copy", "20° with noise", "15° partial overlap"])
def test_bunny(degrees, noise, crop):
    V, F = _sample("bunny.obj")
    rng = np.random.default_rng(degrees)
    diag = np.linalg.norm(np.ptp(V, axis=0))
    c = V.mean(0)
    axis = rng.normal(size=3)
    R = quaternion.matrix_from_quaternion(quaternion.quaternion_from_axis_angle(axis, np.radians(degrees)))
    shift = rng.normal(size=3)
    T = RigidTransform(R, c - R @ c + 0.1 * diag * shift / np.linalg.norm(shift))  # about the centroid, 10% shift
    source = V[V[:, 1] > np.quantile(V[:, 1], 0.3)] if crop else V  # the source misses the bottom 30%
    Q = T(V) + rng.normal(scale=noise * diag, size=V.shape)
    result = fast_icp.icp(source, Q, weights="uniform", max_iterations=300, trim=0.95 if crop else None)
    angle = np.degrees(np.arccos(np.clip((np.trace(result.transform.R.T @ R) - 1) / 2, -1, 1)))
    # exact copy: to rounding; with noise σ = 0.2% of the diagonal over 28k points the optimum moves ~σ/√n
    assert angle < (1e-7 if noise == 0 else 0.05)
    assert np.linalg.norm(result.transform.t - T.t) < (1e-9 if noise == 0 else 1e-3) * diag


@pytest.mark.notes("sec-2.2.1-icp")
def test_range_scan_against_a_moved_cropped_copy():
    # A range map samples a regular grid: point-to-point ICP stalls at grid offsets (measured: 1e-2 rotation error
    # from 2% shifts); point-to-plane slides along the surface and converges in ~6 iterations.
    from fgraphics.mesh import normals

    V, F = _sample("rangemaps/face000.ply")
    used = np.unique(F)  # the scan holds points in no triangle: they have no normal
    remap = np.full(len(V), -1)
    remap[used] = np.arange(len(used))
    V, F = V[used], remap[F]
    c = V.mean(0)
    R = random_motion(np.random.default_rng(11), np.radians(20), 0.0).R
    T = RigidTransform(R, c - R @ c + 0.05 * np.ptp(V, axis=0))
    Q = T(V)
    crop = np.linalg.norm(V[:, :2] - c[:2], axis=1) < 0.3 * np.ptp(V[:, 0])  # a disk of the scan, every 4th point
    result = fast_icp.icp(V[crop][::4], Q, weights="uniform", method="point-to-plane",
                          target_normals=normals.vertex_normals(Q, F), max_iterations=100)
    assert result.reason == "threshold"
    assert_allclose(result.transform.R, T.R, atol=1e-10)
    assert_allclose(result.transform.t, T.t, atol=1e-10 * np.ptp(V))


# ---------------------------------------------------------------------------------------------- errata


def _noisy_pair(seed=0, n=40):
    rng = np.random.default_rng(seed)
    p = rng.normal(size=(n, 3)) + [5.0, -2.0, 1.0]
    T = random_motion(rng, np.pi, 3.0)
    return p, T(p) + rng.normal(scale=0.05, size=p.shape), T


@pytest.mark.notes("thm-2.2.1")
def test_erratum_translation_sign():
    # notes: t = R p̄ − q̄. That sends the centroid p̄ to 2 R p̄ − q̄, not to q̄; t = q̄ − R p̄ is optimal.
    p, q, truth = _noisy_pair()
    T = icp.horn(p, q)
    p_bar, q_bar = p.mean(0), q.mean(0)
    notes_t = T.R @ p_bar - q_bar
    assert icp.registration_error(T.R, notes_t, p, q) > 100 * icp.registration_error(T.R, T.t, p, q)
    assert_allclose(T(p_bar), q_bar, atol=1e-12)
    assert_allclose(T.t, truth.t, atol=0.1)


@pytest.mark.notes("thm-2.2.1")
def test_erratum_svd_of_lambda():
    # notes (§2.2.1 step 3): "use SVD". Λ has trace 0 and is indefinite; for q' ≈ −p' (a point reflection, which
    # no rotation can fit) the most negative eigenvalue dominates, and the top singular vector is v4, not v1.
    rng = np.random.default_rng(2)
    p = rng.normal(size=(40, 3)) * [3.0, 2.0, 1.0]
    Lam = icp.horn_matrix(p, -p)
    r, lam = icp.optimal_quaternion(Lam)
    assert -lam[3] > lam[0] > 0
    svd_vector = np.linalg.svd(Lam)[0][:, 0]
    assert abs(svd_vector @ r) < 1e-8  # orthogonal to the right answer
    R_svd = quaternion.matrix_from_quaternion(svd_vector, normalize=True)
    R_eig = quaternion.matrix_from_quaternion(r)
    # qᵀΛq is the objective: the eigenvector attains λ1, the SVD vector λ4 < 0
    assert_allclose(r @ Lam @ r, lam[0], rtol=1e-12)
    assert_allclose(svd_vector @ Lam @ svd_vector, lam[3], rtol=1e-12)
    E = lambda R: icp.registration_error(R, np.zeros(3), p, -p)  # noqa: E731 (centroids are 0)
    assert E(R_svd) > E(R_eig) + 1.0


@pytest.mark.notes("thm-2.2.1", "sec-2.2.1-icp")
def test_erratum_weighted_centroids():
    # notes: weights in Λ and E, unweighted centroids p̄ = (1/n) Σ pᵢ. The cross term of the proof vanishes only
    # about the weighted centroids; with the notes' centroids the weighted error is not minimal.
    p, q, _ = _noisy_pair(3)
    q[:5] += 2.0  # five outliers ...
    w = np.r_[np.full(5, 0.01), np.ones(len(p) - 5)]  # ... that the weights mostly ignore
    T = icp.horn(p, q, w)
    P, Q = icp.correspondence_matrices(p - p.mean(0), q - q.mean(0))
    r_notes, _ = icp.optimal_quaternion(np.einsum("n,nji,njk->ik", w, P, Q))
    R_notes = quaternion.matrix_from_quaternion(r_notes)
    t_notes = q.mean(0) - R_notes @ p.mean(0)
    assert icp.registration_error(R_notes, t_notes, p, q, w) > 1.5 * icp.registration_error(T.R, T.t, p, q, w)


@pytest.mark.notes("def-2.2.1")
def test_erratum_double_sum_distance_ignores_rotation():
    # notes: d(P, Q) = Σ_{p∈P} Σ_{q∈Q} ‖p − q‖². About the centroids, Σᵢ Σⱼ ‖R p'ᵢ − q'ⱼ‖² = m Σ‖p'ᵢ‖² + n Σ‖q'ⱼ‖²
    # for every R: it cannot choose a rotation. The sum over correspondences can.
    p, q, truth = _noisy_pair(4)
    pc, qc = p - p.mean(0), q - q.mean(0)

    def double(R):
        return np.sum(((pc @ R.T)[:, None, :] - qc[None, :, :]) ** 2)

    other = random_motion(np.random.default_rng(5), np.pi, 0.0).R
    assert_allclose(double(truth.R), double(other), rtol=1e-12)
    paired = lambda R: icp.registration_error(R, np.zeros(3), pc, qc)  # noqa: E731
    assert paired(other) > 10 * paired(truth.R)


@pytest.mark.notes("thm-2.2.1")
def test_fast_jacobi_eigen_solve_matches_lapack(fast_backend):
    rng = np.random.default_rng(8)
    M = rng.normal(size=(500, 4, 4))
    M = M + np.swapaxes(M, -1, -2)
    lam, V = fast_icp.symmetric_eigen4(M, "float64")
    assert_allclose(np.sort(lam, axis=-1), np.linalg.eigvalsh(M), atol=1e-12)
    assert_allclose(np.einsum("nij,njk->nik", M, V), V * lam[:, None, :], atol=1e-12)  # M V = V Λ
    assert_allclose(np.swapaxes(V, -1, -2) @ V, np.broadcast_to(np.eye(4), M.shape), atol=1e-12)  # orthonormal


@pytest.mark.notes("thm-2.2.1")
@given(clouds, st.integers(0, 2**32 - 1))
def test_horn_matrix_is_the_notes_sum_of_matrix_products(p, seed):
    # Λ computed from the 3 × 3 cross-covariance equals the literal Σᵢ wᵢ Pᵢᵀ Qᵢ of the proof's 4 × 4 matrices
    rng = np.random.default_rng(seed)
    q, w = rng.normal(size=p.shape), rng.random(len(p)) + 0.1
    P, Q = icp.correspondence_matrices(p - icp.centroid(p, w), q - icp.centroid(q, w))
    literal = np.einsum("n,nji,njk->ik", w, P, Q)
    assert_allclose(icp.horn_matrix(p, q, w), literal, atol=1e-11 * max(1.0, np.abs(literal).max()))


@pytest.mark.notes("thm-2.2.1")
@given(unit_quaternions(), st.integers(0, 1000))
def test_uncentred_horn_is_the_rotation_about_the_origin_and_agrees_with_scipy(r, seed):
    from scipy.spatial.transform import Rotation

    rng = np.random.default_rng(seed)
    p = rng.normal(size=(8, 3)) + [2.0, 0, 0]  # off-centre: the centred and uncentred problems differ
    R = quaternion.matrix_from_quaternion(r)
    q = p @ R.T + 0.05 * rng.normal(size=p.shape)
    T = icp.horn(p, q, centre=False)
    assert np.array_equal(T.t, np.zeros(3))
    expected, _ = Rotation.align_vectors(q, p)  # Kabsch/Markley: min Σ ‖R pᵢ − qᵢ‖² over rotations
    assert_allclose(T.R, expected.as_matrix(), atol=1e-10)
    # two directions are enough for a rotation about the origin, one line through it is not
    assert_allclose(icp.horn(p[:2], p[:2] @ R.T, centre=False).R, R, atol=1e-10)
    with pytest.raises(ValueError, match="not unique"):
        icp.horn([[1.0, 0, 0], [2.0, 0, 0]], [[0, 1.0, 0], [0, 2.0, 0]], centre=False)


@pytest.mark.notes("thm-2.2.1")
@given(unit_quaternions(), st.integers(0, 100), st.integers(-300, 300), st.booleans())
def test_horn_holds_from_1e_minus_300_to_1e300(r, seed, e, centre):
    # P, Q × s give the same R and t × s: Λ is formed at size 1 (its entries are products of coordinates, which
    # under- or overflowed past 1e∓154: "the two largest eigenvalues coincide" or a NaN Λ)
    rng = np.random.default_rng(seed)
    p = rng.normal(size=(8, 3))
    q = p @ quaternion.matrix_from_quaternion(r).T + rng.normal(size=3) + 0.05 * rng.normal(size=p.shape)
    s = 10.0**e
    one, scaled = icp.horn(p, q, centre=centre), icp.horn(p * s, q * s, centre=centre)
    assert_allclose(scaled.R, one.R, atol=1e-12)
    assert_allclose(scaled.t / s, one.t, atol=1e-12 * max(1.0, np.abs(one.t).max()))
