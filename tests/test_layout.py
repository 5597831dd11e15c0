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


@pytest.mark.parametrize("folder", ["fgraphics", "tests", "benchmarks", "docs", "golden"])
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


# --- the floors of DESIGN.md, as data: a module may import its own floor or one below, never one above, and the
# import graph (imports inside functions included) has no circle.
#: (floor, module prefixes) from the bottom up; the longest matching prefix decides a module's floor
FLOORS: tuple[tuple[int, tuple[str, ...]], ...] = (
    (0, ("fgraphics", "fgraphics._validate", "fgraphics._linalg")),
    (1, ("fgraphics.*",)),  # the reference mathematics: every module not in a named package below
    (2, ("fgraphics.fast", "fgraphics.oracles")),
    (3, ("fgraphics.registry",)),
    (4, ("fgraphics.conformance",)),
    (5, ("fgraphics.grading",)),
    (6, ("fgraphics.cli", "fgraphics.__main__")),
    (7, ("benchmarks", "docs", "golden")),  # tools on top: benchmarks, the site's hooks, the golden-data script
)
#: two packages on one floor that must not import each other: fast paths are no oracles, oracles are independent
APART = (("fgraphics.fast", "fgraphics.oracles"), ("fgraphics.oracles", "fgraphics.fast"))


def module_name(path: Path) -> str:
    parts = list(path.relative_to(ROOT).with_suffix("").parts)
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


def floor(module: str) -> int:
    """The floor of the longest prefix of FLOORS that holds ``module`` (``fgraphics.*``: any module of the package,
    the shortest match; ``fgraphics``: its ``__init__`` alone)."""
    def length(prefix):
        if prefix == "fgraphics.*":
            return 0 if module.startswith("fgraphics.") else -1
        if prefix == "fgraphics":
            return len(prefix) if module == prefix else -1
        return len(prefix) if module == prefix or module.startswith(prefix + ".") else -1

    best = max(((length(prefix), level) for level, prefixes in FLOORS for prefix in prefixes), default=(-1, None))
    assert best[0] >= 0, f"{module} stands on no floor of DESIGN.md"
    return best[1]


def imports_of(source: str, module: str, known: set[str], is_package: bool = False) -> set[str]:
    """The modules of ``known`` that ``module`` (whose text is ``source``) imports, wherever the import stands (module
    level, inside a function, under ``if TYPE_CHECKING``); ``from package import submodule`` counts as the
    submodule."""
    package = module if is_package else module.rpartition(".")[0]
    found = set()
    for node in ast.walk(ast.parse(source)):
        if isinstance(node, ast.Import):
            found.update(a.name for a in node.names)
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = package.split(".")[: len(package.split(".")) - node.level + 1]
                source = ".".join(base + ([node.module] if node.module else []))
            else:
                source = node.module or ""
            submodules = {f"{source}.{a.name}" for a in node.names} & known
            found.update(submodules)
            if len(submodules) < len(node.names):
                found.add(source)
    return (found & known) - {module}


def import_graph() -> dict[str, set[str]]:
    paths = {module_name(p): p for folder in ("fgraphics", "benchmarks", "golden") for p in (ROOT / folder).rglob("*.py")}
    paths["docs.hooks"] = ROOT / "docs" / "hooks.py"
    known = set(paths)
    return {m: imports_of(p.read_text(encoding="utf-8"), m, known, p.name == "__init__.py") for m, p in paths.items()}


def upward_imports(graph: dict[str, set[str]]) -> list[str]:
    return sorted(f"{m} (floor {floor(m)}) imports {i} (floor {floor(i)})" for m, targets in graph.items()
                  for i in targets if floor(i) > floor(m)
                  or any(m.startswith(a) and (i == b or i.startswith(b + ".")) for a, b in APART))


def circles(graph: dict[str, set[str]]) -> list[list[str]]:
    """The strongly connected components of more than one module (Tarjan)."""
    index, low, stack, on_stack, found = {}, {}, [], set(), []

    def visit(v):
        index[v] = low[v] = len(index)
        stack.append(v)
        on_stack.add(v)
        for w in sorted(graph.get(v, ())):
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on_stack:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            component = []
            while True:
                w = stack.pop()
                on_stack.discard(w)
                component.append(w)
                if w == v:
                    break
            if len(component) > 1:
                found.append(sorted(component))

    for v in sorted(graph):
        if v not in index:
            visit(v)
    return found


def test_the_layer_check_sees_imports_inside_functions_and_finds_circles():
    graph = {"fgraphics.curves": {"fgraphics.registry.core"}, "fgraphics.registry.core": set(),
             "fgraphics.conformance.a": {"fgraphics.conformance.b"}, "fgraphics.conformance.b": {"fgraphics.conformance.a"},
             "fgraphics.fast.x": {"fgraphics.oracles.scipy"}, "fgraphics.oracles.scipy": set()}
    assert upward_imports(graph) == [
        "fgraphics.curves (floor 1) imports fgraphics.registry.core (floor 3)",
        "fgraphics.fast.x (floor 2) imports fgraphics.oracles.scipy (floor 2)"]
    assert circles(graph) == [["fgraphics.conformance.a", "fgraphics.conformance.b"]]
    source = "def f():\n    from ..registry import core\n    from . import runner\n"
    known = {"fgraphics.registry.core", "fgraphics.conformance.runner"}
    assert imports_of(source, "fgraphics.conformance.statistics", known) == known
    assert floor("fgraphics.mesh.laplacian") == 1 and floor("fgraphics._validate") == 0
    assert floor("fgraphics.cli.render") == 6 and floor("benchmarks.sweep") == 7


GRAPH = import_graph()


def test_no_module_imports_a_floor_above_its_own():
    assert not (found := upward_imports(GRAPH)), "\n".join(found)


def test_the_import_graph_has_no_circle():
    assert not (found := circles(GRAPH)), found
