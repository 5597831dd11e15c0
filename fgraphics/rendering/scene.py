"""Scenes for the numpy reference renderer: triangles, materials, emitters and a pinhole camera (§4.1.3, §4.2),
built from a Mitsuba 3 scene so the reference and Mitsuba render the same thing.

Conventions
-----------
* World space, right-handed, column vectors. A triangle (p0, p1, p2) has the geometric normal
  n̂ = (p1 − p0) × (p2 − p0) / ‖·‖ — Mitsuba's face normal; shading uses it. Smooth vertex normals are not
  interpolated, so :func:`scene_from_mitsuba` refuses a mesh whose vertex normals leave its faces' by more than
  :data:`FLAT_NORMALS_ATOL` (load it with ``face_normals=true``); flat ones (rectangles, cubes) pass.
* Materials (per shape): ``diffuse`` (f_r = ρ/π), ``mirror`` (ρ δ(ω_r − R(ω_i)) / cos θ_i, E4.1-1) and ``lobe``
  (the notes' ρ (R(ω_i)·ω_r)ⁿ, Def 4.1.6). A surface reflects only on its front side (n̂·ω_r > 0, as Mitsuba's
  one-sided BSDFs) unless ``two_sided``; area emitters emit only on their front side.
* Camera: Mitsuba's ``perspective`` sensor. Film position (s_x, s_y) ∈ [0, 1]² (x to the right, y down; pixel
  (i, j) covers [i, i + 1]/W × [j, j + 1]/H) maps to the camera-space direction
  d ∝ (tan(x_fov/2) (1 − 2 s_x), tan(x_fov/2) (1 − 2 s_y) / a, 1), a = W/H, the camera looking along +z with +y
  up (so +x points left). The world ray starts at the near plane: o = c + (near / d_z) d_world, and ends at the
  far plane, as ``sensor.sample_ray`` does.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from .. import _validate as v
from .._linalg import bounding_box

__all__ = ["Camera", "Scene", "MATERIALS", "scene_from_mitsuba", "camera_rays", "UnsupportedScene"]

#: Material kinds, indexed by ``Scene.kind``.
MATERIALS = ("diffuse", "mirror", "lobe")


class UnsupportedScene(ValueError):
    """The Mitsuba scene uses a plugin (or a parameter of one) the numpy reference does not implement."""


@dataclass(frozen=True)
class Camera:
    """A pinhole camera: camera-to-world ``to_world`` (4 × 4), horizontal field of view ``x_fov`` in degrees,
    film ``width`` × ``height`` pixels, near and far clip distances."""

    to_world: np.ndarray
    x_fov: float
    width: int
    height: int
    near_clip: float = 1e-3
    far_clip: float = 1e4

    def __post_init__(self):
        M = v.finite_array(self.to_world, "to_world")
        if M.shape != (4, 4) or not np.allclose(M[3], [0, 0, 0, 1]):
            raise ValueError(f"to_world: expected an affine 4 × 4 matrix, got shape {M.shape}")
        fov = v.finite_scalar(self.x_fov, "x_fov")
        if not 0 < fov < 180:
            raise ValueError(f"x_fov: expected 0 < x_fov < 180 degrees, got {fov}")
        for name in ("width", "height"):
            n = getattr(self, name)
            if isinstance(n, bool) or not isinstance(n, (int, np.integer)) or n < 1:
                raise ValueError(f"{name}: expected a positive number of pixels, got {n!r}")
        near, far = v.positive_scalar(self.near_clip, "near_clip"), v.positive_scalar(self.far_clip, "far_clip")
        if far <= near:
            raise ValueError(f"far_clip: expected far_clip > near_clip, got {far} ≤ {near}")
        object.__setattr__(self, "to_world", M)


@dataclass(frozen=True)
class Scene:
    """Triangles with per-shape materials and emission, an optional constant environment, and a camera.

    ``triangles`` (T, 3, 3) holds each triangle's corners; ``shape`` (T,) the index of its shape in ``shape_ids``;
    per shape: ``kind`` (index into :data:`MATERIALS`), ``reflectance`` (S, 3) — the albedo ρ, or the lobe's ρ in
    sr⁻¹ —, ``exponent`` (S,) the lobe's n, ``two_sided`` (S,), ``emission`` (S, 3) the radiance of an area
    emitter (0 if none). ``environment`` (3,) is the radiance of a constant environment (0 if none).
    ``skipped`` counts the degenerate (zero-area) triangles dropped while building.
    """

    triangles: np.ndarray
    shape: np.ndarray
    shape_ids: tuple[str, ...]
    kind: np.ndarray
    reflectance: np.ndarray
    exponent: np.ndarray
    two_sided: np.ndarray
    emission: np.ndarray
    environment: np.ndarray
    camera: Camera
    skipped: int = 0

    def __post_init__(self):
        tri = v.finite_array(self.triangles, "triangles")
        if tri.ndim != 3 or tri.shape[1:] != (3, 3) or len(tri) == 0:
            raise ValueError(f"triangles: expected a (T, 3, 3) array with T ≥ 1, got shape {tri.shape}")
        S = len(self.shape_ids)
        shape = np.asarray(self.shape, dtype=np.int64)
        if shape.shape != (len(tri),) or shape.min() < 0 or shape.max() >= S:
            raise ValueError("shape: expected one shape index in [0, S) per triangle")
        _, size = bounding_box(tri.reshape(-1, 3))  # normals at size 1: no under/overflow of the cross products
        cross = np.cross((tri[:, 1] - tri[:, 0]) / size, (tri[:, 2] - tri[:, 0]) / size)
        double_area = np.linalg.norm(cross, axis=1)
        v.nonzero_where(double_area > 0, "triangles: a degenerate (zero-area) triangle; scene_from_mitsuba skips "
                                         "and counts them")
        kind = np.asarray(self.kind, dtype=np.int64)
        if kind.shape != (S,) or np.any((kind < 0) | (kind >= len(MATERIALS))):
            raise ValueError(f"kind: expected one of {MATERIALS} (as an index) per shape")
        rho = v.finite_array(self.reflectance, "reflectance").reshape(S, 3)
        if np.any(rho < 0) or np.any((rho > 1) & (kind != MATERIALS.index("lobe"))[:, None]):
            raise ValueError("reflectance: expected an albedo in [0, 1] (a lobe's ρ may exceed 1, in sr⁻¹)")
        exponent = v.finite_array(self.exponent, "exponent").reshape(S)
        if np.any(exponent < 0):
            raise ValueError("exponent: expected lobe exponents n ≥ 0")
        emission = v.finite_array(self.emission, "emission").reshape(S, 3)
        environment = v.finite_array(self.environment, "environment").reshape(3)
        if np.any(emission < 0) or np.any(environment < 0):
            raise ValueError("emission, environment: expected radiance ≥ 0")
        for name, value in (("triangles", tri), ("shape", shape), ("kind", kind), ("reflectance", rho),
                            ("exponent", exponent), ("emission", emission), ("environment", environment),
                            ("two_sided", np.asarray(self.two_sided, dtype=bool).reshape(S))):
            object.__setattr__(self, name, value)
        object.__setattr__(self, "normals", cross / double_area[:, None])
        object.__setattr__(self, "areas", double_area / 2 * size * size)

    @property
    def emitters(self) -> np.ndarray:
        """Indices of the emissive triangles."""
        return np.flatnonzero(np.any(self.emission[self.shape] > 0, axis=1))

    @property
    def has_environment(self) -> bool:
        return bool(np.any(self.environment > 0))

def camera_rays(camera: Camera, position) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """World-space rays (origin, unit direction, length) through film positions ``position`` (..., 2) ∈ [0, 1]².

    Notes: §4.2.2 (the primary rays of ray tracing). Conventions in the module docstring; equal to Mitsuba's
    ``PerspectiveCamera.sample_ray`` to float32 precision (tests/rendering/test_scene.py).

    Parameters
    ----------
    camera : Camera
        The scene's perspective camera.
    position : (..., 2) array
        Film positions in [0, 1]².

    Returns
    -------
    (origins, directions, lengths) : (..., 3), (..., 3) and (...) arrays
    """
    s = v.vectors(position, "position", 2)
    if np.any((s < 0) | (s > 1)):
        raise ValueError("position: expected film positions in [0, 1]²")
    tan_x = np.tan(np.radians(camera.x_fov) / 2)
    aspect = camera.width / camera.height
    d_cam = np.stack([tan_x * (1 - 2 * s[..., 0]), tan_x * (1 - 2 * s[..., 1]) / aspect, np.ones(s.shape[:-1])], -1)
    d_cam /= np.linalg.norm(d_cam, axis=-1, keepdims=True)
    R, c = camera.to_world[:3, :3], camera.to_world[:3, 3]
    d = d_cam @ R.T
    d /= np.linalg.norm(d, axis=-1, keepdims=True)
    near = camera.near_clip / d_cam[..., 2]
    far = camera.far_clip / d_cam[..., 2]
    return c + near[..., None] * d, d, far - near


# ---------------------------------------------------------------------------------------------- from Mitsuba


def _mitsuba():
    try:
        import mitsuba as mi
    except ImportError as exc:
        raise ImportError("scene_from_mitsuba needs Mitsuba 3: pip install 'fgraphics[oracles]'") from exc
    if mi.variant() is None:
        mi.set_variant("scalar_rgb")
    return mi


def _scalar(x) -> float:
    """A Mitsuba scalar (a Python number, or a one-lane drjit array in the JIT variants) as a float."""
    return float(np.asarray(x, dtype=np.float64).reshape(-1)[0])


def _rgb(params, key: str, owner: str) -> np.ndarray:
    if key not in params:
        raise UnsupportedScene(f"{owner}: '{key}' is not a constant colour (textures are not supported); "
                               f"it has {sorted(params.keys())}")
    value = np.asarray(params[key], dtype=np.float64).reshape(-1)
    return np.broadcast_to(value, 3).astype(np.float64) if value.size in (1, 3) else value


def _material(mi, bsdf, owner: str) -> tuple[int, np.ndarray, float, bool]:
    """(kind, ρ, n, two_sided) of a Mitsuba BSDF."""
    lobe = getattr(bsdf, "fgraphics_lobe", None)  # the fast path's fg_lobe plugin: (ρ, n, two_sided)
    if lobe is not None:
        rho, n, two_sided = lobe
        return MATERIALS.index("lobe"), np.full(3, float(rho)), float(n), bool(two_sided)
    name, prefix, two_sided = bsdf.class_name(), "", False
    params = mi.traverse(bsdf)
    if name in ("TwoSided", "TwoSidedBRDF"):
        if any(k.startswith("brdf_1.") for k in params.keys()):
            raise UnsupportedScene(f"{owner}: a twosided BSDF with different front and back BSDFs")
        # Mitsuba names the wrapped BSDF only in the string form: "TwoSided[ brdf[0] = SmoothDiffuse[ ..."
        name, prefix, two_sided = str(bsdf).split("brdf[0] = ", 1)[1].split("[", 1)[0].strip(), "brdf_0.", True
    if name == "SmoothDiffuse":
        return MATERIALS.index("diffuse"), _rgb(params, prefix + "reflectance.value", owner), 0.0, two_sided
    if name == "SmoothConductor":
        eta, k = _rgb(params, prefix + "eta.value", owner), _rgb(params, prefix + "k.value", owner)
        if np.any(eta != 0) or np.any(k != 1):
            raise UnsupportedScene(f"{owner}: a conductor with Fresnel reflectance (eta = {eta}, k = {k}); only "
                                   "material='none' (a perfect mirror) is supported")
        return (MATERIALS.index("mirror"), _rgb(params, prefix + "specular_reflectance.value", owner), 0.0,
                two_sided)
    raise UnsupportedScene(f"{owner}: BSDF plugin {name!r} is not supported (diffuse, twosided diffuse, "
                           "conductor with material='none', fg_lobe)")


def _emission(mi, emitter, owner: str) -> np.ndarray:
    name = emitter.class_name()
    if name not in ("AreaLight", "ConstantBackgroundEmitter"):
        raise UnsupportedScene(f"{owner}: emitter plugin {name!r} is not supported (area, constant)")
    L = _rgb(mi.traverse(emitter), "radiance.value", owner)
    if not np.all(np.isfinite(L)) or np.any(L < 0):
        raise ValueError(f"{owner}: expected a finite radiance ≥ 0, got {L}")
    return L


#: The largest angle (radians) between a vertex normal and its face's normal that still counts as flat shading.
FLAT_NORMALS_ATOL = 1e-4


def _check_flat(owner: str, corner_normals: np.ndarray, face_normals: np.ndarray) -> None:
    """Refuse smooth shading: Mitsuba interpolates vertex normals, the reference shades with face normals, so the
    two would render different images (rectangles and cubes carry flat vertex normals, which pass)."""
    n = corner_normals / np.maximum(np.linalg.norm(corner_normals, axis=-1, keepdims=True), 1e-300)
    cos = np.clip(np.einsum("fkc,fc->fk", n, face_normals), -1.0, 1.0)  # a flipped normal is not flat shading
    worst = float(np.degrees(np.arccos(cos.min())))
    if worst > np.degrees(FLAT_NORMALS_ATOL):
        raise UnsupportedScene(f"{owner}: smooth vertex normals (up to {worst:.3g}° from the faces'), which Mitsuba "
                               "interpolates; the numpy reference shades with face normals — load the mesh with "
                               "face_normals=true")


def scene_from_mitsuba(source) -> Scene:
    """The numpy :class:`Scene` of a Mitsuba scene (a ``mi.Scene``, a scene dict, or an XML file's path).

    Notes: §4.2, §4.2.2 (the scene S of the rendering equation and of scene.intersect). Dicts and files are loaded with ``optimize=False`` (the
    default merges shapes that share a BSDF and loses their ids). Meshes (``rectangle``, ``cube``, ``obj``,
    ``ply``, ``mi.Mesh``) are supported; analytic shapes (``sphere``, ``disk``, ...), textures, other BSDFs and
    emitters raise :class:`UnsupportedScene` naming the plugin. Degenerate triangles are dropped and counted in
    ``Scene.skipped``; an emitter with no area left raises ``ValueError``.

    Parameters
    ----------
    source : mitsuba.Scene, dict or path
        A loaded scene, a scene dict, or an XML file.

    Returns
    -------
    Scene
        Triangles, materials, emitters and the camera (``UnsupportedScene`` names what cannot be converted).
    """
    mi = _mitsuba()
    if isinstance(source, (str, Path)):
        scene = mi.load_file(str(source), optimize=False)
    elif isinstance(source, dict):
        scene = mi.load_dict(source, optimize=False)
    elif isinstance(source, mi.Scene):
        scene = source
    else:
        raise ValueError(f"source: expected a mi.Scene, a scene dict or an XML path, got {type(source).__name__}")
    triangles, shape_of, ids, kinds, rhos, exponents, sides, emissions = [], [], [], [], [], [], [], []
    skipped = 0
    for s, shape in enumerate(scene.shapes()):
        owner = f"shape {shape.id()!r}"
        if not shape.is_mesh():
            raise UnsupportedScene(f"{owner}: shape plugin {shape.class_name()!r} is not a triangle mesh "
                                   "(use rectangle, cube, obj, ply or a mi.Mesh)")
        p = np.asarray(shape.vertex_positions_buffer(), dtype=np.float64).reshape(-1, 3)
        f = np.asarray(shape.faces_buffer(), dtype=np.int64).reshape(-1, 3)
        tri = p[f]
        cross = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
        area = np.linalg.norm(cross, axis=1) / 2
        keep = area > 1e-12 * max(1.0, float(np.max(np.abs(p)))) ** 2
        if shape.has_vertex_normals() and np.any(keep):
            _check_flat(owner, np.asarray(shape.vertex_normals_buffer(), dtype=np.float64).reshape(-1, 3)[f[keep]],
                        cross[keep] / (2 * area[keep, None]))
        skipped += int(np.count_nonzero(~keep))
        L = _emission(mi, shape.emitter(), owner) if shape.is_emitter() else np.zeros(3)
        if np.any(L > 0) and not np.any(keep):
            raise ValueError(f"{owner}: an emitter with zero area")
        kind, rho, n, two = _material(mi, shape.bsdf(), owner)
        triangles.append(tri[keep])
        shape_of.append(np.full(int(keep.sum()), s))
        ids.append(shape.id())
        kinds.append(kind), rhos.append(rho), exponents.append(n), sides.append(two), emissions.append(L)
    environment = np.zeros(3)
    for emitter in scene.emitters():
        if emitter.class_name() == "AreaLight":
            continue
        environment = environment + _emission(mi, emitter, f"emitter {emitter.id()!r}")
    sensor = scene.sensors()[0]
    if sensor.class_name() != "PerspectiveCamera":
        raise UnsupportedScene(f"sensor plugin {sensor.class_name()!r} is not supported (perspective)")
    params = mi.traverse(sensor)
    if any(_scalar(params[k]) != 0 for k in ("principal_point_offset_x", "principal_point_offset_y")):
        raise UnsupportedScene("perspective: a principal point offset is not supported")
    width, height = (int(x) for x in sensor.film().size())
    to_world = np.asarray(sensor.world_transform().matrix, dtype=np.float64).reshape(4, 4)
    camera = Camera(to_world, _scalar(params["x_fov"]), width, height, _scalar(sensor.near_clip()),
                    _scalar(sensor.far_clip()))
    if not triangles or sum(len(t) for t in triangles) == 0:
        raise ValueError("scene: no triangles to render")
    return Scene(np.concatenate(triangles), np.concatenate(shape_of), tuple(ids), np.array(kinds),
                 np.array(rhos), np.array(exponents), np.array(sides), np.array(emissions), environment, camera,
                 skipped)
