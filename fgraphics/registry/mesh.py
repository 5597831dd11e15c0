"""Registry, §1.6 and §2.1.3: Laplacians, mass matrices, discrete curvature, normals and the topology of triangle
meshes."""

import numpy as np

from ..fast import mesh as fast_mesh
from ..mesh import curvature, laplacian, normals, topology
from ..oracles import pymeshlab, trimesh
from ..oracles.libigl import mesh as libigl_mesh
from . import readers
from .cases import mesh as cases
from .core import Case, Derivation, Oracle, Tolerance


def _defined(case: Case) -> bool:
    return not case.undefined


_COUNTS = Tolerance(0.5, "integer counts: any difference is at least 1", measure="absolute")
_FLAGS = Tolerance(0.5, "0/1 flags: any difference is 1", measure="absolute")
_INDICES = Tolerance(0.5, "vertex indices (sorted, unique): any difference is at least 1", measure="absolute")
_FAST = Tolerance(1e-10, "drjit float64 per-face kernels and scatter-adds: the same sums in another order")


def _self_intersecting_faces(V, F):
    """A 0/1 flag per face: in some pair of :func:`topology.self_intersections`."""
    flag = np.zeros(len(F))
    flag[topology.self_intersections(V, F).ravel()] = 1.0
    return flag


def _dense(function):
    def dense(V, F, **options):
        return function(V, F, **options).toarray()

    dense.__name__ = dense.__qualname__ = f"dense_{function.__name__}"
    return dense


def _interior_rule(case: Case) -> bool:
    return not case.undefined and case.inputs["boundary"] == "interior"


def _pymeshlab_rule(case: Case) -> bool:
    """pymeshlab's rule, and on closed meshes the other two (all three agree without a boundary)."""
    closed = not len(topology.boundary_vertices(case.inputs["F"]))
    return not case.undefined and (case.inputs["boundary"] == "pymeshlab" or closed)


# pymeshlab's APSS projection (fgraphics.oracles.pymeshlab_mls) is not an oracle here: its filter kills the
# interpreter (SIGSEGV) in pymeshlab 2025.7 on every input, so it could only ever be skipped;
# tests/test_pointset.py keeps probing it in isolation.








DERIVATIONS = (
    Derivation("sec-1.6.1-uniform-laplacian", "§1.6.1", "Uniform discrete Laplacian L_u = D⁻¹A − I", "implemented",
               reference=_dense(laplacian.uniform_laplacian), public=laplacian.uniform_laplacian, functions=(laplacian.uniform_laplacian,),
               cases=cases.combinatorial_mesh_cases, tolerance=Tolerance(1e-14, "1/degree: exact up to one rounding"),
               equivalent_mutants={"neighbour": "L_u depends on the connectivity alone: the cases whose answers share "
                                                "a shape are noisy copies of one sphere (one connectivity), so "
                                                "the next case's answer is the right one"},
               oracles=(Oracle("libigl", libigl_mesh.uniform_laplacian, Tolerance(1e-14, "adjacency_matrix: rounding"),
                               ("igl",), domain=_defined),)),
    Derivation("sec-1.6.1-cotangent-laplacian", "§1.6.1", "Cotangent Laplacian (stiffness C, the notes' M⁻¹C)",
               "implemented", reference=_dense(laplacian.cotangent_laplacian), public=laplacian.cotangent_laplacian,
               functions=(laplacian.cotangent_laplacian, laplacian.cotangent_weights,
                          laplacian.cotangent_laplace_beltrami,
                          fast_mesh.cotangent_laplacian),
               cases=cases.mesh_cases, tolerance=Tolerance(1e-11, "cotangents of thin triangles: rounding × cot"),
               fast=_dense(fast_mesh.cotangent_laplacian), fast_tolerance=_FAST,
               oracles=(Oracle("libigl", libigl_mesh.cotmatrix, Tolerance(1e-11, "cotmatrix: the same weights, "
                                                                              "rounding"), ("igl",),
                               domain=_defined),)),
    Derivation("sec-1.6.1-mass-matrix", "§1.6.1", "Mass matrices: mixed Voronoi A(v) and barycentric", "implemented",
               reference=_dense(laplacian.mass_matrix), public=laplacian.mass_matrix,
               functions=(laplacian.mass_matrix, fast_mesh.mass_matrix),
               cases=cases.mass_cases, tolerance=Tolerance(1e-13, "sums of a few areas: rounding"),
               fast=_dense(fast_mesh.mass_matrix), fast_tolerance=_FAST,
               oracles=(Oracle("libigl", libigl_mesh.massmatrix, Tolerance(1e-13, "massmatrix: rounding"), ("igl",),
                               domain=_defined),)),
    Derivation("sec-1.6.1-discrete-curvature", "§1.6.1", "Angle deficit (integrated Gaussian curvature)",
               "implemented", reference=curvature.angle_defect,
               functions=(curvature.angle_defect, curvature.gaussian_curvature,
                          curvature.principal_curvatures,
                          curvature.gauss_bonnet_defect, fast_mesh.angle_defect),
               cases=cases.defect_cases, tolerance=Tolerance(1e-12, "sums of arctangents: rounding"),
               fast=fast_mesh.angle_defect, fast_tolerance=_FAST,
               oracles=(Oracle("libigl", libigl_mesh.angle_defect, Tolerance(1e-12, "gaussian_curvature (2π − Σθ "
                                                                                 "everywhere): rounding"),
                               ("igl",), domain=_interior_rule),
                        Oracle("pymeshlab", pymeshlab.angle_defect,
                               Tolerance(2e-6, "VCG's MeanAndGaussian runs in float32 (measured 3.4e-7)"),
                               ("pymeshlab", "igl"), domain=_pymeshlab_rule))),
    Derivation("sec-1.6.1-mean-curvature-normal", "§1.6.1", "Mean-curvature normal Δx = M⁻¹Cx = 2H N̂ and H",
               "implemented", reference=curvature.mean_curvature_normal,
               functions=(curvature.mean_curvature_normal, curvature.mean_curvature,
                          fast_mesh.mean_curvature_normal, fast_mesh.mean_curvature),
               cases=cases.mesh_cases, tolerance=Tolerance(1e-10, "cotangents over areas: rounding"),
               fast=fast_mesh.mean_curvature_normal, fast_tolerance=_FAST,
               oracles=(Oracle("libigl", libigl_mesh.mean_curvature_normal,
                               Tolerance(1e-10, "cotmatrix and massmatrix: rounding"), ("igl",), domain=_defined),)),
    Derivation("def-2.1.3", "Definition 2.1.3", "Triangle mesh: edges, boundary; non-manifold edges (> 2 faces)",
               "implemented", reference=topology.non_manifold_edges, public=topology.non_manifold_edges,
               answer=readers.edge_set,
               functions=(topology.non_manifold_edges, topology.edges, topology.edge_faces,
                          topology.boundary_vertices, topology.boundary_loops, topology.is_manifold),
               cases=cases.face_cases, tolerance=_INDICES,
               oracles=(Oracle("libigl", libigl_mesh.non_manifold_edges, _INDICES, ("igl",), domain=_defined),)),
    Derivation("sec-2.1.3-non-manifold-vertices", "§2.1.3 (Definition 2.1.3)",
               "Non-manifold vertices (incident to two or more fans of faces)", "implemented",
               reference=topology.non_manifold_vertices, public=topology.non_manifold_vertices,
               answer=readers.index_set, functions=(topology.non_manifold_vertices,),
               cases=cases.vertex_count_cases, tolerance=_INDICES,
               oracles=(Oracle("libigl", libigl_mesh.non_manifold_vertices, _INDICES, ("igl",), domain=_defined),
                        Oracle("pymeshlab", pymeshlab.non_manifold_vertices, _INDICES, ("pymeshlab",),
                               domain=_defined))),
    Derivation("sec-2.1.3-euler-characteristic", "§2.1.3 (Definition 2.1.3)",
               "Euler characteristic χ = |V| − |E| + |F| and genus", "implemented",
               reference=topology.euler_characteristic,
               functions=(topology.euler_characteristic, topology.genus),
               cases=cases.face_cases, tolerance=_COUNTS,
               oracles=(Oracle("libigl", libigl_mesh.euler_characteristic, _COUNTS, ("igl",), domain=_defined),
                        Oracle("pymeshlab", pymeshlab.euler_characteristic, _COUNTS, ("pymeshlab",),
                               domain=lambda c: not c.undefined and "fin" not in c.name))),  # see its docstring
    Derivation("sec-2.1.3-self-intersections", "§2.1.3 (Definition 2.1.3)", "Self-intersecting faces of a mesh",
               "implemented", reference=_self_intersecting_faces, public=topology.self_intersections,
               answer=readers.face_flags, functions=(topology.self_intersections,), cases=cases.self_intersection_cases,
               tolerance=_FLAGS,
               oracles=(Oracle("pymeshlab", pymeshlab.self_intersecting_faces, _FLAGS,
                               ("pymeshlab",), domain=lambda c: not (c.data or {}).get("point_contact")),)),
    Derivation(
        "sec-1.6.1-vertex-normals", "§1.6.1", "Face and vertex normals (area, angle, uniform weights)",
        "implemented", reference=normals.vertex_normals,
        functions=(normals.vertex_normals, normals.face_normals,
                   normals.face_areas),
        cases=cases.normal_cases, tolerance=Tolerance(1e-12, "float64 rounding of cross products and sums"),
        oracles=(Oracle("libigl", libigl_mesh.vertex_normals,
                        Tolerance(1e-12, "the same weighted sums: rounding"), ("igl",), domain=_defined),
                 Oracle("trimesh", trimesh.vertex_normals,
                        Tolerance(1e-12, "angle weights, summed in another order: rounding"), ("trimesh",),
                        domain=lambda c: c.inputs["weighting"] == "angle" and not c.undefined)),
    ),
)
