"""sympy oracle for §3.1.1: the blended homogeneous matrix Σ wᵢ Tᵢ in exact rational arithmetic."""

from __future__ import annotations

import numpy as np


def matrix_blend(case):
    """Σ wᵢ Tᵢ in exact rational arithmetic."""
    import sympy as sp

    w = np.asarray(case.inputs["weights"], dtype=np.float64)
    T = np.asarray(case.inputs["matrices"], dtype=np.float64)
    total = sum((sp.Rational(float(wi)) * sp.Matrix(Ti.tolist()).applyfunc(sp.Rational)
                 for wi, Ti in zip(w, T)), sp.zeros(4, 4))
    return np.array(total.evalf(30).tolist(), dtype=np.float64)
