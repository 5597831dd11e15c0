"""Case families for §1.6, Def 2.1.3 and §2.1.4: meshes (generated and pymeshlab's sample meshes), with their
edge cases (open, non-manifold, degenerate), topology and self-intersection cases, mass-matrix and angle-defect
cases, and point clouds for MLS (the unit sphere, an ellipsoid and a torus)."""

import numpy as np

from ...mesh import curvature, generate
from ..core import Case


def normal_cases(n: int = 20, seed: int = 0) -> list[Case]:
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


def mesh_cases(n: int = 20, seed: int = 0, *, closed_only: bool = False) -> list[Case]:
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


def combinatorial_mesh_cases(n: int = 20, seed: int = 0) -> list[Case]:
    """:func:`_mesh_cases` for a quantity of the connectivity alone (the uniform Laplacian): a degenerate face is
    an ordinary input there."""
    return [Case(c.name + " (connectivity only: defined)", c.inputs, c.data) if c.undefined else c
            for c in mesh_cases(n, seed)]


def _topology_meshes(n: int, seed: int) -> list[tuple[str, np.ndarray, np.ndarray]]:
    """The defined meshes of :func:`mesh_cases` (closed, open, noisy); meshes with fins (an edge in three or four
    faces, names saying "fin"); meshes where two fans of faces meet at a vertex."""
    out = [(c.name, c.inputs["V"], c.inputs["F"]) for c in mesh_cases(n, seed) if not c.undefined]
    V, F = generate.torus(2.0, 0.6, 8, 6)
    for k in (0, 17):
        out.append((f"torus with a fin on face {k} (an edge in three faces)", np.r_[V, [[0.0, 0.0, 3.0]]],
                    np.r_[F, [[F[k, 0], F[k, 1], len(V)]]]))
    V, F = generate.uv_sphere(1.0, 5, 8)
    apex = len(V)
    out.append(("UV sphere with two fins, one edge in four faces", np.r_[V, [[0, 0, 3.0], [3.0, 0, 0], [0, 3.0, 0]]],
                np.r_[F, [[F[7, 1], F[7, 2], apex], [F[7, 1], F[7, 2], apex + 1], [F[3, 0], F[3, 2], apex + 2]]]))
    bowtie = np.array([[0.0, 0, 0], [1, 0, 0], [0, 1, 0], [-1, 0, 0], [0, -1, 0]])
    out.append(("bowtie (two fans at one vertex)", bowtie, np.array([[0, 1, 2], [0, 3, 4]])))
    T = np.array([[0.0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]])
    tetra = np.array([[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]])
    out.append(("two tetrahedra sharing vertex 3", np.r_[T, T[:3] + [0.0, 0.0, 2.0]],
                np.r_[tetra, np.where(tetra == 3, 3, tetra + 4)]))
    return out


_REPEATED = np.array([[0, 1, 2], [2, 2, 3]])  # a face that repeats a vertex: not a triangle


def face_cases(n: int = 20, seed: int = 0) -> list[Case]:
    """The topology meshes as ``F`` alone (the positions in ``data["V"]``, for the oracles that need a mesh), and
    a face that repeats a vertex (undefined)."""
    out = [Case(name, {"F": F}, {"V": V}) for name, V, F in _topology_meshes(n, seed)]
    return out + [Case("a face that repeats a vertex", {"F": _REPEATED}, {"V": np.eye(4)}, undefined=True)]


def vertex_count_cases(n: int = 20, seed: int = 0) -> list[Case]:
    """The topology meshes as ``F`` and ``n_vertices`` (the positions in ``data["V"]``); undefined: a face that
    repeats a vertex, and a face index beyond ``n_vertices``."""
    out = [Case(name, {"F": F, "n_vertices": len(V)}, {"V": V}) for name, V, F in _topology_meshes(n, seed)]
    return out + [Case("a face that repeats a vertex", {"F": _REPEATED, "n_vertices": 4}, {"V": np.eye(4)},
                       undefined=True),
                  Case("a face index beyond n_vertices", {"F": np.array([[0, 1, 4]]), "n_vertices": 4},
                       {"V": np.eye(5)}, undefined=True)]


def self_intersection_cases(n: int = 20, seed: int = 0) -> list[Case]:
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
                    {"V": np.r_[V, V + [1.0, 0, 0]], "F": np.r_[F, F + len(V)]}, {"point_contact": True}))
    return out


def mass_cases(n: int = 20, seed: int = 0) -> list[Case]:
    """Both kinds; a degenerate face has no Voronoi area (cotangents) but a barycentric one (zero)."""
    return [Case(f"{c.name}, {kind}", {**c.inputs, "kind": kind}, undefined=c.undefined and kind == "voronoi")
            for c in mesh_cases(n, seed) for kind in ("voronoi", "barycentric")]


def defect_cases(n: int = 20, seed: int = 0) -> list[Case]:
    return [Case(f"{c.name}, boundary rule {rule}", {**c.inputs, "boundary": rule}, undefined=c.undefined)
            for c in mesh_cases(n, seed) for rule in curvature.BOUNDARY_RULES]


