"""libigl oracles for §1.6.1 and Def 2.1.3: cotmatrix, massmatrix, gaussian_curvature, adjacency,
is_edge_manifold, is_vertex_manifold, euler_characteristic and per_vertex_normals.

Conventions at the boundary: libigl's ``cotmatrix`` is our stiffness C (negative semi-definite, ½ cot); its
``gaussian_curvature`` is the angle deficit 2π − Σθ at every vertex (our ``boundary="interior"``);
``is_edge_manifold``'s last output BE is True on *manifold* edges; ``is_vertex_manifold`` is True on manifold
vertices and also on vertices in no face."""

from __future__ import annotations

import numpy as np

from ..conventions import mesh_arrays


def cotmatrix(case):
    import igl

    return igl.cotmatrix(*mesh_arrays(case)).toarray()


def massmatrix(case):
    import igl

    kind = {"voronoi": igl.MASSMATRIX_TYPE_VORONOI, "barycentric": igl.MASSMATRIX_TYPE_BARYCENTRIC}
    return igl.massmatrix(*mesh_arrays(case), kind[case.inputs.get("kind", "voronoi")]).toarray()


def uniform_laplacian(case):
    """D⁻¹A − I from libigl's ``adjacency_matrix``."""
    import igl

    V, F = mesh_arrays(case)
    A = igl.adjacency_matrix(F).toarray().astype(np.float64)
    A = np.pad(A, ((0, len(V) - len(A)), (0, len(V) - len(A))))
    return A / A.sum(axis=1, keepdims=True) - np.eye(len(V))


def angle_defect(case):
    import igl

    return igl.gaussian_curvature(*mesh_arrays(case))


def gauss_bonnet_angle_defect(case):
    """libigl's 2π − Σθ less π at its border vertices (``is_border_vertex``): the Gauss–Bonnet rule π − Σθ there."""
    import igl

    V, F = mesh_arrays(case)
    return igl.gaussian_curvature(V, F) - np.pi * np.asarray(igl.is_border_vertex(F), dtype=np.float64)


def mean_curvature_normal(case):
    """M⁻¹ C x with libigl's cotmatrix and Voronoi massmatrix."""
    import igl

    V, F = mesh_arrays(case)
    C = igl.cotmatrix(V, F)
    M = igl.massmatrix(V, F, igl.MASSMATRIX_TYPE_VORONOI)
    return (C @ V) / M.diagonal()[:, None]


def non_manifold_edges(case):
    """The edges {i, j}, i < j, in lexicographic order, that ``is_edge_manifold`` flags non-manifold."""
    import igl

    F = np.asarray(case.inputs["F"], dtype=np.int64)
    _, _, E, _, BE = igl.is_edge_manifold(F)  # E the unique edges, BE True on the manifold ones
    E, BE = np.asarray(E), np.asarray(BE, dtype=bool)
    return np.unique(np.sort(E[~BE], axis=1), axis=0).reshape(-1, 2)


def non_manifold_vertices(case):
    """The vertices, in order, that ``is_vertex_manifold`` flags non-manifold, among those the faces use."""
    import igl

    F = np.asarray(case.inputs["F"], dtype=np.int64)
    vertex_ok = np.asarray(igl.is_vertex_manifold(F), dtype=bool)
    referenced = np.zeros(len(vertex_ok), dtype=bool)
    referenced[F.reshape(-1)] = True
    return np.flatnonzero(~vertex_ok & referenced)


def euler_characteristic(case):
    import igl

    return igl.euler_characteristic(np.asarray(case.inputs["F"], dtype=np.int64))


def vertex_normals(case):
    import igl

    kinds = {"area": igl.PER_VERTEX_NORMALS_WEIGHTING_TYPE_AREA,
             "angle": igl.PER_VERTEX_NORMALS_WEIGHTING_TYPE_ANGLE,
             "uniform": igl.PER_VERTEX_NORMALS_WEIGHTING_TYPE_UNIFORM}
    V = np.asarray(case.inputs["V"], dtype=np.float64)
    F = np.asarray(case.inputs["F"], dtype=np.int64)
    return igl.per_vertex_normals(V, F, kinds[case.inputs["weighting"]])
