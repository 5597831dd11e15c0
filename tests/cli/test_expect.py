"""``--expect`` never lies: over every homework command and every quantity it answers, the right value passes (exit
0), a value beyond the tolerance fails (exit 1), and a name the command lacks is refused (exit 2). A new homework
command is covered by adding its inputs to COMMANDS (a test fails until it is there)."""

import json

import numpy as np
import pytest
from cli_run import run
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from fgraphics.cli import homework_commands

pytest.importorskip("sympy")

P = np.random.default_rng(0).normal(size=(40, 3))
_C, _S = np.cos(0.1), np.sin(0.1)
Q = P @ np.array([[_C, -_S, 0], [_S, _C, 0], [0, 0, 1]]).T + [0.05, 0.0, 0.02]  # a small motion: ICP converges

#: command → its arguments (point files are written to a temporary folder: {P}, {Q})
COMMANDS = {
    "curve": ["curve", "(2*cos(t), 2*sin(t), t)", "--at", "pi/3"],
    "surface": ["surface", "(u, v, u*v)", "--at", "1,1"],
    "implicit": ["implicit", "x**2 + y**2 + z**2 - 4", "--at", "0,0,2"],
    "quat": ["quat", "rotate", "cos(pi/4) + sin(pi/4) k", "--vector", "1,2,3"],
    "dualquat": ["dualquat", "apply", "cos(pi/4) + sin(pi/4) k + eps (0.5 i)", "--point", "1,0,0"],
    "screw": ["screw", "--axis", "0,0,1", "--angle", "90deg", "--translation", "1,0,2"],
    "slerp": ["slerp", "1", "cos(pi/4) + sin(pi/4) k", "--tau", "0.3"],
    "sclerp": ["sclerp", "1", "cos(pi/4) + sin(pi/4) k + eps (0.5 i)", "--tau", "0.5"],
    "qlb": ["qlb", "1", "i", "j", "--weights", "0.5,0.25,0.25"],
    "dlb": ["dlb", "1", "k + eps (0.5 i)", "--tau", "0.25"],
    "mesh": ["mesh", "octahedron"],
    "icp": ["icp", "{P}", "{Q}", "--max-iterations", "5"],
    "horn": ["horn", "{P}", "{Q}"],
    "mls": ["mls", "sphere:16,32", "--point", "0.1,0.2,1.3", "--h", "0.3"],
    "estimate": ["estimate", "cosine", "--brdf", "diffuse:0.5", "--radiance", "z", "--n", "256"],
}


@pytest.fixture(scope="module")
def files(tmp_path_factory):
    folder = tmp_path_factory.mktemp("points")
    np.savetxt(folder / "P.txt", P)
    np.savetxt(folder / "Q.txt", Q)
    return {"P": str(folder / "P.txt"), "Q": str(folder / "Q.txt")}


def command(name, files):
    return [a.format(**files) for a in COMMANDS[name]]


def test_every_homework_command_is_covered():
    assert set(COMMANDS) == set(homework_commands())


def written(value) -> str:
    """A value as ``--expect`` takes it: numbers as repr (round-tripping exactly), components by commas."""
    return ", ".join(repr(float(x)) for x in np.ravel(value))


def checkable(results: dict) -> dict:
    return {name: e["value"] for name, e in results.items() if e.get("value") is not None
            and np.all(np.isfinite(np.asarray(e["value"], dtype=np.float64)))}


@pytest.fixture(scope="module")
def answers(files):
    out = {}
    for name in COMMANDS:
        r = run(*command(name, files), "--json")
        assert r.returncode == 0, (name, r.stderr)
        out[name] = checkable(json.loads(r.stdout)["results"])
        assert out[name], f"{name} answers no number to check"
    return out


@pytest.mark.parametrize("name", sorted(COMMANDS))
def test_the_right_values_pass_and_an_unknown_name_is_refused(name, files, answers):
    expectations = [x for q, v in answers[name].items() for x in ("--expect", f"{q}={written(v)}")]
    r = run(*command(name, files), *expectations)
    assert r.returncode == 0, r.stdout + r.stderr
    assert r.stdout.count("PASS ") == len(answers[name]) and "FAIL" not in r.stdout
    r = run(*command(name, files), "--expect", "no_such_quantity=1")
    assert r.returncode == 2 and "no quantity 'no_such_quantity'" in r.stderr


def as_written(value: np.ndarray, rule: str, decimals: int) -> str:
    """The components written as decimals with ``decimals`` digits (checked to ±½·10⁻ᵈ) or as exact formulas
    (``x + 0*pi``: checked to 1e-9 · max(1, |x|))."""
    if rule == "digits":
        return ", ".join(f"{x:.{decimals}f}" for x in value)
    return ", ".join(f"{float(x)!r} + 0*pi" for x in value)


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(st.data())
def test_a_value_inside_the_tolerance_passes_and_one_just_beyond_it_fails(files, answers, data):
    # the property that pins the tolerance: ⅓ of it inside passes, 3× beyond fails, under both rules, so a check
    # loosened (or tightened) by any factor of 3 or more is caught
    name = data.draw(st.sampled_from(sorted(COMMANDS)))
    quantity = data.draw(st.sampled_from(sorted(answers[name])))
    rule = data.draw(st.sampled_from(["digits", "exact"]))
    decimals = data.draw(st.integers(1, 6))
    value = np.ravel(np.asarray(answers[name][quantity], dtype=np.float64))
    if rule == "digits":
        value = np.round(value, decimals)  # written to d digits: within ½·10⁻ᵈ of the answer
        step = 10.0**-decimals  # ±½·10⁻ᵈ allowed: 1.5·10⁻ᵈ off the rounded value is ≥ 10⁻ᵈ off the answer
        inside, beyond = 0.0, 1.5 * step
    else:
        step = 1e-9 * np.maximum(1.0, np.abs(value))
        inside, beyond = step / 3, 3 * step
    k = data.draw(st.integers(0, len(value) - 1))
    sign = data.draw(st.sampled_from([-1.0, 1.0]))
    for offset, status in ((inside, 0), (beyond, 1)):
        shifted = value.copy()
        shifted[k] += sign * (offset if np.ndim(offset) == 0 else offset[k])
        r = run(*command(name, files), "--expect", f"{quantity}={as_written(shifted, rule, decimals)}")
        assert r.returncode == status, (rule, offset, r.stdout + r.stderr)
        assert f"{'PASS' if status == 0 else 'FAIL'} {quantity}:" in r.stdout


@pytest.mark.parametrize("expectation, status, rule", [
    ("result=cos(22.5deg) + sin(22.5deg) k", 1, "(exact)"),  # a formula is exact: τ = 0.45 is 0.0366 off
    ("result=cos(45deg/2) + sin(45deg/2) k", 1, "(exact)"),
    ("result=0.938, 0, 0, 0.346", 0, "(the digits written)"),  # the digits of literal numbers, each
    ("result=0.9382 + 0.3461k", 0, "(the digits written)"),
    ("result=0.94 + 0.34k", 1, "(the digits written)"),  # 0.3461 is not 0.34 ± 0.005
])
def test_the_digits_written_loosen_only_a_literal_number(expectation, status, rule):
    r = run("slerp", "1", "cos(45deg) + sin(45deg) k", "--tau", "0.45", "--expect", expectation)
    assert r.returncode == status, r.stdout + r.stderr
    assert rule in r.stdout


def test_per_vertex_expectations_are_checked_or_refused():
    r = run("mesh", "icosahedron", "--per-vertex", "--expect", "angle_defect=pi/3")
    assert r.returncode == 0 and "PASS angle_defect: expected pi/3 (at every vertex (12)" in r.stdout
    r = run("mesh", "icosahedron", "--per-vertex", "--expect", "angle_defect=1.04")  # 1.0472 ∉ 1.04 ± 0.005
    assert r.returncode == 1 and "12 of 12 fail" in r.stdout
    r = run("mesh", "icosahedron", "--per-vertex", "--expect", "K[3]=5")
    assert r.returncode == 1 and "FAIL K[3]: expected 5 (at vertex 3)" in r.stdout
    for bad in ("genus=7", "bogus=7", "angle_defect[99]=1", "angle_defect"):
        r = run("mesh", "icosahedron", "--per-vertex", "--expect", bad)
        assert r.returncode == 2 and r.stderr.startswith("fgraphics mesh: --expect"), (bad, r.stderr)
    r = run("mesh", "icosahedron", "--per-vertex", "--expect", "angle_defect=pi/3", "--json")
    assert r.returncode == 0 and json.loads(r.stdout)["checks"][0]["vertices"] == 12
