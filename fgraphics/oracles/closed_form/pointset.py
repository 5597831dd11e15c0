"""The closed form of MLS on the unit sphere (§2.1.4): the nearest point of the sphere is r/‖r‖."""

from __future__ import annotations

import numpy as np


def mls_sphere(case):
    """The analytic projection onto the unit sphere the points were sampled from: r/‖r‖."""
    r = np.asarray(case.inputs["r"], dtype=np.float64)
    return r / np.linalg.norm(r, axis=-1, keepdims=True)
