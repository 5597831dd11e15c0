"""The homework checker never hangs, never prints a traceback, never runs what it is given, and speaks a student's
notation: a hostile corpus through every formula command (in-process: the budgeted work still runs in child
processes), and each kind of friction a new user met, as the real command in a process of its own."""

import json
import subprocess
import sys
import time

import numpy as np
import pytest
from cli_run import spawn

pytest.importorskip("sympy")

from fgraphics.cli import main  # noqa: E402

BUDGET = "1"  # seconds of exact work (then float64): the corpus is about refusing, not about exact answers


def _curve(formula, at="0.4"):
    return ["curve", formula, "--at", at]


HOSTILE = [
    _curve("(__import__('os').system('touch CANARY'), t)"), _curve("().__class__.__bases__[0].__subclasses__()"),
    _curve("(t.__class__, t)"), _curve("(lambda: 1, t)"), _curve("(f'{t}', t)"), _curve("(t if t else 1, t)"),
    _curve("([x for x in range(9)], t)"), _curve("(open('/etc/passwd'), t)"), _curve("(eval('1'), t)"),
    _curve("(getattr(t, 'x'), t)"), _curve("(t[0], t)"), _curve("(sin(t, t), t)"), _curve("(sin(x=t), t)"),
    _curve("(9**9**9, t)"), _curve("(((((((2**64)**64)**64)**64)**64)**64), t)"),
    _curve("(((((10**30)**64)**64)**64), t)"), _curve("(t**t, t)"), _curve("(t**1000, t)"),
    _curve("(2**(10**10), t)"), _curve("(1e400, t)"), _curve("(" + "sin(" * 40 + "t" + ")" * 40 + ", t)"),
    _curve("(" * 300 + "t" + ")" * 300), _curve("(t" + "+t" * 300 + ", t)"), _curve("(ｅｘｐ(t), t)"),
    _curve("(sіn(t), t)"), _curve("(t\x00, t)"), _curve("(t ^ 2, t)"), _curve("(t // 2, t)"), _curve("(t % 2, t)"),
    _curve("(t @ t, t)"), _curve("(~t, t)"), _curve("(not t, t)"), _curve("(t < 1, t)"), _curve("(t and 1, t)"),
    _curve("('abc', t)"), _curve("(b'abc', t)"), _curve("(None, t)"), _curve("(True, t)"), _curve("(..., t)"),
    _curve("(1/0, t)"), _curve("(t, 1/t)", "0"), _curve("(t, sqrt(t))", "0"), _curve("(t, log(t))", "-1"),
    _curve("(sqrt(-1) + t, t)"), _curve("(log(t - t), t)"), _curve("(1/(t - 0.5), t)", "0.5"),
    _curve("(asin(2*t + 1), t)", "1"), _curve("(exp(exp(exp(exp(20*t)))), t)", "1"), _curve("(exp(10**30), t)"),
    _curve("(sin(exp(exp(exp(10*t)))), t)"), _curve("(t, t)", "1/0"), _curve("(t, t)", "nan"),
    _curve("(t, t)", "1e999"), _curve("(t, t)", "__import__('os')"), _curve("(t, t)", "t + 1"), _curve("x"),
    _curve("(t, t, t, t)"), _curve("(t, t)", "(0, 1)"), _curve("(t,t)", "sin(" * 30 + "1" + ")" * 30),
    ["surface", "(u, v, u**u)", "--at", "0,0"], ["surface", "(u, v, 1/(u*v))", "--at", "0,0"],
    ["surface", "(u, v, sqrt(u))", "--at", "0,0"], ["surface", "(u, v)", "--at", "0,0"],
    ["implicit", "x**2 + y**2 - 1", "--at", "0,0,0,0"], ["implicit", "__import__('os')", "--at", "0,0"],
    ["implicit", "1/x", "--at", "0,1"], ["quat", "norm", "().__class__"], ["quat", "norm", "sqrt(-1) + i"],
    ["quat", "mul", "i*j", "--with", "1"], ["quat", "rotate", "0", "--vector", "1,0,0"], ["quat", "inv", "0"],
    ["quat", "log", "0"], ["quat", "pow", "1 + i", "--rho", "t"], ["quat", "from-matrix", "--matrix", "1,0; 0,1"],
    ["dualquat", "norm", "eps**2"], ["dualquat", "mul", "1 + eps", "--with", "exec('x')"],
    ["screw", "--axis", "0,0,0", "--angle", "90deg"], ["screw", "--axis", "0,0,1", "--angle", "1/0"],
    ["slerp", "1", "2i", "--tau", "1/2"], ["qlb", "1", "i", "--weights", "nan,1"],
    ["estimate", "uniform", "--n", "64", "--radiance", "sqrt(-1) + z"],
    ["estimate", "uniform", "--n", "64", "--radiance", "1/(z - 0.5)"],
    ["estimate", "uniform", "--n", "64", "--radiance", "z**-64*(z - 0.5)**-64"],
    ["mesh", "torus:2"], ["mesh", "sphere:a,b"], ["mesh", "../../etc/passwd"],
    _curve("(cos(t)**3, sin(t)**3, cos(2*t))"), ["surface", "(u, v, exp(u*v)*sin(u+v))", "--at", "0.3,0.7"],
]


def test_the_corpus_is_large():
    assert len(HOSTILE) >= 60


@pytest.mark.parametrize("argv", HOSTILE, ids=[" ".join(a)[:60] for a in HOSTILE])
def test_hostile_input_is_answered_or_refused_in_plain_words(argv, tmp_path, monkeypatch, capsys):
    monkeypatch.chdir(tmp_path)
    start = time.perf_counter()
    code = main([*argv, "--budget", BUDGET])
    seconds = time.perf_counter() - start
    out = capsys.readouterr()
    assert code in (0, 2), (code, out.err)
    assert "Traceback" not in out.err + out.out and "internal error" not in out.err
    if code == 2:  # one plain line on stderr, nothing on stdout
        assert out.out == "" and out.err.startswith(f"fgraphics {argv[0]}: ") and out.err.count("\n") == 1, out.err
        assert "ast." not in out.err and "BinOp" not in out.err and "Traceback" not in out.err
    # exact work, then float64, each within the budget (1 s), plus the set-up of a fork and sympy's first use
    assert seconds < 2 * float(BUDGET) + 6
    assert not (tmp_path / "CANARY").exists()


# -- the kinds of friction a new user met (issue #21), each as the real command in a process of its own ------


def _refused(r, *words):
    assert r.returncode == 2 and r.stdout == "" and "Traceback" not in r.stderr, r.stderr
    assert r.stderr.count("\n") == 1 and all(w in r.stderr for w in words), r.stderr


def test_hangs_become_answers_within_the_budget():
    """In a process of its own, as a user runs it: a hang here would otherwise hang the test run."""
    start = time.perf_counter()
    r = spawn("surface", "(u, v, exp(u*v)*sin(u+v))", "--at", "0.3,0.7", "--budget", "2", "--json")
    assert time.perf_counter() - start < 15
    data = json.loads(r.stdout)
    assert r.returncode == 0 and "float64" in data["note"] and np.isfinite(data["results"]["K"]["value"])
    _refused(spawn("curve", "(sin(exp(exp(exp(10*t)))), t, 0)", "--at", "0.4"), "overflows float64")
    _refused(spawn("curve", "(((((((2**64)**64)**64)**64)**64)**64), t)", "--at", "1"), "10^±400")


def test_tracebacks_become_messages_naming_the_quantity_and_the_point():
    _refused(spawn("curve", "(t, 1/t, 0)", "--at", "0"), "γ at t = 0", "infinite")
    _refused(spawn("surface", "(u, v, sqrt(u))", "--at", "0,0"), "ψ_u", "u = 0, v = 0", "infinite")
    _refused(spawn("curve", "(t, log(t), 0)", "--at", "-1"), "complex")


def test_a_students_notation_and_plain_messages():
    _refused(spawn("curve", "(t^2, t)", "--at", "1"), "use ** for powers")
    data = json.loads(spawn("curve", "-t,2t**2", "--at", "(1+1)/4", "--json").stdout)["results"]
    assert data["gamma"]["value"] == [-0.5, 0.5]  # a leading '-', an implied product, a formula for --at
    data = json.loads(spawn("implicit", "-x+y", "--at", "-1,2", "--json").stdout)["results"]  # values after options
    assert data["f"]["value"] == 3
    _refused(spawn("curve", "(sinn(t), t)", "--at", "1"), "did you mean 'sin'")


def test_degrees_and_radians():
    r = json.loads(spawn("screw", "--axis", "0,0,1", "--angle", "90", "--json").stdout)
    assert "read in radians" in r["note"]
    r = spawn("screw", "--axis", "0,0,1", "--angle", "90", "--degrees", "--expect", "theta=90deg", "--expect",
            "theta=pi/2")
    assert r.returncode == 0 and r.stdout.count("PASS theta") == 2


def test_rounded_and_scalar_last_quaternions():
    _refused(spawn("quat", "rotate", "0.7071 + 0.7071k", "--vector", "1,0,0"), "--normalize", "off by")
    r = spawn("quat", "rotate", "0.7071 + 0.7071k", "--vector", "1,0,0", "--normalize", "--expect", "result=0,1,0")
    assert r.returncode == 0 and "normalised" in r.stdout
    r = spawn("quat", "matrix", "0, 0, 0.7071067811865476, 0.7071067811865476", "--scalar-last", "--json")
    assert np.allclose(json.loads(r.stdout)["results"]["R"]["value"], [0, -1, 0, 1, 0, 0, 0, 0, 1], atol=1e-12)


def test_rotation_matrices_wherever_a_rotation_is_taken():
    data = json.loads(spawn("quat", "from-matrix", "--matrix", "0,-1,0; 1,0,0; 0,0,1", "--json").stdout)["results"]
    assert data["q"]["exact"] == "(sqrt(2)/2, 0, 0, sqrt(2)/2)"
    half = json.loads(spawn("slerp", "1", "0,-1,0; 1,0,0; 0,0,1", "--tau", "1/2", "--json").stdout)["results"]
    assert half["result"]["value"] == pytest.approx([np.cos(np.pi / 8), 0, 0, np.sin(np.pi / 8)], abs=1e-15)
    _refused(spawn("quat", "from-matrix", "--matrix", "-1,0,0; 0,1,0; 0,0,1"), "reflection")


def test_expect_checks_to_the_digits_written_and_shows_what_it_got():
    r = spawn("quat", "from-axis-angle", "--axis", "0,0,1", "--angle", "45deg", "--expect", "q=0.92388,0,0,0.38268")
    assert r.returncode == 0 and "±5e-06 (the digits written)" in r.stdout
    r = spawn("curve", "(t, t**2)", "--at", "1/2", "--expect", "kappa_s=-0.70711")
    assert r.returncode == 1 and "got 0.7071067811865476" in r.stdout and "sign convention" in r.stdout
    r = spawn("quat", "mul", "1 + 2i - 3j + k", "--with", "i", "--expect", "result=-2 + i + j + 3k")
    assert r.returncode == 0
    _refused(spawn("curve", "(t, t)", "--at", "1", "--expect", "kapa=0"), "did you mean 'kappa'")


def test_the_help_lists_the_names_and_its_own_examples():
    r = spawn("screw", "--help")
    assert r.returncode == 0 and "axis_point" in r.stdout and "pitch" in r.stdout
    examples = [line.strip() for line in r.stdout.splitlines() if line.strip().startswith("fgraphics ")]
    assert len(examples) >= 3 and all(e.startswith("fgraphics screw ") for e in examples), examples


def test_numbers_print_in_their_shortest_form_and_matrices_as_matrices():
    r = spawn("curve", "(2*cos(t), 2*sin(t), t)", "--at", "pi/3")
    assert "0.4\n" in r.stdout and "0.40000000000000002" not in r.stdout
    r = spawn("dualquat", "matrix", "cos(pi/4) + sin(pi/4) k")
    assert "[0, -1, 0, 0; 1, 0, 0, 0; 0, 0, 1, 0; 0, 0, 0, 1]" in r.stdout


def test_answers_that_were_missing(tmp_path):
    data = json.loads(spawn("curve", "(cos(t), sin(t), t)", "--json").stdout)["results"]  # for every t
    assert data["T"]["exact"] == "(-sqrt(2)*sin(t)/2, sqrt(2)*cos(t)/2, sqrt(2)/2)" and data["kappa"]["value"] == 0.5
    assert data["prime_x_second"]["exact"] == "(sin(t), -cos(t), 1)"
    r = json.loads(spawn("screw", "--axis", "0,0,1", "--angle", "90deg", "--translation", "1,0,2", "--json").stdout)
    assert r["results"]["axis_point"]["exact"] == "(1/2, 1/2, 0)" and r["results"]["pitch"]["exact"] == "4/pi"
    r = spawn("mesh", "dodecahedron", "--per-vertex", "--csv")
    rows = r.stdout.splitlines()
    assert rows[0] == "x,y,z,angle_defect,area,H,K,boundary" and len(rows) == 21
    assert sum(float(row.split(",")[3]) for row in rows[1:]) == pytest.approx(4 * np.pi, rel=1e-12)
    P = np.random.default_rng(0).normal(size=(5, 3))
    R = np.array([[0.0, -1, 0], [1, 0, 0], [0, 0, 1]])
    np.savetxt(tmp_path / "P.txt", P)
    np.savetxt(tmp_path / "Q.txt", P @ R.T + [1, 2, 3])
    horn = json.loads(spawn("horn", str(tmp_path / "P.txt"), str(tmp_path / "Q.txt"), "--json").stdout)["results"]
    assert np.allclose(horn["R"]["value"], R.ravel(), atol=1e-12) and np.allclose(horn["t"]["value"], [1, 2, 3])
    cloud = np.random.default_rng(1).normal(size=(200, 3))
    (tmp_path / "cloud.obj").write_text("".join(f"v {x} {y} {z}\n" for x, y, z in cloud))  # vertices only
    np.savetxt(tmp_path / "moved.xyz", cloud + [0.01, 0, 0])
    icp = json.loads(spawn("icp", str(tmp_path / "cloud.obj"), str(tmp_path / "moved.xyz"), "--json").stdout)
    assert np.allclose(icp["results"]["t"]["value"], [0.01, 0, 0], atol=1e-9)
    data = json.loads(spawn("quat", "from-axis-angle", "--axis", "0,0,0", "--angle", "0", "--json").stdout)
    assert data["results"]["q"]["value"] == [1, 0, 0, 0]  # the angle 0 needs no axis
    _refused(spawn("conformance", "--id", "def-1.1.88"), "did you mean def-1.1.8")
    _refused(spawn("catalogue", "--search", "torsionn"), "did you mean 'torsion'")


def test_a_missing_extra_is_named_in_one_line(tmp_path):
    """The core install (numpy and scipy): a command that needs sympy, trimesh or Mitsuba says which extra."""
    block = ("import sys\n"
             "class Block:\n"
             "    def find_spec(self, name, path=None, target=None):\n"
             "        if name.split('.')[0] in ('sympy', 'trimesh', 'mitsuba', 'drjit'):\n"
             "            raise ModuleNotFoundError(f'No module named {name!r}', name=name)\n"
             "sys.meta_path.insert(0, Block())\n"
             "from fgraphics.cli import main\n"
             "sys.exit(main(sys.argv[1:]))\n")
    (tmp_path / "tri.obj").write_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n")
    for argv, extra in ((["curve", "(t, t)", "--at", "0"], "exact"), (["quat", "norm", "1"], "exact"),
                        (["mesh", str(tmp_path / "tri.obj")], "mesh"), (["render", "cornell", "--spp", "1"], "oracles")):
        r = subprocess.run([sys.executable, "-c", block, *argv], capture_output=True, text=True, timeout=120)
        _refused(r, f"fgraphics[{extra}]")


# ------------------------------------------------- inputs a homework set contains, which were internal errors (#36)

from cli_run import run  # noqa: E402

HALF_TURNS = ["-1,0,0; 0,-1,0; 0,0,1", "1,0,0; 0,-1,0; 0,0,-1", "-1,0,0; 0,1,0; 0,0,-1", "0,1,0; 1,0,0; 0,0,-1",
              "-0.5,0,0.8660254037844386; 0,-1,0; 0.8660254037844386,0,0.5",  # a half turn about a tilted axis
              "cos(pi-1e-8),-sin(pi-1e-8),0; sin(pi-1e-8),cos(pi-1e-8),0; 0,0,1"]  # 1e-8 short of a half turn


@pytest.mark.parametrize("R", HALF_TURNS)
@pytest.mark.parametrize("numeric", [False, True])
def test_half_turns_in_every_rotation_command(R, numeric):
    T = "; ".join(f"{row}, {t}" for row, t in zip(R.split(";"), (1, 0, 2))) + "; 0,0,0,1"
    extra = ["--numeric"] if numeric else []
    commands = [["quat", "from-matrix", R], ["quat", "axis-angle", R], ["quat", "rotate", R, "--vector", "1,2,3"],
                ["slerp", "1", R, "--tau", "0.5"], ["screw", "--matrix", T], ["dualquat", "from-matrix", T]]
    for args in commands:
        r = run(*args, *(extra if args[0] in ("quat", "screw") else []), "--json")
        assert r.returncode == 0, (args, r.stderr)
    # the half turn about z, exactly: q = k, θ = π, and L_q(1, 2, 3) = (−1, −2, 3)
    if R == HALF_TURNS[0]:
        assert json.loads(run("quat", "from-matrix", R, "--json").stdout)["results"]["q"]["exact"] == "(0, 0, 0, 1)"
        got = json.loads(run("quat", "rotate", R, "--vector", "1,2,3", "--json").stdout)["results"]["result"]
        assert got["value"] == [-1.0, -2.0, 3.0]


@pytest.mark.parametrize("digits", [4, 6, 7, 8, 9, 10, 12, 17])
def test_normalize_takes_a_rounded_unit_quaternion_of_any_length(digits):
    c = f"{np.cos(np.pi / 4):.{digits}f}"
    for command in (["quat", "rotate", f"{c} + {c}k", "--vector", "1,0,0"], ["slerp", "1", f"{c} + {c}k", "--tau", "1"],
                    ["screw", "--dualquat", f"{c} + {c}k"]):
        r = run(*command, "--normalize", "--json")
        assert r.returncode == 0, (command, r.stderr)
        assert "normalised" in json.loads(r.stdout)["note"]
    r = run("quat", "rotate", f"{c} + {c}k", "--vector", "1,0,0", "--json")  # without --normalize
    off = abs(2 * float(c) ** 2 - 1) / 2
    assert r.returncode == (0 if off <= 1e-9 else 2), r.stderr
    if r.returncode == 0:
        assert np.allclose(json.loads(r.stdout)["results"]["result"]["value"], [0, 1, 0], atol=1e-15)


def test_kinks_limits_files_and_degrees_are_answered_or_refused_in_one_line():
    r = run("curve", "(t, abs(t))", "--at", "0")
    assert r.returncode == 2 and "not differentiable at t = 0" in r.stderr
    assert run("curve", "(t, abs(t))", "--at", "1").returncode == 0  # away from the kink
    assert run("surface", "(u, v, abs(u - 1))", "--at", "1,0").returncode == 2
    r = run("curve", "(t, sin(t)/t)", "--at", "0", "--expect", "kappa=1/3", "--json")  # the limit of a 0/0
    data = json.loads(r.stdout)
    assert r.returncode == 0 and "answered by its limit" in data["note"] and data["results"]["gamma"]["exact"] == "(0, 1)"
    assert run("curve", "(t, 1/t)", "--at", "0").returncode == 2  # a pole has no limit
    r = run("quat", "from-axis-angle", "--axis", "0,0,1", "--angle", "pi/2", "--degrees")
    assert r.returncode == 2 and "drop --degrees" in r.stderr
    assert run("quat", "from-axis-angle", "--axis", "0,0,1", "--angle", "90", "--degrees").returncode == 0


def test_a_point_file_given_to_mesh_is_refused_naming_the_formats(tmp_path):
    pytest.importorskip("trimesh")
    (tmp_path / "P.txt").write_text("0 0 0\n1 0 0\n", encoding="utf-8")
    r = run("mesh", str(tmp_path / "P.txt"))
    assert r.returncode == 2 and ".obj" in r.stderr and "point file" in r.stderr
    (tmp_path / "broken.obj").write_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 1 2 9\n", encoding="utf-8")
    r = run("mesh", str(tmp_path / "broken.obj"))
    assert r.returncode == 2 and "line 5" in r.stderr


def test_an_internal_error_names_no_address_that_does_not_exist(monkeypatch):
    from fgraphics.cli import quaternions

    def broken(*args, **kwargs):
        raise RuntimeError("a bug")

    monkeypatch.setattr(quaternions, "quaternion_answer", broken)
    r = run("quat", "norm", "1 + i")
    assert r.returncode == 3 and "http" not in r.stderr and "--debug" in r.stderr and "Traceback" not in r.stderr


@pytest.mark.parametrize("written", [
    "0,-1,0; 1,0,0; 0,0,1", "[[0,-1,0],[1,0,0],[0,0,1]]", "[0, -1, 0], [1, 0, 0], [0, 0, 1]", "0 -1 0; 1 0 0; 0 0 1",
    "0 -1 0\n1 0 0\n0 0 1", "2 * (0,-1/2,0; 1/2,0,0; 0,0,1/2)", "1/2 * [[0,-2,0],[2,0,0],[0,0,2]]",
    "cos(pi/2) -sin(pi/2) 0; sin(pi/2) cos(pi/2) 0; 0 0 1",
])
def test_matrices_in_the_notations_people_write(written):
    # the quarter turn about z however written: q = (√2/2)(1 + k); as a rigid motion, translation 0 with a note
    r = run("quat", "from-matrix", written, "--json")
    assert r.returncode == 0, r.stderr
    assert json.loads(r.stdout)["results"]["q"]["exact"] == "(sqrt(2)/2, 0, 0, sqrt(2)/2)"
    r = run("screw", "--matrix", written, "--json")
    assert r.returncode == 0 and "translation 0" in json.loads(r.stdout)["note"], r.stderr


def test_a_long_sum_is_a_chain_not_a_deep_nesting():
    terms = " + ".join(f"t**{k}" for k in range(1, 25))  # 142 characters, 24 terms
    r = run("curve", f"(t, {terms})", "--at", "0", "--expect", "gamma_prime=1, 1")
    assert r.returncode == 0, r.stderr
    nested = "(" * 30 + "t" + ")" * 30  # nesting is still bounded
    assert run("curve", f"(t, sin{nested})", "--at", "0").returncode in (0, 2)
    deep = "sin(" * 30 + "t" + ")" * 30
    r = run("curve", f"(t, {deep})", "--at", "0")
    assert r.returncode == 2 and "nested too deeply" in r.stderr


def test_a_kink_is_refused_in_float64_too_and_its_delta_is_zero_elsewhere():
    # --numeric lambdifies the derivatives: |t|'' = 2δ(t) has no numpy name (it was a NameError, exit 3)
    r = run("curve", "(t, abs(t))", "--at", "0", "--numeric")
    assert r.returncode == 2 and "not differentiable" in r.stderr
    data = json.loads(run("curve", "(t, abs(t))", "--at", "0.5", "--numeric", "--json").stdout)["results"]
    assert data["gamma_second"]["value"] == [0.0, 0.0] and data["gamma_prime"]["value"] == [1.0, 1.0]
    assert run("surface", "(u, v, abs(u))", "--at", "0,1", "--numeric").returncode == 2
