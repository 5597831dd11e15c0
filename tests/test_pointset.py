"""§2.1.4 MLS projection: planes exactly, spheres to O(h⁴), idempotence, noise, bad input."""

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st
from numpy.testing import assert_allclose
from strategies import rotations

from fgraphics import pointset


def fibonacci_sphere(n):
    k = np.arange(n) + 0.5
    z, phi = 1 - 2 * k / n, np.pi * (1 + 5**0.5) * k
    return np.stack([np.sqrt(1 - z * z) * np.cos(phi), np.sqrt(1 - z * z) * np.sin(phi), z], -1)


@pytest.mark.notes("sec-2.1.4-mls-projection", "def-2.1.4")
@given(rotations(), st.tuples(*[st.floats(-0.3, 0.3)] * 3))
def test_planes_are_reproduced_exactly(R, r):
    rng = np.random.default_rng(0)
    P = np.c_[rng.uniform(-1, 1, (800, 2)), np.zeros(800)] @ R.T
    y, n = pointset.mls_project(P, np.asarray(r) @ R.T, 0.25)
    assert abs(y @ R[:, 2]) < 1e-12  # on the plane
    assert abs(abs(n @ R[:, 2]) - 1) < 1e-12


@pytest.mark.notes("def-2.1.4")
def test_sphere_convergence_idempotence_and_noise():
    rng = np.random.default_rng(1)
    q = rng.normal(size=(30, 3))
    q *= rng.uniform(0.9, 1.1, (30, 1)) / np.linalg.norm(q, axis=1, keepdims=True)
    errors = []
    for n, h in ((2000, 0.3), (8000, 0.15), (32000, 0.075)):
        S = fibonacci_sphere(n)
        y, normals = pointset.mls_project(S, q, h)
        errors.append(np.max(np.abs(np.linalg.norm(y, axis=1) - 1)))
        again, _ = pointset.mls_project(S, y, h)
        assert_allclose(again, y, atol=1e-9 * h)  # F(F(r)) = F(r) to the fixed-point tolerance
        assert_allclose(np.abs(np.sum(normals * y, axis=1)), 1, atol=1e-2)
    # the notes promise nothing; degree-2 MLS on a sphere: measured order ≈ 4 (h → h/2 divides the error by ~16)
    assert errors[-1] < 1e-4 and np.all(np.log2(np.array(errors[:-1]) / errors[1:]) > 2), errors
    noisy = fibonacci_sphere(8000) + np.random.default_rng(2).normal(scale=0.01, size=(8000, 3))
    y, _ = pointset.mls_project(noisy, q, 0.15)
    assert np.max(np.abs(np.linalg.norm(y, axis=1) - 1)) < 0.006  # noise σ = 0.01 is smoothed out


@pytest.mark.notes("sec-2.1.4-mls-projection")
def test_bad_input():
    S = fibonacci_sphere(500)
    with pytest.raises(ValueError, match="neighbours"):
        pointset.mls_project(S, [1.0, 0, 0], 1e-4)
    line = np.outer(np.linspace(-1, 1, 50), [1.0, 0, 0])
    with pytest.raises(ValueError, match="collinear"):
        pointset.mls_step(line, [0.0, 0.1, 0], 0.5)
    with pytest.raises(ValueError, match="positive"):
        pointset.mls_project(S, [1.0, 0, 0], -1.0)
    with pytest.raises(ValueError, match="degree"):
        pointset.mls_project(S, [1.0, 0, 0], 0.3, degree=7)


@pytest.mark.notes("def-2.1.4")
def test_pymeshlab_apss_runs_only_in_isolation():
    # pymeshlab's MLS filters segfault (2025.7): the probe reports it instead of crashing us, and the isolated
    # oracle either dies in its child (reported as text) or, once fixed upstream, agrees on the sphere cases
    pytest.importorskip("pymeshlab")
    from fgraphics.conformance.runner import run_isolated
    from fgraphics.oracles import pymeshlab
    from fgraphics.registry.cases.pointset import mls_cases

    reason = pymeshlab.unavailable()
    cases = [c for c in mls_cases(2) if not c.undefined][:1]
    got = run_isolated(pymeshlab.mls_apss, cases)
    if reason is not None:
        assert "SIG" in reason or "probe" in reason
        assert isinstance(got, str) and "isolated process" in got
    else:
        (outcome,) = got
        assert_allclose(outcome.value, pointset.mls_project(**cases[0].inputs)[0], atol=1e-4)


@pytest.mark.notes("sec-2.1.4-mls-projection")
@given(st.integers(0, 100), st.integers(-300, 300))
def test_mls_projection_commutes_with_scale_and_translation_from_1e_minus_300_to_1e300(seed, e):
    # P, r, h scaled by s (and moved) give the projection scaled (and moved): computed at the point set's size 1,
    # so its k-d tree, weights and fits neither under- nor overflow (at 1e±200 it failed to converge or overflowed)
    rng = np.random.default_rng(seed)
    u = rng.uniform(-1, 1, (150, 2))
    P = np.c_[u, 0.1 * u[:, 0] ** 2 + 0.05 * u[:, 1]]
    r = np.array([[0.1, 0.2, 0.3], [-0.3, 0.1, -0.2]])
    s, shift = 10.0**e, rng.normal(size=3)
    projected, normals = pointset.mls_project(P, r, 0.4)
    scaled, scaled_normals = pointset.mls_project((P + shift) * s, (r + shift) * s, 0.4 * s)
    assert_allclose(scaled / s - shift, projected, atol=1e-9)
    assert_allclose(np.abs(np.sum(scaled_normals * normals, axis=-1)), 1, atol=1e-9)


@pytest.mark.notes("def-2.1.4", "sec-2.1.4-mls-projection")
def test_the_closest_point_oracle_tells_a_quadratic_fit_from_a_planar_one():
    # the registry's ellipsoid and torus cases against the analytic nearest point (scipy, the oracle's own ψ):
    # the reference's quadratic fit is within the stated tolerance, a planar fit (degree 1) is not
    from fgraphics import registry
    from fgraphics.conformance.compare import scaled_error

    d = registry.get("def-2.1.4")
    oracle = next(o for o in d.oracles if o.name == "scipy-closest-point")
    cases = [c for c in d.cases(20, 0) if oracle.domain(c)]
    assert {c.data["surface"] for c in cases} == {"ellipsoid", "torus"}
    ours, planar = [], []
    for case in cases:
        nearest = oracle.function(case)
        ours.append(scaled_error(pointset.mls_project(**case.inputs)[0], nearest))
        planar.append(scaled_error(pointset.mls_project(**case.inputs, degree=1)[0], nearest))
    assert max(ours) <= oracle.tolerance.value < max(planar)
