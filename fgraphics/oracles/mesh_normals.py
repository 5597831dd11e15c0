"""Oracles for vertex normals: libigl ``per_vertex_normals`` (area, angle and uniform weights) and trimesh
(``Trimesh.vertex_normals`` weights by the corner angle). Both use counter-clockwise faces, as we do."""

from __future__ import annotations

import numpy as np


def vertex_normals_libigl(case):
    import igl

    kinds = {"area": igl.PER_VERTEX_NORMALS_WEIGHTING_TYPE_AREA,
             "angle": igl.PER_VERTEX_NORMALS_WEIGHTING_TYPE_ANGLE,
             "uniform": igl.PER_VERTEX_NORMALS_WEIGHTING_TYPE_UNIFORM}
    V = np.asarray(case.inputs["V"], dtype=np.float64)
    F = np.asarray(case.inputs["F"], dtype=np.int64)
    return igl.per_vertex_normals(V, F, kinds[case.inputs["weighting"]])


def vertex_normals_trimesh(case):
    import trimesh

    return np.asarray(trimesh.Trimesh(case.inputs["V"], case.inputs["F"], process=False).vertex_normals)
