"""Internal errors are found before students find them: hypothesis writes arguments as a student might — formulas,
numbers, vectors, quaternions, matrices, mesh files — for every homework command, and exit status 3 (an internal
error) or a traceback fails the test. Any other answer (a result, a PASS or FAIL, a one-line refusal) is fine."""

import pytest
from cli_run import run
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

pytest.importorskip("sympy")

BUDGET = ["--budget", "2"]
numbers = st.one_of(
    st.integers(-5, 5).map(str),
    st.sampled_from(["0", "0.5", "-0.25", "1e-300", "1e300", "1/3", "pi/3", "2pi", "90deg", "sqrt(2)/2", "1e-8",
                     "0.70710678", "-1", "3.14159"]),
)
UNARY = ["sin", "cos", "exp", "log", "sqrt", "abs", "tan", "atan", "cosh"]


def formulas(names):
    atom = st.one_of(numbers, st.sampled_from(names))
    return st.recursive(atom, lambda inner: st.one_of(
        st.builds(lambda f, x: f"{f}({x})", st.sampled_from(UNARY), inner),
        st.builds(lambda a, op, b: f"({a}){op}({b})", inner, st.sampled_from(["+", "-", "*", "/", "**"]), inner)),
        max_leaves=6)


vectors3 = st.lists(numbers, min_size=3, max_size=3).map(", ".join)
quaternions = st.one_of(
    st.lists(numbers, min_size=4, max_size=4).map(", ".join),
    st.builds(lambda a, b, c, d: f"{a} + ({b}) i + ({c}) j + ({d}) k", numbers, numbers, numbers, numbers),
    st.sampled_from(["1", "i", "cos(pi/4) + sin(pi/4) k", "0.7071 + 0.7071k", "0", "1 + i"]),
)
matrices3 = st.one_of(
    st.lists(vectors3, min_size=3, max_size=3).map("; ".join),
    st.sampled_from(["-1,0,0; 0,-1,0; 0,0,1", "0,-1,0; 1,0,0; 0,0,1", "1,0,0; 0,1,0; 0,0,-1", "0,0,0; 0,0,0; 0,0,0"]))
matrices4 = st.builds(lambda m, t: "; ".join(f"{row}, {x}" for row, x in zip(m.split(";"), t.split(","))),
                      matrices3, vectors3)
obj_lines = st.lists(st.one_of(
    st.builds(lambda v: f"v {v.replace(',', ' ')}", vectors3),
    st.builds(lambda a, b, c: f"f {a} {b} {c}", *[st.integers(-4, 6)] * 3),
    st.sampled_from(["f 1 2", "vt 0 0", "# a comment", "v 1 2", "garbage", "f 1/1 2/2 3/3 4/4"])), max_size=10)


def commands(tmp_path):
    return st.one_of(
        st.builds(lambda f, g, at, n: ["curve", f"({f}, {g})", "--at", at] + (["--numeric"] if n else []),
                  formulas(["t"]), formulas(["t"]), numbers, st.booleans()),
        st.builds(lambda f, at, n: ["surface", f"(u, v, {f})", "--at", f"{at}, 0.5"] + (["--numeric"] if n else []),
                  formulas(["u", "v"]), numbers, st.booleans()),
        st.builds(lambda f, at: ["implicit", f, "--at", at], formulas(["x", "y", "z"]), vectors3),
        st.builds(lambda op, q, v: ["quat", op, q, "--vector", v, "--rho", "1/2", "--with", q],
                  st.sampled_from(["mul", "inv", "rotate", "log", "pow", "matrix", "axis-angle"]), quaternions, vectors3),
        st.builds(lambda m: ["quat", "from-matrix", m], matrices3),
        st.builds(lambda a, b, tau, n: ["slerp", a, b, "--tau", tau] + (["--normalize"] if n else []),
                  quaternions, quaternions, numbers, st.booleans()),
        st.builds(lambda m: ["screw", "--matrix", m], matrices4),
        st.builds(lambda m: ["dualquat", "from-matrix", m], matrices4),
        st.builds(lambda axis, angle, t: ["screw", "--axis", axis, "--angle", angle, "--translation", t],
                  vectors3, numbers, vectors3),
        st.builds(lambda lines: ["mesh", _obj(tmp_path, lines)], obj_lines),
        st.builds(lambda brdf, n: ["estimate", "cosine", "--brdf", brdf, "--n", n],
                  st.sampled_from(["diffuse:0.5", "diffuse:-1", "lobe:0.3,5", "lobe:1,x"]),
                  st.sampled_from(["0", "1", "64", "-3"])),
    )


def _obj(folder, lines):
    path = folder / "m.obj"
    path.write_text("\n".join(lines) + "\n", encoding="utf-8")
    return str(path)


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture,
                                                                 HealthCheck.too_slow])
@given(st.data())
def test_no_argument_a_student_writes_gives_an_internal_error(tmp_path, data):
    args = data.draw(commands(tmp_path))
    r = run(*args, *(BUDGET if args[0] not in ("mesh", "estimate") else []))
    assert r.returncode in (0, 1, 2), (args, r.stderr)
    assert "Traceback" not in r.stderr and "internal error" not in r.stderr, (args, r.stderr)
