"""The homework commands, run as a user types them (``cli_run.run``: the command line, in-process), with their
table, JSON and exit status."""

import json

import numpy as np
import pytest
from cli_run import run

pytest.importorskip("sympy")



@pytest.mark.notes("def-1.1.6", "def-1.1.8")
def test_curve_exact_answers_and_checks():
    r = run("curve", "(2*cos(t), 2*sin(t), t)", "--at", "pi/3", "--expect", "kappa=2/5", "--expect", "tau=0.2")
    assert r.returncode == 0, r.stderr
    assert "PASS kappa: expected 2/5, got 0.4" in r.stdout and "PASS tau: expected 0.2, got 0.2" in r.stdout
    data = json.loads(run("curve", "(cos(t), sin(t), t)", "--at", "0.5", "--json").stdout)
    assert data["results"]["kappa"]["exact"] == "1/2" and data["results"]["tau"]["value"] == 0.5
    r = run("curve", "(t, t**2)", "--at", "0", "--expect", "kappa_s=3")  # κ_s = 2 at the vertex of y = x²
    assert r.returncode == 1 and "FAIL kappa_s: expected 3, got 2, difference 1" in r.stdout


@pytest.mark.notes("def-1.4.3")
def test_surface_and_its_undefined_points():
    data = json.loads(run("surface", "(u, v, u*v)", "--at", "0,0", "--json").stdout)
    assert data["results"]["K"]["exact"] == "-1" and data["results"]["H"]["value"] == 0.0
    r = run("surface", "(sin(u)*cos(v), sin(u)*sin(v), cos(u))", "--at", "0,0", "--expect", "K=1")
    assert r.returncode == 1 and "singular" in r.stdout  # the pole: K is undefined there, the check fails


@pytest.mark.notes("def-3.3.1")
def test_quaternion_commands():
    data = json.loads(run("quat", "rotate", "cos(pi/4) + sin(pi/4) k", "--vector", "1,0,0", "--json").stdout)
    assert data["results"]["result"]["exact"] == "(0, 1, 0)"
    data = json.loads(run("quat", "mul", "1 + 2i - 3j + k", "--with", "i", "--json").stdout)
    assert data["results"]["result"]["value"] == [-2.0, 1.0, 1.0, 3.0]  # (1 + 2i − 3j + k) i = −2 + i + j + 3k
    assert run("quat", "norm", "1 + i + j + k", "--expect", "result=2").returncode == 0
    assert run("quat", "rotate", "1 + i", "--vector", "1,0,0").returncode == 2  # not a unit quaternion


def test_hostile_input_is_a_usage_error():
    for args in (["curve", "(__import__('os').system('echo hacked'), t)", "--at", "0"],
                 ["quat", "norm", "().__class__"], ["surface", "(u, v, u**u)", "--at", "0,0"]):
        r = run(*args)
        assert r.returncode == 2 and "hacked" not in r.stdout
        assert r.stderr.startswith("fgraphics ")


@pytest.mark.notes("thm-3.4.2")
def test_screw_and_slerp():
    # 90° about z, then (1, 0, 2): screw axis z, slide d = t·l̂ = 2, moment m = ½(t × l̂ − l̂ × (l̂ × t) cot 45°)
    data = json.loads(run("screw", "--axis", "0,0,1", "--angle", "90deg", "--translation", "1,0,2", "--json").stdout)
    r = data["results"]
    assert r["d"]["value"] == pytest.approx(2) and r["theta"]["value"] == pytest.approx(1.5707963267948966)
    assert r["m"]["value"] == pytest.approx([0.5, -0.5, 0], abs=1e-12)
    data = json.loads(run("slerp", "1", "cos(pi/4) + sin(pi/4) k", "--tau", "0.5", "--json").stdout)
    assert data["results"]["result"]["value"] == pytest.approx([np.cos(np.pi / 8), 0, 0, np.sin(np.pi / 8)])


@pytest.mark.notes("def-2.1.3", "sec-2.2.1-icp")
def test_mesh_and_icp_on_files(tmp_path):
    pytest.importorskip("trimesh")
    from fgraphics.mesh import generate, io
    from fgraphics.registry.cases.icp import random_motion

    r = run("mesh", "torus:2,1,24,12", "--expect", "euler_characteristic=0", "--expect", "genus=1")
    assert r.returncode == 0 and "PASS genus: expected 1, got 1" in r.stdout
    V, F = generate.bumpy_torus()
    T = random_motion(np.random.default_rng(0), np.radians(3), 0.1)
    io.save_mesh(tmp_path / "source.ply", V, F)
    io.save_mesh(tmp_path / "target.ply", T(V), F)
    data = json.loads(run("icp", str(tmp_path / "source.ply"), str(tmp_path / "target.ply"), "--weights", "uniform",
                          "--json").stdout)
    assert np.allclose(np.reshape(data["results"]["R"]["value"], (3, 3)), T.R, atol=1e-9)
    assert run("mesh", str(tmp_path / "missing.obj")).returncode == 2


@pytest.mark.notes("def-2.1.1")
def test_implicit_surface_and_curve():
    data = json.loads(run("implicit", "x**2 + y**2 + z**2 - 4", "--at", "0,0,2", "--json").stdout)["results"]
    assert (data["K"]["exact"], data["H"]["exact"], data["side"]["exact"]) == ("1/4", "-1/2", "on")
    # the ellipse x²/4 + y² = 1 at the end of its major axis: κ = a/b² = 2
    r = run("implicit", "x**2/4 + y**2 - 1", "--at", "2,0", "--expect", "kappa=2")
    assert r.returncode == 0 and "PASS kappa: expected 2, got 2" in r.stdout
    assert "singular" in run("implicit", "x**2 + y**2", "--at", "0,0").stdout
    assert json.loads(run("implicit", "x + y", "--at=-1,-1", "--json").stdout)["results"]["side"]["exact"] == "inside"


@pytest.mark.notes("def-1.1.6", "def-1.4.3")
def test_a_formula_answer_is_checked_against_a_formula():
    """Without --at the answers are formulas; --expect compares an expected formula with them at sample points,
    whatever form each is written in."""
    r = run("surface", "(u, v, u*v)", "--expect", "K=-1/(1+u**2+v**2)**2")
    assert r.returncode == 0 and "PASS K" in r.stdout and "at (u = 0.3, v = 0.7)" in r.stdout
    r = run("curve", "(t, t**2)", "--expect", "kappa_s=2/(1+4t**2)")  # the power 3/2 forgotten
    assert r.returncode == 1 and "FAIL kappa_s: expected 2/(1+4t**2), got 2/(4*t**2 + 1)**(3/2)" in r.stdout
