"""drjit fast paths of the §1.6.1 mesh operators: per-face kernels (cotangents, mixed areas, corner angles, the
cotangent-weighted differences) and scatter-adds into the vertices, float64.

The reference's checks run first in numpy (shapes, index range, finiteness, degenerate faces); the kernels
compute the same closed forms: cot θₖ = −dₖ₊₁·dₖ₊₂ / ‖d₁ × d₂‖ with dₖ the edge opposite corner k, Meyer's mixed
areas, θₖ = atan2(‖d₁ × d₂‖, −dₖ₊₁·dₖ₊₂). The mean-curvature normal M⁻¹Cx is accumulated face by face,
Σ ½ cot θₖ (x_j − x_i), without assembling C. Agreement: rounding (sums in another order).
"""

from __future__ import annotations

import importlib

import numpy as np

from .. import _validate as v
from ..mesh import curvature as reference_curvature
from ..mesh import laplacian as reference
from . import backend, falls_back_to

__all__ = ["cotangent_laplacian", "mass_matrix", "angle_defect", "mean_curvature_normal", "mean_curvature"]


def _faces_kernel(V, F, *, check: bool = True):
    """drjit arrays per face: corners x0, x1, x2, opposite edges d0, d1, d2, 2A and the three cotangents."""
    import drjit as dr

    V, F = v.mesh(V, F)
    m = importlib.import_module(f"drjit.{backend().name}")
    buffer = m.Float64(np.ascontiguousarray(V).reshape(-1))
    index = [m.UInt32(np.ascontiguousarray(F[:, k], dtype=np.uint32)) for k in range(3)]

    def corner(i):
        return m.Array3f64(*(dr.gather(m.Float64, buffer, 3 * i + c) for c in range(3)))

    x = [corner(i) for i in index]
    d = (x[2] - x[1], x[0] - x[2], x[1] - x[0])
    doubled = dr.norm(dr.cross(d[1], d[2]))
    if check:
        reference.check_faces(V, np.asarray(doubled, dtype=np.float64))  # the reference's degenerate-face check
    cot = [-dr.dot(d[(k + 1) % 3], d[(k + 2) % 3]) / doubled for k in range(3)]
    return m, V, F, index, x, d, doubled, cot


def _scatter(m, n, values, index):
    """Σ over corners: out[index[k][f]] += values[k][f]."""
    import drjit as dr

    out = dr.zeros(m.Float64, n)
    for value, i in zip(values, index):
        dr.scatter_reduce(dr.ReduceOp.Add, out, value, i)
    return out


def _mixed_areas(m, d, doubled, cot):
    import drjit as dr

    area = 0.5 * doubled
    squared = [dr.dot(e, e) for e in d]
    obtuse = [c < 0 for c in cot]
    any_obtuse = obtuse[0] | obtuse[1] | obtuse[2]
    out = []
    for k in range(3):
        voronoi = (squared[(k + 1) % 3] * cot[(k + 1) % 3] + squared[(k + 2) % 3] * cot[(k + 2) % 3]) / 8
        out.append(dr.select(any_obtuse, dr.select(obtuse[k], area / 2, area / 4), voronoi))
    return out


@falls_back_to(reference.cotangent_laplacian)
def cotangent_laplacian(V, F):
    """Fast :func:`fgraphics.mesh.laplacian.cotangent_laplacian` (Notes: §1.6.1): drjit cotangents, scipy
    assembly."""
    import drjit as dr

    m, V, F, index, x, d, doubled, cot = _faces_kernel(V, F)
    half_cot = [0.5 * c for c in cot]
    dr.eval(*half_cot)  # the three rows by one kernel (scattering them into one buffer took a kernel each)
    return reference.assemble_stiffness(F, len(V), np.stack([np.asarray(c) for c in half_cot]))


@falls_back_to(reference.mass_matrix)
def mass_matrix(V, F, kind: str = "voronoi"):
    """Fast :func:`fgraphics.mesh.laplacian.mass_matrix` (Notes: §1.6.1)."""
    from scipy.sparse import diags

    if kind not in ("voronoi", "barycentric"):
        raise ValueError(f"kind: expected 'voronoi' or 'barycentric', got {kind!r}")
    m, V, F, index, x, d, doubled, cot = _faces_kernel(V, F, check=kind == "voronoi")
    corners = _mixed_areas(m, d, doubled, cot) if kind == "voronoi" else [doubled / 6] * 3
    return diags(np.asarray(_scatter(m, len(V), corners, index), dtype=np.float64)).tocsr()


@falls_back_to(reference_curvature.angle_defect)
def angle_defect(V, F, *, boundary: str = "gauss-bonnet"):
    """Fast :func:`fgraphics.mesh.curvature.angle_defect` (Notes: §1.6.1)."""
    import drjit as dr

    reference_curvature.check_boundary_rule(boundary)
    m, V, F, index, x, d, doubled, cot = _faces_kernel(V, F)
    angles = [dr.atan2(doubled, -dr.dot(d[(k + 1) % 3], d[(k + 2) % 3])) for k in range(3)]
    total = np.asarray(_scatter(m, len(V), angles, index), dtype=np.float64)
    return reference_curvature.defect_from_angle_sums(V, F, total, boundary)


@falls_back_to(reference_curvature.mean_curvature_normal)
def mean_curvature_normal(V, F):
    """Fast :func:`fgraphics.mesh.curvature.mean_curvature_normal` (Notes: Theorem 1.6.1, §1.6.1): Δx = M⁻¹Cx
    accumulated per face, C never assembled."""
    m, V, F, index, x, d, doubled, cot = _faces_kernel(V, F)
    n = len(V)
    A = np.asarray(_scatter(m, n, _mixed_areas(m, d, doubled, cot), index), dtype=np.float64)
    v.nonzero_where(A > 0, "V: a vertex with zero area (in no face) has no Laplacian: vertex")
    out = []
    for c in range(3):
        values, targets = [], []
        for k in range(3):  # corner k's cotangent weighs the edge (i, j) = (k+1, k+2), both ways
            i, j = (k + 1) % 3, (k + 2) % 3
            difference = x[j][c] - x[i][c]
            values += [0.5 * cot[k] * difference, -0.5 * cot[k] * difference]
            targets += [index[i], index[j]]
        out.append(np.asarray(_scatter(m, n, values, targets), dtype=np.float64) / A)
    return np.stack(out, -1)


@falls_back_to(reference_curvature.mean_curvature)
def mean_curvature(V, F, *, signed: bool = True):
    """Fast :func:`fgraphics.mesh.curvature.mean_curvature` (Notes: §1.6.1)."""
    return reference_curvature.mean_curvature_from_normal(V, F, mean_curvature_normal(V, F), signed)
