"""Free-form deformation (§3.1): identity, affine reproduction, partition of unity, bad input."""

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st
from numpy.testing import assert_allclose

from fgraphics import deformation as D
from strategies import rotations

BOX = {"origin": np.array([0.0, 0, 0]), "S": np.array([2.0, 0, 0]), "T": np.array([0.0, 1, 0]),
       "U": np.array([0.0, 0, 3])}


@pytest.mark.notes("sec-3.1-free-form-deformation")
def test_rest_lattice_is_the_identity_and_a_corner_pull():
    rng = np.random.default_rng(0)
    X = rng.uniform(0, 1, (50, 3)) * [2, 1, 3]
    lattice = D.ffd_lattice(**BOX, degrees=(2, 3, 1))
    assert_allclose(D.ffd_deform(X, lattice, **BOX), X, atol=1e-14)
    # moving the control point at the corner (s, t, u) = (1, 1, 1) moves that corner by the same amount and the
    # opposite corner not at all (Bernstein endpoints interpolate)
    moved = lattice.copy()
    moved[-1, -1, -1] += [0.5, 0, 0]
    corners = np.array([[2.0, 1, 3], [0.0, 0, 0]])
    assert_allclose(D.ffd_deform(corners, moved, **BOX), [[2.5, 1, 3], [0, 0, 0]], atol=1e-14)


@pytest.mark.notes("sec-3.1-free-form-deformation")
@given(rotations(), st.floats(0.5, 2.0), st.integers(1, 4), st.integers(0, 100))
def test_an_affine_motion_of_the_lattice_is_that_affine_map(R, scale, degree, seed):
    # Bernstein polynomials reproduce linear functions: A P + b for every control point gives A X + b
    rng = np.random.default_rng(seed)
    A = scale * R @ np.diag([1.0, 0.7, 1.3])
    b = rng.normal(size=3)
    lattice = D.ffd_lattice(**BOX, degrees=(degree, 2, 3))
    X = rng.uniform(0, 1, (20, 3)) * [2, 1, 3]
    assert_allclose(D.ffd_deform(X, lattice @ A.T + b, **BOX), X @ A.T + b, atol=1e-12)
    # partition of unity: a lattice of one point everywhere maps every X to it
    assert_allclose(D.ffd_deform(X, np.ones_like(lattice) * b, **BOX), np.broadcast_to(b, X.shape), atol=1e-13)


@pytest.mark.notes("sec-3.1-free-form-deformation")
def test_bad_input():
    lattice = D.ffd_lattice(**BOX)
    with pytest.raises(ValueError, match="outside"):
        D.ffd_deform([[3.0, 0.5, 0.5]], lattice, **BOX)
    with pytest.raises(ValueError, match="dependent"):
        D.ffd_lattice(BOX["origin"], BOX["S"], 2 * BOX["S"], BOX["U"])
    with pytest.raises(ValueError, match="shape"):
        D.ffd_deform([[1.0, 0.5, 0.5]], lattice[0], **BOX)
    with pytest.raises(ValueError, match="degrees"):
        D.ffd_lattice(**BOX, degrees=(0, 1, 1))
