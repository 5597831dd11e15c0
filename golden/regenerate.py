"""Regenerate every golden data file under golden/ and its manifest entry: ``python golden/regenerate.py``
(or name the files to regenerate: ``python golden/regenerate.py mitsuba-renders.npz``).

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


#: The golden renders: (scene, resolution, our integrator's arguments, Mitsuba's integrator). Mitsuba's path is
#: NEE + MIS like ours with strategy "mis"; AO is Mitsuba's direct in the AO box's white world; the mirror box only
#: with direct light (its caustics are heavy-tailed); the lobe box with the oracle side's own lobe BSDF
#: (``oracle_lobe``: the notes' f_r, sampled by Mitsuba's cosine warp; a JIT variant).
RENDERS = {
    "cornell-direct": ("cornell", 16, {"integrator": "direct"}, {"type": "direct"}),
    "cornell-path4": ("cornell", 12, {"integrator": "path", "max_depth": 4, "strategy": "mis"},
                      {"type": "path", "max_depth": 4}),
    "ao-box": ("ao", 16, {"integrator": "ao"}, {"type": "direct"}),
    "mirror-direct": ("mirror", 16, {"integrator": "direct"}, {"type": "direct"}),
    "lobe-path3": ("lobe", 16, {"integrator": "path", "max_depth": 3, "strategy": "mis"},
                   {"type": "path", "max_depth": 3}),
    "furnace-path5": ("furnace", 16, {"integrator": "path", "max_depth": 5, "strategy": "mis"},
                      {"type": "path", "max_depth": 5}),
}
RENDER_SPP = 8192
#: golden renders that are not independent of fgraphics: what of ours they run (the others are Mitsuba alone; the
#: lobe box's was, through fg_lobe, until oracle_lobe)
IN_HOUSE: dict[str, str] = {}


def _scene_arrays(prefix: str, scene) -> dict:
    """A numpy Scene as flat arrays (tests rebuild it without Mitsuba: tests/rendering/golden.py)."""
    out = {f"{prefix}/{field}": np.asarray(getattr(scene, field)) for field in
           ("triangles", "shape", "kind", "reflectance", "exponent", "two_sided", "emission", "environment")}
    out[f"{prefix}/shape_ids"] = np.asarray(scene.shape_ids, dtype=str)
    c = scene.camera
    out[f"{prefix}/camera"] = np.r_[np.asarray(c.to_world).reshape(-1), c.x_fov, c.width, c.height, c.near_clip,
                                    c.far_clip]
    return out


def mitsuba_renders() -> dict:
    """High-spp Mitsuba renders (XYZ mean and variance of the mean per pixel, ``moment`` integrator) of the test
    scenes, with each scene in fgraphics' numpy form, so that the numpy renderer can be checked without Mitsuba."""
    import io

    import mitsuba as mi

    from fgraphics import fast
    from fgraphics.oracles.mitsuba import lobe
    from fgraphics.oracles.mitsuba import render as mitsuba_render
    from fgraphics.rendering import scene
    from fgraphics.rendering import scenes as mitsuba_scenes

    if not fast.available()[0]:
        raise RuntimeError("the golden renders need a JIT variant (the lobe box's oracle_lobe plugin): no drjit LLVM")
    mi.set_variant("llvm_ad_rgb")
    lobe.register()
    scenes = {**mitsuba_scenes.SCENES, "lobe": lambda r: mitsuba_scenes.lobe_box(r, bsdf="oracle_lobe")}
    arrays = {}
    for key, (name, resolution, _ours, theirs) in RENDERS.items():
        d = scenes[name](resolution)
        arrays.update(_scene_arrays(key, scene.scene_from_mitsuba(d)))
        image = mitsuba_render.render_moments(d, theirs, RENDER_SPP, seed=7)
        arrays[f"{key}/mean"], arrays[f"{key}/variance"] = image.mean, image.variance
        print(f"  rendered {key}")
    buffer = io.BytesIO()
    np.savez_compressed(buffer, **arrays)
    return {"tool": "mitsuba", "version": mi.__version__, "bytes": buffer.getvalue(),
            "parameters": {"variant": "llvm_ad_rgb", "spp": RENDER_SPP, "seed": 7,
                           "renders": {k: {"scene": n, "resolution": r, "ours": o, "mitsuba": t,
                                           "kind": "in-house" if k in IN_HOUSE else "oracle",
                                           **({"uses": IN_HOUSE[k]} if k in IN_HOUSE else {})}
                                       for k, (n, r, o, t) in RENDERS.items()}}}


GENERATORS = {"curves-sympy.json": curves_sympy, "mitsuba-renders.npz": mitsuba_renders}


def main(only: list[str] | None = None) -> None:
    manifest = json.loads(MANIFEST.read_text()) if MANIFEST.exists() else {"files": {}}
    manifest["python"] = platform.python_version()
    for name, generate in GENERATORS.items():
        if only and name not in only:
            continue
        data = generate()
        payload = data.pop("bytes") if "bytes" in data else (json.dumps(data, indent=1, ensure_ascii=False)
                                                              + "\n").encode()
        (HERE / name).write_bytes(payload)
        manifest["files"][name] = {"tool": data["tool"], "version": data["version"],
                                   "parameters": data["parameters"], "sha256": hashlib.sha256(payload).hexdigest()}
        print(f"wrote golden/{name}")
    MANIFEST.write_text(json.dumps(manifest, indent=2) + "\n")


if __name__ == "__main__":
    import sys

    main(sys.argv[1:] or None)
