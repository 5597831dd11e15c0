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
