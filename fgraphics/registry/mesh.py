"""Registry, chapters 1.6 and 2.1.3–2.1.4: Laplacians, discrete curvature, triangle meshes, point set surfaces."""

import numpy as np

from .. import pointset
from ..fast import mesh as fast_mesh
from ..mesh import curvature, generate, laplacian, normals, topology
from ..oracles.libigl import mesh as libigl_mesh
from ..oracles import trimesh
from ..oracles.closed_form import pointset as closed_form_pointset
from ..oracles import pymeshlab
from ..oracles.scipy import pointset as scipy_pointset
from . import answers
from .core import Case, Derivation, Oracle, Tolerance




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


_COUNTS = Tolerance(0.5, "integer counts: any difference is at least 1", measure="absolute")
_FLAGS = Tolerance(0.5, "0/1 flags: any difference is 1", measure="absolute")
_FAST = Tolerance(1e-10, "drjit float64 per-face kernels and scatter-adds: the same sums in another order")


def _mesh_cases(n: int = 20, seed: int = 0, *, closed_only: bool = False) -> list[Case]:
    """Small closed and open meshes with known geometry, noisy copies, and a degenerate face (undefined)."""
    rng = np.random.default_rng(seed)
    meshes = [("UV sphere", generate.uv_sphere(1.0, 6, 10)), ("torus", generate.torus(2.0, 0.6, 12, 8)),
              ("bumpy torus", generate.bumpy_torus(14, 8))]
    if not closed_only:
        meshes.append(("open saddle patch", generate.grid_mesh(
            lambda u, v: np.stack([u, v, 0.4 * u * u - 0.3 * v * v + 0.2 * u * v], -1), (-1, 1), (-1, 1), 7, 6)))
    for i in range(max(1, n // 10)):
        V, F = generate.uv_sphere(1.0, 5, 8)
        meshes.append((f"noisy sphere #{i}", (V + rng.normal(scale=0.03, size=V.shape), F)))
    out = [Case(name, {"V": V, "F": F}) for name, (V, F) in meshes]
    flat = np.array([[0.0, 0, 0], [1, 0, 0], [2, 0, 0], [0, 1, 0]])
    out.append(Case("a degenerate (collinear) face", {"V": flat, "F": np.array([[0, 1, 2], [0, 1, 3]])},
                    undefined=True))
    return out


def _combinatorial_mesh_cases(n: int = 20, seed: int = 0) -> list[Case]:
    """:func:`_mesh_cases` for a quantity of the connectivity alone (the uniform Laplacian): a degenerate face is
    an ordinary input there."""
    return [Case(c.name + " (connectivity only: defined)", c.inputs, c.data) if c.undefined else c
            for c in _mesh_cases(n, seed)]


def _topology_cases(n: int = 20, seed: int = 0) -> list[Case]:
    out = [c for c in _mesh_cases(n, seed) if not c.undefined]
    V, F = generate.torus(2.0, 0.6, 8, 6)
    out.append(Case("torus with a fin (an edge in three faces)", {"V": np.r_[V, [[0.0, 0.0, 3.0]]],
                                                                  "F": np.r_[F, [[F[0, 0], F[0, 1], len(V)]]]}))
    bowtie = np.array([[0.0, 0, 0], [1, 0, 0], [0, 1, 0], [-1, 0, 0], [0, -1, 0]])
    out.append(Case("bowtie (two fans at one vertex)", {"V": bowtie, "F": np.array([[0, 1, 2], [0, 3, 4]])}))
    return out


def _self_intersection_cases(n: int = 20, seed: int = 0) -> list[Case]:
    """Pairs of interpenetrating copies (general position), a bumpy torus that pierces itself at shared corners,
    and two spheres touching at coincident vertices (pymeshlab ignores vertex–vertex contact: not its domain)."""
    rng = np.random.default_rng(seed)
    out = []
    for name, (V, F), shift in (("UV spheres", generate.uv_sphere(1.0, 8, 12), [0.7, 0.2, 0.1]),
                                ("tori", generate.torus(2.0, 0.6, 16, 8), [0.3, 0.5, 0.2]),
                                ("bumpy tori", generate.bumpy_torus(14, 8), [0.5, 0.1, 0.05])):
        R = np.linalg.qr(rng.normal(size=(3, 3)))[0]
        out.append(Case(f"two {name}, one moved", {"V": np.r_[V, V @ R.T + shift], "F": np.r_[F, F + len(V)]}))
    out.append(Case("bumpy torus (faces sharing a corner cross)", dict(zip("VF", generate.bumpy_torus(14, 8)))))
    V, F = generate.uv_sphere(1.0, 8, 12)
    out.append(Case("two UV spheres touching at coincident vertices",
                    {"V": np.r_[V, V + [1.0, 0, 0]], "F": np.r_[F, F + len(V)], "point_contact": True}))
    return out


def _self_intersecting_faces(V, F, point_contact=False):
    """A 0/1 flag per face: in some pair of :func:`topology.self_intersections`."""
    flag = np.zeros(len(F))
    flag[topology.self_intersections(V, F).ravel()] = 1.0
    return flag


def _topology(V, F):
    """(non-manifold edges, non-manifold vertices, χ) as counts."""
    return np.array([len(topology.non_manifold_edges(F)), len(topology.non_manifold_vertices(F, len(V))),
                     topology.euler_characteristic(F)])


def _dense(function):
    def dense(V, F, **options):
        return function(V, F, **options).toarray()

    dense.__name__ = dense.__qualname__ = f"dense_{function.__name__}"
    return dense


def _mass_cases(n: int = 20, seed: int = 0) -> list[Case]:
    """Both kinds; a degenerate face has no Voronoi area (cotangents) but a barycentric one (zero)."""
    return [Case(f"{c.name}, {kind}", {**c.inputs, "kind": kind}, undefined=c.undefined and kind == "voronoi")
            for c in _mesh_cases(n, seed) for kind in ("voronoi", "barycentric")]


def _defect_cases(n: int = 20, seed: int = 0) -> list[Case]:
    return [Case(f"{c.name}, boundary rule {rule}", {**c.inputs, "boundary": rule}, undefined=c.undefined)
            for c in _mesh_cases(n, seed) for rule in curvature.BOUNDARY_RULES]


def _interior_rule(case: Case) -> bool:
    return not case.undefined and case.inputs["boundary"] == "interior"


def _pymeshlab_rule(case: Case) -> bool:
    """pymeshlab's rule, and on closed meshes the other two (all three agree without a boundary)."""
    closed = not len(topology.boundary_vertices(case.inputs["F"]))
    return not case.undefined and (case.inputs["boundary"] == "pymeshlab" or closed)


def _mls_cases(n: int = 20, seed: int = 0) -> list[Case]:
    """Points on the unit sphere (a 6000-point Fibonacci lattice); query points off the surface; too few
    neighbours."""
    rng = np.random.default_rng(seed)
    k = np.arange(6000) + 0.5
    z, phi = 1 - 2 * k / 6000, np.pi * (1 + 5**0.5) * k
    S = np.stack([np.sqrt(1 - z * z) * np.cos(phi), np.sqrt(1 - z * z) * np.sin(phi), z], -1)
    out = []
    for i in range(max(4, n // 5)):
        q = rng.normal(size=(4, 3))
        q *= rng.uniform(0.9, 1.1, (4, 1)) / np.linalg.norm(q, axis=1, keepdims=True)
        out.append(Case(f"unit sphere, 4 points off it #{i}", {"points": S, "r": q, "h": 0.12}))
    out += _mls_shape_cases(rng)
    out.append(Case("bandwidth far too small", {"points": S, "r": np.array([1.0, 0, 0]), "h": 1e-4}, undefined=True))
    return out


#: Surfaces with curvature that varies (and, for the torus, changes sign), for the point set surface's cases.
_MLS_SHAPES = ({"surface": "ellipsoid", "axes": (1.0, 0.7, 0.5)}, {"surface": "torus", "R": 1.0, "r": 0.4})


def _mls_shape_cases(rng) -> list[Case]:
    """8000 random samples of an ellipsoid and of a torus (twice each, with h = 0.08), 4 query points each 5–10%
    of the shape's size off the surface along its normal, on either side; ``data`` has the analytic surface and
    the parameters each query point was made at."""
    out = []
    for shape in _MLS_SHAPES:
        for k in range(2):
            u = rng.uniform(0, 2 * np.pi, 8000)
            v = np.arccos(rng.uniform(-1, 1, 8000)) if shape["surface"] == "ellipsoid" else rng.uniform(0, 2 * np.pi,
                                                                                                          8000)
            P = scipy_pointset.surface_point(shape, u, v)
            uv = np.stack([rng.uniform(0, 2 * np.pi, 4), rng.uniform(0.4, 2.7, 4)], -1)
            p = scipy_pointset.surface_point(shape, uv[:, 0], uv[:, 1])
            du = scipy_pointset.surface_point(shape, uv[:, 0] + 1e-6, uv[:, 1]) - scipy_pointset.surface_point(
                shape, uv[:, 0] - 1e-6, uv[:, 1])
            dv = scipy_pointset.surface_point(shape, uv[:, 0], uv[:, 1] + 1e-6) - scipy_pointset.surface_point(
                shape, uv[:, 0], uv[:, 1] - 1e-6)
            n = np.cross(du, dv)
            n /= np.linalg.norm(n, axis=1, keepdims=True)
            r = p + n * rng.uniform(0.05, 0.1, (4, 1)) * np.array([[1], [-1], [1], [-1]])
            out.append(Case(f"{shape['surface']}, 8000 random samples, 4 points off it #{k}",
                            {"points": P, "r": r, "h": 0.08}, {**shape, "uv": uv}))
    return out


# pymeshlab's APSS projection (fgraphics.oracles.pymeshlab_mls) is not an oracle here: its filter kills the
# interpreter (SIGSEGV) in pymeshlab 2025.7 on every input, so it could only ever be skipped;
# tests/test_pointset.py keeps probing it in isolation.


def _on_the_sphere(case: Case) -> bool:
    return _defined(case) and case.data is None


_MLS_CLOSEST = Oracle("scipy-closest-point", scipy_pointset.closest_point,
                      Tolerance(6e-3, "MLS bias and the irregularity of 8000 random samples with h = 0.08 on an "
                                      "ellipsoid and a torus: measured ≤ 3.9e-3 over 96 cases of 12 seeds; a "
                                      "planar (degree 0 or 1) fit is 7.9e-3 off"),
                      ("scipy",), domain=lambda c: _defined(c) and c.data is not None)


def _mls_points(points, r, h):
    return pointset.mls_project(points, r, h)[0]


DERIVATIONS = (
    Derivation("sec-1.6.1-uniform-laplacian", "§1.6.1", "Uniform discrete Laplacian L_u = D⁻¹A − I", "implemented",
               reference=_dense(laplacian.uniform_laplacian), public=laplacian.uniform_laplacian, functions=("fgraphics.mesh.laplacian.uniform_laplacian",),
               cases=_combinatorial_mesh_cases, tolerance=Tolerance(1e-14, "1/degree: exact up to one rounding"),
               equivalent_mutants={"neighbour": "L_u depends on the connectivity alone: the cases whose answers share "
                                                "a shape are noisy copies of one sphere (one connectivity), so "
                                                "the next case's answer is the right one"},
               oracles=(Oracle("libigl", libigl_mesh.uniform_laplacian, Tolerance(1e-14, "adjacency_matrix: rounding"),
                               ("igl",), domain=_defined),)),
    Derivation("sec-1.6.1-cotangent-laplacian", "§1.6.1", "Cotangent Laplacian (stiffness C, the notes' M⁻¹C)",
               "implemented", reference=_dense(laplacian.cotangent_laplacian), public=laplacian.cotangent_laplacian,
               functions=("fgraphics.mesh.laplacian.cotangent_laplacian", "fgraphics.mesh.laplacian.cotangent_weights",
                          "fgraphics.mesh.laplacian.cotangent_laplace_beltrami",
                          "fgraphics.fast.mesh.cotangent_laplacian"),
               cases=_mesh_cases, tolerance=Tolerance(1e-11, "cotangents of thin triangles: rounding × cot"),
               fast=_dense(fast_mesh.cotangent_laplacian), fast_tolerance=_FAST,
               oracles=(Oracle("libigl", libigl_mesh.cotmatrix, Tolerance(1e-11, "cotmatrix: the same weights, "
                                                                              "rounding"), ("igl",),
                               domain=_defined),)),
    Derivation("sec-1.6.1-mass-matrix", "§1.6.1", "Mass matrices: mixed Voronoi A(v) and barycentric", "implemented",
               reference=_dense(laplacian.mass_matrix), public=laplacian.mass_matrix,
               functions=("fgraphics.mesh.laplacian.mass_matrix", "fgraphics.fast.mesh.mass_matrix"),
               cases=_mass_cases, tolerance=Tolerance(1e-13, "sums of a few areas: rounding"),
               fast=_dense(fast_mesh.mass_matrix), fast_tolerance=_FAST,
               oracles=(Oracle("libigl", libigl_mesh.massmatrix, Tolerance(1e-13, "massmatrix: rounding"), ("igl",),
                               domain=_defined),)),
    Derivation("sec-1.6.1-discrete-curvature", "§1.6.1", "Angle deficit (integrated Gaussian curvature)",
               "implemented", reference=curvature.angle_defect,
               functions=("fgraphics.mesh.curvature.angle_defect", "fgraphics.mesh.curvature.gaussian_curvature",
                          "fgraphics.mesh.curvature.principal_curvatures",
                          "fgraphics.mesh.curvature.gauss_bonnet_defect", "fgraphics.fast.mesh.angle_defect"),
               cases=_defect_cases, tolerance=Tolerance(1e-12, "sums of arctangents: rounding"),
               fast=fast_mesh.angle_defect, fast_tolerance=_FAST,
               oracles=(Oracle("libigl", libigl_mesh.angle_defect, Tolerance(1e-12, "gaussian_curvature (2π − Σθ "
                                                                                 "everywhere): rounding"),
                               ("igl",), domain=_interior_rule),
                        Oracle("pymeshlab", pymeshlab.angle_defect,
                               Tolerance(2e-6, "VCG's MeanAndGaussian runs in float32 (measured 3.4e-7)"),
                               ("pymeshlab", "igl"), domain=_pymeshlab_rule))),
    Derivation("sec-1.6.1-mean-curvature-normal", "§1.6.1", "Mean-curvature normal Δx = M⁻¹Cx = 2H N̂ and H",
               "implemented", reference=curvature.mean_curvature_normal,
               functions=("fgraphics.mesh.curvature.mean_curvature_normal", "fgraphics.mesh.curvature.mean_curvature",
                          "fgraphics.fast.mesh.mean_curvature_normal", "fgraphics.fast.mesh.mean_curvature"),
               cases=_mesh_cases, tolerance=Tolerance(1e-10, "cotangents over areas: rounding"),
               fast=fast_mesh.mean_curvature_normal, fast_tolerance=_FAST,
               oracles=(Oracle("libigl", libigl_mesh.mean_curvature_normal,
                               Tolerance(1e-10, "cotmatrix and massmatrix: rounding"), ("igl",), domain=_defined),)),
    Derivation("def-2.1.3", "Definition 2.1.3", "Triangle mesh: edges, boundary, manifoldness, χ, genus",
               "implemented", reference=_topology,
               functions=("fgraphics.mesh.topology.edges", "fgraphics.mesh.topology.edge_faces",
                          "fgraphics.mesh.topology.boundary_vertices", "fgraphics.mesh.topology.boundary_loops",
                          "fgraphics.mesh.topology.non_manifold_edges",
                          "fgraphics.mesh.topology.non_manifold_vertices", "fgraphics.mesh.topology.self_intersections",
                          "fgraphics.mesh.topology.euler_characteristic", "fgraphics.mesh.topology.genus",
                          "fgraphics.mesh.topology.is_manifold"),
               cases=_topology_cases, tolerance=_COUNTS,
               oracles=(Oracle("libigl", libigl_mesh.topology, _COUNTS, ("igl",)),
                        Oracle("pymeshlab", pymeshlab.topology, _COUNTS, ("pymeshlab",),
                               domain=lambda c: "fin" not in c.name))),
    Derivation("sec-2.1.3-self-intersections", "§2.1.3 (Definition 2.1.3)", "Self-intersecting faces of a mesh",
               "implemented", reference=_self_intersecting_faces,
               functions=("fgraphics.mesh.topology.self_intersections",), cases=_self_intersection_cases,
               tolerance=_FLAGS,
               oracles=(Oracle("pymeshlab", pymeshlab.self_intersecting_faces, _FLAGS,
                               ("pymeshlab",), domain=lambda c: not c.inputs.get("point_contact")),)),
    Derivation("def-2.1.4", "Definition 2.1.4", "Point set surface S_P (the MLS surface of samples)", "implemented",
               reference=_mls_points, public=pointset.mls_project, answer=answers.first,
               functions=("fgraphics.pointset.mls_project",), cases=_mls_cases,
               tolerance=Tolerance(1e-9, "fixed point to 1e-10 h"),
               oracles=(Oracle("analytic-sphere", closed_form_pointset.mls_sphere,
                               Tolerance(1e-4, "MLS bias on 6000 lattice samples with h = 0.12 (the lattice's "
                                               "irregularity tilts the fit): measured 5e-5"),
                               (),
                               domain=_on_the_sphere),
                        _MLS_CLOSEST)),
    Derivation("sec-2.1.4-mls-projection", "§2.1.4", "Moving least squares projection step", "implemented",
               reference=pointset.mls_step, cases=_mls_cases, tolerance=Tolerance(1e-12, "one weighted fit: rounding"),
               oracles=(Oracle("analytic-sphere", closed_form_pointset.mls_sphere,
                               Tolerance(1e-4, "one step from 10% off the sphere already lands within 5e-5 "
                                               "(measured); the iteration then settles the fixed point"), (),
                               domain=_on_the_sphere),
                        _MLS_CLOSEST)),
    Derivation(
        "sec-1.6.1-vertex-normals", "§1.6.1", "Face and vertex normals (area, angle, uniform weights)",
        "implemented", reference=normals.vertex_normals,
        functions=("fgraphics.mesh.normals.vertex_normals", "fgraphics.mesh.normals.face_normals",
                   "fgraphics.mesh.normals.face_areas"),
        cases=_normal_cases, tolerance=Tolerance(1e-12, "float64 rounding of cross products and sums"),
        oracles=(Oracle("libigl", libigl_mesh.vertex_normals,
                        Tolerance(1e-12, "the same weighted sums: rounding"), ("igl",), domain=_defined),
                 Oracle("trimesh", trimesh.vertex_normals,
                        Tolerance(1e-12, "angle weights, summed in another order: rounding"), ("trimesh",),
                        domain=lambda c: c.inputs["weighting"] == "angle" and not c.undefined)),
    ),
)
