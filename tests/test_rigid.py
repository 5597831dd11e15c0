"""Def 3.1.1 rigid-body transformations: closed forms, the group laws as properties, conventions, bad input."""

import numpy as np
import pytest
from hypothesis import given
from numpy.testing import assert_allclose
from strategies import rotations, vec3

from fgraphics import rigid
from fgraphics.rigid import RigidTransform

QUARTER_TURN_Z = np.array([[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]])


@pytest.mark.notes("def-3.1.1")
def test_quarter_turn_then_shift():
    # R e_x = e_y, then + (0, 0, 1)
    assert_allclose(rigid.apply(QUARTER_TURN_Z, [0, 0, 1.0], [1.0, 0, 0]), [0, 1, 1], atol=1e-16)
    T = RigidTransform(QUARTER_TURN_Z, np.array([0, 0, 1.0]))
    assert_allclose((T @ T)([1.0, 0, 0]), [-1, 0, 2], atol=1e-15)  # half turn, shifted twice
    assert_allclose(T.matrix(), [[0, -1, 0, 0], [1, 0, 0, 0], [0, 0, 1, 1], [0, 0, 0, 1]])


@pytest.mark.notes("def-3.1.1")
def test_two_dimensional_motions():
    c, s = np.cos(0.3), np.sin(0.3)
    R = np.array([[c, -s], [s, c]])
    Ri, ti = rigid.inverse(R, [1.0, 2.0])
    assert_allclose(rigid.apply(Ri, ti, rigid.apply(R, [1.0, 2.0], [[3.0, 4.0]])), [[3.0, 4.0]], atol=1e-15)


@pytest.mark.notes("def-3.1.1")
@given(rotations(), vec3, rotations(), vec3, vec3)
def test_group_laws_and_distances(R1, t1, R2, t2, x):
    # composition is applying one after the other; the inverse undoes; distances and orientation are kept
    R12, t12 = rigid.compose(R1, t1, R2, t2)
    assert_allclose(rigid.apply(R12, t12, x), rigid.apply(R1, t1, rigid.apply(R2, t2, x)), atol=1e-12)
    Ri, ti = rigid.inverse(R1, t1)
    assert_allclose(rigid.apply(Ri, ti, rigid.apply(R1, t1, x)), x, atol=1e-12)
    assert_allclose(rigid.homogeneous(R12, t12), rigid.homogeneous(R1, t1) @ rigid.homogeneous(R2, t2), atol=1e-12)
    y = x + np.array([0.5, -1.0, 2.0])
    d = np.linalg.norm(rigid.apply(R1, t1, x) - rigid.apply(R1, t1, y))
    assert_allclose(d, np.linalg.norm(x - y), rtol=1e-12)
    back = rigid.from_homogeneous(rigid.homogeneous(R1, t1))
    assert_allclose(back[0], R1, rtol=0, atol=0)
    assert_allclose(back[1], t1, rtol=0, atol=0)


@pytest.mark.notes("def-3.1.1")
def test_batches_broadcast():
    rng = np.random.default_rng(0)
    from fgraphics.registry.cases.icp import random_motion

    Ts = [random_motion(rng, np.pi, 1.0) for _ in range(4)]
    R, t = np.stack([T.R for T in Ts]), np.stack([T.t for T in Ts])
    x = rng.normal(size=(4, 3))
    assert_allclose(rigid.apply(R, t, x), [T(p) for T, p in zip(Ts, x)], atol=1e-15)


@pytest.mark.notes("def-3.1.1")
def test_scipy_convention_agrees():
    # scipy's RigidTransform.from_components(t, r).apply(x) = r.apply(x) + t: the same column convention
    sp = pytest.importorskip("scipy.spatial.transform")
    rng = np.random.default_rng(1)
    r = sp.Rotation.random(random_state=rng)
    x = rng.normal(size=(5, 3))
    expected = sp.RigidTransform.from_components([1.0, 2, 3], r).apply(x)
    assert_allclose(rigid.apply(r.as_matrix(), [1.0, 2, 3], x), expected, atol=1e-14)


@pytest.mark.notes("def-3.1.1")
def test_reflections_and_non_rigid_maps_are_refused():
    with pytest.raises(ValueError, match="reflection"):
        rigid.apply(np.diag([1.0, 1.0, -1.0]), np.zeros(3), [1.0, 0, 0])
    with pytest.raises(ValueError, match="orthogonal"):
        rigid.check_rigid(2 * np.eye(3), np.zeros(3))
    with pytest.raises(ValueError, match="finite"):
        rigid.check_rigid(np.eye(3), [np.nan, 0, 0])
    with pytest.raises(ValueError, match="shape"):
        rigid.check_rigid(np.eye(4), np.zeros(4))
    with pytest.raises(ValueError, match="bottom row"):
        rigid.from_homogeneous(np.ones((4, 4)))
    with pytest.raises(ValueError, match="one transform"):
        RigidTransform(np.stack([np.eye(3)] * 2), np.zeros((2, 3)))
