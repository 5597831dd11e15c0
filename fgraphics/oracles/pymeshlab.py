"""pymeshlab oracles for §1.6, Def 2.1.3 and §2.1.4: topological measures, discrete curvature, self-intersecting
faces and the MLS projection ``compute_mls_projection_apss``.

Conventions at the boundary: pymeshlab's ``get_topological_measures()`` counts the edges of a non-manifold edge
its own way (the fin's χ is not its domain)."""

from __future__ import annotations

import functools
import signal
import subprocess
import sys

import numpy as np

from .conventions import mesh_arrays


def curvature(V, F, kind: str) -> np.ndarray:
    """pymeshlab's per-vertex discrete curvature ``kind`` ("Gaussian Curvature", "Mean Curvature"; VCG, float32)."""
    import pymeshlab

    ms = pymeshlab.MeshSet()
    ms.add_mesh(pymeshlab.Mesh(V, F.astype(np.int32)))
    ms.compute_scalar_by_discrete_curvature_per_vertex(curvaturetype=kind)
    return np.asarray(ms.current_mesh().vertex_scalar_array(), dtype=np.float64)


def angle_defect(case):
    """pymeshlab's pointwise discrete Gaussian curvature (VCG's ``MeanAndGaussian``: float32, our rule
    ``"pymeshlab"`` at the boundary, over Meyer's mixed area) times the mixed area — libigl's Voronoi
    ``massmatrix`` (Meyer et al.'s mixed area), not ours: the integrated Θ(v)."""
    import igl

    V, F = mesh_arrays(case)
    area = igl.massmatrix(V, F, igl.MASSMATRIX_TYPE_VORONOI).diagonal()
    return curvature(V, F, "Gaussian Curvature") * area


def mean_curvature(V, F):
    """pymeshlab's discrete mean curvature, negated: VCG takes ‖Δx‖/2 with the sign + where Δx points along its
    vertex normal, the opposite of our H = ½ Δx · n̂; float32 inside. (Not a registry oracle: the registry
    item is the vector Δx; tests compare the magnitudes.)"""
    return -curvature(np.asarray(V, dtype=np.float64), np.asarray(F), "Mean Curvature")


def _mesh_set(case):
    """A MeshSet holding the case's mesh: ``F`` from the inputs, the positions from ``data["V"]``."""
    import pymeshlab

    ms = pymeshlab.MeshSet()
    V = np.asarray(case.data["V"], dtype=np.float64)
    ms.add_mesh(pymeshlab.Mesh(V, np.asarray(case.inputs["F"], dtype=np.int32)))
    return ms


def non_manifold_vertices(case):
    """The vertices ``compute_selection_by_non_manifold_per_vertex`` selects."""
    ms = _mesh_set(case)
    ms.compute_selection_by_non_manifold_per_vertex()
    return np.flatnonzero(ms.current_mesh().vertex_selection_array())


def euler_characteristic(case):
    """χ = V − E + F from ``get_topological_measures()``, the unreferenced vertices left out."""
    m = _mesh_set(case).get_topological_measures()
    return m["vertices_number"] - m["unreferenced_vertices"] - m["edges_number"] + m["faces_number"]


def self_intersecting_faces(case):
    """pymeshlab's ``compute_selection_by_self_intersections_per_face`` (vcglib's ``Clean::SelfIntersections``):
    a 0/1 flag per face."""
    import pymeshlab

    V, F = mesh_arrays(case)
    ms = pymeshlab.MeshSet()
    ms.add_mesh(pymeshlab.Mesh(V, F.astype(np.int32)))
    ms.compute_selection_by_self_intersections_per_face()
    return ms.current_mesh().face_selection_array().astype(np.float64)


_PROBE = """
import numpy as np
from fgraphics.oracles.pymeshlab import mls_project
k = np.arange(200) + 0.5
z, phi = 1 - 2 * k / 200, np.pi * (1 + 5**0.5) * k
S = np.stack([np.sqrt(1 - z * z) * np.cos(phi), np.sqrt(1 - z * z) * np.sin(phi), z], -1)
mls_project(S, S, 1.05 * S[:3])
"""


def mls_project(points, normals, r) -> np.ndarray:
    """APSS projection of the query points r onto the surface of the samples ``points`` with ``normals``."""
    import pymeshlab

    ms = pymeshlab.MeshSet()
    ms.add_mesh(pymeshlab.Mesh(np.asarray(points, dtype=np.float64), v_normals_matrix=np.asarray(normals)))
    r = np.atleast_2d(np.asarray(r, dtype=np.float64))
    ms.add_mesh(pymeshlab.Mesh(r, v_normals_matrix=r / np.linalg.norm(r, axis=1, keepdims=True)))
    ms.compute_mls_projection_apss(controlmesh=0, proxymesh=1)
    return ms.mesh(1).vertex_matrix()


def mls_apss(case):
    """The registry's MLS sphere case through APSS: the samples lie on the unit sphere, so their normals are
    the points themselves."""
    points = np.asarray(case.inputs["points"], dtype=np.float64)
    out = mls_project(points, points, case.inputs["r"])
    return out.reshape(np.shape(case.inputs["r"]))


@functools.lru_cache(maxsize=None)
def unavailable() -> str | None:
    """Why the APSS oracle cannot run here (its filter crashes a probe process), or None."""
    try:
        done = subprocess.run([sys.executable, "-c", _PROBE], capture_output=True, text=True, timeout=120)
    except subprocess.TimeoutExpired:
        return "pymeshlab's compute_mls_projection_apss did not finish its probe within 120 s"
    if done.returncode < 0:
        return (f"pymeshlab's compute_mls_projection_apss killed its probe process "
                f"({signal.Signals(-done.returncode).name}); known to crash, so not run")
    if done.returncode != 0:
        last = done.stderr.strip().splitlines()[-1] if done.stderr.strip() else f"exit code {done.returncode}"
        return f"pymeshlab's APSS probe failed: {last}"
    return None
