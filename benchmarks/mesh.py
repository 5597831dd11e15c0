"""Mesh operators on pymeshlab's bunny upsampled twice (449k vertices, 898k faces; Notes §1.6.1):
cotangent_laplacian, mass_voronoi, gaussian_curvature (angle deficit), mean_curvature — the reference against
libigl (the anchor) and, for the curvatures, pymeshlab's discrete curvature filter."""

import numpy as np

from fgraphics import fast
from fgraphics.fast import mesh as fast_mesh
from fgraphics.mesh import curvature, laplacian

from . import Benchmark, Implementation, requires

SIZE = 449_378


def _available():
    for module in ("pymeshlab", "trimesh", "igl"):
        ok, why = requires(module)()
        if not ok:
            return ok, why
    return True, ""


def setup():
    import igl

    from fgraphics.mesh import io

    V, F = io.load_mesh(io.sample_mesh_path("bunny.obj"))
    return igl.upsample(V, F, 2)


def _igl(name):
    def run(V, F):
        import igl

        if name == "cot":
            return igl.cotmatrix(V, F)
        if name == "mass":
            return igl.massmatrix(V, F, igl.MASSMATRIX_TYPE_VORONOI)
        if name == "gauss":
            return igl.gaussian_curvature(V, F)
        C, M = igl.cotmatrix(V, F), igl.massmatrix(V, F, igl.MASSMATRIX_TYPE_VORONOI)
        return 0.5 * np.linalg.norm((C @ V) / M.diagonal()[:, None], axis=1)

    return run


def _pymeshlab(kind):
    def run(V, F):
        import pymeshlab

        ms = pymeshlab.MeshSet()
        ms.add_mesh(pymeshlab.Mesh(V, F.astype(np.int32)))
        ms.compute_scalar_by_discrete_curvature_per_vertex(curvaturetype=kind)
        return ms.current_mesh().vertex_scalar_array()

    return run


def _bench(name, ours, fast_ours, anchor, extra=()):
    return Benchmark(name, SIZE, setup, (Implementation("libigl", "anchor", anchor, requires("igl")),
                                         Implementation("fgraphics", "ours", ours),
                                         Implementation("fgraphics.fast", "ours", fast_ours, fast.available), *extra),
                     f"{name} on the twice-upsampled bunny", _available, memory=True)


def _interior(module):
    return lambda V, F: module.angle_defect(V, F, boundary="interior")


def _unsigned(module):
    return lambda V, F: module.mean_curvature(V, F, signed=False)


BENCHMARKS = (
    _bench("cotangent_laplacian", laplacian.cotangent_laplacian, fast_mesh.cotangent_laplacian, _igl("cot")),
    _bench("mass_voronoi", laplacian.mass_matrix, fast_mesh.mass_matrix, _igl("mass")),
    _bench("gaussian_curvature", _interior(curvature), _interior(fast_mesh), _igl("gauss"),
           (Implementation("pymeshlab", "anchor", _pymeshlab("Gaussian Curvature"), requires("pymeshlab")),)),
    _bench("mean_curvature", _unsigned(curvature), _unsigned(fast_mesh), _igl("mean"),
           (Implementation("pymeshlab", "anchor", _pymeshlab("Mean Curvature"), requires("pymeshlab")),)),
)
