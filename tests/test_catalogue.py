"""The catalogue: JSON contract, coverage, and docs/catalogue.md kept generated."""

import json
import subprocess
import sys
from pathlib import Path

from fgraphics import catalogue

ROOT = Path(__file__).parent.parent


def test_json_lists_every_numbered_item_with_the_contract_fields():
    p = subprocess.run([sys.executable, "-m", "fgraphics", "catalogue", "--json"], capture_output=True, text=True,
                       cwd=ROOT, timeout=120)
    assert p.returncode == 0, p.stderr
    items = json.loads(p.stdout)["items"]
    numbered = [i for i in items if not i["id"].startswith("sec-")]
    assert len(numbered) == 74
    for i in items:
        assert list(i) == ["id", "notes", "title", "status", "functions", "oracles"]
        assert i["status"] in ("implemented", "planned", "not computational")
        if i["status"] == "implemented":
            assert i["functions"] and i["oracles"]


def test_tests_are_found_by_their_notes_marker():
    found = catalogue.tests_by_id(ROOT / "tests")
    assert any("test_curves.py" in entry for entry in found["def-1.1.8"])


def test_docs_catalogue_is_generated_and_current():
    committed = (ROOT / "docs" / "catalogue.md").read_text()
    assert committed == catalogue.markdown(tests_dir=ROOT / "tests"), (
        "docs/catalogue.md is stale: run `make docs` (fgraphics catalogue --markdown docs/catalogue.md)")
