"""Dual numbers a + εb with ε² = 0: arithmetic, inverse and smooth functions — forward-mode derivatives (§3.4.1).

A :class:`Dual` holds two broadcastable float64 arrays ``a`` (real part) and ``b`` (dual part). Smooth functions
lift by the notes' Taylor argument, f(a + εb) = f(a) + ε b f'(a), so ``f(Dual(x, 1)).b`` is f'(x) exactly (no
step size): :func:`derivative`.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Callable

import numpy as np

from . import _validate as v

__all__ = ["Dual", "multiply", "inverse", "sin", "cos", "tan", "exp", "log", "sqrt", "power", "derivative"]


@dataclass(frozen=True)
class Dual:
    """The dual number a + εb, elementwise over arrays.

    Notes: Definition 3.4.1 (ε² = 0; addition and product componentwise as printed there).

    Examples
    --------
    >>> (Dual(2.0, 1.0) * Dual(3.0, 4.0)).parts()  # 6 + ε(2·4 + 1·3)
    (6.0, 11.0)
    """

    a: np.ndarray
    b: np.ndarray

    def __init__(self, a, b=0.0):
        a = v.finite_array(a, "a")
        b = v.finite_array(b, "b")
        a, b = np.broadcast_arrays(a, b)
        object.__setattr__(self, "a", a)
        object.__setattr__(self, "b", b)

    def parts(self):
        """(a, b) as Python floats for scalars, arrays otherwise."""
        to = (lambda x: float(x)) if self.a.ndim == 0 else (lambda x: x)
        return to(self.a), to(self.b)

    @staticmethod
    def lift(x) -> "Dual":
        return x if isinstance(x, Dual) else Dual(x, 0.0)

    def __add__(self, other):
        o = Dual.lift(other)
        return Dual(self.a + o.a, self.b + o.b)

    __radd__ = __add__

    def __neg__(self):
        return Dual(-self.a, -self.b)

    def __sub__(self, other):
        return self + (-Dual.lift(other))

    def __rsub__(self, other):
        return Dual.lift(other) - self

    def __mul__(self, other):
        return multiply(self, Dual.lift(other))

    __rmul__ = __mul__

    def __truediv__(self, other):
        return multiply(self, inverse(Dual.lift(other)))

    def __rtruediv__(self, other):
        return multiply(Dual.lift(other), inverse(self))

    def __pow__(self, rho):
        return power(self, rho)


def multiply(d1: Dual, d2: Dual) -> Dual:
    """(a₁ + εb₁)(a₂ + εb₂) = a₁a₂ + ε(a₁b₂ + b₁a₂), since ε² = 0.

    Notes: Definition 3.4.1.

    Parameters
    ----------
    d1, d2 : Dual
        Dual numbers, broadcast against each other.

    Returns
    -------
    Dual

    Examples
    --------
    >>> d = multiply(Dual(2.0, 1.0), Dual(3.0, 4.0))  # (a + εb)(c + εd) = ac + ε(ad + bc)
    >>> float(d.a), float(d.b)
    (6.0, 11.0)
    """
    return Dual(d1.a * d2.a, d1.a * d2.b + d1.b * d2.a)


def _real_nonzero(d: Dual, what: str) -> None:
    v.nonzero_where(d.a != 0, f"{what}: a dual number εb with zero real part has no inverse")


def inverse(d: Dual) -> Dual:
    """(a + εb)⁻¹ = (1/a)(1 − ε b/a) for a ≠ 0 (``ValueError`` at a = 0: dual numbers are a ring, not a field).

    Notes: Definition 3.4.2.

    Parameters
    ----------
    d : Dual
        Dual numbers a + εb (arrays of one shape).

    Returns
    -------
    Dual
        d⁻¹.

    Examples
    --------
    >>> inverse(Dual(2.0, 1.0)).parts()
    (0.5, -0.25)
    """
    _real_nonzero(d, "d")
    return Dual(1.0 / d.a, -d.b / d.a**2)


def sin(d) -> Dual:
    """sin(a + εb) = sin a + ε b cos a.

    Notes: §3.4.1, f(a + εb) = f(a) + ε b f'(a) (the Taylor series stops at ε¹).

    Parameters
    ----------
    d : Dual
        Dual numbers a + εb (arrays of one shape).

    Returns
    -------
    Dual

    Examples
    --------
    >>> d = sin(Dual(0.0, 1.0))  # sin(0 + ε) = sin 0 + ε cos 0
    >>> float(d.a), float(d.b)
    (0.0, 1.0)
    """
    d = Dual.lift(d)
    return Dual(np.sin(d.a), d.b * np.cos(d.a))


def cos(d) -> Dual:
    """cos(a + εb) = cos a − ε b sin a.

    Notes: §3.4.1, f(a + εb) = f(a) + ε b f'(a).

    Parameters
    ----------
    d : Dual
        Dual numbers a + εb (arrays of one shape).

    Returns
    -------
    Dual

    Examples
    --------
    >>> d = cos(Dual(0.0, 1.0))  # cos(0 + ε) = cos 0 − ε sin 0
    >>> float(d.a), float(d.b) + 0.0
    (1.0, 0.0)
    """
    d = Dual.lift(d)
    return Dual(np.cos(d.a), -d.b * np.sin(d.a))


def exp(d) -> Dual:
    """e^(a + εb) = e^a (1 + εb).

    Notes: §3.4.1, f(a + εb) = f(a) + ε b f'(a).

    Parameters
    ----------
    d : Dual
        Dual numbers a + εb (arrays of one shape).

    Returns
    -------
    Dual

    Examples
    --------
    >>> d = exp(Dual(0.0, 2.0))  # e^(0 + 2ε) = 1 + 2ε
    >>> float(d.a), float(d.b)
    (1.0, 2.0)
    """
    d = Dual.lift(d)
    with np.errstate(over="ignore"):
        e = np.exp(d.a)
    v.nonzero_where(np.isfinite(e), "d: e^a overflows float64")
    return Dual(e, d.b * e)


def tan(d) -> Dual:
    """tan(a + εb) = tan a + ε b sec² a; ``ValueError`` where cos a = 0.

    Notes: §3.4.1, f(a + εb) = f(a) + ε b f'(a).

    Parameters
    ----------
    d : Dual
        Dual numbers a + εb (arrays of one shape).

    Returns
    -------
    Dual

    Examples
    --------
    >>> d = tan(Dual(0.0, 1.0))  # tan(0 + ε) = 0 + ε sec² 0
    >>> float(d.a), float(d.b)
    (0.0, 1.0)
    """
    d = Dual.lift(d)
    c = np.cos(d.a)
    v.nonzero_where(c != 0, "d: tan is not defined where cos a = 0")
    return Dual(np.tan(d.a), d.b / c**2)


def log(d) -> Dual:
    """ln(a + εb) = ln a + ε b/a for a > 0 (``ValueError`` otherwise).

    Notes: §3.4.1, f(a + εb) = f(a) + ε b f'(a).

    Parameters
    ----------
    d : Dual
        Dual numbers a + εb (arrays of one shape).

    Returns
    -------
    Dual

    Examples
    --------
    >>> d = log(Dual(1.0, 3.0))  # ln(1 + 3ε) = 0 + 3ε
    >>> float(d.a), float(d.b)
    (0.0, 3.0)
    """
    d = Dual.lift(d)
    v.nonzero_where(d.a > 0, "d: log needs a positive real part")
    return Dual(np.log(d.a), d.b / d.a)


def sqrt(d) -> Dual:
    """√(a + εb) = √a + ε b/(2√a) for a > 0 (``ValueError`` otherwise: √ is not differentiable at 0).

    Notes: §3.4.1, f(a + εb) = f(a) + ε b f'(a).

    Parameters
    ----------
    d : Dual
        Dual numbers a + εb (arrays of one shape).

    Returns
    -------
    Dual

    Examples
    --------
    >>> d = sqrt(Dual(4.0, 1.0))  # √(4 + ε) = 2 + ε/4
    >>> float(d.a), float(d.b)
    (2.0, 0.25)
    """
    d = Dual.lift(d)
    v.nonzero_where(d.a > 0, "d: sqrt needs a positive real part")
    r = np.sqrt(d.a)
    return Dual(r, d.b / (2 * r))


def power(d, rho) -> Dual:
    """(a + εb)^ρ = a^ρ + ε b ρ a^(ρ−1); a > 0 for non-integer ρ, a ≠ 0 for negative integer ρ.

    Notes: the lifting f(a + εb) = f(a) + ε b f'(a) of §3.4.1 with f(x) = x^ρ.

    Parameters
    ----------
    d : Dual
        Dual numbers a + εb (arrays of one shape).
    rho : float
        The exponent ρ.

    Returns
    -------
    Dual

    Examples
    --------
    >>> d = power(Dual(2.0, 1.0), 3)  # (2 + ε)³ = 8 + 12ε
    >>> float(d.a), float(d.b)
    (8.0, 12.0)
    """
    d = Dual.lift(d)
    rho = v.finite_scalar(rho, "rho")
    if float(rho).is_integer():
        if rho < 0:
            _real_nonzero(d, "d")
        if rho == 0:
            return Dual(np.ones_like(d.a), np.zeros_like(d.b))
        return Dual(d.a**rho, d.b * rho * d.a ** (rho - 1))
    v.nonzero_where(d.a > 0, "d: a non-integer power needs a positive real part")
    return Dual(d.a**rho, d.b * rho * d.a ** (rho - 1))


def derivative(f: Callable[[Dual], Dual], x) -> np.ndarray:
    """f'(x) by forward-mode differentiation: the dual part of f(x + ε).

    Notes: §3.4.1 (f(a + εb) = f(a) + ε b f'(a) with b = 1). ``f`` must be built from :class:`Dual` arithmetic and
    the functions of this module.

    Parameters
    ----------
    f : callable
        A function of a :class:`Dual`, built from Dual arithmetic and this module's functions.
    x : float or array
        The points.

    Returns
    -------
    array of x's shape
        f'(x).

    Examples
    --------
    >>> round(float(derivative(lambda x: sin(x) * x, 0.5)), 12)  # cos(0.5)·0.5 + sin(0.5)
    0.918216819549
    """
    out = f(Dual(x, np.ones_like(np.asarray(x, dtype=np.float64))))
    if not isinstance(out, Dual):
        raise ValueError(f"f: expected a function returning a Dual, got {type(out).__name__}")
    return out.b
