"""What every homework command shares: answers as entries, numbers printed as people read them, ``--expect``
checks, the exact-then-float64 budget, and the table or JSON that is printed.

An answer is a dict ``name → entry``; an entry is ``{"exact": text, "value": float | list of floats | None}`` with
optional ``"latex"``, ``"shape"`` (a matrix's rows and columns; ``value`` is then flat, row by row), ``"label"``
(the quantity in the notes' symbols) and ``"why"`` (why a quantity is undefined there).
"""

from __future__ import annotations

import argparse
import json
import math
import re
import sys
from typing import Any, Callable

import numpy as np

from . import budget, expressions

__all__ = ["exact_entry", "numeric_entry", "undefined_entry", "to_float", "format_number", "shown",
           "check", "homework_options", "answer", "report", "floats", "DEFAULT_TOLERANCE", "DEFAULT_BUDGET"]

DEFAULT_TOLERANCE = 1e-9
DEFAULT_BUDGET = 5.0
#: |x| above this does not fit float64
FLOAT_MAX = 1.7976931348623157e308


def _float64(value) -> complex:
    """A constant sympy expression evaluated in float64 (numpy's arithmetic: inf and nan instead of errors).
    Integers and fractions too long for int64 enter as floats (numpy has no square root of a Python big int)."""
    import sympy as sp

    long = {r: sp.Float(r, 17) for r in value.atoms(sp.Rational) if max(abs(r.p), r.q) > 2**62}
    with np.errstate(all="ignore"):
        try:
            return complex(sp.lambdify([], value.xreplace(long) if long else value, modules="numpy")())
        except (ArithmeticError, ValueError, TypeError, AttributeError, NameError):  # NameError: a function
            return complex(np.nan)  # numpy has no name for (DiracDelta); the exact evaluation then decides


def _first_failure(value):
    """The smallest subexpression of a constant expression whose float64 value is not finite (where an overflow,
    a pole or a complex value starts)."""
    for node in value.args:
        if not np.isfinite(_float64(node)):
            return _first_failure(node)
    return value


def to_float(value, what: str) -> float:
    """A sympy number as a float, or a ``ValueError`` naming ``what`` when it is infinite, undefined, complex or
    beyond float64's range.

    float64 screens first (it cannot hang); where it is not finite, the smallest subexpression that fails is
    classified exactly, so that ``exp(exp(exp(4)))`` is reported as an overflow at once instead of evaluated."""
    import sympy as sp

    if not isinstance(value, sp.Basic):  # a Python number too (an entry of a matrix, a default)
        value = sp.Integer(value) if isinstance(value, int) else sp.Float(value)
    if value.has(sp.zoo, sp.oo, -sp.oo):
        raise ValueError(f"{what} is infinite")
    if value.has(sp.nan):
        raise ValueError(f"{what} is undefined (0/0 or similar)")
    culprit = value if np.isfinite(_float64(value)) else _first_failure(value)
    try:
        number = sp.N(culprit, 20)
    except (ArithmeticError, ValueError, TypeError, RecursionError) as exc:
        raise ValueError(f"{what} cannot be evaluated ({type(exc).__name__})") from None
    where = "" if culprit is value else f": {culprit}"
    if number.has(sp.zoo, sp.oo, -sp.oo, sp.nan):
        raise ValueError(f"{what} is infinite or undefined{where}")
    real, imaginary = number.as_real_imag()
    if imaginary != 0 and abs(imaginary) > 1e-15 * max(1, abs(real)):
        raise ValueError(f"{what} is complex{where} ({sp.N(culprit, 6)}): outside the formula's real domain")
    if not real.is_number or not real.is_finite:
        raise ValueError(f"{what} is not a finite real number{where}")
    if abs(real) > FLOAT_MAX:
        raise ValueError(f"{what} overflows float64{where} (about 10^{float(sp.log(abs(real), 10)):.4g})")
    if culprit is not value:
        raise ValueError(f"{what} is not finite in float64{where}")
    return float(real)


def exact_entry(value, what: str = "the answer", *, label: str = "") -> dict[str, Any]:
    """An exact answer (a sympy number, vector or matrix): its text, its LaTeX and its float value(s)."""
    import sympy as sp

    out: dict[str, Any] = {"label": label} if label else {}
    if isinstance(value, sp.MatrixBase) and value.shape[1] != 1 and value.shape[0] != 1:
        items = [sp.simplify(x) for x in value]
        out.update(exact="[" + "; ".join(", ".join(str(x) for x in items[r * value.shape[1]:(r + 1) * value.shape[1]])
                                         for r in range(value.shape[0])) + "]",
                   latex=sp.latex(sp.Matrix(value.shape[0], value.shape[1], items)),
                   value=[to_float(x, what) for x in items], shape=list(value.shape))
        return out
    if isinstance(value, sp.MatrixBase) or isinstance(value, (list, tuple)):
        items = [sp.simplify(x) for x in value]
        out.update(exact="(" + ", ".join(str(x) for x in items) + ")",
                   latex=r"\left(" + ", ".join(sp.latex(x) for x in items) + r"\right)",
                   value=[to_float(x, what) for x in items])
        return out
    value = sp.simplify(value)
    out.update(exact=str(value), latex=sp.latex(value), value=to_float(value, what))
    return out


def numeric_entry(value, *, label: str = "", matrix: bool = False) -> dict[str, Any]:
    """A float answer (no exact form): a number, a vector, or with ``matrix`` a 2-D array."""
    a = np.asarray(value, dtype=np.float64)
    if not np.all(np.isfinite(a)):
        raise ValueError(f"{label or 'the answer'} is not finite in float64")
    out: dict[str, Any] = {"exact": "—", "value": float(a) if a.ndim == 0 else a.reshape(-1).tolist()}
    if matrix and a.ndim == 2:
        out["shape"] = list(a.shape)
    if label:
        out["label"] = label
    return out


def undefined_entry(why: str, *, label: str = "") -> dict[str, Any]:
    out = {"exact": "undefined", "value": None, "why": why}
    if label:
        out["label"] = label
    return out


def floats(text: str, n: int | None, what: str = "value") -> np.ndarray:
    """Numbers written as text (formulas allowed), as float64."""
    values = expressions.parse_numbers(text, length=n)
    return np.array([to_float(x, what) for x in values], dtype=np.float64)


def format_number(x: float) -> str:
    """The shortest text that reads back as the same float64 (``0.4``, not ``0.40000000000000002``); −0 as 0."""
    x = float(x) + 0.0
    if x == int(x) and abs(x) < 1e16:
        return str(int(x))
    return repr(x)


def shown(entry: dict) -> str:
    """The float value(s) of an entry as text: a number, a vector in brackets, or a matrix row by row."""
    value = entry["value"]
    if value is None:
        return "—"
    if not isinstance(value, list):
        return format_number(value)
    if "shape" in entry:
        n, m = entry["shape"]
        return "[" + "; ".join(", ".join(format_number(x) for x in value[r * m:(r + 1) * m]) for r in range(n)) + "]"
    return "(" + ", ".join(format_number(x) for x in value) + ")"


_DECIMAL = re.compile(r"^\s*[-+]?(\d*)\.(\d+)(?:[eE]([-+]?\d+))?\s*$|^\s*[-+]?(\d+)[eE]([-+]?\d+)\s*$")


def _written_tolerance(text: str) -> float | None:
    """Half a unit in the last decimal written (``0.92388`` → 5e-6; ``1.5e-3`` → 5e-5), or None for an exact
    form (an integer, a fraction, pi/2, sqrt(2)/2)."""
    m = _DECIMAL.match(text)
    if m is None:
        return None
    if m.group(2) is not None:
        return 0.5 * 10.0 ** (-len(m.group(2)) + int(m.group(3) or 0))
    return 0.5 * 10.0 ** int(m.group(5))


_UNITS = {"": 0, "i": 1, "j": 2, "k": 3}
_TERM = re.compile(r"\s*([-+]?)\s*((?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?)\s*\*?\s*([ijk]?)\s*")


def _written_terms(text: str, size: int) -> list[float | None]:
    """The tolerance of each component of a quaternion written as a sum of literal numbers with units
    (``0.9239 + 0.3827k``): half a unit in each term's last decimal, exact (None) for a component not written.
    Anything else — a formula (``cos(22.5deg) + sin(22.5deg) k``), a dual quaternion — is exact throughout: the
    digits inside a formula say nothing about how precisely its value was meant."""
    written: list[float | None] = [None] * size
    if size != 4:
        return written
    position, terms = 0, []
    while position < len(text):
        match = _TERM.match(text, position)
        if match is None or match.end() == position or (terms and not match.group(1)):
            return [None] * size  # not a plain sum of literal terms
        terms.append(match)
        position = match.end()
    for match in terms:
        written[_UNITS[match.group(3)]] = _written_tolerance(match.group(2))
    return written


def _expected(text: str, got) -> tuple[np.ndarray, np.ndarray | None]:
    """The expected value(s) as float64, and the tolerance each was written to (None: exact)."""
    size = np.size(got)
    if size == 4 and re.search(r"[ijk]", text):
        values, parts = expressions.parse_quaternion(text), None
    elif size == 8 and re.search(r"eps|ε", text):
        values, parts = expressions.parse_dual_quaternion(text), None
    else:
        values = expressions.parse_numbers(text.replace(";", ","))  # a matrix row by row
        stripped = text.strip()
        if stripped[:1] in "([" and stripped[-1:] in ")]":
            stripped = stripped[1:-1]
        parts = [p for p in stripped.replace(";", ",").split(",")]
    e = np.array([to_float(x, f"the expected value {text!r}") for x in values], dtype=np.float64)
    if parts is not None and len(parts) == len(e):
        written = [_written_tolerance(p) for p in parts]
    else:
        written = _written_terms(text, len(e))
    if all(w is None for w in written):
        return e, None
    return e, np.array([np.nan if w is None else w for w in written])


def check(answers: dict[str, dict], expectations: list[str], tolerance: float | None) -> list[dict]:
    """``NAME=VALUE`` expectations against the answers.

    The tolerance of a component written as a decimal is half a unit in its last decimal place (``0.92388`` is
    checked to ±5e-6), with room for float64's rounding; any other component (an integer, a fraction, ``pi/3``,
    ``sqrt(2)/2``) is checked to 1e-9 · max(1, |expected|). ``tolerance`` (``--tolerance``) replaces both:
    |got − expected| ≤ tolerance · max(1, |expected|).
    """
    if tolerance is not None and not (math.isfinite(tolerance) and tolerance >= 0):
        raise ValueError(f"--tolerance: expected a number ≥ 0, got {tolerance}")
    out = []
    for item in expectations:
        if "=" not in item:
            raise ValueError(f"--expect: expected NAME=VALUE, got {item!r}")
        name, text = (s.strip() for s in item.split("=", 1))
        if name not in answers:
            raise ValueError(f"--expect: no quantity {name!r}{expressions.suggest(name, answers)}; this command "
                             f"answers {', '.join(answers)}")
        got = answers[name]["value"]
        row: dict[str, Any] = {"name": name, "expected": text, "got": got}
        if got is None and "samples" in answers[name]:
            out.append(row | _check_formula(answers[name], text, tolerance))
            continue
        if got is None:
            out.append(row | {"ok": False, "difference": None, "why": answers[name].get("why", "undefined")})
            continue
        e, written = _expected(text, got)
        g = np.atleast_1d(np.asarray(got, dtype=np.float64))
        if g.shape != e.shape:
            out.append(row | {"ok": False, "difference": None,
                              "why": f"expected {e.size} component(s), the answer has {g.size}"})
            continue
        scale = np.maximum(1.0, np.abs(e))
        if tolerance is not None:
            allowed = tolerance * scale
            described = f"{tolerance:g} · max(1, |expected|)"
        else:
            exact = DEFAULT_TOLERANCE * scale
            allowed = exact if written is None else np.where(np.isnan(written), exact, written + 4 * np.spacing(
                np.abs(e) + 1))
            described = (f"{DEFAULT_TOLERANCE:g} · max(1, |expected|) (exact)" if written is None
                         else f"±{np.nanmax(written):g} (the digits written)")
        difference = float(np.max(np.abs(g - e)))
        ok = bool(np.all(np.abs(g - e) <= allowed))
        row |= {"ok": ok, "difference": difference, "tolerance": float(np.max(allowed)), "tolerance_rule": described}
        if not ok:
            if np.all(np.abs(g + e) <= allowed) and np.any(e != 0):
                same = " (q and −q are the same rotation)" if e.size in (4, 8) else ""
                row["hint"] = f"got ≈ −expected: a sign convention?{same} See docs/conventions.md"
            elif e.size == 1 and e[0] != 0 and abs(g[0] - e[0] * math.pi / 180) <= 1e-6 * max(1, abs(g[0])):
                row["hint"] = "the answer is in radians: write the expected angle as 90deg or pi/2"
        out.append(row)
    return out


def _check_formula(entry: dict, text: str, tolerance: float | None) -> dict:
    """An expected formula against a formula answer: equal at every sample point where the answer is defined
    (to ``tolerance`` · max(1, |expected|), default 1e-9) — a check of values, not a proof of identity."""
    import sympy as sp

    samples = entry["samples"]
    symbols = [sp.Symbol(name, real=True) for name in samples["variables"]]
    expected = expressions.parse_vector(text, samples["variables"])
    allowed = DEFAULT_TOLERANCE if tolerance is None else tolerance
    worst, checked = 0.0, 0
    for point, got in zip(samples["points"], samples["values"]):
        if got is None:
            continue
        at = dict(zip(symbols, point))
        e = np.array([to_float(x.subs(at), f"the expected value at {point}") for x in expected])
        if e.shape != np.shape(got):
            return {"ok": False, "difference": None, "why": f"expected {e.size} component(s), the answer has "
                                                             f"{np.size(got)}"}
        worst = max(worst, float(np.max(np.abs(np.asarray(got) - e) / np.maximum(1.0, np.abs(e)))))
        checked += 1
    where = ", ".join("(" + ", ".join(f"{n} = {x:g}" for n, x in zip(samples["variables"], p)) + ")"
                      for p, g in zip(samples["points"], samples["values"]) if g is not None)
    if not checked:
        return {"ok": False, "difference": None, "why": "the answer is undefined at every sample point"}
    return {"ok": worst <= allowed, "difference": worst, "tolerance": allowed,
            "tolerance_rule": f"{allowed:g} · max(1, |expected|) at {where}"}


def homework_options(parser: argparse.ArgumentParser, *, at: str | None, names: str, numeric: bool = True,
                     latex: bool = True, seconds: float = DEFAULT_BUDGET):
    """The options every homework command has; ``names`` lists the quantities ``--expect`` accepts."""
    if at:
        parser.add_argument("--at", metavar=at, help=f"where to evaluate ({at}; exact formulas allowed: pi/3, "
                            "(1+1)/4, 30deg)")
    parser.add_argument("--expect", action="append", default=[], metavar="NAME=VALUE",
                        help=f"check a quantity (repeatable): PASS/FAIL, exit status 1 on a failure; NAME is one of "
                             f"{names}")
    parser.add_argument("--tolerance", type=float, default=None,
                        help="|got − expected| ≤ tolerance · max(1, |expected|) (default: half a unit in the last "
                             "decimal written, 1e-9 for an exact value)")
    parser.add_argument("--json", action="store_true", help="print JSON instead of a table")
    if latex:
        parser.add_argument("--latex", action="store_true", help="show the exact forms as LaTeX")
    if numeric:
        parser.add_argument("--numeric", action="store_true", help="skip the exact work: float64 answers only")
    parser.add_argument("--budget", type=float, default=seconds, metavar="SECONDS",
                        help=f"time allowed for the work (default {seconds:g} s)" + (
                            "; exact work past it falls back to float64" if numeric else ""))


def answer(args, exact: Callable[[], dict], numeric: Callable[[], dict] | None = None) -> tuple[dict, str]:
    """Run ``exact`` under ``args.budget`` (or ``numeric`` with ``--numeric``); when the exact work takes longer,
    run ``numeric`` under the same budget. Returns (answers, a note: "" or why the answer is float64, or the note
    an exact answer gave with it: ``exact`` may return (answers, note))."""
    result, note = _answer(args, exact, numeric)
    if isinstance(result, tuple):
        result, extra = result
        note = "; ".join(x for x in (extra, note) if x)
    return result, note


def _answer(args, exact, numeric):
    seconds = args.budget
    if not (seconds > 0 and math.isfinite(seconds)):
        raise ValueError(f"--budget: expected a positive number of seconds, got {seconds}")
    if getattr(args, "numeric", False) and numeric is not None:
        return budget.run(numeric, seconds), "float64 (--numeric)"
    try:
        return budget.run(exact, seconds), ""
    except budget.BudgetExceeded as exc:
        if numeric is None:
            raise budget.BudgetExceeded(f"no answer within the budget ({exc}; --budget SECONDS allows more)") from None
    try:
        answers = budget.run(numeric, seconds)
    except budget.BudgetExceeded as exc:
        raise budget.BudgetExceeded(f"no answer within the budget, exact or float64 ({exc}; --budget SECONDS "
                                    "allows more)") from None
    return answers, (f"no exact form within the budget of {seconds:g} s: float64 answers (--budget SECONDS allows "
                     "more; --numeric skips the exact work)")


def report(args, answers: dict[str, dict], note: str = "") -> int:
    """Print the answers (a table, or JSON with ``--json``) and the ``--expect`` checks; the exit status."""
    checks = check(answers, args.expect, args.tolerance)
    if args.json:
        data = {"command": args.command, "results": answers, "checks": checks}
        if note:
            data["note"] = note
        json.dump(data, sys.stdout, indent=2, ensure_ascii=False)
        print()
        return 0 if all(c["ok"] for c in checks) else 1
    latex = getattr(args, "latex", False)
    rows = []
    for name, a in answers.items():
        exact = a.get("latex", a["exact"]) if latex else a["exact"]
        value = shown(a)
        if a["value"] is None:  # undefined, or a formula (the answer for every parameter value)
            cells = [exact]
        elif exact in ("—", value):
            cells = [value]
        else:
            cells = [exact, value]
        rows.append((name, cells, a.get("why") if a["value"] is None and a.get("why") != "a formula" else None))
    width = max(len(name) for name in answers)
    exact_width = min(48, max([len(c[0]) for _, c, _ in rows if len(c) == 2] + [0]))
    for name, cells, why in rows:
        text = f"{cells[0]:{exact_width}}  {cells[1]}" if len(cells) == 2 else cells[0]
        print(f"{name:{width}}  {text}".rstrip() + (f"  ({why})" if why else ""))
    if note:
        print(f"note: {note}")
    return print_checks(answers, checks)


def print_checks(answers: dict[str, dict], checks: list[dict]) -> int:
    """One PASS or FAIL line per check (of :func:`check`); the exit status: 0 when all pass, else 1."""
    for c in checks:
        verdict = "PASS" if c["ok"] else "FAIL"
        if c.get("difference") is None:
            print(f"{verdict} {c['name']}: expected {c['expected']}; {c.get('why', '')}")
            continue
        entry = answers[c["entry"] if "entry" in c else c["name"]]
        got = entry["exact"] if c["got"] is None else shown(
            {"value": c["got"]} | ({"shape": entry["shape"]} if "shape" in entry else {}))
        where = f" ({c['where']})" if c.get("where") else ""
        print(f"{verdict} {c['name']}: expected {c['expected']}{where}, got {got}, difference {c['difference']:.3g}, "
              f"tolerance {c['tolerance_rule']}" + (f" — {c['hint']}" if c.get("hint") else ""))
    return 0 if all(c["ok"] for c in checks) else 1
