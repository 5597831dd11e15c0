"""sympy oracle for §1.1: every quantity recomputed from its *definition*, by differentiation.

Nothing here uses the reference's closed forms: T̂ = γ'/‖γ'‖ (Def 1.1.3), N̂ = T̂'/‖T̂'‖ (Def 1.1.4),
B̂ = T̂ × N̂ (Def 1.1.7), κ = ‖T̂'‖/s' (Def 1.1.6), τ = −B̂'·N̂/s' (Def 1.1.8), κₛ = φ'/s' with the tangential
angle φ = atan2(y', x'), the Frenet–Serret matrix as [F_i'·F_j], arc length by 30-digit quadrature. The case's
curve and its velocity γ' (sympy's exact derivative) are compiled once; T̂' and T̂'' are mpmath's numerical
derivatives of T̂ = γ'/‖γ'‖ itself (its Taylor coefficients at 30 significant digits: mpmath raises its working
precision for the difference quotients), N̂' and B̂' follow from them by the quotient and product rules, and φ'
and γ'' are numerical derivatives too; values are returned as float64 (differentiating T̂ and B̂ symbolically,
or nesting numerical derivatives of B̂, was many times slower).

A quantity that divides by ‖T̂'‖ is undefined (``ZeroDivisionError``) where ‖T̂'‖ ≤ :data:`ZERO_RTOL` · ‖γ''‖/s'
(‖T̂'‖ is at most ‖γ''‖/s'); the numerical derivative of a constant T̂ is zero to ~10⁻³⁰ of that.

A case's ``data`` has ``curve`` (with ``.sympy(t) -> sympy.Matrix``) and ``t`` (a float or an array of floats).
"""

from __future__ import annotations

import functools

import numpy as np

DIGITS = 30


ZERO_RTOL = 1e-20


#: compiled derivatives kept per curve: the registry's items share their random curves
_CACHE = 512


def _setup(case):
    import sympy as sp

    t = sp.Symbol("t", real=True)
    return sp, t, _curve(case.data.curve)


@functools.lru_cache(maxsize=_CACHE)
def _curve(curve):
    import sympy as sp

    return sp.ImmutableMatrix(curve.sympy(sp.Symbol("t", real=True)))


@functools.lru_cache(maxsize=_CACHE)
def _jet(g, t):
    """mpmath callables of γ and γ' (sympy's exact derivative), each returning a list of components. The exact
    rational coefficients are rounded to DIGITS + 10 digits first: differentiating and compiling expressions of
    long rationals was 12× slower, for digits that 30-digit evaluation drops anyway."""
    import sympy as sp

    g = g.evalf(DIGITS + 10)
    return sp.lambdify(t, list(g), modules="mpmath"), sp.lambdify(t, list(g.diff(t)), modules="mpmath")


@functools.lru_cache(maxsize=_CACHE)
def _speed_function(g, t):
    """‖γ'‖ as an mpmath callable, for the quadratures (coefficients rounded as in :func:`_jet`)."""
    import sympy as sp

    d1 = g.evalf(DIGITS + 10).diff(t)
    return sp.lambdify(t, sp.sqrt(d1.dot(d1)), modules="mpmath")


def _norm(v):
    import mpmath

    return mpmath.sqrt(mpmath.fsum(c * c for c in v))


def _d(f, x, n: int) -> list:
    """d/dt of the n components of f at x, by mpmath's numerical differentiation."""
    import mpmath

    return [mpmath.diff(lambda y, k=k: f(y)[k], x) for k in range(n)]


class _Frame:
    """The moving frame of one curve from its definitions, as functions of t (mpmath numbers)."""

    def __init__(self, g, t):
        self.position, self.velocity = _jet(g, t)
        self.n = g.shape[0]

    def acceleration(self, x):
        return _d(self.velocity, x, self.n)

    def speed(self, x):
        return _norm(self.velocity(x))

    def T(self, x):
        v = self.velocity(x)
        s = _norm(v)
        if s == 0:
            raise ZeroDivisionError("the speed ‖γ'‖ = 0: undefined here")
        return [c / s for c in v]

    def _taylor(self, x):
        """(T̂, T̂', T̂'') at x from mpmath's Taylor coefficients of each component of T̂ (one stencil for both
        derivatives), kept for the last x."""
        import mpmath

        if getattr(self, "_at", None) != x:
            columns = [mpmath.taylor(lambda y, k=k: self.T(y)[k], x, 2) for k in range(self.n)]
            self._at, self._jet = x, [[c[0] for c in columns], [c[1] for c in columns],
                                      [2 * c[2] for c in columns]]
        return self._jet

    def dT(self, x):
        return self._taylor(x)[1]

    def dT_norm(self, x, *, check: bool = True):
        norm = _norm(self.dT(x))
        if check and norm <= ZERO_RTOL * _norm(self.acceleration(x)) / self.speed(x):
            raise ZeroDivisionError("‖T̂'‖ = 0: undefined here")
        return norm

    def N(self, x):
        dT = self.dT(x)
        norm = self.dT_norm(x)
        return [c / norm for c in dT]

    def dN(self, x):
        """N̂' = (T̂'' − N̂ (N̂·T̂''))/‖T̂'‖: the derivative of N̂ = T̂'/‖T̂'‖ by the quotient rule."""
        import mpmath

        d2T, N, norm = self._taylor(x)[2], self.N(x), self.dT_norm(x)
        along = mpmath.fsum(a * b for a, b in zip(N, d2T))
        return [(a - b * along) / norm for a, b in zip(d2T, N)]

    def B(self, x):
        return _cross(self.T(x), self.N(x))

    def dB(self, x):
        """B̂' = T̂' × N̂ + T̂ × N̂' (the product rule on B̂ = T̂ × N̂)."""
        return [a + b for a, b in zip(_cross(self.dT(x), self.N(x)), _cross(self.T(x), self.dN(x)))]


def _cross(a, b):
    (a1, a2, a3), (b1, b2, b3) = a, b
    return [a2 * b3 - a3 * b2, a3 * b1 - a1 * b3, a1 * b2 - a2 * b1]


def _values(case, quantity) -> np.ndarray:
    """quantity(frame, t) (an mpmath number or list) at each of the case's t, to ``DIGITS`` digits, as float64."""
    import mpmath

    sp, t, g = _setup(case)
    frame = _Frame(g, t)
    t_arr = np.asarray(case.data.t, dtype=np.float64)
    with mpmath.workdps(DIGITS):
        rows = [quantity(frame, mpmath.mpf(float(x))) for x in t_arr.reshape(-1)]
        out = np.array([[float(mpmath.re(c)) for c in r] if isinstance(r, list) else float(mpmath.re(r))
                        for r in rows], dtype=np.float64)
    return out.reshape(t_arr.shape + out.shape[1:])


def speed(case):
    return _values(case, lambda f, x: f.speed(x))


def unit_tangent(case):
    return _values(case, lambda f, x: f.T(x))


def unit_normal(case):
    return _values(case, lambda f, x: f.N(x))


def binormal(case):
    return _values(case, lambda f, x: f.B(x))


def _kappa(f, x):
    """κ = ‖T̂'‖/s' (0 on a straight stretch: only the speed must not vanish)."""
    f.T(x)
    return f.dT_norm(x, check=False) / f.speed(x)


def curvature(case):
    return _values(case, _kappa)


def signed_curvature(case):
    """κₛ = φ'/s' with φ = atan2(y', x') the tangential angle (φ' by numerical differentiation)."""
    import mpmath

    def kappa_s(f, x):
        s = f.speed(x)
        if s == 0:
            raise ZeroDivisionError("the speed ‖γ'‖ = 0: undefined here")
        return mpmath.diff(lambda y: mpmath.atan2(f.velocity(y)[1], f.velocity(y)[0]), x) / s

    return _values(case, kappa_s)


def _tau(f, x):
    """τ = −B̂'·N̂/s'."""
    import mpmath

    dB = f.dB(x)
    return -mpmath.fsum(a * b for a, b in zip(dB, f.N(x))) / f.speed(x)


def torsion(case):
    return _values(case, _tau)


def frenet_frame(case):
    """(T̂, N̂, B̂, κ, τ, s') in the order of :class:`fgraphics.curves.FrenetFrame`."""
    parts = _values(case, lambda f, x: [*f.T(x), *f.N(x), *f.B(x), f.dT_norm(x) / f.speed(x), _tau(f, x),
                                        f.speed(x)])
    return parts[..., 0:3], parts[..., 3:6], parts[..., 6:9], parts[..., 9], parts[..., 10], parts[..., 11]


def frenet_serret_matrix(case):
    """A with A_ij = F_i'·F_j for F = (T̂, N̂, B̂): d/dt F = A F holds for any orthonormal moving frame."""
    import mpmath

    def matrix(f, x):
        values = [f.T(x), f.N(x), f.B(x)]
        derivatives = [f.dT(x), f.dN(x), f.dB(x)]
        return [mpmath.fsum(a * b for a, b in zip(dFi, Fj)) for dFi in derivatives for Fj in values]

    A = _values(case, matrix)
    return A.reshape(A.shape[:-1] + (3, 3))


def osculating_circle(case):
    """(centre γ + N̂/κ, radius 1/κ, plane normal B̂ or None) from the definitions."""
    def circle(f, x):
        radius = f.speed(x) / f.dT_norm(x)
        centre = [p + radius * c for p, c in zip(f.position(x), f.N(x))]
        return centre + [radius] + (f.B(x) if f.n == 3 else [])

    parts = _values(case, circle)
    if parts.shape[-1] == 3:  # a plane curve: the centre (2) and the radius
        return parts[..., :2], parts[..., 2], None
    return parts[..., :3], parts[..., 3], parts[..., 4:7]


def arc_length(case):
    """∫ₐᵇ ‖γ'‖ dt by mpmath's tanh-sinh quadrature at ``DIGITS`` digits."""
    import mpmath

    sp, t, g = _setup(case)
    f = _speed_function(g, t)
    a, b = case.inputs["a"], case.inputs["b"]
    with mpmath.workdps(DIGITS):
        return float(mpmath.quad(f, [a, b]))


def parameter_at_arc_length(case):
    """t with ∫ₐᵗ ‖γ'‖ = s: Newton's method on the 30-digit quadrature (the derivative of s(t) is ‖γ'(t)‖)."""
    import mpmath

    sp, t, g = _setup(case)
    f = _speed_function(g, t)
    a, b = case.inputs["a"], case.inputs["b"]
    s_values = np.asarray(case.inputs["s"], dtype=np.float64)
    with mpmath.workdps(DIGITS):
        length = mpmath.quad(f, [a, b])
        flat = s_values.reshape(-1)
        out = [0.0] * len(flat)
        known_x, known_s = mpmath.mpf(a), mpmath.mpf(0)  # a point where ∫ₐˣ ‖γ'‖ is known: the last one solved
        for i in np.argsort(flat):  # in increasing s, each ∫ starts from the last solution, not from a
            s = flat[i]
            x = known_x + (b - a) * (s - known_s) / length
            s_x = known_s + mpmath.quad(f, [known_x, x])  # carried from iterate to iterate by the short ∫
            for _ in range(30):
                step = (s_x - s) / f(x)
                s_x += mpmath.quad(f, [x, x - step])
                x -= step
                if abs(step) < mpmath.mpf(10) ** (-DIGITS // 2):
                    break
            out[i] = float(x)
            known_x, known_s = x, s_x
    return np.array(out).reshape(s_values.shape)
