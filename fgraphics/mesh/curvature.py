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
  read literally. pymeshlab's discrete Gaussian curvature uses a third rule (it also corrects the boundary
  vertices' areas); it is compared on closed meshes only.
"""

from __future__ import annotations

import numpy as np

from .. import _validate as v
from .laplacian import _corner_cotangents, _mesh, cotangent_laplace_beltrami, mass_matrix
from .normals import vertex_normals
from .topology import boundary_loops, euler_characteristic

__all__ = ["mean_curvature_normal", "mean_curvature", "angle_defect", "gaussian_curvature",
           "principal_curvatures", "gauss_bonnet_defect"]


def mean_curvature_normal(V, F) -> np.ndarray:
    """Δx = M⁻¹ C x per vertex, ``(n, 3)``: the discrete 2H N̂ (Thm 1.6.1, sign as in :mod:`fgraphics.surfaces`).

    Notes: Theorem 1.6.1 and §1.6.1 (½‖L_cot x‖ = |H|). Converges to 2H N̂ under refinement on smooth surfaces.
    """
    return cotangent_laplace_beltrami(V, F)


def mean_curvature(V, F, *, signed: bool = True) -> np.ndarray:
    """H(v) = ½ Δx · n_v (signed, with angle-weighted outward normals n_v) or |H| = ½‖Δx‖ (``signed=False``).

    Notes: §1.6.1 (‖H‖ = ‖Δ_M x‖/2). The uniform Laplacian does not give |H| (E1.6-2): only the area-normalised
    cotangent operator does.
    """
    return mean_curvature_from_normal(V, F, mean_curvature_normal(V, F), signed)


def mean_curvature_from_normal(V, F, delta: np.ndarray, signed: bool) -> np.ndarray:
    """½ Δx · n_v (angle-weighted normals) or ½‖Δx‖, from the mean-curvature normal Δx."""
    if not signed:
        return 0.5 * np.linalg.norm(delta, axis=1)
    return 0.5 * np.sum(delta * vertex_normals(V, F, "angle"), axis=1)


def _angles(V, F) -> np.ndarray:
    cot = _corner_cotangents(V, F)
    return np.arctan2(1.0, cot)  # θ ∈ (0, π) from cot θ


def angle_defect(V, F, *, boundary: str = "gauss-bonnet") -> np.ndarray:
    """The integrated Gaussian curvature Θ(v) = 2π − Σθ (interior) and π − Σθ at boundary vertices
    (``"gauss-bonnet"``), or 2π − Σθ everywhere (``"interior"``, libigl's rule).

    Notes: §1.6.1 (K(v) A(v) = 2π − Σθᵢ). ``ValueError`` for an unknown rule, degenerate faces.
    """
    V, F = _mesh(V, F)
    check_boundary_rule(boundary)
    total = np.bincount(F.reshape(-1), weights=_angles(V, F).reshape(-1), minlength=len(V))
    return defect_from_angle_sums(F, total, boundary)


def check_boundary_rule(boundary: str) -> None:
    if boundary not in ("gauss-bonnet", "interior"):
        raise ValueError(f"boundary: expected 'gauss-bonnet' or 'interior', got {boundary!r}")


def defect_from_angle_sums(F, total: np.ndarray, boundary: str) -> np.ndarray:
    """Θ(v) = (2π or π at boundary vertices, by the rule) − Σθ; 0 at vertices in no face."""
    full = np.full(len(total), 2 * np.pi)
    if boundary == "gauss-bonnet":
        loops = boundary_loops(F)
        if loops:
            full[np.concatenate(loops)] = np.pi
    referenced = np.zeros(len(total), dtype=bool)
    referenced[F.reshape(-1)] = True
    return np.where(referenced, full - total, 0.0)


def gaussian_curvature(V, F, *, boundary: str = "gauss-bonnet") -> np.ndarray:
    """Pointwise K(v) = Θ(v) / A(v), with A the mixed Voronoi area.

    Notes: §1.6.1 (K(v) = (2π − Σθᵢ)/A(v)). ``ValueError`` for a vertex with zero area.
    """
    A = mass_matrix(V, F).diagonal()
    v.nonzero_where(A > 0, "V: a vertex with zero area (in no face) has no pointwise curvature: vertex")
    return angle_defect(V, F, boundary=boundary) / A


def principal_curvatures(V, F) -> tuple[np.ndarray, np.ndarray]:
    """κ1,2 = H ± √max(H² − K, 0) per vertex from the discrete H (signed) and K.

    Notes: §1.6.1 with Definition 1.4.3 (K = κ1κ2, H = (κ1 + κ2)/2). Where the discrete H² < K the root is
    clamped to 0 (an umbilic to discretisation accuracy).
    """
    H = mean_curvature(V, F)
    K = gaussian_curvature(V, F)
    root = np.sqrt(np.maximum(H * H - K, 0.0))
    return H + root, H - root


def gauss_bonnet_defect(V, F) -> float:
    """Σ_v Θ(v) − 2πχ with the ``"gauss-bonnet"`` rule: zero to rounding on every mesh (discrete Gauss–Bonnet).

    Notes: §1.6.1 (angle deficits) with Definition 2.1.3 (χ = V − E + F).
    """
    V, F = _mesh(V, F)
    return float(np.sum(angle_defect(V, F)) - 2 * np.pi * euler_characteristic(F))
