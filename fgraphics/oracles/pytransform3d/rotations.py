"""pytransform3d oracles for §3.3 and slerp (§3.5) (``pytransform3d.rotations``): scalar-first (w, x, y, z), as we
are. ``quaternion_slerp(..., shortest_path=True)`` takes the shortest path itself (the default does not)."""

from __future__ import annotations

import numpy as np

from ..conventions import sign_as_half_angle


def _each(function, *arrays):
    """Apply a single-quaternion pytransform3d function over the broadcast leading axes."""
    arrays = [np.asarray(a, dtype=np.float64) for a in arrays]
    lead = np.broadcast_shapes(*(a.shape[:-1] for a in arrays))
    flat = [np.broadcast_to(a, lead + a.shape[-1:]).reshape(-1, a.shape[-1]) for a in arrays]
    out = np.array([function(*row) for row in zip(*flat)])
    return out.reshape(lead + out.shape[1:])


def multiply(case):
    from pytransform3d.rotations import concatenate_quaternions

    return _each(concatenate_quaternions, case.inputs["p"], case.inputs["q"])


def conjugate(case):
    from pytransform3d.rotations import q_conj

    return _each(q_conj, case.inputs["q"])


def rotate(case):
    from pytransform3d.rotations import q_prod_vector

    return _each(q_prod_vector, case.inputs["q"], case.inputs["vector"])


def quaternion_from_axis_angle(case):
    from pytransform3d.rotations import quaternion_from_axis_angle as qaa

    axis = np.asarray(case.inputs["axis"], dtype=np.float64)
    angle = np.broadcast_to(np.asarray(case.inputs["angle"], dtype=np.float64), axis.shape[:-1])
    q = _each(qaa, np.concatenate([axis, angle[..., None]], -1))
    return sign_as_half_angle(q, axis, angle)  # pytransform3d normalises the angle, flipping the sign


def matrix_from_quaternion(case):
    from pytransform3d.rotations import matrix_from_quaternion as mfq

    return _each(mfq, case.inputs["q"])


def slerp(case):
    from pytransform3d.rotations import quaternion_slerp

    r1, r2, tau = case.inputs["r1"], case.inputs["r2"], case.inputs["tau"]
    taus = np.atleast_1d(tau)
    out = np.array([quaternion_slerp(r1, r2, float(t), shortest_path=True) for t in taus])
    return out.reshape(np.shape(tau) + (4,))
