"""sympy oracle for §1.2–§1.6 and §2.1.1: each quantity from its *definition*, by exact differentiation,
evaluated with mpmath at 30 digits.

Independent routes from the reference's: L_ij = −N̂_j·ψ_i (differentiating the Gauss map, not N̂·ψ_ij); the
shape operator as the coordinates of N̂_u, N̂_v in (ψ_u, ψ_v); κ_n along the curve t ↦ ψ(p + t x) by Def 1.4.1
(T̂'·N̂/s'); principal curvatures as eigenvalues of the shape operator; Γ from the metric's derivatives; the
Laplace–Beltrami operator in divergence form (1/√g) ∂_i(√g g^{ij} ∂_j f); the implicit surface's curvature from a
parametric chart of it. A case's ``data`` is a :class:`SurfaceData`.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass
from typing import Any, Callable

import numpy as np

DIGITS = 30


@dataclass(frozen=True)
class SurfaceData:
    """A surface ``psi(sp, u, v) -> [x, y, z]`` (sympy), the points ``u``, ``v`` (arrays of one shape), and what a
    derivation needs besides: a direction, an angle, a curve ``(u(t), v(t))`` at ``t``, a function f(u, v)."""

    name: str
    psi: Callable
    u: Any
    v: Any
    extra: dict


def _symbols():
    import sympy as sp

    return sp, sp.Symbol("u", real=True), sp.Symbol("v", real=True), sp.Symbol("t", real=True)


@functools.lru_cache(maxsize=None)
def _compiled(symbols, expr):
    """``expr`` (a scalar or an immutable Matrix) lambdified for mpmath, once per expression."""
    import sympy as sp

    items = list(expr) if isinstance(expr, sp.MatrixBase) else [expr]
    return sp.lambdify(symbols, items, modules="mpmath", cse=True)


def _evaluate(symbols, expr, points) -> np.ndarray:
    """A scalar or Matrix expression at each point (tuples of floats), at 30 digits, as float64."""
    import mpmath
    import sympy as sp

    f = _compiled(tuple(symbols), sp.ImmutableMatrix(expr) if isinstance(expr, sp.MatrixBase) else expr)
    with mpmath.workdps(DIGITS):
        rows = [[float(mpmath.re(x)) for x in f(*(mpmath.mpf(float(c)) for c in p))] for p in points]
    out = np.array(rows, dtype=np.float64)
    if isinstance(expr, sp.MatrixBase):
        return out.reshape((len(points),) + ((expr.shape[0],) if expr.shape[1] == 1 else tuple(expr.shape)))
    return out[:, 0]


def _points(data: SurfaceData):
    u, v = np.broadcast_arrays(np.asarray(data.u, dtype=np.float64), np.asarray(data.v, dtype=np.float64))
    return list(zip(u.reshape(-1), v.reshape(-1))), u.shape


def _geometry(data: SurfaceData):
    return _geometry_of(data.psi)


@functools.lru_cache(maxsize=None)
def _geometry_of(psi_function):
    """ψ, ψ_u, ψ_v and N̂ of one surface, derived once (the cases of every item share them)."""
    sp, u, v, _ = _symbols()
    psi = sp.Matrix(psi_function(sp, u, v))
    pu, pv = psi.diff(u), psi.diff(v)
    n = pu.cross(pv)
    N = n / sp.sqrt(n.dot(n))
    return sp, u, v, psi, pu, pv, N


def _at(data, expr, symbols=None):
    sp, u, v, _ = _symbols()
    points, shape = _points(data)
    out = _evaluate(symbols or (u, v), expr, points)
    return out.reshape(shape + out.shape[1:])


def _forms(data):
    return _forms_of(data.psi)


@functools.lru_cache(maxsize=None)
def _forms_of(psi_function):
    """The geometry with g, L and the shape operator's matrix a of one surface, derived once."""
    sp, u, v, psi, pu, pv, N = _geometry_of(psi_function)
    g = sp.Matrix([[pu.dot(pu), pu.dot(pv)], [pv.dot(pu), pv.dot(pv)]])
    Nu, Nv = N.diff(u), N.diff(v)
    L = -sp.Matrix([[Nu.dot(pu), Nv.dot(pu)], [Nu.dot(pv), Nv.dot(pv)]])  # L_ij = −N̂_j·ψ_i
    J = pu.row_join(pv)
    a = (J.T * J).inv() * J.T * Nu.row_join(Nv)  # columns: N̂_u, N̂_v in the basis (ψ_u, ψ_v)
    return sp, u, v, psi, pu, pv, N, g, L, a


def gauss_map(case):
    sp, u, v, psi, pu, pv, N = _geometry(case.data)
    return _at(case.data, N)


def tangent_basis(case):
    """The velocities of the coordinate curves t ↦ ψ(u0 + t, v0) and ψ(u0, v0 + t) at t = 0."""
    sp, u, v, t = _symbols()
    points, shape = _points(case.data)
    out = []
    for u0, v0 in points:
        rows = []
        for du, dv in ((1, 0), (0, 1)):
            curve = sp.Matrix(case.data.psi(sp, u0 + du * t, v0 + dv * t)).diff(t).subs(t, 0)
            rows.append(_evaluate((t,), curve, [(0.0,)])[0])
        out.append(rows)
    return np.array(out).reshape(shape + (2, 3))


def tangent_space_projector(case):
    """The orthogonal projector onto the image d₀ψ(ℝ²) of the chart's differential J = [ψ_u ψ_v]:
    J (JᵀJ)⁻¹ Jᵀ (no normal vector involved), with J differentiated exactly and the product in float64."""
    sp, u, v, psi, pu, pv, N = _geometry(case.data)
    J = _at(case.data, pu.row_join(pv))
    return J @ np.linalg.solve(np.swapaxes(J, -1, -2) @ J, np.swapaxes(J, -1, -2))


def tangent_projector_other_chart(case):
    """I − N̂N̂ᵀ from the case's second chart ``extra["chart"]`` at its parameters ``extra["uv"]`` of the point."""
    chart, (u2, v2) = case.data.extra["chart"], case.data.extra["uv"]
    other = SurfaceData(case.data.name, chart, u2, v2, {})
    N = gauss_map(type(case)(case.name, {}, other))
    return np.eye(3) - N[..., :, None] * N[..., None, :]


def first_fundamental_form(case):
    return _at(case.data, _forms(case.data)[7])


def area_element(case):
    sp, *_ , g, L, a = _forms(case.data)
    return _at(case.data, sp.sqrt(g.det()))


def second_fundamental_form(case):
    return _at(case.data, _forms(case.data)[8])


def shape_operator(case):
    return _at(case.data, _forms(case.data)[9])


def normal_curvature_along_curve(case):
    """Def 1.4.1 on the curve γ(t) = ψ(u0 + x1 t, v0 + x2 t): κ_n = T̂'·N̂ / s' at t = 0."""
    sp, u, v, t = _symbols()
    x1, x2 = (float(c) for c in np.asarray(case.inputs["direction"], dtype=np.float64))
    points, shape = _points(case.data)
    out = []
    for u0, v0 in points:
        ut, vt = u0 + x1 * t, v0 + x2 * t
        gamma = sp.Matrix(case.data.psi(sp, ut, vt))
        d1 = gamma.diff(t)
        s = sp.sqrt(d1.dot(d1))
        T = d1 / s
        pu = sp.Matrix(case.data.psi(sp, u, v)).diff(u).subs({u: ut, v: vt})
        pv = sp.Matrix(case.data.psi(sp, u, v)).diff(v).subs({u: ut, v: vt})
        n = pu.cross(pv)
        N = n / sp.sqrt(n.dot(n))
        out.append(_evaluate((t,), T.diff(t).dot(N) / s, [(0.0,)])[0])
    return np.array(out).reshape(shape)


def _principal(case):
    """Eigenvalues κ of −a (the shape operator's matrix, negated) and the unit eigenvectors in ℝ³."""
    sp, u, v, psi, pu, pv, N, g, L, a = _forms(case.data)
    M = _at(case.data, -a)
    basis = _at(case.data, pu.row_join(pv).T)  # (..., 2, 3)
    normal = _at(case.data, N)
    kappa, vectors = np.linalg.eig(M)  # 2 × 2 real (similar to a symmetric matrix), float64 of 30-digit entries
    kappa = kappa.real
    order = np.argsort(-kappa, axis=-1)
    kappa = np.take_along_axis(kappa, order, -1)
    vectors = np.take_along_axis(vectors.real, order[..., None, :], -1)
    e = np.einsum("...ik,...ix->...kx", vectors, basis)
    e /= np.linalg.norm(e, axis=-1, keepdims=True)
    e1 = e[..., 0, :]
    s = np.sum(e1 * basis[..., 0, :], -1)
    s = np.where(np.abs(s) > 1e-12 * np.linalg.norm(basis[..., 0, :], axis=-1), s, np.sum(e1 * basis[..., 1, :], -1))
    e1 = np.where((s < 0)[..., None], -e1, e1)
    return kappa[..., 0], kappa[..., 1], e1, np.cross(normal, e1)


def principal_curvatures(case):
    return _principal(case)


def gaussian_curvature(case):
    k1, k2, _, _ = _principal(case)
    return k1 * k2


def mean_curvature(case):
    k1, k2, _, _ = _principal(case)
    return 0.5 * (k1 + k2)


def euler_normal_curvature(case):
    """κ_n by Def 1.4.1 along the direction cos θ e1 + sin θ e2 (e1, e2 from the oracle's own eigenvectors)."""
    k1, k2, e1, e2 = _principal(case)
    theta = float(case.inputs["theta"])
    direction = np.cos(theta) * e1 + np.sin(theta) * e2
    basis = _at(case.data, _geometry(case.data)[4].row_join(_geometry(case.data)[5]).T)
    x = np.linalg.lstsq(basis.T, direction, rcond=None)[0]
    probe = type(case)(case.name, {"direction": x}, case.data)
    return normal_curvature_along_curve(probe)


def christoffel_from_metric(case):
    """Γᵏᵢⱼ = ½ g^{kℓ}(∂_i g_jℓ + ∂_j g_iℓ − ∂_ℓ g_ij) with g differentiated exactly."""
    sp, u, v, psi, pu, pv, N, g, L, a = _forms(case.data)
    x = (u, v)
    gi = g.inv()
    Gamma = [[[sum(gi[k, m] * (g[j, m].diff(x[i]) + g[i, m].diff(x[j]) - g[i, j].diff(x[m])) for m in range(2)) / 2
               for j in range(2)] for i in range(2)] for k in range(2)]
    flat = sp.Matrix([Gamma[k][i][j] for k in range(2) for i in range(2) for j in range(2)])
    out = _at(case.data, flat)
    return out.reshape(out.shape[:-1] + (2, 2, 2))


def divergence_laplacian(case, f=None):
    """(1/√g) ∂_i (√g g^{ij} ∂_j f), for f = extra["f"](sp, u, v) or the position ψ."""
    sp, u, v, psi, pu, pv, N, g, L, a = _forms(case.data)
    x = (u, v)
    fields = psi if f is None else sp.Matrix([f(sp, u, v)])
    root = sp.sqrt(g.det())
    gi = g.inv()
    out = []
    for c in range(fields.shape[0]):
        flux = [root * sum(gi[i, j] * fields[c].diff(x[j]) for j in range(2)) for i in range(2)]
        out.append((flux[0].diff(u) + flux[1].diff(v)) / root)
    return _at(case.data, sp.Matrix(out))


def laplace_beltrami_of_position(case):
    return divergence_laplacian(case)


def laplace_beltrami(case):
    return divergence_laplacian(case, case.data.extra["f"])


def brioschi(case):
    """K = det(L)/det(g) with L from the Gauss map's derivatives (the extrinsic K, against the intrinsic formula)."""
    sp, u, v, psi, pu, pv, N, g, L, a = _forms(case.data)
    return _at(case.data, L.det() / g.det())


def _curve(data):
    """γ(t) = ψ(u(t), v(t)), N̂(t) along it, T̂, Û = N̂ × T̂ and s'."""
    sp, u, v, t = _symbols()
    ut, vt = data.extra["curve"](sp, t)
    gamma = sp.Matrix(data.psi(sp, ut, vt))
    pu = sp.Matrix(data.psi(sp, u, v)).diff(u).subs({u: ut, v: vt})
    pv = sp.Matrix(data.psi(sp, u, v)).diff(v).subs({u: ut, v: vt})
    n = pu.cross(pv)
    N = n / sp.sqrt(n.dot(n))
    d1 = gamma.diff(t)
    s = sp.sqrt(d1.dot(d1))
    T = d1 / s
    U = N.cross(T)
    return sp, t, s, T, U, N


def _along(data, expr, t):
    times = np.atleast_1d(np.asarray(data.extra["t"], dtype=np.float64))
    out = _evaluate((t,), expr, [(x,) for x in times])
    return out.reshape(np.shape(data.extra["t"]) + out.shape[1:])


def darboux_frame(case):
    sp, t, s, T, U, N = _curve(case.data)
    return tuple(_along(case.data, X, t) for X in (T, U, N))


def curve_normal_curvature(case):
    sp, t, s, T, U, N = _curve(case.data)
    return _along(case.data, T.diff(t).dot(N) / s, t)


def geodesic_curvature(case):
    sp, t, s, T, U, N = _curve(case.data)
    return _along(case.data, T.diff(t).dot(U) / s, t)


def geodesic_torsion(case):
    sp, t, s, T, U, N = _curve(case.data)
    return _along(case.data, U.diff(t).dot(N) / s, t)


def is_geodesic(case):
    return np.abs(geodesic_curvature(case)) <= 1e-9 * np.maximum(1.0, np.abs(curve_normal_curvature(case)))


def _implicit_curvatures_parametric(case):
    """K and H of the implicit surface from a parametric chart of it, ``extra["chart"]`` at ``extra["uv"]``,
    with the chart's normal turned to ∇f's side."""
    chart, (u2, v2) = case.data.extra["chart"], case.data.extra["uv"]
    other = type(case)(case.name, {}, SurfaceData(case.data.name, chart, u2, v2, {}))
    k1, k2, _, _ = _principal(other)
    N = gauss_map(other)
    side = np.sign(np.sum(N * np.asarray(case.inputs["gradient"], dtype=np.float64), -1))
    return k1 * k2, side * 0.5 * (k1 + k2)


def implicit_gaussian_curvature_parametric(case):
    """K = κ1κ2 of the implicit surface from a parametric chart of it (the chart's principal curvatures)."""
    return _implicit_curvatures_parametric(case)[0]


def implicit_mean_curvature_parametric(case):
    """H = (κ1 + κ2)/2 of the implicit surface from a parametric chart of it, the chart's normal turned to ∇f."""
    return _implicit_curvatures_parametric(case)[1]


def jacobian(case) -> np.ndarray:
    """The Jacobian of the case's map (``case.data`` = (f in sympy, x)) by exact differentiation, at 30 digits."""
    import sympy as sp

    f_sympy, x = case.data
    symbols = sp.symbols(f"x0:{len(x)}", real=True)
    J = sp.Matrix(f_sympy(sp, symbols)).jacobian(sp.Matrix(symbols))
    return np.array(J.subs(dict(zip(symbols, (float(c) for c in x)))).evalf(30), dtype=np.float64)
