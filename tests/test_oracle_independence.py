"""Every row labelled ``oracle`` is independent: the oracle runs no fgraphics code (traced call by call); every
row labelled ``in-house`` does run some (else it should be labelled an oracle)."""

import pytest

from fgraphics import registry
from fgraphics.conformance.independence import fgraphics_code_run

CHECKS = [(d, o) for d in registry.derivations() if d.status == "implemented" for o in d.oracles if not o.isolate]


def _cases(d, oracle):
    """The family's first two fixed cases the oracle answers (no random ones: which code runs does not depend on
    the numbers)."""
    return [c for c in d.cases(0, 1) if oracle.domain is None or oracle.domain(c)][:2]


@pytest.mark.parametrize("d, oracle", CHECKS, ids=[f"{d.id}-{o.name}" for d, o in CHECKS])
def test_oracle_rows_run_no_fgraphics_code(d, oracle):
    why = oracle.unavailable()
    if why:
        pytest.skip(why)  # a failure in CI (strict mode, tests/conftest.py)
    ran = fgraphics_code_run(oracle.function, _cases(d, oracle))
    if oracle.kind == "oracle":
        assert not ran, f"{d.id}: oracle {oracle.name!r} runs fgraphics code: {sorted(ran)[:6]} — label it in-house"
    else:
        assert ran, f"{d.id}: {oracle.name!r} is labelled in-house but runs no fgraphics code: label it an oracle"


def test_the_trace_sees_a_circular_oracle():
    # the check of the check: an oracle that calls the reference is caught
    from fgraphics import curves

    d = registry.get("sec-1.1.3-curvature")
    ran = fgraphics_code_run(lambda case: curves.curvature(**case.inputs), d.cases(1, 0)[:1])
    assert any(name.startswith("curves.py:curvature") for name in ran)


def test_every_implemented_item_has_an_independent_oracle_or_says_why():
    for d in registry.derivations():
        if d.status == "implemented":
            assert d.independent_oracles or d.no_oracle_reason, d.id
