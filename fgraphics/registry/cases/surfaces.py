"""Case families for §1.2–§1.5 and §2.1.1–§2.1.2: the named surface family (sphere, stereographic sphere, torus, ...)
with exact sympy charts, points and jets on it, curves on surfaces, geodesic starts, implicit surfaces, charts and
differential maps, and plane curves for closest points."""

from __future__ import annotations

import functools

import numpy as np

from ... import surfaces
from ...oracles.sympy.surfaces import SurfaceData
from ..core import Case


def sphere(sp, u, v, r=2):
    return [r * sp.sin(u) * sp.cos(v), r * sp.sin(u) * sp.sin(v), r * sp.cos(u)]


def sphere_stereographic(sp, a, b, r=2):
    """The same sphere through the inverse stereographic projection from the north pole."""
    d = 1 + a**2 + b**2
    return [r * 2 * a / d, r * 2 * b / d, r * (a**2 + b**2 - 1) / d]


def torus(sp, u, v, R=2, r=1):
    return [(R + r * sp.cos(v)) * sp.cos(u), (R + r * sp.cos(v)) * sp.sin(u), r * sp.sin(v)]


#: name → (ψ(sp, u, v), sample points (u, v) in the chart's regular part, what is known there)
FAMILY = {
    "sphere r = 2": (sphere, [(0.7, 0.3), (np.pi / 2, 1.0), (2.5, -2.0)], "K = 1/4, H = −1/2: umbilic"),
    "cylinder r = 1": (lambda sp, u, v: [sp.cos(u), sp.sin(u), v], [(0.0, 0.0), (1.0, 2.0)], "K = 0, H = −1/2"),
    "cone": (lambda sp, u, v: [v * sp.cos(u), v * sp.sin(u), v], [(0.3, 1.0), (2.0, 0.5)], "K = 0 (parabolic)"),
    "torus R = 2, r = 1": (torus, [(0.0, 0.0), (0.4, np.pi / 2), (1.0, np.pi), (2.0, 2.2)],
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
def numeric(name: str):
    import sympy as sp

    from ...symbolic import SymbolicSurface

    u, v = sp.symbols("u v", real=True)
    return SymbolicSurface(FAMILY[name][0](sp, u, v), u, v).numeric()


def jet_inputs(name, u, v):
    jet = numeric(name).jet(u, v)
    return dict(zip(("psi_u", "psi_v", "psi_uu", "psi_uv", "psi_vv"), jet.second))


#: The umbilics of the family (κ1 = κ2: the principal directions are undefined), from the closed forms: the sphere
#: everywhere; the paraboloid's vertex (κ1 = 2/√(1 + 4r²), κ2 = 2/(1 + 4r²)^{3/2} meet only at r = 0); the monkey
#: saddle's flat point at 0 (κ1 = κ2 = 0). The torus (1/r ≠ cos v/(R + r cos v)), cylinder, cone, saddle and the
#: minimal surfaces with K < 0 have none.
UMBILICS = {"sphere r = 2": None, "paraboloid z = u² + v²": (0.0, 0.0), "monkey saddle": (0.0, 0.0)}


def umbilic(name: str, u, v) -> bool:
    """Whether (u, v) of the named surface is an umbilic (:data:`UMBILICS`)."""
    if name not in UMBILICS:
        return False
    return UMBILICS[name] is None or bool(np.any((np.asarray(u) == UMBILICS[name][0])
                                                 & (np.asarray(v) == UMBILICS[name][1])))


def random_points(rng, name, n):
    """n points near the family's sample points (within 0.2 in each parameter, away from the chart's edges)."""
    base = FAMILY[name][1]
    return [tuple(np.array(base[int(rng.integers(len(base)))]) + rng.uniform(-0.2, 0.2, 2)) for _ in range(n)]


def surface_cases(extra=lambda rng, name, u, v: {}, *, exclude=(), first_order=False, umbilic_undefined=False):
    """Every family point, a batch of all points of one surface, random points; the sphere's pole (undefined)."""

    def cases(n: int = 20, seed: int = 0) -> list[Case]:
        rng = np.random.default_rng(seed)
        out = []
        for name, (_, points, _) in FAMILY.items():
            if name in exclude:
                continue
            for u, v in points + random_points(rng, name, max(0, n // len(FAMILY))):
                inputs = jet_inputs(name, u, v)
                more = extra(rng, name, u, v)
                if first_order:
                    inputs = {k: inputs[k] for k in ("psi_u", "psi_v")}
                inputs.update(more.get("inputs", {}))
                undefined = umbilic_undefined and umbilic(name, u, v)
                out.append(Case(f"{name} at (u, v) = ({u:.3g}, {v:.3g})", inputs,
                                SurfaceData(name, FAMILY[name][0], u, v, more.get("extra", {})), undefined=undefined))
        name = "torus R = 2, r = 1"
        u, v = np.array([p[0] for p in FAMILY[name][1]]), np.array([p[1] for p in FAMILY[name][1]])
        inputs = jet_inputs(name, u, v)
        if first_order:
            inputs = {k: inputs[k] for k in ("psi_u", "psi_v")}
        more = extra(rng, name, u[0], v[0])
        if not more:
            data = SurfaceData(name, FAMILY[name][0], u, v, {})
            out.append(Case(f"{name}, a batch of {len(u)} points", inputs, data))
        pole = jet_inputs("sphere r = 2", 0.0, 0.4)
        if first_order:
            pole = {k: pole[k] for k in ("psi_u", "psi_v")}
        pole.update(extra(rng, "sphere r = 2", 0.0, 0.4).get("inputs", {}))
        out.append(Case("sphere at its pole u = 0 (ψ_v = 0: singular chart)", pole,
                        SurfaceData("sphere r = 2", sphere, 0.0, 0.4, {}), undefined=True))
        return out

    return cases


def direction(rng, name, u, v):
    return {"inputs": {"direction": rng.normal(size=2)}}


def theta(rng, name, u, v):
    return {"inputs": {"theta": float(rng.uniform(0, 2 * np.pi))}}


def euler_cases(n: int = 20, seed: int = 0) -> list[Case]:
    """The inputs of Euler's formula κ_n(θ) = κ1 cos²θ + κ2 sin²θ as its public function takes them — κ1, κ2 and
    θ — at the family's points (θ from e1): κ1, κ2 from :func:`fgraphics.surfaces.principal_curvatures`, while the
    oracle measures κ_n along the direction θ from the surface itself (``case.data``), so a wrong κ1 or κ2 is
    caught here too. Umbilics (no principal directions: θ measures from nothing) are left out; the sphere's pole,
    where the chart is singular, gives κ1 = κ2 = NaN, which must be refused."""
    out = []
    for c in surface_cases(theta, umbilic_undefined=True)(n, seed):
        jet = {k: w for k, w in c.inputs.items() if k != "theta"}
        if c.undefined and umbilic(c.data.name, c.data.u, c.data.v):
            continue
        if c.undefined:
            out.append(Case(c.name + ": κ1 = κ2 = NaN", {"kappa1": np.nan, "kappa2": np.nan,
                                                          "theta": c.inputs["theta"]}, c.data, undefined=True))
            continue
        p = surfaces.principal_curvatures(**jet)
        out.append(Case(c.name, {"kappa1": p.kappa1, "kappa2": p.kappa2, "theta": c.inputs["theta"]}, c.data))
    return out


def scalar_field(rng, name, u, v):
    """f(u, v) = u² v + sin v on the surface: its derivatives as inputs, the formula for the oracle."""
    f = lambda sp, a, b: a**2 * b + sp.sin(b)  # noqa: E731
    inputs = {"f_u": np.array([2 * u * v]), "f_v": np.array([u * u + np.cos(v)]), "f_uu": np.array([2 * v]),
              "f_uv": np.array([2 * u]), "f_vv": np.array([-np.sin(v)])}
    return {"inputs": inputs, "extra": {"f": f}}


#: the arguments of Brioschi's formula, in the order of ``surfaces.brioschi_gaussian_curvature``
METRIC_DERIVATIVES = ("E", "F", "G", "E_u", "E_v", "F_u", "F_v", "G_u", "G_v", "E_vv", "F_uv", "G_uu")


def brioschi_cases(n: int = 20, seed: int = 0) -> list[Case]:
    """The metric and its derivatives to second order, exactly (sympy), at each family point."""
    import sympy as sp

    u, v = sp.symbols("u v", real=True)
    out = []
    for c in surface_cases(exclude=("sphere r = 2",))(n, seed):
        if c.undefined or np.ndim(c.data.u):
            continue
        psi = sp.Matrix(FAMILY[c.data.name][0](sp, u, v))
        pu, pv = psi.diff(u), psi.diff(v)
        E, F, G = pu.dot(pu), pu.dot(pv), pv.dot(pv)
        terms = (E, F, G, E.diff(u), E.diff(v), F.diff(u), F.diff(v), G.diff(u), G.diff(v), E.diff(v, 2),
                 F.diff(u, v), G.diff(u, 2))
        values = (float(x.subs({u: c.data.u, v: c.data.v}).evalf(30)) for x in terms)
        out.append(Case(c.name, dict(zip(METRIC_DERIVATIVES, values)), c.data))
    return out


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


def curve_jet(surface, curve, t):
    """The reference's inputs along the curve, from the chart's derivatives and (u, v)(t) (exact, lambdified)."""
    import sympy as sp

    s = sp.Symbol("t", real=True)
    uv = [x if isinstance(x, sp.Basic) else sp.Float(x) if isinstance(x, float) else sp.Integer(x)
          for x in curve(sp, s)]
    f = sp.lambdify(s, [uv[0], uv[1], uv[0].diff(s), uv[1].diff(s), uv[0].diff(s, 2), uv[1].diff(s, 2)])
    t = np.asarray(t, dtype=np.float64)
    u, v, du, dv, ddu, ddv = (np.broadcast_to(np.asarray(x, dtype=np.float64), t.shape) for x in f(t))
    return surfaces.curve_on_surface(*numeric(surface).jet(u, v).second, du, dv, ddu, ddv)


def curve_cases(keys):
    def cases(n: int = 20, seed: int = 0) -> list[Case]:
        rng = np.random.default_rng(seed)
        out = []
        for label, (surface, curve, ts, _) in CURVES.items():
            t_values = [np.array(ts)] + [np.array([rng.uniform(-1, 1)]) for _ in range(max(0, n // len(CURVES)))]
            for t in t_values:
                jet = curve_jet(surface, curve, t)._asdict()
                inputs = {k: jet[k] for k in keys}
                out.append(Case(f"{label} at t = {np.round(t, 3).tolist()}", inputs,
                                SurfaceData(surface, FAMILY[surface][0], 0.0, 0.0, {"curve": curve, "t": t})))
        jet = curve_jet("sphere r = 2", lambda sp, t: (1, 0 * t), [0.5])._asdict()  # a constant curve
        out.append(Case("a curve at rest (γ' = 0)", {k: jet[k] for k in keys},
                        SurfaceData("sphere r = 2", sphere, 0.0, 0.0, {"curve": lambda sp, t: (1, 0), "t": [0.5]}),
                        undefined=True))
        return out

    return cases


def geodesic_cases(n: int = 20, seed: int = 0) -> list[Case]:
    rng = np.random.default_rng(seed)
    out = []
    for i in range(max(4, n // 5)):
        u0, v0 = rng.uniform(0.8, 2.3), rng.uniform(-np.pi, np.pi)
        du, dv = rng.normal(size=2) * 0.5
        out.append(Case(f"sphere r = 2, geodesic #{i}",
                        {"surface": numeric("sphere r = 2"), "u0": u0, "v0": v0, "du0": du, "dv0": dv,
                         "t_end": 0.8, "n": 9},
                        SurfaceData("sphere r = 2", sphere, u0, v0, {})))
    out.append(Case("cylinder r = 1, a helix", {"surface": numeric("cylinder r = 1"), "u0": 0.0, "v0": 0.0,
                                                 "du0": 1.0, "dv0": 0.5, "t_end": 3.0, "n": 7},
                    SurfaceData("cylinder r = 1", FAMILY["cylinder r = 1"][0], 0.0, 0.0, {})))
    out.append(Case("zero initial velocity", {"surface": numeric("cylinder r = 1"), "u0": 0.0, "v0": 0.0,
                                              "du0": 0.0, "dv0": 0.0, "t_end": 1.0}, None, undefined=True))
    return out


def chart_cases(n: int = 20, seed: int = 0) -> list[Case]:
    """One point of the sphere seen by two charts: spherical angles and the inverse stereographic projection."""
    rng = np.random.default_rng(seed)
    out = []
    for _ in range(max(5, n // 4)):
        th, ph = rng.uniform(0.3, 2.8), rng.uniform(-3, 3)
        k = np.tan(th / 2)  # the stereographic coordinates of (θ, φ): (a, b) = cot(θ/2)... from the north pole
        a, b = np.cos(ph) / k, np.sin(ph) / k
        inputs = {k2: v2 for k2, v2 in jet_inputs("sphere r = 2", th, ph).items() if k2 in ("psi_u", "psi_v")}
        out.append(Case(f"sphere at (θ, φ) = ({th:.3g}, {ph:.3g})", inputs,
                        SurfaceData("sphere r = 2", sphere, th, ph,
                                    {"chart": sphere_stereographic, "uv": (a, b)})))
    return out


def differential_cases(n: int = 20, seed: int = 0) -> list[Case]:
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


def differential_map_cases(n: int = 20, seed: int = 0) -> list[Case]:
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
        # d₀f' of f' = φ̃ ∘ R ∘ ψ by the chain rule through the inverse chart φ̃(q) = (arccos q_z, atan2(q_y, q_x)):
        # dq = R A, dθ̃ = −dq_z/√(1 − q_z²), dφ̃ = (q_x dq_y − q_y dq_x)/(q_x² + q_y²) — not the item's formula inverted
        dq = R @ A
        B = np.stack([-dq[2] / np.sqrt(1 - q[2] ** 2), (q[0] * dq[1] - q[1] * dq[0]) / (q[0] ** 2 + q[1] ** 2)])
        out.append(Case(f"rotation of S² #{i}", {"dpsi": A, "df_coordinates": B, "dpsi_tilde": C}, (R, p)))
    return out


