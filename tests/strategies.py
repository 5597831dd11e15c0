"""Hypothesis strategies shared by the tests: random curves of the registry's family, rotations, parameters."""

import numpy as np
from hypothesis import assume
from hypothesis import strategies as st

from fgraphics.registry.cases.curves import TrigPolyCurve

coefficient = st.floats(-2.0, 2.0, allow_nan=False, allow_infinity=False)


def vectors(n: int):
    return st.tuples(*([coefficient] * n))


@st.composite
def curves(draw, dim: int = 3) -> TrigPolyCurve:
    """A cubic plus up to two harmonics: smooth, generic, with exact derivatives."""
    poly = tuple(draw(vectors(dim)) for _ in range(4))
    m = draw(st.integers(0, 2))
    cos = tuple(draw(vectors(dim)) for _ in range(m))
    sin = tuple(draw(vectors(dim)) for _ in range(m))
    freq = tuple(draw(st.floats(0.25, 3.0)) for _ in range(m))
    return TrigPolyCurve("hypothesis curve", poly, cos, sin, freq)


parameters = st.floats(-1.0, 1.0, allow_nan=False)


@st.composite
def rotations(draw) -> np.ndarray:
    """A proper rotation (det +1) from the QR factorisation of a random matrix."""
    a = np.array(draw(st.lists(st.floats(-1, 1), min_size=9, max_size=9))).reshape(3, 3) + 3 * np.eye(3)
    q, r = np.linalg.qr(a)
    q = q @ np.diag(np.sign(np.diag(r)))
    return q if np.linalg.det(q) > 0 else -q


def jet(curve: TrigPolyCurve, t, orders=(1, 2, 3)):
    """(γ', γ'', γ''') of a curve at t."""
    return tuple(curve.derivative(t, r) for r in orders)


def well_conditioned(d1, d2, *, min_speed=1e-2, min_sine=1e-3) -> bool:
    """Speed and the angle between γ' and γ'' far enough from zero for κ, N̂, τ to be well conditioned."""
    s = np.linalg.norm(d1)
    a = np.linalg.norm(d2)
    if s < min_speed or a < 1e-8:
        return False
    cross = np.linalg.norm(np.cross(d1, d2)) if d1.shape[-1] == 3 else abs(d1[0] * d2[1] - d1[1] * d2[0])
    return cross > min_sine * s * a


finite = st.floats(-3, 3, allow_nan=False)
vec3 = st.tuples(finite, finite, finite).map(np.array)


@st.composite
def unit_quaternions(draw) -> np.ndarray:
    """Unit quaternions from a 4-D box, both hemispheres (norm ≥ 1e-2 before normalising)."""
    q = np.array(draw(st.lists(finite, min_size=4, max_size=4)))
    assume(np.linalg.norm(q) > 1e-2)
    return q / np.linalg.norm(q)


@st.composite
def rigid_motions(draw) -> np.ndarray:
    """Unit dual quaternions r + (ε/2) t r of a random rotation and translation."""
    from fgraphics.dualquat import dualquat_from_rotation_translation

    return dualquat_from_rotation_translation(draw(unit_quaternions()), draw(vec3))
