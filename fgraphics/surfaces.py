"""Parametric surfaces ψ(u, v) in ℝ³: tangent spaces, the Gauss map, the fundamental forms, curvatures, curves on
surfaces and geodesics (§1.2–§1.5), and the Laplace–Beltrami operator in coordinates (Def 1.6.1, Thm 1.6.1).

Conventions
-----------
* A surface is given at each point by its partial derivatives, ``(..., 3)`` float64 arrays batched alike:
  ``psi_u, psi_v`` (first order) and ``psi_uu, psi_uv, psi_vv`` (second order). :class:`ParametricSurface` holds
  callables that produce them (``fgraphics.symbolic.SymbolicSurface`` differentiates a formula exactly).
* The normal is the notes' Gauss map N̂ = ψ_u × ψ_v / ‖ψ_u × ψ_v‖: the orientation follows the chart. With it,
  L_ij = N̂·ψ_ij (= −N̂_j·ψ_i), κ_n(x) = II(x)/I(x), the shape operator is the matrix −g⁻¹L of d_pN̂ in the basis
  (ψ_u, ψ_v), H = ½ tr(g⁻¹L) = −½ tr(d_pN̂) and K = det(g⁻¹L). On a sphere with outward N̂ this gives
  κ1 = κ2 = H = −1/r: **normal curvature is negative where the surface bends away from N̂**. K does not depend on
  the orientation; H, κ_n and the principal curvatures change sign with it.
* Tangent directions are coordinate vectors x = (x1, x2) for x1 ψ_u + x2 ψ_v unless a name says otherwise;
  principal directions are returned as unit vectors in ℝ³.
* Singular points of the chart (ψ_u × ψ_v = 0, e.g. a sphere's pole) raise ``ValueError`` naming the point; so
  do NaN or inf and mismatched shapes. Umbilics (κ1 = κ2) have no principal directions: ``umbilic="nan"`` returns
  NaN directions there instead of raising.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Callable, Literal, NamedTuple

import numpy as np

from . import _validate as v

__all__ = [
    "differential",
    "differential_map",
    "tangent_basis",
    "tangent_projector",
    "gauss_map",
    "first_fundamental_form",
    "area_element",
    "first_form_speed",
    "length_on_surface",
    "second_fundamental_form",
    "shape_operator",
    "normal_curvature",
    "principal_curvatures",
    "gaussian_curvature",
    "mean_curvature",
    "euler_formula",
    "mean_of_normal_curvatures",
    "christoffel_symbols",
    "christoffel_symbols_from_metric",
    "brioschi_gaussian_curvature",
    "laplace_beltrami",
    "laplace_beltrami_of_position",
    "curve_on_surface",
    "darboux_frame",
    "curve_normal_curvature",
    "geodesic_curvature",
    "geodesic_torsion",
    "darboux_matrix",
    "is_geodesic",
    "geodesic",
    "surface_integral",
    "surface_area",
    "total_gaussian_curvature",
    "ParametricSurface",
    "SurfaceJet",
    "PrincipalCurvatures",
    "DarbouxFrame",
    "SurfaceCurveJet",
    "Geodesic",
]

#: ‖ψ_u × ψ_v‖ ≤ SINGULAR_RTOL ‖ψ_u‖ ‖ψ_v‖ marks a singular point of the chart (the tangent vectors are parallel
#: to rounding: sin of their angle below 1e-12).
SINGULAR_RTOL = 1e-12
#: κ1 − κ2 ≤ UMBILIC_RTOL max(1, |κ1|, |κ2|) marks an umbilic: the principal directions are not determined.
UMBILIC_RTOL = 1e-9

Umbilic = Literal["raise", "nan"]


# ----------------------------------------------------------------------------------------------------- input


def _first(psi_u, psi_v):
    a = v.vectors(psi_u, "psi_u", 3)
    b = v.vectors(psi_v, "psi_v", 3)
    v.same_leading_shape(psi_u=a, psi_v=b)
    # N̂ and the singular test depend on the directions only: each vector at size 1 first (no under/overflow)
    ua, ub = a / _size(a)[..., None], b / _size(b)[..., None]
    n = np.cross(ua, ub)
    length = np.linalg.norm(n, axis=-1)
    v.nonzero_where(length > SINGULAR_RTOL * np.linalg.norm(ua, axis=-1) * np.linalg.norm(ub, axis=-1),
                    "psi_u, psi_v: singular parameterisation (ψ_u × ψ_v = 0, no tangent plane or normal)")
    return a, b, n / length[..., None]


def _size(x: np.ndarray) -> np.ndarray:
    """The largest |component| of each vector, 1 for a zero vector."""
    m = np.max(np.abs(x), axis=-1)
    return np.where(m > 0, m, 1.0)


def _unit_jet(psi_u, psi_v, *second):
    """The jet divided by m, the largest |component| of ψ_u and ψ_v at each point, and m: quantities of length
    units k are computed at size 1 and multiplied by mᵏ after (g by m², L by m, κ by 1/m), so that charts from
    1e-300 to 1e300 give the answer wherever it is a float64."""
    a, b, _ = _first(psi_u, psi_v)
    m = np.maximum(_size(a), _size(b))
    names = ("psi_uu", "psi_uv", "psi_vv")
    scaled = [v.vectors(x, name, 3) / m[..., None] for x, name in zip(second, names)]
    return (a / m[..., None], b / m[..., None], *scaled), m


def checked_second_order(psi_u, psi_v, psi_uu, psi_uv, psi_vv):
    a, b, N = _first(psi_u, psi_v)
    second = [v.vectors(x, name, 3) for x, name in ((psi_uu, "psi_uu"), (psi_uv, "psi_uv"), (psi_vv, "psi_vv"))]
    v.same_leading_shape(psi_u=a, psi_uu=second[0], psi_uv=second[1], psi_vv=second[2])
    return a, b, N, second


def _matrix(a11, a12, a21, a22):
    return np.stack([np.stack([a11, a12], -1), np.stack([a21, a22], -1)], -2)


def _dot(x, y):
    return np.sum(x * y, axis=-1)


# ---------------------------------------------------------------------------------------------- §1.2 manifolds


def differential(f: Callable, x, *, step: float | None = None) -> np.ndarray:
    """The differential (Jacobian) d_x f = (∂fⁱ/∂x_j) of f : ℝⁿ → ℝᵐ at x, an m × n matrix.

    Notes: Definition 1.2.4 (and the chain rule d(g∘f) = dg ∘ df). ``f`` maps an ``(n,)`` array to an ``(m,)``
    array. Fourth-order central differences, (−f(x+2h) + 8f(x+h) − 8f(x−h) + f(x−2h)) / 12h, with
    h = ε^(1/5) max(1, |x_j|): error about 1e-12 relative for smooth f (truncation h⁴ f⁽⁵⁾/30, rounding ε/h).
    For exact Jacobians use :mod:`fgraphics.symbolic`.

    Parameters
    ----------
    f : callable
        ℝⁿ → ℝᵐ, an (n,) array to an (m,) array.
    x : (n,) array
        The point.
    step : float or None
        The difference step (None: as above).

    Returns
    -------
    (m, n) array
        d_x f.

    Examples
    --------
    >>> # f(x, y) = (x y, x + y): d f = [[y, x], [1, 1]]
    >>> differential(lambda x: np.array([x[0] * x[1], x[0] + x[1]]), [2.0, 3.0]).round(6).tolist()
    [[3.0, 2.0], [1.0, 1.0]]
    """
    x = v.vectors(x, "x", None)
    if x.ndim != 1:
        raise ValueError(f"x: expected one point of shape (n,), got shape {x.shape}")
    f0 = v.finite_array(f(x), "f(x)")
    if f0.ndim != 1:
        raise ValueError(f"f(x): expected a vector of shape (m,), got shape {f0.shape}")
    columns = []
    for j in range(len(x)):
        h = (step if step is not None else np.finfo(float).eps ** 0.2) * max(1.0, abs(x[j]))
        e = np.zeros_like(x)
        e[j] = h
        values = [v.finite_array(f(x + k * e), "f(x)") for k in (2, 1, -1, -2)]
        columns.append((-values[0] + 8 * values[1] - 8 * values[2] + values[3]) / (12 * h))
    return np.stack(columns, axis=-1)


def differential_map(dpsi, df_coordinates, dpsi_tilde) -> np.ndarray:
    """d_p f = d₀ψ̃ ∘ d₀f' ∘ (d₀ψ)⁻¹ : T_pM → T_f(p)N, as an ℓ × k matrix acting on ambient tangent vectors.

    Notes: Definition 1.2.6. ``dpsi`` (k × n) is d₀ψ of M's chart, ``df_coordinates`` (m × n) is d₀f' of the map
    in coordinates f' = φ̃ ∘ f ∘ ψ, ``dpsi_tilde`` (ℓ × m) is d₀ψ̃ of N's chart. (d₀ψ)⁻¹ is the inverse on the
    tangent space, the pseudo-inverse (d₀ψᵀ d₀ψ)⁻¹ d₀ψᵀ; ψ must be an immersion (rank n).

    Parameters
    ----------
    dpsi : (k, n) array
        d₀ψ of M's chart.
    df_coordinates : (m, n) array
        d₀f' in coordinates.
    dpsi_tilde : (ℓ, m) array
        d₀ψ̃ of N's chart.

    Returns
    -------
    (ℓ, k) array
        d_p f on ambient tangent vectors.
    """
    A = v.finite_array(dpsi, "dpsi")
    B = v.finite_array(df_coordinates, "df_coordinates")
    C = v.finite_array(dpsi_tilde, "dpsi_tilde")
    if A.ndim != 2 or B.ndim != 2 or C.ndim != 2 or B.shape[1] != A.shape[1] or C.shape[1] != B.shape[0]:
        raise ValueError(f"expected dpsi (k, n), df_coordinates (m, n), dpsi_tilde (ℓ, m); got {A.shape}, {B.shape}, "
                         f"{C.shape}")
    s = np.linalg.svd(A, compute_uv=False)
    if not s[-1] > SINGULAR_RTOL * s[0]:
        raise ValueError("dpsi: the chart is singular here (d₀ψ has rank < n): no tangent space")
    return C @ B @ np.linalg.pinv(A)


def tangent_basis(psi_u, psi_v) -> np.ndarray:
    """The basis {ψ_u, ψ_v} of T_pM, as ``(..., 2, 3)`` rows; ``ValueError`` where ψ_u × ψ_v = 0.

    Notes: Theorem 1.2.2 (the basis (∂ψ/∂x_i)₀ of T_pM) and Definition 1.2.5 (T_pM = d₀ψ(ℝ²)).

    Parameters
    ----------
    psi_u, psi_v : (..., 3) arrays
        The chart's first partial derivatives ψ_u, ψ_v (independent).

    Returns
    -------
    (..., 2, 3) array
        Rows ψ_u, ψ_v.

    Examples
    --------
    >>> # the cylinder ψ(u, v) = (2 cos u, 2 sin u, v) of radius 2, at u = 0
    >>> psi_u, psi_v = np.array([0.0, 2, 0]), np.array([0.0, 0, 1])
    >>> tangent_basis(psi_u, psi_v).tolist()  # the rows ψ_u, ψ_v
    [[0.0, 2.0, 0.0], [0.0, 0.0, 1.0]]
    """
    a, b, _ = _first(psi_u, psi_v)
    return np.stack([a, b], axis=-2)


def tangent_projector(psi_u, psi_v) -> np.ndarray:
    """The orthogonal projector P = I − N̂N̂ᵀ onto T_pM, ``(..., 3, 3)``: the chart-free form of the tangent plane.

    Notes: Theorem 1.2.1 — T_pM does not depend on the chart, so two parameterisations of the same surface give
    the same P at the same point. Definition 1.2.5.

    Parameters
    ----------
    psi_u, psi_v : (..., 3) arrays
        The chart's first partial derivatives ψ_u, ψ_v (independent).

    Returns
    -------
    (..., 3, 3) array
        P = I − N̂N̂ᵀ.

    Examples
    --------
    >>> # the cylinder ψ(u, v) = (2 cos u, 2 sin u, v) of radius 2, at u = 0
    >>> psi_u, psi_v = np.array([0.0, 2, 0]), np.array([0.0, 0, 1])
    >>> tangent_projector(psi_u, psi_v).tolist()  # I − N̂N̂ᵀ with N̂ = x̂
    [[0.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]
    """
    _, _, N = _first(psi_u, psi_v)
    return np.eye(3) - N[..., :, None] * N[..., None, :]


def gauss_map(psi_u, psi_v) -> np.ndarray:
    """N̂ = ψ_u × ψ_v / ‖ψ_u × ψ_v‖, a point of the unit sphere S² (the notes print S³).

    Notes: Definition 1.2.7 (docs/errata.md, E1.2-1).

    Parameters
    ----------
    psi_u, psi_v : (..., 3) arrays
        The chart's first partial derivatives ψ_u, ψ_v (independent).

    Returns
    -------
    (..., 3) array
        N̂.

    Examples
    --------
    >>> # the cylinder ψ(u, v) = (2 cos u, 2 sin u, v) of radius 2, at u = 0
    >>> psi_u, psi_v = np.array([0.0, 2, 0]), np.array([0.0, 0, 1])
    >>> gauss_map(psi_u, psi_v).tolist()  # ψ_u × ψ_v / ‖ψ_u × ψ_v‖: outward
    [1.0, 0.0, 0.0]
    """
    return _first(psi_u, psi_v)[2]


# --------------------------------------------------------------------------------------- §1.3 fundamental forms


def first_fundamental_form(psi_u, psi_v) -> np.ndarray:
    """g = [[E, F], [F, G]] = [[ψ_u·ψ_u, ψ_u·ψ_v], [ψ_v·ψ_u, ψ_v·ψ_v]], ``(..., 2, 2)``.

    Notes: Definition 1.3.1; I_p(x, y) = xᵀ g y, (ds)² = E du² + 2F du dv + G dv².

    Parameters
    ----------
    psi_u, psi_v : (..., 3) arrays
        The chart's first partial derivatives ψ_u, ψ_v (independent).

    Returns
    -------
    (..., 2, 2) array
        g, in units of length².

    Examples
    --------
    >>> # the cylinder ψ(u, v) = (2 cos u, 2 sin u, v) of radius 2, at u = 0
    >>> psi_u, psi_v = np.array([0.0, 2, 0]), np.array([0.0, 0, 1])
    >>> first_fundamental_form(psi_u, psi_v).tolist()  # [[E, F], [F, G]]
    [[4.0, 0.0], [0.0, 1.0]]
    """
    (a, b), m = _unit_jet(psi_u, psi_v)
    F = _dot(a, b)
    return _matrix(_dot(a, a), F, F, _dot(b, b)) * (m * m)[..., None, None]


def area_element(psi_u, psi_v) -> np.ndarray:
    """dA/(du dv) = √(EG − F²) = ‖ψ_u × ψ_v‖ (computed as the latter: no cancellation when EG ≈ F²).

    Notes: Definition 1.3.1 (the area element √det g).

    Parameters
    ----------
    psi_u, psi_v : (..., 3) arrays
        The chart's first partial derivatives ψ_u, ψ_v (independent).

    Returns
    -------
    (...) array
        √det g, in units of length².

    Examples
    --------
    >>> # the cylinder ψ(u, v) = (2 cos u, 2 sin u, v) of radius 2, at u = 0
    >>> psi_u, psi_v = np.array([0.0, 2, 0]), np.array([0.0, 0, 1])
    >>> float(area_element(psi_u, psi_v))  # √(EG − F²)
    2.0
    """
    (a, b), m = _unit_jet(psi_u, psi_v)
    return np.linalg.norm(np.cross(a, b), axis=-1) * m * m


def first_form_speed(psi_u, psi_v, du, dv) -> np.ndarray:
    """ds/dt = √(E u'² + 2F u'v' + G v'²) = √I(α', α') for a curve α(t) = (u(t), v(t)) in the chart.

    Notes: Definition 1.3.1 ((ds)² = E du² + 2F du dv + G dv²).

    Parameters
    ----------
    psi_u, psi_v : (..., 3) arrays
        The chart's first partial derivatives ψ_u, ψ_v (independent).
    du, dv : float or (...) arrays
        u'(t), v'(t).

    Returns
    -------
    (...) array
        ds/dt.

    Examples
    --------
    >>> # the cylinder ψ(u, v) = (2 cos u, 2 sin u, v) of radius 2, at u = 0
    >>> psi_u, psi_v = np.array([0.0, 2, 0]), np.array([0.0, 0, 1])
    >>> float(first_form_speed(psi_u, psi_v, 1.0, 0.0))  # around the circle at u' = 1: √E = r
    2.0
    """
    g = first_fundamental_form(psi_u, psi_v)
    w = np.stack(np.broadcast_arrays(v.finite_array(du, "du"), v.finite_array(dv, "dv")), -1)
    return np.sqrt(np.einsum("...i,...ij,...j->...", w, g, w))


def length_on_surface(surface: ParametricSurface, alpha: Callable, alpha_prime: Callable, t_range, *,
                      n: int = 64) -> float:
    """s = ∫ √(E u'² + 2F u'v' + G v'²) dt along α(t) = (u(t), v(t)), by n-point Gauss–Legendre quadrature.

    Notes: Definition 1.3.1 (arc length through the first fundamental form). ``alpha(t)`` and ``alpha_prime(t)``
    return the pairs (u, v) and (u', v') for an array t.

    Parameters
    ----------
    surface : ParametricSurface
        A chart with its jet (``jet(u, v)``).
    alpha : callable
        t ↦ (u(t), v(t)) for an array t.
    alpha_prime : callable
        t ↦ (u'(t), v'(t)).
    t_range : (2,) array
        [t0, t1].
    n : int
        Gauss–Legendre nodes.

    Returns
    -------
    float
        The length.
    """
    t0, t1 = v.finite_array(t_range, "t_range")
    t, w = _rule(n, float(t0), float(t1))
    u, vv = alpha(t)
    du, dv = alpha_prime(t)
    jet = surface.jet(u, vv)
    return float(w @ first_form_speed(jet.psi_u, jet.psi_v, du, dv))


def second_fundamental_form(psi_u, psi_v, psi_uu, psi_uv, psi_vv) -> np.ndarray:
    """L = [[e, f], [f, g]] = [[N̂·ψ_uu, N̂·ψ_uv], [N̂·ψ_vu, N̂·ψ_vv]], ``(..., 2, 2)``; II_p(x) = xᵀ L x.

    Notes: Definition 1.3.2. The notes' expansion ends "= −Σ x_i L_ij x_j", the opposite sign of their own
    II_p(x) = xᵀLx and L_ij = −N̂_j·ψ_i (docs/errata.md, E1.3-1); xᵀLx is right.

    Parameters
    ----------
    psi_u, psi_v : (..., 3) arrays
        The chart's first partial derivatives ψ_u, ψ_v (independent).
    psi_uu, psi_uv, psi_vv : (..., 3) arrays
        Its second partial derivatives.

    Returns
    -------
    (..., 2, 2) array
        L, in units of length.

    Examples
    --------
    >>> # the cylinder ψ(u, v) = (2 cos u, 2 sin u, v) of radius 2, at u = 0
    >>> psi_u, psi_v = np.array([0.0, 2, 0]), np.array([0.0, 0, 1])
    >>> psi_uu, psi_uv, psi_vv = np.array([-2.0, 0, 0]), np.zeros(3), np.zeros(3)
    >>> second_fundamental_form(psi_u, psi_v, psi_uu, psi_uv, psi_vv).tolist()  # [[L, M], [M, N]], L = ψ_uu · N̂
    [[-2.0, 0.0], [0.0, 0.0]]
    """
    _, _, N, (uu, uv, vv) = checked_second_order(psi_u, psi_v, psi_uu, psi_uv, psi_vv)
    f = _dot(N, uv)
    return _matrix(_dot(N, uu), f, f, _dot(N, vv))


def _forms(psi_u, psi_v, psi_uu, psi_uv, psi_vv):
    """g and L of the jet at size 1 (:func:`_unit_jet`), and m: the true forms are m² g and m L."""
    jet, m = _unit_jet(psi_u, psi_v, psi_uu, psi_uv, psi_vv)
    return first_fundamental_form(*jet[:2]), second_fundamental_form(*jet), m


def shape_operator(psi_u, psi_v, psi_uu, psi_uv, psi_vv) -> np.ndarray:
    """The matrix a = −g⁻¹L of the shape operator d_pN̂ in the basis (ψ_u, ψ_v): d_pN̂(x) = a x.

    Notes: Definition 1.3.2 (end of §1.3) and §1.2.2. The columns hold N̂_u and N̂_v in the basis:
    N̂_j = a_j¹ ψ_u + a_j² ψ_v; −L = g a (the notes' "−L_ij = Σ_ℓ a_i^ℓ g_ℓj" is its transpose, the same
    equation because g and L are symmetric).

    Parameters
    ----------
    psi_u, psi_v : (..., 3) arrays
        The chart's first partial derivatives ψ_u, ψ_v (independent).
    psi_uu, psi_uv, psi_vv : (..., 3) arrays
        Its second partial derivatives.

    Returns
    -------
    (..., 2, 2) array
        The matrix of d_pN̂ in the basis (ψ_u, ψ_v), in units of 1/length.

    Examples
    --------
    >>> # the cylinder ψ(u, v) = (2 cos u, 2 sin u, v) of radius 2, at u = 0
    >>> psi_u, psi_v = np.array([0.0, 2, 0]), np.array([0.0, 0, 1])
    >>> psi_uu, psi_uv, psi_vv = np.array([-2.0, 0, 0]), np.zeros(3), np.zeros(3)
    >>> (shape_operator(psi_u, psi_v, psi_uu, psi_uv, psi_vv) + 0.0).tolist()  # −g⁻¹L = [[2/4, 0], [0, 0]]
    [[0.5, 0.0], [0.0, 0.0]]
    """
    g, L, m = _forms(psi_u, psi_v, psi_uu, psi_uv, psi_vv)
    return -np.linalg.solve(g, L) / m[..., None, None]


# ------------------------------------------------------------------------------------------ §1.4 curvatures


def normal_curvature(psi_u, psi_v, psi_uu, psi_uv, psi_vv, direction) -> np.ndarray:
    """κ_n in the tangent direction x = x1 ψ_u + x2 ψ_v: κ_n = II(x)/I(x) = xᵀLx / xᵀgx.

    Notes: Definition 1.4.1 and Theorem 1.4.1 (κ_n(0) = II_p(x̂) for a unit x̂; any length here).
    ``direction`` is ``(..., 2)`` coordinates; ``ValueError`` for the zero direction.

    Parameters
    ----------
    psi_u, psi_v : (..., 3) arrays
        The chart's first partial derivatives ψ_u, ψ_v (independent).
    psi_uu, psi_uv, psi_vv : (..., 3) arrays
        Its second partial derivatives.
    direction : (..., 2) array
        Tangent coordinates (x1, x2), any non-zero length.

    Returns
    -------
    (...) array
        κ_n, in units of 1/length.

    Examples
    --------
    >>> # the cylinder ψ(u, v) = (2 cos u, 2 sin u, v) of radius 2, at u = 0
    >>> psi_u, psi_v = np.array([0.0, 2, 0]), np.array([0.0, 0, 1])
    >>> psi_uu, psi_uv, psi_vv = np.array([-2.0, 0, 0]), np.zeros(3), np.zeros(3)
    >>> float(normal_curvature(psi_u, psi_v, psi_uu, psi_uv, psi_vv, [1.0, 0]))  # along the circle: −1/r
    -0.5
    """
    g, L, m = _forms(psi_u, psi_v, psi_uu, psi_uv, psi_vv)
    x = v.vectors(direction, "direction", 2)
    x = x / _size(x)[..., None]  # κ_n does not depend on the direction's length
    Ix = np.einsum("...i,...ij,...j->...", x, g, x)
    v.nonzero_where(Ix > 0, "direction: the zero vector has no normal curvature")
    return np.einsum("...i,...ij,...j->...", x, L, x) / Ix / m


class PrincipalCurvatures(NamedTuple):
    """κ1 ≥ κ2 ``(...)`` and the unit principal directions e1, e2 ``(..., 3)`` (NaN at umbilics if asked)."""

    kappa1: np.ndarray
    kappa2: np.ndarray
    e1: np.ndarray
    e2: np.ndarray


def principal_curvatures(psi_u, psi_v, psi_uu, psi_uv, psi_vv, *, umbilic: Umbilic = "raise") -> PrincipalCurvatures:
    """κ1 ≥ κ2 and e1, e2: the eigen-pairs of the shape operator S = g⁻¹L (L x = κ g x), not of L alone.

    Notes: Definition 1.4.2. The notes say "the principal directions are the eigenvectors of the second
    fundamental form": that holds only where g = I (docs/errata.md, E1.4-1). Computed symmetrically: with
    g = C Cᵀ (Cholesky), C⁻¹ L C⁻ᵀ y = κ y and x = C⁻ᵀ y, so e1 ⟂ e2 in ℝ³ (I-orthogonal coordinates).

    Signs: e1·ψ_u > 0 (e1·ψ_v > 0 if e1 ⟂ ψ_u) and e2 = N̂ × e1, so (e1, e2, N̂) is right-handed. At an umbilic
    (κ1 − κ2 ≤ 1e-9 max(1, |κ|)) every direction is principal: ``ValueError``, or NaN directions with
    ``umbilic="nan"``.

    Parameters
    ----------
    psi_u, psi_v : (..., 3) arrays
        The chart's first partial derivatives ψ_u, ψ_v (independent).
    psi_uu, psi_uv, psi_vv : (..., 3) arrays
        Its second partial derivatives.
    umbilic : {"raise", "nan"}
        At an umbilic: raise, or NaN directions.

    Returns
    -------
    PrincipalCurvatures
        kappa1 ≥ kappa2 (...), e1, e2 (..., 3).

    Examples
    --------
    >>> # the cylinder ψ(u, v) = (2 cos u, 2 sin u, v) of radius 2, at u = 0
    >>> psi_u, psi_v = np.array([0.0, 2, 0]), np.array([0.0, 0, 1])
    >>> psi_uu, psi_uv, psi_vv = np.array([-2.0, 0, 0]), np.zeros(3), np.zeros(3)
    >>> k = principal_curvatures(psi_u, psi_v, psi_uu, psi_uv, psi_vv)
    >>> float(k.kappa1), float(k.kappa2)  # 0 along the rulings, −1/r about the axis (N̂ outward)
    (0.0, -0.5)
    """
    if umbilic not in ("raise", "nan"):
        raise ValueError(f"umbilic: expected 'raise' or 'nan', got {umbilic!r}")
    (a, b, uu, uv, vv), m = _unit_jet(psi_u, psi_v, psi_uu, psi_uv, psi_vv)  # κ at size 1, then / m
    g = first_fundamental_form(a, b)
    L = second_fundamental_form(a, b, uu, uv, vv)
    C = np.linalg.cholesky(g)
    Ci = np.linalg.inv(C)
    kappa, Y = np.linalg.eigh(Ci @ L @ np.swapaxes(Ci, -1, -2))
    X = np.swapaxes(Ci, -1, -2) @ Y  # columns: coordinate eigenvectors, ascending κ
    directions = X[..., 0, :, None] * a[..., None, :] + X[..., 1, :, None] * b[..., None, :]  # (..., 2, 3)
    directions /= np.linalg.norm(directions, axis=-1, keepdims=True)
    k1, k2 = kappa[..., 1], kappa[..., 0]
    e1 = directions[..., 1, :]
    # sign: e1·ψ_u > 0 (e1·ψ_v > 0 when e1 ⟂ ψ_u), and e2 = N̂ × e1 so that (e1, e2, N̂) is right-handed
    s = _dot(e1, a)
    s = np.where(np.abs(s) > 1e-12 * np.linalg.norm(a, axis=-1), s, _dot(e1, b))
    e1 = np.where((s < 0)[..., None], -e1, e1)
    e2 = np.cross(np.cross(a, b) / np.linalg.norm(np.cross(a, b), axis=-1, keepdims=True), e1)
    is_umbilic = k1 - k2 <= UMBILIC_RTOL * np.maximum(1.0, np.maximum(abs(k1), abs(k2)))
    if umbilic == "raise":
        v.nonzero_where(~is_umbilic, "umbilic point (κ1 = κ2): every tangent direction is principal")
    else:
        e1 = np.where(is_umbilic[..., None], np.nan, e1)
        e2 = np.where(is_umbilic[..., None], np.nan, e2)
    return PrincipalCurvatures(k1 / m, k2 / m, e1, e2)


def gaussian_curvature(psi_u, psi_v, psi_uu, psi_uv, psi_vv) -> np.ndarray:
    """K = κ1 κ2 = det(g⁻¹L) = (eg − f²)/(EG − F²) = det d_pN̂.

    Notes: Definition 1.4.3. Independent of the orientation of N̂.

    Parameters
    ----------
    psi_u, psi_v : (..., 3) arrays
        The chart's first partial derivatives ψ_u, ψ_v (independent).
    psi_uu, psi_uv, psi_vv : (..., 3) arrays
        Its second partial derivatives.

    Returns
    -------
    (...) array
        K, in units of 1/length².

    Examples
    --------
    >>> # the cylinder ψ(u, v) = (2 cos u, 2 sin u, v) of radius 2, at u = 0
    >>> psi_u, psi_v = np.array([0.0, 2, 0]), np.array([0.0, 0, 1])
    >>> psi_uu, psi_uv, psi_vv = np.array([-2.0, 0, 0]), np.zeros(3), np.zeros(3)
    >>> float(gaussian_curvature(psi_u, psi_v, psi_uu, psi_uv, psi_vv))  # a developable surface
    0.0
    """
    g, L, m = _forms(psi_u, psi_v, psi_uu, psi_uv, psi_vv)
    return np.linalg.det(L) / np.linalg.det(g) / m / m


def mean_curvature(psi_u, psi_v, psi_uu, psi_uv, psi_vv) -> np.ndarray:
    """H = (κ1 + κ2)/2 = ½ tr(g⁻¹L) = (eG − 2fF + gE) / (2(EG − F²)) = −½ tr d_pN̂.

    Notes: Definition 1.4.3. Changes sign with the orientation of N̂ (negative on a sphere with outward N̂).

    Parameters
    ----------
    psi_u, psi_v : (..., 3) arrays
        The chart's first partial derivatives ψ_u, ψ_v (independent).
    psi_uu, psi_uv, psi_vv : (..., 3) arrays
        Its second partial derivatives.

    Returns
    -------
    (...) array
        H, in units of 1/length.

    Examples
    --------
    >>> # the cylinder ψ(u, v) = (2 cos u, 2 sin u, v) of radius 2, at u = 0
    >>> psi_u, psi_v = np.array([0.0, 2, 0]), np.array([0.0, 0, 1])
    >>> psi_uu, psi_uv, psi_vv = np.array([-2.0, 0, 0]), np.zeros(3), np.zeros(3)
    >>> float(mean_curvature(psi_u, psi_v, psi_uu, psi_uv, psi_vv))  # (κ₁ + κ₂)/2 = −1/(2r)
    -0.25
    """
    g, L, m = _forms(psi_u, psi_v, psi_uu, psi_uv, psi_vv)
    return 0.5 * np.trace(np.linalg.solve(g, L), axis1=-2, axis2=-1) / m


def euler_formula(kappa1, kappa2, theta) -> np.ndarray:
    """κ_n(θ) = κ1 cos²θ + κ2 sin²θ, θ the angle from the principal direction e1 (e1 ⟂ e2).

    Notes: Theorem 1.4.2.

    Parameters
    ----------
    kappa1, kappa2 : float or (...) arrays
        The principal curvatures.
    theta : float or (...) array
        The angle from e1.

    Returns
    -------
    (...) array
        κ_n(θ).

    Examples
    --------
    >>> # a saddle (κ₁ = 1, κ₂ = −1): κ_n = 0 halfway between its principal directions
    >>> round(float(euler_formula(1.0, -1.0, np.pi / 4)), 12) + 0.0
    0.0
    """
    k1 = v.finite_array(kappa1, "kappa1")
    k2 = v.finite_array(kappa2, "kappa2")
    t = v.finite_array(theta, "theta")
    return k1 * np.cos(t) ** 2 + k2 * np.sin(t) ** 2


def mean_of_normal_curvatures(psi_u, psi_v, psi_uu, psi_uv, psi_vv) -> np.ndarray:
    """(1/2π) ∫₀^2π κ_n(θ) dθ over the unit tangent directions, which equals H.

    Notes: Definition 1.4.3 (H = (1/2π) ∫ κ_n(θ) dθ). κ_n(θ) is a trigonometric polynomial of degree 2 in θ, so
    the 8-point trapezoid rule over an orthonormal tangent frame (ψ_u/‖ψ_u‖, N̂ × that) is exact.

    Parameters
    ----------
    psi_u, psi_v : (..., 3) arrays
        The chart's first partial derivatives ψ_u, ψ_v (independent).
    psi_uu, psi_uv, psi_vv : (..., 3) arrays
        Its second partial derivatives.

    Returns
    -------
    (...) array
        (1/2π) ∫ κ_n dθ = H.

    Examples
    --------
    >>> # the cylinder ψ(u, v) = (2 cos u, 2 sin u, v) of radius 2, at u = 0
    >>> psi_u, psi_v = np.array([0.0, 2, 0]), np.array([0.0, 0, 1])
    >>> psi_uu, psi_uv, psi_vv = np.array([-2.0, 0, 0]), np.zeros(3), np.zeros(3)
    >>> float(mean_of_normal_curvatures(psi_u, psi_v, psi_uu, psi_uv, psi_vv))  # H = −1/(2r)
    -0.25
    """
    (a, b, uu, uv, vv), m = _unit_jet(psi_u, psi_v, psi_uu, psi_uv, psi_vv)  # at size 1, then / m
    N = _first(a, b)[2]
    t1 = a / np.linalg.norm(a, axis=-1, keepdims=True)
    t2 = np.cross(N, t1)
    g = first_fundamental_form(a, b)
    # coordinates of t1 and t2 in the basis (ψ_u, ψ_v): solve g x = (t·ψ_u, t·ψ_v)
    c1 = np.linalg.solve(g, np.stack([_dot(t1, a), _dot(t1, b)], -1)[..., None])[..., 0]
    c2 = np.linalg.solve(g, np.stack([_dot(t2, a), _dot(t2, b)], -1)[..., None])[..., 0]
    theta = 2 * np.pi * np.arange(8) / 8
    x = np.cos(theta)[:, None] * c1[..., None, :] + np.sin(theta)[:, None] * c2[..., None, :]
    expand = [np.asarray(z)[..., None, :] for z in (a, b, uu, uv, vv)]
    return np.mean(normal_curvature(*expand, x), axis=-1) / m


# ------------------------------------------------------------------------- intrinsic geometry, Laplace–Beltrami


def christoffel_symbols(psi_u, psi_v, psi_uu, psi_uv, psi_vv) -> np.ndarray:
    """Γᵏᵢⱼ = g^{kℓ} ψ_ij·ψ_ℓ (the tangential part of ψ_ij), as ``(..., 2, 2, 2)`` indexed [k, i, j].

    Notes: §1.5.2 (the geodesic equation u_k'' + Γᵏᵢⱼ u_i' u_j' = 0 makes κ_g = 0, Def 1.5.4).

    Parameters
    ----------
    psi_u, psi_v : (..., 3) arrays
        The chart's first partial derivatives ψ_u, ψ_v (independent).
    psi_uu, psi_uv, psi_vv : (..., 3) arrays
        Its second partial derivatives.

    Returns
    -------
    (..., 2, 2, 2) array
        Γ[k, i, j].

    Examples
    --------
    >>> # the cylinder ψ(u, v) = (2 cos u, 2 sin u, v) of radius 2, at u = 0
    >>> psi_u, psi_v = np.array([0.0, 2, 0]), np.array([0.0, 0, 1])
    >>> psi_uu, psi_uv, psi_vv = np.array([-2.0, 0, 0]), np.zeros(3), np.zeros(3)
    >>> float(np.abs(christoffel_symbols(psi_u, psi_v, psi_uu, psi_uv, psi_vv)).max())  # a cylinder is flat: Γ = 0
    0.0
    """
    (a, b, uu, uv, vv), _ = _unit_jet(psi_u, psi_v, psi_uu, psi_uv, psi_vv)  # Γ does not depend on the size
    g = first_fundamental_form(a, b)
    second = np.stack([np.stack([uu, uv], -2), np.stack([uv, vv], -2)], -3)  # (..., i, j, 3)
    basis = np.stack([a, b], -2)  # (..., l, 3)
    lowered = np.einsum("...ijx,...lx->...lij", second, basis)
    return np.einsum("...kl,...lij->...kij", np.linalg.inv(g), lowered)


def christoffel_symbols_from_metric(g, g_u, g_v) -> np.ndarray:
    """Γᵏᵢⱼ = ½ g^{kℓ} (∂_i g_jℓ + ∂_j g_iℓ − ∂_ℓ g_ij) from I and its derivatives alone (intrinsic).

    Notes: §1.5.2; the same symbols as :func:`christoffel_symbols`, without the embedding. ``g``, ``g_u``,
    ``g_v`` are ``(..., 2, 2)`` (g positive definite).

    Parameters
    ----------
    g : (..., 2, 2) array
        The first fundamental form.
    g_u, g_v : (..., 2, 2) arrays
        Its partial derivatives.

    Returns
    -------
    (..., 2, 2, 2) array
        Γ[k, i, j].

    Examples
    --------
    >>> # the plane in polar coordinates: E = 1, F = 0, G = r²; at r = 2, Γʳ_θθ = −r, Γ^θ_rθ = 1/r
    >>> g = np.array([[1.0, 0], [0, 4]]); g_u = np.array([[0.0, 0], [0, 4]]); g_v = np.zeros((2, 2))
    >>> G = christoffel_symbols_from_metric(g, g_u, g_v)
    >>> float(G[0, 1, 1]), float(G[1, 0, 1])
    (-2.0, 0.5)
    """
    g = v.finite_array(g, "g")
    dg = np.stack([v.finite_array(g_u, "g_u"), v.finite_array(g_v, "g_v")], -3)  # (..., m, i, j): ∂_m g_ij
    if g.shape[-2:] != (2, 2) or dg.shape[-3:] != (2, 2, 2) or dg.shape[:-3] != g.shape[:-2]:
        raise ValueError(f"g, g_u, g_v: expected three (..., 2, 2) arrays of one shape, got {g.shape}, {dg.shape}")
    v.nonzero_where(np.linalg.det(g) > 0, "g: expected a positive definite first fundamental form")
    lowered = 0.5 * (np.einsum("...ijl->...lij", dg) + np.einsum("...jil->...lij", dg) - dg)  # [l, i, j]
    return np.einsum("...kl,...lij->...kij", np.linalg.inv(g), lowered)


def brioschi_gaussian_curvature(E, F, G, E_u, E_v, F_u, F_v, G_u, G_v, E_vv, F_uv, G_uu) -> np.ndarray:
    """K from the first fundamental form alone (Brioschi's formula; Gauss's Theorema Egregium):

    K = (det A − det B) / (EG − F²)², A = [[−E_vv/2 + F_uv − G_uu/2, E_u/2, F_u − E_v/2],
    [F_v − G_u/2, E, F], [G_v/2, F, G]], B = [[0, E_v/2, G_u/2], [E_v/2, E, F], [G_u/2, F, G]].

    Notes: Definition 1.4.3 (K), computed intrinsically — equal to det(g⁻¹L), a strong check of both.

    Parameters
    ----------
    E, F, G : float or (...) arrays
        The first fundamental form's coefficients.
    E_u, E_v, F_u, F_v, G_u, G_v : float or (...) arrays
        Their first derivatives.
    E_vv, F_uv, G_uu : float or (...) arrays
        The second derivatives Brioschi's formula needs.

    Returns
    -------
    (...) array
        K.

    Examples
    --------
    >>> # the plane in polar coordinates (E = 1, F = 0, G = r², at r = 2): K = 0
    >>> float(brioschi_gaussian_curvature(1.0, 0.0, 4.0, 0.0, 0.0, 0.0, 0.0, 4.0, 0.0, 0.0, 0.0, 2.0))
    0.0
    """
    names = ("E", "F", "G", "E_u", "E_v", "F_u", "F_v", "G_u", "G_v", "E_vv", "F_uv", "G_uu")
    E, F, G, Eu, Ev, Fu, Fv, Gu, Gv, Evv, Fuv, Guu = np.broadcast_arrays(
        *(v.finite_array(x, name) for x, name in zip((E, F, G, E_u, E_v, F_u, F_v, G_u, G_v, E_vv, F_uv, G_uu),
                                                     names)))
    det_g = E * G - F * F
    v.nonzero_where(det_g > 0, "E, F, G: expected EG − F² > 0 (a regular chart)")

    def det3(m):
        return np.linalg.det(np.moveaxis(np.array(m), (0, 1), (-2, -1)))

    A = [[-Evv / 2 + Fuv - Guu / 2, Eu / 2, Fu - Ev / 2], [Fv - Gu / 2, E, F], [Gv / 2, F, G]]
    zero = np.zeros_like(E)
    B = [[zero, Ev / 2, Gu / 2], [Ev / 2, E, F], [Gu / 2, F, G]]
    return (det3(A) - det3(B)) / det_g**2


def laplace_beltrami(f_u, f_v, f_uu, f_uv, f_vv, psi_u, psi_v, psi_uu, psi_uv, psi_vv) -> np.ndarray:
    """Δ_M f = g^{ij} (f_ij − Γᵏᵢⱼ f_k) = (1/√det g) ∂_i(√det g g^{ij} ∂_j f) in the chart's coordinates.

    Notes: Definition 1.6.1 (Δ_M f = div_M ∇_M f). ``f_*`` are the partial derivatives of f ∘ ψ, ``(..., d)``
    for a d-vector-valued f (d = 1 for a scalar).

    Parameters
    ----------
    f_u, f_v, f_uu, f_uv, f_vv : (..., d) arrays
        Partial derivatives of f ∘ ψ.
    psi_u, psi_v : (..., 3) arrays
        The chart's first partial derivatives ψ_u, ψ_v (independent).
    psi_uu, psi_uv, psi_vv : (..., 3) arrays
        Its second partial derivatives.

    Returns
    -------
    (..., d) array
        Δ_M f.
    """
    Gamma = christoffel_symbols(psi_u, psi_v, psi_uu, psi_uv, psi_vv)
    (a, b), m = _unit_jet(psi_u, psi_v)
    g_inv = np.linalg.inv(first_fundamental_form(a, b))  # at size 1: the true g⁻¹ is this / m²
    fu, fv, fuu, fuv, fvv = (v.vectors(x, name, None) for x, name in
                             ((f_u, "f_u"), (f_v, "f_v"), (f_uu, "f_uu"), (f_uv, "f_uv"), (f_vv, "f_vv")))
    v.same_leading_shape(f_u=fu, f_v=fv, f_uu=fuu, f_uv=fuv, f_vv=fvv)
    hessian = np.stack([np.stack([fuu, fuv], -2), np.stack([fuv, fvv], -2)], -3)  # (..., i, j, d)
    gradient = np.stack([fu, fv], -2)  # (..., k, d)
    covariant = hessian - np.einsum("...kij,...kd->...ijd", Gamma, gradient)
    return np.einsum("...ij,...ijd->...d", g_inv, covariant) / m[..., None] / m[..., None]


def laplace_beltrami_of_position(psi_u, psi_v, psi_uu, psi_uv, psi_vv) -> np.ndarray:
    """Δ_M x for the position x = ψ: equals 2H N̂ with the notes' κ_n convention (the notes print −2H N̂).

    Notes: Theorem 1.6.1 (docs/errata.md, E1.6-1). g^{ij}(ψ_ij − Γᵏᵢⱼ ψ_k) keeps the normal part of ψ_ij:
    g^{ij} L_ij N̂ = tr(g⁻¹L) N̂ = 2H N̂.

    Parameters
    ----------
    psi_u, psi_v : (..., 3) arrays
        The chart's first partial derivatives ψ_u, ψ_v (independent).
    psi_uu, psi_uv, psi_vv : (..., 3) arrays
        Its second partial derivatives.

    Returns
    -------
    (..., 3) array
        Δ_M x = 2H N̂.

    Examples
    --------
    >>> # the cylinder ψ(u, v) = (2 cos u, 2 sin u, v) of radius 2, at u = 0
    >>> psi_u, psi_v = np.array([0.0, 2, 0]), np.array([0.0, 0, 1])
    >>> psi_uu, psi_uv, psi_vv = np.array([-2.0, 0, 0]), np.zeros(3), np.zeros(3)
    >>> laplace_beltrami_of_position(psi_u, psi_v, psi_uu, psi_uv, psi_vv).tolist()  # 2H N̂ = −(1/r) x̂
    [-0.5, 0.0, 0.0]
    """
    return laplace_beltrami(psi_u, psi_v, psi_uu, psi_uv, psi_vv, psi_u, psi_v, psi_uu, psi_uv, psi_vv)


# ------------------------------------------------------------------------------------- §1.5 curves on surfaces


class SurfaceCurveJet(NamedTuple):
    """γ', γ'' and N̂, N̂' (= dN̂/dt) along γ(t) = ψ(u(t), v(t)), each ``(..., 3)``."""

    gamma_1: np.ndarray
    gamma_2: np.ndarray
    normal: np.ndarray
    normal_1: np.ndarray


def curve_on_surface(psi_u, psi_v, psi_uu, psi_uv, psi_vv, du, dv, ddu, ddv) -> SurfaceCurveJet:
    """The jet of γ(t) = ψ(u(t), v(t)) from the surface's derivatives and the parameter curve's:

    γ' = u'ψ_u + v'ψ_v, γ'' = u'²ψ_uu + 2u'v'ψ_uv + v'²ψ_vv + u''ψ_u + v''ψ_v, N̂' = d_pN̂(u', v') = [ψ_u ψ_v] a (u', v')
    with a = −g⁻¹L (the shape operator).

    Notes: §1.3 (γ' = (d ψ)(u', v'), the chain rule) and §1.5, for Defs 1.5.1–1.5.3.

    Parameters
    ----------
    psi_u, psi_v : (..., 3) arrays
        The chart's first partial derivatives ψ_u, ψ_v (independent).
    psi_uu, psi_uv, psi_vv : (..., 3) arrays
        Its second partial derivatives.
    du, dv : float or (...) arrays
        u'(t), v'(t).
    ddu, ddv : float or (...) arrays
        u''(t), v''(t).

    Returns
    -------
    SurfaceCurveJet
        gamma_1, gamma_2, normal, normal_1, each (..., 3).
    """
    a, b, N, (uu, uv, vv) = checked_second_order(psi_u, psi_v, psi_uu, psi_uv, psi_vv)
    lead = a.shape[:-1]
    du, dv, ddu, ddv = (np.broadcast_to(v.finite_array(x, name), lead) for x, name in
                        ((du, "du"), (dv, "dv"), (ddu, "ddu"), (ddv, "ddv")))
    e = lambda x: x[..., None]  # noqa: E731
    gamma_1 = e(du) * a + e(dv) * b
    gamma_2 = e(du * du) * uu + 2 * e(du * dv) * uv + e(dv * dv) * vv + e(ddu) * a + e(ddv) * b
    coefficients = np.einsum("...ij,...j->...i", shape_operator(a, b, uu, uv, vv), np.stack([du, dv], -1))
    normal_1 = e(coefficients[..., 0]) * a + e(coefficients[..., 1]) * b
    return SurfaceCurveJet(gamma_1, gamma_2, N, normal_1)


class DarbouxFrame(NamedTuple):
    """T̂, Û = N̂ × T̂, N̂, each ``(..., 3)``: a right-handed orthonormal frame along the curve."""

    T: np.ndarray
    U: np.ndarray
    N: np.ndarray


def _tangent_curve(gamma_1, normal):
    d1 = v.vectors(gamma_1, "gamma_1", 3)
    N = v.unit_vectors(normal, "normal", 3)
    v.same_leading_shape(gamma_1=d1, normal=N)
    s = np.linalg.norm(d1, axis=-1)
    v.nonzero_where(s > 0, "gamma_1: zero speed (γ' = 0): the curve has no tangent")
    T = d1 / s[..., None]
    v.nonzero_where(np.abs(_dot(T, N)) <= 1e-9, "gamma_1: γ' is not tangent to the surface (γ'·N̂ ≠ 0)")
    return d1, s, T, N


def darboux_frame(gamma_1, normal) -> DarbouxFrame:
    """{T̂, Û, N̂} with T̂ = γ'/‖γ'‖, Û = N̂ × T̂ (so N̂ = T̂ × Û and T̂ = Û × N̂).

    Notes: Definition 1.5.1. ``normal`` is the Gauss map at γ(t); γ' must be tangent to it.

    Parameters
    ----------
    gamma_1 : (..., 3) array
        γ' of a curve on the surface (tangent to it).
    normal : (..., 3) array
        The unit surface normal N̂ at γ(t).

    Returns
    -------
    DarbouxFrame
        T, U, N, each (..., 3).

    Examples
    --------
    >>> # the equator γ(t) = (cos t, sin t, 0) of the unit sphere at t = 0, N̂ = γ
    >>> gamma_1, gamma_2, normal = np.array([0.0, 1, 0]), np.array([-1.0, 0, 0]), np.array([1.0, 0, 0])
    >>> frame = darboux_frame(gamma_1, normal)
    >>> frame.T.tolist(), (frame.U + 0.0).tolist()  # Û = N̂ × T̂ = ẑ
    ([0.0, 1.0, 0.0], [0.0, 0.0, 1.0])
    """
    _, _, T, N = _tangent_curve(gamma_1, normal)
    return DarbouxFrame(T, np.cross(N, T), N)


def curve_normal_curvature(gamma_1, gamma_2, normal) -> np.ndarray:
    """κ_n = T̂'·N̂ / s' = γ''·N̂ / s'² along a curve on the surface.

    Notes: Definition 1.4.1 (equal to II(T̂) by Thm 1.4.1).

    Parameters
    ----------
    gamma_1 : (..., 3) array
        γ' of a curve on the surface (tangent to it).
    normal : (..., 3) array
        The unit surface normal N̂ at γ(t).
    gamma_2 : (..., 3) array
        γ''.

    Returns
    -------
    (...) array
        κ_n.

    Examples
    --------
    >>> # the equator γ(t) = (cos t, sin t, 0) of the unit sphere at t = 0, N̂ = γ
    >>> gamma_1, gamma_2, normal = np.array([0.0, 1, 0]), np.array([-1.0, 0, 0]), np.array([1.0, 0, 0])
    >>> float(curve_normal_curvature(gamma_1, gamma_2, normal))  # a great circle: κ_n = −1 (N̂ outward)
    -1.0
    """
    d1, s, _, N = _tangent_curve(gamma_1, normal)
    d2 = v.vectors(gamma_2, "gamma_2", 3)
    v.same_leading_shape(gamma_1=d1, gamma_2=d2)
    return _dot(d2, N) / s**2


def geodesic_curvature(gamma_1, gamma_2, normal) -> np.ndarray:
    """κ_g = [T̂', N̂, T̂] / s' = T̂'·Û / s' = γ''·(N̂ × T̂) / s'².

    Notes: Definition 1.5.2. κ_s² = κ_n² + κ_g².

    Parameters
    ----------
    gamma_1 : (..., 3) array
        γ' of a curve on the surface (tangent to it).
    normal : (..., 3) array
        The unit surface normal N̂ at γ(t).
    gamma_2 : (..., 3) array
        γ''.

    Returns
    -------
    (...) array
        κ_g.

    Examples
    --------
    >>> # the equator γ(t) = (cos t, sin t, 0) of the unit sphere at t = 0, N̂ = γ
    >>> gamma_1, gamma_2, normal = np.array([0.0, 1, 0]), np.array([-1.0, 0, 0]), np.array([1.0, 0, 0])
    >>> float(geodesic_curvature(gamma_1, gamma_2, normal)) + 0.0  # a great circle is a geodesic
    0.0
    """
    d1, s, T, N = _tangent_curve(gamma_1, normal)
    d2 = v.vectors(gamma_2, "gamma_2", 3)
    v.same_leading_shape(gamma_1=d1, gamma_2=d2)
    return _dot(d2, np.cross(N, T)) / s**2


def geodesic_torsion(gamma_1, normal, normal_1) -> np.ndarray:
    """τ_g = Û'·N̂ / s' = −Û·N̂' / s' (Û·N̂ = 0), with N̂' = dN̂/dt along the curve.

    Notes: Definition 1.5.3. (The notes' "rate of change N̂' in the direction Û" is −s'τ_g.)

    Parameters
    ----------
    gamma_1 : (..., 3) array
        γ' of a curve on the surface (tangent to it).
    normal : (..., 3) array
        The unit surface normal N̂ at γ(t).
    normal_1 : (..., 3) array
        dN̂/dt along the curve.

    Returns
    -------
    (...) array
        τ_g.

    Examples
    --------
    >>> # along the equator N̂ = γ, so N̂' = γ' = T̂ and τ_g = −Û·N̂'/s' = 0
    >>> float(geodesic_torsion([0.0, 1, 0], [1.0, 0, 0], [0.0, 1, 0])) + 0.0
    0.0
    """
    d1, s, T, N = _tangent_curve(gamma_1, normal)
    dN = v.vectors(normal_1, "normal_1", 3)
    v.same_leading_shape(gamma_1=d1, normal_1=dN)
    return -_dot(np.cross(N, T), dN) / s


def darboux_matrix(kappa_g, kappa_n, tau_g, speed) -> np.ndarray:
    """s' [[0, κ_g, κ_n], [−κ_g, 0, τ_g], [−κ_n, −τ_g, 0]], so that d/dt [T̂; Û; N̂] = this @ [T̂; Û; N̂].

    Notes: §1.5.1 (the Darboux equations, after Def 1.5.3).

    Parameters
    ----------
    kappa_g, kappa_n, tau_g, speed : float or (...) arrays
        κ_g, κ_n, τ_g and s'.

    Returns
    -------
    (..., 3, 3) array
        Skew-symmetric.

    Examples
    --------
    >>> (darboux_matrix(0.0, -1.0, 0.0, 1.0) + 0.0).tolist()  # the equator of the unit sphere
    [[0.0, 0.0, -1.0], [0.0, 0.0, 0.0], [1.0, 0.0, 0.0]]
    """
    kg, kn, tg, s = np.broadcast_arrays(*(v.finite_array(x, name) for x, name in
                                          ((kappa_g, "kappa_g"), (kappa_n, "kappa_n"), (tau_g, "tau_g"),
                                           (speed, "speed"))))
    z = np.zeros_like(kg)
    return s[..., None, None] * np.stack([np.stack([z, kg, kn], -1), np.stack([-kg, z, tg], -1),
                                          np.stack([-kn, -tg, z], -1)], -2)


def is_geodesic(gamma_1, gamma_2, normal, *, atol: float = 1e-9) -> np.ndarray:
    """Whether κ_g = 0 (to ``atol`` · max(1, κ_s)) at each point: the geodesic test.

    Notes: Definition 1.5.4.

    Parameters
    ----------
    gamma_1 : (..., 3) array
        γ' of a curve on the surface (tangent to it).
    normal : (..., 3) array
        The unit surface normal N̂ at γ(t).
    gamma_2 : (..., 3) array
        γ''.
    atol : float
        The tolerance, relative to max(1, κ_s).

    Returns
    -------
    (...) bool array

    Examples
    --------
    >>> # the equator γ(t) = (cos t, sin t, 0) of the unit sphere at t = 0, N̂ = γ
    >>> gamma_1, gamma_2, normal = np.array([0.0, 1, 0]), np.array([-1.0, 0, 0]), np.array([1.0, 0, 0])
    >>> bool(is_geodesic(gamma_1, gamma_2, normal))
    True
    """
    kg = geodesic_curvature(gamma_1, gamma_2, normal)
    d1 = np.asarray(gamma_1, dtype=np.float64)
    d2 = np.asarray(gamma_2, dtype=np.float64)
    s = np.linalg.norm(d1, axis=-1)
    kappa = np.linalg.norm(np.cross(d1, d2), axis=-1) / s**3
    return np.abs(kg) <= v.positive_scalar(atol, "atol") * np.maximum(1.0, kappa)


# ------------------------------------------------------------------------- surfaces as callables, integrals


class SurfaceJet(NamedTuple):
    """ψ and its partial derivatives at some (u, v), each ``(..., 3)``."""

    psi: np.ndarray
    psi_u: np.ndarray
    psi_v: np.ndarray
    psi_uu: np.ndarray
    psi_uv: np.ndarray
    psi_vv: np.ndarray

    @property
    def second(self) -> tuple[np.ndarray, ...]:
        """(ψ_u, ψ_v, ψ_uu, ψ_uv, ψ_vv): the arguments of the second-order functions of this module."""
        return self.psi_u, self.psi_v, self.psi_uu, self.psi_uv, self.psi_vv


@dataclass(frozen=True)
class ParametricSurface:
    """ψ(u, v) with its first and second partial derivatives as vectorised callables ``(u, v) -> (..., 3)``.

    Build one from a formula with ``fgraphics.symbolic.SymbolicSurface(...).numeric()``.
    """

    psi: Callable
    psi_u: Callable
    psi_v: Callable
    psi_uu: Callable
    psi_uv: Callable
    psi_vv: Callable

    def jet(self, u, v) -> SurfaceJet:
        u, w = np.broadcast_arrays(np.asarray(u, dtype=np.float64), np.asarray(v, dtype=np.float64))
        parts = [np.broadcast_to(np.asarray(f(u, w), dtype=np.float64), u.shape + (3,))
                 for f in (self.psi, self.psi_u, self.psi_v, self.psi_uu, self.psi_uv, self.psi_vv)]
        return SurfaceJet(*parts)


class Geodesic(NamedTuple):
    """A geodesic sampled at ``t``: parameters ``u``, ``v``, their rates ``du``, ``dv``, and the points ``x``."""

    t: np.ndarray
    u: np.ndarray
    v: np.ndarray
    du: np.ndarray
    dv: np.ndarray
    x: np.ndarray


def geodesic(surface: ParametricSurface, u0, v0, du0, dv0, t_end, *, n: int = 101, rtol: float = 1e-12,
             atol: float = 1e-12) -> Geodesic:
    """Integrate the geodesic equation u_k'' = −Γᵏᵢⱼ u_i' u_j' from (u0, v0) with velocity (du0, dv0) to t_end.

    Notes: Definition 1.5.4 and Theorem 1.5.1. The solutions have κ_g = 0 and constant speed. scipy's
    ``solve_ivp`` (DOP853, ``rtol``, ``atol``), sampled at ``n`` equally spaced t. Geodesics are only *locally*
    length-minimising: a great circle beyond the antipode is a geodesic and not the shortest path (the notes'
    Thm 1.5.1 says "if and only if": docs/errata.md, E1.5-1). ``ValueError`` if the path meets a singular point.

    Parameters
    ----------
    surface : ParametricSurface
        A chart with its jet (``jet(u, v)``).
    u0, v0 : float
        The start in the chart.
    du0, dv0 : float
        The initial velocity in the chart.
    t_end : float
        The parameter to integrate to.
    n : int
        Samples of the solution.
    rtol, atol : float
        solve_ivp's tolerances.

    Returns
    -------
    Geodesic
        t, u, v, du, dv (n,) and the points x (n, 3).
    """
    from scipy.integrate import solve_ivp

    start = [v.finite_scalar(x, name) for x, name in ((u0, "u0"), (v0, "v0"), (du0, "du0"), (dv0, "dv0"))]
    t_end = v.finite_scalar(t_end, "t_end")
    if start[2] == 0 and start[3] == 0:
        raise ValueError("du0, dv0: a geodesic needs a non-zero initial velocity")

    def rhs(_, y):
        jet = surface.jet(y[0], y[1])
        Gamma = christoffel_symbols(*jet.second)
        w = y[2:]
        return np.r_[w, -np.einsum("kij,i,j->k", Gamma, w, w)]

    t = np.linspace(0.0, t_end, n)
    solution = solve_ivp(rhs, (0.0, t_end), start, method="DOP853", t_eval=t, rtol=rtol, atol=atol)
    if not solution.success:
        raise ValueError(f"geodesic: the integration failed ({solution.message})")
    u, w, du, dv = solution.y
    return Geodesic(t, u, w, du, dv, surface.jet(u, w).psi)


def _rule(n: int, lo: float, hi: float):
    x, w = np.polynomial.legendre.leggauss(n)
    return 0.5 * (hi - lo) * x + 0.5 * (hi + lo), 0.5 * (hi - lo) * w


def surface_integral(surface: ParametricSurface, integrand: Callable[[SurfaceJet], np.ndarray], u_range, v_range,
                     *, n: int = 64) -> float:
    """∫∫ f dA = ∫∫ f(u, v) √(EG − F²) du dv over [u0, u1] × [v0, v1], by n × n Gauss–Legendre quadrature.

    Notes: Definition 1.3.1 (dA = √det g du dv). ``integrand(jet)`` returns the values of f at the nodes;
    the nodes avoid the rectangle's edges (a sphere's poles). Spectrally accurate for smooth integrands.

    Parameters
    ----------
    surface : ParametricSurface
        A chart with its jet (``jet(u, v)``).
    integrand : callable
        SurfaceJet ↦ the values of f at the nodes.
    u_range, v_range : (2,) arrays
        [u0, u1] and [v0, v1].
    n : int
        Gauss–Legendre nodes per direction.

    Returns
    -------
    float
    """
    (u0, u1), (v0, v1) = (tuple(v.finite_array(r, name)) for r, name in ((u_range, "u_range"), (v_range, "v_range")))
    if isinstance(n, bool) or not isinstance(n, (int, np.integer)) or n < 1:
        raise ValueError(f"n: expected a positive integer, got {n!r}")
    (u, wu), (w, wv) = _rule(n, u0, u1), _rule(n, v0, v1)
    U, W = np.meshgrid(u, w, indexing="ij")
    jet = surface.jet(U, W)
    values = v.finite_array(integrand(jet), "integrand")
    return float(np.einsum("i,j,ij->", wu, wv, values * area_element(jet.psi_u, jet.psi_v)))


def surface_area(surface: ParametricSurface, u_range, v_range, *, n: int = 64) -> float:
    """A = ∫∫ ‖ψ_u × ψ_v‖ du dv = ∫∫ √(EG − F²) du dv.

    Notes: Definition 1.3.1 (area).

    Parameters
    ----------
    surface : ParametricSurface
        A chart with its jet (``jet(u, v)``).
    u_range, v_range : (2,) arrays
        [u0, u1] and [v0, v1].
    n : int
        Gauss–Legendre nodes per direction.

    Returns
    -------
    float
        ∫∫ dA.

    Examples
    --------
    >>> # the unit sphere ψ(u, v) = (cos u sin v, sin u sin v, cos v), u ∈ [0, 2π], v ∈ [0, π]
    >>> c, s = np.cos, np.sin
    >>> sphere = ParametricSurface(lambda u, v: np.stack([c(u) * s(v), s(u) * s(v), c(v) + 0 * u], -1),
    ...     lambda u, v: np.stack([-s(u) * s(v), c(u) * s(v), 0 * u], -1),
    ...     lambda u, v: np.stack([c(u) * c(v), s(u) * c(v), -s(v) + 0 * u], -1),
    ...     lambda u, v: np.stack([-c(u) * s(v), -s(u) * s(v), 0 * u], -1),
    ...     lambda u, v: np.stack([-s(u) * c(v), c(u) * c(v), 0 * u], -1),
    ...     lambda u, v: np.stack([-c(u) * s(v), -s(u) * s(v), -c(v) + 0 * u], -1))
    >>> round(surface_area(sphere, (0, 2 * np.pi), (0, np.pi)) / np.pi, 10)  # 4π
    4.0
    """
    return surface_integral(surface, lambda jet: np.ones(jet.psi.shape[:-1]), u_range, v_range, n=n)


def total_gaussian_curvature(surface: ParametricSurface, u_range, v_range, *, n: int = 64) -> float:
    """∫∫ K dA: 2πχ on a closed surface (Gauss–Bonnet; 4π on a sphere, 0 on a torus).

    Notes: Definition 1.4.3 (K), integrated (beyond the notes: the Gauss–Bonnet theorem).

    Parameters
    ----------
    surface : ParametricSurface
        A chart with its jet (``jet(u, v)``).
    u_range, v_range : (2,) arrays
        [u0, u1] and [v0, v1].
    n : int
        Gauss–Legendre nodes per direction.

    Returns
    -------
    float
        ∫∫ K dA.
    """
    return surface_integral(surface, lambda jet: gaussian_curvature(*jet.second), u_range, v_range, n=n)
