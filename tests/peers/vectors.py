"""Test vectors taken from other projects' own test suites: each is a concrete input and the output the peer's
test expects, converted through docs/conventions.md, with the repository, file and test it comes from.

A vector is (peer, source, name, check): ``check()`` raises ``AssertionError`` when fgraphics disagrees. The
tolerance of each is the precision the peer printed its expected value to (7 decimals: 5e-8), or rounding where
the value is exact.
"""

from __future__ import annotations

from typing import Callable, NamedTuple

import numpy as np
from numpy.testing import assert_allclose

from fgraphics import quaternion as Q

#: Half a unit in the 7th decimal: the peer's expected value printed to 7 decimals.
SEVEN_DIGITS = 5e-8
#: numpy's ``assert_array_almost_equal`` (decimal=6), where the peer's own test compares with it: some of the
#: peer's printed values are off by one in the 7th decimal (scipy's −0.6123725 for −0.61237244).
ALMOST_EQUAL = 1.5e-6
#: Rounding of a value the peer gives exactly (a few operations in float64).
EXACT = 1e-14


class Vector(NamedTuple):
    peer: str
    source: str
    name: str
    check: Callable[[], None]


def close(actual, expected, atol: float) -> None:
    assert_allclose(np.asarray(actual, dtype=float), np.asarray(expected, dtype=float), rtol=0, atol=atol)


def same_rotation(actual, expected, atol: float) -> None:
    """q and −q are the same rotation: compare up to the sign."""
    actual, expected = np.asarray(actual, float), np.asarray(expected, float)
    sign = 1.0 if np.dot(actual, expected) >= 0 else -1.0
    close(sign * actual, expected, atol)


def wxyz(xyzw) -> np.ndarray:
    """A scalar-last (x, y, z, w) quaternion, as scipy and Eigen write them, in scalar-first order."""
    q = np.asarray(xyzw, dtype=float)
    return np.concatenate([q[..., 3:], q[..., :3]], -1)


AXES = {"x": [1.0, 0, 0], "y": [0, 1.0, 0], "z": [0, 0, 1.0]}


def euler(sequence: str, angles, *, degrees: bool = False) -> np.ndarray:
    """The quaternion of Euler angles: an upper-case (intrinsic) sequence composes the elementary rotations in
    order, q = q₁q₂q₃ (each about the already-rotated axes); a lower-case (extrinsic) one in reverse, q = q₃q₂q₁
    (each about the fixed axes). fgraphics has no Euler-angle API: the peers' Euler vectors test this composition
    of quaternion_from_axis_angle and multiply, and through it both libraries' conventions."""
    angles = np.radians(angles) if degrees else np.asarray(angles, float)
    q = np.array([1.0, 0, 0, 0])
    for axis, angle in zip(sequence, angles):
        step = Q.quaternion_from_axis_angle(AXES[axis.lower()], angle)
        q = Q.multiply(q, step) if sequence.isupper() else Q.multiply(step, q)
    return q
