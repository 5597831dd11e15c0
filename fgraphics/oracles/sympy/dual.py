"""sympy oracles for §3.4.1: dual numbers with ε as a symbol and ε² = 0 imposed by truncation."""

from __future__ import annotations

import numpy as np


def _truncate(expr, eps):
    """(coefficient of ε⁰, coefficient of ε¹) of a polynomial/series in ε."""
    import sympy as sp

    poly = sp.expand(expr)
    return poly.coeff(eps, 0), poly.coeff(eps, 1)


def multiply(case):
    import sympy as sp

    e = sp.Symbol("epsilon")
    d1, d2 = case.inputs["d1"], case.inputs["d2"]
    out = []
    for a1, b1, a2, b2 in zip(*(np.broadcast_arrays(d1.a, d1.b, d2.a, d2.b)[k].reshape(-1) for k in range(4))):
        real, dual = _truncate((sp.Float(a1, 30) + e * sp.Float(b1, 30)) * (sp.Float(a2, 30) + e * sp.Float(b2, 30)), e)
        out.append((float(real), float(dual)))
    shape = np.broadcast_shapes(d1.a.shape, d2.a.shape)
    return tuple(np.array([o[k] for o in out]).reshape(shape) for k in range(2))


def inverse(case):
    """The first two terms of the series of 1/(a + εb) in ε."""
    import sympy as sp

    e = sp.Symbol("epsilon")
    d = case.inputs["d"]
    out = []
    for a, b in zip(d.a.reshape(-1), d.b.reshape(-1)):
        if a == 0:
            raise ZeroDivisionError("1/(εb) has no series in ε")
        series = sp.series(1 / (sp.Float(a, 30) + e * sp.Float(b, 30)), e, 0, 2).removeO()
        real, dual = _truncate(series, e)
        out.append((float(real), float(dual)))
    return tuple(np.array([o[k] for o in out]).reshape(d.a.shape) for k in range(2))


def derivative(case):
    """f'(x) by symbolic differentiation of the case's sympy form of f."""
    import sympy as sp

    x = sp.Symbol("x", real=True)
    f = case.data(x)
    df = sp.diff(f, x)
    values = [complex(sp.N(df.subs(x, sp.Float(float(t), 30)), 20)) for t in np.asarray(case.inputs["x"]).reshape(-1)]
    out = np.array([v.real if abs(v.imag) < 1e-300 else np.nan for v in values])
    if not np.all(np.isfinite(out)):
        raise ZeroDivisionError("the derivative is not finite here")
    return out.reshape(np.shape(case.inputs["x"]))
