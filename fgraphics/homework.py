"""Answers for the ``fgraphics curve | surface | implicit | quat | mesh | icp | mls`` commands: exact (sympy)
where the input is exact, with float values beside, and ``--expect`` checks.

Every answer is a dict ``name → {"exact": text, "value": float or list of floats}``. Formulas are read by
:mod:`fgraphics.expressions` (never evaluated as code).
"""

from __future__ import annotations

from typing import Any

import numpy as np

from . import expressions

__all__ = ["curve_answer", "surface_answer", "implicit_answer", "quaternion_answer", "mesh_answer", "icp_answer",
           "mls_answer", "check", "QUATERNION_OPERATIONS"]

QUATERNION_OPERATIONS = ("mul", "conj", "inv", "norm", "rotate", "exp", "log", "pow")


def _entry(value) -> dict[str, Any]:
    """An exact answer: its text, its LaTeX and its float value(s)."""
    import sympy as sp

    if isinstance(value, sp.MatrixBase) or isinstance(value, (list, tuple)):
        items = [sp.simplify(x) for x in value]
        return {"exact": "(" + ", ".join(str(x) for x in items) + ")",
                "latex": r"\left(" + ", ".join(sp.latex(x) for x in items) + r"\right)",
                "value": [float(sp.N(x, 20)) for x in items]}
    value = sp.simplify(value)
    return {"exact": str(value), "latex": sp.latex(value), "value": float(sp.N(value, 20))}


def _point(text: str, n: int | None) -> list:
    return expressions.parse_numbers(text, length=n)


def curve_answer(formula: str, at: str, parameter: str = "t") -> dict[str, dict]:
    """§1.1 at one parameter value: speed, T̂, N̂, B̂, κ, τ (and κ_s for plane curves), exactly.

    Notes: Definitions 1.1.2–1.1.8, through :class:`fgraphics.symbolic.SymbolicCurve`.
    """
    from .symbolic import SymbolicCurve

    components = expressions.parse_vector(formula, [parameter], length=(2, 3))
    import sympy as sp

    t = sp.Symbol(parameter, real=True)
    (t0,) = _point(at, 1)
    answer = SymbolicCurve(components, t).at(t0)
    out = {name: _entry(value) for name, value in answer.exact.items()}
    out.update({name: {"exact": "undefined", "value": None, "why": why} for name, why in answer.undefined.items()})
    return out


def surface_answer(formula: str, at: str, parameters: tuple[str, str] = ("u", "v")) -> dict[str, dict]:
    """§1.2–§1.4 at one (u, v): N̂, E, F, G, e, f, g, K, H, κ1, κ2, exactly.

    Notes: Definitions 1.2.7, 1.3.1, 1.3.2, 1.4.2, 1.4.3, through :class:`fgraphics.symbolic.SymbolicSurface`.
    """
    import sympy as sp

    from .symbolic import SymbolicSurface

    components = expressions.parse_vector(formula, list(parameters), length=3)
    u, v = (sp.Symbol(p, real=True) for p in parameters)
    u0, v0 = _point(at, 2)
    answer = SymbolicSurface(components, u, v).at(u0, v0)
    out = {name: _entry(value) for name, value in answer.exact.items()}
    out.update({name: {"exact": "undefined", "value": None, "why": why} for name, why in answer.undefined.items()})
    return out


def implicit_answer(formula: str, at: str) -> dict[str, dict]:
    """An implicit curve f(x, y) = 0 or surface f(x, y, z) = 0 at a point: f, ∇f, the unit normal, the sign test,
    and the curvature (κ of a curve; Goldman's K and H of a surface), exactly.

    Notes: Definition 2.1.1 and §2.1.1 (with the signs of :mod:`fgraphics.implicit`: f < 0 inside, N̂ = ∇f/‖∇f‖).
    """
    import sympy as sp

    point = _point(at, None)
    if len(point) not in (2, 3):
        raise ValueError(f"--at: expected 2 or 3 coordinates, got {len(point)}")
    names = ["x", "y", "z"][: len(point)]
    f = expressions.parse(formula, names)
    X = [sp.Symbol(c, real=True) for c in names]
    at_point = dict(zip(X, point))
    grad = sp.Matrix([f.diff(c) for c in X])
    H = sp.hessian(f, X)
    g0, H0, f0 = grad.subs(at_point), H.subs(at_point), f.subs(at_point)
    norm = sp.sqrt(sp.simplify(g0.dot(g0)))
    out = {"f": _entry(f0), "gradient": _entry(g0)}
    side = sp.sign(sp.simplify(f0))
    out["side"] = {"exact": {-1: "inside", 0: "on", 1: "outside"}[int(side)], "value": float(side)}
    if norm == 0:
        out["normal"] = {"exact": "undefined", "value": None, "why": "∇f = 0: a singular point"}
        return out
    out["normal"] = _entry(g0 / norm)
    if len(X) == 2:
        fx, fy = g0
        kappa = (fy**2 * H0[0, 0] - 2 * fx * fy * H0[0, 1] + fx**2 * H0[1, 1]) / norm**3
        out["kappa"] = _entry(kappa)
    else:
        bordered = H0.row_join(g0).col_join(g0.T.row_join(sp.Matrix([[0]])))
        out["K"] = _entry(-bordered.det() / norm**4)
        out["H"] = _entry((g0.dot(H0 * g0) - norm**2 * H0.trace()) / (2 * norm**3))
    return out


def quaternion_answer(operation: str, q: str, other: str | None = None, vector: str | None = None,
                      rho: str | None = None) -> dict[str, dict]:
    """A quaternion operation, exactly with sympy's ``Quaternion`` (Hamilton, scalar first) and in float64 with
    :mod:`fgraphics.quaternion` beside it (the two must agree; a disagreement is an error).

    Notes: §3.3 (Definitions 3.3.1–3.3.4, Theorem 3.3.1; exp, log and power of §3.3.3).
    """
    import sympy as sp
    from sympy.algebras.quaternion import Quaternion

    from . import quaternion as Q

    if operation not in QUATERNION_OPERATIONS:
        raise ValueError(f"operation: expected one of {', '.join(QUATERNION_OPERATIONS)}, got {operation!r}")
    a = expressions.parse_quaternion(q)
    qa = Quaternion(*a)
    numeric = np.array([float(x) for x in a])

    def as_list(x: Quaternion):
        return [x.a, x.b, x.c, x.d]

    if operation == "mul":
        if other is None:
            raise ValueError("mul needs a second quaternion (--with)")
        b = expressions.parse_quaternion(other)
        exact = as_list(qa * Quaternion(*b))
        value = Q.multiply(numeric, np.array([float(x) for x in b]))
    elif operation == "conj":
        exact, value = as_list(qa.conjugate()), Q.conjugate(numeric)
    elif operation == "inv":
        if all(x == 0 for x in a):
            raise ValueError("the zero quaternion has no inverse")
        exact, value = as_list(qa.inverse()), Q.inverse(numeric)
    elif operation == "norm":
        exact, value = qa.norm(), Q.norm(numeric)
    elif operation == "rotate":
        if vector is None:
            raise ValueError("rotate needs a vector (--vector x,y,z)")
        x = _point(vector, 3)
        norm = sp.sqrt(sum(c**2 for c in a))
        if sp.simplify(norm - 1) != 0:
            raise ValueError(f"rotate needs a unit quaternion, |q| = {sp.simplify(norm)}")
        exact = list(Quaternion.rotate_point(tuple(x), qa))
        value = Q.rotate(numeric, np.array([float(c) for c in x]))
    elif operation == "exp":
        exact, value = as_list(qa.exp()), Q.exp(numeric)
    elif operation == "log":
        exact, value = as_list(qa.log()), Q.log(numeric)
    else:
        if rho is None:
            raise ValueError("pow needs an exponent (--rho)")
        r = expressions.parse(rho)
        exact = as_list((sp.simplify(r) * qa.log()).exp())
        value = Q.power(numeric, float(r))
    result = _entry(exact)
    result["value"] = np.atleast_1d(value).tolist() if np.ndim(value) else float(value)
    exact_values = np.atleast_1d(np.array(_entry(exact)["value"], dtype=np.float64))
    if not np.allclose(exact_values, np.atleast_1d(value), rtol=1e-12, atol=1e-12):
        raise ValueError(f"internal disagreement between sympy ({exact_values}) and fgraphics ({value})")
    return {"result": result}


def _numeric(value) -> dict[str, Any]:
    """A float answer (no exact form): ``value`` a float or a flat list of floats."""
    a = np.asarray(value, dtype=np.float64)
    return {"exact": "—", "value": float(a) if a.ndim == 0 else a.reshape(-1).tolist()}


def _floats(text: str, n: int) -> np.ndarray:
    return np.array([float(x) for x in _point(text, n)], dtype=np.float64)


def _mesh(source: str):
    """A mesh file, or a generated one: ``sphere:RINGS,SEGMENTS``, ``torus:R,r,NU,NV``."""
    from .mesh import generate, io

    if source.startswith("sphere:"):
        n, m = (int(x) for x in source.split(":", 1)[1].split(","))
        return generate.uv_sphere(1.0, n, m)
    if source.startswith("torus:"):
        R, r, nu, nv = source.split(":", 1)[1].split(",")
        return generate.torus(float(R), float(r), int(nu), int(nv))
    return io.load_mesh(source)


def mesh_answer(source: str) -> dict[str, dict]:
    """Counts, χ, genus, manifoldness, the Gauss–Bonnet total Σ Θ, and the range of the discrete H and K.

    Notes: Definition 2.1.3 and §1.6.1.
    """
    from .mesh import curvature, topology

    V, F = _mesh(source)
    report = topology.is_manifold(V, F)
    out = {"vertices": _numeric(len(V)), "faces": _numeric(len(F)), "edges": _numeric(len(topology.edges(F))),
           "euler_characteristic": _numeric(topology.euler_characteristic(F)),
           "boundary_loops": _numeric(len(topology.boundary_loops(F))),
           "manifold": {"exact": "yes" if report.is_manifold else "no: " + "; ".join(report.reasons),
                        "value": float(report.is_manifold)}}
    if report.is_manifold:
        out["genus"] = _numeric(topology.genus(F))
        defect = curvature.angle_defect(V, F)
        out["total_gaussian_curvature"] = _numeric(np.sum(defect))
        H = curvature.mean_curvature(V, F)
        K = curvature.gaussian_curvature(V, F)
        out["H_min_max"] = _numeric([H.min(), H.max()])
        out["K_min_max"] = _numeric([K.min(), K.max()])
    return out


def icp_answer(source: str, target: str, *, weights: str = "notes", method: str = "point-to-point",
               max_iterations: int = 100) -> dict[str, dict]:
    """ICP of two mesh files (or generated meshes): the motion source → target, the last error, iterations.

    Notes: §2.2.1 and Theorem 2.2.1.
    """
    from . import icp
    from .mesh import normals

    VS, _ = _mesh(source)
    VT, FT = _mesh(target)
    options = {"weights": weights, "method": method, "max_iterations": max_iterations}
    if method == "point-to-plane":
        options["target_normals"] = normals.vertex_normals(VT, FT)
    result = icp.icp(VS, VT, **options)
    return {"R": _numeric(result.transform.R), "t": _numeric(result.transform.t),
            "error": _numeric(result.errors[-1]), "iterations": _numeric(result.iterations),
            "stopped": {"exact": result.reason, "value": float(result.converged)}}


def mls_answer(source: str, point: str, h: str, *, degree: int = 2) -> dict[str, dict]:
    """The MLS projection F(r) of a point r onto the point-set surface of a file's (or a generated mesh's)
    vertices: the projected point, the reference plane's normal (sign arbitrary), the distance moved and the
    residual ‖F(F(r)) − F(r)‖ of the projection property.

    Notes: Definition 2.1.4 and §2.1.4 (Gaussian weights θ(d) = exp(−d²/h²), a bivariate polynomial of ``degree``).
    """
    from . import pointset

    P, _ = _mesh(source)
    r = _floats(point, 3)
    width = float(expressions.parse(h))
    projected, normal = pointset.mls_project(P, r, width, degree=degree)
    again, _ = pointset.mls_project(P, projected, width, degree=degree)
    return {"projected": _numeric(projected), "normal": _numeric(normal),
            "distance": _numeric(np.linalg.norm(projected - r)),
            "projection_residual": _numeric(np.linalg.norm(again - projected))}


def check(answers: dict[str, dict], expectations: list[str], tolerance: float) -> list[dict]:
    """``NAME=VALUE`` expectations against the answers: |got − expected| ≤ tolerance · max(1, |expected|)."""
    out = []
    for item in expectations:
        if "=" not in item:
            raise ValueError(f"--expect: expected NAME=VALUE, got {item!r}")
        name, text = (s.strip() for s in item.split("=", 1))
        if name not in answers:
            raise ValueError(f"--expect: no quantity {name!r}; there are {', '.join(answers)}")
        got = answers[name]["value"]
        if got is None:
            out.append({"name": name, "expected": text, "got": None, "ok": False, "difference": None,
                        "why": answers[name].get("why", "undefined")})
            continue
        expected = [float(x) for x in (expressions.parse_numbers(text) if np.ndim(got) else [expressions.parse(text)])]
        g = np.atleast_1d(np.asarray(got, dtype=np.float64))
        e = np.asarray(expected, dtype=np.float64)
        if g.shape != e.shape:
            out.append({"name": name, "expected": text, "got": got, "ok": False, "difference": None,
                        "why": f"expected {e.size} component(s), the answer has {g.size}"})
            continue
        difference = float(np.max(np.abs(g - e) / np.maximum(1.0, np.abs(e))))
        out.append({"name": name, "expected": text, "got": got, "ok": difference <= tolerance,
                    "difference": difference, "tolerance": tolerance})
    return out
