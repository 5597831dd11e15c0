"""Oracles for §2.2 and Def 3.1.1: scipy (``Rotation.align_vectors``, ``RigidTransform``), an SVD (Kabsch)
solver, pytransform3d and libigl's ICP. (pymeshlab's ICP is not an oracle: its sampling is unseeded and from
≤ 5° starts it stopped 6e-2 away from the exact registration in 1 case of 12; see docs/conventions.md.)

Conventions at the boundary: ``align_vectors(a, b)`` returns R with a ≈ R b, so the target goes first and the
centring is ours. libigl uses row vectors — ``VX @ R + t ≈ VY`` — so our R is its transpose.
"""

from __future__ import annotations

import numpy as np


def _weights(case):
    p = np.asarray(case.inputs["p"], dtype=np.float64)
    w = case.inputs.get("w")
    return np.ones(len(p)) if w is None else np.asarray(w, dtype=np.float64)


def apply_scipy(case):
    from scipy.spatial.transform import RigidTransform, Rotation

    R, t = np.asarray(case.inputs["R"]), np.asarray(case.inputs["t"])
    return RigidTransform.from_components(t, Rotation.from_matrix(R)).apply(case.inputs["points"])


def apply_pytransform3d(case):
    from pytransform3d.transformations import transform, transform_from

    T = transform_from(case.inputs["R"], case.inputs["t"])
    points = np.atleast_2d(case.inputs["points"])
    out = transform(T, np.c_[points, np.ones(len(points))])[:, :3]
    return out.reshape(np.shape(case.inputs["points"]))


def registration_error_scipy(case):
    from scipy.spatial.transform import RigidTransform, Rotation

    T = RigidTransform.from_components(case.inputs["t"], Rotation.from_matrix(case.inputs["R"]))
    residual = T.apply(case.inputs["p"]) - np.asarray(case.inputs["q"])
    return float(np.sum(_weights(case) * np.einsum("ij,ij->i", residual, residual)))


def _centred(case):
    p, q = (np.asarray(case.inputs[k], dtype=np.float64) for k in ("p", "q"))
    w = _weights(case)
    p_bar, q_bar = w @ p / w.sum(), w @ q / w.sum()
    return p - p_bar, q - q_bar, w, p_bar, q_bar


def horn_scipy(case):
    """``Rotation.align_vectors(q', p', weights=w)``: the weighted Wahba problem on the centred points."""
    from scipy.spatial.transform import Rotation

    pc, qc, w, p_bar, q_bar = _centred(case)
    R = Rotation.align_vectors(qc, pc, weights=w)[0].as_matrix()
    return R, q_bar - R @ p_bar


def horn_kabsch(case):
    """Kabsch: the SVD of the cross-covariance H = Σ wᵢ p'ᵢ q'ᵢᵀ = U S Vᵀ, R = V diag(1, 1, det(V Uᵀ)) Uᵀ."""
    pc, qc, w, p_bar, q_bar = _centred(case)
    U, _, Vt = np.linalg.svd((w[:, None] * pc).T @ qc)
    D = np.diag([1.0, 1.0, np.sign(np.linalg.det(Vt.T @ U.T))])
    R = Vt.T @ D @ U.T
    return R, q_bar - R @ p_bar


def icp_libigl(case):
    """libigl's ICP (point-to-plane on the target mesh, random samples of the source), 60 iterations (it runs all
    ``max_iters``: at 60, 100 and 200 the largest error against the reference is 2.03e-10 alike, over the cases in
    5.8 s, 9.0 s and 17.5 s)."""
    import igl

    VX, FX = case.data["source"]
    VY, FY = case.data["target"]
    R, t = igl.iterative_closest_point(np.asarray(VX, dtype=np.float64), np.asarray(FX, dtype=np.int64),
                                       np.asarray(VY, dtype=np.float64), np.asarray(FY, dtype=np.int64),
                                       num_samples=2000, max_iters=60)
    return np.asarray(R).T, np.asarray(t).reshape(3)
