"""Registry, chapters 1.6 and 2.1.3–2.1.4: Laplacians, discrete curvature, triangle meshes, point set surfaces."""

import numpy as np

from ..mesh import generate, normals
from ..oracles import mesh_normals
from .core import Case, Derivation, Oracle, Tolerance, planned

_ISSUE = "planned: the mesh issue (fgraphics/mesh/, fgraphics/pointset.py)"



def _normal_cases(n: int = 20, seed: int = 0) -> list[Case]:
    rng = np.random.default_rng(seed)
    triangle = (np.array([[0.0, 0, 0], [1, 0, 0], [0, 1, 0]]), np.array([[0, 1, 2]]))
    tetra = (np.array([[0.0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]]), np.array([[0, 2, 1], [0, 1, 3], [0, 3, 2],
                                                                               [1, 2, 3]]))
    meshes = [("one triangle", triangle), ("tetrahedron", tetra), ("UV sphere", generate.uv_sphere(1.0, 6, 9)),
              ("torus", generate.torus(2.0, 0.5, 12, 8)), ("bumpy torus", generate.bumpy_torus(16, 8))]
    for i in range(max(1, n // 10)):
        V, F = generate.bumpy_torus(12, 6, seed=seed + i)
        meshes.append((f"noisy bumpy torus #{i}", (V + rng.normal(scale=0.01, size=V.shape), F)))
    out = [Case(f"{name}, {w} weights", {"V": V, "F": F, "weighting": w})
           for name, (V, F) in meshes for w in ("area", "angle", "uniform")]
    flat = np.array([[0.0, 0, 0], [1, 0, 0], [2, 0, 0]])
    out.append(Case("a degenerate (collinear) face", {"V": flat, "F": np.array([[0, 1, 2]]), "weighting": "area"},
                    undefined=True))
    out.append(Case("a vertex in no face", {"V": np.r_[triangle[0], [[5.0, 5, 5]]], "F": triangle[1],
                                            "weighting": "angle"}, undefined=True))
    return out


def _defined(case: Case) -> bool:
    return not case.undefined


DERIVATIONS = (
    planned("sec-1.6.1-uniform-laplacian", "§1.6.1", "Uniform discrete Laplacian", _ISSUE),
    planned("sec-1.6.1-cotangent-laplacian", "§1.6.1", "Cotangent discrete Laplacian and mass matrices", _ISSUE),
    planned("sec-1.6.1-discrete-curvature", "§1.6.1", "Discrete mean and Gaussian curvature", _ISSUE),
    Derivation(
        "sec-1.6.1-vertex-normals", "§1.6.1", "Face and vertex normals (area, angle, uniform weights)",
        "implemented", reference=normals.vertex_normals,
        functions=("fgraphics.mesh.normals.vertex_normals", "fgraphics.mesh.normals.face_normals",
                   "fgraphics.mesh.normals.face_areas"),
        cases=_normal_cases, tolerance=Tolerance(1e-12, "float64 rounding of cross products and sums"),
        oracles=(Oracle("libigl", mesh_normals.vertex_normals_libigl,
                        Tolerance(1e-12, "the same weighted sums: rounding"), ("igl",), domain=_defined),
                 Oracle("trimesh", mesh_normals.vertex_normals_trimesh,
                        Tolerance(1e-12, "angle weights, summed in another order: rounding"), ("trimesh",),
                        domain=lambda c: c.inputs["weighting"] == "angle" and not c.undefined)),
    ),
    planned("def-2.1.3", "Definition 2.1.3", "Triangle mesh (topology, manifoldness)", _ISSUE),
    planned("def-2.1.4", "Definition 2.1.4", "Point set surface", _ISSUE),
    planned("sec-2.1.4-mls-projection", "§2.1.4", "Moving least squares projection", _ISSUE),
)
