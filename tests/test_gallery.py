"""The gallery of student implementations (tests/gallery.py) through the conformance runner, as
``fgraphics conformance --subject`` calls them: every right one passes, every wrong one fails."""

import subprocess
import sys
from pathlib import Path

import gallery
import gallery_regimes
import pytest

from fgraphics import conformance, registry

TESTS = Path(__file__).parent


@pytest.mark.parametrize("item, function, right", gallery.GALLERY,
                         ids=[f"{i}-{f.__name__}" for i, f, _ in gallery.GALLERY])
def test_a_student_implementation_is_judged_right_or_wrong(item, function, right):
    (r,) = conformance.run_derivation(registry.get(item), n_cases=5, seed=3, subject=function,
                                      subject_name=function.__name__)
    assert r.kind == "subject"
    if right:
        assert r.status == "pass", r.detail
    else:
        assert r.status == "fail", f"{function.__name__} ({function.__doc__.strip()}) was not caught: {r.detail}"


@pytest.mark.parametrize("item, function, right, regime", gallery_regimes.REGIME_GALLERY,
                         ids=[f"{i}-{f.__name__}" for i, f, _, _ in gallery_regimes.REGIME_GALLERY])
def test_a_mistake_in_one_regime_is_caught_there(item, function, right, regime):
    d = registry.get(item)
    (r,) = conformance.run_derivation(d, n_cases=5, seed=3, subject=function, subject_name=function.__name__)
    if right:
        assert r.status == "pass", r.detail
        return
    assert r.status == "fail", f"{function.__name__} ({function.__doc__.strip()}) was not caught: {r.detail}"
    if regime is not None:  # the item declares the regime(s), and the smallest failing case lies in one
        names = (regime,) if isinstance(regime, str) else regime
        declared = [g for g in d.regimes if g.name in names]
        assert len(declared) == len(names), (names, [g.name for g in d.regimes])
        case = next(c for c in d.cases(5, 3) if c.name == r.counterexample["case"])
        assert any(g.holds(case) for g in declared), (names, case.name)


def test_every_chapter_has_a_right_and_three_wrong_implementations():
    by_chapter = {}
    for item, _, right in gallery.GALLERY:
        chapter = item.split("-")[1][0]
        by_chapter.setdefault(chapter, [0, 0])[0 if right else 1] += 1
    assert set(by_chapter) == {"1", "2", "3", "4"}
    assert all(r >= 1 and w >= 3 for r, w in by_chapter.values()), by_chapter


def test_a_scalar_function_is_called_point_by_point_and_the_report_says_so():
    (r,) = conformance.run_derivation(registry.get("sec-1.1.3-curvature"), n_cases=2, seed=0,
                                      subject=gallery.curvature_right)
    assert r.status == "pass" and "element by element" in r.detail


def test_positional_parameters_with_other_names_are_accepted():
    def curvature(d1, d2):  # the notes' symbols, not the reference's parameter names
        return gallery.curvature_right(d1, d2)

    (r,) = conformance.run_derivation(registry.get("sec-1.1.3-curvature"), n_cases=2, seed=0, subject=curvature)
    assert r.status == "pass", r.detail


def test_unreadable_answers_are_failing_cases_not_crashes():
    import scipy.sparse

    d = registry.get("def-3.3.1")
    for answer in ("a string", {"q0": 1.0}, object(), [1.0, 2.0], scipy.sparse.eye(4)):
        (r,) = conformance.run_derivation(d, n_cases=1, seed=0, subject=lambda p, q, a=answer: a)
        assert r.status == "fail" and r.counterexample, (answer, r.detail)


def test_answers_on_undefined_cases_are_counted_apart_unless_strict():
    def curvature(gamma_prime, gamma_second):  # answers 0 at the zero-speed cusp instead of refusing
        import numpy as np

        d1, d2 = np.asarray(gamma_prime), np.asarray(gamma_second)
        speed = np.linalg.norm(d1, axis=-1)
        c = np.linalg.norm(np.cross(d1, d2), axis=-1) if d1.shape[-1] == 3 else np.abs(np.cross(d1, d2))
        return np.where(speed > 0, c / np.where(speed > 0, speed, 1) ** 3, 0.0)

    d = registry.get("sec-1.1.3-curvature")
    (lenient,) = conformance.run_derivation(d, n_cases=2, seed=0, subject=curvature)
    (strict,) = conformance.run_derivation(d, n_cases=2, seed=0, subject=curvature, strict=True)
    assert lenient.status == "pass" and lenient.undefined_answered >= 1 and "reference refuses" in lenient.detail
    assert strict.status == "fail"


def test_the_command_imports_a_module_from_the_current_folder(tmp_path):
    (tmp_path / "mymodule.py").write_text(
        "import numpy as np\n"
        "def curvature(d1, d2):\n"
        "    return np.linalg.norm(np.cross(d1, d2), axis=-1) / np.linalg.norm(d1, axis=-1) ** 2\n")
    p = subprocess.run([sys.executable, "-m", "fgraphics", "conformance", "--id", "sec-1.1.3-curvature",
                        "--subject", "mymodule:curvature", "--cases", "2"], capture_output=True, text=True,
                       cwd=tmp_path, timeout=300)
    assert p.returncode == 1, p.stdout + p.stderr
    assert "smallest failing case" in p.stdout and "tolerance:" in p.stdout
    assert p.stdout.count("input:") == 1  # the failing case is shown once
    assert "Traceback" not in p.stdout + p.stderr
