"""Safe input of formulas from the command line: curves, surfaces, quaternions, angles, numbers and matrices.

User text is **never** evaluated: it is split into Python tokens, rewritten for a student's notation, parsed with
``ast`` into a tree whose every node is checked against a whitelist, and the sympy expression is built from the
checked tree by this module.

Allowed: numbers, the declared parameter names, ``pi`` (π) and ``e``, ``+ − * / **``, unary signs, calls of the
functions in :data:`FUNCTIONS`, and a top-level tuple for vectors. A student's notation is understood:

* implicit multiplication — ``2t``, ``2 t``, ``2pi``, ``2(t+1)``, ``(t+1)(t-1)``, ``t(t+1)`` are products
  (``2e`` is 2·e; ``2e3`` is the number 2000);
* degrees — ``90deg`` or ``90°`` is 90·π/180, anywhere a number is (``cos(22.5deg)``);
* ``t²``, ``t³`` are powers; ``π``, ``·``, ``×``, ``−`` and ``ε`` are read as ``pi``, ``*``, ``*``, ``-`` and
  ``eps``.

Refused, each with a ``ValueError`` in plain words (and "did you mean" where a name is close to an allowed one):
``^`` ("use ** for powers"), attributes, indexing, lambdas, strings, comparisons, keywords, names not declared,
text over :data:`MAX_LENGTH` characters, nesting deeper than :data:`MAX_DEPTH`, a symbolic base raised to
anything but a small constant (|p| ≤ :data:`MAX_EXPONENT`), any constant beyond 10^±:data:`MAX_DIGITS` (checked
*before* it is computed, so that ``9**9**9`` costs nothing), and characters outside ASCII other than those above.

Examples: ``parse_vector("(cos(t), sin(t), t)", ["t"])``, ``parse_quaternion("cos(pi/4) + sin(pi/4) k")``,
``parse_dual_quaternion("1 + eps (0.5 i)")``, ``parse_angle("90deg")``, ``parse_numbers("1, 0, 0")``,
``parse_matrix("0,-1,0,1; 1,0,0,0; 0,0,1,2")``.
"""

from __future__ import annotations

import ast
import difflib
import io
import math
import re
import tokenize
import unicodedata
from typing import Sequence

from .budget import MissingExtra

__all__ = ["parse", "parse_vector", "parse_quaternion", "parse_dual_quaternion", "parse_angle", "parse_number",
           "parse_numbers", "parse_matrix", "matrix_rows", "is_matrix", "suggest", "require_sympy", "FUNCTIONS", "MAX_LENGTH", "MAX_DEPTH",
           "MAX_EXPONENT",
           "MAX_DIGITS"]

MAX_LENGTH = 400
MAX_DEPTH = 24
MAX_EXPONENT = 64
MAX_DIGITS = 400  # past float64 (1e±308, subnormals to 5e-324): a float literal is always read

#: name → sympy function name
FUNCTIONS = {name: name for name in ("sin", "cos", "tan", "cot", "sec", "csc", "exp", "log", "sqrt", "sinh", "cosh",
                                     "tanh", "asin", "acos", "atan", "atan2", "asinh", "acosh", "atanh", "Abs")}
FUNCTIONS.update({"abs": "Abs", "ln": "log", "arcsin": "asin", "arccos": "acos", "arctan": "atan"})
_CONSTANTS = {"pi": "pi", "e": "E"}
_REPLACE = {"π": "pi", "·": "*", "−": "-", "×": "*", "ε": "eps", "°": "deg", "²": "**2", "³": "**3"}
_DEGREE = "deg"

_REFUSED = {  # node type → what it is, in a person's words
    ast.Attribute: "attribute access (a.b)", ast.Subscript: "indexing (a[i])", ast.Lambda: "lambda",
    ast.Compare: "comparisons", ast.BoolOp: "and / or", ast.IfExp: "if … else", ast.JoinedStr: "f-strings",
    ast.ListComp: "comprehensions", ast.SetComp: "comprehensions", ast.DictComp: "comprehensions",
    ast.GeneratorExp: "comprehensions", ast.Dict: "dictionaries", ast.Set: "sets", ast.Starred: "* unpacking",
    ast.NamedExpr: ":=", ast.Await: "await", ast.Yield: "yield", ast.YieldFrom: "yield", ast.Slice: "slices",
    ast.Tuple: "a tuple inside a formula", ast.List: "a list inside a formula",
}
_OPERATORS = {ast.BitXor: "^ is not a power here: use ** for powers (t**2)", ast.FloorDiv: "// is not allowed: use /",
              ast.Mod: "% is not allowed", ast.MatMult: "@ is not allowed", ast.LShift: "<< is not allowed",
              ast.RShift: ">> is not allowed", ast.BitAnd: "& is not allowed", ast.BitOr: "| is not allowed"}


def require_sympy():
    """sympy, or :class:`MissingExtra` naming the extra that installs it.

    What sympy's first ``simplify`` imports lazily (units, combinatorics, tensors) is left to the budgeted child
    that simplifies: importing it here would slow every command and save nothing (one child per command).
    """
    try:
        import sympy
    except ImportError:
        raise MissingExtra("formulas need sympy: pip install 'fgraphics[exact]'") from None
    return sympy


def suggest(name: str, candidates) -> str:
    """ "; did you mean 'x'?" when a candidate is close to ``name`` (else "")."""
    close = difflib.get_close_matches(name, list(candidates), n=1, cutoff=0.6)
    return f"; did you mean {close[0]!r}?" if close else ""


#: operators whose left-associated chains count as one level of nesting
_CHAINS = ((ast.Add, ast.Sub), (ast.Mult, ast.Div))


def _clean(text: str) -> str:
    if not isinstance(text, str):
        raise ValueError(f"expected a formula as text, got {type(text).__name__}")
    if len(text) > MAX_LENGTH:
        raise ValueError(f"formula too long ({len(text)} characters; at most {MAX_LENGTH})")
    for a, b in _REPLACE.items():
        text = text.replace(a, b)
    for c in text:
        if not c.isascii():
            name = unicodedata.name(c, "unnamed")
            plain = unicodedata.normalize("NFKC", c)
            hint = f"; it looks like {plain!r}: type that instead" if plain.isascii() and plain != c else ""
            raise ValueError(f"unexpected character {c!r} (U+{ord(c):04X} {name}){hint}; write formulas in ASCII")
        if ord(c) < 32 and c not in " \t":
            raise ValueError(f"unexpected control character U+{ord(c):04X} in the formula")
    if not text.strip():
        raise ValueError("empty formula")
    return text.strip()


def _tokens(text: str) -> list[tokenize.TokenInfo]:
    try:
        tokens = list(tokenize.generate_tokens(io.StringIO(text).readline))
    except (tokenize.TokenError, SyntaxError, IndentationError) as exc:
        message = exc.args[0] if exc.args else "cannot read it"
        raise ValueError(f"not a formula: {message}") from None
    return [t for t in tokens if t.type not in (tokenize.NEWLINE, tokenize.NL, tokenize.ENDMARKER, tokenize.INDENT,
                                                 tokenize.DEDENT, tokenize.COMMENT)]


def _rewrite(text: str, variables: Sequence[str]) -> str:
    """The text with a student's notation made explicit: ``*`` where a product is implied, ``90deg`` as
    ``90*(pi/180)``, an imaginary literal ``2j`` as ``2*j`` (the quaternion unit)."""
    out: list[str] = []
    previous = None  # "value" (a number, a name or ")") or "function" (a function's name) or None
    for tok in _tokens(text):
        s, kind = tok.string, tok.type
        if kind == tokenize.OP and s == "^":
            raise ValueError("^ is not a power here: use ** for powers (t**2)")
        if kind == tokenize.STRING or kind == tokenize.ERRORTOKEN and s.strip() in ("'", '"'):
            raise ValueError("text in quotes is not allowed in a formula")
        if kind == tokenize.NAME and s == _DEGREE and _DEGREE not in variables:
            if previous != "value":
                raise ValueError("deg follows a number or a bracket: 90deg, (pi/4)deg")
            out.append("*(pi/180)")
            continue
        if kind == tokenize.NUMBER and s[-1] in "jJ":  # 2j: the quaternion unit j, not Python's imaginary number
            s = s[:-1] + "*j"
        starts_value = kind in (tokenize.NAME, tokenize.NUMBER) or (kind == tokenize.OP and s == "(")
        if previous == "function" and kind != tokenize.OP:
            raise ValueError(f"{out[-1]} needs brackets: {out[-1]}({s})")
        if previous == "value" and starts_value:
            if kind == tokenize.NUMBER and out and re.fullmatch(r"[\d._]+([eE][-+]?\d+)?", out[-1]):
                raise ValueError(f"two numbers next to each other ({out[-1]} {s}): write {out[-1]}*{s} or one number")
            out.append("*")
        out.append(s)
        if kind == tokenize.NAME and s in FUNCTIONS and s not in variables:
            previous = "function"
        elif kind in (tokenize.NAME, tokenize.NUMBER) or (kind == tokenize.OP and s == ")"):
            previous = "value"
        else:
            previous = None
    return " ".join(out)


def _tree(text: str, variables: Sequence[str] = ()) -> ast.expr:
    try:
        tree = ast.parse(_rewrite(text, variables), mode="eval")
    except SyntaxError as exc:
        raise ValueError(f"not a formula: {exc.msg.lower()}") from None
    except (RecursionError, MemoryError):
        raise ValueError("formula nested too deeply") from None
    return tree.body


def _too_big(value) -> bool:
    """A sympy rational beyond 10^±MAX_DIGITS (numerator or denominator)."""
    return bool(getattr(value, "is_Rational", False)) and max(abs(value.p), value.q).bit_length() > MAX_DIGITS * 3.33


def _log10_size(value) -> float:
    """log10 |x| of a non-zero sympy number, without computing anything large."""
    if value.is_Rational:
        return (math.log10(abs(value.p)) if value.p else -math.inf) - math.log10(value.q)
    return math.log10(abs(float(value)))


class _Builder:
    """Turns a checked ``ast`` tree into a sympy expression, refusing every node outside the whitelist."""

    def __init__(self, names: dict):
        self.sp = require_sympy()
        self.names = names

    def build(self, node: ast.AST, depth: int = 0):
        value = self._build(node, depth)
        if _too_big(value):
            raise ValueError(f"a constant beyond 10^±{MAX_DIGITS} (float64 holds 1e±308)")
        return value

    def _build(self, node: ast.AST, depth: int):
        sp = self.sp
        if depth > MAX_DEPTH:
            raise ValueError(f"formula nested too deeply (more than {MAX_DEPTH} levels)")
        if isinstance(node, ast.Constant):
            if isinstance(node.value, bool) or not isinstance(node.value, (int, float)):
                what = "text" if isinstance(node.value, (str, bytes)) else repr(node.value)
                raise ValueError(f"only numbers are allowed as constants, got {what}")
            if isinstance(node.value, float):
                if not math.isfinite(node.value):
                    raise ValueError("numbers must be finite (at most about 1.8e308)")
                # the decimal as written, exactly (not nsimplify: it takes 0.500000003 for 1/2)
                return sp.Rational(repr(node.value))
            return sp.Integer(node.value)
        if isinstance(node, ast.Name):
            if node.id in self.names:
                return self.names[node.id]
            if node.id in _CONSTANTS:
                return getattr(sp, _CONSTANTS[node.id])
            if node.id in FUNCTIONS:
                raise ValueError(f"{node.id} is a function: write {node.id}(...)")
            allowed = sorted(self.names) + sorted(_CONSTANTS)
            raise ValueError(f"unknown name {node.id!r}{suggest(node.id, allowed + sorted(FUNCTIONS))} (allowed "
                             f"here: {', '.join(allowed)}, and the functions)")
        if isinstance(node, ast.UnaryOp):
            if not isinstance(node.op, (ast.USub, ast.UAdd)):
                raise ValueError({ast.Not: "not is not allowed", ast.Invert: "~ is not allowed"}.get(
                    type(node.op), "this operator is not allowed"))
            value = self.build(node.operand, depth + 1)
            return -value if isinstance(node.op, ast.USub) else value
        if isinstance(node, ast.BinOp):
            if type(node.op) in _OPERATORS:
                raise ValueError(_OPERATORS[type(node.op)])
            # a sum or product of many terms (t + t**2 + … + t**24) is a long chain, not deep nesting: the left
            # operand of the same kind of operator stays at this depth
            chained = isinstance(node.left, ast.BinOp) and any(
                isinstance(node.op, kind) and isinstance(node.left.op, kind) for kind in _CHAINS)
            left = self.build(node.left, depth if chained else depth + 1)
            if isinstance(node.op, ast.Pow):
                return self._power(left, node.right, depth)
            right = self.build(node.right, depth + 1)
            if isinstance(node.op, ast.Add):
                return left + right
            if isinstance(node.op, ast.Sub):
                return left - right
            if isinstance(node.op, ast.Mult):
                return left * right
            if right == 0:
                raise ValueError("division by zero")
            return left / right
        if isinstance(node, ast.Call):
            if not isinstance(node.func, ast.Name):
                raise ValueError("only named functions can be called, like sin(t)")
            name = node.func.id
            if name not in FUNCTIONS:
                known = "" if name in self.names or name in _CONSTANTS else suggest(name, FUNCTIONS)
                what = f"{name} is not a function: write {name}*(...)" if name in self.names or name in _CONSTANTS \
                    else f"unknown function {name!r}{known}"
                raise ValueError(f"{what} (functions: {', '.join(sorted(FUNCTIONS))})")
            if node.keywords or any(isinstance(a, ast.Starred) for a in node.args):
                raise ValueError(f"{name}: write its arguments plainly, {name}(t)")
            args = [self.build(a, depth + 1) for a in node.args]
            expected = 2 if name == "atan2" else 1
            if len(args) != expected:
                raise ValueError(f"{name} takes {expected} argument(s), got {len(args)}")
            return getattr(sp, FUNCTIONS[name])(*args)
        what = _REFUSED.get(type(node), type(node).__name__.lower())
        raise ValueError(f"not allowed in a formula: {what}")

    def _power(self, base, exponent_node: ast.AST, depth: int):
        """x**p: a constant base takes any exponent, with its size bounded before it is computed; a symbolic base
        takes only a small constant exponent (|p| ≤ MAX_EXPONENT)."""
        exponent = self.build(exponent_node, depth + 1)
        if not base.free_symbols:
            if not exponent.free_symbols and base.is_number and exponent.is_number and base != 0:
                try:
                    size = abs(_log10_size(base) * float(exponent))
                except (TypeError, ValueError, OverflowError):
                    size = math.inf
                if size > MAX_DIGITS:
                    raise ValueError(f"a constant beyond 10^±{MAX_DIGITS} (float64 holds 1e±308)")
            return base**exponent
        if exponent.free_symbols or not exponent.is_number or not exponent.is_real:
            raise ValueError("exponents of a variable must be numbers (t**2, t**(1/3)); write exp(...) otherwise")
        if abs(float(exponent)) > MAX_EXPONENT:
            raise ValueError(f"exponent too large (|p| ≤ {MAX_EXPONENT})")
        return base**exponent


def _symbols(variables: Sequence[str]) -> dict:
    sp = require_sympy()
    for name in variables:
        if not re.fullmatch(r"[A-Za-z]\w{0,15}", name) or name in FUNCTIONS or name in _CONSTANTS:
            raise ValueError(f"invalid parameter name {name!r}")
    return {name: sp.Symbol(name, real=True) for name in variables}


def parse(text: str, variables: Sequence[str] = ()):
    """A scalar formula in the given parameters, as a sympy expression (exact: 0.5 becomes 1/2)."""
    node = _tree(_clean(text), variables)
    if isinstance(node, (ast.Tuple, ast.List)):
        raise ValueError(f"expected one formula, got {len(node.elts)} separated by commas")
    return _Builder(_symbols(variables)).build(node)


def _elements(text: str, variables: Sequence[str], length) -> list:
    node = _tree(_clean(text), variables)
    elements = node.elts if isinstance(node, (ast.Tuple, ast.List)) else [node]
    lengths = (length,) if isinstance(length, int) else length
    if lengths is not None and len(elements) not in lengths:
        raise ValueError(f"expected {' or '.join(map(str, lengths))} components, got {len(elements)}")
    builder = _Builder(_symbols(variables))
    return [builder.build(element, 1) for element in elements]


def parse_vector(text: str, variables: Sequence[str] = (), *, length: int | Sequence[int] | None = None) -> list:
    """A vector "(x, y, z)" (brackets optional) of formulas in the given parameters, as sympy expressions."""
    return _elements(text, variables, length)


def parse_number(text: str):
    """One exact number or constant formula: ``"(1+1)/4"``, ``"2pi"``, ``"90deg"``, ``"-1/3"``."""
    (value,) = parse_numbers(text, length=1)
    return value


def parse_numbers(text: str, *, length: int | Sequence[int] | None = None) -> list:
    """A comma-separated list of exact numbers or constant formulas: ``"1, 0, 0"``, ``"(pi/2, 0)"``, ``"(1+1)/4"``."""
    values = _elements(text, (), length)
    for x in values:
        if x.free_symbols:
            raise ValueError("expected numbers, got a formula with a variable")
    return values


def _coefficients(q, names: dict, what: str) -> list:
    """[q0, q1, q2, q3] of an expanded expression q0 + q1 i + q2 j + q3 k (no products of the units)."""
    sp = require_sympy()
    i, j, k = (names[c] for c in "ijk")
    coefficients = [q.coeff(i), q.coeff(j), q.coeff(k)]
    scalar = q.subs({i: 0, j: 0, k: 0})
    if sp.simplify(q - scalar - coefficients[0] * i - coefficients[1] * j - coefficients[2] * k) != 0 or any(
            c.has(*names.values()) for c in coefficients + [scalar]):
        raise ValueError(f"write the {what} (products of i, j, k are not allowed)")
    return [scalar] + coefficients


def parse_quaternion(text: str, *, scalar_last: bool = False) -> list:
    """A quaternion written q0 + q1 i + q2 j + q3 k (``2i``, ``sin(pi/4) k`` and ``k`` allowed) or as four
    numbers ``q0, q1, q2, q3`` (``scalar_last``: ``x, y, z, w`` as scipy writes them), as four exact coefficients
    [q0, q1, q2, q3] (scalar first). Products of the units (``i*j``) are refused."""
    sp = require_sympy()
    names = _symbols(["i", "j", "k"])
    node = _tree(_clean(text), ["i", "j", "k"])
    if isinstance(node, (ast.Tuple, ast.List)):
        if len(node.elts) != 4:
            raise ValueError(f"a quaternion has 4 components, got {len(node.elts)}")
        values = parse_numbers(text)
        return values[3:] + values[:3] if scalar_last else values
    if scalar_last:
        raise ValueError("--scalar-last reads four numbers x, y, z, w; a quaternion written with i, j, k is "
                         "already unambiguous")
    return _coefficients(sp.expand(_Builder(names).build(node)), names, "quaternion as q0 + q1 i + q2 j + q3 k")


def parse_dual_quaternion(text: str) -> list:
    """A dual quaternion σ = p + εq written with ``eps`` (or ε) for the dual unit, e.g. ``1 + eps (0.5 i)``,
    ``eps k`` or ``cos(pi/4) + sin(pi/4) k + eps*(0.5 i - j)``, or as eight numbers p0..p3, q0..q3, as eight exact
    coefficients [p0..p3, q0..q3]. ε² = 0, so a term in ε² is refused, as are products of i, j, k."""
    sp = require_sympy()
    names = _symbols(["i", "j", "k", "eps"])
    node = _tree(_clean(text), ["i", "j", "k", "eps"])
    if isinstance(node, (ast.Tuple, ast.List)):
        if len(node.elts) != 8:
            raise ValueError(f"a dual quaternion has 8 components (p0..p3, q0..q3), got {len(node.elts)}")
        return parse_numbers(text)
    sigma = sp.expand(_Builder(names).build(node))
    eps = names.pop("eps")
    p, q = sigma.subs(eps, 0), sigma.coeff(eps, 1)
    if sp.simplify(sigma - p - eps * q) != 0:
        raise ValueError("write the dual quaternion as p + eps q, linear in eps (ε² = 0)")
    what = "dual quaternion as p + eps q with p, q = q0 + q1 i + q2 j + q3 k"
    return _coefficients(p, names, what) + _coefficients(q, names, what)


def parse_angle(text: str, *, degrees: bool = False):
    """An angle: a formula in radians (``pi/3``, ``1.2``) or in degrees (``90deg``, ``90°``); with ``degrees``
    a bare number is read in degrees. A formula with π under ``degrees`` is refused: π/2 degrees is almost surely
    meant as π/2 radians, and read either way it would be a wrong answer for the other reading."""
    sp = require_sympy()
    value = parse_number(text)
    written_in_degrees = re.search(r"(deg|°)", text) is not None
    if degrees and not written_in_degrees and re.search(r"(?<![a-z])pi(?![a-z])|π", text):
        raise ValueError(f"--angle {text}: a formula with pi is an angle in radians; drop --degrees, or write the "
                         "angle in degrees (90deg)")
    return value * sp.pi / 180 if degrees and not written_in_degrees else value


_FACTOR = re.compile(r"(?s)\s*(?P<factor>[^,;\[\]]+?)\s*\*\s*(?P<body>[\[(].*[\])])\s*")


def _enclosed(text: str) -> bool:
    """Whether the first bracket of ``text`` closes at its last character."""
    level = 0
    for i, c in enumerate(text):
        if c in "([":
            level += 1
        elif c in ")]":
            level -= 1
        if level == 0:
            return i == len(text) - 1
    return False


def matrix_rows(text: str) -> tuple[object, list[str]]:
    """(a scalar factor or None, the rows' texts, entries separated by commas) of a matrix written as people do:
    rows separated by ``;`` or by new lines, or as ``[[…], […], […]]``; entries by commas, or by spaces in a row
    without a comma; a scalar factor in front (``(1/25)*(9, 12, -20; …)``, ``1/25 * [[…]]``)."""
    if not isinstance(text, str):
        raise ValueError(f"expected a matrix as text, got {type(text).__name__}")
    factor, body = None, text.strip()
    match = _FACTOR.fullmatch(body)
    if match and _enclosed(match.group("body")) and re.search(r"[;\n]|\[\s*\[", match.group("body")):
        factor, body = parse_number(match.group("factor")), match.group("body").strip()
    if body[:1] in "([" and _enclosed(body) and re.search(r"[;\n]|^\[\s*\[", body):
        body = body[1:-1].strip()  # the brackets around the whole matrix
    if body.startswith("["):  # [a, b, c], [d, e, f], ...: one bracket a row
        rows = [r.strip().strip("[]") for r in re.split(r"\]\s*,?\s*\[", body)]
    else:
        rows = [r for r in re.split(r"[;\n]", body) if r.strip()]
    return factor, [r if "," in r else ", ".join(r.split()) for r in rows]


def is_matrix(text: str) -> bool:
    """A matrix is written row by row: ';' or new lines between the rows, or ``[[…], …]``."""
    return ";" in text or "\n" in text.strip() or re.search(r"\[\s*\[|\]\s*,\s*\[", text) is not None


def parse_matrix(text: str, *, shape: tuple[int, int] | Sequence[tuple[int, int]] = (4, 4)) -> list:
    """A matrix written row by row (:func:`matrix_rows`: ``"0,-1,0,1; 1,0,0,0; 0,0,1,2"``, ``[[0, -1, 0], …]``,
    rows on lines of their own, a scalar factor in front). ``shape`` is one shape or several allowed ones. For a
    4×4 homogeneous matrix the last row (0, 0, 0, 1) may be left out. Returns a list of rows of exact numbers."""
    shapes = [tuple(shape)] if isinstance(shape[0], int) else [tuple(x) for x in shape]
    factor, texts = matrix_rows(text)
    rows = [parse_numbers(r) for r in texts]
    if factor is not None:
        rows = [[factor * x for x in r] for r in rows]
    if len(rows) == 3 and (4, 4) in shapes and (3, 4) not in shapes and all(len(r) == 4 for r in rows):
        rows.append([0, 0, 0, 1])  # the homogeneous row, implied
    got = (len(rows), len(rows[0]))
    if got not in shapes or any(len(r) != got[1] for r in rows):
        described = " or ".join(f"{n}×{m}" for n, m in shapes)
        widths = sorted({len(r) for r in rows})
        raise ValueError(f"expected a {described} matrix, rows separated by ';' (or new lines) and entries by ',' "
                         f"(or spaces); got {len(rows)} "
                         f"row(s) of {' or '.join(map(str, widths))} entries")
    return rows
