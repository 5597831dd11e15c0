"""Safe input of formulas from the command line: curves, surfaces, quaternions, angles and number lists.

User text is **never** evaluated: it is parsed with Python's ``ast`` into a tree, every node is checked against a
whitelist, and the sympy expression is built from the checked tree by this module. Allowed: numbers (int and
float literals), the declared parameter names, ``pi`` and ``e``, ``+ − * / **``, unary minus and plus, and calls
of the functions in :data:`FUNCTIONS`; a top-level tuple for vectors. Refused, each with a ``ValueError`` saying
why: anything else (attributes, subscripts, lambdas, comprehensions, keywords, strings, names not declared),
text over :data:`MAX_LENGTH` characters, nesting deeper than :data:`MAX_DEPTH`, exponents that are not small
constants (|p| ≤ :data:`MAX_EXPONENT`) and non-ASCII characters other than π, ·, −, × and ε.

Examples: ``parse_vector("(cos(t), sin(t), t)", ["t"])``, ``parse_quaternion("cos(pi/4) + sin(pi/4) k")``,
``parse_dual_quaternion("1 + eps (0.5 i)")``, ``parse_angle("90deg")``, ``parse_numbers("1, 0, 0")``,
``parse_matrix("0,-1,0,1; 1,0,0,0; 0,0,1,2")``.
"""

from __future__ import annotations

import ast
import re
from typing import Sequence

__all__ = ["parse", "parse_vector", "parse_quaternion", "parse_dual_quaternion", "parse_angle", "parse_numbers",
           "parse_matrix", "FUNCTIONS"]

MAX_LENGTH = 400
MAX_DEPTH = 24
MAX_EXPONENT = 64

#: name → sympy function name
FUNCTIONS = {name: name for name in ("sin", "cos", "tan", "exp", "log", "sqrt", "sinh", "cosh", "tanh", "asin",
                                     "acos", "atan", "atan2", "Abs")}
FUNCTIONS["abs"] = "Abs"
_CONSTANTS = {"pi": "pi", "e": "E"}
_REPLACE = {"π": "pi", "·": "*", "−": "-", "×": "*", "ε": "eps"}


def _sympy():
    try:
        import sympy
    except ImportError:
        raise ImportError("formulas need sympy: pip install 'fgraphics[exact]'") from None
    return sympy


def _clean(text: str) -> str:
    if not isinstance(text, str):
        raise ValueError(f"expected a formula as text, got {type(text).__name__}")
    if len(text) > MAX_LENGTH:
        raise ValueError(f"formula too long ({len(text)} characters; at most {MAX_LENGTH})")
    for a, b in _REPLACE.items():
        text = text.replace(a, b)
    if not text.isascii():
        bad = next(c for c in text if not c.isascii())
        raise ValueError(f"unexpected character {bad!r} (U+{ord(bad):04X}): write formulas in ASCII, e.g. pi, *, -")
    if not text.strip():
        raise ValueError("empty formula")
    return text


def _tree(text: str) -> ast.expr:
    try:
        tree = ast.parse(text.strip(), mode="eval")
    except SyntaxError as exc:
        raise ValueError(f"not a formula: {exc.msg} (at character {exc.offset})") from None
    except (RecursionError, MemoryError):
        raise ValueError("formula nested too deeply") from None
    return tree.body


class _Builder:
    """Turns a checked ``ast`` tree into a sympy expression, refusing every node outside the whitelist."""

    def __init__(self, names: dict):
        self.sp = _sympy()
        self.names = names

    def build(self, node: ast.AST, depth: int = 0):
        sp = self.sp
        if depth > MAX_DEPTH:
            raise ValueError(f"formula nested too deeply (more than {MAX_DEPTH} levels)")
        if isinstance(node, ast.Constant):
            if isinstance(node.value, bool) or not isinstance(node.value, (int, float)):
                raise ValueError(f"only numbers are allowed as constants, got {node.value!r}")
            if isinstance(node.value, float):
                if node.value != node.value or abs(node.value) == float("inf"):
                    raise ValueError("numbers must be finite")
                return sp.nsimplify(repr(node.value), rational=True)
            if abs(node.value) > 10**30:
                raise ValueError("integer constant too large (at most 10^30)")
            return sp.Integer(node.value)
        if isinstance(node, ast.Name):
            if node.id in self.names:
                return self.names[node.id]
            if node.id in _CONSTANTS:
                return getattr(sp, _CONSTANTS[node.id])
            allowed = sorted(self.names) + sorted(_CONSTANTS)
            raise ValueError(f"unknown name {node.id!r}; allowed here: {', '.join(allowed)}")
        if isinstance(node, ast.UnaryOp) and isinstance(node.op, (ast.USub, ast.UAdd)):
            value = self.build(node.operand, depth + 1)
            return -value if isinstance(node.op, ast.USub) else value
        if isinstance(node, ast.BinOp) and isinstance(node.op, (ast.Add, ast.Sub, ast.Mult, ast.Div, ast.Pow)):
            left = self.build(node.left, depth + 1)
            if isinstance(node.op, ast.Pow):
                exponent = self._exponent(node.right)
                return left**exponent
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
            if not isinstance(node.func, ast.Name) or node.func.id not in FUNCTIONS:
                name = node.func.id if isinstance(node.func, ast.Name) else ast.dump(node.func)[:40]
                raise ValueError(f"unknown function {name!r}; allowed: {', '.join(sorted(FUNCTIONS))}")
            if node.keywords:
                raise ValueError("keyword arguments are not allowed")
            args = [self.build(a, depth + 1) for a in node.args]
            expected = 2 if node.func.id == "atan2" else 1
            if len(args) != expected:
                raise ValueError(f"{node.func.id} takes {expected} argument(s), got {len(args)}")
            return getattr(sp, FUNCTIONS[node.func.id])(*args)
        raise ValueError(f"not allowed in a formula: {type(node).__name__}")

    def _exponent(self, node: ast.AST):
        """Exponents: small constants only (p or −p, p an int, a decimal or a ratio of two ints), |p| ≤ 64."""
        sign = 1
        if isinstance(node, ast.UnaryOp) and isinstance(node.op, (ast.USub, ast.UAdd)):
            sign = -1 if isinstance(node.op, ast.USub) else 1
            node = node.operand
        literal = (isinstance(node, ast.Constant) and not isinstance(node.value, bool)
                   and isinstance(node.value, (int, float)))
        ratio = (isinstance(node, ast.BinOp) and isinstance(node.op, ast.Div)
                 and all(isinstance(x, ast.Constant) and type(x.value) is int for x in (node.left, node.right)))
        if not (literal or ratio):
            raise ValueError("exponents must be small numeric constants (like 2, -1, 0.5 or 1/3)")
        value = self.build(node, 0)
        if abs(float(value)) > MAX_EXPONENT:
            raise ValueError(f"exponent too large (|p| ≤ {MAX_EXPONENT})")
        return sign * value


def _symbols(variables: Sequence[str]) -> dict:
    sp = _sympy()
    for name in variables:
        if not re.fullmatch(r"[A-Za-z]\w{0,15}", name) or name in FUNCTIONS or name in _CONSTANTS:
            raise ValueError(f"invalid parameter name {name!r}")
    return {name: sp.Symbol(name, real=True) for name in variables}


def parse(text: str, variables: Sequence[str] = ()):
    """A scalar formula in the given parameters, as a sympy expression (exact: 0.5 becomes 1/2)."""
    node = _tree(_clean(text))
    if isinstance(node, ast.Tuple):
        raise ValueError("expected one formula, got a tuple")
    return _Builder(_symbols(variables)).build(node)


def parse_vector(text: str, variables: Sequence[str] = (), *, length: int | Sequence[int] | None = None) -> list:
    """A vector "(x, y, z)" of formulas in the given parameters, as a list of sympy expressions."""
    node = _tree(_clean(text))
    if not isinstance(node, (ast.Tuple, ast.List)):
        raise ValueError("expected a vector of formulas in parentheses, like (cos(t), sin(t), t)")
    lengths = (length,) if isinstance(length, int) else length
    if lengths is not None and len(node.elts) not in lengths:
        raise ValueError(f"expected {' or '.join(map(str, lengths))} components, got {len(node.elts)}")
    builder = _Builder(_symbols(variables))
    return [builder.build(element, 1) for element in node.elts]


_UNIT_PRODUCT = re.compile(r"(\d|\))\s*(eps|[ijk])\b")  # 2i → 2*i, (…) k → (…)*k, 0.5 eps → 0.5*eps


def _coefficients(q, names: dict, what: str) -> list:
    """[q0, q1, q2, q3] of an expanded expression q0 + q1 i + q2 j + q3 k (no products of the units)."""
    sp = _sympy()
    i, j, k = (names[c] for c in "ijk")
    coefficients = [q.coeff(i), q.coeff(j), q.coeff(k)]
    scalar = q.subs({i: 0, j: 0, k: 0})
    if sp.simplify(q - scalar - coefficients[0] * i - coefficients[1] * j - coefficients[2] * k) != 0 or any(
            c.has(*names.values()) for c in coefficients + [scalar]):
        raise ValueError(f"write the {what} (products of i, j, k are not allowed)")
    return [scalar] + coefficients


def parse_quaternion(text: str) -> list:
    """A quaternion written q0 + q1 i + q2 j + q3 k (``2i``, ``sin(pi/4) k`` and ``k`` allowed), as four exact
    coefficients [q0, q1, q2, q3] (scalar first). Products of the units (``i*j``) are refused."""
    sp = _sympy()
    node = _tree(_UNIT_PRODUCT.sub(r"\1*\2", _clean(text)))
    names = _symbols(["i", "j", "k"])
    return _coefficients(sp.expand(_Builder(names).build(node)), names, "quaternion as q0 + q1 i + q2 j + q3 k")


def parse_dual_quaternion(text: str) -> list:
    """A dual quaternion σ = p + εq written with ``eps`` (or ε) for the dual unit, e.g. ``1 + eps (0.5 i)``,
    ``eps k`` or ``cos(pi/4) + sin(pi/4) k + eps*(0.5 i - j)``, as eight exact coefficients [p0..p3, q0..q3].
    ε² = 0, so a term in ε² is refused, as are products of i, j, k."""
    sp = _sympy()
    text = re.sub(r"\beps\s*(\(|[ijk]\b)", r"eps*\1", _UNIT_PRODUCT.sub(r"\1*\2", _clean(text)))  # eps (…), eps k
    names = _symbols(["i", "j", "k", "eps"])
    sigma = sp.expand(_Builder(names).build(_tree(text)))
    eps = names.pop("eps")
    p, q = sigma.subs(eps, 0), sigma.coeff(eps, 1)
    if sp.simplify(sigma - p - eps * q) != 0:
        raise ValueError("write the dual quaternion as p + eps q, linear in eps (ε² = 0)")
    what = "dual quaternion as p + eps q with p, q = q0 + q1 i + q2 j + q3 k"
    return _coefficients(p, names, what) + _coefficients(q, names, what)


def parse_angle(text: str):
    """An angle: a formula in radians (``pi/3``, ``1.2``) or in degrees with a ``deg`` suffix (``90deg``)."""
    sp = _sympy()
    text = _clean(text).strip()
    match = re.fullmatch(r"(.*?)\s*(deg|°)", text)
    if match:
        return parse(match.group(1)) * sp.pi / 180
    return parse(text)


def parse_numbers(text: str, *, length: int | None = None) -> list:
    """A comma-separated list of exact numbers or constant formulas: ``"1, 0, 0"``, ``"pi/2, 0"``."""
    text = _clean(text).strip()
    if not (text.startswith("(") or text.startswith("[")):
        text = f"({text},)"
    values = parse_vector(text, length=length)
    for x in values:
        if x.free_symbols:
            raise ValueError("expected numbers, got a formula with a variable")
    return values


def parse_matrix(text: str, *, shape: tuple[int, int] = (4, 4)) -> list:
    """A matrix written row by row, rows separated by ``;`` and entries by ``,``: ``"0,-1,0,1; 1,0,0,0; 0,0,1,2"``.
    For a 4×4 homogeneous matrix the last row (0, 0, 0, 1) may be left out. Returns a list of rows of exact
    numbers."""
    rows = [r for r in _clean(text).split(";")]
    n, m = shape
    if shape == (4, 4) and len(rows) == 3:
        rows.append("0, 0, 0, 1")
    if len(rows) != n:
        raise ValueError(f"expected {n} rows separated by ';', got {len(rows)}")
    return [parse_numbers(row, length=m) for row in rows]
