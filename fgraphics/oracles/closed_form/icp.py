"""Horn's problem (Thm 2.2.1) solved another way: the SVD (Kabsch) solution of the weighted orthogonal Procrustes
problem, written in numpy."""

from __future__ import annotations

import numpy as np

from ..conventions import centred_points


def horn_kabsch(case):
    """Kabsch: the SVD of the cross-covariance H = Σ wᵢ p'ᵢ q'ᵢᵀ = U S Vᵀ, R = V diag(1, 1, det(V Uᵀ)) Uᵀ."""
    pc, qc, w, p_bar, q_bar = centred_points(case)
    U, _, Vt = np.linalg.svd((w[:, None] * pc).T @ qc)
    D = np.diag([1.0, 1.0, np.sign(np.linalg.det(Vt.T @ U.T))])
    R = Vt.T @ D @ U.T
    return R, q_bar - R @ p_bar
