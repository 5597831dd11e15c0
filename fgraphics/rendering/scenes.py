"""The stock test scenes as Mitsuba 3 scene dicts (§4.2): the Cornell box and its variants, a white furnace, an
ambient-occlusion scene and a glowing box. Each renders the same in Mitsuba and, through
:func:`fgraphics.rendering.scene.scene_from_mitsuba`, in the numpy reference; Mitsuba is imported only when a scene
is built (extra ``render``). The film uses a ``box`` reconstruction filter (Mitsuba's default gaussian splats a sample
into neighbouring pixels, the reference does not) and no integrator is set (the caller picks one).

Build the dicts after ``mi.set_variant``: they hold the variant's transforms (and ``lobe_box`` needs its BSDF
registered: ``fg_lobe`` by ``fgraphics.fast.integrators.register()``, ``oracle_lobe`` by
``fgraphics.oracles.mitsuba.lobe.register()``).
"""

from __future__ import annotations

import numpy as np


def _mi():
    import mitsuba as mi

    if mi.variant() is None:
        mi.set_variant("scalar_rgb")
    return mi


def _film(d: dict, resolution: int) -> dict:
    film = d["sensor"]["film"]
    film["width"] = film["height"] = int(resolution)
    film["rfilter"] = {"type": "box"}
    d.pop("integrator", None)
    return d


def cornell_box(resolution: int = 32, *, red_wall_scale: float = 1.0) -> dict:
    """``mi.cornell_box()`` (diffuse walls and boxes, one area light) at ``resolution``²; ``red_wall_scale``
    scales the red wall's albedo (a 5% change is what the statistical test must detect)."""
    mi = _mi()
    d = _film(mi.cornell_box(), resolution)
    rgb = np.asarray(d["red"]["reflectance"]["value"], dtype=np.float64) * red_wall_scale
    d["red"]["reflectance"]["value"] = [float(x) for x in rgb]
    return d


def mirror_box(resolution: int = 32) -> dict:
    """The Cornell box with a perfect mirror (``conductor``, ``material = none``) on the large box."""
    d = cornell_box(resolution)
    d["large-box"]["bsdf"] = {"type": "conductor", "material": "none"}
    return d


def lobe_box(resolution: int = 32, rho: float = 1.5, exponent: float = 12.0, *, bsdf: str = "fg_lobe") -> dict:
    """The Cornell box with the notes' specular lobe on the small box; ρ ≤ (n + 2)/(2π). ``bsdf``: the fast
    path's ``fg_lobe`` or the oracle side's ``oracle_lobe`` (each registered by its own module first)."""
    if bsdf not in ("fg_lobe", "oracle_lobe"):
        raise ValueError(f"bsdf: expected 'fg_lobe' or 'oracle_lobe', got {bsdf!r}")
    d = cornell_box(resolution)
    d["small-box"]["bsdf"] = {"type": bsdf, "rho": rho, "exponent": exponent}
    return d


def ao_box(resolution: int = 32) -> dict:
    """The Cornell box geometry, every surface a two-sided white (ρ = 1) diffuse, no area light, and a constant
    environment of radiance 1: Mitsuba's ``direct`` then renders exactly the cosine-weighted ambient occlusion."""
    d = cornell_box(resolution)
    white = {"type": "twosided", "bsdf": {"type": "diffuse", "reflectance": {"type": "rgb", "value": [1, 1, 1]}}}
    for key in ("white", "red", "green"):
        d[key] = dict(white)
    d["light"].pop("emitter")
    d["environment"] = {"type": "constant", "radiance": {"type": "rgb", "value": [1.0, 1.0, 1.0]}}
    return d


def furnace(resolution: int = 32, albedo=(0.3, 0.5, 0.7)) -> dict:
    """A diffuse sphere (a triangulated ``mi.Mesh``) of albedo ρ inside a constant environment of radiance 1:
    convex, so every scattered ray escapes and the image is ρ wherever the sphere is seen, 1 elsewhere."""
    mi = _mi()
    from ..mesh import generate

    V, F = generate.uv_sphere(1.0, 24, 48)
    mesh = mitsuba_mesh(mi, "sphere", V, F, {"type": "diffuse", "reflectance": {"type": "rgb", "value": list(albedo)}})
    return {
        "type": "scene",
        "sphere": mesh,
        "environment": {"type": "constant", "radiance": {"type": "rgb", "value": [1.0, 1.0, 1.0]}},
        "sensor": {"type": "perspective", "fov": 40.0,
                   "to_world": mi.ScalarTransform4f().look_at(origin=[0, 0, 4], target=[0, 0, 0], up=[0, 1, 0]),
                   "film": {"type": "hdrfilm", "width": int(resolution), "height": int(resolution),
                            "rfilter": {"type": "box"}}},
    }


def mitsuba_mesh(mi, name, V, F, bsdf: dict, emitter: dict | None = None):
    """A ``mi.Mesh`` called ``name`` of vertices ``V`` (n, 3) and triangles ``F`` (m, 3), with the ``bsdf`` dict
    and, if given, an area ``emitter`` dict."""
    props = mi.Properties()
    props["bsdf"] = mi.load_dict(bsdf)
    if emitter is not None:
        props["emitter"] = mi.load_dict(emitter)
    mesh = mi.Mesh(name, len(V), len(F), props)
    params = mi.traverse(mesh)
    params["vertex_positions"] = np.asarray(V, dtype=np.float32).ravel()
    params["faces"] = np.asarray(F, dtype=np.uint32).ravel()
    params.update()
    return mesh


#: The cube [−1, 1]³ as 12 triangles whose normals (counter-clockwise corners) face inward.
_CUBE_CORNERS = np.array([[x, y, z] for x in (-1.0, 1.0) for y in (-1.0, 1.0) for z in (-1.0, 1.0)])
_CUBE_INWARD_FACES = np.array([
    [0, 2, 3], [0, 3, 1],  # x = −1, normal +x
    [4, 5, 7], [4, 7, 6],  # x = +1, normal −x
    [0, 1, 5], [0, 5, 4],  # y = −1, normal +y
    [2, 6, 7], [2, 7, 3],  # y = +1, normal −y
    [0, 4, 6], [0, 6, 2],  # z = −1, normal +z
    [1, 3, 7], [1, 7, 5],  # z = +1, normal −z
])


def glowing_box(resolution: int = 8, albedo: float = 0.6, radiance: float = 0.5) -> dict:
    """The inside of a closed cube [−1, 1]³ whose walls all emit L_e and reflect diffusely with albedo ρ, seen from
    its centre: every ray hits a wall, so a path of k + 1 vertices gathers exactly L_e Σ_{j ≤ k} ρʲ
    (:func:`glowing_box_radiance`) — a closed form for every estimator and depth."""
    mi = _mi()
    box = mitsuba_mesh(mi, "box", _CUBE_CORNERS, _CUBE_INWARD_FACES,
                {"type": "diffuse", "reflectance": {"type": "rgb", "value": [albedo] * 3}},
                {"type": "area", "radiance": {"type": "rgb", "value": [radiance] * 3}})
    return {
        "type": "scene",
        "box": box,
        "sensor": {"type": "perspective", "fov": 60.0,
                   "to_world": mi.ScalarTransform4f().look_at(origin=[0, 0, 0], target=[0, 0, -1], up=[0, 1, 0]),
                   "film": {"type": "hdrfilm", "width": int(resolution), "height": int(resolution),
                            "rfilter": {"type": "box"}}},
    }


def glowing_box_radiance(albedo: float, radiance: float, max_depth: int) -> float:
    """L_e Σ_{j=0}^{max_depth − 1} ρʲ: the exact pixel value of :func:`glowing_box` for paths of ``max_depth``
    vertices (Mitsuba's count)."""
    return float(radiance * sum(albedo**j for j in range(max_depth)))


#: The test scenes by name (the CLI's ``fgraphics render`` accepts these names).
SCENES = {"cornell": cornell_box, "mirror": mirror_box, "lobe": lobe_box, "ao": ao_box, "furnace": furnace,
          "glowing-box": glowing_box}
