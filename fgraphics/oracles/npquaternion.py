"""numpy-quaternion oracles for §3.3 (module ``quaternion``): scalar-first (w, x, y, z), general quaternions.

Its ``rotate_vectors(q, v)`` forms an *outer* product over the batch axes, so rotation uses q v q̄ directly.
"""

from __future__ import annotations

import numpy as np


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
    return _f(_h(case.inputs["q"]) ** float(case.inputs["rho"]))
