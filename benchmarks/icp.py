"""icp_iteration: ten point-to-point ICP iterations (Notes §2.2.1) from a 10° / 5% start, on pymeshlab's bunny
(28k vertices) and range scan (85k points) — anchor Open3D's ``registration_icp`` (the ``anchors`` extra, which
``make bench`` installs with Debian's libusb-1.0 that Open3D needs to import; without it these benchmarks are
skipped), libigl's and pymeshlab's ICP for comparison. Open3D's point clouds are converted from numpy once, at the
warm-up call (conversions timed on neither side); pymeshlab's timing includes building its MeshSet.

Every implementation runs exactly ten iterations: uniform weights, no early stop (ours: ``threshold=-1``,
``relative_tolerance=0``; Open3D: relative criteria 0). libigl and pymeshlab sample the source (all its points
here) and match against the target *mesh*, so they do different work per iteration; Open3D and ours find the
same nearest vertices and return the same transform: every run checks it (``transform_difference`` ≤ 1e-12, the
rounding of sums taken in another order).

icp_point_to_plane: ten point-to-plane iterations on the same starts, the target's area-weighted vertex normals
given to both, against Open3D's ``TransformationEstimationPointToPlane``. Its step linearises about the origin and
composes Euler angles, ours about the centroid with the exact rotation, so the iterations differ; both reach the
exact registration within ten, and the final transforms are checked to agree to 1e-12 (measured ~1e-16).
"""

import contextlib
import os
import sys

import numpy as np

from fgraphics import icp, quaternion
from fgraphics.fast import icp as fast_icp
from fgraphics.rigid import RigidTransform

from . import Benchmark, Implementation, requires

ITERATIONS = 10


@contextlib.contextmanager
def _native_stdout_silenced():
    """pymeshlab's ICP prints its progress from C++ to file descriptor 1: send it to /dev/null meanwhile."""
    sys.stdout.flush()
    saved = os.dup(1)
    try:
        with open(os.devnull, "w") as null:
            os.dup2(null.fileno(), 1)
            yield
    finally:
        os.dup2(saved, 1)
        os.close(saved)


def _meshes_available():
    for module in ("pymeshlab", "trimesh"):
        ok, why = requires(module)()
        if not ok:
            return ok, why
    return True, ""


def _setup(name):
    def setup():
        from fgraphics.mesh import io

        V, F = io.load_mesh(io.sample_mesh_path(name))
        used = np.unique(F)  # range scans hold points in no triangle
        remap = np.full(len(V), -1)
        remap[used] = np.arange(len(used))
        V, F = V[used], remap[F]
        return V, F, moved(V)

    return setup


def moved(V):
    """The target: V turned by 10° about its centroid and shifted by 5% of its extent (the benchmarks' start)."""
    c = V.mean(0)
    R = quaternion.matrix_from_quaternion(quaternion.quaternion_from_axis_angle([1.0, 2.0, 0.5], np.radians(10)))
    return RigidTransform(R, c - R @ c + 0.05 * np.ptp(V, axis=0))(V)


def _with_normals(setup):
    """The setup and the target's unit vertex normals (area-weighted, :func:`fgraphics.mesh.normals.
    vertex_normals`), which both point-to-plane implementations are given."""

    def with_normals():
        from fgraphics.mesh import normals

        V, F, Q = setup()
        return V, F, Q, normals.vertex_normals(Q, F)

    return with_normals


def _ours_point_to_plane(solver):
    def run(V, F, Q, N):
        return solver(V, Q, method="point-to-plane", target_normals=N, weights="uniform",
                      max_iterations=ITERATIONS, threshold=-1.0, relative_tolerance=0.0)

    return run


def _ours(solver):
    def run(V, F, Q):
        return solver(V, Q, weights="uniform", max_iterations=ITERATIONS, threshold=-1.0, relative_tolerance=0.0)

    return run


_CLOUDS: dict[int, tuple] = {}


def _cloud(X):
    """X as an Open3D point cloud, converted once (at the warm-up call), so that conversions are timed on neither
    side: ours take the numpy arrays as they are."""
    import open3d as o3d

    if id(X) not in _CLOUDS:
        _CLOUDS[id(X)] = (X, o3d.geometry.PointCloud(o3d.utility.Vector3dVector(X)))  # X kept: its id stays valid
    return _CLOUDS[id(X)][1]


def _open3d_icp(V, Q, estimation):
    import open3d as o3d

    reg = o3d.pipelines.registration
    criteria = reg.ICPConvergenceCriteria(relative_fitness=0.0, relative_rmse=0.0, max_iteration=ITERATIONS)
    diagonal = float(np.linalg.norm(np.ptp(Q, axis=0)))
    return reg.registration_icp(_cloud(V), _cloud(Q), diagonal, np.eye(4), estimation, criteria).transformation


def _open3d(V, F, Q):
    import open3d as o3d

    return _open3d_icp(V, Q, o3d.pipelines.registration.TransformationEstimationPointToPoint())


def _open3d_point_to_plane(V, F, Q, N):
    import open3d as o3d

    target = _cloud(Q)
    if not target.has_normals():
        target.normals = o3d.utility.Vector3dVector(N)
    return _open3d_icp(V, Q, o3d.pipelines.registration.TransformationEstimationPointToPlane())


def _libigl(V, F, Q):
    import igl

    return igl.iterative_closest_point(V, F, Q, F, num_samples=len(V), max_iters=ITERATIONS)


def _pymeshlab(V, F, Q):
    import pymeshlab

    ms = pymeshlab.MeshSet()
    ms.add_mesh(pymeshlab.Mesh(Q, F.astype(np.int32)))
    ms.add_mesh(pymeshlab.Mesh(V, F.astype(np.int32)))
    with _native_stdout_silenced():
        ms.compute_matrix_by_icp_between_meshes(referencemesh=0, sourcemesh=1, samplenum=len(V),
                                                mindistabs=float(np.linalg.norm(np.ptp(Q, axis=0))),
                                                trgdistabs=0.0, maxiternum=ITERATIONS, passhifilter=1.0)
    return ms.mesh(1).transform_matrix()


def transform_difference(ours, open3d, args) -> float:
    """max |R − R_open3d| and max |t − t_open3d| / D (D the target's bounding-box diagonal) after the same ten
    iterations: both find the same nearest vertices each iteration, so only the rounding of the sums differs."""
    Q = args[2]
    T, T_o3d = ours.transform.matrix(), np.asarray(open3d)
    diagonal = float(np.linalg.norm(np.ptp(Q, axis=0)))
    return max(float(np.max(np.abs(T[:3, :3] - T_o3d[:3, :3]))),
               float(np.max(np.abs(T[:3, 3] - T_o3d[:3, 3]))) / diagonal)


def implementations():
    return (
        Implementation("open3d", "anchor", _open3d, requires("open3d")),
        Implementation("fgraphics", "ours", _ours(icp.icp)),
        Implementation("fgraphics.fast", "ours", _ours(fast_icp.icp), requires("pynanoflann")),
        Implementation("libigl", "anchor", _libigl, requires("igl")),
        Implementation("pymeshlab", "anchor", _pymeshlab, requires("pymeshlab")),
    )


def point_to_plane_implementations():
    return (
        Implementation("open3d", "anchor", _open3d_point_to_plane, requires("open3d")),
        Implementation("fgraphics", "ours", _ours_point_to_plane(icp.icp)),
        Implementation("fgraphics.fast", "ours", _ours_point_to_plane(fast_icp.icp), requires("pynanoflann")),
    )


BENCHMARKS = (
    Benchmark("icp_iteration", 28088, _setup("bunny.obj"), implementations(),
              f"{ITERATIONS} point-to-point iterations, bunny (28k vertices)", _meshes_available,
              agreement=transform_difference, agreement_tolerance=1e-12),
    Benchmark("icp_iteration_scan", 85182, _setup("rangemaps/face000.ply"), implementations(),
              f"{ITERATIONS} point-to-point iterations, range scan face000 (85k points)", _meshes_available,
              agreement=transform_difference, agreement_tolerance=1e-12),
    # Open3D linearises about the origin and composes its Euler angles, we about the centroid with the exact
    # rotation: the steps differ, but from this start both reach the exact registration (measured 1e-16) within
    # ten iterations, so the final transforms must agree to rounding
    Benchmark("icp_point_to_plane", 28088, _with_normals(_setup("bunny.obj")), point_to_plane_implementations(),
              f"{ITERATIONS} point-to-plane iterations, bunny (28k vertices)", _meshes_available,
              agreement=transform_difference, agreement_tolerance=1e-12),
    Benchmark("icp_point_to_plane_scan", 85182, _with_normals(_setup("rangemaps/face000.ply")),
              point_to_plane_implementations(),
              f"{ITERATIONS} point-to-plane iterations, range scan face000 (85k points)", _meshes_available,
              agreement=transform_difference, agreement_tolerance=1e-12),
)
