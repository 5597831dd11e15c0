"""Registry, chapters 1.2–1.6 and 2.1.1–2.1.2: manifolds, surfaces, curves on surfaces, implicit geometry."""

from __future__ import annotations

import functools

import numpy as np

from .. import implicit, parametric, surfaces
from ..fast import surfaces as fast_surfaces
from ..oracles.closed_form import parametric as closed_form_parametric
from ..oracles.sympy import surfaces as sympy_surfaces
from ..oracles.sympy.surfaces import SurfaceData
from . import answers
from .core import Case, Derivation, Oracle, Tolerance, not_computational


# ------------------------------------------------------------------------------------------ the surface family


def _sphere(sp, u, v, r=2):
    return [r * sp.sin(u) * sp.cos(v), r * sp.sin(u) * sp.sin(v), r * sp.cos(u)]


def _sphere_stereographic(sp, a, b, r=2):
    """The same sphere through the inverse stereographic projection from the north pole."""
    d = 1 + a**2 + b**2
    return [r * 2 * a / d, r * 2 * b / d, r * (a**2 + b**2 - 1) / d]


def _torus(sp, u, v, R=2, r=1):
    return [(R + r * sp.cos(v)) * sp.cos(u), (R + r * sp.cos(v)) * sp.sin(u), r * sp.sin(v)]


#: name → (ψ(sp, u, v), sample points (u, v) in the chart's regular part, what is known there)
FAMILY = {
    "sphere r = 2": (_sphere, [(0.7, 0.3), (np.pi / 2, 1.0), (2.5, -2.0)], "K = 1/4, H = −1/2: umbilic"),
    "cylinder r = 1": (lambda sp, u, v: [sp.cos(u), sp.sin(u), v], [(0.0, 0.0), (1.0, 2.0)], "K = 0, H = −1/2"),
    "cone": (lambda sp, u, v: [v * sp.cos(u), v * sp.sin(u), v], [(0.3, 1.0), (2.0, 0.5)], "K = 0 (parabolic)"),
    "torus R = 2, r = 1": (_torus, [(0.0, 0.0), (0.4, np.pi / 2), (1.0, np.pi), (2.0, 2.2)],
                           "elliptic outside, parabolic on top, hyperbolic inside"),
    "paraboloid z = u² + v²": (lambda sp, u, v: [u, v, u**2 + v**2], [(0.0, 0.0), (0.5, -0.3)], "K = 4 at 0"),
    "saddle z = u² − v²": (lambda sp, u, v: [u, v, u**2 - v**2], [(0.0, 0.0), (0.4, 0.7)], "K = −4 at 0"),
    "helicoid": (lambda sp, u, v: [v * sp.cos(u), v * sp.sin(u), u], [(0.0, 0.5), (1.2, -1.0)], "H = 0"),
    "catenoid": (lambda sp, u, v: [sp.cosh(v) * sp.cos(u), sp.cosh(v) * sp.sin(u), v], [(0.0, 0.0), (1.0, 0.8)],
                 "H = 0, K = −1/cosh⁴ v"),
    "Enneper": (lambda sp, u, v: [u - u**3 / 3 + u * v**2, v - v**3 / 3 + v * u**2, u**2 - v**2],
                [(0.0, 0.0), (0.5, 0.3)], "H = 0, K = −4/(1 + u² + v²)⁴"),
    "monkey saddle": (lambda sp, u, v: [u, v, u**3 - 3 * u * v**2], [(0.3, 0.2)], "K < 0 away from 0"),
}


@functools.lru_cache(maxsize=None)
def _numeric(name: str):
    import sympy as sp

    from ..symbolic import SymbolicSurface

    u, v = sp.symbols("u v", real=True)
    return SymbolicSurface(FAMILY[name][0](sp, u, v), u, v).numeric()


def _jet_inputs(name, u, v):
    jet = _numeric(name).jet(u, v)
    return dict(zip(("psi_u", "psi_v", "psi_uu", "psi_uv", "psi_vv"), jet.second))


def _umbilic(inputs) -> bool:
    """H² − K ≈ 0: κ1 = κ2, so the principal directions are undefined (the sphere, the paraboloid's vertex)."""
    jet = [inputs[k] for k in ("psi_u", "psi_v", "psi_uu", "psi_uv", "psi_vv")]
    H, K = surfaces.mean_curvature(*jet), surfaces.gaussian_curvature(*jet)
    return bool(np.any(H * H - K <= 1e-10 * np.maximum(1.0, H * H)))


def _random_points(rng, name, n):
    """n points near the family's sample points (within 0.2 in each parameter, away from the chart's edges)."""
    base = FAMILY[name][1]
    return [tuple(np.array(base[int(rng.integers(len(base)))]) + rng.uniform(-0.2, 0.2, 2)) for _ in range(n)]


def _surface_cases(extra=lambda rng, name, u, v: {}, *, exclude=(), first_order=False, umbilic_undefined=False):
    """Every family point, a batch of all points of one surface, random points; the sphere's pole (undefined)."""

    def cases(n: int = 20, seed: int = 0) -> list[Case]:
        rng = np.random.default_rng(seed)
        out = []
        for name, (_, points, _) in FAMILY.items():
            if name in exclude:
                continue
            for u, v in points + _random_points(rng, name, max(0, n // len(FAMILY))):
                inputs = _jet_inputs(name, u, v)
                more = extra(rng, name, u, v)
                if first_order:
                    inputs = {k: inputs[k] for k in ("psi_u", "psi_v")}
                inputs.update(more.get("inputs", {}))
                undefined = umbilic_undefined and _umbilic(inputs)
                out.append(Case(f"{name} at (u, v) = ({u:.3g}, {v:.3g})", inputs,
                                SurfaceData(name, FAMILY[name][0], u, v, more.get("extra", {})), undefined=undefined))
        name = "torus R = 2, r = 1"
        u, v = np.array([p[0] for p in FAMILY[name][1]]), np.array([p[1] for p in FAMILY[name][1]])
        inputs = _jet_inputs(name, u, v)
        if first_order:
            inputs = {k: inputs[k] for k in ("psi_u", "psi_v")}
        more = extra(rng, name, u[0], v[0])
        if not more:
            data = SurfaceData(name, FAMILY[name][0], u, v, {})
            out.append(Case(f"{name}, a batch of {len(u)} points", inputs, data))
        pole = _jet_inputs("sphere r = 2", 0.0, 0.4)
        if first_order:
            pole = {k: pole[k] for k in ("psi_u", "psi_v")}
        pole.update(extra(rng, "sphere r = 2", 0.0, 0.4).get("inputs", {}))
        out.append(Case("sphere at its pole u = 0 (ψ_v = 0: singular chart)", pole,
                        SurfaceData("sphere r = 2", _sphere, 0.0, 0.4, {}), undefined=True))
        return out

    return cases


def _direction(rng, name, u, v):
    return {"inputs": {"direction": rng.normal(size=2)}}


def _theta(rng, name, u, v):
    return {"inputs": {"theta": float(rng.uniform(0, 2 * np.pi))}}


def _scalar_field(rng, name, u, v):
    """f(u, v) = u² v + sin v on the surface: its derivatives as inputs, the formula for the oracle."""
    f = lambda sp, a, b: a**2 * b + sp.sin(b)  # noqa: E731
    inputs = {"f_u": np.array([2 * u * v]), "f_v": np.array([u * u + np.cos(v)]), "f_uu": np.array([2 * v]),
              "f_uv": np.array([2 * u]), "f_vv": np.array([-np.sin(v)])}
    return {"inputs": inputs, "extra": {"f": f}}


def _principal_adapter(psi_u, psi_v, psi_uu, psi_uv, psi_vv):
    return tuple(surfaces.principal_curvatures(psi_u, psi_v, psi_uu, psi_uv, psi_vv))


def _fast_principal_adapter(psi_u, psi_v, psi_uu, psi_uv, psi_vv):
    return tuple(fast_surfaces.principal_curvatures(psi_u, psi_v, psi_uu, psi_uv, psi_vv))


def _euler_adapter(psi_u, psi_v, psi_uu, psi_uv, psi_vv, theta):
    p = surfaces.principal_curvatures(psi_u, psi_v, psi_uu, psi_uv, psi_vv)
    return surfaces.euler_formula(p.kappa1, p.kappa2, theta)


def _brioschi_adapter(psi_u, psi_v, psi_uu, psi_uv, psi_vv, metric_derivatives):
    return surfaces.brioschi_gaussian_curvature(*metric_derivatives)


def _brioschi_cases(n: int = 20, seed: int = 0) -> list[Case]:
    """The metric and its derivatives to second order, exactly (sympy), at each family point."""
    import sympy as sp

    u, v = sp.symbols("u v", real=True)
    out = []
    for c in _surface_cases(exclude=("sphere r = 2",))(n, seed):
        if c.undefined or np.ndim(c.data.u):
            continue
        psi = sp.Matrix(FAMILY[c.data.name][0](sp, u, v))
        pu, pv = psi.diff(u), psi.diff(v)
        E, F, G = pu.dot(pu), pu.dot(pv), pv.dot(pv)
        terms = (E, F, G, E.diff(u), E.diff(v), F.diff(u), F.diff(v), G.diff(u), G.diff(v), E.diff(v, 2),
                 F.diff(u, v), G.diff(u, 2))
        values = tuple(float(x.subs({u: c.data.u, v: c.data.v}).evalf(30)) for x in terms)
        out.append(Case(c.name, {**c.inputs, "metric_derivatives": values}, c.data))
    return out


def _christoffel_metric_adapter(psi_u, psi_v, psi_uu, psi_uv, psi_vv):
    """Γ through the intrinsic formula, with g_u, g_v from the second derivatives (∂_k g_ij = ψ_ik·ψ_j + ψ_i·ψ_jk)."""
    first = np.stack([psi_u, psi_v], -2)
    second = np.stack([np.stack([psi_uu, psi_uv], -2), np.stack([psi_uv, psi_vv], -2)], -3)  # [i, k]
    g = np.einsum("...ix,...jx->...ij", first, first)
    dg = [np.einsum("...ix,...jx->...ij", second[..., :, k, :], first)
          + np.einsum("...ix,...jx->...ij", first, second[..., :, k, :]) for k in range(2)]
    return surfaces.christoffel_symbols_from_metric(g, dg[0], dg[1])


# ------------------------------------------------------------------------------------- curves on surfaces


#: (surface, (u(t), v(t)) in sympy, t samples, what is known)
CURVES = {
    "sphere: the equator (a great circle)": ("sphere r = 2", lambda sp, t: (sp.pi / 2, t), [0.0, 1.0], "κ_g = 0"),
    "sphere: a latitude circle u = 1": ("sphere r = 2", lambda sp, t: (1, t), [0.3, 2.0], "κ_g = cot(1)/2"),
    "sphere: a loxodrome": ("sphere r = 2", lambda sp, t: (1 + t / 5, t), [0.5], "τ_g = 0 on a sphere"),
    "cylinder: a helix": ("cylinder r = 1", lambda sp, t: (t, t / 2), [0.0, 1.5], "a geodesic"),
    "torus: the outer equator": ("torus R = 2, r = 1", lambda sp, t: (t, 0), [0.2], "a geodesic"),
    "torus: a slanted curve": ("torus R = 2, r = 1", lambda sp, t: (t, t**2 / 3 + 0.5), [0.3, 1.1], "generic"),
    "paraboloid: a parabola through the vertex": ("paraboloid z = u² + v²", lambda sp, t: (t, t / 2), [0.4],
                                                   "a normal section"),
    "saddle: a cubic": ("saddle z = u² − v²", lambda sp, t: (t, t**3 - t), [0.25, 0.9], "generic"),
}


def _curve_jet(surface, curve, t):
    """The reference's inputs along the curve, from the chart's derivatives and (u, v)(t) (exact, lambdified)."""
    import sympy as sp

    s = sp.Symbol("t", real=True)
    uv = [x if isinstance(x, sp.Basic) else sp.Float(x) if isinstance(x, float) else sp.Integer(x)
          for x in curve(sp, s)]
    f = sp.lambdify(s, [uv[0], uv[1], uv[0].diff(s), uv[1].diff(s), uv[0].diff(s, 2), uv[1].diff(s, 2)])
    t = np.asarray(t, dtype=np.float64)
    u, v, du, dv, ddu, ddv = (np.broadcast_to(np.asarray(x, dtype=np.float64), t.shape) for x in f(t))
    return surfaces.curve_on_surface(*_numeric(surface).jet(u, v).second, du, dv, ddu, ddv)


def _curve_cases(keys):
    def cases(n: int = 20, seed: int = 0) -> list[Case]:
        rng = np.random.default_rng(seed)
        out = []
        for label, (surface, curve, ts, _) in CURVES.items():
            t_values = [np.array(ts)] + [np.array([rng.uniform(-1, 1)]) for _ in range(max(0, n // len(CURVES)))]
            for t in t_values:
                jet = _curve_jet(surface, curve, t)._asdict()
                inputs = {k: jet[k] for k in keys}
                out.append(Case(f"{label} at t = {np.round(t, 3).tolist()}", inputs,
                                SurfaceData(surface, FAMILY[surface][0], 0.0, 0.0, {"curve": curve, "t": t})))
        jet = _curve_jet("sphere r = 2", lambda sp, t: (1, 0 * t), [0.5])._asdict()  # a constant curve
        out.append(Case("a curve at rest (γ' = 0)", {k: jet[k] for k in keys},
                        SurfaceData("sphere r = 2", _sphere, 0.0, 0.0, {"curve": lambda sp, t: (1, 0), "t": [0.5]}),
                        undefined=True))
        return out

    return cases


def _darboux_adapter(gamma_1, normal):
    return tuple(surfaces.darboux_frame(gamma_1, normal))


# ------------------------------------------------------------------------------------------ geodesics (Thm 1.5.1)


def _geodesic_cases(n: int = 20, seed: int = 0) -> list[Case]:
    rng = np.random.default_rng(seed)
    out = []
    for i in range(max(4, n // 5)):
        u0, v0 = rng.uniform(0.8, 2.3), rng.uniform(-np.pi, np.pi)
        du, dv = rng.normal(size=2) * 0.5
        out.append(Case(f"sphere r = 2, geodesic #{i}",
                        {"surface": _numeric("sphere r = 2"), "u0": u0, "v0": v0, "du0": du, "dv0": dv,
                         "t_end": 0.8, "n": 9},
                        SurfaceData("sphere r = 2", _sphere, u0, v0, {})))
    out.append(Case("cylinder r = 1, a helix", {"surface": _numeric("cylinder r = 1"), "u0": 0.0, "v0": 0.0,
                                                 "du0": 1.0, "dv0": 0.5, "t_end": 3.0, "n": 7},
                    SurfaceData("cylinder r = 1", FAMILY["cylinder r = 1"][0], 0.0, 0.0, {})))
    out.append(Case("zero initial velocity", {"surface": _numeric("cylinder r = 1"), "u0": 0.0, "v0": 0.0,
                                              "du0": 0.0, "dv0": 0.0, "t_end": 1.0}, None, undefined=True))
    return out


def _geodesic_points(surface, u0, v0, du0, dv0, t_end, n=101):
    return surfaces.geodesic(surface, u0, v0, du0, dv0, t_end, n=n).x


def _geodesic_closed_form(case):
    """Great circles x(t) = p cos(ωt) + (w/ω) sin(ωt), ω = ‖w‖/r; helices on the cylinder (straight in (u, v)).
    ψ and its tangents are evaluated from the case's sympy chart (``case.data.psi``), not from fgraphics code."""
    import sympy as sp

    i = case.inputs
    t = np.linspace(0.0, i["t_end"], i["n"])
    u, v = sp.symbols("u v", real=True)
    psi = sp.Matrix(case.data.psi(sp, u, v))
    at = sp.lambdify((u, v), [psi, psi.diff(u), psi.diff(v)], "numpy")
    p, psi_u, psi_v = (np.asarray(m, dtype=np.float64).reshape(3) for m in at(i["u0"], i["v0"]))
    w = i["du0"] * psi_u + i["dv0"] * psi_v
    if case.data.name.startswith("sphere"):
        omega = np.linalg.norm(w) / np.linalg.norm(p)
        return np.cos(omega * t)[:, None] * p + (np.sin(omega * t) / omega)[:, None] * w
    curve = sp.lambdify((u, v), psi, "numpy")
    return np.array([np.asarray(curve(i["u0"] + i["du0"] * s, i["v0"] + i["dv0"] * s), dtype=np.float64).reshape(3)
                     for s in t])


# --------------------------------------------------------------------------------------------- implicit (§2.1.1)


def _implicit_cases(n: int = 20, seed: int = 0) -> list[Case]:
    """Points of implicit surfaces given by a parametric chart: ∇f and H_f there (exact, lambdified)."""
    import sympy as sp

    x, y, z = sp.symbols("x y z", real=True)
    a, b, c = 2.0, 1.5, 1.0
    shapes = {
        "sphere r = 2": (x**2 + y**2 + z**2 - 4, _sphere),
        "ellipsoid (2, 1.5, 1)": ((x / a) ** 2 + (y / b) ** 2 + (z / c) ** 2 - 1,
                                  lambda sp, u, v: [a * sp.sin(u) * sp.cos(v), b * sp.sin(u) * sp.sin(v),
                                                    c * sp.cos(u)]),
        "torus R = 2, r = 1": ((sp.sqrt(x**2 + y**2) - 2) ** 2 + z**2 - 1, _torus),
    }
    rng = np.random.default_rng(seed)
    out = []
    for name, (f, chart) in shapes.items():
        X = sp.Matrix([x, y, z])
        gradient = sp.lambdify((x, y, z), list(sp.Matrix([f]).jacobian(X)))
        hessian = sp.lambdify((x, y, z), list(sp.hessian(f, X)))
        u_s, v_s = sp.symbols("u v", real=True)
        point = sp.lambdify((u_s, v_s), chart(sp, u_s, v_s))
        for u, v in [(0.7, 0.3), (1.9, 2.4)] + [tuple(rng.uniform([0.3, -3], [2.8, 3])) for _ in range(n // 6)]:
            p = np.array(point(u, v), dtype=np.float64)
            inputs = {"gradient": np.array(gradient(*p), dtype=np.float64),
                      "hessian": np.array(hessian(*p), dtype=np.float64).reshape(3, 3)}
            out.append(Case(f"{name} at chart (u, v) = ({u:.3g}, {v:.3g})", inputs,
                            SurfaceData(name, chart, u, v, {"chart": chart, "uv": (u, v)})))
    out.append(Case("a singular point (∇f = 0)", {"gradient": np.zeros(3), "hessian": np.eye(3)}, None,
                    undefined=True))
    return out


def _implicit_adapter(gradient, hessian):
    return implicit.implicit_gaussian_curvature(gradient, hessian), implicit.implicit_mean_curvature(gradient, hessian)


def _chart_cases(n: int = 20, seed: int = 0) -> list[Case]:
    """One point of the sphere seen by two charts: spherical angles and the inverse stereographic projection."""
    rng = np.random.default_rng(seed)
    out = []
    for _ in range(max(5, n // 4)):
        th, ph = rng.uniform(0.3, 2.8), rng.uniform(-3, 3)
        k = np.tan(th / 2)  # the stereographic coordinates of (θ, φ): (a, b) = cot(θ/2)... from the north pole
        a, b = np.cos(ph) / k, np.sin(ph) / k
        inputs = {k2: v2 for k2, v2 in _jet_inputs("sphere r = 2", th, ph).items() if k2 in ("psi_u", "psi_v")}
        out.append(Case(f"sphere at (θ, φ) = ({th:.3g}, {ph:.3g})", inputs,
                        SurfaceData("sphere r = 2", _sphere, th, ph,
                                    {"chart": _sphere_stereographic, "uv": (a, b)})))
    return out


def _differential_cases(n: int = 20, seed: int = 0) -> list[Case]:
    """Maps with known Jacobians: polar → Cartesian, spherical → Cartesian, a nonlinear map ℝ³ → ℝ²."""
    rng = np.random.default_rng(seed)
    maps = {
        "polar (r, θ) → (r cos θ, r sin θ)": (lambda x: np.array([x[0] * np.cos(x[1]), x[0] * np.sin(x[1])]),
                                              lambda sp, x: [x[0] * sp.cos(x[1]), x[0] * sp.sin(x[1])], 2),
        "spherical (θ, φ) → S²": (lambda x: np.array([np.sin(x[0]) * np.cos(x[1]), np.sin(x[0]) * np.sin(x[1]),
                                                      np.cos(x[0])]),
                                 lambda sp, x: [sp.sin(x[0]) * sp.cos(x[1]), sp.sin(x[0]) * sp.sin(x[1]),
                                                sp.cos(x[0])], 2),
        "(x, y, z) → (x y e^z, sin(x) + z²)": (
            lambda x: np.array([x[0] * x[1] * np.exp(x[2]), np.sin(x[0]) + x[2] ** 2]),
            lambda sp, x: [x[0] * x[1] * sp.exp(x[2]), sp.sin(x[0]) + x[2] ** 2], 3),
    }
    out = []
    for name, (f, f_sympy, dim) in maps.items():
        for x in [rng.uniform(0.2, 2.0, dim) for _ in range(2 + n // 6)]:
            out.append(Case(f"{name} at {np.round(x, 3).tolist()}", {"f": f, "x": x}, (f_sympy, x)))
    out.append(Case("a map returning NaN", {"f": lambda x: np.full(2, np.nan), "x": np.ones(2)},
                    (None, None), undefined=True))
    return out


def _jacobian_sympy(case):
    import sympy as sp

    f_sympy, x = case.data
    symbols = sp.symbols(f"x0:{len(x)}", real=True)
    J = sp.Matrix(f_sympy(sp, symbols)).jacobian(sp.Matrix(symbols))
    return np.array(J.subs(dict(zip(symbols, (float(c) for c in x)))).evalf(30), dtype=np.float64)


def _differential_map_cases(n: int = 20, seed: int = 0) -> list[Case]:
    """f : S² → S², a rotation R, in spherical charts on both sides; d_p f must be R on T_pS²."""
    rng = np.random.default_rng(seed)
    out = []
    for i in range(max(5, n // 4)):
        Qm, Rm = np.linalg.qr(rng.normal(size=(3, 3)))
        R = Qm * np.sign(np.diag(Rm))
        R = R if np.linalg.det(R) > 0 else -R
        th, ph = rng.uniform(0.4, 2.7), rng.uniform(-3, 3)
        p = np.array([np.sin(th) * np.cos(ph), np.sin(th) * np.sin(ph), np.cos(th)])
        q = R @ p
        th2, ph2 = np.arccos(q[2]), np.arctan2(q[1], q[0])

        def dpsi(t, f):
            return np.array([[np.cos(t) * np.cos(f), -np.sin(t) * np.sin(f)],
                             [np.cos(t) * np.sin(f), np.sin(t) * np.cos(f)], [-np.sin(t), 0.0]])

        A, C = dpsi(th, ph), dpsi(th2, ph2)
        B = np.linalg.pinv(C) @ R @ A  # d₀f' = (d₀ψ̃)⁻¹ R d₀ψ: the map in coordinates
        out.append(Case(f"rotation of S² #{i}", {"dpsi": A, "df_coordinates": B, "dpsi_tilde": C}, (R, p)))
    return out


def _restricted_rotation(case):
    """d_p f of f = R|_{S²}: R on the tangent plane, zero on the normal — R (I − p pᵀ)."""
    R, p = case.data
    return R @ (np.eye(3) - np.outer(p, p))


# -------------------------------------------------------------------------------------------------- entries


_ROUNDING = Tolerance(1e-12, "float64 rounding of a few products of the derivatives")
_CURVATURE = Tolerance(1e-10, "float64 rounding amplified by 1/(EG − F²) and a 2 × 2 eigen-solve; curvatures of the "
                              "family are O(0.1–10) where nonzero, so below 1e-3 (K on the cone, H on the "
                              "catenoid, κ_g on a great circle: rounding-level zeros) absolute", scale=1e-3)


def _sympy(function, tolerance=_ROUNDING, domain=None):
    return (Oracle("sympy", function, tolerance, ("sympy", "mpmath"),
                   domain=domain or (lambda c: not c.undefined)),)


def _defined_scalar_points(case):
    return not case.undefined and np.ndim(case.data.u) == 0


_CURVES = {
    "circle": (lambda t: 2.0 * np.stack([np.cos(t), np.sin(t)], -1),
               lambda t: 2.0 * np.stack([-np.sin(t), np.cos(t)], -1),
               lambda t: -2.0 * np.stack([np.cos(t), np.sin(t)], -1)),
    "parabola": (lambda t: np.stack([t, t * t], -1), lambda t: np.stack([np.ones_like(t), 2 * t], -1),
                 lambda t: np.stack([np.zeros_like(t), np.full_like(t, 2.0)], -1)),
}


def _closest_adapter(curve, points, domain):
    """:func:`fgraphics.parametric.closest_parameter` on a named curve of the cases."""
    return parametric.closest_parameter(*_CURVES[curve], points, domain)


def _parametric_cases(n: int = 20, seed: int = 0) -> list[Case]:
    """The circle of radius 2 on [0, 2π) and on a quarter arc (end points closest for most points), the parabola
    (t, t²) on [−1.5, 1.5]: random points, points on the curve; an empty domain (undefined)."""
    rng = np.random.default_rng(seed)
    out = [Case("circle R = 2, [0, 6], points on it", {"curve": "circle", "domain": (0.0, 6.0),
                                                       "points": 2.0 * np.stack([np.cos([0.5, 3.0]),
                                                                                 np.sin([0.5, 3.0])], -1)})]
    for k in range(max(1, n // 5)):
        out.append(Case(f"circle R = 2, [0, 6], random points #{k}",
                        {"curve": "circle", "domain": (0.0, 6.0), "points": rng.normal(size=(8, 2)) * 3}))
        out.append(Case(f"circle R = 2, a quarter arc [0, π/2], random points #{k}",
                        {"curve": "circle", "domain": (0.0, np.pi / 2), "points": rng.normal(size=(8, 2)) * 3}))
        out.append(Case(f"parabola (t, t²), [−1.5, 1.5], random points #{k}",
                        {"curve": "parabola", "domain": (-1.5, 1.5), "points": rng.uniform(-2, 2, size=(8, 2))}))
    out.append(Case("an empty domain [1, 1]", {"curve": "parabola", "domain": (1.0, 1.0),
                                               "points": np.zeros((1, 2))}, undefined=True))
    return out


DERIVATIONS = (
    not_computational(
        "def-1.2.1", "Definition 1.2.1", "Topology",
        "a set-theoretic structure (open sets) with nothing to compute; the combinatorial topology of a mesh "
        "(Def 2.1.3) is its computational counterpart",
    ),
    not_computational("def-1.2.2", "Definition 1.2.2", "Manifold",
                      "a topological space locally homeomorphic to ℝⁿ: nothing to compute for a given chart; its "
                      "discrete counterpart, the manifold test of a triangle mesh, is def-2.1.3 "
                      "(fgraphics.mesh.topology.is_manifold)"),
    not_computational("def-1.2.3", "Definition 1.2.3", "Differentiable manifold",
                      "a property of an atlas (C^k charts); what it licenses — Jacobians of charts and of transition "
                      "maps — is computed by def-1.2.4 and checked chart against chart by thm-1.2.1"),
    Derivation("def-1.2.4", "Definition 1.2.4", "Differential (Jacobian) of a map", "implemented",
               reference=surfaces.differential, cases=_differential_cases,
               tolerance=Tolerance(1e-9, "fourth-order central differences: ~1e-12, rounding ε/h amplified"),
               oracles=(Oracle("sympy", _jacobian_sympy, Tolerance(1e-9, "finite differences vs the exact "
                                                                         "Jacobian: truncation h⁴ and ε/h"),
                               ("sympy",), domain=lambda c: not c.undefined),)),
    Derivation("def-1.2.5", "Definition 1.2.5", "Tangent space T_pM = d₀ψ(ℝ²) and its basis", "implemented",
               reference=surfaces.tangent_basis, functions=("fgraphics.surfaces.tangent_basis",),
               cases=_surface_cases(first_order=True), tolerance=_ROUNDING,
               oracles=_sympy(sympy_surfaces.tangent_basis, domain=_defined_scalar_points)),
    Derivation("def-1.2.6", "Definition 1.2.6", "Differential map between manifolds", "implemented",
               reference=surfaces.differential_map, cases=_differential_map_cases, tolerance=_ROUNDING,
               oracles=(Oracle("ambient-restriction", _restricted_rotation,
                               Tolerance(1e-12, "R(I − ppᵀ): rounding"), ()),)),
    Derivation("def-1.2.7", "Definition 1.2.7", "Gauss map N̂ = ψ_u × ψ_v / ‖ψ_u × ψ_v‖ (into S²)", "implemented",
               reference=surfaces.gauss_map, cases=_surface_cases(first_order=True), tolerance=_ROUNDING,
               oracles=_sympy(sympy_surfaces.gauss_map)),
    Derivation("thm-1.2.1", "Theorem 1.2.1", "The tangent space is independent of the chart", "implemented",
               reference=surfaces.tangent_projector, cases=_chart_cases, tolerance=_ROUNDING,
               oracles=(Oracle("sympy-second-chart", sympy_surfaces.tangent_projector_other_chart,
                               Tolerance(1e-12, "the stereographic chart's tangent plane: rounding"),
                               ("sympy", "mpmath")),)),
    Derivation("thm-1.2.2", "Theorem 1.2.2", "Tangent basis {∂ψ/∂x_i} of a parameterised manifold", "implemented",
               reference=surfaces.tangent_basis, functions=("fgraphics.surfaces.tangent_basis",),
               cases=_surface_cases(first_order=True), tolerance=_ROUNDING,
               oracles=_sympy(sympy_surfaces.tangent_basis, domain=_defined_scalar_points)),
    Derivation("def-1.3.1", "Definition 1.3.1", "First fundamental form (E, F, G)", "implemented",
               reference=surfaces.first_fundamental_form,
               functions=("fgraphics.surfaces.first_fundamental_form", "fgraphics.surfaces.first_form_speed",
                          "fgraphics.surfaces.length_on_surface"),
               cases=_surface_cases(first_order=True),
               tolerance=_ROUNDING, oracles=_sympy(sympy_surfaces.first_fundamental_form)),
    Derivation("sec-1.3-area-element", "§1.3", "Area element √(EG − F²) and surface integrals", "implemented",
               reference=surfaces.area_element,
               functions=("fgraphics.surfaces.area_element", "fgraphics.surfaces.surface_integral",
                          "fgraphics.surfaces.surface_area", "fgraphics.surfaces.total_gaussian_curvature"),
               cases=_surface_cases(first_order=True), tolerance=_ROUNDING, oracles=_sympy(sympy_surfaces.area_element)),
    Derivation("def-1.3.2", "Definition 1.3.2", "Second fundamental form (e, f, g)", "implemented",
               reference=surfaces.second_fundamental_form, cases=_surface_cases(), tolerance=_ROUNDING,
               oracles=_sympy(sympy_surfaces.second_fundamental_form)),
    Derivation("sec-1.3-shape-operator", "§1.3", "Shape operator a = −g⁻¹L (matrix of d_pN̂)", "implemented",
               reference=surfaces.shape_operator, cases=_surface_cases(), tolerance=_CURVATURE,
               oracles=_sympy(sympy_surfaces.shape_operator, _CURVATURE)),
    Derivation("def-1.4.1", "Definition 1.4.1", "Normal curvature κ_n = T̂'·N̂ / s' of a curve on the surface",
               "implemented", reference=surfaces.curve_normal_curvature,
               cases=_curve_cases(("gamma_1", "gamma_2", "normal")), tolerance=_CURVATURE,
               oracles=_sympy(sympy_surfaces.curve_normal_curvature, _CURVATURE)),
    Derivation("thm-1.4.1", "Theorem 1.4.1", "κ_n(x) = II(x)/I(x) from the fundamental forms", "implemented",
               reference=surfaces.normal_curvature, cases=_surface_cases(_direction), tolerance=_CURVATURE,
               oracles=_sympy(sympy_surfaces.normal_curvature_along_curve, _CURVATURE, _defined_scalar_points)),
    Derivation("def-1.4.2", "Definition 1.4.2", "Principal curvatures and directions (eigen-pairs of g⁻¹L)",
               "implemented", reference=_principal_adapter, public=surfaces.principal_curvatures,
               functions=("fgraphics.surfaces.principal_curvatures", "fgraphics.fast.surfaces.principal_curvatures"),
               cases=_surface_cases(umbilic_undefined=True), tolerance=_CURVATURE, fast=_fast_principal_adapter,
               fast_tolerance=Tolerance(1e-9, "closed-form 2 × 2 eigen-pairs vs LAPACK: rounding, amplified by "
                                              "1/(κ1 − κ2) in the directions"),
               oracles=_sympy(sympy_surfaces.principal_curvatures, _CURVATURE)),
    Derivation("thm-1.4.2", "Theorem 1.4.2", "Euler's formula κ_n = κ1 cos²θ + κ2 sin²θ", "implemented",
               reference=_euler_adapter, functions=("fgraphics.surfaces.euler_formula",),
               cases=_surface_cases(_theta, umbilic_undefined=True), tolerance=_CURVATURE,
               oracles=_sympy(sympy_surfaces.euler_normal_curvature, _CURVATURE, _defined_scalar_points)),
    Derivation("def-1.4.3", "Definition 1.4.3", "Gaussian and mean curvature K = κ1κ2, H = (κ1 + κ2)/2",
               "implemented", reference=surfaces.gaussian_curvature,
               functions=("fgraphics.surfaces.gaussian_curvature", "fgraphics.surfaces.mean_curvature",
                          "fgraphics.surfaces.mean_of_normal_curvatures"),
               cases=_surface_cases(), tolerance=_CURVATURE, oracles=_sympy(sympy_surfaces.gaussian_curvature, _CURVATURE)),
    Derivation("sec-1.4.3-mean-curvature", "§1.4.3", "Mean curvature H = ½ tr(g⁻¹L) = mean of κ_n(θ)",
               "implemented", reference=surfaces.mean_curvature, cases=_surface_cases(), tolerance=_CURVATURE,
               oracles=_sympy(sympy_surfaces.mean_curvature, _CURVATURE)
               + (Oracle("mean-over-directions", lambda c: surfaces.mean_of_normal_curvatures(**c.inputs),
                         _CURVATURE, (), domain=lambda c: not c.undefined, kind="in-house",
                         uses="surfaces.mean_of_normal_curvatures (the reference's second fundamental form)"),)),
    Derivation("sec-1.4.3-brioschi", "§1.4.3", "K from the first fundamental form alone (Brioschi)", "implemented",
               reference=_brioschi_adapter, functions=("fgraphics.surfaces.brioschi_gaussian_curvature",),
               cases=_brioschi_cases, tolerance=_CURVATURE, oracles=_sympy(sympy_surfaces.brioschi, _CURVATURE)),
    Derivation("def-1.5.1", "Definition 1.5.1", "Darboux frame {T̂, Û = N̂ × T̂, N̂}", "implemented",
               reference=_darboux_adapter, public=surfaces.darboux_frame,
               functions=("fgraphics.surfaces.darboux_frame",
                                                     "fgraphics.surfaces.curve_on_surface",
                                                     "fgraphics.surfaces.darboux_matrix"),
               cases=_curve_cases(("gamma_1", "normal")), tolerance=_ROUNDING,
               oracles=_sympy(sympy_surfaces.darboux_frame, _CURVATURE)),
    Derivation("def-1.5.2", "Definition 1.5.2", "Geodesic curvature κ_g = [T̂', N̂, T̂] / s'", "implemented",
               reference=surfaces.geodesic_curvature, cases=_curve_cases(("gamma_1", "gamma_2", "normal")),
               tolerance=_CURVATURE, oracles=_sympy(sympy_surfaces.geodesic_curvature, _CURVATURE)),
    Derivation("def-1.5.3", "Definition 1.5.3", "Geodesic torsion τ_g = Û'·N̂ / s'", "implemented",
               reference=surfaces.geodesic_torsion, cases=_curve_cases(("gamma_1", "normal", "normal_1")),
               tolerance=_CURVATURE, oracles=_sympy(sympy_surfaces.geodesic_torsion, _CURVATURE)),
    Derivation("def-1.5.4", "Definition 1.5.4", "Geodesic test κ_g = 0", "implemented",
               reference=surfaces.is_geodesic, cases=_curve_cases(("gamma_1", "gamma_2", "normal")),
               tolerance=Tolerance(0.5, "booleans: any disagreement is an error of 1", measure="absolute"),
               oracles=_sympy(sympy_surfaces.is_geodesic)),
    Derivation("sec-1.5.2-christoffel-symbols", "§1.5.2", "Christoffel symbols Γᵏᵢⱼ (extrinsic and intrinsic)",
               "implemented", reference=surfaces.christoffel_symbols,
               functions=("fgraphics.surfaces.christoffel_symbols",
                          "fgraphics.surfaces.christoffel_symbols_from_metric"),
               cases=_surface_cases(), tolerance=_CURVATURE,
               oracles=_sympy(sympy_surfaces.christoffel_from_metric, _CURVATURE)
               + (Oracle("intrinsic-formula", lambda c: _christoffel_metric_adapter(**c.inputs), _CURVATURE, (),
                         domain=lambda c: not c.undefined, kind="in-house",
                         uses="surfaces.christoffel_symbols_from_metric (Γ from E, F, G and their derivatives)"),)),
    Derivation("thm-1.5.1", "Theorem 1.5.1", "Geodesics by the geodesic equation (locally shortest)", "implemented",
               reference=_geodesic_points, public=surfaces.geodesic, answer=answers.path_points,
               functions=("fgraphics.surfaces.geodesic",), cases=_geodesic_cases,
               tolerance=Tolerance(1e-9, "DOP853 at rtol = atol = 1e-12 over t ≤ 3"),
               oracles=(Oracle("closed-form", _geodesic_closed_form,
                               Tolerance(1e-9, "great circles and helices vs the ODE solution at rtol 1e-12"),
                               ("sympy",),
                               domain=lambda c: not c.undefined),)),
    Derivation("def-1.6.1", "Definition 1.6.1", "Laplace–Beltrami operator in coordinates", "implemented",
               reference=surfaces.laplace_beltrami, cases=_surface_cases(_scalar_field, exclude=("sphere r = 2",)),
               tolerance=_CURVATURE, oracles=_sympy(sympy_surfaces.laplace_beltrami, _CURVATURE, _defined_scalar_points)),
    Derivation("thm-1.6.1", "Theorem 1.6.1", "Δ_M x = 2H N̂ (with the notes' κ_n sign; printed −2H N̂)",
               "implemented", reference=surfaces.laplace_beltrami_of_position, cases=_surface_cases(),
               tolerance=_CURVATURE, oracles=_sympy(sympy_surfaces.laplace_beltrami_of_position, _CURVATURE)),
    Derivation("def-2.1.1", "Definition 2.1.1", "Implicit surface: normal, tangent plane, sign test, curvature",
               "implemented", reference=_implicit_adapter,
               functions=("fgraphics.implicit.implicit_gaussian_curvature",
                          "fgraphics.implicit.implicit_mean_curvature",
                          "fgraphics.implicit.implicit_principal_curvatures", "fgraphics.implicit.implicit_normal",
                          "fgraphics.implicit.tangent_plane_residual", "fgraphics.implicit.classify",
                          "fgraphics.implicit.union", "fgraphics.implicit.intersection",
                          "fgraphics.implicit.difference", "fgraphics.implicit.implicit_curve_curvature"),
               cases=_implicit_cases, tolerance=_CURVATURE,
               oracles=(Oracle("sympy-parametric-chart", sympy_surfaces.implicit_curvatures_parametric,
                               Tolerance(1e-9, "the chart's K, H at 30 digits vs Goldman's formulas in float64"),
                               ("sympy", "mpmath"), domain=lambda c: not c.undefined),)),
    Derivation("def-2.1.2", "Definition 2.1.2", "Parameterised curve: sampling, and the closest parameter t*",
               "implemented", reference=_closest_adapter,
               functions=("fgraphics.parametric.closest_parameter", "fgraphics.parametric.on_curve",
                          "fgraphics.parametric.sample_curve"),
               cases=_parametric_cases,
               tolerance=Tolerance(1e-12, "Newton to rounding on the same curve"),
               oracles=(Oracle("closed-form", closed_form_parametric.closest,
                               Tolerance(1e-9, "the circle's polar angle; the parabola's cubic by numpy's "
                                               "companion-matrix roots (≈ 1e-12 relative)"),
                               domain=lambda c: not c.undefined),)),
)
