"""Exact answers for curves given as formulas (needs the ``exact`` extra: sympy).

A curve is given as a sympy expression (a Matrix or a sequence of components in one parameter) or as a Python
callable that works on a sympy symbol (``lambda t: (sp.cos(t), sp.sin(t), t)``). It is differentiated exactly;
:meth:`SymbolicCurve.at` evaluates the §1.1 quantities at a parameter value exactly (simplified sympy numbers)
and :meth:`SymbolicCurve.derivatives` feeds the float64 reference in :mod:`fgraphics.curves`.

The exact formulas are the reference's closed forms written for sympy (Notes: §1.1.3): s' = ‖γ'‖, T̂ = γ'/s',
κ = ‖γ'' − (γ''·T̂)T̂‖/s'², N̂ = (γ'' − (γ''·T̂)T̂)/‖·‖, B̂ = γ' × γ''/‖γ' × γ''‖, τ = (γ' × γ'')·γ'''/‖γ' × γ''‖²,
κₛ = (x'y'' − y'x'')/s'³ for plane curves (positive counter-clockwise).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

__all__ = ["SymbolicCurve", "CurveAnswer", "curve_derivatives", "SymbolicSurface", "SurfaceAnswer"]

def _sympy():
    try:
        import sympy
    except ImportError:
        raise ImportError("exact answers need sympy: pip install 'fgraphics[exact]'") from None
    return sympy


@dataclass(frozen=True)
class CurveAnswer:
    """The §1.1 quantities at one parameter value: ``exact`` (sympy) and :meth:`numeric` (floats).

    Entries that do not exist there (T̂ at zero speed; N̂, B̂, τ at zero curvature; B̂ and τ outside ℝ³; κₛ outside
    ℝ²) are absent, and ``undefined`` says why.
    """

    t: Any
    exact: dict[str, Any]
    undefined: dict[str, str]

    def numeric(self) -> dict[str, float | np.ndarray]:
        out = {}
        for name, value in self.exact.items():
            if hasattr(value, "shape"):
                out[name] = np.array([float(x) for x in value], dtype=np.float64)
            else:
                out[name] = float(value)
        return out


class SymbolicCurve:
    """γ(t) known exactly.

    Notes: Definition 1.1.1 (a parameterised curve γ : D → ℝⁿ), differentiated exactly for §1.1.

    Parameters
    ----------
    gamma : sympy Matrix, sequence of sympy expressions, or callable
        The components of γ(t); a callable is called once with a real sympy symbol.
    t : sympy Symbol, optional
        The parameter; found automatically when the expression has exactly one free symbol.

    Examples
    --------
    >>> import sympy as sp
    >>> t = sp.Symbol("t", real=True)
    >>> helix = SymbolicCurve([2 * sp.cos(t), 2 * sp.sin(t), t], t)
    >>> a = helix.at(0)
    >>> a.exact["kappa"], a.exact["tau"]
    (2/5, 1/5)
    """

    def __init__(self, gamma, t=None):
        sp = _sympy()
        if callable(gamma) and not isinstance(gamma, sp.Basic):
            t = t if t is not None else sp.Symbol("t", real=True)
            try:
                gamma = gamma(t)
            except TypeError as exc:
                raise ValueError(
                    f"gamma: the callable could not be evaluated on a sympy symbol ({exc}); write it with sympy "
                    "functions (sp.cos, sp.exp, ...) or pass derivative arrays to fgraphics.curves"
                ) from None
        try:
            components = sp.Matrix(list(gamma)) if not isinstance(gamma, sp.MatrixBase) else gamma.reshape(
                len(gamma), 1)
        except (TypeError, ValueError) as exc:
            raise ValueError(f"gamma: expected the components of γ(t), got {gamma!r} ({exc})") from None
        if components.shape[0] < 2:
            raise ValueError(f"gamma: expected at least 2 components, got {components.shape[0]}")
        free = components.free_symbols
        if t is None:
            if len(free) != 1:
                raise ValueError(f"t: the parameter is ambiguous (free symbols {sorted(map(str, free))}); pass t=")
            (t,) = free
        elif not free <= {t}:
            raise ValueError(f"gamma: free symbols other than {t}: {sorted(map(str, free - {t}))}")
        self.t = t
        self.gamma = components
        self._derivatives = [components]

    @property
    def dim(self) -> int:
        return self.gamma.shape[0]

    def derivative(self, order: int):
        """γ⁽ʳ⁾(t) as a sympy column Matrix."""
        if not isinstance(order, (int, np.integer)) or order < 0:
            raise ValueError(f"order: expected a non-negative integer, got {order!r}")
        while len(self._derivatives) <= order:
            self._derivatives.append(self._derivatives[-1].diff(self.t))
        return self._derivatives[order]

    def derivatives(self, t_values, orders=(1, 2, 3)) -> tuple[np.ndarray, ...]:
        """Float64 arrays γ⁽ʳ⁾(t) of shape t.shape + (n,), for the reference functions of :mod:`fgraphics.curves`."""
        sp = _sympy()
        t_arr = np.asarray(t_values, dtype=np.float64)
        out = []
        for r in orders:
            f = sp.lambdify(self.t, list(self.derivative(r)), modules="numpy")
            columns = [np.broadcast_to(np.asarray(c, dtype=np.float64), t_arr.shape) for c in f(t_arr)]
            out.append(np.stack(columns, axis=-1))
        return tuple(out)

    def at(self, t0) -> CurveAnswer:
        """Every §1.1 quantity at t = t0, exactly (``t0`` may be a sympy number such as ``sp.pi / 3``)."""
        sp = _sympy()
        t0 = sp.nsimplify(t0) if not isinstance(t0, sp.Basic) else t0
        d1, d2, d3 = (sp.simplify(self.derivative(r).subs(self.t, t0)) for r in (1, 2, 3))
        exact: dict[str, Any] = {"gamma": sp.simplify(self.gamma.subs(self.t, t0))}
        undefined: dict[str, str] = {}
        s_prime = sp.sqrt(sp.simplify(d1.dot(d1)))
        exact["speed"] = sp.simplify(s_prime)
        if exact["speed"] == 0:
            for name in ("T", "N", "kappa") + (("B", "tau") if self.dim == 3 else ("kappa_s",) if self.dim == 2 else ()):
                undefined[name] = "zero speed: γ'(t) = 0"
            return CurveAnswer(t0, exact, undefined)
        T = d1 / s_prime
        exact["T"] = sp.simplify(T)
        perp = d2 - d2.dot(T) * T
        perp_norm = sp.sqrt(sp.simplify(perp.dot(perp)))
        exact["kappa"] = sp.simplify(perp_norm / s_prime**2)
        if self.dim == 2:
            exact["kappa_s"] = sp.simplify((d1[0] * d2[1] - d1[1] * d2[0]) / s_prime**3)
        if sp.simplify(perp_norm) == 0:
            undefined["N"] = "zero curvature: γ'' is parallel to γ'"
        else:
            exact["N"] = sp.simplify(perp / perp_norm)
            if self.dim == 3:
                c = d1.cross(d2)
                exact["B"] = sp.simplify(c / sp.sqrt(c.dot(c)))
                exact["tau"] = sp.simplify(c.dot(d3) / c.dot(c))
        if self.dim != 3:
            undefined["B"] = undefined["tau"] = f"the binormal and torsion are defined for space curves (n = {self.dim})"
        elif "N" not in exact:
            undefined["B"] = undefined["tau"] = undefined["N"]
        return CurveAnswer(t0, exact, undefined)

    def arc_length(self, a, b):
        """∫ₐᵇ ‖γ'‖ dt: exact when sympy finds the integral, else a 30-digit number (sympy ``Float``)."""
        sp = _sympy()
        a, b = (sp.nsimplify(x) if not isinstance(x, sp.Basic) else x for x in (a, b))
        d1 = self.derivative(1)
        integrand = sp.sqrt(sp.simplify(d1.dot(d1)))
        result = sp.integrate(integrand, (self.t, a, b))
        if result.has(sp.Integral):
            return sp.Integral(integrand, (self.t, a, b)).evalf(30)
        return sp.simplify(result)


def curve_derivatives(gamma, t_values, orders=(1, 2, 3), t=None) -> tuple[np.ndarray, ...]:
    """γ⁽ʳ⁾(t) for each r in ``orders`` as float64 arrays, from a curve given exactly.

    Notes: Definition 1.1.1 (γ ∈ Cʳ: the curve and its derivatives), differentiated exactly by sympy.
    Shorthand for ``SymbolicCurve(gamma, t).derivatives(t_values, orders)``.

    Examples
    --------
    >>> import sympy as sp
    >>> u = sp.Symbol("u", real=True)
    >>> [d.tolist() for d in curve_derivatives([u, u**2, u**3], 2.0, orders=(1, 2))]
    [[1.0, 4.0, 12.0], [0.0, 2.0, 12.0]]
    """
    return SymbolicCurve(gamma, t).derivatives(t_values, orders)



@dataclass(frozen=True)
class SurfaceAnswer:
    """The §1.2–§1.4 quantities at one (u, v), exactly (``exact``, sympy) and as floats (:meth:`numeric`).

    Keys: ``psi``, ``N`` (Gauss map), ``E F G`` (first form), ``e f g`` (second form, N̂·ψ_ij), ``K``, ``H``,
    ``kappa1``, ``kappa2`` (κ1 ≥ κ2, real: H ± √(H² − K)). At a singular point only ``psi`` is given.
    """

    u: Any
    v: Any
    exact: dict[str, Any]
    undefined: dict[str, str]

    def numeric(self) -> dict[str, float | np.ndarray]:
        return CurveAnswer(self.u, self.exact, self.undefined).numeric()


class SymbolicSurface:
    """ψ(u, v) known exactly.

    Notes: Definition 1.2.5 and §1.3–§1.4 (a parameterised surface, differentiated exactly).

    Parameters
    ----------
    psi : sympy Matrix, sequence of three expressions, or callable of two sympy symbols
    u, v : sympy Symbols, optional (made when ``psi`` is a callable; found when it has exactly two free symbols)

    Examples
    --------
    >>> import sympy as sp
    >>> u, v = sp.symbols("u v", real=True)
    >>> paraboloid = SymbolicSurface([u, v, u**2 + v**2], u, v)
    >>> a = paraboloid.at(0, 0)
    >>> a.exact["K"], a.exact["H"]
    (4, 2)
    """

    def __init__(self, psi, u=None, v=None):
        sp = _sympy()
        if callable(psi) and not isinstance(psi, sp.Basic):
            u = u if u is not None else sp.Symbol("u", real=True)
            v = v if v is not None else sp.Symbol("v", real=True)
            try:
                psi = psi(u, v)
            except TypeError as exc:
                raise ValueError(f"psi: the callable could not be evaluated on sympy symbols ({exc}); write it with "
                                 "sympy functions") from None
        try:
            components = sp.Matrix(list(psi))
        except (TypeError, ValueError) as exc:
            raise ValueError(f"psi: expected the three components of ψ(u, v), got {psi!r} ({exc})") from None
        if components.shape != (3, 1):
            raise ValueError(f"psi: expected 3 components, got {components.shape[0]}")
        free = components.free_symbols
        if u is None or v is None:
            if len(free) != 2:
                raise ValueError(f"u, v: the parameters are ambiguous (free symbols {sorted(map(str, free))}); pass "
                                 "u= and v=")
            u, v = sorted(free, key=str)
        elif not free <= {u, v}:
            raise ValueError(f"psi: free symbols other than {u}, {v}: {sorted(map(str, free - {u, v}))}")
        self.u, self.v, self.psi = u, v, components

    def derivative(self, order_u: int, order_v: int):
        """∂^(i+j) ψ / ∂uⁱ ∂vʲ as a sympy column Matrix."""
        out = self.psi
        for _ in range(order_u):
            out = out.diff(self.u)
        for _ in range(order_v):
            out = out.diff(self.v)
        return out

    def numeric(self):
        """A :class:`fgraphics.surfaces.ParametricSurface` of float64 callables (lambdified exact derivatives)."""
        sp = _sympy()
        from .surfaces import ParametricSurface

        def compiled(i, j):
            f = sp.lambdify((self.u, self.v), list(self.derivative(i, j)), modules="numpy")

            def evaluate(u, v):
                u, v = np.broadcast_arrays(np.asarray(u, dtype=np.float64), np.asarray(v, dtype=np.float64))
                return np.stack([np.broadcast_to(np.asarray(c, dtype=np.float64), u.shape) for c in f(u, v)], -1)

            return evaluate

        return ParametricSurface(*(compiled(i, j) for i, j in ((0, 0), (1, 0), (0, 1), (2, 0), (1, 1), (0, 2))))

    def at(self, u0, v0) -> SurfaceAnswer:
        """Every §1.2–§1.4 quantity at (u0, v0), exactly (sympy numbers such as ``sp.pi / 4`` are kept exact)."""
        sp = _sympy()
        u0, v0 = (sp.nsimplify(x) if not isinstance(x, sp.Basic) else x for x in (u0, v0))
        at = {self.u: u0, self.v: v0}
        pu, pv, puu, puv, pvv = (sp.simplify(self.derivative(i, j).subs(at))
                                 for i, j in ((1, 0), (0, 1), (2, 0), (1, 1), (0, 2)))
        exact: dict[str, Any] = {"psi": sp.simplify(self.psi.subs(at))}
        n = pu.cross(pv)
        n2 = sp.simplify(n.dot(n))
        if n2 == 0:
            reason = "singular parameterisation: ψ_u × ψ_v = 0"
            return SurfaceAnswer(u0, v0, exact, {k: reason for k in ("N", "E", "F", "G", "e", "f", "g", "K", "H",
                                                                       "kappa1", "kappa2")})
        N = n / sp.sqrt(n2)
        E, F, G = (sp.simplify(x) for x in (pu.dot(pu), pu.dot(pv), pv.dot(pv)))
        e, f, g = (sp.simplify(N.dot(x)) for x in (puu, puv, pvv))
        K = sp.simplify((e * g - f**2) / (E * G - F**2))
        H = sp.simplify((e * G - 2 * f * F + g * E) / (2 * (E * G - F**2)))
        root = sp.sqrt(sp.factor(sp.simplify(H**2 - K)))  # factored, a perfect square leaves the root
        exact.update(N=sp.simplify(N), E=E, F=F, G=G, e=e, f=f, g=g, K=K, H=H,
                     kappa1=sp.simplify(H + root), kappa2=sp.simplify(H - root))
        return SurfaceAnswer(u0, v0, exact, {})
