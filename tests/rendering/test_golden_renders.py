"""The numpy renderer against the golden high-spp Mitsuba renders in golden/mitsuba-renders.npz — without
Mitsuba: the scenes are stored in fgraphics' numpy form beside the images (``golden/regenerate.py``)."""

import hashlib
import json
from pathlib import Path

import numpy as np
import pytest

from fgraphics.rendering import integrators, scene, validation

FOLDER = Path(__file__).resolve().parents[2] / "golden"
ENTRY = json.loads((FOLDER / "manifest.json").read_text())["files"]["mitsuba-renders.npz"]
RENDERS = ENTRY["parameters"]["renders"]
# ours; Mitsuba's golden renders have 8192. Both sides run the same estimators (direct: one emitter and one BSDF
# sample with MIS; path: NEE + MIS; AO: ours cosine-weighted, Mitsuba's direct — there the floor is only
# conservative), so the test takes Mitsuba's per-sample variance as a floor of ours: at 256 spp a few skewed
# pixels (rare bright paths) otherwise underestimate their variance and fail at |z| ≈ 5.5
SPP = 256


@pytest.fixture(scope="module")
def golden():
    path = FOLDER / "mitsuba-renders.npz"
    assert hashlib.sha256(path.read_bytes()).hexdigest() == ENTRY["sha256"], "run golden/regenerate.py"
    with np.load(path) as data:
        return {k: data[k] for k in data.files}


def _scene(golden, key) -> scene.Scene:
    """The numpy Scene written by golden/regenerate.py (scene_from_mitsuba of the Mitsuba test scene)."""
    c = golden[f"{key}/camera"]
    camera = scene.Camera(c[:16].reshape(4, 4), float(c[16]), int(c[17]), int(c[18]), float(c[19]), float(c[20]))
    fields = {f: golden[f"{key}/{f}"] for f in ("triangles", "shape", "kind", "reflectance", "exponent",
                                                 "two_sided", "emission", "environment")}
    return scene.Scene(shape_ids=tuple(str(s) for s in golden[f"{key}/shape_ids"]), camera=camera, **fields)


@pytest.mark.notes("def-4.2.1", "def-4.2.2", "def-4.2.3", "sec-4.2.2-path-tracing")
@pytest.mark.parametrize("key", sorted(RENDERS))
def test_numpy_renderer_matches_the_golden_mitsuba_render(golden, key):
    ours = integrators.render(_scene(golden, key), spp=SPP, seed=3, color="xyz", **RENDERS[key]["ours"])
    result = validation.welch_test(ours.mean, ours.variance, golden[f"{key}/mean"], golden[f"{key}/variance"],
                                   n_a=SPP, n_b=ENTRY["parameters"]["spp"], same_estimator=True)
    assert result.passed, f"{key}: {result.summary()}"


def test_each_golden_render_says_whether_it_is_independent():
    # every golden render is Mitsuba alone: the lobe box's lobe is the oracle side's own BSDF (oracle_lobe, the
    # notes' f_r sampled by Mitsuba's cosine warp), no longer our fg_lobe, which made that render in-house
    assert {entry["kind"] for entry in RENDERS.values()} == {"oracle"}
    assert not any("uses" in entry for entry in RENDERS.values())


def test_the_golden_comparison_has_power(golden):
    # the red wall 10% brighter (its reflectance scaled) must fail against the golden direct-lighting render
    s = _scene(golden, "cornell-direct")
    rho = s.reflectance.copy()
    rho[s.shape_ids.index("red-wall")] *= 1.10
    brighter = scene.Scene(s.triangles, s.shape, s.shape_ids, s.kind, rho, s.exponent, s.two_sided, s.emission,
                           s.environment, s.camera)
    ours = integrators.render(brighter, "direct", SPP, seed=3, color="xyz")
    result = validation.welch_test(ours.mean, ours.variance, golden["cornell-direct/mean"],
                                   golden["cornell-direct/variance"], n_a=SPP, n_b=ENTRY["parameters"]["spp"],
                                   same_estimator=True)
    assert not result.passed, result.summary()
