"""numpy-quaternion oracles for §3.3 and §3.5 (module ``quaternion``): scalar-first (w, x, y, z), general
quaternions; ``slerp_vectorized`` for slerp and QLB.

Its ``rotate_vectors(q, v)`` forms an *outer* product over the batch axes, so rotation uses q v q̄ directly;
``slerp_vectorized`` interpolates the keys as given, so the adapters align the second key first, as the reference
does.
"""

from __future__ import annotations

import numpy as np

from .conventions import same_hemisphere_as


def _h(a):
    import quaternion

    return quaternion.from_float_array(np.asarray(a, dtype=np.float64))


def _f(h) -> np.ndarray:
    import quaternion

    return quaternion.as_float_array(h)


def multiply(case):
    return _f(_h(case.inputs["p"]) * _h(case.inputs["q"]))


def conjugate(case):
    return _f(np.conjugate(_h(case.inputs["q"])))


def norm(case):
    return np.abs(_h(case.inputs["q"]))


def inverse(case):
    with np.errstate(invalid="ignore", divide="ignore"):  # 1/0 is NaN: the undefined edge case
        return _f(np.reciprocal(_h(case.inputs["q"])))


def rotate(case):
    import quaternion

    q = _h(case.inputs["q"])
    vq = quaternion.from_vector_part(np.asarray(case.inputs["vector"], dtype=np.float64))
    return quaternion.as_vector_part(q * vq * np.conjugate(q))


def exp(case):
    return _f(np.exp(_h(case.inputs["q"])))


def log(case):
    return _f(np.log(_h(case.inputs["q"])))


def power(case):
    """q^ρ in numpy-quaternion (its ``**`` is exp(ρ log q)), element by element where ρ is an array."""
    q, rho = np.asarray(case.inputs["q"], dtype=np.float64), np.asarray(case.inputs["rho"], dtype=np.float64)
    if rho.ndim == 0:
        return _f(_h(q) ** float(rho))
    q = np.broadcast_to(q, rho.shape + (4,))
    return np.array([_f(_h(qi) ** float(ri)) for qi, ri in zip(q.reshape(-1, 4), rho.reshape(-1))]).reshape(q.shape)


def slerp(case):
    import quaternion as npq

    r1 = npq.from_float_array(np.asarray(case.inputs["r1"], dtype=np.float64))
    r2 = npq.from_float_array(same_hemisphere_as(case.inputs["r1"], case.inputs["r2"]))
    tau = np.asarray(case.inputs["tau"], dtype=np.float64)
    out = np.array([npq.as_float_array(npq.slerp_evaluate(r1, r2, float(t))) for t in tau.reshape(-1)])
    return out.reshape(tau.shape + (4,))


def qlb(case):
    """Σ wᵢ rᵢ in numpy-quaternion arithmetic (keys aligned to the heaviest), normalised."""
    import quaternion as npq

    R = np.asarray(case.inputs["rotations"], dtype=np.float64)
    w = np.asarray(case.inputs["weights"], dtype=np.float64)
    pivot = R[np.argmax(w)]
    R = np.where((R @ pivot < 0)[:, None], -R, R)
    total = np.sum(w * npq.from_float_array(R))
    return npq.as_float_array(total / np.abs(total))
