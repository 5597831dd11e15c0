"""The registry: completeness against the notes, integrity, and every implemented item against its oracles."""

import importlib
import inspect

import pytest

from fgraphics import conformance, fast, registry

#: cases per item in the default suite (random ones besides each family's closed forms and edge cases); a
#: skipped oracle or fast path fails in CI (FGRAPHICS_STRICT=1, tests/conftest.py)
DEFAULT_CASES = 5

ITEMS = registry.derivations()
IMPLEMENTED = [d for d in ITEMS if d.status == "implemented"]


def test_every_numbered_item_of_the_notes_is_registered():
    # the notes number 61 definitions (1.1.1 … 4.2.3) and 13 theorems
    definitions = {d.id for d in ITEMS if d.id.startswith("def-")}
    theorems = {d.id for d in ITEMS if d.id.startswith("thm-")}
    assert len(definitions) == 61 and len(theorems) == 13
    assert {"def-1.1.1", "def-3.4.11", "def-4.2.3", "thm-1.6.1", "thm-3.4.4"} <= definitions | theorems


def test_ids_are_unique_and_statuses_valid():
    ids = [d.id for d in ITEMS]
    assert len(ids) == len(set(ids))
    assert all(d.status in ("implemented", "planned", "not computational") for d in ITEMS)
    assert all(d.reason for d in ITEMS if d.status != "implemented")


def _resolve(dotted: str):
    module, _, name = dotted.rpartition(".")
    while module:
        try:
            obj = importlib.import_module(module)
            break
        except ImportError:
            module, _, parent = module.rpartition(".")
            name = f"{parent}.{name}"
    for part in name.split("."):
        obj = getattr(obj, part)
    return obj


@pytest.mark.parametrize("d", IMPLEMENTED, ids=lambda d: d.id)
def test_implemented_items_cite_the_notes(d):
    assert d.independent_oracles or d.no_oracle_reason, f"{d.id} has no independent oracle and says not why"
    for name in d.function_names:
        obj = _resolve(name)
        doc = inspect.getdoc(obj) or ""
        assert "Notes:" in doc, f"{name} does not cite the notes"
        assert d.notes.split()[-1] in doc or d.notes.startswith("§"), f"{name} does not cite {d.notes}"


@pytest.mark.parametrize("module_name", ["curves", "quaternion", "dual", "dualquat", "interop", "blending", "splines",
                                         "rigid", "icp", "mesh.normals", "surfaces", "implicit", "mesh.topology",
                                         "mesh.laplacian", "mesh.curvature", "pointset", "rendering.sampling",
                                         "rendering.brdf", "rendering.estimators", "rendering.radiometry",
                                         "kinematics", "deformation", "rendering.scene", "rendering.raycast",
                                         "rendering.integrators", "rendering.validation", "animation",
                                         "parametric"])
def test_every_public_function_is_registered(module_name):
    module = importlib.import_module(f"fgraphics.{module_name}")
    registered = {n for d in ITEMS for n in d.function_names}
    helpers = {"FrenetFrame", "OsculatingCircle", "RigidTransform", "ICPResult", "ParametricSurface", "SurfaceJet",
               "PrincipalCurvatures", "DarbouxFrame", "SurfaceCurveJet", "Geodesic", "ManifoldReport", "Estimate",
               "MirrorSample", "AreaLight", "Camera", "Scene", "MATERIALS", "UnsupportedScene", "BVH", "Hit",
               "EPSILON", "ONE_LEAF", "Image", "INTEGRATORS", "STRATEGIES", "Renderer", "Comparison", "SRGB_TO_XYZ",
               "RESOLUTION"}  # result types and constants, documented
    # with their functions
    for name in module.__all__:
        if name not in helpers:
            assert f"fgraphics.{module_name}.{name}" in registered, f"fgraphics.{module_name}.{name} is in no entry"


def test_every_item_is_checked_on_at_least_five_cases_in_the_default_suite():
    thin = [(d.id, len(d.cases(DEFAULT_CASES, 1))) for d in IMPLEMENTED if len(d.cases(DEFAULT_CASES, 1)) < 5]
    assert not thin, thin


def test_cases_are_deterministic_and_include_edge_cases():
    for d in IMPLEMENTED:
        a, b = d.cases(2, 7), d.cases(2, 7)
        assert [c.name for c in a] == [c.name for c in b]
    assert any(c.undefined for c in registry.get("def-1.1.4").cases(2, 0))


TARGETS = [(d, name) for d in IMPLEMENTED for name in conformance.runner.targets(d, None)]


@pytest.mark.parametrize("d, against", TARGETS, ids=[f"{d.id}-{a}" for d, a in TARGETS])
def test_implemented_item_agrees_with_oracle_and_fast_path(d, against):
    if against == conformance.FAST and not fast.available()[0]:
        pytest.skip(f"no drjit backend: {fast.available()[1]}")
    (r,) = conformance.run_derivation(d, against=[against], n_cases=DEFAULT_CASES, seed=1)
    if r.status == "skipped":
        pytest.skip(r.detail)
    assert r.status == "pass", r.detail


@pytest.mark.parametrize("d", IMPLEMENTED, ids=lambda d: d.id)
def test_every_standard_mutant_fails_or_is_declared_equivalent(d):
    # the check of the checker: each wrong version of the reference (scaled, sign, zeros, constant, one
    # component, permuted, a neighbouring case's answer) must fail this item's cases at its tolerance
    rows = conformance.run_derivation(d, against=[conformance.MUTANT], mutants=True, n_cases=DEFAULT_CASES,
                                      seed=1)
    assert rows, f"{d.id}: no standard mutant applies"
    bad = [f"{r.against}: {r.detail}" for r in rows if r.status != "pass"]
    assert not bad, "\n".join(bad)


@pytest.mark.slow
@pytest.mark.parametrize("d, against", TARGETS, ids=[f"{d.id}-{a}" for d, a in TARGETS])
def test_implemented_item_agrees_on_many_random_cases(d, against):
    # the long run: 100 random curves per item and target, on seeds other than the default suite's
    if against == conformance.FAST and not fast.available()[0]:
        pytest.skip(f"no drjit backend: {fast.available()[1]}")
    for seed in (11, 12):
        (r,) = conformance.run_derivation(d, against=[against], n_cases=50, seed=seed)
        if r.status == "skipped":
            pytest.skip(r.detail)
        assert r.status == "pass", r.detail


PUBLIC = [d for d in IMPLEMENTED if d.public is not None]


@pytest.mark.parametrize("d", PUBLIC, ids=lambda d: d.id)
def test_a_subject_called_like_the_public_function_reads_as_the_reference(d):
    # where the reference is a registry adapter, a --subject imitates the public function: its answer, read by
    # d.answer, must be exactly the reference's (else a right student function would be judged against another
    # quantity)
    from fgraphics.conformance.compare import scaled_error

    read = d.answer or (lambda value, inputs: value)
    for case in d.cases(1, 0):
        if case.undefined:
            continue
        assert scaled_error(read(d.public(**case.inputs), case.inputs), d.reference(**case.inputs)) == 0, case.name
    (r,) = conformance.run_derivation(d, n_cases=1, seed=0, subject=d.public)
    assert r.status == "pass", r.detail


@pytest.mark.parametrize("d", IMPLEMENTED, ids=lambda d: d.id)
def test_a_subject_is_called_like_a_public_function_of_fgraphics(d):
    # a student can only write what is documented: the signature a --subject shares is a public function (or
    # class) of an fgraphics module, listed in its __all__, never a registry adapter
    import importlib

    f = d.subject_signature
    module = importlib.import_module(f.__module__)
    assert not f.__module__.startswith("fgraphics.registry"), f"{d.id}: the subject imitates {f.__qualname__}"
    assert f.__name__ in getattr(module, "__all__", ()), f"{d.id}: {f.__module__}.{f.__name__} is not public"


def test_an_oracle_answers_the_defined_cases_unless_told_otherwise():
    from fgraphics.registry.core import Case, Oracle, Tolerance, every_case

    oracle = Oracle("x", lambda case: 0, Tolerance(1e-12, "rounding"))
    defined, undefined = Case("a", {}), Case("b", {}, undefined=True)
    assert oracle.domain(defined) and not oracle.domain(undefined)
    assert Oracle("x", lambda case: 0, Tolerance(1e-12, "rounding"), domain=every_case).domain(undefined)
    # the oracles that answer the undefined cases too (and must refuse them as the reference does) say so
    wide = sorted(f"{d.id}/{o.name}" for d in IMPLEMENTED for o in d.oracles if o.domain is every_case)
    assert "def-1.1.8/sympy" in wide and "def-3.4.9/pytransform3d" in wide
