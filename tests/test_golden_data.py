"""The float reference against the golden data in golden/ (works without the oracles installed)."""

import hashlib
import json
from pathlib import Path

import numpy as np
import pytest

from fgraphics import registry
from fgraphics.conformance.compare import scaled_error

FOLDER = Path(__file__).parent.parent / "golden"
MANIFEST = json.loads((FOLDER / "manifest.json").read_text())
GOLDEN = json.loads((FOLDER / "curves-sympy.json").read_text())


def _decode(value):
    if isinstance(value, dict):
        return tuple(_decode(v) for v in value["tuple"])
    return None if value is None else np.asarray(value, dtype=np.float64)


def test_manifest_matches_the_files():
    for name, entry in MANIFEST["files"].items():
        digest = hashlib.sha256((FOLDER / name).read_bytes()).hexdigest()
        assert digest == entry["sha256"], f"golden/{name} changed without golden/regenerate.py"


@pytest.mark.parametrize("item", sorted(GOLDEN["items"]))
def test_reference_matches_the_golden_sympy_values(item):
    d = registry.get(item)
    cases = {c.name: c for c in d.cases(0, 0)}
    tolerance = next(o.tolerance for o in d.oracles if o.name == "sympy")
    assert {row["case"] for row in GOLDEN["items"][item]} == set(cases), "the fixed cases changed: regenerate"
    for row in GOLDEN["items"][item]:
        case = cases[row["case"]]
        if "undefined" in row:
            assert case.undefined
            with pytest.raises(ValueError):
                d.reference(**case.inputs)
        else:
            error = scaled_error(d.reference(**case.inputs), _decode(row["value"]), tolerance.measure,
                                 tolerance.floor, tolerance.scale)
            assert error <= tolerance.value, row["case"]
