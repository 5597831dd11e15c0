"""Mutants of the reference's source (fgraphics.conformance.source_mutants): the operators on small functions,
the time limit, the equivalence patterns; a sample of every item's mutants, each killed, declared equivalent or
already recorded as a survivor in docs/conformance.json (a new survivor fails: the cases lost a regime)."""

import inspect
import json
import time
from pathlib import Path

import numpy as np
import pytest

from fgraphics import conformance, registry
from fgraphics.conformance import runner, source_mutants

ROOT = Path(__file__).parents[1]


def formula(a, b):
    """A small function with one site of each kind."""
    if a > b:
        return np.arctan2(a * b, b) + 2.0
    return -(a - b) / 3.0


def test_every_kind_of_change_is_made_once_per_site():
    keys = {m.key for m in source_mutants.mutants_of(formula)}
    name = f"{__name__}.formula"
    expected = {f"{name}: a > b → a >= b", f"{name}: a > b → a < b", f"{name}: a * b → a / b",
                f"{name}: np.arctan2(a * b, b) → np.arctan2(b, a * b)", f"{name}: np.arctan2(a * b, b) + 2.0 → np.arctan2(a * b, b) - 2.0",
                f"{name}: np.arctan2(a * b, b) + 2.0 → np.arctan2(a * b, b)", f"{name}: 2.0 → 3.0",
                f"{name}: -(a - b) → a - b", f"{name}: a - b → a + b", f"{name}: a - b → a", f"{name}: 3.0 → 4.0",
                f"{name}: -(a - b) / 3.0 → -(a - b) * 3.0", f"{name}: -(a - b) / 3.0 → abs(-(a - b) / 3.0)",
                f"{name}: -(a - b) / 3.0 → __np.maximum(0.0, -(a - b) / 3.0)"}
    assert expected <= keys, expected - keys
    # the docstring, indices and keyword bookkeeping are left alone
    assert not any("A small function" in k for k in keys)


def test_a_mutant_runs_with_the_function_s_globals_and_differs_where_it_should():
    (m,) = [m for m in source_mutants.mutants_of(formula) if m.key.endswith("a - b → a + b")]
    wrong = source_mutants.compiled(formula, m)
    assert formula(0.0, 1.0) == pytest.approx(1.0 / 3.0) and wrong(0.0, 1.0) == pytest.approx(-1.0 / 3.0)
    assert wrong(2.0, 1.0) == formula(2.0, 1.0)  # the other branch is untouched


def test_a_mutant_stuck_in_a_loop_is_stopped():
    start = time.perf_counter()
    with pytest.raises(source_mutants.TooSlow):
        with source_mutants.time_limit(0.2):
            while True:
                pass
    assert time.perf_counter() - start < 5


def test_equivalences_are_exact_keys_or_patterns():
    table = {"m.f: x → abs(…)": "a norm", "m.g: 1 → 2": "moot"}
    assert source_mutants.declared("m.f: x → abs(x)", table) == "a norm"
    assert source_mutants.declared("m.g: 1 → 2", table) == "moot"
    assert source_mutants.declared("m.g: 1 → 3", table) is None
    assert source_mutants.declared("m.h: x → abs(x)", table) is None


def test_the_hand_mutations_of_issue_34_are_killed_now():
    """Two of the mutations that passed every conformance row before their cases existed."""
    for item, key in (("sec-3.3.3-logarithm", "fgraphics.quaternion._log_vector: 1.0 - (n / q0) ** 2 / 3.0 → 1.0"),
                      ("def-1.1.8", "fgraphics.curves.scaled: m > 0 → m < 0")):
        d = registry.get(item)
        (applied,) = [a for a in source_mutants.source_mutants(d.subject_signature) if a.mutant.key == key]

        def mutant(*args, applied=applied, **kwargs):  # patched only while the mutant runs, not the reference
            with applied.applied(), np.errstate(all="ignore"):
                return applied.subject(*args, **kwargs)

        mutant.__signature__ = inspect.signature(d.subject_signature)
        (r,) = conformance.run_derivation(d, subject=mutant, strict=True)
        assert r.status == "fail", (item, key)


def _recorded_survivors() -> dict[str, set[str]]:
    data = json.loads((ROOT / "docs" / "conformance.json").read_text(encoding="utf-8"))
    return {r["id"]: set(r["source_mutants"]["survived"]) for r in data["results"] if r.get("source_mutants")}


ITEMS = [d for d in registry.derivations() if d.status == "implemented"]


@pytest.mark.parametrize("d", ITEMS, ids=[d.id for d in ITEMS])
def test_a_sample_of_every_item_s_source_mutants_is_killed_or_known(d):
    known = _recorded_survivors().get(d.id, set())
    (r,) = runner.run_derivation(d, mutants="source", against=[runner.SOURCE], source_sample=1)
    assert r.status != "error", r.detail
    new = [k for k in r.source_mutants["survived"] if k not in known]
    assert not new, f"{d.id}: a source mutant survives that the record did not list (a regime lost?): {new}"
    assert not r.source_mutants["killed_but_declared_equivalent"], r.detail
