"""Case families for §2.1.1–§2.1.2: implicit spheres and tori (with their charts, to compare with the parametric
curvatures), and plane curves (a circle, a parabola) with points whose closest parameter is sought."""

from __future__ import annotations

import numpy as np

from ...oracles.sympy.surfaces import SurfaceData
from ..core import Case
from .surfaces import sphere, torus


def implicit_cases(n: int = 20, seed: int = 0) -> list[Case]:
    """Points of implicit surfaces given by a parametric chart: ∇f and H_f there (exact, lambdified)."""
    import sympy as sp

    x, y, z = sp.symbols("x y z", real=True)
    a, b, c = 2.0, 1.5, 1.0
    shapes = {
        "sphere r = 2": (x**2 + y**2 + z**2 - 4, sphere),
        "ellipsoid (2, 1.5, 1)": ((x / a) ** 2 + (y / b) ** 2 + (z / c) ** 2 - 1,
                                  lambda sp, u, v: [a * sp.sin(u) * sp.cos(v), b * sp.sin(u) * sp.sin(v),
                                                    c * sp.cos(u)]),
        "torus R = 2, r = 1": ((sp.sqrt(x**2 + y**2) - 2) ** 2 + z**2 - 1, torus),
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


PLANE_CURVES = {
    "circle": (lambda t: 2.0 * np.stack([np.cos(t), np.sin(t)], -1),
               lambda t: 2.0 * np.stack([-np.sin(t), np.cos(t)], -1),
               lambda t: -2.0 * np.stack([np.cos(t), np.sin(t)], -1)),
    "parabola": (lambda t: np.stack([t, t * t], -1), lambda t: np.stack([np.ones_like(t), 2 * t], -1),
                 lambda t: np.stack([np.zeros_like(t), np.full_like(t, 2.0)], -1)),
}


def _closest(label: str, curve: str, domain, points, undefined: bool = False) -> Case:
    """A closest-parameter case: γ, γ', γ'' of the named plane curve as ``closest_parameter`` takes them, the
    domain and the points; ``data`` names the curve for the closed form."""
    functions = dict(zip(("gamma", "gamma_prime", "gamma_second"), PLANE_CURVES[curve]))
    return Case(label, {**functions, "points": points, "domain": domain}, {"curve": curve}, undefined=undefined)


def parametric_cases(n: int = 20, seed: int = 0) -> list[Case]:
    """The circle of radius 2 on [0, 2π) and on a quarter arc (end points closest for most points), the parabola
    (t, t²) on [−1.5, 1.5]: random points, points on the curve; an empty domain (undefined)."""
    rng = np.random.default_rng(seed)
    out = [_closest("circle R = 2, [0, 6], points on it", "circle", (0.0, 6.0),
                    2.0 * np.stack([np.cos([0.5, 3.0]), np.sin([0.5, 3.0])], -1))]
    for k in range(max(1, n // 5)):
        out.append(_closest(f"circle R = 2, [0, 6], random points #{k}", "circle", (0.0, 6.0),
                            rng.normal(size=(8, 2)) * 3))
        out.append(_closest(f"circle R = 2, a quarter arc [0, π/2], random points #{k}", "circle", (0.0, np.pi / 2),
                            rng.normal(size=(8, 2)) * 3))
        out.append(_closest(f"parabola (t, t²), [−1.5, 1.5], random points #{k}", "parabola", (-1.5, 1.5),
                            rng.uniform(-2, 2, size=(8, 2))))
    out.append(_closest("an empty domain [1, 1]", "parabola", (1.0, 1.0), np.zeros((1, 2)), undefined=True))
    return out

