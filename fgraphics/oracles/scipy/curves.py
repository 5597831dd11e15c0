"""scipy oracle for §1.1: derivatives of a curve by adaptive finite differences (``scipy.differentiate``).

Independent of sympy's exact differentiation: γ⁽ʳ⁾ is the numerical derivative of the float64 curve γ⁽ʳ⁻¹⁾
given by the case (``case.data.curve.derivative(t, order)``), so each derivative order is checked on its own.
"""

from __future__ import annotations

import numpy as np


def curve_derivatives(case) -> tuple[np.ndarray, ...]:
    """(γ⁽ʳ⁾(t) for r in the case's ``orders``), each of shape t.shape + (n,)."""
    from scipy.differentiate import derivative

    curve, t = case.data.curve, np.asarray(case.data.t, dtype=np.float64)
    out = []
    for r in case.inputs["orders"]:
        columns = []
        for i in range(curve.dim):
            res = derivative(lambda x, i=i, r=r: curve.derivative(x, r - 1)[..., i], t,
                             tolerances=dict(rtol=1e-11, atol=1e-12), maxiter=20)
            if not np.all(res.success):
                raise ArithmeticError(f"scipy.differentiate did not converge for γ^({r})")
            columns.append(res.df)
        out.append(np.stack(columns, axis=-1))
    return tuple(out)
