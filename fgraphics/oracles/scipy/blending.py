"""scipy oracles for §3.5: ``Slerp`` (it takes the shortest path itself) and naive interpolation of
``Rotation`` matrices."""

from __future__ import annotations

import numpy as np


def slerp(case):
    from scipy.spatial.transform import Rotation, Slerp

    r1, r2, tau = case.inputs["r1"], case.inputs["r2"], case.inputs["tau"]
    q = Slerp([0.0, 1.0], Rotation.from_quat(np.stack([r1, r2]), scalar_first=True))(tau).as_quat(scalar_first=True)
    # scipy returns either sign: report the one on the r1 side, as Slerp(τ; r1, ±r2) starts at r1
    return np.where((np.sum(q * np.asarray(r1), -1) < 0)[..., None], -q, q)


def naive(case):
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
