"""Curves: arc length, reparameterisation, the Frenet–Serret frame, curvature and torsion (notes §1.1).

A curve γ : D ⊆ ℝ → ℝⁿ is given by its derivative arrays γ'(t), γ''(t), γ'''(t) sampled at the parameter values
of interest, batched on the leading axes (``(..., n)``). Nothing here assumes unit speed: every formula carries
the speed s'(t) = ‖γ'(t)‖ as in the notes. For exact (sympy) answers from an expression, see
:mod:`fgraphics.symbolic`.

Conventions
-----------
* T̂ = γ'/‖γ'‖, N̂ = T̂'/‖T̂'‖ (Def 1.1.4, points to the centre of curvature), B̂ = T̂ × N̂ (right-handed).
* κ ≥ 0 is the curvature in any dimension; the *signed* curvature κ_s of a plane curve is positive when the
  tangent turns counter-clockwise (the notes say "clockwise is positive": see ``docs/errata.md``).
* τ > 0 for a right-handed helix (x, y, z) = (a cos t, a sin t, b t) with b > 0.
* Where a quantity is undefined — T̂ at zero speed, N̂, B̂, τ and the osculating circle at zero curvature — the
  functions raise ``ValueError`` naming the parameter value (pass ``t=`` for the message), or, with
  ``undefined="nan"``, return NaN there (the osculating radius is then ``inf``).
"""

from __future__ import annotations

from typing import Callable, Literal, NamedTuple

import numpy as np
from scipy import integrate

from . import _validate as v

__all__ = [
    "speed",
    "arc_length",
    "ArcLengthParameterization",
    "unit_speed_reparameterization",
    "parameter_at_arc_length",
    "unit_tangent",
    "unit_normal",
    "signed_unit_normal",
    "binormal",
    "signed_curvature",
    "curvature",
    "torsion",
    "FrenetFrame",
    "frenet_frame",
    "frenet_serret_matrix",
    "frenet_serret_residual",
    "OsculatingCircle",
    "osculating_circle",
]

Undefined = Literal["raise", "nan"]

#: γ'' counts as parallel to γ' (zero curvature: N̂, B̂, τ undefined) when its component perpendicular to γ' is
#: below this fraction of ‖γ''‖. 64 ulp: the rounding error of the projection γ'' − (γ''·T̂)T̂ itself.
PARALLEL_RTOL = 64 * np.finfo(np.float64).eps


def norm(x: np.ndarray) -> np.ndarray:
    """Euclidean norm over the last axis, scaled by the largest component so that tiny or huge vectors
    (components below 1e-154 or above 1e154) do not underflow to 0 or overflow to inf when squared."""
    m = np.max(np.abs(x), axis=-1)
    safe = np.where(m > 0, m, 1.0)
    return m * np.sqrt(np.sum((x / safe[..., None]) ** 2, axis=-1))


def scaled(x: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(x/m, m) with m the largest |component| of each vector (1 for a zero vector): the derivatives are scaled
    to size 1 before products and cubes, and the result given its units after (γ′ → aγ′, γ″ → bγ″, γ‴ → cγ‴
    give κ → (b/a²)κ and τ → (c/(ab))τ), so they hold from 1e-300 to 1e300 wherever the answer is a float64."""
    m = np.max(np.abs(x), axis=-1)
    m = np.where(m > 0, m, 1.0)
    return x / m[..., None], m


def check_undefined(undefined: str) -> None:
    """``undefined`` must be "raise" or "nan"."""
    if undefined not in ("raise", "nan"):
        raise ValueError(f"undefined: expected 'raise' or 'nan', got {undefined!r}")


def derivatives(t, *named: tuple[str, object], dim=None) -> list[np.ndarray]:
    """Validate derivative arrays (finite, ``(..., dim)``, one shape) given as (name, value) pairs."""
    arrays = {name: v.vectors(x, name, dim) for name, x in named}
    v.same_leading_shape(**arrays)
    return list(arrays.values())


def _tangent_parts(gamma_prime: np.ndarray, t, undefined: Undefined):
    """s' = ‖γ'‖ and T̂ = γ'/s', with zero speed reported (or NaN)."""
    s_prime = norm(gamma_prime)
    check_moving(s_prime, t, undefined)
    with np.errstate(invalid="ignore", divide="ignore"):
        T = gamma_prime / s_prime[..., None]
    return s_prime, T


def _normal_parts(gamma_prime, gamma_second, t, undefined: Undefined):
    """s', T̂, and γ''⊥ = γ'' − (γ''·T̂)T̂ = s' T̂' (the part of the acceleration that turns the tangent)."""
    s_prime, T = _tangent_parts(gamma_prime, t, undefined)
    perp = gamma_second - np.sum(gamma_second * T, axis=-1, keepdims=True) * T
    perp_norm = check_turning(norm(perp), norm(gamma_second), t, undefined)
    return s_prime, T, perp, perp_norm


def check_moving(s_prime: np.ndarray, t, undefined: Undefined) -> None:
    """Zero speed s' = 0 leaves T̂ undefined: raise (``undefined="raise"``) naming the parameter value."""
    if undefined == "raise":
        v.nonzero_where(s_prime > 0, "zero speed ‖γ'‖ = 0: the unit tangent is undefined", t)


def check_turning(perp_norm: np.ndarray, second_norm: np.ndarray, t, undefined: Undefined) -> np.ndarray:
    """‖γ''⊥‖, NaN where γ'' is parallel to γ' (κ = 0: N̂, B̂, τ undefined), raising there by default."""
    turning = perp_norm > PARALLEL_RTOL * second_norm
    if undefined == "raise":
        v.nonzero_where(
            turning, "zero curvature (γ'' parallel to γ'): the normal, binormal and torsion are undefined", t
        )
    return np.where(turning, perp_norm, np.nan)


def check_finite(x: np.ndarray, what: str, t, undefined: Undefined) -> np.ndarray:
    """Guard against overflow/underflow of s'³ and friends turning a defined value into inf or NaN."""
    if undefined == "raise":
        v.nonzero_where(np.isfinite(x), f"{what} is not representable in float64 (overflow)", t)
    return x


def speed(gamma_prime, *, t=None) -> np.ndarray:
    """Speed s'(t) = ‖γ'(t)‖ of a parameterised curve.

    Notes: Definition 1.1.2 (velocity vector γ'(t), speed ‖γ'(t)‖).

    Parameters
    ----------
    gamma_prime : (..., n) array
        Velocity γ'(t).
    t : optional, only used in error messages.

    Returns
    -------
    (...) array

    Examples
    --------
    >>> float(speed([3.0, 4.0]))
    5.0
    """
    (gamma_prime,) = derivatives(t, ("gamma_prime", gamma_prime))
    return norm(gamma_prime)


def _scalar_speed(gamma_prime: Callable, name: str = "gamma_prime") -> Callable[[float], float]:
    if not callable(gamma_prime):
        raise ValueError(f"{name}: expected a callable t -> γ'(t), got {type(gamma_prime).__name__}")

    def s_prime(t: float) -> float:
        value = v.vectors(gamma_prime(t), f"{name}({t!r})", None)
        if value.ndim != 1:
            raise ValueError(f"{name}({t!r}): expected shape (n,), got shape {value.shape}")
        return float(np.linalg.norm(value))

    return s_prime


def arc_length(gamma_prime: Callable, a, b, *, rtol: float = 1e-12) -> float:
    """Arc length s = ∫ₐᵇ ‖γ'(t)‖ dt by adaptive quadrature.

    Notes: §1.1.1 (arc length function s(t) = ∫ₐᵗ ‖γ'(t)‖ dt).

    Parameters
    ----------
    gamma_prime : callable
        t ↦ γ'(t), a length-n array for a scalar t.
    a, b : float
        Parameter interval; b < a gives a negative (signed) length.
    rtol : float
        Relative accuracy asked of ``scipy.integrate.quad``.

    Conventions
    -----------
    Signed: arc_length(γ', b, a) = −arc_length(γ', a, b), so s is additive over adjacent intervals.

    Returns
    -------
    float
        The signed length s.

    Examples
    --------
    >>> import numpy as np
    >>> round(arc_length(lambda t: np.array([-np.sin(t), np.cos(t)]), 0.0, np.pi), 12)
    3.14159265359
    """
    a = v.finite_scalar(a, "a")
    b = v.finite_scalar(b, "b")
    rtol = v.positive_scalar(rtol, "rtol")
    s_prime = _scalar_speed(gamma_prime)
    if a == b:
        return 0.0
    value, _err = integrate.quad(s_prime, a, b, epsabs=0.0, epsrel=rtol, limit=200)
    return float(value)


class ArcLengthParameterization:
    """The arc length function s(t) on [a, b] and its inverse φ = s⁻¹, for unit-speed reparameterisation.

    Notes: Definition 1.1.5 (reparameterisation γ̃ = γ ∘ φ) and the unit-speed curve s'(t) = 1.

    s(t) is tabulated at ``panels + 1`` points by adaptive quadrature; inside a panel it is evaluated by
    16-point Gauss–Legendre quadrature, and φ(σ) solves s(t) = σ by safeguarded Newton steps
    (t ← t − (s(t) − σ)/‖γ'(t)‖, kept inside the bracketing panel, bisection where Newton leaves it).
    The unit-speed curve is γ̃(σ) = γ(φ(σ)) with ‖γ̃'(σ)‖ = 1.

    Parameters
    ----------
    gamma_prime : callable
        t ↦ γ'(t) for an array of t of shape (m,), returning (m, n); a callable that only takes scalars is
        wrapped automatically.
    a, b : float
        a < b.
    panels : int
        Number of tabulation panels.

    Raises
    ------
    ValueError
        If the curve has zero length, or is not regular enough for s to be strictly increasing.
    """

    _nodes, _weights = np.polynomial.legendre.leggauss(16)

    def __init__(self, gamma_prime: Callable, a, b, *, panels: int = 64):
        self.a = v.finite_scalar(a, "a")
        self.b = v.finite_scalar(b, "b")
        if not self.b > self.a:
            raise ValueError(f"b: expected b > a, got a = {self.a}, b = {self.b}")
        if not isinstance(panels, (int, np.integer)) or panels < 1:
            raise ValueError(f"panels: expected a positive integer, got {panels!r}")
        if not callable(gamma_prime):
            raise ValueError(f"gamma_prime: expected a callable t -> γ'(t), got {type(gamma_prime).__name__}")
        self._gamma_prime = gamma_prime
        self._knots = np.linspace(self.a, self.b, panels + 1)
        pieces = [
            integrate.quad(lambda x: float(self.speed(np.array([x]))[0]), lo, hi, epsabs=0.0, epsrel=1e-13,
                           limit=200)[0]
            for lo, hi in zip(self._knots[:-1], self._knots[1:])
        ]
        if not all(p > 0 for p in pieces):
            raise ValueError("gamma_prime: the curve does not move on some panel; s(t) is not invertible")
        self._s_knots = np.concatenate([[0.0], np.cumsum(pieces)])
        self.length = float(self._s_knots[-1])

    def speed(self, t) -> np.ndarray:
        """s'(t) = ‖γ'(t)‖ for an array of t."""
        t = np.asarray(t, dtype=np.float64)
        flat = t.reshape(-1)
        try:
            values = np.asarray(self._gamma_prime(flat), dtype=np.float64)
            if values.shape[:1] != flat.shape:
                raise ValueError
        except (TypeError, ValueError):
            values = np.array([np.asarray(self._gamma_prime(float(x)), dtype=np.float64) for x in flat])
        values = v.vectors(values.reshape(flat.shape + values.shape[-1:]), "gamma_prime(t)", None)
        return np.linalg.norm(values, axis=-1).reshape(t.shape)

    def _panel(self, t: np.ndarray) -> np.ndarray:
        return np.clip(np.searchsorted(self._knots, t, side="right") - 1, 0, len(self._knots) - 2)

    def arc_length(self, t) -> np.ndarray:
        """s(t) = ∫ₐᵗ ‖γ'‖, for t in [a, b].

        Returns
        -------
        float
            The signed length s.
        """
        t = v.finite_array(t, "t")
        if np.any((t < self.a) | (t > self.b)):
            raise ValueError(f"t: expected values in [{self.a}, {self.b}], got [{t.min()}, {t.max()}]")
        k = self._panel(t)
        lo = self._knots[k]
        half = 0.5 * (t - lo)
        nodes = lo[..., None] + half[..., None] * (self._nodes + 1.0)
        partial = half * np.sum(self._weights * self.speed(nodes), axis=-1)
        return self._s_knots[k] + partial

    def parameter(self, s, *, tol: float = 1e-13, max_iter: int = 50) -> np.ndarray:
        """φ(σ) = s⁻¹(σ): the original parameter t at arc length σ ∈ [0, length]."""
        sigma = v.finite_array(s, "s")
        # arc lengths computed elsewhere (another quadrature) may exceed ours by its relative error, ~1e-12
        if np.any((sigma < 0) | (sigma > self.length * (1 + 1e-12))):
            raise ValueError(f"s: expected values in [0, {self.length}], got [{sigma.min()}, {sigma.max()}]")
        sigma = np.minimum(sigma, self.length)
        k = np.clip(np.searchsorted(self._s_knots, sigma, side="right") - 1, 0, len(self._knots) - 2)
        lo, hi = self._knots[k], self._knots[k + 1]
        s_lo, s_hi = self._s_knots[k], self._s_knots[k + 1]
        t = lo + (hi - lo) * (sigma - s_lo) / (s_hi - s_lo)
        for _ in range(max_iter):
            f = self.arc_length(t) - sigma
            lo = np.where(f < 0, t, lo)
            hi = np.where(f > 0, t, hi)
            with np.errstate(divide="ignore", invalid="ignore"):
                step = t - f / self.speed(t)
            t_new = np.where((step > lo) & (step < hi), step, 0.5 * (lo + hi))
            done = np.abs(t_new - t) <= tol * max(1.0, abs(self.a), abs(self.b))
            t = t_new
            if np.all(done):
                break
        return t


def unit_speed_reparameterization(gamma_prime: Callable, a, b, *, panels: int = 64) -> ArcLengthParameterization:
    """Arc-length (unit-speed) reparameterisation φ = s⁻¹ of a regular curve on [a, b].

    Notes: Definition 1.1.5 and §1.1.2 ("often we reparameterise γ to be a unit-speed curve").

    Returns an :class:`ArcLengthParameterization`; ``phi.parameter(sigma)`` gives t = φ(σ), so that
    γ̃(σ) = γ(φ(σ)) has ‖γ̃'(σ)‖ = ‖γ'(φ(σ))‖ φ'(σ) = 1.

    Parameters
    ----------
    gamma_prime : callable
        t ↦ γ'(t) for an array of t (a scalar-only callable is wrapped).
    a, b : float
        The parameter interval, a < b.
    panels : int
        Tabulation panels of s(t).

    Returns
    -------
    ArcLengthParameterization
        ``length`` and ``parameter(σ)`` = φ(σ).

    Examples
    --------
    >>> import numpy as np
    >>> phi = unit_speed_reparameterization(lambda t: np.stack([np.ones_like(t), 2 * t], -1), 0.0, 1.0)
    >>> round(phi.length, 12)  # ∫₀¹ √(1 + 4t²) dt = (2√5 + asinh 2)/4
    1.478942857545
    """
    return ArcLengthParameterization(gamma_prime, a, b, panels=panels)


def parameter_at_arc_length(gamma_prime: Callable, a, b, s) -> np.ndarray:
    """t = φ(s): the parameter at which the arc length measured from a reaches s (inverse of §1.1.1's s(t)).

    Notes: Definition 1.1.5 (the reparameterisation map φ of the unit-speed curve γ̃ = γ ∘ φ).
    One-shot form of ``unit_speed_reparameterization(gamma_prime, a, b).parameter(s)``.

    Parameters
    ----------
    gamma_prime : callable
        t ↦ γ'(t) for an array of t (a scalar-only callable is wrapped).
    a, b : float
        The parameter interval, a < b.
    s : float or array
        Arc lengths measured from a, in [0, s(b)].

    Returns
    -------
    array of s's shape
        t = φ(s).

    Examples
    --------
    >>> import numpy as np
    >>> circle_prime = lambda t: np.stack([-2 * np.sin(t), 2 * np.cos(t)], -1)  # radius 2: s = 2t
    >>> round(float(parameter_at_arc_length(circle_prime, 0.0, np.pi, 1.0)), 12)
    0.5
    """
    return ArcLengthParameterization(gamma_prime, a, b).parameter(s)


def unit_tangent(gamma_prime, *, t=None, undefined: Undefined = "raise") -> np.ndarray:
    """Unit tangent T̂(t) = γ'(t) / ‖γ'(t)‖.

    Notes: Definition 1.1.3.

    Parameters
    ----------
    gamma_prime : (..., n) array
    t : optional parameter values, only used in error messages.
    undefined : {"raise", "nan"}
        At zero speed: raise ``ValueError`` (default) or return NaN there.

    Returns
    -------
    (..., n) array
        T̂.

    Examples
    --------
    >>> unit_tangent([0.0, 2.0, 0.0]).tolist()
    [0.0, 1.0, 0.0]
    """
    check_undefined(undefined)
    (gamma_prime,) = derivatives(t, ("gamma_prime", gamma_prime))
    return _tangent_parts(gamma_prime, t, undefined)[1]


def unit_normal(gamma_prime, gamma_second, *, t=None, undefined: Undefined = "raise") -> np.ndarray:
    """Principal unit normal N̂ = T̂'/‖T̂'‖ = γ''⊥/‖γ''⊥‖ with γ''⊥ = γ'' − (γ''·T̂)T̂, in any dimension.

    Notes: Definition 1.1.4. T̂' = γ''⊥ / s' follows from differentiating γ'/‖γ'‖.

    Conventions
    -----------
    N̂ points towards the centre of curvature; it is undefined (``ValueError``, or NaN with
    ``undefined="nan"``) where γ'' is parallel to γ' (κ = 0), e.g. along a straight line or at an inflection.

    Parameters
    ----------
    gamma_prime : (..., n) array
        Velocities γ'(t).
    gamma_second : (..., n) array
        Accelerations γ''(t).
    t : array, optional
        The parameter values, only named in error messages.
    undefined : {"raise", "nan"}
        Where the quantity is undefined: raise ``ValueError`` (default) or return NaN there.

    Returns
    -------
    (..., n) array
        N̂.

    Examples
    --------
    >>> unit_normal([0.0, 1.0, 0.0], [-1.0, 0.0, 0.0]).tolist()  # unit circle at t = 0
    [-1.0, 0.0, 0.0]
    """
    check_undefined(undefined)
    d1, d2 = derivatives(t, ("gamma_prime", gamma_prime), ("gamma_second", gamma_second))
    _s, _T, perp, perp_norm = _normal_parts(d1, d2, t, undefined)
    return perp / perp_norm[..., None]


def signed_unit_normal(gamma_prime, *, t=None, undefined: Undefined = "raise") -> np.ndarray:
    """Signed normal of a plane curve: T̂ rotated a quarter turn counter-clockwise, N̂ₛ = (−T̂_y, T̂_x).

    Notes: Definition 1.1.6. With this normal T̂' = s' κₛ N̂ₛ holds with a sign; with Def 1.1.4's N̂ it cannot
    (that N̂ always makes the coefficient ≥ 0: ``docs/errata.md``).

    Parameters
    ----------
    gamma_prime : (..., 2) array
        Velocities of a plane curve.
    t : array, optional
        The parameter values, only named in error messages.
    undefined : {"raise", "nan"}
        Where the quantity is undefined: raise ``ValueError`` (default) or return NaN there.

    Returns
    -------
    (..., 2) array
        N̂ₛ.

    Examples
    --------
    >>> signed_unit_normal([1.0, 0.0]).tolist()
    [-0.0, 1.0]
    """
    check_undefined(undefined)
    (d1,) = derivatives(t, ("gamma_prime", gamma_prime), dim=2)
    T = _tangent_parts(d1, t, undefined)[1]
    return np.stack([-T[..., 1], T[..., 0]], axis=-1)


def binormal(gamma_prime, gamma_second, *, t=None, undefined: Undefined = "raise") -> np.ndarray:
    """Unit binormal B̂ = T̂ × N̂ = (γ' × γ'') / ‖γ' × γ''‖ of a space curve.

    Notes: Definition 1.1.7 ("bi-tangent"); {T̂, N̂, B̂} is a right-handed orthonormal frame.

    Parameters
    ----------
    gamma_prime : (..., 3) array
        Velocities γ'(t).
    gamma_second : (..., 3) array
        Accelerations γ''(t).
    t : array, optional
        The parameter values, only named in error messages.
    undefined : {"raise", "nan"}
        Where the quantity is undefined: raise ``ValueError`` (default) or return NaN there.

    Returns
    -------
    (..., 3) array
        B̂.

    Examples
    --------
    >>> binormal([0.0, 1.0, 0.0], [-1.0, 0.0, 0.0]) + 0.0  # counter-clockwise unit circle in z = 0
    array([0., 0., 1.])
    """
    check_undefined(undefined)
    d1, d2 = derivatives(t, ("gamma_prime", gamma_prime), ("gamma_second", gamma_second))
    (d1, _), (d2, _) = scaled(d1), scaled(d2)  # B̂ depends only on the directions
    _s, _T, _perp, perp_norm = _normal_parts(d1, d2, t, undefined)
    c = np.cross(d1, d2)
    return c / np.where(np.isnan(perp_norm), np.nan, norm(c))[..., None]


def signed_curvature(gamma_prime, gamma_second, *, t=None, undefined: Undefined = "raise") -> np.ndarray:
    """Signed curvature of a plane curve κₛ = (x'y'' − y'x'') / (x'² + y'²)^{3/2}.

    Notes: Definition 1.1.6 (T̂' = s' κₛ N̂ₛ with the signed normal N̂ₛ) and κₛ = dφ/ds for the tangential
    angle φ = atan2(y', x').

    Conventions
    -----------
    Positive when the tangent turns counter-clockwise (a counter-clockwise circle of radius R has κₛ = +1/R).
    The notes' "clockwise is positive" contradicts their own circle example; see ``docs/errata.md``.

    Parameters
    ----------
    gamma_prime, gamma_second : (..., 2) arrays
        γ' and γ'' of a plane curve.
    t : array, optional
        The parameter values, only named in error messages.
    undefined : {"raise", "nan"}
        Where the quantity is undefined: raise ``ValueError`` (default) or return NaN there.

    Returns
    -------
    (...) array
        κₛ, in units of 1/length.

    Examples
    --------
    >>> float(signed_curvature([0.0, 2.0], [-2.0, 0.0]))  # (2 cos t, 2 sin t) at t = 0: radius 2
    0.5
    >>> float(signed_curvature([0.0, -2.0], [-2.0, 0.0]))  # (2 cos t, −2 sin t): clockwise
    -0.5
    """
    check_undefined(undefined)
    d1, d2 = derivatives(t, ("gamma_prime", gamma_prime), ("gamma_second", gamma_second), dim=2)
    (d1, a), (d2, b) = scaled(d1), scaled(d2)
    s_prime, _T = _tangent_parts(d1, t, undefined)
    with np.errstate(invalid="ignore", divide="ignore", over="ignore", under="ignore"):
        k = (d1[..., 0] * d2[..., 1] - d1[..., 1] * d2[..., 0]) / s_prime**3 * (b / a) / a
    return check_finite(k, "the signed curvature", t, undefined)


def curvature(gamma_prime, gamma_second, *, t=None, undefined: Undefined = "raise") -> np.ndarray:
    """Curvature κ = ‖T̂'‖ / s' = ‖γ''⊥‖ / ‖γ'‖², which in ℝ³ is ‖γ' × γ''‖ / ‖γ'‖³.

    Notes: §1.1.3 (κₛ = [γ' × γ'']·B̂ / ‖γ'‖³), Definition 1.1.6 (T̂' = s' κ N̂).

    Valid in any dimension n ≥ 2: γ''⊥ = γ'' − (γ''·T̂)T̂ avoids the cancellation of
    √(‖γ'‖²‖γ''‖² − (γ'·γ'')²). κ = 0 is a valid answer (a straight line); only zero speed is undefined.

    Parameters
    ----------
    gamma_prime : (..., n) array
        Velocities γ'(t).
    gamma_second : (..., n) array
        Accelerations γ''(t).
    t : array, optional
        The parameter values, only named in error messages.
    undefined : {"raise", "nan"}
        Where the quantity is undefined: raise ``ValueError`` (default) or return NaN there.

    Returns
    -------
    (...) array
        κ ≥ 0, in units of 1/length.

    Examples
    --------
    >>> round(float(curvature([0.0, 2.0, 1.0], [-2.0, 0.0, 0.0])), 12)  # helix a = 2, b = 1: a/(a²+b²)
    0.4
    """
    check_undefined(undefined)
    d1, d2 = derivatives(t, ("gamma_prime", gamma_prime), ("gamma_second", gamma_second))
    (d1, a), (d2, b) = scaled(d1), scaled(d2)
    s_prime, T = _tangent_parts(d1, t, undefined)
    perp = d2 - np.sum(d2 * T, axis=-1, keepdims=True) * T
    with np.errstate(invalid="ignore", divide="ignore", over="ignore", under="ignore"):
        k = norm(perp) / s_prime**2 * (b / a) / a
    return check_finite(k, "the curvature", t, undefined)


def torsion(gamma_prime, gamma_second, gamma_third, *, t=None, undefined: Undefined = "raise") -> np.ndarray:
    """Torsion τ = (γ' × γ'') · γ''' / ‖γ' × γ''‖² of a space curve.

    Notes: Definition 1.1.8 (B̂' = −s' τ N̂) and the formula derived in §1.1.3.

    Conventions
    -----------
    τ > 0 for a right-handed helix. Undefined where κ = 0 (γ' × γ'' = 0).

    Parameters
    ----------
    gamma_prime, gamma_second, gamma_third : (..., 3) arrays
        γ', γ'', γ'''.
    t : array, optional
        The parameter values, only named in error messages.
    undefined : {"raise", "nan"}
        Where the quantity is undefined: raise ``ValueError`` (default) or return NaN there.

    Returns
    -------
    (...) array
        τ, in units of 1/length.

    Examples
    --------
    >>> round(float(torsion([0.0, 2.0, 1.0], [-2.0, 0.0, 0.0], [0.0, -2.0, 0.0])), 12)  # b/(a²+b²)
    0.2
    """
    check_undefined(undefined)
    d1, d2, d3 = derivatives(
        t, ("gamma_prime", gamma_prime), ("gamma_second", gamma_second), ("gamma_third", gamma_third), dim=3
    )
    (d1, a), (d2, b), (d3, c3) = scaled(d1), scaled(d2), scaled(d3)
    _s, _T, _perp, perp_norm = _normal_parts(d1, d2, t, undefined)
    c = np.cross(d1, d2)
    with np.errstate(invalid="ignore", divide="ignore", over="ignore", under="ignore"):
        tau = np.where(np.isnan(perp_norm), np.nan,
                       np.sum(c * d3, axis=-1) / np.sum(c * c, axis=-1) * (c3 / a) / b)
    return check_finite(tau, "the torsion", t, undefined)


class FrenetFrame(NamedTuple):
    """The Frenet–Serret apparatus at each sample: frame vectors (..., 3), scalars (...)."""

    T: np.ndarray
    N: np.ndarray
    B: np.ndarray
    kappa: np.ndarray
    tau: np.ndarray
    speed: np.ndarray


def frenet_frame(gamma_prime, gamma_second, gamma_third, *, t=None, undefined: Undefined = "raise") -> FrenetFrame:
    """T̂, N̂, B̂, κ, τ and s' of a space curve in one pass.

    Notes: Definitions 1.1.3, 1.1.4, 1.1.7, 1.1.8 and §1.1.3.
    T̂ = γ'/s', B̂ = (γ' × γ'')/‖γ' × γ''‖, N̂ = B̂ × T̂, κ = ‖γ' × γ''‖/s'³, τ = (γ' × γ'')·γ'''/‖γ' × γ''‖².

    Parameters
    ----------
    gamma_prime, gamma_second, gamma_third : (..., 3) arrays
        γ', γ'', γ'''.
    t : array, optional
        The parameter values, only named in error messages.
    undefined : {"raise", "nan"}
        Where the quantity is undefined: raise ``ValueError`` (default) or return NaN there.

    Returns
    -------
    FrenetFrame
        T, N, B (..., 3) and kappa, tau, speed (...).

    Examples
    --------
    >>> f = frenet_frame([0.0, 1.0, 0.0], [-1.0, 0.0, 0.0], [0.0, -1.0, 0.0])  # unit circle at t = 0
    >>> f.N.tolist(), float(f.kappa), float(f.tau)
    ([-1.0, 0.0, 0.0], 1.0, 0.0)
    """
    check_undefined(undefined)
    d1, d2, d3 = derivatives(
        t, ("gamma_prime", gamma_prime), ("gamma_second", gamma_second), ("gamma_third", gamma_third), dim=3
    )
    speed_ = norm(d1)
    (d1, a), (d2, b), (d3, c3) = scaled(d1), scaled(d2), scaled(d3)
    s_prime, T, _perp, perp_norm = _normal_parts(d1, d2, t, undefined)
    c = np.cross(d1, d2)
    c_norm = norm(c)
    with np.errstate(invalid="ignore", divide="ignore", over="ignore", under="ignore"):
        B = c / np.where(np.isnan(perp_norm), np.nan, c_norm)[..., None]
        N = np.cross(B, T)
        kappa = c_norm / s_prime**3 * (b / a) / a
        tau = np.sum(B * d3, axis=-1) / c_norm * (c3 / a) / b
    kappa = check_finite(kappa, "the curvature", t, undefined)
    tau = check_finite(tau, "the torsion", t, undefined)
    return FrenetFrame(T, N, B, kappa, tau, speed_)


def frenet_serret_matrix(gamma_prime, gamma_second, gamma_third, *, t=None, undefined: Undefined = "raise"):
    """The Frenet–Serret matrix A(t) = s' [[0, κ, 0], [−κ, 0, τ], [0, −τ, 0]] with d/dt [T̂; N̂; B̂] = A [T̂; N̂; B̂].

    Notes: §1.1.3, the Frenet–Serret equations (general parameter t, speed s').

    Parameters
    ----------
    gamma_prime, gamma_second, gamma_third : (..., 3) arrays
        γ', γ'', γ'''.
    t : array, optional
        The parameter values, only named in error messages.
    undefined : {"raise", "nan"}
        Where the quantity is undefined: raise ``ValueError`` (default) or return NaN there.

    Returns
    -------
    (..., 3, 3) array, skew-symmetric.

    Examples
    --------
    >>> # the helix (2 cos t, 2 sin t, t) at t = 0: κ = 2/5, τ = 1/5, s' = √5
    >>> d1, d2, d3 = np.array([0.0, 2, 1]), np.array([-2.0, 0, 0]), np.array([0.0, -2, 0])
    >>> # s' [[0, κ, 0], [−κ, 0, τ], [0, −τ, 0]], scaled by 5/√5
    >>> (frenet_serret_matrix(d1, d2, d3) / np.sqrt(5) * 5).round(12).tolist()
    [[0.0, 2.0, 0.0], [-2.0, 0.0, 1.0], [0.0, -1.0, 0.0]]
    """
    return _frenet_serret_matrix(frenet_frame(gamma_prime, gamma_second, gamma_third, t=t, undefined=undefined))


def _frenet_serret_matrix(f: FrenetFrame) -> np.ndarray:
    a, b = f.speed * f.kappa, f.speed * f.tau
    zero = np.zeros_like(a)
    return np.stack(
        [np.stack([zero, a, zero], -1), np.stack([-a, zero, b], -1), np.stack([zero, -b, zero], -1)], -2
    )


def frenet_serret_residual(gamma_prime, gamma_second, gamma_third, *, t=None, undefined: Undefined = "raise"):
    """Residual R = d/dt [T̂; N̂; B̂] − A [T̂; N̂; B̂] of the Frenet–Serret equations (zero for exact input).

    Notes: §1.1.3. The frame derivatives are differentiated directly, independently of κ and τ:
    T̂' = γ''⊥/s'; with c = γ' × γ'' (so c' = γ' × γ'''), B̂' = (c' − (c'·B̂)B̂)/‖c‖; N̂' = B̂' × T̂ + B̂ × T̂'.

    Parameters
    ----------
    gamma_prime, gamma_second, gamma_third : (..., 3) arrays
        γ', γ'', γ'''.
    t : array, optional
        The parameter values, only named in error messages.
    undefined : {"raise", "nan"}
        Where the quantity is undefined: raise ``ValueError`` (default) or return NaN there.

    Returns
    -------
    (..., 3, 3) array; row i is the residual of the i-th equation.

    Examples
    --------
    >>> # the helix (2 cos t, 2 sin t, t) at t = 0: κ = 2/5, τ = 1/5, s' = √5
    >>> d1, d2, d3 = np.array([0.0, 2, 1]), np.array([-2.0, 0, 0]), np.array([0.0, -2, 0])
    >>> float(np.abs(frenet_serret_residual(d1, d2, d3)).max()) < 1e-12  # exact input: zero
    True
    """
    d1, d2, d3 = derivatives(
        t, ("gamma_prime", gamma_prime), ("gamma_second", gamma_second), ("gamma_third", gamma_third), dim=3
    )
    f = frenet_frame(d1, d2, d3, t=t, undefined=undefined)
    (d1, a), (d2, b), (d3, c3) = scaled(d1), scaled(d2), scaled(d3)  # T̂' has units b/a, B̂' c/b
    dT = (d2 - np.sum(d2 * f.T, -1, keepdims=True) * f.T) / norm(d1)[..., None] * (b / a)[..., None]
    c_prime = np.cross(d1, d3)
    with np.errstate(invalid="ignore", divide="ignore"):
        dB = ((c_prime - np.sum(c_prime * f.B, -1, keepdims=True) * f.B) / norm(np.cross(d1, d2))[..., None]
              * (c3 / b)[..., None])
    dN = np.cross(dB, f.T) + np.cross(f.B, dT)
    frame = np.stack([f.T, f.N, f.B], axis=-2)
    return np.stack([dT, dN, dB], axis=-2) - _frenet_serret_matrix(f) @ frame


class OsculatingCircle(NamedTuple):
    """Centre (..., n), radius (...) and, for space curves, the plane normal B̂ (..., 3) (else None)."""

    center: np.ndarray
    radius: np.ndarray
    normal: np.ndarray | None


def osculating_circle(gamma, gamma_prime, gamma_second, *, t=None, undefined: Undefined = "raise"):
    """Osculating circle: centre γ + N̂/κ, radius 1/κ, in the plane spanned by T̂ and N̂.

    Notes: §1.1.3 (the circle of curvature "fitted" to the curve; a circle of radius R has κ = 1/R).

    Conventions
    -----------
    Undefined where κ = 0 (``ValueError``; with ``undefined="nan"`` the centre is NaN and the radius ``inf``).

    Parameters
    ----------
    gamma : (..., n) array
        Points γ(t).
    gamma_prime : (..., n) array
        Velocities γ'(t).
    gamma_second : (..., n) array
        Accelerations γ''(t).
    t : array, optional
        The parameter values, only named in error messages.
    undefined : {"raise", "nan"}
        Where the quantity is undefined: raise ``ValueError`` (default) or return NaN there.

    Returns
    -------
    OsculatingCircle
        center (..., n), radius (...), and the plane's normal B̂ (..., 3) for space curves (else None).

    Examples
    --------
    >>> c = osculating_circle([2.0, 0.0], [0.0, 2.0], [-2.0, 0.0])  # circle of radius 2 at t = 0
    >>> c.center.tolist(), float(c.radius)
    ([0.0, 0.0], 2.0)
    """
    check_undefined(undefined)
    p, d1, d2 = derivatives(t, ("gamma", gamma), ("gamma_prime", gamma_prime), ("gamma_second", gamma_second))
    N = unit_normal(d1, d2, t=t, undefined=undefined)
    kappa = curvature(d1, d2, t=t, undefined=undefined)
    with np.errstate(divide="ignore", invalid="ignore"):
        radius = np.where(np.isnan(N[..., 0]), np.inf, 1.0 / kappa)
    center = p + radius[..., None] * N
    normal = binormal(d1, d2, t=t, undefined=undefined) if p.shape[-1] == 3 else None
    return OsculatingCircle(center, radius, normal)
