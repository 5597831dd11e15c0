"""trimesh oracle for vertex normals (Def 2.1.3): ``Trimesh.vertex_normals``, face normals weighted by angle."""

from __future__ import annotations

import numpy as np


def vertex_normals(case):
    import trimesh

    return np.asarray(trimesh.Trimesh(case.inputs["V"], case.inputs["F"], process=False).vertex_normals)
