"""Scenes from Mitsuba: the camera's rays, the extraction of triangles, materials and emitters, and the errors."""

import numpy as np
import pytest
from numpy.testing import assert_allclose

from fgraphics.rendering import scene as sc

from .mitsuba_setup import mitsuba


def _camera(**kw):
    M = np.eye(4)
    M[2, 3] = 5.0
    return sc.Camera(**{"to_world": M, "x_fov": 90.0, "width": 4, "height": 2, **kw})


@pytest.mark.notes("sec-4.2.2-recursive-ray-tracing")
def test_camera_rays_closed_form():
    # 90° horizontal field of view, aspect 2: the film's corners look along (±1, ±1/2, 1)/‖·‖; the centre along +z
    o, d, length = sc.camera_rays(_camera(), np.array([[0.5, 0.5], [0.0, 0.0], [1.0, 1.0]]))
    assert_allclose(d[0], [0, 0, 1], atol=1e-15)
    assert_allclose(d[1], np.array([1, 0.5, 1]) / 1.5, atol=1e-15)  # film x = 0 is the camera's +x (left)
    assert_allclose(d[2], np.array([-1, -0.5, 1]) / 1.5, atol=1e-15)
    assert_allclose(o[0], [0, 0, 5 + 1e-3], atol=1e-15)  # starts on the near plane
    assert_allclose(length[0], 1e4 - 1e-3)


@pytest.mark.parametrize("width,height", [(32, 32), (48, 20)])
def test_camera_rays_match_mitsuba_sample_ray(width, height):
    mi = mitsuba()
    from fgraphics.rendering import scenes as ms

    d = ms.cornell_box(8)
    d["sensor"]["film"]["width"], d["sensor"]["film"]["height"] = width, height
    d["sensor"]["to_world"] = mi.ScalarTransform4f().look_at(origin=[0.3, 0.2, 3.5], target=[0, -0.1, 0],
                                                             up=[0.1, 1, 0])
    scene = sc.scene_from_mitsuba(d)
    sensor = mi.load_dict(d, optimize=False).sensors()[0]
    u = np.random.default_rng(0).uniform(size=(40, 2))
    o, w, length = sc.camera_rays(scene.camera, u)
    if mi.variant().startswith("scalar"):
        rays = [sensor.sample_ray(0.0, 0.5, mi.Point2f(a, b), mi.Point2f(0.5, 0.5))[0] for a, b in u]
        mo, md, mt = (np.array([np.ravel(getattr(r, k)) for r in rays]) for k in ("o", "d", "maxt"))
    else:
        ray, _ = sensor.sample_ray(0.0, 0.5, mi.Point2f(u[:, 0], u[:, 1]), mi.Point2f(0.5, 0.5))
        mo, md, mt = np.array(ray.o).T, np.array(ray.d).T, np.array(ray.maxt)
    # float32 on Mitsuba's side: ~1e-7 relative in o (‖o‖ ≈ 4), d and the length
    assert_allclose(mo, o, atol=2e-6)
    assert_allclose(md, w, atol=2e-6)
    assert_allclose(np.ravel(mt), length, rtol=2e-6)


def test_cornell_box_extraction():
    mitsuba()
    from fgraphics.rendering import scenes as ms

    s = sc.scene_from_mitsuba(ms.cornell_box(8))
    assert s.shape_ids == ("light", "floor", "ceiling", "back", "green-wall", "red-wall", "small-box", "large-box")
    assert len(s.triangles) == 6 * 2 + 2 * 12 and s.skipped == 0
    assert set(s.kind) == {sc.MATERIALS.index("diffuse")}
    assert_allclose(s.emission[0], [18.387, 13.9873, 6.75357], rtol=1e-6)
    assert not np.any(s.emission[1:]) and not s.has_environment
    light = s.normals[s.shape == 0]
    assert_allclose(light, np.tile([0, -1, 0], (2, 1)), atol=1e-6)  # the light faces down into the box
    assert_allclose(s.areas[s.shape == 0].sum(), 0.46 * 0.38, rtol=1e-6)


def test_materials_and_environment():
    mitsuba(jit_only=True)  # fg_lobe is registered with the JIT variant
    from fgraphics.rendering import scenes as ms

    s = sc.scene_from_mitsuba(ms.lobe_box(8, rho=1.2, exponent=7.0))
    k = s.shape_ids.index("small-box")
    assert sc.MATERIALS[s.kind[k]] == "lobe" and s.exponent[k] == 7.0
    assert_allclose(s.reflectance[k], 1.2)
    s = sc.scene_from_mitsuba(ms.mirror_box(8))
    assert sc.MATERIALS[s.kind[s.shape_ids.index("large-box")]] == "mirror"
    s = sc.scene_from_mitsuba(ms.ao_box(8))
    assert s.two_sided.all() and s.has_environment and len(s.emitters) == 0
    assert_allclose(s.environment, 1.0)


def test_unsupported_plugins_are_named():
    mitsuba()
    from fgraphics.rendering import scenes as ms

    d = ms.cornell_box(8)
    d["ball"] = {"type": "sphere", "radius": 0.2}
    with pytest.raises(sc.UnsupportedScene, match="Sphere"):
        sc.scene_from_mitsuba(d)
    d = ms.cornell_box(8)
    d["white"] = {"type": "roughconductor"}
    with pytest.raises(sc.UnsupportedScene, match="RoughConductor"):
        sc.scene_from_mitsuba(d)
    d = ms.cornell_box(8)
    d["sun"] = {"type": "point", "position": [0, 0.5, 0]}
    with pytest.raises(sc.UnsupportedScene, match="PointLight"):
        sc.scene_from_mitsuba(d)
    with pytest.raises(ValueError, match="source"):
        sc.scene_from_mitsuba(42)


def test_smooth_vertex_normals_are_refused_and_flat_ones_pass():
    # Mitsuba shades with interpolated vertex normals; the reference with face normals: a smooth sphere would
    # render differently, so it is refused by name; rectangles and cubes carry flat vertex normals and pass, and
    # the same sphere loaded with face normals (no vertex normals) passes
    mi = mitsuba()
    from fgraphics.mesh import generate
    from fgraphics.rendering import scenes as ms

    V, F = generate.uv_sphere(0.3, 8, 16)

    def ball(normals):
        props = mi.Properties()
        props["bsdf"] = mi.load_dict({"type": "diffuse"})
        mesh = mi.Mesh("ball", len(V), len(F), props, has_vertex_normals=normals is not None)
        params = mi.traverse(mesh)
        params["vertex_positions"] = V.astype(np.float32).ravel()
        params["faces"] = F.astype(np.uint32).ravel()
        if normals is not None:
            params["vertex_normals"] = normals.astype(np.float32).ravel()
        params.update()
        return mesh

    d = ms.cornell_box(8)
    d["ball"] = ball(V / 0.3)  # the sphere's true normals: up to 15.7° from its facets
    with pytest.raises(sc.UnsupportedScene, match="ball.*smooth vertex normals"):
        sc.scene_from_mitsuba(d)
    d = ms.cornell_box(8)
    d["ball"] = ball(None)
    assert "ball" in sc.scene_from_mitsuba(d).shape_ids
    assert len(sc.scene_from_mitsuba(ms.cornell_box(8)).triangles) == 36  # rectangles and cubes: flat normals


def test_bad_scenes_raise():
    mi = mitsuba()
    from fgraphics.rendering import scenes as ms

    d = ms.cornell_box(8)
    d["light"]["emitter"]["radiance"]["value"] = [float("nan"), 1.0, 1.0]
    with pytest.raises(ValueError, match="radiance"):
        sc.scene_from_mitsuba(d)
    flat = ms.mitsuba_mesh(mi, "flat", np.array([[0, 0, 0], [1, 0, 0], [2, 0, 0.0]]), np.array([[0, 1, 2]]),
                    {"type": "diffuse"}, {"type": "area"})
    d = ms.cornell_box(8)
    d["flat"] = flat
    with pytest.raises(ValueError, match="zero area"):
        sc.scene_from_mitsuba(d)
    d = ms.cornell_box(8)
    d["sliver"] = ms.mitsuba_mesh(mi, "sliver", np.array([[0, 0, 0], [1, 0, 0], [2, 0, 0.0], [0, 1, 0]]),
                           np.array([[0, 1, 2], [0, 1, 3]]), {"type": "diffuse"})
    s = sc.scene_from_mitsuba(d)
    assert s.skipped == 1 and len(s.triangles) == 37  # the collinear triangle is dropped and counted


def test_camera_and_scene_validation():
    with pytest.raises(ValueError, match="x_fov"):
        _camera(x_fov=180.0)
    with pytest.raises(ValueError, match="width"):
        _camera(width=0)
    with pytest.raises(ValueError, match="far_clip"):
        _camera(near_clip=2.0, far_clip=1.0)
    with pytest.raises(ValueError, match="position"):
        sc.camera_rays(_camera(), np.array([[1.5, 0.5]]))
    tri = np.array([[[0, 0, 0], [1, 0, 0], [0, 1, 0.0]]])
    good = dict(triangles=tri, shape=[0], shape_ids=("a",), kind=[0], reflectance=[[0.5] * 3], exponent=[0.0],
                two_sided=[False], emission=[[0.0] * 3], environment=[0.0] * 3, camera=_camera())
    sc.Scene(**good)
    with pytest.raises(ValueError, match="degenerate"):
        sc.Scene(**{**good, "triangles": np.zeros((1, 3, 3))})
    with pytest.raises(ValueError, match="albedo"):
        sc.Scene(**{**good, "reflectance": [[1.5] * 3]})
    with pytest.raises(ValueError, match="finite"):
        sc.Scene(**{**good, "environment": [np.nan, 0, 0]})
