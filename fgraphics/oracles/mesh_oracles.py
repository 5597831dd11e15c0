"""Oracles for §1.6.1, Def 2.1.3 and §2.1.4: libigl (cotmatrix, massmatrix, gaussian_curvature, adjacency,
is_edge_manifold, is_vertex_manifold, euler_characteristic), pymeshlab (topological measures, discrete
curvature, self-intersecting faces) and the analytic sphere for MLS.

Conventions at the boundary: libigl's ``cotmatrix`` is our stiffness C (negative semi-definite, ½ cot); its
``gaussian_curvature`` is the angle deficit 2π − Σθ at every vertex (our ``boundary="interior"``);
``is_edge_manifold``'s last output BE is True on *manifold* edges; ``is_vertex_manifold`` is True on manifold
vertices and also on vertices in no face. pymeshlab's ``get_topological_measures()`` counts non-manifold edges and
vertices its own way (a vertex joining two fans counts once).
"""

from __future__ import annotations

import numpy as np


def _VF(case):
    return np.asarray(case.inputs["V"], dtype=np.float64), np.asarray(case.inputs["F"], dtype=np.int64)


def cotmatrix_libigl(case):
    import igl

    return igl.cotmatrix(*_VF(case)).toarray()


def massmatrix_libigl(case):
    import igl

    kind = {"voronoi": igl.MASSMATRIX_TYPE_VORONOI, "barycentric": igl.MASSMATRIX_TYPE_BARYCENTRIC}
    return igl.massmatrix(*_VF(case), kind[case.inputs.get("kind", "voronoi")]).toarray()


def uniform_laplacian_libigl(case):
    """D⁻¹A − I from libigl's ``adjacency_matrix``."""
    import igl

    V, F = _VF(case)
    A = igl.adjacency_matrix(F).toarray().astype(np.float64)
    A = np.pad(A, ((0, len(V) - len(A)), (0, len(V) - len(A))))
    return A / A.sum(axis=1, keepdims=True) - np.eye(len(V))


def angle_defect_libigl(case):
    import igl

    return igl.gaussian_curvature(*_VF(case))


def _pymeshlab_curvature(V, F, kind: str) -> np.ndarray:
    import pymeshlab

    ms = pymeshlab.MeshSet()
    ms.add_mesh(pymeshlab.Mesh(V, F.astype(np.int32)))
    ms.compute_scalar_by_discrete_curvature_per_vertex(curvaturetype=kind)
    return np.asarray(ms.current_mesh().vertex_scalar_array(), dtype=np.float64)


def angle_defect_pymeshlab(case):
    """pymeshlab's pointwise discrete Gaussian curvature (VCG's ``MeanAndGaussian``: float32, our rule
    ``"pymeshlab"`` at the boundary, over Meyer's mixed area) times the mixed area — libigl's Voronoi
    ``massmatrix`` (Meyer et al.'s mixed area), not ours: the integrated Θ(v)."""
    import igl

    V, F = _VF(case)
    area = igl.massmatrix(V, F, igl.MASSMATRIX_TYPE_VORONOI).diagonal()
    return _pymeshlab_curvature(V, F, "Gaussian Curvature") * area


def mean_curvature_pymeshlab(V, F):
    """pymeshlab's discrete mean curvature, negated: VCG takes ‖Δx‖/2 with the sign + where Δx points along its
    vertex normal, the opposite of our H = ½ Δx · n̂; float32 inside. (Not a registry oracle: the registry
    item is the vector Δx; tests compare the magnitudes.)"""
    return -_pymeshlab_curvature(np.asarray(V, dtype=np.float64), np.asarray(F), "Mean Curvature")


def mean_curvature_normal_libigl(case):
    """M⁻¹ C x with libigl's cotmatrix and Voronoi massmatrix."""
    import igl

    V, F = _VF(case)
    C = igl.cotmatrix(V, F)
    M = igl.massmatrix(V, F, igl.MASSMATRIX_TYPE_VORONOI)
    return (C @ V) / M.diagonal()[:, None]


def topology_libigl(case):
    """(non-manifold edges, non-manifold vertices, χ) from libigl."""
    import igl

    V, F = _VF(case)
    BE = igl.is_edge_manifold(F)[4]
    vertex_ok = np.asarray(igl.is_vertex_manifold(F), dtype=bool)
    referenced = np.zeros(len(vertex_ok), dtype=bool)
    referenced[F.reshape(-1)] = True
    return np.array([np.count_nonzero(~BE), np.count_nonzero(~vertex_ok & referenced), igl.euler_characteristic(F)])


def topology_pymeshlab(case):
    import pymeshlab

    V, F = _VF(case)
    ms = pymeshlab.MeshSet()
    ms.add_mesh(pymeshlab.Mesh(V, F.astype(np.int32)))
    m = ms.get_topological_measures()
    chi = m["vertices_number"] - m["unreferenced_vertices"] - m["edges_number"] + m["faces_number"]
    return np.array([m["non_two_manifold_edges"], m["non_two_manifold_vertices"], chi])


def self_intersecting_faces_pymeshlab(case):
    """pymeshlab's ``compute_selection_by_self_intersections_per_face`` (vcglib's ``Clean::SelfIntersections``):
    a 0/1 flag per face."""
    import pymeshlab

    V, F = _VF(case)
    ms = pymeshlab.MeshSet()
    ms.add_mesh(pymeshlab.Mesh(V, F.astype(np.int32)))
    ms.compute_selection_by_self_intersections_per_face()
    return ms.current_mesh().face_selection_array().astype(np.float64)


def mls_sphere(case):
    """The analytic projection onto the unit sphere the points were sampled from: r/‖r‖."""
    r = np.asarray(case.inputs["r"], dtype=np.float64)
    return r / np.linalg.norm(r, axis=-1, keepdims=True)
