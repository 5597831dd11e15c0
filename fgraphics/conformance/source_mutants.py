"""Mutants of the reference's source: can an item's *cases* tell a wrong formula from the right one?

The output mutants (:mod:`.mutants`) transform the reference's answers, so they show that a comparison is sharp;
they cannot show that the cases reach the regime where a wrong formula shows. A source mutant is the item's own
function (the public function a subject imitates) with one change to its source, of the kinds students make:

================== ==========================================================================================
``operator``        an arithmetic operator swapped (+ ↔ −, * ↔ /, ** → *)
``comparison``      a comparison flipped (< ↔ <=, > ↔ >=, == ↔ !=) or reversed (< ↔ >)
``constant``        a number changed (c → c + 1; 0.5 → 1)
``negation``        a unary minus dropped
``term``            a term of a sum or difference dropped (a + b → a)
``abs``             a returned value wrapped in ``abs``
``clamp``           a returned value wrapped in ``max(0, ·)`` (``np.maximum``)
``swap``            the two arguments of a call swapped (``np.cross(a, b)`` → ``np.cross(b, a)``)
================== ==========================================================================================

The operators are cosmic-ray's and mutmut's core set (their AST mutation operators), applied here through
:mod:`ast` so that a mutant is a function object run in-process as a subject, judged by the item's own cases,
tolerance and statistics. Each mutant is applied to the function itself and, one at a time, to the functions of
its own module it calls directly (the helpers that hold its formula). Nodes inside ``raise`` statements, asserts,
docstrings, strings and the input checks (calls into ``_validate``) are not mutated: they decide what is refused,
which the undefined cases judge apart.

Changes that cannot alter a value are not made (equivalent by construction, so they are no evidence either way):
the arguments of a commutative call swapped (``dot``, ``max``, ``np.hypot``, ``np.broadcast_shapes``, …), a product
turned into a quotient by a literal ±1 (``q * [1, −1, −1, −1]``), and an integer given positionally to a numpy
function (an axis: ``np.sum(x, -1)``).

A mutant is *killed* when its row fails (or it raises on every case), *survives* when it passes, and is
*equivalent* when the registry says, in ``Derivation.equivalent_source_mutants`` (keyed by
:attr:`SourceMutant.key`), why it computes the same quantity on the item's domain.
"""

from __future__ import annotations

import ast
import contextlib
import inspect
import textwrap
import types
import warnings
from dataclasses import dataclass
from typing import Callable, Iterator

#: the kinds of change, in the order they are generated
KINDS = ("operator", "comparison", "constant", "negation", "term", "abs", "clamp", "swap")

_OPERATORS = {ast.Add: ast.Sub, ast.Sub: ast.Add, ast.Mult: ast.Div, ast.Div: ast.Mult, ast.Pow: ast.Mult,
              ast.FloorDiv: ast.Div}
_COMPARISONS = {ast.Lt: ast.LtE, ast.LtE: ast.Lt, ast.Gt: ast.GtE, ast.GtE: ast.Gt, ast.Eq: ast.NotEq,
                ast.NotEq: ast.Eq}
_REVERSED = {ast.Lt: ast.Gt, ast.Gt: ast.Lt, ast.LtE: ast.GtE, ast.GtE: ast.LtE}
#: helpers that check or refuse input (their mutants change what is refused, not the formula): not mutated
_CHECKS = ("check", "nonzero", "validate", "require", "refuse")
#: keyword arguments that say where or how (an axis, a dtype), not what: not mutated
_BOOKKEEPING = {"axis", "keepdims", "dtype", "ord", "decimals", "axes", "out", "order", "copy", "stacklevel"}


@dataclass(frozen=True)
class SourceMutant:
    """One change to one function: ``function`` is its qualified name, ``kind`` one of :data:`KINDS`,
    ``before``/``after`` the changed expression as source text, ``line`` its line in the function."""

    function: str
    kind: str
    before: str
    after: str
    line: int
    source: str

    @property
    def key(self) -> str:
        """A stable name (no line number): ``function: before → after``."""
        return f"{self.function}: {self.before} → {self.after}"


def declared(key: str, equivalent: dict[str, str]) -> str | None:
    """The reason ``equivalent`` gives for the mutant ``key``: an exact key, or a pattern in which "…" stands for
    any text (``"fgraphics.curves.norm: … → abs(…)"``: abs of that norm, wherever it is written)."""
    import re

    if key in equivalent:
        return equivalent[key]
    for pattern, reason in equivalent.items():
        if "…" in pattern and re.fullmatch(".*".join(re.escape(p) for p in pattern.split("…")), key, re.DOTALL):
            return reason
    return None


def _skipped_nodes(tree: ast.AST) -> set[int]:
    """ids of nodes not to mutate: inside raise/assert, docstrings, f-strings, and calls into the validators."""
    skip: set[int] = set()

    def mark(node):
        for child in ast.walk(node):
            skip.add(id(child))

    for node in ast.walk(tree):
        if isinstance(node, (ast.Raise, ast.Assert, ast.JoinedStr)):
            mark(node)
        elif isinstance(node, ast.Call):
            f = node.func
            name = f.value.id if isinstance(f, ast.Attribute) and isinstance(f.value, ast.Name) else ""
            if name in ("v", "_validate", "validate") or (isinstance(f, ast.Name) and f.id.startswith("check")):
                mark(node)
        elif isinstance(node, ast.Subscript):  # indices and slices (q[..., 1:], x[..., None]) pick, not compute
            mark(node.slice)
        elif isinstance(node, ast.keyword) and node.arg in _BOOKKEEPING:
            mark(node.value)
        elif isinstance(node, ast.Return) and (isinstance(node.value, (ast.Tuple, ast.List, ast.Dict)) or (
                isinstance(node.value, ast.Call) and isinstance(node.value.func, ast.Name)
                and node.value.func.id in ("list", "tuple", "dict"))):
            skip.add(id(node))  # abs/max of a tuple is no formula: its parts are mutated instead
        elif isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)) and node.body:
            for default in node.args.defaults + [d for d in node.args.kw_defaults if d is not None]:
                mark(default)  # the mutant keeps the function's own defaults: a changed default is no change
            first = node.body[0]
            if isinstance(first, ast.Expr) and isinstance(first.value, ast.Constant):
                mark(first)
    return skip


#: calls whose two arguments commute: swapping them is no change
_COMMUTATIVE = {"dot", "max", "min", "hypot", "maximum", "minimum", "broadcast_shapes", "add", "multiply",
                "logical_and", "logical_or", "isclose", "allclose", "array_equal", "fmax", "fmin"}


def _name(func: ast.AST) -> str:
    return func.attr if isinstance(func, ast.Attribute) else func.id if isinstance(func, ast.Name) else ""


def _unit_literal(node: ast.AST) -> bool:
    """A literal ±1, or a literal list (in np.array or not) of them: dividing by it is multiplying by it."""
    if isinstance(node, ast.Call) and _name(node.func) in ("array", "asarray") and node.args:
        node = node.args[0]
    if isinstance(node, (ast.List, ast.Tuple)):
        return bool(node.elts) and all(_unit_literal(e) for e in node.elts)
    if isinstance(node, ast.UnaryOp) and isinstance(node.op, ast.USub):
        node = node.operand
    return isinstance(node, ast.Constant) and node.value in (1, 1.0) and not isinstance(node.value, bool)


#: array methods whose integer arguments are shapes or axes
_SHAPING = {"reshape", "transpose", "swapaxes", "moveaxis", "sum", "max", "min", "mean", "any", "all", "squeeze",
            "prod", "cumsum", "argmax", "argmin", "repeat", "take"}


def _axis_arguments(tree: ast.AST) -> set[int]:
    """ids of integer constants given positionally to a numpy function (after its first argument): axes."""
    out: set[int] = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Call) and isinstance(node.func, ast.Attribute) and (
                (isinstance(node.func.value, ast.Name) and node.func.value.id == "np") or node.func.attr in _SHAPING):
            for arg in node.args[1:]:
                inner = arg.operand if isinstance(arg, ast.UnaryOp) else arg
                if isinstance(inner, ast.Constant) and isinstance(inner.value, int):
                    out.update({id(arg), id(inner)})
    return out


def _sites(tree: ast.AST) -> Iterator[tuple[str, ast.AST]]:
    """(kind, node) for every place a mutation applies."""
    skip = _skipped_nodes(tree) | _axis_arguments(tree)
    for node in ast.walk(tree):
        if id(node) in skip:
            continue
        if isinstance(node, ast.BinOp) and type(node.op) in _OPERATORS:
            if not (isinstance(node.op, (ast.Mult, ast.Div)) and _unit_literal(node.right)):
                yield "operator", node
            if isinstance(node.op, (ast.Add, ast.Sub)):
                yield "term", node
        elif isinstance(node, ast.Compare) and len(node.ops) == 1 and type(node.ops[0]) in _COMPARISONS:
            yield "comparison", node
            if type(node.ops[0]) in _REVERSED:
                yield "comparison-reversed", node
        elif (isinstance(node, ast.Constant) and isinstance(node.value, (int, float))
              and not isinstance(node.value, bool)):
            yield "constant", node
        elif isinstance(node, ast.UnaryOp) and isinstance(node.op, ast.USub):
            yield "negation", node
        elif isinstance(node, ast.Return) and node.value is not None and not isinstance(node.value, ast.Constant):
            yield "abs", node
            yield "clamp", node
        elif isinstance(node, ast.Call) and len(node.args) == 2 and not node.keywords:
            named = any(isinstance(a, ast.Constant) and isinstance(a.value, str) for a in node.args)
            if (ast.dump(node.args[0]) != ast.dump(node.args[1]) and not named  # not (value, "its name")
                    and _name(node.func) not in _COMMUTATIVE):
                yield "swap", node


def _mutate(node: ast.AST, kind: str) -> tuple[ast.AST, str, str]:
    """(the replacement node, the text before, the text after)."""
    before = ast.unparse(node.value if isinstance(node, ast.Return) else node)
    if kind == "operator":
        new = ast.BinOp(node.left, _OPERATORS[type(node.op)](), node.right)
    elif kind == "term":
        new = node.left
    elif kind == "comparison":
        new = ast.Compare(node.left, [_COMPARISONS[type(node.ops[0])]()], node.comparators)
    elif kind == "comparison-reversed":
        new = ast.Compare(node.left, [_REVERSED[type(node.ops[0])]()], node.comparators)
    elif kind == "constant":
        value = node.value
        new = ast.Constant(1.0 if value == 0.5 else value + 1)
    elif kind == "negation":
        new = node.operand
    elif kind == "abs":
        new = ast.Return(ast.Call(ast.Name("abs", ast.Load()), [node.value], []))
    elif kind == "clamp":
        clamp = ast.Attribute(ast.Name("__np", ast.Load()), "maximum", ast.Load())
        new = ast.Return(ast.Call(clamp, [ast.Constant(0.0), node.value], []))
    else:  # swap
        new = ast.Call(node.func, [node.args[1], node.args[0]], [])
    after = ast.unparse(new.value if isinstance(new, ast.Return) else new)
    return new, before, after


class _Replace(ast.NodeTransformer):
    def __init__(self, target: ast.AST, replacement: ast.AST):
        self.target, self.replacement = target, replacement

    def generic_visit(self, node):
        if node is self.target:
            return ast.copy_location(self.replacement, node)
        return super().generic_visit(node)

    def visit(self, node):
        if node is self.target:
            return ast.copy_location(self.replacement, node)
        return super().visit(node)


def _tree(function: Callable) -> ast.Module | None:
    try:
        source = textwrap.dedent(inspect.getsource(function))
    except (OSError, TypeError):
        return None
    tree = ast.parse(source)
    if not tree.body or not isinstance(tree.body[0], ast.FunctionDef):
        return None
    tree.body[0].decorator_list = []
    return tree


def mutants_of(function: Callable) -> list[SourceMutant]:
    """Every single-change mutant of ``function``'s own source, in source order."""
    tree = _tree(function)
    if tree is None:
        return []
    name = f"{function.__module__}.{function.__qualname__}"
    out: list[SourceMutant] = []
    seen: dict[tuple[str, str], int] = {}
    for kind, node in sorted(_sites(tree), key=lambda s: (getattr(s[1], "lineno", 0), getattr(s[1], "col_offset", 0),
                                                          s[0])):
        fresh = _tree(function)
        target = next(n for n, m in zip(ast.walk(fresh), ast.walk(tree)) if m is node)
        replacement, before, after = _mutate(target, kind)
        if before == after:
            continue
        seen[before, after] = seen.get((before, after), 0) + 1
        if seen[before, after] > 1:  # the same change at another place: its key says which occurrence
            after = f"{after} (occurrence {seen[before, after]})"
        mutated = _Replace(target, replacement).visit(fresh)
        ast.fix_missing_locations(mutated)
        out.append(SourceMutant(name, kind.replace("-reversed", ""), before, after, getattr(node, "lineno", 0),
                                ast.unparse(mutated)))
    return out


def compiled(function: Callable, mutant: SourceMutant) -> Callable:
    """The mutant as a function with ``function``'s globals, defaults and signature."""
    import numpy

    namespace = dict(function.__globals__)
    namespace["__np"] = numpy
    if function.__closure__:  # a closure's free variables become globals of the mutant
        namespace.update({n: c.cell_contents for n, c in zip(function.__code__.co_freevars, function.__closure__)})
    with warnings.catch_warnings():  # a dropped term can leave a constant subscripted: the mutant's error, later
        warnings.simplefilter("ignore", SyntaxWarning)
        module = compile(mutant.source, f"<source mutant of {mutant.function}>", "exec")
    # the function's code object, bound to the original's globals: nothing is run to define it
    code = next(c for c in module.co_consts if isinstance(c, types.CodeType) and c.co_name == function.__name__)
    new = types.FunctionType(code, namespace, function.__name__, function.__defaults__)
    new.__kwdefaults__ = function.__kwdefaults__
    new.__signature__ = inspect.signature(function)
    return new


def helpers(function: Callable) -> list[Callable]:
    """The functions of ``function``'s own module that it calls by name (its formula's helpers)."""
    tree = _tree(function)
    if tree is None:
        return []
    module = inspect.getmodule(function)
    found = []
    for node in ast.walk(tree):
        if isinstance(node, ast.Call) and isinstance(node.func, ast.Name):
            f = function.__globals__.get(node.func.id)
            if (isinstance(f, types.FunctionType) and inspect.getmodule(f) is module and f is not function
                    and f not in found and not f.__name__.lstrip("_").startswith(_CHECKS)):
                found.append(f)
    return found


class TooSlow(Exception):
    """A mutant ran past its time budget (a loop whose exit condition the change broke): it is killed."""


@contextlib.contextmanager
def time_limit(seconds: float):
    """Raise :class:`TooSlow` in the code run inside after ``seconds`` (a real-time timer; in the main thread
    only — elsewhere nothing is limited)."""
    import signal
    import threading

    if threading.current_thread() is not threading.main_thread() or not hasattr(signal, "setitimer"):
        yield
        return

    def expire(signum, frame):
        raise TooSlow(f"ran past its {seconds:.3g} s budget")

    previous = signal.signal(signal.SIGALRM, expire)
    signal.setitimer(signal.ITIMER_REAL, seconds)
    try:
        yield
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, previous)


@dataclass(frozen=True)
class Applied:
    """A mutant ready to run: ``subject`` is called like the item's public function; ``patch`` is the module
    attribute it replaces while it runs (a helper's mutant), or None."""

    mutant: SourceMutant
    subject: Callable
    patch: tuple[types.ModuleType, str, Callable] | None = None

    @contextlib.contextmanager
    def applied(self):
        if self.patch is None:
            yield
            return
        module, name, new = self.patch
        old = getattr(module, name)
        setattr(module, name, new)
        try:
            yield
        finally:
            setattr(module, name, old)


def source_mutants(public: Callable) -> list[Applied]:
    """The mutants of ``public`` itself and of the helpers of its module that it calls."""
    out = [Applied(m, compiled(public, m)) for m in mutants_of(public)]
    for helper in helpers(public):
        module = inspect.getmodule(helper)
        for m in mutants_of(helper):
            out.append(Applied(m, public, (module, helper.__name__, compiled(helper, m))))
    return out
