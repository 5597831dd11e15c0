"""drjit fast paths of the §4.2.1 warps (:mod:`fgraphics.rendering.sampling`): the same mappings as the reference
(Shirley–Chiu concentric disk; z = 1 − 2u_y on the sphere), float64 or float32 kernels. The range check on u
runs in numpy, as in the reference."""

from __future__ import annotations

import numpy as np

from ..rendering import sampling as reference
from . import Batch, falls_back_to

__all__ = ["sample_uniform_hemisphere", "sample_cosine_hemisphere", "sample_uniform_sphere"]


def _disk(batch, u):
    """The concentric map in drjit: (px, py)."""
    import drjit as dr

    reference._unit_square(u)
    ux, uy = batch.columns(u, "u", 2)
    x, y = 2 * ux - 1, 2 * uy - 1
    steep = dr.abs(x) < dr.abs(y)
    r = dr.select(steep, y, x)
    other = dr.select(steep, x, y)
    phi = 0.25 * dr.pi * other / dr.select(r == 0, 1, r)
    phi = dr.select(steep, 0.5 * dr.pi - phi, phi)
    phi = dr.select((x == 0) & (y == 0), 0, phi)
    s, c = dr.sincos(phi)
    return r * c, r * s


@falls_back_to(reference.sample_uniform_hemisphere)
def sample_uniform_hemisphere(u, *, precision: str = "float64") -> np.ndarray:
    """Fast :func:`fgraphics.rendering.sampling.sample_uniform_hemisphere` (Notes: §4.2.1)."""
    import drjit as dr

    batch = Batch(precision, np.asarray(u))
    px, py = _disk(batch, u)
    z = 1 - px * px - py * py
    scale = dr.sqrt(z + 1)
    return batch.result([px * scale, py * scale, z])


@falls_back_to(reference.sample_cosine_hemisphere)
def sample_cosine_hemisphere(u, *, precision: str = "float64") -> np.ndarray:
    """Fast :func:`fgraphics.rendering.sampling.sample_cosine_hemisphere` (Notes: §4.2.1)."""
    import drjit as dr

    batch = Batch(precision, np.asarray(u))
    px, py = _disk(batch, u)
    return batch.result([px, py, dr.sqrt(dr.maximum(0, 1 - px * px - py * py))])


@falls_back_to(reference.sample_uniform_sphere)
def sample_uniform_sphere(u, *, precision: str = "float64") -> np.ndarray:
    """Fast :func:`fgraphics.rendering.sampling.sample_uniform_sphere` (Notes: §4.2.1)."""
    import drjit as dr

    reference._unit_square(u)
    batch = Batch(precision, np.asarray(u))
    ux, uy = batch.columns(u, "u", 2)
    z = 1 - 2 * uy
    r = dr.sqrt(dr.maximum(0, 1 - z * z))
    s, c = dr.sincos(2 * dr.pi * ux)
    return batch.result([r * c, r * s, z])
