"""scipy oracles for §3.3: ``scipy.spatial.transform.Rotation`` and the matrix exponential/logarithm.

Conventions: ``Rotation`` stores quaternions **scalar-last** (x, y, z, w); we pass ``scalar_first=True`` at every
boundary (scipy ≥ 1.14). ``Rotation`` normalises its input, so it is an oracle for unit quaternions only.
The 4 × 4 left-multiplication matrix Λ(p) (pq = Λ(p) q) turns the quaternion series of Def 3.3.6 into
``scipy.linalg.expm`` and the principal logarithm into ``scipy.linalg.logm``.
"""

from __future__ import annotations

import numpy as np

from ..conventions import sign_as_half_angle


def _rotation(q):
    from scipy.spatial.transform import Rotation

    return Rotation.from_quat(np.asarray(q, dtype=np.float64), scalar_first=True)


def multiply(case):
    """pq as the composition R_p * R_q (apply q, then p), for unit p, q."""
    p, q = case.inputs["p"], case.inputs["q"]
    return (_rotation(p) * _rotation(q)).as_quat(scalar_first=True)


def inverse(case):
    return _rotation(case.inputs["q"]).inv().as_quat(scalar_first=True)


def rotate(case):
    return _rotation(case.inputs["q"]).apply(case.inputs["vector"])


def quaternion_from_axis_angle(case):
    """Rotation.from_rotvec(θû), signed as cos(θ/2) + û sin(θ/2)."""
    from scipy.spatial.transform import Rotation

    axis = np.asarray(case.inputs["axis"], dtype=np.float64)
    angle = np.asarray(case.inputs["angle"], dtype=np.float64)
    rotvec = axis / np.linalg.norm(axis, axis=-1, keepdims=True) * angle[..., None]
    return sign_as_half_angle(Rotation.from_rotvec(rotvec).as_quat(scalar_first=True), axis, angle)


def matrix_from_quaternion(case):
    return _rotation(case.inputs["q"]).as_matrix()


def quaternion_from_matrix(case):
    from scipy.spatial.transform import Rotation

    q = Rotation.from_matrix(case.inputs["R"]).as_quat(scalar_first=True, canonical=True)
    return q


def rotation_vector(case):
    return _rotation(case.inputs["q"]).as_rotvec()


def power(case):
    """R_q ** ρ: the rotation by ρθ (θ ∈ [0, π]) about the same axis; for q0 ≥ 0 and |ρ| ≤ 1 it is q^ρ."""
    return (_rotation(case.inputs["q"]) ** float(case.inputs["rho"])).as_quat(scalar_first=True)


def left_matrix(p: np.ndarray) -> np.ndarray:
    p0, p1, p2, p3 = p
    return np.array([[p0, -p1, -p2, -p3], [p1, p0, -p3, p2], [p2, p3, p0, -p1], [p3, -p2, p1, p0]])


def _matrix_function(case, function):
    q = np.asarray(case.inputs["q"], dtype=np.float64)
    flat = q.reshape(-1, 4)
    out = np.array([np.real(function(left_matrix(x)))[:, 0] for x in flat])
    return out.reshape(q.shape)


def exp(case):
    """e^q = expm(Λ(q)) e₀: the series Σ qᵏ/k! of Def 3.3.6 summed as a matrix exponential."""
    from scipy.linalg import expm

    return _matrix_function(case, expm)


def log(case):
    """ln q = logm(Λ(q)) e₀, the principal matrix logarithm."""
    from scipy.linalg import logm

    return _matrix_function(case, logm)
