"""pytransform3d oracles for §3.4, §3.5, Def 3.1.1 and Def 3.2.2 (``pytransform3d.transformations`` and
``pytransform3d.transform_manager``): dual quaternions and screws, ScLERP, DLB, DQS, rigid transforms, and the world
transforms of a joint hierarchy (``TransformManager.get_transform(i, "world")``).

Conventions at the boundary: the layout (pw, px, py, pz, qw, qx, qy, qz) is ours; ``concatenate_dual_quaternions
(a, b)`` is the product ab; ``dq_conj`` is the *composite* conjugate σ° and ``dq_q_conj`` the quaternion
conjugate σ*; screw parameters are (q, s, h, θ) with a point q on the axis, direction s, pitch **h = d/θ** and
angle θ — for a pure translation pytransform3d returns h = ∞ and puts the distance ‖t‖ in θ, which maps to our
θ = 0, d = ‖t‖. ``dual_quaternion_sclerp`` interpolates the keys as given, so the adapters align the second key
first; ``norm_dual_quaternion`` normalises the real part and projects the dual part orthogonal to it, which is the
dual-number normalisation written differently.
"""

from __future__ import annotations

import numpy as np

from ..conventions import same_hemisphere_as


def _each(function, *arrays):
    arrays = [np.asarray(a, dtype=np.float64) for a in arrays]
    lead = np.broadcast_shapes(*(a.shape[:-1] for a in arrays))
    flat = [np.broadcast_to(a, lead + a.shape[-1:]).reshape(-1, a.shape[-1]) for a in arrays]
    out = [function(*row) for row in zip(*flat)]
    if isinstance(out[0], tuple):
        return tuple(np.array([o[k] for o in out]).reshape(lead + np.shape(out[0][k])) for k in range(len(out[0])))
    return np.array(out).reshape(lead + np.shape(out[0]))


def multiply(case):
    from pytransform3d.transformations import concatenate_dual_quaternions

    return _each(lambda a, b: concatenate_dual_quaternions(a, b, unit=False), case.inputs["sigma1"],
                 case.inputs["sigma2"])


def quaternion_conjugate(case):
    from pytransform3d.transformations import dq_q_conj

    return _each(lambda s: dq_q_conj(s, unit=False), case.inputs["sigma"])


def composite_conjugate(case):
    from pytransform3d.transformations import dq_conj

    return _each(lambda s: dq_conj(s, unit=False), case.inputs["sigma"])


def transform(case):
    from pytransform3d.transformations import dq_prod_vector

    return _each(dq_prod_vector, case.inputs["sigma"], case.inputs["points"])


def from_rotation_translation(case):
    from pytransform3d.transformations import dual_quaternion_from_pq

    r = np.asarray(case.inputs["r"], dtype=np.float64)
    t = np.asarray(case.inputs["t"], dtype=np.float64)
    return _each(lambda pq: dual_quaternion_from_pq(pq), np.concatenate([t, r], axis=-1))


def matrix(case):
    from pytransform3d.transformations import transform_from_dual_quaternion

    return _each(transform_from_dual_quaternion, case.inputs["sigma"])


def screw_coordinates(case):
    """m from the screw axis S = (ω, v) of pytransform3d at pitch 0: v = q × ω is the moment of the line."""
    from pytransform3d.transformations import screw_axis_from_screw_parameters

    p = np.asarray(case.inputs["point"], dtype=np.float64)
    d = np.asarray(case.inputs["direction"], dtype=np.float64)
    with np.errstate(invalid="ignore", divide="ignore"):  # a zero direction: NaN, the undefined edge case
        l_hat = d / np.linalg.norm(d, axis=-1, keepdims=True)
    S = _each(lambda q, s: screw_axis_from_screw_parameters(q, s, 0.0), p, l_hat)
    return l_hat, S[..., 3:]


def _screw(q, s, h, theta):
    """pytransform3d (q, s, h, θ) → our (l̂, m, θ, d)."""
    if np.isinf(h):
        return s, np.zeros(3), 0.0, float(theta)
    return s, np.cross(q, s), float(theta), float(h * theta)


def screw_from_dualquat(case):
    from pytransform3d.transformations import screw_parameters_from_dual_quaternion

    sigma = np.asarray(case.inputs["sigma"], dtype=np.float64)
    sigma = np.where((sigma[..., :1] < 0), -sigma, sigma)  # the q0 ≥ 0 representative, as ours
    return _each(lambda s: _screw(*screw_parameters_from_dual_quaternion(s)), sigma)


def dualquat_from_screw(case):
    from pytransform3d.transformations import dual_quaternion_from_screw_parameters

    l_hat, m = (np.asarray(case.inputs[k], dtype=np.float64) for k in ("l_hat", "m"))
    theta, d = float(case.inputs["theta"]), float(case.inputs["d"])
    q = np.cross(l_hat, m)  # the point of the axis nearest the origin
    if theta == 0:
        return dual_quaternion_from_screw_parameters(q, l_hat, np.inf, d)
    return dual_quaternion_from_screw_parameters(q, l_hat, d / theta, theta)


def power(case):
    from pytransform3d.transformations import dual_quaternion_power

    return _each(lambda s: dual_quaternion_power(s, float(case.inputs["rho"])), case.inputs["sigma"])


def sclerp(case):
    from pytransform3d.transformations import dual_quaternion_sclerp

    s1, tau = np.asarray(case.inputs["sigma1"], dtype=np.float64), case.inputs["tau"]
    s2 = same_hemisphere_as(s1, case.inputs["sigma2"])
    taus = np.atleast_1d(tau)
    out = np.array([dual_quaternion_sclerp(s1, s2, float(t)) for t in taus])
    return out.reshape(np.shape(tau) + (8,))


def dlb(case):
    from pytransform3d.transformations import norm_dual_quaternion

    s1, tau = np.asarray(case.inputs["sigma1"], dtype=np.float64), case.inputs["tau"]
    s2 = same_hemisphere_as(s1, case.inputs["sigma2"])
    taus = np.atleast_1d(tau)
    out = np.array([norm_dual_quaternion((1 - t) * s1 + t * s2) for t in taus])
    return out.reshape(np.shape(tau) + (8,))


def dqs(case):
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


def apply(case):
    from pytransform3d.transformations import transform, transform_from

    T = transform_from(case.inputs["R"], case.inputs["t"])
    points = np.atleast_2d(case.inputs["points"])
    out = transform(T, np.c_[points, np.ones(len(points))])[:, :3]
    return out.reshape(np.shape(case.inputs["points"]))


def world(case):
    from pytransform3d.transform_manager import TransformManager

    parents, local = np.asarray(case.inputs["parents"]), np.asarray(case.inputs["local"], dtype=np.float64)
    tm = TransformManager(check=False)
    for i, p in enumerate(parents):
        tm.add_transform(i, "world" if p < 0 else int(p), local[i])  # joint i's frame in its parent's
    return np.stack([tm.get_transform(i, "world") for i in range(len(parents))])
