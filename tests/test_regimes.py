"""Every regime an item declares (registry.Regime: q₀ < 0, a non-convex cage, ω_r below the horizon, either side
of a series switch) holds for at least one of its defined cases at any case count; and the regimes found where
wrong answers hid (issue 34) stay declared."""

import pytest

from fgraphics import registry

ITEMS = [d for d in registry.derivations() if d.status == "implemented" and d.regimes]

#: item → regimes that must stay declared: each is where a wrong answer passed every case before
REQUIRED = {
    "def-3.3.7": {"unit q, q₀ < 0", "|q| ≠ 1", "θ near 0", "θ near π"},
    "def-4.1.6": {"ω_i below, ω_r above", "ω_r below, ω_i above"},
    "sec-4.2.1-importance-estimator": {"a sky not symmetric about n̂"},
    "sec-4.1.3-polygon-irradiance": {"receiver elsewhere, facing elsewhere"},
    "sec-1.6.1-discrete-curvature": {"an open mesh (boundary vertices)"},
    "sec-3.1-cage-deformation": {"a non-convex cage, points inside", "points outside the cage"},
    "sec-2.2.1-icp": {"a noisy copy, the notes' weights", "a partial, noisy copy, trimmed"},
    "def-4.2.1": {"an emitter of unequal triangles"},
    "def-4.2.2": {"an emitter of unequal triangles"},
    "sec-4.2.2-path-tracing": {"an emitter of unequal triangles"},
    "def-4.2.3": {"uniform sampling, V not a half-space"},
}


@pytest.mark.parametrize("d", ITEMS, ids=[d.id for d in ITEMS])
@pytest.mark.parametrize("n", [1, 20])
def test_every_regime_has_a_defined_case(d, n):
    cases = [c for c in d.cases(n, 0) if not c.undefined]
    empty = [r.name for r in d.regimes if not any(r.holds(c) for c in cases)]
    assert not empty, f"{d.id}: no defined case in regime(s) {empty} at n = {n}"


def test_the_regimes_where_wrong_answers_hid_stay_declared():
    for item, names in REQUIRED.items():
        declared = {r.name for r in registry.get(item).regimes}
        assert names <= declared, (item, names - declared)


def test_a_regime_needs_its_reason():
    with pytest.raises(ValueError):
        registry.Regime("q₀ < 0", lambda c: True, "")
