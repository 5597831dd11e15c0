"""Discrete curvature of a triangle mesh (§1.6.1): the mean-curvature normal, mean curvature, angle-deficit
Gaussian curvature (integrated and pointwise, with the boundary rules in use), principal curvatures, and the
Gauss–Bonnet check.

Conventions
-----------
* Signs as in :mod:`fgraphics.surfaces` (the notes' κ_n) with outward vertex normals: Δx = M⁻¹Cx = 2H N̂
  (Thm 1.6.1 with the corrected sign, E1.6-1), so a sphere has H = −1/r, K = 1/r².
* Gaussian curvature: the integrated value at a vertex is the angle deficit Θ(v); pointwise K(v) = Θ(v)/A(v) with
  A the mixed Voronoi area (the notes' formula). Boundary rules (``boundary=``): ``"gauss-bonnet"`` (default)
  Θ = π − Σθ at boundary vertices, so that Σ_v Θ(v) = 2πχ on any mesh, open or closed (a flat patch has Θ = 0 at a
  straight boundary); ``"interior"`` (libigl's ``gaussian_curvature``) Θ = 2π − Σθ everywhere, the notes' formula
  read literally; ``"pymeshlab"`` (VCG's ``MeanAndGaussian``, behind pymeshlab's discrete curvature filter)
  Θ = 2π − Σθ − φ at boundary vertices, φ the angle between the vertex's two boundary edges — on a flat patch
  2(π − φ), twice the boundary's turning angle, so Σ_v Θ = 2πχ + Σ_b (π − φ) and Gauss–Bonnet fails.
* Non-manifold meshes: the per-vertex values follow :mod:`fgraphics.mesh.laplacian`'s rule (every incident face
  counts, as in libigl); :func:`gauss_bonnet_defect`, a statement about surfaces, refuses them by name.
"""

from __future__ import annotations

import numpy as np

from .. import _validate as v
from .._linalg import unit_size
from .laplacian import (
    corner_sum,
    cotangent_laplace_beltrami,
    face_geometry,
    mixed_corner_areas,
)
from .normals import vertex_normals
from .topology import (
    boundary_turns,
    boundary_vertices,
    euler_characteristic,
    non_manifold_edges,
    non_manifold_vertices,
)

__all__ = ["mean_curvature_normal", "mean_curvature", "angle_defect", "gaussian_curvature",
           "principal_curvatures", "gauss_bonnet_defect"]


def mean_curvature_normal(V, F) -> np.ndarray:
    """Δx = M⁻¹ C x per vertex, ``(n, 3)``: the discrete 2H N̂ (Thm 1.6.1, sign as in :mod:`fgraphics.surfaces`).

    Notes: Theorem 1.6.1 and §1.6.1 (½‖L_cot x‖ = |H|). Converges to 2H N̂ under refinement on smooth surfaces.

    Parameters
    ----------
    V : (n, 3) array
        Vertex positions ((n, 2): a mesh in the plane, embedded at z = 0).
    F : (m, 3) int array
        Faces: counter-clockwise vertex indices into V.

    Returns
    -------
    (n, 3) array
        Δx = 2H N̂ per vertex, in units of 1/length.

    Examples
    --------
    >>> # four triangles around the centre of a flat square, and the apex of a pyramid
    >>> V = np.array([[-1.0, -1, 0], [1, -1, 0], [1, 1, 0], [-1, 1, 0], [0, 0, 0]])
    >>> F = np.array([[0, 1, 4], [1, 2, 4], [2, 3, 4], [3, 0, 4]])
    >>> mean_curvature_normal(V, F)[4].round(12).tolist()  # flat at the centre: zero
    [0.0, 0.0, 0.0]
    >>> V[4, 2] = 1.0
    >>> mean_curvature_normal(V, F)[4].round(12).tolist()[:2]  # the apex: along z alone, by symmetry
    [0.0, 0.0]
    """
    return cotangent_laplace_beltrami(V, F)


def mean_curvature(V, F, *, signed: bool = True) -> np.ndarray:
    """H(v) = ½ Δx · n_v (signed, with angle-weighted outward normals n_v) or |H| = ½‖Δx‖ (``signed=False``).

    Notes: §1.6.1 (‖H‖ = ‖Δ_M x‖/2). The uniform Laplacian does not give |H| (E1.6-2): only the area-normalised
    cotangent operator does.

    Parameters
    ----------
    V : (n, 3) array
        Vertex positions ((n, 2): a mesh in the plane, embedded at z = 0).
    F : (m, 3) int array
        Faces: counter-clockwise vertex indices into V.
    signed : bool
        H (the notes' sign, −1/r on a sphere with outward normals) or |H|.

    Returns
    -------
    (n,) array
        H per vertex, in units of 1/length.

    Examples
    --------
    >>> from fgraphics.mesh import generate
    >>> V, F = generate.uv_sphere(1.0, 64, 128)
    >>> round(float(np.median(mean_curvature(V, F))), 2)  # H = −1/r on the unit sphere (Conventions)
    -1.0
    """
    return mean_curvature_from_normal(V, F, mean_curvature_normal(V, F), signed)


def mean_curvature_from_normal(V, F, delta: np.ndarray, signed: bool) -> np.ndarray:
    """½ Δx · n_v (angle-weighted normals) or ½‖Δx‖, from the mean-curvature normal Δx."""
    if not signed:
        return 0.5 * np.linalg.norm(delta, axis=1)
    return 0.5 * np.sum(delta * vertex_normals(V, F, "angle"), axis=1)


def _angle_sums(F, n: int, cot) -> np.ndarray:
    """Σθ at each vertex from the corner cotangents ``(3, n_faces)``: θ = atan2(1, cot θ) ∈ (0, π).
    Overwrites ``cot`` with the angles (one array of corner values fewer at the peak)."""
    return corner_sum(F, np.arctan2(1.0, cot, out=cot), n)


def angle_defect(V, F, *, boundary: str = "gauss-bonnet") -> np.ndarray:
    """The integrated Gaussian curvature Θ(v) = 2π − Σθ (interior) and π − Σθ at boundary vertices
    (``"gauss-bonnet"``), or 2π − Σθ everywhere (``"interior"``, libigl's rule), or 2π − Σθ − φ at boundary
    vertices (``"pymeshlab"``, φ the angle between the two boundary edges there).

    Notes: §1.6.1 (K(v) A(v) = 2π − Σθᵢ). ``ValueError`` for an unknown rule, degenerate faces, and (rule
    ``"pymeshlab"``) faces that disagree in orientation around a boundary vertex. Where several boundary fans meet
    at a vertex, the ``"pymeshlab"`` rule subtracts each fan's φ, as VCG does.

    Parameters
    ----------
    V : (n, 3) array
        Vertex positions ((n, 2): a mesh in the plane, embedded at z = 0).
    F : (m, 3) int array
        Faces: counter-clockwise vertex indices into V.
    boundary : {"gauss-bonnet", "interior", "pymeshlab"}
        The rule at boundary vertices (module docstring).

    Returns
    -------
    (n,) array
        Θ(v) in radians (the integrated Gaussian curvature); 0 at a vertex in no face.

    Examples
    --------
    >>> from fgraphics.mesh import generate
    >>> V, F = generate.platonic('octahedron')
    >>> (angle_defect(V, F) / np.pi).round(12).tolist()  # 2π − 4 · π/3 = 2π/3 at each of the six corners
    [0.666666666667, 0.666666666667, 0.666666666667, 0.666666666667, 0.666666666667, 0.666666666667]
    >>> round(float(angle_defect(V, F).sum() / np.pi), 12)  # Gauss–Bonnet: 2πχ = 4π
    4.0
    """
    V, F = v.mesh(V, F)
    check_boundary_rule(boundary)
    U, _ = unit_size(V)  # angles do not depend on the size
    return defect_from_angle_sums(U, F, _angle_sums(F, len(V), face_geometry(U, F, lengths=False)[2]), boundary)


BOUNDARY_RULES = ("gauss-bonnet", "interior", "pymeshlab")


def check_boundary_rule(boundary: str) -> None:
    if boundary not in BOUNDARY_RULES:
        raise ValueError(f"boundary: expected one of {', '.join(map(repr, BOUNDARY_RULES))}, got {boundary!r}")


def _boundary_edge_angles(V, F) -> tuple[np.ndarray, np.ndarray]:
    """The boundary vertices v, one entry per boundary fan, and the angle φ ∈ [0, π] between the fan's two boundary
    edges, toward the next (w) and the previous (u) boundary vertex: φ = atan2(‖a × b‖, a · b)."""
    v_, w, u = boundary_turns(F)
    a, b = V[w] - V[v_], V[u] - V[v_]
    return v_, np.arctan2(np.linalg.norm(np.cross(a, b), axis=1), np.sum(a * b, axis=1))


def defect_from_angle_sums(V, F, total: np.ndarray, boundary: str) -> np.ndarray:
    """Θ(v) = (2π, or at boundary vertices π or 2π − φ by the rule) − Σθ; 0 at vertices in no face."""
    full = np.full(len(total), 2 * np.pi)
    if boundary == "gauss-bonnet":
        full[boundary_vertices(F)] = np.pi
    elif boundary == "pymeshlab":
        vertices, phi = _boundary_edge_angles(V, F)
        np.subtract.at(full, vertices, phi)
    referenced = np.zeros(len(total), dtype=bool)
    referenced[F.reshape(-1)] = True
    return np.where(referenced, full - total, 0.0)


def gaussian_curvature(V, F, *, boundary: str = "gauss-bonnet") -> np.ndarray:
    """Pointwise K(v) = Θ(v) / A(v), with A the mixed Voronoi area.

    Notes: §1.6.1 (K(v) = (2π − Σθᵢ)/A(v)). ``ValueError`` for a vertex with zero area.

    Parameters
    ----------
    V : (n, 3) array
        Vertex positions ((n, 2): a mesh in the plane, embedded at z = 0).
    F : (m, 3) int array
        Faces: counter-clockwise vertex indices into V.
    boundary : {"gauss-bonnet", "interior", "pymeshlab"}
        The boundary rule of :func:`angle_defect`.

    Returns
    -------
    (n,) array
        K(v) = Θ(v)/A(v), in units of 1/length².

    Examples
    --------
    >>> from fgraphics.mesh import generate
    >>> V, F = generate.uv_sphere(2.0, 64, 128)
    >>> round(float(np.median(gaussian_curvature(V, F))), 2)  # 1/r² on a sphere of radius 2
    0.25
    """
    V, F = v.mesh(V, F)
    check_boundary_rule(boundary)
    U, size = unit_size(V)  # at size 1, then K(V) = K(U)/s²
    geometry = face_geometry(U, F)  # once, for the angles and the areas
    A = corner_sum(F, mixed_corner_areas(*geometry), len(V))
    v.nonzero_where(A > 0, "V: a vertex with zero area (in no face) has no pointwise curvature: vertex")
    return defect_from_angle_sums(U, F, _angle_sums(F, len(V), geometry[2]), boundary) / A / size / size


def principal_curvatures(V, F) -> tuple[np.ndarray, np.ndarray]:
    """κ1,2 = H ± √max(H² − K, 0) per vertex from the discrete H (signed) and K.

    Notes: §1.6.1 with Definition 1.4.3 (K = κ1κ2, H = (κ1 + κ2)/2). Where the discrete H² < K the root is
    clamped to 0 (an umbilic to discretisation accuracy).

    Parameters
    ----------
    V : (n, 3) array
        Vertex positions ((n, 2): a mesh in the plane, embedded at z = 0).
    F : (m, 3) int array
        Faces: counter-clockwise vertex indices into V.

    Returns
    -------
    (kappa1, kappa2) : two (n,) arrays
        κ1 ≥ κ2 per vertex, in units of 1/length.
    """
    V, F = v.mesh(V, F)
    U, size = unit_size(V)  # H² and K at size 1 (at 1e-200 both are 1e400 and H² − K would be inf − inf)
    H = mean_curvature(U, F)
    K = gaussian_curvature(U, F)
    root = np.sqrt(np.maximum(H * H - K, 0.0))
    return (H + root) / size, (H - root) / size


def gauss_bonnet_defect(V, F) -> float:
    """Σ_v Θ(v) − 2πχ with the ``"gauss-bonnet"`` rule: zero to rounding on every manifold mesh, open or closed
    (discrete Gauss–Bonnet).

    Notes: §1.6.1 (angle deficits) with Definition 2.1.3 (χ = V − E + F). The theorem is about surfaces:
    ``ValueError`` naming the first non-manifold edge or vertex (Σθ = πF and 2E = 3F + B hold only where every edge
    has one or two faces and every vertex one fan; a pinched vertex would pass the count without being a surface).

    Parameters
    ----------
    V : (n, 3) array
        Vertex positions ((n, 2): a mesh in the plane, embedded at z = 0).
    F : (m, 3) int array
        Faces: counter-clockwise vertex indices into V.

    Returns
    -------
    float
        Σ Θ(v) − 2πχ in radians: 0 to rounding on a manifold mesh.

    Examples
    --------
    >>> from fgraphics.mesh import generate
    >>> abs(gauss_bonnet_defect(*generate.torus())) < 1e-9  # Σ K dA = 2πχ = 0 on a torus
    True
    """
    V, F = v.mesh(V, F)
    edges_, vertices = non_manifold_edges(F), non_manifold_vertices(F, len(V))
    if len(edges_) or len(vertices):
        where = (f"edge {edges_[0].tolist()} is in more than two faces" if len(edges_) else
                 f"vertex {int(vertices[0])} joins several fans of faces")
        raise ValueError(f"F: Gauss–Bonnet is a theorem about surfaces, and this mesh is not a manifold: {where}")
    return float(np.sum(angle_defect(V, F)) - 2 * np.pi * euler_characteristic(F))
