"""scipy oracles for §2.2 and Def 3.1.1: ``RigidTransform`` and ``Rotation.align_vectors``.

Conventions at the boundary: ``align_vectors(a, b)`` returns R with a ≈ R b, so the target goes first and the
centring is ours."""

from __future__ import annotations

import numpy as np

from ..conventions import centred_points, point_weights


def apply(case):
    from scipy.spatial.transform import RigidTransform, Rotation

    R, t = np.asarray(case.inputs["R"]), np.asarray(case.inputs["t"])
    return RigidTransform.from_components(t, Rotation.from_matrix(R)).apply(case.inputs["points"])


def registration_error(case):
    from scipy.spatial.transform import RigidTransform, Rotation

    T = RigidTransform.from_components(case.inputs["t"], Rotation.from_matrix(case.inputs["R"]))
    residual = T.apply(case.inputs["p"]) - np.asarray(case.inputs["q"])
    return float(np.sum(point_weights(case) * np.einsum("ij,ij->i", residual, residual)))


def horn(case):
    """``Rotation.align_vectors(q', p', weights=w)``: the weighted Wahba problem on the centred points."""
    from scipy.spatial.transform import Rotation

    pc, qc, w, p_bar, q_bar = centred_points(case)
    R = Rotation.align_vectors(qc, pc, weights=w)[0].as_matrix()
    return R, q_bar - R @ p_bar


def weighted_icp(case):
    """The notes' ICP loop written with scipy alone, for noisy, partial, trimmed and weighted clouds: nearest
    neighbours by ``cKDTree``, pairs beyond ``max_distance`` rejected, the ``trim`` quantile of the distances kept,
    the notes' weights wᵢ = 1 − dᵢ²/max dⱼ² (or 1), and each step the weighted minimiser of Σ wᵢ‖R pᵢ + t − qᵢ‖²
    by ``Rotation.align_vectors`` (Wahba's problem on the weighted-centred pairs); iterated until the motion moves
    by less than 1e-15 of the clouds' size (a tighter stop than the reference's), at most 5000 times.
    Point-to-point only."""
    from scipy.spatial import cKDTree
    from scipy.spatial.transform import Rotation

    i = case.inputs
    P, Q = np.asarray(i["source"], dtype=np.float64), np.asarray(i["target"], dtype=np.float64)
    size = float(np.max(np.ptp(Q, axis=0)))
    tree = cKDTree(Q)
    R, t = np.eye(3), np.zeros(3)
    for _ in range(5000):
        X = P @ R.T + t
        d, j = tree.query(X)
        keep = d <= (i.get("max_distance") or np.inf)
        if i.get("trim") is not None:
            keep &= d <= np.quantile(d[keep], i["trim"])
        x, y, dk = X[keep], Q[j[keep]], d[keep]
        if i.get("weights", "notes") == "notes" and np.max(dk) > 0:
            w = 1.0 - dk**2 / np.max(dk) ** 2
        else:
            w = np.ones(len(dk))
        x_bar, y_bar = w @ x / w.sum(), w @ y / w.sum()
        step = Rotation.align_vectors(y - y_bar, x - x_bar, weights=w)[0].as_matrix()
        R_new, t_new = step @ R, step @ (t - x_bar) + y_bar
        moved = np.max(np.abs(R_new - R)) + np.max(np.abs(t_new - t)) / size
        R, t = R_new, t_new
        if moved < 1e-15:
            break
    return R, t
