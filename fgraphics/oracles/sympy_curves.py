"""sympy oracle for §1.1: every quantity recomputed from its *definition*, by exact differentiation.

Nothing here uses the reference's closed forms: T̂ = γ'/‖γ'‖ (Def 1.1.3), N̂ = T̂'/‖T̂'‖ (Def 1.1.4),
B̂ = T̂ × N̂ (Def 1.1.7), κ = ‖T̂'‖/s' (Def 1.1.6), τ = −B̂'·N̂/s' (Def 1.1.8), κₛ = φ'/s' with the tangential
angle φ = atan2(y', x'), the Frenet–Serret matrix as [F_i'·F_j], arc length by 30-digit quadrature. Values are
evaluated with mpmath at 30 significant digits and returned as float64; the frame's own derivatives B̂' and F_i'
are taken by mpmath's numerical differentiation of the exact expressions at 30 digits (symbolic B̂' and N̂' were
90% of the time), and the symbolic frames are kept per curve, which the items share.

A case's ``data`` has ``curve`` (with ``.sympy(t) -> sympy.Matrix``) and ``t`` (a float or an array of floats).
"""

from __future__ import annotations

import functools

import numpy as np

DIGITS = 30
#: symbolic frames and compiled expressions kept per curve: the registry's items share their random curves, so
#: T̂′ and B̂′ of a curve are derived once per process, not once per item (def-1.1.8 took 37 s of sympy)
_CACHE = 512


def _setup(case):
    import sympy as sp

    t = sp.Symbol("t", real=True)
    return sp, t, _curve(case.data.curve)


@functools.lru_cache(maxsize=_CACHE)
def _curve(curve):
    import sympy as sp

    return sp.ImmutableMatrix(curve.sympy(sp.Symbol("t", real=True)))


@functools.lru_cache(maxsize=4 * _CACHE)
def _compiled(t, expr):
    import sympy as sp

    items = list(expr) if isinstance(expr, sp.MatrixBase) else [expr]
    return sp.lambdify(t, items, modules="mpmath", cse=True)


def _evaluate(t, expr, t_values) -> np.ndarray:
    """expr (scalar or Matrix) at each t, to ``DIGITS`` digits, as float64 of shape t.shape (+ vector shape)."""
    import mpmath
    import sympy as sp

    f = _compiled(t, sp.ImmutableMatrix(expr) if isinstance(expr, sp.MatrixBase) else expr)
    t_arr = np.asarray(t_values, dtype=np.float64)
    with mpmath.workdps(DIGITS):
        rows = [[float(mpmath.re(x)) for x in f(mpmath.mpf(float(tv)))] for tv in t_arr.reshape(-1)]
    out = np.array(rows, dtype=np.float64)
    out = out if isinstance(expr, sp.MatrixBase) else out[:, 0]
    return out.reshape(t_arr.shape + out.shape[1:])


def _require_nonzero(t, expr, t_values, what: str) -> None:
    """Raise ZeroDivisionError where ``expr`` vanishes: the quantity being defined divides by it."""
    if np.any(_evaluate(t, expr, t_values) == 0):
        raise ZeroDivisionError(f"{what} = 0: undefined here")


def _evaluate_derivative(t, expr, t_values) -> np.ndarray:
    """d expr/dt at each t, by mpmath's numerical differentiation of the exact expression at ``DIGITS`` digits
    (it raises the working precision itself): B̂′ and N̂′ symbolically were 90% of §1.1's sympy time."""
    import mpmath
    import sympy as sp

    items = list(expr) if isinstance(expr, sp.MatrixBase) else [expr]
    f = _compiled(t, sp.ImmutableMatrix(items))
    t_arr = np.asarray(t_values, dtype=np.float64)
    with mpmath.workdps(DIGITS):
        rows = [[float(mpmath.re(mpmath.diff(lambda x, k=k: f(x)[k], mpmath.mpf(float(tv)))))
                 for k in range(len(items))] for tv in t_arr.reshape(-1)]
    out = np.array(rows, dtype=np.float64)
    return out.reshape(t_arr.shape + out.shape[1:])


@functools.lru_cache(maxsize=_CACHE)
def _frame_expressions(g, t):
    import sympy as sp

    d1 = g.diff(t)
    s_prime = sp.sqrt(d1.dot(d1))
    T = d1 / s_prime
    dT = T.diff(t)
    return d1, s_prime, T, dT, sp.sqrt(dT.dot(dT))


def _frame(sp, t, g, t_values, *, normal: bool):
    """γ', s', T̂, T̂', ‖T̂'‖; checks s' ≠ 0, and ‖T̂'‖ ≠ 0 when the normal is needed."""
    d1, s_prime, T, dT, dT_norm = _frame_expressions(g, t)
    _require_nonzero(t, s_prime, t_values, "the speed ‖γ'‖")
    if normal:
        _require_nonzero(t, dT_norm, t_values, "‖T̂'‖")
    return d1, s_prime, T, dT, dT_norm


def speed(case):
    sp, t, g = _setup(case)
    d1 = g.diff(t)
    return _evaluate(t, sp.sqrt(d1.dot(d1)), case.data.t)


def unit_tangent(case):
    sp, t, g = _setup(case)
    _d1, _s, T, _dT, _n = _frame(sp, t, g, case.data.t, normal=False)
    return _evaluate(t, T, case.data.t)


def unit_normal(case):
    sp, t, g = _setup(case)
    _d1, _s, _T, dT, dT_norm = _frame(sp, t, g, case.data.t, normal=True)
    return _evaluate(t, dT / dT_norm, case.data.t)


def binormal(case):
    sp, t, g = _setup(case)
    _d1, _s, T, dT, dT_norm = _frame(sp, t, g, case.data.t, normal=True)
    return _evaluate(t, T.cross(dT / dT_norm), case.data.t)


def curvature(case):
    sp, t, g = _setup(case)
    _d1, s_prime, _T, _dT, dT_norm = _frame(sp, t, g, case.data.t, normal=False)
    return _evaluate(t, dT_norm / s_prime, case.data.t)


def signed_curvature(case):
    sp, t, g = _setup(case)
    d1 = g.diff(t)
    _require_nonzero(t, sp.sqrt(d1.dot(d1)), case.data.t, "the speed ‖γ'‖")
    phi = sp.atan2(d1[1], d1[0])
    return _evaluate(t, phi.diff(t) / sp.sqrt(d1.dot(d1)), case.data.t)


@functools.lru_cache(maxsize=_CACHE)
def _frenet_expressions(g, t):
    _d1, s_prime, T, dT, dT_norm = _frame_expressions(g, t)
    N = dT / dT_norm
    return s_prime, T, N, T.cross(N), dT_norm / s_prime


def _frenet(sp, t, g, t_values):
    """(s', T̂, N̂, B̂, κ, τ) with τ = −B̂′·N̂/s' (B̂′ by :func:`_evaluate_derivative`); s'… κ stay symbolic."""
    _frame(sp, t, g, t_values, normal=True)
    s_prime, T, N, B, kappa = _frenet_expressions(g, t)
    dB = _evaluate_derivative(t, B, t_values)
    tau = -np.sum(dB * _evaluate(t, N, t_values), axis=-1) / _evaluate(t, s_prime, t_values)
    return s_prime, T, N, B, kappa, tau


def torsion(case):
    sp, t, g = _setup(case)
    return _frenet(sp, t, g, case.data.t)[5]


def frenet_frame(case):
    """(T̂, N̂, B̂, κ, τ, s') in the order of :class:`fgraphics.curves.FrenetFrame`."""
    sp, t, g = _setup(case)
    s_prime, T, N, B, kappa, tau = _frenet(sp, t, g, case.data.t)
    return tuple(_evaluate(t, x, case.data.t) for x in (T, N, B, kappa)) + (tau, _evaluate(t, s_prime, case.data.t))


def frenet_serret_matrix(case):
    """A with A_ij = F_i'·F_j for F = (T̂, N̂, B̂): d/dt F = A F holds for any orthonormal moving frame."""
    sp, t, g = _setup(case)
    _frame(sp, t, g, case.data.t, normal=True)
    F = _frenet_expressions(g, t)[1:4]
    values = [_evaluate(t, f, case.data.t) for f in F]
    derivatives = [_evaluate_derivative(t, f, case.data.t) for f in F]
    A = np.stack([np.stack([np.sum(dFi * Fj, axis=-1) for Fj in values], -1) for dFi in derivatives], -2)
    return A


def osculating_circle(case):
    """(centre γ + N̂/κ, radius 1/κ, plane normal B̂ or None) from the definitions."""
    sp, t, g = _setup(case)
    _d1, s_prime, T, dT, dT_norm = _frame(sp, t, g, case.data.t, normal=True)
    N = dT / dT_norm
    radius = s_prime / dT_norm
    normal = _evaluate(t, T.cross(N), case.data.t) if g.shape[0] == 3 else None
    return _evaluate(t, g + radius * N, case.data.t), _evaluate(t, radius, case.data.t), normal


def arc_length(case):
    """∫ₐᵇ ‖γ'‖ dt by mpmath's tanh-sinh quadrature at ``DIGITS`` digits."""
    import mpmath

    sp, t, g = _setup(case)
    d1 = g.diff(t)
    f = sp.lambdify(t, sp.sqrt(d1.dot(d1)), modules="mpmath")
    a, b = case.inputs["a"], case.inputs["b"]
    with mpmath.workdps(DIGITS):
        return float(mpmath.quad(f, [a, b]))


def parameter_at_arc_length(case):
    """t with ∫ₐᵗ ‖γ'‖ = s: Newton's method on the 30-digit quadrature (the derivative of s(t) is ‖γ'(t)‖)."""
    import mpmath

    sp, t, g = _setup(case)
    d1 = g.diff(t)
    f = sp.lambdify(t, sp.sqrt(d1.dot(d1)), modules="mpmath")
    a, b = case.inputs["a"], case.inputs["b"]
    s_values = np.asarray(case.inputs["s"], dtype=np.float64)
    out = []
    with mpmath.workdps(DIGITS):
        length = mpmath.quad(f, [a, b])
        for s in s_values.reshape(-1):
            x = a + (b - a) * s / length
            for _ in range(30):
                step = (mpmath.quad(f, [a, x]) - s) / f(x)
                x -= step
                if abs(step) < mpmath.mpf(10) ** (-DIGITS // 2):
                    break
            out.append(float(x))
    return np.array(out).reshape(s_values.shape)
