"""The architecture of DESIGN.md, checked: the registry reads as data, oracles live in the module of their library,
and no module borrows another's private names."""

import ast
import re
from pathlib import Path

import pytest

from fgraphics import registry

ROOT = Path(__file__).resolve().parents[1]
IMPLEMENTED = [d for d in registry.derivations() if d.status == "implemented"]
#: oracle names that are libraries → the module or subpackage of fgraphics.oracles that holds their adapters
LIBRARIES = {"sympy": "sympy", "scipy": "scipy", "libigl": "libigl", "libigl-2.5.1": "libigl", "pymeshlab": "pymeshlab",
             "mitsuba": "mitsuba", "pytransform3d": "pytransform3d", "numpy-quaternion": "numpy_quaternion",
             "drjit": "drjit", "trimesh": "trimesh"}


def private_names_borrowed(source: str) -> list[str]:
    """``from M import _x`` and ``m._x`` where M or m is fgraphics code (the package-wide ``_validate`` module, layer
    0 of DESIGN.md, is the one private module every layer may import)."""
    tree = ast.parse(source)
    modules, found = set(), []
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom) and (node.level > 0 or (node.module or "").startswith("fgraphics")):
            for alias in node.names:
                if re.match(r"_[^_]", alias.name) and alias.name != "_validate":
                    found.append(f"line {node.lineno}: from {node.module or '.'} import {alias.name}")
                modules.add(alias.asname or alias.name)
        elif isinstance(node, ast.Import):
            modules.update((a.asname or a.name).split(".")[0] for a in node.names if a.name.startswith("fgraphics"))
    for node in ast.walk(tree):
        if (isinstance(node, ast.Attribute) and isinstance(node.value, ast.Name) and node.value.id in modules
                and re.match(r"_[^_]", node.attr) and node.attr != "_validate"):
            found.append(f"line {node.lineno}: {node.value.id}.{node.attr}")
    return found


def test_the_private_name_check_finds_both_forms():
    source = "from fgraphics.registry.curves import _cases\nfrom fgraphics import quaternion\nquaternion._unit(q)\n"
    assert len(private_names_borrowed(source)) == 2
    assert private_names_borrowed("from fgraphics import _validate as v\nimport numpy as np\nnp._x\n") == []


@pytest.mark.parametrize("folder", ["fgraphics", "tests", "benchmarks", "docs", "reference"])
def test_no_module_borrows_another_modules_private_names(folder):
    borrowed = {str(p.relative_to(ROOT)): found for p in sorted((ROOT / folder).rglob("*.py"))
                if (found := private_names_borrowed(p.read_text(encoding="utf-8")))}
    assert not borrowed, borrowed


def test_case_families_come_from_the_public_case_modules():
    outside = [(d.id, d.cases.__module__) for d in IMPLEMENTED if not d.cases.__module__.startswith(
        "fgraphics.registry.cases.")]
    assert not outside, outside


def test_functions_are_the_functions_themselves():
    assert all(callable(f) for d in registry.derivations() for f in d.functions)


def test_case_families_are_not_chosen_by_bare_booleans():
    calls = []
    for path in sorted((ROOT / "fgraphics" / "registry").glob("*.py")):
        for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
            if (isinstance(node, ast.Call) and isinstance(node.func, ast.Attribute)
                    and isinstance(node.func.value, ast.Name) and node.func.value.id.endswith("cases")
                    and any(isinstance(a, ast.Constant) and isinstance(a.value, bool) for a in node.args)):
                calls.append(f"{path.name}:{node.lineno}")
    assert not calls, calls


def test_oracles_live_in_the_module_of_their_library():
    misplaced = []
    for d in IMPLEMENTED:
        for o in d.oracles:
            module = o.function.__module__
            home = ("fgraphics.oracles.in_house" if o.kind == "in-house"
                    else f"fgraphics.oracles.{LIBRARIES[o.name]}" if o.name in LIBRARIES else "fgraphics.oracles.")
            if not module.startswith(home):
                misplaced.append((d.id, o.name, o.kind, module))
    assert not misplaced, misplaced
