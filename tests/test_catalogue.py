"""The catalogue: JSON contract, coverage, and docs/catalogue.md kept generated."""

import json
import subprocess
import sys
from pathlib import Path

from fgraphics.conformance import catalogue

ROOT = Path(__file__).parent.parent


def test_json_lists_every_numbered_item_with_the_contract_fields():
    p = subprocess.run([sys.executable, "-m", "fgraphics", "catalogue", "--json"], capture_output=True, text=True,
                       cwd=ROOT, timeout=120)
    assert p.returncode == 0, p.stderr
    items = json.loads(p.stdout)["items"]
    numbered = [i for i in items if not i["id"].startswith("sec-")]
    assert len(numbered) == 74
    for i in items:
        assert list(i)[:6] == ["id", "notes", "title", "status", "functions", "oracles"]  # the contract, then more
        assert i["status"] in ("implemented", "planned", "not computational")
        if i["status"] == "implemented":
            assert i["functions"] and i["oracles"] and i["functions_compared"]
            assert i["independent_oracles"] or i["no_oracle_reason"]
            assert set(i["independent_oracles"] + i["in_house_checks"]) <= set(i["oracles"])
            assert "fgraphics.fast" not in i["independent_oracles"]
        assert i["equation"] and i["page"] == f"items/{catalogue.anchor(i['id'])}/"  # issue 24: keys added
        assert i["equation_corrected"] is None or i["equation_corrected"] != i["equation"]


def test_fast_paths_and_in_house_checks_are_not_counted_as_oracles():
    items = {i["id"]: i for i in catalogue.as_json()["items"]}
    assert items["sec-1.4.3-mean-curvature"]["in_house_checks"] == ["mean-over-directions"]
    assert items["sec-1.1.3-curvature"]["fast_path"] and items["sec-1.1.3-curvature"]["independent_oracles"] == [
        "sympy"]


def test_filters_by_chapter_and_search():
    p = subprocess.run([sys.executable, "-m", "fgraphics", "catalogue", "--chapter", "3.4", "--search", "screw",
                        "--json"], capture_output=True, text=True, cwd=ROOT, timeout=120)
    assert p.returncode == 0, p.stderr
    ids = [i["id"] for i in json.loads(p.stdout)["items"]]
    assert ids and all(i.split("-")[1].startswith("3.4") for i in ids) and "thm-3.4.2" in ids
    bad = subprocess.run([sys.executable, "-m", "fgraphics", "catalogue", "--chapter", "9"], capture_output=True,
                         text=True, cwd=ROOT, timeout=120)
    assert bad.returncode == 2 and "no item matches" in bad.stderr and "Traceback" not in bad.stderr


def test_tests_are_found_by_their_notes_marker():
    found = catalogue.tests_by_id(ROOT / "tests")
    assert any("test_curves.py" in entry for entry in found["def-1.1.8"])


def test_docs_catalogue_is_generated_and_current():
    committed = (ROOT / "docs" / "catalogue.md").read_text()
    assert committed == catalogue.markdown(tests_dir=ROOT / "tests"), (
        "docs/catalogue.md is stale: run `make docs` (fgraphics catalogue --markdown docs/catalogue.md)")


def test_docs_libraries_page_is_generated_from_the_committed_conformance_result():
    from fgraphics.conformance import libraries
    from fgraphics.registry import derivations

    saved = json.loads((ROOT / "docs" / "conformance.json").read_text())
    assert {"version", "results", "date", "machine", "commit"} <= set(saved)
    page = (ROOT / "docs" / "libraries.md").read_text()
    assert page == libraries.markdown(derivations(), saved), (
        "docs/libraries.md is stale: run `make docs` (or `make conformance-record` after changing oracles)")
    for library in ("libigl", "pymeshlab", "Mitsuba 3", "scipy", "pytransform3d", "numpy-quaternion", "drjit",
                    "trimesh", "sympy", "Open3D"):
        assert f"## {library}" in page, library
    # every independent oracle of the registry was measured in the committed run
    measured = {(r["id"], r["against"]) for r in saved["results"]}
    for d in derivations():
        for o in d.independent_oracles:
            assert (d.id, o.name) in measured, f"{d.id} {o.name}: not in docs/conformance.json — re-record it"


def test_erratum_frenet_is_spelled_fernet_in_the_notes(capsys):
    # notes (§1.5): "the fernet frame", "the Fernet equations": the Frenet (–Serret) frame. A student searching
    # with the notes' spelling is pointed to the items
    from fgraphics.cli import main

    assert main(["catalogue", "--search", "fernet"]) == 2
    assert "did you mean 'frenet'" in capsys.readouterr().err
    assert main(["catalogue", "--search", "frenet"]) == 0
    assert "sec-1.1.3-frenet-serret" in capsys.readouterr().out
