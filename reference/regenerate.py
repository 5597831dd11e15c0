"""Regenerate every golden data file under reference/ and its manifest entry: ``python reference/regenerate.py``.

Golden data are the oracles' answers on the registry's fixed cases (no random cases), so the tests can compare
the reference with them when an oracle is not installed, and notice when an oracle's answer changes.
"""

from __future__ import annotations

import hashlib
import json
import platform
from pathlib import Path

import numpy as np

HERE = Path(__file__).parent
MANIFEST = HERE / "manifest.json"


def _encode(value):
    """Arrays as nested lists, several outputs as {"tuple": [...]}, a missing output as null."""
    if value is None:
        return None
    if isinstance(value, (tuple, list)):
        return {"tuple": [_encode(v) for v in value]}
    return np.asarray(value, dtype=np.float64).tolist()


def curves_sympy() -> dict:
    """The sympy oracle's §1.1 values on every fixed case (seed 0, no random cases)."""
    import sympy

    from fgraphics import registry
    from fgraphics.conformance.compare import UNDEFINED_EXCEPTIONS

    items = {}
    for d in registry.derivations():
        if d.status != "implemented" or not d.id.startswith(("def-1.1", "sec-1.1")):
            continue
        oracle = next((o for o in d.oracles if o.name == "sympy"), None)
        if oracle is None:
            continue
        rows = []
        for case in d.cases(0, 0):
            try:
                value = {"value": _encode(oracle.function(case))}
            except UNDEFINED_EXCEPTIONS as exc:
                value = {"undefined": type(exc).__name__}
            rows.append({"case": case.name, **value})
        items[d.id] = rows
    return {"tool": "sympy", "version": sympy.__version__, "parameters": {"seed": 0, "random_cases": 0},
            "items": items}


GENERATORS = {"curves-sympy.json": curves_sympy}


def main() -> None:
    manifest = {"python": platform.python_version(), "files": {}}
    for name, generate in GENERATORS.items():
        data = generate()
        text = json.dumps(data, indent=1, ensure_ascii=False) + "\n"
        (HERE / name).write_text(text)
        manifest["files"][name] = {"tool": data["tool"], "version": data["version"],
                                   "parameters": data["parameters"],
                                   "sha256": hashlib.sha256(text.encode()).hexdigest()}
        print(f"wrote reference/{name}")
    MANIFEST.write_text(json.dumps(manifest, indent=2) + "\n")


if __name__ == "__main__":
    main()
