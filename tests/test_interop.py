"""The adapters to other libraries, tested where the conventions meet."""

import numpy as np
import pytest
from hypothesis import assume, given
from hypothesis import strategies as st
from numpy.testing import assert_allclose
from strategies import unit_quaternions as unit_q

from fgraphics import dualquat as DQ
from fgraphics import interop
from fgraphics import quaternion as Q

finite = st.floats(-3, 3, allow_nan=False)


@pytest.mark.notes("def-3.3.1")
def test_scalar_last_layout():
    assert interop.quaternion_to_scalar_last([1.0, 2, 3, 4]).tolist() == [2.0, 3, 4, 1]
    assert interop.quaternion_from_scalar_last([2.0, 3, 4, 1]).tolist() == [1.0, 2, 3, 4]


@pytest.mark.notes("def-3.3.5")
@given(unit_q(), st.tuples(finite, finite, finite).map(np.array))
def test_scipy_boundary(q, vec):
    pytest.importorskip("scipy.spatial.transform")
    rot = interop.to_scipy_rotation(q)
    assert_allclose(rot.apply(vec), Q.rotate(q, vec), atol=1e-12)
    assert Q.same_rotation(interop.from_scipy_rotation(rot), q, atol=1e-12)


@pytest.mark.notes("def-3.3.5")
def test_drjit_boundary():
    dr = pytest.importorskip("drjit")
    from drjit.scalar import Array3f64, Quaternion4f64

    q = Q.quaternion_from_axis_angle([1.0, 2, 3], 0.8)
    x, y, z, w = interop.quaternion_to_scalar_last(q)
    dq = Quaternion4f64(x, y, z, w)  # drjit stores (x, y, z, w)
    assert_allclose([dq.w, dq.x, dq.y, dq.z], q)
    assert_allclose(list(dr.quat_apply(dq, Array3f64(1.0, 0.0, 0.0))), Q.rotate(q, [1.0, 0, 0]), atol=1e-12)


@pytest.mark.notes("def-3.3.1")
@given(unit_q(), unit_q())
def test_numpy_quaternion_boundary(p, q):
    pytest.importorskip("quaternion")
    h = interop.to_numpy_quaternion(np.stack([p, q]))
    assert_allclose(interop.from_numpy_quaternion(h[0] * h[1]), Q.multiply(p, q), atol=1e-12)


@pytest.mark.notes("thm-3.4.2", "def-3.4.9")
@given(unit_q(), st.tuples(finite, finite, finite).map(np.array))
def test_pytransform3d_screw_boundary(r, t):
    pt = pytest.importorskip("pytransform3d.transformations")
    # away from θ = 0 (no pitch) and θ = π (the axis and its opposite are the same half turn)
    assume(1e-3 < np.linalg.norm(Q.rotation_vector_from_quaternion(r)) < np.pi - 1e-6)
    s = DQ.dualquat_from_rotation_translation(r, t)
    ours = DQ.screw_from_dualquat(s)
    theirs = pt.screw_parameters_from_dual_quaternion(s if s[0] >= 0 else -s)
    q, axis, h, theta = interop.screw_to_pytransform3d(*ours)
    assert_allclose(axis, theirs[1], atol=1e-9) and theta == pytest.approx(theirs[3], rel=1e-9)
    assert h == pytest.approx(theirs[2], rel=1e-7, abs=1e-9)
    back = interop.screw_from_pytransform3d(*theirs)
    for a, b in zip(back, ours):
        assert_allclose(a, b, atol=1e-8)


@pytest.mark.notes("thm-3.4.2")
def test_pure_translation_at_the_pytransform3d_boundary():
    q, s, h, theta = interop.screw_to_pytransform3d([0, 0, 1.0], np.zeros(3), 0.0, 2.5)
    assert h == np.inf and theta == 2.5 and np.all(q == 0)
    assert interop.screw_from_pytransform3d(q, s, h, theta)[3] == 2.5
    with pytest.raises(ValueError, match="finite pitch"):
        interop.screw_from_pytransform3d(q, s, np.nan, 1.0)
