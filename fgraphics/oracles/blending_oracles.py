"""Oracles for §3.5 blending: scipy, pytransform3d, numpy-quaternion, libigl and sympy adapters.

Conventions at the boundary: scipy's ``Slerp`` and pytransform3d's ``quaternion_slerp(..., shortest_path=True)``
take the shortest path themselves (pytransform3d's default does not); pytransform3d's ``dual_quaternion_sclerp``
and numpy-quaternion's ``slerp_vectorized`` interpolate the keys as given, so the adapters align the second key
first, as the reference does. libigl's ``lbs_matrix(V, W)`` multiplies a handle-major stack of transposed 3 × 4
transforms. pytransform3d's ``norm_dual_quaternion`` normalises the real part and projects the dual part
orthogonal to it, which is the dual-number normalisation written differently.
"""

from __future__ import annotations

import numpy as np


def _aligned(r1, r2):
    r1, r2 = (np.asarray(x, dtype=np.float64) for x in (r1, r2))
    return np.where((np.sum(r1[..., :4] * r2[..., :4], -1) < 0)[..., None], -r2, r2)


def slerp_scipy(case):
    from scipy.spatial.transform import Rotation, Slerp

    r1, r2, tau = case.inputs["r1"], case.inputs["r2"], case.inputs["tau"]
    q = Slerp([0.0, 1.0], Rotation.from_quat(np.stack([r1, r2]), scalar_first=True))(tau).as_quat(scalar_first=True)
    # scipy returns either sign: report the one on the r1 side, as Slerp(τ; r1, ±r2) starts at r1
    return np.where((np.sum(q * np.asarray(r1), -1) < 0)[..., None], -q, q)


def slerp_pytransform3d(case):
    from pytransform3d.rotations import quaternion_slerp

    r1, r2, tau = case.inputs["r1"], case.inputs["r2"], case.inputs["tau"]
    taus = np.atleast_1d(tau)
    out = np.array([quaternion_slerp(r1, r2, float(t), shortest_path=True) for t in taus])
    return out.reshape(np.shape(tau) + (4,))


def slerp_numpy_quaternion(case):
    import quaternion as npq

    r1 = npq.from_float_array(np.asarray(case.inputs["r1"], dtype=np.float64))
    r2 = npq.from_float_array(_aligned(case.inputs["r1"], case.inputs["r2"]))
    tau = np.asarray(case.inputs["tau"], dtype=np.float64)
    out = np.array([npq.as_float_array(npq.slerp_evaluate(r1, r2, float(t))) for t in tau.reshape(-1)])
    return out.reshape(tau.shape + (4,))


def naive_scipy(case):
    """θ(τ) linear; û(τ) by ``scipy.spatial.geometric_slerp`` on S² (q0 ≥ 0 axis–angle of each key)."""
    from scipy.spatial import geometric_slerp
    from scipy.spatial.transform import Rotation

    tau = float(case.inputs["tau"])
    keys = [np.asarray(case.inputs[k], dtype=np.float64) for k in ("r1", "r2")]
    rv = [Rotation.from_quat(q, scalar_first=True).as_rotvec() for q in keys]
    theta = [np.linalg.norm(x) for x in rv]
    u = [x / t if t > 0 else None for x, t in zip(rv, theta)]
    u[0] = u[1] if u[0] is None else u[0]
    u[1] = u[0] if u[1] is None else u[1]
    if u[0] is None:
        return np.array([1.0, 0, 0, 0])
    axis = geometric_slerp(u[0], u[1], tau) if not np.allclose(u[0], u[1], atol=1e-15) else u[0]
    angle = (1 - tau) * theta[0] + tau * theta[1]
    return np.r_[np.cos(angle / 2), np.sin(angle / 2) * axis]


def qlb_numpy_quaternion(case):
    """Σ wᵢ rᵢ in numpy-quaternion arithmetic (keys aligned to the heaviest), normalised."""
    import quaternion as npq

    R = np.asarray(case.inputs["rotations"], dtype=np.float64)
    w = np.asarray(case.inputs["weights"], dtype=np.float64)
    pivot = R[np.argmax(w)]
    R = np.where((R @ pivot < 0)[:, None], -R, R)
    total = np.sum(w * npq.from_float_array(R))
    return npq.as_float_array(total / np.abs(total))


def sclerp_pytransform3d(case):
    from pytransform3d.transformations import dual_quaternion_sclerp

    s1, tau = np.asarray(case.inputs["sigma1"], dtype=np.float64), case.inputs["tau"]
    s2 = _aligned(s1, case.inputs["sigma2"])
    taus = np.atleast_1d(tau)
    out = np.array([dual_quaternion_sclerp(s1, s2, float(t)) for t in taus])
    return out.reshape(np.shape(tau) + (8,))


def dlb_pytransform3d(case):
    from pytransform3d.transformations import norm_dual_quaternion

    s1, tau = np.asarray(case.inputs["sigma1"], dtype=np.float64), case.inputs["tau"]
    s2 = _aligned(s1, case.inputs["sigma2"])
    taus = np.atleast_1d(tau)
    out = np.array([norm_dual_quaternion((1 - t) * s1 + t * s2) for t in taus])
    return out.reshape(np.shape(tau) + (8,))


def matrix_blend_sympy(case):
    """Σ wᵢ Tᵢ in exact rational arithmetic."""
    import sympy as sp

    w = np.asarray(case.inputs["weights"], dtype=np.float64)
    T = np.asarray(case.inputs["matrices"], dtype=np.float64)
    total = sum((sp.Rational(float(wi)) * sp.Matrix(Ti.tolist()).applyfunc(sp.Rational)
                 for wi, Ti in zip(w, T)), sp.zeros(4, 4))
    return np.array(total.evalf(30).tolist(), dtype=np.float64)


def lbs_libigl(case):
    import igl

    V = np.ascontiguousarray(case.inputs["vertices"], dtype=np.float64)
    W = np.ascontiguousarray(case.inputs["weights"], dtype=np.float64)
    T = np.asarray(case.inputs["transforms"], dtype=np.float64)
    stack = np.concatenate([Tj[:3, :4].T for Tj in T], axis=0)
    return igl.lbs_matrix(V, W) @ stack


def dqs_pytransform3d(case):
    """Per vertex: Σ wⱼσⱼ (aligned to the heaviest bone), pytransform3d's normalisation, then dq_prod_vector."""
    from pytransform3d.transformations import dq_prod_vector, norm_dual_quaternion

    V = np.asarray(case.inputs["vertices"], dtype=np.float64)
    W = np.asarray(case.inputs["weights"], dtype=np.float64)
    S = np.asarray(case.inputs["sigmas"], dtype=np.float64)
    out = []
    for x, w in zip(V, W):
        pivot = S[np.argmax(w)]
        aligned = np.where((S[:, :4] @ pivot[:4] < 0)[:, None], -S, S)
        out.append(dq_prod_vector(norm_dual_quaternion(w @ aligned), x))
    return np.array(out)
