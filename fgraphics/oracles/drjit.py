"""drjit oracles for §3.3: ``drjit.scalar.Quaternion4f64`` (stored **imaginary-first**: (x, y, z, w)).

drjit's ``exp`` and ``log`` return NaN at the identity (0/0 in û = **q**/‖**q**‖): the registry uses them away
from real quaternions only.
"""

from __future__ import annotations

import numpy as np


def _each(function, *arrays):
    from drjit.scalar import Quaternion4f64

    arrays = [np.asarray(a, dtype=np.float64) for a in arrays]
    lead = np.broadcast_shapes(*(a.shape[:-1] for a in arrays))
    flat = [np.broadcast_to(a, lead + (4,)).reshape(-1, 4) for a in arrays]
    rows = []
    for items in zip(*flat):
        r = function(*(Quaternion4f64(x[1], x[2], x[3], x[0]) for x in items))
        rows.append([r.w, r.x, r.y, r.z])
    return np.array(rows, dtype=np.float64).reshape(lead + (4,))


def multiply(case):
    return _each(lambda p, q: p * q, case.inputs["p"], case.inputs["q"])


def exp(case):
    import drjit as dr

    return _each(dr.exp, case.inputs["q"])


def log(case):
    import drjit as dr

    return _each(dr.log, case.inputs["q"])
