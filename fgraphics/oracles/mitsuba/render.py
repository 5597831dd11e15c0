"""Mitsuba 3 renders with per-pixel variance, the oracle of the numpy reference renderer (§4.2, §4.2.2).

Mitsuba's ``moment`` integrator wraps any integrator and reports each pixel's first and second moments — in CIE
XYZ, so comparisons with it are made in XYZ (a linear map of RGB: unbiasedness carries over). With a box filter
each sample lands in one pixel, and the variance of the pixel mean is (m₂ − m₁²)/(spp − 1).

Semantics to mind: Mitsuba's ``max_depth`` counts path vertices (k bounces: k + 1), ``direct`` is one emitter and
one BSDF sample with MIS, and ``path`` does next-event estimation with MIS and Russian roulette from ``rr_depth``
(5 by default).
"""

from __future__ import annotations

import numpy as np

from ...rendering.integrators import Image


def render_moments(scene_dict: dict, integrator: dict, spp: int, seed: int = 0) -> Image:
    """Render ``scene_dict`` with ``integrator`` (a Mitsuba integrator dict) under ``moment``: the XYZ mean and
    the variance of the mean, per pixel. Runs in the current Mitsuba variant (set it first)."""
    import mitsuba as mi

    if spp < 2:
        raise ValueError(f"spp: the variance needs at least 2 samples per pixel, got {spp}")
    scene = mi.load_dict({**scene_dict, "integrator": {"type": "moment", "nested": integrator}}, optimize=False)
    mi.render(scene, spp=int(spp), seed=int(seed))
    layers = dict(scene.sensors()[0].film().bitmap().split())
    m1 = np.asarray(layers["nested"], dtype=np.float64)
    m2 = np.asarray(layers["m2_nested"], dtype=np.float64)
    # m₂ − m₁² cancels in float32: it is known only to a few ulps of m₂, so that is the variance's floor (without
    # it a pixel the sphere's silhouette barely touches reports variance 0 and a 1e-5 difference fails the z-test)
    variance = np.maximum(m2 - m1 * m1, 4 * np.finfo(np.float32).eps * m2) / (spp - 1)
    return Image(m1, variance, int(spp))


def integrator_for(inputs: dict) -> dict:
    """Mitsuba's own integrator for a renderer case: ``direct`` (one emitter and one BSDF sample, MIS) or ``path``
    (next-event estimation with MIS) to the case's ``max_depth``."""
    if inputs["integrator"] == "direct":
        return {"type": "direct"}
    return {"type": "path", "max_depth": inputs["max_depth"]}


def scene_from_arrays(arrays: dict) -> dict:
    """The Mitsuba scene dict of a renderer case's plain arrays (``triangle_scene``; the ``name`` key is a label)."""
    return triangle_scene(**{k: v for k, v in arrays.items() if k != "name"})


def _mesh(mi, name, corners, faces, bsdf: dict, emitter: dict | None):
    """A ``mi.Mesh`` of the given corners and faces, built by Mitsuba's API alone (the oracle's copy of
    :func:`fgraphics.rendering.scenes.mitsuba_mesh`, so that its scenes run no fgraphics code)."""
    props = mi.Properties()
    props["bsdf"] = mi.load_dict(bsdf)
    if emitter is not None:
        props["emitter"] = mi.load_dict(emitter)
    mesh = mi.Mesh(name, len(corners), len(faces), props)
    params = mi.traverse(mesh)
    params["vertex_positions"] = np.asarray(corners, dtype=np.float32).ravel()
    params["faces"] = np.asarray(faces, dtype=np.uint32).ravel()
    params.update()
    return mesh


def triangle_scene(triangles, shape, reflectance, emission, to_world, x_fov: float, resolution: int) -> dict:
    """A scene of one-sided diffuse triangles given as arrays: ``triangles`` (T, 3, 3) corners (counter-clockwise
    about the front normal), ``shape`` (T,) an index into the per-shape ``reflectance`` (S, 3) albedo and
    ``emission`` (S, 3) area-light radiance (0: none), seen by a pinhole camera ``to_world`` (4 × 4, looking along
    its +z column, Mitsuba's convention) with horizontal field of view ``x_fov`` at ``resolution``² pixels."""
    import mitsuba as mi

    if mi.variant() is None:
        mi.set_variant("scalar_rgb")
    triangles = np.asarray(triangles, dtype=np.float64)
    shape = np.asarray(shape)
    d = {"type": "scene"}
    for k in range(len(reflectance)):
        corners = triangles[shape == k].reshape(-1, 3)
        faces = np.arange(len(corners)).reshape(-1, 3)
        bsdf = {"type": "diffuse", "reflectance": {"type": "rgb", "value": [float(x) for x in reflectance[k]]}}
        light = ({"type": "area", "radiance": {"type": "rgb", "value": [float(x) for x in emission[k]]}}
                 if np.any(np.asarray(emission[k]) > 0) else None)
        d[f"shape-{k}"] = _mesh(mi, f"shape-{k}", corners, faces, bsdf, light)
    d["sensor"] = {"type": "perspective", "fov": float(x_fov), "fov_axis": "x",
                   "to_world": mi.ScalarTransform4f(np.asarray(to_world, dtype=np.float64)),
                   "film": {"type": "hdrfilm", "width": int(resolution), "height": int(resolution),
                            "rfilter": {"type": "box"}}}
    return d


def render_case(case) -> Image:
    """Mitsuba's own ``direct`` or ``path`` (NEE + MIS) at 1024 spp (XYZ moments), on its own scene built from the
    case's arrays (``case.data``), in the ``scalar_rgb`` variant."""
    import mitsuba as mi

    mi.set_variant("scalar_rgb")
    return render_moments(scene_from_arrays(case.data), integrator_for(case.inputs), 1024, case.inputs["seed"] + 1)
