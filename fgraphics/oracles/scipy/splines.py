"""scipy oracles for §3.2 animation curves: ``BPoly`` (Bernstein basis), ``CubicHermiteSpline`` and ``Slerp``."""

from __future__ import annotations

import numpy as np


def bezier(case):
    from scipy.interpolate import BPoly

    P = np.asarray(case.inputs["control_points"], dtype=np.float64)
    return BPoly(P[:, None, :], [0.0, 1.0])(np.asarray(case.inputs["t"], dtype=np.float64))


def catmull_rom(case):
    """A cubic Hermite spline through the keys with the Catmull–Rom tangents (q_{i+1} − q_{i−1})/2."""
    from scipy.interpolate import CubicHermiteSpline

    Q = np.asarray(case.inputs["keys"], dtype=np.float64)
    tangents = np.gradient(Q, axis=0)  # central differences inside, one-sided at the ends
    spline = CubicHermiteSpline(np.arange(len(Q), dtype=np.float64), Q, tangents)
    return spline(np.asarray(case.inputs["u"], dtype=np.float64))


def keyframed_rotation(case):
    from scipy.spatial.transform import Rotation, Slerp

    times = np.asarray(case.inputs["times"], dtype=np.float64)
    R = Rotation.from_quat(np.asarray(case.inputs["rotations"], dtype=np.float64), scalar_first=True)
    q = Slerp(times, R)(np.asarray(case.inputs["t"], dtype=np.float64)).as_quat(scalar_first=True)
    return q


def same_sign_as(reference_fn):
    """Adapter: scipy returns rotations with either sign; pick the sign nearest the key before each time."""
    def adapted(case):
        q = reference_fn(case)
        times = np.asarray(case.inputs["times"], dtype=np.float64)
        t = np.asarray(case.inputs["t"], dtype=np.float64)
        R = np.asarray(case.inputs["rotations"], dtype=np.float64)
        i = np.clip(np.searchsorted(times, t, side="right") - 1, 0, len(times) - 2)
        return np.where((np.sum(q * R[i], -1) < 0)[..., None], -q, q)

    return adapted
