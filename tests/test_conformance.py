"""The conformance runner: statuses, isolation of fragile oracles, subjects and the JSON contract."""

import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from subjects import aborting_oracle, raising_oracle, right_curvature, wrong_curvature

from fgraphics import conformance, registry
from fgraphics.registry import Derivation, Oracle, Tolerance

TESTS = Path(__file__).parent
CURVATURE = registry.get("sec-1.1.3-curvature")
JSON_KEYS = ["id", "notes", "title", "against", "status", "cases", "max_error", "tolerance", "seconds", "detail"]


def _with_oracles(d: Derivation, *oracles: Oracle) -> Derivation:
    return Derivation(d.id, d.notes, d.title, d.status, reference=d.reference, cases=d.cases,
                      tolerance=d.tolerance, oracles=oracles)


def test_an_aborting_oracle_is_an_error_and_the_run_goes_on():
    tol = Tolerance(1e-12, "test")
    fragile = _with_oracles(CURVATURE, Oracle("aborts", aborting_oracle, tol, isolate=True))
    results = conformance.run([fragile, registry.get("def-1.1.2")], n_cases=1, against=["aborts", "sympy"])
    by = {(r.id, r.against): r for r in results}
    aborted = by[("sec-1.1.3-curvature", "aborts")]
    assert aborted.status == "error" and "SIGABRT" in aborted.detail
    assert by[("def-1.1.2", "sympy")].status == "pass"


def test_a_raising_oracle_is_an_error():
    d = _with_oracles(CURVATURE, Oracle("raises", raising_oracle, Tolerance(1e-12, "test")))
    (r,) = conformance.run_derivation(d, n_cases=1)
    assert r.status == "error" and "this oracle is broken" in r.detail


def test_a_missing_oracle_is_skipped_never_passed():
    d = _with_oracles(CURVATURE, Oracle("nowhere", raising_oracle, Tolerance(1e-12, "test"),
                                        requires=("a_module_that_is_not_installed",)))
    (r,) = conformance.run_derivation(d, n_cases=1)
    assert r.status == "skipped" and "a_module_that_is_not_installed" in r.detail


def test_a_fast_path_that_ran_the_reference_is_skipped_never_passed(monkeypatch):
    # without pynanoflann the fast ICP warns and runs the reference: comparing that with the reference is no
    # evidence about the fast path
    monkeypatch.setitem(sys.modules, "pynanoflann", None)
    (r,) = conformance.run_derivation(registry.get("sec-2.2.1-icp"), against=["fgraphics.fast"], n_cases=1)
    assert r.status == "skipped" and "pynanoflann" in r.detail


def test_a_wrong_subject_fails_with_its_smallest_failing_case():
    (r,) = conformance.run_derivation(CURVATURE, n_cases=5, subject=wrong_curvature)
    assert r.status == "fail" and r.counterexample is not None
    # the smallest failing input by size and magnitude, among the failures
    assert "expected" in r.detail and r.counterexample["input"].startswith("gamma_prime=")
    assert r.max_error > CURVATURE.tolerance.value


def test_a_right_subject_passes_including_the_edge_cases():
    (r,) = conformance.run_derivation(CURVATURE, n_cases=5, subject=right_curvature)
    assert r.status == "pass", r.detail


def test_load_subject_errors():
    with pytest.raises(ValueError, match="expected package.module:function"):
        conformance.load_subject("nocolon")
    with pytest.raises(ValueError, match="cannot import"):
        conformance.load_subject("no_such_module_xyz:f")
    with pytest.raises(ValueError, match="has no attribute"):
        conformance.load_subject("subjects:nothing_here")


def _cli(*args, env_path=True):
    env = {"PYTHONPATH": str(TESTS), "PATH": "/usr/bin:/bin"}
    return subprocess.run([sys.executable, "-m", "fgraphics", *args], capture_output=True, text=True,
                          env=env if env_path else None, timeout=300)


def test_cli_subject_failure_exits_one_and_prints_the_case():
    p = _cli("conformance", "--id", "sec-1.1.3-curvature", "--subject", "subjects:wrong_curvature", "--cases", "3")
    assert p.returncode == 1, p.stderr
    assert "smallest failing case" in p.stdout and "expected" in p.stdout


def test_cli_json_contract(tmp_path):
    out = tmp_path / "c.json"
    md = tmp_path / "c.md"
    p = _cli("conformance", "--id", "def-1.1.3", "--cases", "2", "--json", str(out), "--markdown", str(md))
    assert p.returncode == 0, p.stdout + p.stderr
    data = json.loads(out.read_text())
    assert {"version", "results"} <= set(data)  # the contract's keys; new keys may follow
    rows = data["results"]
    assert {r["against"] for r in rows} >= {"sympy"}
    for r in rows:
        assert list(r)[: len(JSON_KEYS)] == JSON_KEYS
        assert r["status"] in ("pass", "fail", "skipped", "error")
        assert r["kind"] in ("oracle", "in-house", "fast", "subject", "mutant")
    assert data["summary"]["oracle"]["pass"] >= 1
    assert "| `def-1.1.3` |" in md.read_text()


def test_cli_bad_usage_exits_two():
    assert _cli("conformance", "--id", "def-9.9.9").returncode == 2
    assert _cli("conformance", "--subject", "subjects:right_curvature").returncode == 2


def _one_answer_item(equivalent=None):
    """An item whose cases' answers differ by less than the tolerance: the neighbour mutant survives."""
    from fgraphics.registry import Case

    return Derivation("sec-9.9-test-item", "§9.9", "test", "implemented",
                      reference=lambda x: np.float64(1.0 + 1e-13 * x),
                      cases=lambda n=0, seed=0: [Case(f"x = {x}", {"x": x}) for x in (1.0, 2.0, 3.0)],
                      tolerance=Tolerance(1e-12, "test"),
                      oracles=(Oracle("one", lambda c: 1.0, Tolerance(1e-12, "t")),),
                      equivalent_mutants=equivalent or {})


def test_a_surviving_mutant_fails_the_run_unless_declared_equivalent():
    rows = {r.against: r for r in conformance.run_derivation(_one_answer_item(), against=["mutant"], mutants=True)}
    assert rows["mutant:neighbour"].status == "fail" and "SURVIVED" in rows["mutant:neighbour"].detail
    assert rows["mutant:sign"].status == "pass" and rows["mutant:scaled"].status == "pass"
    declared = {r.against: r for r in conformance.run_derivation(
        _one_answer_item({"neighbour": "the answers differ by 1e-13"}), against=["mutant"], mutants=True)}
    assert declared["mutant:neighbour"].status == "pass" and "equivalent" in declared["mutant:neighbour"].detail
    stale = {r.against: r for r in conformance.run_derivation(
        _one_answer_item({"sign": "wrongly declared"}), against=["mutant"], mutants=True)}
    assert stale["mutant:sign"].status == "fail" and "remove the declaration" in stale["mutant:sign"].detail


def test_the_error_measure_scales_with_the_quantity():
    from fgraphics.conformance.compare import scaled_error

    assert scaled_error(np.array(1e-16), np.array(1e-19)) > 100  # 1000× a photon energy is not close
    assert scaled_error(np.array([1.0, 1e-17]), np.array([1.0, 0.0])) < 1e-13  # rounding beside a unit output
    assert scaled_error(np.array(3.0), np.array(2.0), "absolute") == 1.0
    assert scaled_error(np.array(1e-13), np.array(0.0), scale=1e-3) == 1e-10
    assert scaled_error(np.ones(2), np.ones(3)) == np.inf


def test_the_welch_measure_judges_images_pixel_by_pixel():
    # the measure of Monte Carlo images (Tolerance(measure="welch")): the fraction of pixels whose per-pixel Welch
    # test fails. Two independent estimates of one image pass; 5% brighter fails everywhere, one pixel 20% off
    # fails that pixel; a closed form (spp 0, variance 0) is judged by the normal; shapes that differ are inf
    from fgraphics.conformance.compare import scaled_error
    from fgraphics.rendering.integrators import Image

    rng = np.random.default_rng(0)
    truth = rng.uniform(0.2, 1.0, (6, 6, 3))
    spp, sigma = 256, 0.05  # per-sample σ: the mean's σ is 0.003, a 5% change of a value ≥ 0.2 is ≥ 2.3σ of the difference

    def estimate(mean):
        samples = mean[..., None] + sigma * rng.standard_normal((6, 6, 3, spp))
        return Image(samples.mean(-1), samples.var(-1, ddof=1) / spp, spp)

    assert scaled_error(estimate(truth), estimate(truth), "welch") == 0.0
    assert scaled_error(estimate(1.05 * truth), estimate(truth), "welch") > 0.9
    one_off = truth.copy()
    one_off[2, 3] *= 1.2
    assert scaled_error(estimate(one_off), estimate(truth), "welch") == pytest.approx(1 / 36)
    exact = Image(truth, np.zeros_like(truth), 0)
    assert scaled_error(estimate(truth), exact, "welch") == 0.0
    assert scaled_error(estimate(1.05 * truth), exact, "welch") > 0.9
    assert scaled_error(estimate(truth), Image(truth[:5], np.zeros((5, 6, 3)), 0), "welch") == np.inf
    with pytest.raises(ValueError, match="welch"):
        Tolerance(0.01, "a typo", measure="welsh")


def test_worker_processes_give_the_rows_of_a_run_in_this_process():
    # `--jobs`: the items run in spawned workers and come back in the registry's order, row for row the same
    items = conformance.select(registry.derivations(), ["def-3.2.1", "def-3.2.2", "def-1.1.1"])
    def rows(results):
        return [(r.id, r.against, r.kind, r.status, r.cases, r.max_error) for r in results]

    here = conformance.run(items, n_cases=2, mutants=True)
    assert len({r.id for r in here}) == 3
    assert rows(conformance.run(items, n_cases=2, mutants=True, jobs=2)) == rows(here)
    for jobs in (-1, 1.5, True):
        with pytest.raises(ValueError, match="jobs"):
            conformance.run(items, jobs=jobs)


@pytest.mark.notes("thm-2.2.1")
def test_a_problem_with_many_answers_is_judged_by_its_defining_property():
    # collinear, coincident and two points: the rotation is not unique, the reference refuses, and a subject's
    # answer is judged by E(T) at its minimum (0 here: exact rigid copies) — with or without --strict
    from fgraphics import icp
    from gallery import horn_by_svd_right

    d = registry.get("thm-2.2.1")
    for strict in (False, True):
        (r,) = conformance.run_derivation(d, n_cases=2, seed=0, subject=horn_by_svd_right, strict=strict)
        assert r.status == "pass" and "3 case(s) with many right answers" in r.detail, r.detail

    def identity_where_degenerate(p, q, w=None):  # right wherever the answer is unique
        try:
            T = icp.horn(p, q, w)
            return T.R, T.t
        except ValueError:
            return np.eye(3), np.mean(q, 0) - np.mean(p, 0)

    def improper_on_a_line(p, q, w=None):  # R H with H a mirror containing the line: it fits, but det = −1
        R, t = horn_by_svd_right(p, q, w)
        spread = np.asarray(p) - np.mean(p, 0)
        if np.linalg.matrix_rank(spread) == 1:
            n = np.cross(spread[np.argmax(np.linalg.norm(spread, axis=1))], [0.3, 0.1, 1.0])
            n /= np.linalg.norm(n)
            R = R @ (np.eye(3) - 2 * np.outer(n, n))
        return R, t

    for wrong in (identity_where_degenerate, improper_on_a_line):  # wrong on the line and on the two points
        (r,) = conformance.run_derivation(d, n_cases=2, seed=0, subject=wrong, strict=False)
        assert r.status == "fail" and r.detail.startswith("2 of"), (wrong.__name__, r.detail)
        assert r.counterexample["case"] == "two points" and "defining property" in r.counterexample["why"]


def test_the_signature_shows_an_example_whose_answer_is_not_empty():
    # --signature prints the call and an example; for a set (the non-manifold edges) the first mesh's answer is
    # empty, which shows nothing of the answer's form: the first case with a non-empty answer is shown
    from fgraphics.conformance import subject

    text = subject.signature(registry.get("def-2.1.3"))
    assert "def non_manifold_edges(F)" in text and "example (torus with a fin" in text, text
    assert "answer: [[0, 6]]" in text and "--subject mymodule:non_manifold_edges" in text
    assert "example (" in subject.signature(registry.get("sec-1.1.3-curvature"))


def test_a_failure_reads_alike_for_sparse_and_dense_answers_and_quiet_still_prints_it(tmp_path, monkeypatch):
    from cli_run import run

    # a sign-flipped cotangent Laplacian: its sparse answer is printed as a dense array, like the expected one,
    # with the largest differences and their indices
    (tmp_path / "flipped.py").write_text("from fgraphics.mesh import laplacian\n\ndef cot(V, F):\n"
                                         "    return -laplacian.cotangent_laplacian(V, F)\n", encoding="utf-8")
    monkeypatch.chdir(tmp_path)
    monkeypatch.syspath_prepend(str(tmp_path))
    r = run("conformance", "--id", "sec-1.6.1-cotangent-laplacian", "--subject", "flipped:cot", "--quiet")
    assert r.returncode == 1
    assert "FAIL flipped:cot fails sec-1.6.1-cotangent-laplacian" in r.stdout
    assert "Compressed Sparse" not in r.stdout and "largest differences: [" in r.stdout


def test_the_signature_says_how_a_callable_argument_is_called():
    text = conformance.signature(registry.get("sec-4.2.1-uniform-estimator"))
    assert "brdf: called as brdf(…) — f_r(ω_i) for local incident directions ``(N, 3)``" in text
    assert "visible: called as visible(…)" in conformance.signature(registry.get("def-4.2.3"))


def test_largest_differences_name_the_entries():
    from fgraphics.conformance.compare import largest_differences

    assert largest_differences([[1.0, 2], [3, 4]], [[1.0, 2], [3, 5]], count=2) == "[1, 1]: expected 5, got 4"
    assert largest_differences(1.0, 2.0) == "" and largest_differences([1.0, 2], [1.0, 2, 3]) == ""


def test_an_id_is_exact_and_a_glob_selects_several():
    items = registry.derivations()
    assert [d.id for d in conformance.select(items, ["sec-1.1.3-frenet-serret"])] == ["sec-1.1.3-frenet-serret"]
    several = [d.id for d in conformance.select(items, ["sec-1.1.3*"])]
    assert "sec-1.1.3-frenet-serret-matrix" in several and len(several) == 4
    with pytest.raises(ValueError, match=r"no registered item is 'sec-1.1.3'; for the 4 items it begins, write "
                                         r"--id 'sec-1.1.3\*'"):
        conformance.select(items, ["sec-1.1.3"])
    with pytest.raises(ValueError, match="did you mean def-1.1.8"):
        conformance.select(items, ["def-1.1.88"])


@pytest.mark.parametrize("item, right", [("sec-1.1.3-frenet-serret", "fgraphics.curves:frenet_frame"),
                                         ("sec-1.1.3-curvature", "fgraphics.curves:curvature")])
def test_the_command_the_signature_prints_passes_for_a_right_implementation(item, right):
    from cli_run import run

    printed = conformance.signature(registry.get(item)).splitlines()[-1].split()
    assert printed[:4] == ["fgraphics", "conformance", "--id", item] and printed[4] == "--subject"
    r = run(*printed[1:5], right, "--cases", "3", "--quiet")  # the printed command, with a right subject
    assert r.returncode == 0, r.stdout + r.stderr
