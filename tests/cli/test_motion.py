"""The rigid-motion commands (dualquat, screw, sclerp, qlb, dlb), run as a user runs them, and their answers'
algebra checked in-process by hypothesis."""


import numpy as np
import pytest
from cli_run import results, run
from hypothesis import given, settings
from hypothesis import strategies as st

pytest.importorskip("sympy")

from fgraphics import dualquat  # noqa: E402
from fgraphics.cli import motion as homework_motion  # noqa: E402

ROTATE_Z_90 = "cos(pi/4) + sin(pi/4) k"
MOTION = "cos(pi/4) + sin(pi/4) k + eps (0.5 i)"  # 90° about z, then t = 2 q p* = (√2/2, √2/2, 0)




@pytest.mark.notes("def-3.4.2", "thm-3.4.1")
def test_dualquat_algebra_exactly():
    # (1 + ε ½ i)(cos 45° + sin 45° k) = √2/2 (1 + k) + ε √2/4 (i − j): rotate about z, then translate by (1, 0, 0)
    r = results("dualquat", "mul", "1 + eps (0.5 i)", "--with", ROTATE_Z_90)
    assert r["result"]["exact"] == "(sqrt(2)/2, 0, 0, sqrt(2)/2, 0, sqrt(2)/4, -sqrt(2)/4, 0)"
    r = results("dualquat", "apply", MOTION, "--point", "1,0,0")
    assert r["point"]["exact"] == "(sqrt(2)/2, sqrt(2)/2 + 1, 0)"  # R x = (0, 1, 0), plus t
    r = results("dualquat", "conj", "1 + 2i + eps (3 + 4j)")
    assert r["quaternion_conjugate"]["value"] == [1, -2, 0, 0, 3, 0, -4, 0]
    assert r["dual_conjugate"]["value"] == [1, 2, 0, 0, -3, 0, -4, 0]
    assert r["composite_conjugate"]["value"] == [1, -2, 0, 0, -3, 0, 4, 0]
    assert results("dualquat", "norm", "2 + eps")["result"]["exact"] == "(2, 1)"  # |p| + ε p·q/|p|
    # q = ½ t p with t = (0, 0, 1): a quarter turn about z and a slide of 1 along it
    r = run("dualquat", "matrix", "cos(pi/4) + sin(pi/4) k + eps (cos(pi/4) k - sin(pi/4))/2", "--latex")
    assert r.returncode == 0 and r"\left[\begin{matrix}0 & -1 & 0 & 0\\1 & 0 & 0 & 0\\0 & 0 & 1 & 1\\0 & 0 & 0 & 1" \
        r"\end{matrix}\right]" in r.stdout


@pytest.mark.notes("thm-3.4.1", "thm-3.4.2")
def test_a_motion_written_three_ways_is_one_screw():
    matrix = "0,-1,0,1; 1,0,0,0; 0,0,1,2"  # 90° about z, then (1, 0, 2)
    by_axis = results("screw", "--axis", "0,0,1", "--angle", "90deg", "--translation", "1,0,2", "--point", "1,0,0")
    by_matrix = results("screw", "--matrix", matrix)
    sigma = results("dualquat", "from-matrix", "--matrix", matrix)["sigma"]["value"]
    from_rt = results("dualquat", "from-rt", "--rotation", ROTATE_Z_90, "--translation", "1,0,2")["sigma"]
    assert from_rt["exact"] == "(sqrt(2)/2, 0, 0, sqrt(2)/2, -sqrt(2)/2, sqrt(2)/4, -sqrt(2)/4, sqrt(2)/2)"
    assert np.allclose(sigma, from_rt["value"], atol=1e-15)
    text = " + ".join(f"({x!r})*{unit}" for x, unit in zip(sigma, ["1", "i", "j", "k", "eps", "eps*i", "eps*j",
                                                                   "eps*k"]))
    by_dualquat = results("screw", "--dualquat", text)
    for name in ("l_hat", "m", "theta", "d", "matrix"):
        assert np.allclose(by_axis[name]["value"], by_matrix[name]["value"], atol=1e-12), name
        assert np.allclose(by_axis[name]["value"], by_dualquat[name]["value"], atol=1e-12), name
    assert by_axis["point"]["value"] == pytest.approx([1, 1, 2], abs=1e-15)
    assert run("screw", "--axis", "0,0,1", "--angle", "1", "--matrix", matrix).returncode == 2  # two ways at once
    assert run("screw", "--dualquat", "2 + eps").returncode == 2  # not a unit dual quaternion
    assert run("dualquat", "matrix", "1 + eps (1)").returncode == 2  # p·q ≠ 0
    assert run("dualquat", "from-matrix", "--matrix", "2,0,0,0; 0,1,0,0; 0,0,1,0").returncode == 2  # not rigid


@pytest.mark.notes("sec-3.5.3-sclerp", "sec-3.5.3-dlb")
def test_sclerp_halves_the_screw_and_dlb_has_the_closed_form():
    whole = results("screw", "--dualquat", MOTION)
    half = results("sclerp", "1", MOTION, "--tau", "0.5")["result"]["value"]
    text = " + ".join(f"({x!r})*{unit}" for x, unit in zip(half, ["1", "i", "j", "k", "eps", "eps*i", "eps*j",
                                                                  "eps*k"]))
    halved = results("screw", "--dualquat", text)
    assert halved["theta"]["value"] == pytest.approx(whole["theta"]["value"] / 2, abs=1e-15)
    assert halved["d"]["value"] == pytest.approx(whole["d"]["value"] / 2, abs=1e-15)
    assert np.allclose(halved["l_hat"]["value"], whole["l_hat"]["value"]) and np.allclose(
        halved["m"]["value"], whole["m"]["value"])  # the same screw axis
    # DLB(¼; 1, k + ε ½ i) = (¾ + ¼ k + ε ⅛ i)/√(5/8): cos θ = 0.8, sin θ = 0.6, t = (0.3, 0.1, 0)
    T = np.reshape(results("dlb", "1", "k + eps (0.5 i)", "--tau", "0.25")["matrix"]["value"], (4, 4))
    assert np.allclose(T[:3], [[0.8, -0.6, 0, 0.3], [0.6, 0.8, 0, 0.1], [0, 0, 1, 0]], atol=1e-15)
    n_way = results("dlb", "1", "k + eps (0.5 i)", "--weights", "0.75,0.25")["result"]["value"]
    assert np.allclose(n_way, dualquat.normalize(np.r_[0.75, 0, 0, 0.25, 0, 0.125, 0, 0]), atol=1e-15)


@pytest.mark.notes("sec-3.5.2-qlb", "sec-3.5.2-slerp")
def test_qlb_and_slerp():
    r = results("qlb", "1", "i", "j", "--weights", "0.5,0.25,0.25")["result"]["value"]
    assert r == pytest.approx(np.r_[2, 1, 1, 0] / np.sqrt(6), abs=1e-15)
    two = results("qlb", "1", "k", "--tau", "0.5")["result"]["value"]
    assert two == pytest.approx(results("slerp", "1", "k", "--tau", "0.5")["result"]["value"], abs=1e-15)
    # slerp from 1 to −(cos 60° + sin 60° k) (a key that starts with "-" is a value, not an option): the shorter
    # arc flips the key and stops at cos 30° + sin 30° k; --no-shortest goes the long way, to cos 60° − sin 60° k
    key = "-cos(pi/3) - sin(pi/3) k"
    short = results("slerp", "1", key, "--tau", "0.5")["result"]["value"]
    long = results("slerp", "1", key, "--tau", "0.5", "--no-shortest")["result"]["value"]
    assert short == pytest.approx([np.cos(np.pi / 6), 0, 0, 0.5], abs=1e-15)
    assert long == pytest.approx([0.5, 0, 0, -np.sin(np.pi / 3)], abs=1e-15)
    for bad in (["qlb", "1", "i", "j", "--tau", "0.5"], ["qlb", "1", "i", "--weights", "0.5,0.6"],
                ["qlb", "1", "i", "--weights", "0.5,0.5", "--pivot", "first"], ["dlb", "1", "k"]):
        r = run(*bad)
        assert r.returncode == 2 and r.stderr.startswith("fgraphics "), bad


small = st.integers(-4, 4)


@settings(max_examples=30, deadline=None)
@given(st.lists(small, min_size=8, max_size=8).filter(lambda c: any(c[:4])))
def test_the_exact_inverse_is_the_inverse(c):
    """σ σ⁻¹ = 1 exactly for every dual quaternion with p ≠ 0 (the exact answer is also checked against the
    float64 reference inside ``dualquat_answer``)."""
    units = ["1", "i", "j", "k"]
    text = " + ".join(f"({x})*{u}" for x, u in zip(c[:4], units)) + " + eps*(" + " + ".join(
        f"({x})*{u}" for x, u in zip(c[4:], units)) + ")"
    inverse = homework_motion.dualquat_answer("inv", text)[0]["result"]["exact"]
    coefficients = [x.strip() for x in inverse.strip("()").split(",")]
    text_inverse = " + ".join(f"({x})*{u}" for x, u in zip(coefficients[:4], units)) + " + eps*(" + " + ".join(
        f"({x})*{u}" for x, u in zip(coefficients[4:], units)) + ")"
    product = homework_motion.dualquat_answer("mul", text, other=text_inverse)[0]["result"]
    assert product["exact"] == "(1, 0, 0, 0, 0, 0, 0, 0)"


decimal = st.integers(-2000, 2000).map(lambda n: n / 1000)  # short decimals keep sympy's exact rationals small


@settings(max_examples=15, deadline=None)
@given(decimal.map(lambda x: 1.5 * x), st.lists(decimal, min_size=3, max_size=3),
       st.integers(0, 8).map(lambda n: n / 8))
def test_apply_moves_points_like_the_matrix(angle, t, tau):
    """The exact ``apply`` of a unit σ from ``from-rt`` equals R x + t of the reference matrix, and the sclerp of
    the motion at τ has the angle τθ."""
    sigma = homework_motion.dualquat_answer("from-rt", rotation=f"cos({angle!r}) + sin({angle!r}) j",
                                            translation=",".join(map(repr, t)))[0]["sigma"]["value"]
    T = dualquat.matrix_from_dualquat(np.array(sigma))
    units = ["1", "i", "j", "k", "eps", "eps*i", "eps*j", "eps*k"]
    text = " + ".join(f"({x!r})*{u}" for x, u in zip(sigma, units))
    moved = homework_motion.dualquat_answer("apply", text, point="1,2,3")[0]["point"]["value"]
    assert np.allclose(moved, T[:3, :3] @ [1, 2, 3] + T[:3, 3], atol=1e-12)
    blended = homework_motion.sclerp_answer("1", text, repr(tau))[0]["result"]["value"]
    theta = 2 * np.arccos(min(abs(np.cos(angle)), 1.0))  # the rotation angle in [0, π] (the shorter arc)
    assert 2 * np.arccos(min(abs(blended[0]), 1.0)) == pytest.approx(tau * theta, abs=1e-6)


@pytest.mark.notes("thm-3.4.2", "thm-3.4.3", "def-3.3.1", "def-3.4.2")
@pytest.mark.parametrize("command", [
    ("screw", "--axis", "0,0,1", "--angle", "90deg", "--translation", "1,0,2", "--point", "1,0,0"),
    ("screw", "--axis", "1,1,0", "--angle", "2pi/3", "--translation", "0,-1,1"),
    ("screw", "--matrix", "0,-1,0,1; 1,0,0,0; 0,0,1,2"),
    ("screw", "--dualquat", MOTION),
    ("screw", "--axis", "1,0,0", "--angle", "0", "--translation", "0,3,4"),  # θ = 0: a pure translation, no pitch
    ("dualquat", "screw", MOTION),
    ("dualquat", "apply", MOTION, "--point", "1,2,3"),
    ("dualquat", "inv", "1 + 2i + eps (3 - j)"),
    ("quat", "pow", ROTATE_Z_90, "--rho", "1/3"),
    ("quat", "axis-angle", "cos(pi/8) + sin(pi/8) j"),
    ("quat", "matrix", ROTATE_Z_90),
    ("quat", "log", "1 + 2i - 3j + k"),
])
def test_the_float64_answer_is_the_exact_answer_s_value(command):
    # what an exact command prints past its budget (or with --numeric): the same quantities and values (the
    # exact run reports the float64 reference's values too, after checking that they agree with the exact forms)
    exact, numeric = results(*command), results(*command, "--numeric")
    assert exact.keys() == numeric.keys()
    for name, entry in exact.items():
        assert numeric[name]["exact"] in ("—", "undefined"), name  # no exact form was made
        if entry["value"] is None:
            assert numeric[name]["value"] is None and numeric[name]["exact"] == "undefined", name
        else:
            assert np.allclose(numeric[name]["value"], entry["value"], rtol=1e-14, atol=1e-14), name


def test_a_screw_whose_exact_forms_outrun_the_budget_answers_in_float64():
    # 105° about (1, −3, 2): cos and sin of 7π/24 are nested radicals, and sympy simplifies them for 10–20 s;
    # the command answered "no answer within the budget" before the float64 fallback
    args = ("screw", "--axis", "1,-3,2", "--angle", "105deg", "--translation", "1,1,3", "--budget", "0.5")
    r = run(*args)
    assert r.returncode == 0 and "float64 answers" in r.stdout, r.stdout + r.stderr
    got = results(*args)
    assert got["theta"]["value"] == pytest.approx(np.radians(105), rel=1e-15)
    l_hat = np.array([1, -3, 2]) / np.sqrt(14)
    assert np.allclose(got["l_hat"]["value"], l_hat, atol=1e-15)
    assert got["d"]["value"] == pytest.approx(np.dot([1, 1, 3], l_hat), rel=1e-14)


@settings(max_examples=5, deadline=None)  # sympy's simplification costs 1–2 s an example
@given(st.lists(st.integers(-3, 3), min_size=3, max_size=3).filter(any), st.integers(1, 23),
       st.lists(st.integers(-3, 3), min_size=3, max_size=3))
def test_exact_screws_agree_with_the_reference(axis, k, t):
    """Exact screws of "k·15° about an integer axis, then an integer t" (θ = π included): the answer is checked
    against the float64 reference inside ``screw_answer``; θ ∈ (0, π] is the shorter way round, d = t·l̂ and the
    screw rebuilds the matrix (Theorem 3.4.2)."""
    r, _ = homework_motion.screw_answer(",".join(map(str, axis)), f"{15 * k}deg", ",".join(map(str, t)))
    theta = r["theta"]["value"]
    assert 0 < theta <= np.pi + 1e-15 and theta == pytest.approx(np.radians(min(15 * k, 360 - 15 * k)))
    assert r["d"]["value"] == pytest.approx(np.dot(t, r["l_hat"]["value"]), abs=1e-12)
    sigma = dualquat.dualquat_from_screw(*(np.array(r[name]["value"]) for name in ("l_hat", "m", "theta", "d")))
    assert np.allclose(dualquat.matrix_from_dualquat(sigma), np.reshape(r["matrix"]["value"], (4, 4)), atol=1e-12)
