"""Answers for the ``fgraphics curve | surface | quat`` commands: exact (sympy) where the input is exact, with
float values beside, and ``--expect`` checks.

Every answer is a dict ``name → {"exact": text, "value": float or list of floats}``. Formulas are read by
:mod:`fgraphics.expressions` (never evaluated as code).
"""

from __future__ import annotations

from typing import Any

import numpy as np

from . import expressions

__all__ = ["curve_answer", "surface_answer", "quaternion_answer", "check", "QUATERNION_OPERATIONS"]

QUATERNION_OPERATIONS = ("mul", "conj", "inv", "norm", "rotate", "exp", "log", "pow")


def _entry(value) -> dict[str, Any]:
    import sympy as sp

    if isinstance(value, sp.MatrixBase) or isinstance(value, (list, tuple)):
        items = list(value)
        return {"exact": "(" + ", ".join(str(sp.simplify(x)) for x in items) + ")",
                "value": [float(sp.N(x, 20)) for x in items]}
    return {"exact": str(sp.simplify(value)), "value": float(sp.N(value, 20))}


def _point(text: str, n: int) -> list:
    values = expressions.parse_numbers(text, length=n)
    return values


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
