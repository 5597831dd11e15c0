"""Safe formula input: the whitelist parser accepts formulas and refuses code, with a clear message, fast."""

import re
import time
from pathlib import Path

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

sp = pytest.importorskip("sympy")
from fgraphics.cli import expressions as E  # noqa: E402

t, u, v = sp.symbols("t u v", real=True)


def test_formulas_are_built_exactly():
    assert E.parse_vector("(cos(t), sin(t), t)", ["t"]) == [sp.cos(t), sp.sin(t), t]
    assert E.parse("0.5*t**2 - 3/4", ["t"]) == sp.Rational(1, 2) * t**2 - sp.Rational(3, 4)
    assert E.parse("sqrt(u)**(1/2) + abs(v) + atan2(u, v)", ["u", "v"]) == (
        sp.sqrt(u) ** sp.Rational(1, 2) + sp.Abs(v) + sp.atan2(u, v))
    assert E.parse("π/2 − e") == sp.pi / 2 - sp.E
    assert E.parse_quaternion("1 + 2i - 3j + k") == [1, 2, -3, 1]
    assert E.parse_quaternion("cos(pi/4) + sin(pi/4) k") == [sp.sqrt(2) / 2, 0, 0, sp.sqrt(2) / 2]
    assert E.parse_quaternion("(1 + i)/2") == [sp.Rational(1, 2), sp.Rational(1, 2), 0, 0]
    assert E.parse_angle("90deg") == sp.pi / 2 and E.parse_angle("pi/3") == sp.pi / 3
    assert E.parse_numbers("1, 0, pi/2") == [1, 0, sp.pi / 2]


HOSTILE = [
    "__import__('os')", "__import__('os').system('ls')", "os.system('ls')", "().__class__", "t.__class__",
    "().__class__.__bases__[0].__subclasses__()", "eval('1')", "exec('x=1')",
    "compile('1','','eval')",
    "open('/etc/passwd')", "getattr(t, 'x')", "globals()", "locals()", "vars()", "dir()", "lambda: 1",
    "(lambda x: x)(1)", "[x for x in range(9)]", "{x for x in t}", "{1: 2}", "(x for x in t)", "'abc'", "b'abc'",
    "f'{t}'", "t if t else 1", "t and 1", "t or 1", "not t", "t < 1", "t == 1", "t[0]", "t[0:1]", "t.real",
    "sin(t).evalf()", "sin(x=t)", "sin(*[t])", "sin(**{})", "x := 1", "await t", "yield t", "9**9**9",
    "t**t", "t**1000", "2**(10**10)", "1e400", "sin(" * 40 + "t" + ")" * 40, "(" * 300 + "t" + ")" * 300, "t" + "+t" * 300,
    "ｅｖａｌ('1')",
    "sіn(t)", "t\x00", "True", "None", "...", "1j", "t @ t", "t // 2", "t % 2", "t << 2", "~t", "t ^ 2", "t & 1",
    "sympify('t')", "Symbol('x')", "S(1)", "Integer(1)", "exp", "sin", "sin(t, t)", "atan2(t)", "1/0",
    "", "   ", "t,", "import os",
]


@pytest.mark.parametrize("text", HOSTILE)
def test_hostile_input_is_refused_with_a_message(text):
    start = time.perf_counter()
    with pytest.raises(ValueError) as info:
        E.parse(text, ["t"])
    assert str(info.value)  # a clear message, not an empty one
    assert time.perf_counter() - start < 1.0


def test_the_corpus_is_large():
    assert len(HOSTILE) >= 50


def test_quaternions_refuse_products_of_units():
    for text in ("i*j", "i**2", "k*k + 1", "sin(i)", "t + i"):
        with pytest.raises(ValueError):
            E.parse_quaternion(text)


def test_dual_quaternions_and_matrices():
    half = sp.Rational(1, 2)
    assert E.parse_dual_quaternion("1 + eps (0.5 i)") == [1, 0, 0, 0, 0, half, 0, 0]
    assert E.parse_dual_quaternion("k + ε*(2 - j)") == [0, 0, 0, 1, 2, 0, -1, 0]
    assert E.parse_dual_quaternion("(1 + eps k)/2") == [half, 0, 0, 0, 0, 0, 0, half]
    for text in ("eps**2", "(1 + eps)*(1 + eps)", "eps*i*j", "sin(eps)", "i*eps*k", "eps.real", "t + eps"):
        with pytest.raises(ValueError):
            E.parse_dual_quaternion(text)
    assert E.parse_matrix("0,-1,0,1; 1,0,0,0; 0,0,1,2")[3] == [0, 0, 0, 1]  # the homogeneous row is implied
    assert E.parse_matrix("1,2;3,4", shape=(2, 2)) == [[1, 2], [3, 4]]
    for text in ("1,0,0,0; 0,1,0,0", "1,0,0; 0,1,0; 0,0,1", "1,0,0,t; 0,1,0,0; 0,0,1,0"):
        with pytest.raises(ValueError):
            E.parse_matrix(text)


@settings(max_examples=60, deadline=None)
@given(st.lists(st.integers(-50, 50), min_size=8, max_size=8))
def test_dual_quaternions_read_back_what_was_written(c):
    """Writing the eight coefficients as p + eps q in the notes' notation and parsing it gives them back."""
    units = ["", "i", "j", "k"]
    part = lambda xs: " + ".join(f"({x}){(' ' + u) if u else ''}" for x, u in zip(xs, units))  # noqa: E731
    assert E.parse_dual_quaternion(f"{part(c[:4])} + eps ({part(c[4:])})") == c


@settings(max_examples=300, deadline=2000)
@given(st.text(alphabet=st.characters(codec="utf-8"), max_size=60))
def test_random_text_fails_only_with_the_parsers_own_error(text):
    try:
        E.parse(text, ["t"])
    except ValueError:
        pass


@settings(max_examples=200, deadline=2000)
@given(st.text(alphabet="t0123456789+-*/().,^ sincoexplqrtaj ik", max_size=40))
def test_random_formula_like_text(text):
    for parser in (lambda s: E.parse(s, ["t"]), E.parse_quaternion, E.parse_angle):
        try:
            parser(text)
        except (ValueError, ZeroDivisionError):
            pass


def test_nothing_in_the_package_evaluates_user_text():
    # drjit's dr.eval is not eval, nor is a Mitsuba BSDF's ``def eval(...)`` method
    pattern = re.compile(r"(?<![\w.])(?<!def )(eval|exec|parse_expr)\s*\(|sympify\s*\(")
    package = Path(__file__).resolve().parents[1] / "fgraphics"
    offenders = [f"{path}:{n}" for path in package.rglob("*.py")
                 for n, line in enumerate(path.read_text().splitlines(), 1)
                 if pattern.search(line) and not line.lstrip().startswith("#")]
    assert offenders == []


def test_a_decimal_is_read_as_written_not_snapped_to_a_nearby_fraction():
    import sympy as sp

    # sympy's nsimplify(…, rational=True) takes 0.500000003 for 1/2 and 0.33333333333 for 1/3: a wrong input, and an
    # --expect that passed a value 3e-9 off
    values = E.parse_numbers("0.500000003, 0.33333333333, -2.5e-3, 0.1")
    assert values == [sp.Rational(500000003, 10**9), sp.Rational(33333333333, 10**11), sp.Rational(-1, 400),
                      sp.Rational(1, 10)]
