"""``fgraphics curve | surface | implicit``: the differential geometry of §1.1–§1.4 and §2.1.1 at a point (or for
every parameter value), exactly with sympy under the budget, in float64 with the reference past it.

The exact forms are those of :mod:`fgraphics.symbolic`; the float64 fallback differentiates the formula exactly
(cheap) and evaluates the reference functions of :mod:`fgraphics.curves`, :mod:`fgraphics.surfaces` and
:mod:`fgraphics.implicit` there. Before either, the formula and its derivatives are evaluated at the point: a
value that is infinite, complex, undefined or beyond float64 is refused with the quantity, the point and why.
"""

from __future__ import annotations

import argparse

import numpy as np

from . import answers, expressions

__all__ = ["add_parser", "curve_answer", "curve_numeric", "surface_answer", "surface_numeric", "implicit_answer",
           "implicit_numeric", "CURVE_NAMES", "SURFACE_NAMES", "IMPLICIT_NAMES"]

CURVE_NAMES = {"gamma": "γ(t)", "gamma_prime": "γ′(t)", "gamma_second": "γ″(t)", "gamma_third": "γ‴(t)",
               "prime_x_second": "γ′ × γ″", "speed": "s′ = ‖γ′‖", "T": "T̂", "N": "N̂", "B": "B̂", "kappa": "κ",
               "kappa_s": "κₛ (plane curves)", "tau": "τ"}
SURFACE_NAMES = {"psi": "ψ", "psi_u": "ψ_u", "psi_v": "ψ_v", "psi_uu": "ψ_uu", "psi_uv": "ψ_uv", "psi_vv": "ψ_vv",
                 "N": "N̂", "E": "E", "F": "F", "G": "G", "e": "e", "f": "f", "g": "g", "K": "K", "H": "H",
                 "kappa1": "κ1", "kappa2": "κ2"}
IMPLICIT_NAMES = {"f": "f", "gradient": "∇f", "side": "inside / on / outside", "normal": "N̂ = ∇f/‖∇f‖",
                  "kappa": "κ (curves)", "K": "K (surfaces)", "H": "H (surfaces)"}

_PRIMES = ("γ", "γ′", "γ″", "γ‴")


def _where(names, point) -> str:
    return ", ".join(f"{n} = {p}" for n, p in zip(names, point))


def _strip(at: str | None) -> str | None:
    return None if at is None else at.strip()


def _general(at: str | None, names: list[str]) -> bool:
    """No ``--at``, or ``--at`` naming the parameters themselves: the answer for every parameter value."""
    return at is None or [s.strip() for s in at.split(",")] == names


def _point(at: str, n: int, names: list[str]) -> list:
    values = expressions.parse_numbers(at, length=n)
    for name, x in zip(names, values):
        answers.to_float(x, f"--at {name}")
    return values


def _precheck(vectors: dict, at: dict, where: str) -> None:
    """Each named vector of sympy expressions evaluated at the point: finite and real, or a ValueError."""
    for label, vector in vectors.items():
        for c, component in enumerate(vector, 1):
            answers.to_float(component.subs(at), f"{label} at {where} (component {c}: {component})")


def _kink(formulas, at: dict, where: str) -> None:
    """Refuse a point where a component is not differentiable: |g| (or sign g, Heaviside g, δ(g) in its
    derivatives) with g = 0 there, where the one-sided derivatives differ — the derivatives the notes' quantities
    need do not exist."""
    import sympy as sp

    for formula in formulas:
        for atom in formula.atoms(sp.Abs, sp.sign, sp.Heaviside, sp.DiracDelta):
            if sp.simplify(atom.args[0].subs(at)).is_zero:  # (a float 0.0 is not == 0 in sympy)
                raise ValueError(f"the formula is not differentiable at {where}: {atom} has a kink there "
                                 f"({atom.args[0]} = 0); the one-sided derivatives differ")


def _removable(components, t, t0, where: str):
    """Components that are 0/0 at t0 but have a limit there (sin(t)/t at 0) replaced by their Taylor polynomial
    of degree 4 about t0, whose value and first three derivatives at t0 are the limits of γ's; None where a
    component's series has no such polynomial (a pole, a log, a fractional power)."""
    import sympy as sp

    out = []
    for c in components:
        series = sp.series(c, t, t0, 5).removeO()
        if not series.is_polynomial(t):
            return None
        out.append(sp.expand(series))
    return out, (f"γ is 0/0 at {where}: answered by its limit there (γ replaced by its Taylor polynomial of "
                 "degree 4, whose derivatives at the point are the limits of γ's)")


#: where a formula answer (for every parameter value) is sampled, so that ``--expect`` can check a formula
SAMPLES = {1: [(0.3,), (0.7,), (1.3,)], 2: [(0.3, 0.7), (0.7, 1.3), (1.3, 0.3)]}


def _sampled(items: list, symbols: list) -> dict:
    """The values of formula components at the :data:`SAMPLES` points (None where undefined there)."""
    points, values = SAMPLES[len(symbols)], []
    for point in points:
        try:
            values.append([answers.to_float(x.subs(dict(zip(symbols, point))), "the answer") for x in items])
        except (ValueError, TypeError):
            values.append(None)
    return {"variables": [str(x) for x in symbols], "points": [list(p) for p in points], "values": values}


def _formula_entry(value, label: str, symbols: list) -> dict:
    """An exact form that may still contain the parameters (the answer for every parameter value), with its
    values at the sample points. ``value`` is already simplified (by :mod:`fgraphics.symbolic` or the caller):
    simplifying again doubled the work of a formula answer."""
    import sympy as sp

    vector = isinstance(value, sp.MatrixBase) or isinstance(value, (list, tuple))
    items = list(value) if vector else [value]
    if not any(x.free_symbols for x in items):
        return answers.exact_entry(items if vector else items[0], label, label=label)
    exact = "(" + ", ".join(map(str, items)) + ")" if vector else str(items[0])
    latex = r"\left(" + ", ".join(sp.latex(x) for x in items) + r"\right)" if vector else sp.latex(items[0])
    return {"exact": exact, "latex": latex, "value": None, "label": label, "why": "a formula",
            "samples": _sampled(items, symbols)}


def _entries(exact: dict, undefined: dict, labels: dict, symbols: list | None) -> dict:
    """Entries of the exact answers: at a point, or (``symbols`` given) as formulas in those parameters."""
    out = {}
    for name in labels:
        if name in exact:
            out[name] = (_formula_entry(exact[name], labels[name], symbols) if symbols
                         else answers.exact_entry(exact[name], labels[name], label=labels[name]))
        elif name in undefined:
            out[name] = answers.undefined_entry(undefined[name], label=labels[name])
    return out


def _curve(formula: str, parameter: str):
    import sympy as sp

    from ..symbolic import SymbolicCurve

    components = expressions.parse_vector(formula, [parameter], length=(2, 3))
    t = sp.Symbol(parameter, real=True)
    return SymbolicCurve(components, t), t


def curve_answer(formula: str, at: str | None, parameter: str = "t") -> dict[str, dict]:
    """§1.1 at one parameter value (or, with ``at`` None or the parameter, for every t): γ, γ′, γ″, γ‴, γ′ × γ″,
    s′, T̂, N̂, B̂, κ, τ (κₛ for plane curves), exactly.

    Notes: Definitions 1.1.2–1.1.8, through :class:`fgraphics.symbolic.SymbolicCurve`.
    """
    import sympy as sp

    from ..symbolic import SymbolicCurve

    at = _strip(at)
    curve, t = _curve(formula, parameter)
    general = _general(at, [parameter])
    t0 = t if general else _point(at, 1, [parameter])[0]
    note = ""
    if not general:
        where = f"{parameter} = {at}"
        derivatives = {_PRIMES[r]: curve.derivative(r) for r in range(4)}
        _kink([x for d in derivatives.values() for x in d], {t: t0}, where)
        try:
            _precheck(derivatives, {t: t0}, where)
        except ValueError as exc:
            limit = _removable(list(curve.derivative(0)), t, t0, where) if "0/0" in str(exc) else None
            if limit is None:
                raise
            curve, note = SymbolicCurve(limit[0], t), limit[1]
            _precheck({_PRIMES[r]: curve.derivative(r) for r in range(4)}, {t: t0}, where)
    result = curve.at(t0)
    exact = dict(result.exact)
    d1, d2, d3 = (sp.simplify(curve.derivative(r).subs(t, t0)) for r in (1, 2, 3))
    exact.update(gamma_prime=d1, gamma_second=d2, gamma_third=d3)
    if curve.dim == 3:
        exact["prime_x_second"] = sp.simplify(d1.cross(d2))
    entries = _entries(exact, result.undefined, CURVE_NAMES, [t] if general else None)
    return (entries, note) if note else entries


def _lambdified(vectors: list, symbols: list, point: list[float], where: str) -> list[np.ndarray]:
    """Float64 values of sympy vectors at a point (numpy's arithmetic), refused when not finite."""
    import sympy as sp

    at = dict(zip(symbols, point))
    described = ", ".join(f"{x} = {answers.format_number(p)}" for x, p in zip(symbols, point))
    out = []
    for r, vector in enumerate(vectors):
        _kink(vector, at, described)
        # δ(g) (the second derivative of |g|) is 0 away from g = 0, the only place the kink check lets through
        vector = [x.replace(sp.DiracDelta, lambda *args: sp.Integer(0)) for x in vector]
        f = sp.lambdify(symbols, vector, modules="numpy")
        with np.errstate(all="ignore"):
            value = np.array([complex(x) for x in f(*point)])
        if not np.all(np.isfinite(value)) or np.any(value.imag != 0):
            raise ValueError(f"{where[r]} is not a finite real number in float64")
        out.append(value.real.astype(np.float64))
    return out


def _safely(fn, *args):
    """fn(*args), or an undefined entry with the reference's reason."""
    try:
        return fn(*args)
    except ValueError as exc:
        return exc


def _numeric_entries(values: dict, labels: dict, matrix: tuple = ()) -> dict:
    out = {}
    for name in labels:
        if name not in values:
            continue
        value = values[name]
        out[name] = (answers.undefined_entry(str(value), label=labels[name]) if isinstance(value, Exception)
                     else answers.numeric_entry(value, label=labels[name], matrix=name in matrix))
    return out


def curve_numeric(formula: str, at: str | None, parameter: str = "t") -> dict[str, dict]:
    """The §1.1 quantities in float64: the exact derivatives evaluated at the point, then the reference
    (:mod:`fgraphics.curves`)."""
    from .. import curves

    at = _strip(at)
    if _general(at, [parameter]):
        raise ValueError("the answer for every t is a formula: only exact work gives it (a larger --budget)")
    curve, t = _curve(formula, parameter)
    t0 = answers.to_float(_point(at, 1, [parameter])[0], f"--at {parameter}")
    g, d1, d2, d3 = _lambdified([curve.derivative(r) for r in range(4)], [t], [t0],
                                [f"{p} at {parameter} = {at}" for p in _PRIMES])
    values = {"gamma": g, "gamma_prime": d1, "gamma_second": d2, "gamma_third": d3, "speed": curves.speed(d1),
              "T": _safely(curves.unit_tangent, d1), "kappa": _safely(curves.curvature, d1, d2),
              "N": _safely(curves.unit_normal, d1, d2)}
    if len(g) == 3:
        values.update(prime_x_second=np.cross(d1, d2), B=_safely(curves.binormal, d1, d2),
                      tau=_safely(curves.torsion, d1, d2, d3))
    else:
        values["kappa_s"] = _safely(curves.signed_curvature, d1, d2)
    return _numeric_entries(values, CURVE_NAMES)


_SURFACE_DERIVATIVES = {"psi": (0, 0), "psi_u": (1, 0), "psi_v": (0, 1), "psi_uu": (2, 0), "psi_uv": (1, 1),
                        "psi_vv": (0, 2)}


def _surface(formula: str, parameters):
    import sympy as sp

    from ..symbolic import SymbolicSurface

    components = expressions.parse_vector(formula, list(parameters), length=3)
    u, v = (sp.Symbol(p, real=True) for p in parameters)
    return SymbolicSurface(components, u, v), u, v


def surface_answer(formula: str, at: str | None, parameters: tuple[str, str] = ("u", "v")) -> dict[str, dict]:
    """§1.2–§1.4 at one (u, v) (or for every (u, v)): ψ and its derivatives, N̂, E, F, G, e, f, g, K, H, κ1, κ2,
    exactly.

    Notes: Definitions 1.2.7, 1.3.1, 1.3.2, 1.4.2, 1.4.3, through :class:`fgraphics.symbolic.SymbolicSurface`.
    """
    import sympy as sp

    at = _strip(at)
    surface, u, v = _surface(formula, parameters)
    general = _general(at, list(parameters))
    u0, v0 = (u, v) if general else _point(at, 2, list(parameters))
    at_point = {u: u0, v: v0}
    derivatives = {name: surface.derivative(i, j) for name, (i, j) in _SURFACE_DERIVATIVES.items()}
    if not general:
        _kink([x for d in derivatives.values() for x in d], at_point, _where(parameters, (u0, v0)))
        _precheck({SURFACE_NAMES[n]: d for n, d in derivatives.items()}, at_point, _where(parameters, (u0, v0)))
    result = surface.at(u0, v0)
    exact = {name: sp.simplify(d.subs(at_point)) for name, d in derivatives.items()} | dict(result.exact)
    return _entries(exact, result.undefined, SURFACE_NAMES, [u, v] if general else None)


def surface_numeric(formula: str, at: str | None, parameters: tuple[str, str] = ("u", "v")) -> dict[str, dict]:
    """The §1.2–§1.4 quantities in float64 (the exact derivatives at the point, then :mod:`fgraphics.surfaces`)."""
    from .. import surfaces

    at = _strip(at)
    if _general(at, list(parameters)):
        raise ValueError("the answer for every (u, v) is a formula: only exact work gives it (a larger --budget)")
    surface, u, v = _surface(formula, parameters)
    point = [answers.to_float(x, "--at") for x in _point(at, 2, list(parameters))]
    names = list(_SURFACE_DERIVATIVES)
    values = dict(zip(names, _lambdified([surface.derivative(i, j) for i, j in _SURFACE_DERIVATIVES.values()],
                                         [u, v], point, [f"{SURFACE_NAMES[n]} at {at}" for n in names])))
    jet = [values[n] for n in names[1:]]
    normal = _safely(surfaces.gauss_map, *jet[:2])
    values["N"] = normal
    if isinstance(normal, Exception):
        values.update({n: normal for n in ("E", "F", "G", "e", "f", "g", "K", "H", "kappa1", "kappa2")})
        return _numeric_entries(values, SURFACE_NAMES)
    I = surfaces.first_fundamental_form(*jet[:2])
    II = surfaces.second_fundamental_form(*jet)
    values.update(E=I[0, 0], F=I[0, 1], G=I[1, 1], e=II[0, 0], f=II[0, 1], g=II[1, 1],
                  K=surfaces.gaussian_curvature(*jet), H=surfaces.mean_curvature(*jet))
    kappa = surfaces.principal_curvatures(*jet, umbilic="nan")
    values.update(kappa1=kappa[0], kappa2=kappa[1])
    return _numeric_entries(values, SURFACE_NAMES)


def _implicit(formula: str, at: str):
    import sympy as sp

    point = expressions.parse_numbers(at, length=(2, 3))
    names = ["x", "y", "z"][: len(point)]
    f = expressions.parse(formula, names)
    X = [sp.Symbol(c, real=True) for c in names]
    return f, X, point, names


def implicit_answer(formula: str, at: str) -> dict[str, dict]:
    """An implicit curve f(x, y) = 0 or surface f(x, y, z) = 0 at a point: f, ∇f, the unit normal, the sign test,
    and the curvature (κ of a curve; Goldman's K and H of a surface), exactly.

    Notes: Definition 2.1.1 and §2.1.1 (with the signs of :mod:`fgraphics.implicit`: f < 0 inside, N̂ = ∇f/‖∇f‖).
    """
    import sympy as sp

    if at is None:
        raise ValueError("--at X,Y[,Z]: the point where f is evaluated")
    f, X, point, names = _implicit(formula, at.strip())
    at_point = dict(zip(X, point))
    grad = sp.Matrix([f.diff(c) for c in X])
    H = sp.hessian(f, X)
    where = _where(names, point)
    _kink([f, *grad, *H], at_point, where)
    _precheck({"f": [f], "∇f": list(grad), "the Hessian of f": list(H)}, at_point, where)
    g0, H0, f0 = grad.subs(at_point), H.subs(at_point), f.subs(at_point)
    norm = sp.sqrt(sp.simplify(g0.dot(g0)))
    out = {"f": answers.exact_entry(f0, "f"), "gradient": answers.exact_entry(g0, "∇f")}
    side = sp.sign(sp.simplify(f0))
    out["side"] = {"exact": {-1: "inside", 0: "on", 1: "outside"}[int(side)], "value": float(side)}
    if norm == 0:
        out["normal"] = answers.undefined_entry("∇f = 0: a singular point")
        return out
    out["normal"] = answers.exact_entry(g0 / norm, "N̂")
    if len(X) == 2:
        fx, fy = g0
        out["kappa"] = answers.exact_entry((fy**2 * H0[0, 0] - 2 * fx * fy * H0[0, 1] + fx**2 * H0[1, 1]) / norm**3,
                                           "κ")
    else:
        bordered = H0.row_join(g0).col_join(g0.T.row_join(sp.Matrix([[0]])))
        out["K"] = answers.exact_entry(-bordered.det() / norm**4, "K")
        out["H"] = answers.exact_entry((g0.dot(H0 * g0) - norm**2 * H0.trace()) / (2 * norm**3), "H")
    return out


def implicit_numeric(formula: str, at: str) -> dict[str, dict]:
    """f, ∇f, the side, N̂ and the curvature in float64 (exact derivatives, then :mod:`fgraphics.implicit`)."""
    import sympy as sp

    from .. import implicit

    if at is None:
        raise ValueError("--at X,Y[,Z]: the point where f is evaluated")
    f, X, point, names = _implicit(formula, at.strip())
    p = [answers.to_float(x, "--at") for x in point]
    n = len(X)
    f0, grad, hessian = _lambdified([[f], [f.diff(c) for c in X], list(sp.hessian(f, X))], X, p,
                                    ["f", "∇f", "the Hessian of f"])
    hessian = hessian.reshape(n, n)
    values = {"f": f0[0], "gradient": grad, "side": implicit.classify(f0[0]),
              "normal": _safely(implicit.implicit_normal, grad)}
    if not isinstance(values["normal"], Exception):
        if n == 2:
            values["kappa"] = implicit.implicit_curve_curvature(grad, hessian)
        else:
            values["K"] = implicit.implicit_gaussian_curvature(grad, hessian)
            values["H"] = implicit.implicit_mean_curvature(grad, hessian)
    out = _numeric_entries(values, IMPLICIT_NAMES)
    side = int(np.sign(values["side"]))
    out["side"] = {"exact": {-1: "inside", 0: "on", 1: "outside"}[side], "value": float(side)}
    return out


def _names(labels: dict) -> str:
    return ", ".join(f"{n} ({lab})" if lab != n else n for n, lab in labels.items())


EXAMPLES = {
    "curve": """\
examples:
  fgraphics curve "(2*cos(t), 2*sin(t), t)" --at pi/3 --expect kappa=2/5 --expect tau=1/5
  fgraphics curve "(cos(t), sin(t), t)"                      for every t: the closed forms in t
  fgraphics curve "(t, t^2)" --at 1                           exit 2: use ** for powers
  fgraphics curve "(t, 2t**2)" --at 0.5 --expect kappa_s=4/sqrt(5)**3""",
    "surface": """\
examples:
  fgraphics surface "(u, v, u*v)" --at 1,1 --expect K=-1/9
  fgraphics surface "(cos(u)*sin(v), sin(u)*sin(v), cos(v))" --at 0,pi/2 --expect K=1
  fgraphics surface "(u, v, u**2 + v**2)"                     for every (u, v)""",
    "implicit": """\
examples:
  fgraphics implicit "x**2/4 + y**2 - 1" --at 2,0 --expect kappa=2
  fgraphics implicit "x**2 + y**2 + z**2 - 4" --at 0,0,2 --expect K=1/4 --expect H=-1/2""",
}


def add_parser(sub) -> None:
    from . import parsers

    cu = parsers.command(sub, "curve", "§1.1 quantities of a curve at a point (or for every t), exactly",
                         EXAMPLES["curve"])
    cu.add_argument("formula", help='the curve γ(t), e.g. "(cos(t), sin(t), t)" (2 or 3 components)')
    cu.add_argument("--parameter", default="t", help="the parameter's name (default t)")
    answers.homework_options(cu, at="T", names=_names(CURVE_NAMES))
    cu.set_defaults(run=lambda a: _run(a, lambda: curve_answer(a.formula, a.at, a.parameter),
                                       lambda: curve_numeric(a.formula, a.at, a.parameter)))
    su = parsers.command(sub, "surface", "§1.2–§1.4 quantities of a surface at a point (or for every (u, v)), "
                         "exactly", EXAMPLES["surface"])
    su.add_argument("formula", help='the surface ψ(u, v), e.g. "(u, v, u*v)"')
    answers.homework_options(su, at="U,V", names=_names(SURFACE_NAMES))
    su.set_defaults(run=lambda a: _run(a, lambda: surface_answer(a.formula, a.at),
                                       lambda: surface_numeric(a.formula, a.at)))
    im = parsers.command(sub, "implicit", "an implicit curve or surface f = 0 at a point, exactly",
                         EXAMPLES["implicit"])
    im.add_argument("formula", help='f(x, y) or f(x, y, z), e.g. "x**2 + y**2 + z**2 - 4"')
    answers.homework_options(im, at="X,Y[,Z]", names=_names(IMPLICIT_NAMES))
    im.set_defaults(run=lambda a: _run(a, lambda: implicit_answer(a.formula, a.at),
                                       lambda: implicit_numeric(a.formula, a.at)))


def _run(args: argparse.Namespace, exact, numeric) -> int:
    expressions.require_sympy()  # imported once here, not in every budgeted child
    result, note = answers.answer(args, exact, numeric)
    return answers.report(args, result, note)
