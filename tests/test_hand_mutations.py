"""The hand mutations of issue 34 that passed every conformance row before their cases existed, applied to the
reference again: each must now fail a row (the others are gallery implementations, tests/gallery_regimes.py, or
source mutants, tests/test_source_mutants.py)."""

import numpy as np
import pytest

from fgraphics import conformance, icp, registry
from fgraphics.rendering import integrators


def test_an_emitter_triangle_chosen_uniformly_instead_of_by_area_fails_against_mitsuba(monkeypatch):
    pytest.importorskip("mitsuba")
    original = integrators.Renderer.__post_init__

    def uniform_choice(self):  # the same pdf p_A = 1/A, but every emitter triangle picked with probability 1/k
        original(self)
        k = len(self.emitters)
        self.emitter_cdf = np.arange(1, k + 1) / max(k, 1)

    d = registry.get("def-4.2.1")
    (right,) = conformance.run_derivation(d, against=["mitsuba"], n_cases=5)
    assert right.status == "pass", right.detail
    monkeypatch.setattr(integrators.Renderer, "__post_init__", uniform_choice)
    (wrong,) = conformance.run_derivation(d, against=["mitsuba"], n_cases=5)
    assert wrong.status == "fail" and "room" in wrong.counterexample["case"], wrong.detail


def test_the_trim_quantile_taken_as_one_minus_q_fails_the_icp_item():
    def trim_flipped(source, target, **options):
        if options.get("trim") is not None:
            options["trim"] = 1 - options["trim"]
        return icp.icp(source, target, **options)

    (r,) = conformance.run_derivation(registry.get("sec-2.2.1-icp"), n_cases=4, subject=trim_flipped)
    assert r.status == "fail" and "trimmed" in r.counterexample["case"], r.detail
