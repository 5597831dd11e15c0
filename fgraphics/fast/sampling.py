"""drjit fast paths of the §4.2.1 warps (:mod:`fgraphics.rendering.sampling`): the same mappings as the reference
(Shirley–Chiu concentric disk; z = 1 − 2u_y on the sphere; the lobe's cos α = u_x^(1/(n+1)) in Duff et al.'s
frame; the parallelogram's affine map), float64 or float32 kernels. The range check on u runs in numpy, as in the
reference."""

from __future__ import annotations

import numpy as np

from .. import _validate as v
from ..rendering import sampling as reference
from . import Batch, falls_back_to

__all__ = ["sample_uniform_hemisphere", "sample_cosine_hemisphere", "sample_uniform_sphere", "sample_lobe",
           "sample_parallelogram", "sample_uniform_triangle"]


def _disk(batch, u):
    """The concentric map in drjit: (px, py)."""
    import drjit as dr

    reference.checked_unit_square(u)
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

    reference.checked_unit_square(u)
    batch = Batch(precision, np.asarray(u))
    ux, uy = batch.columns(u, "u", 2)
    z = 1 - 2 * uy
    r = dr.sqrt(dr.maximum(0, 1 - z * z))
    s, c = dr.sincos(2 * dr.pi * ux)
    return batch.result([r * c, r * s, z])


@falls_back_to(reference.sample_lobe)
def sample_lobe(u, axis, n, *, precision: str = "float64") -> np.ndarray:
    """Fast :func:`fgraphics.rendering.sampling.sample_lobe` (Notes: Definition 4.1.6): the warp and the axis'
    frame (Duff et al. 2017, as :func:`fgraphics.rendering.sampling.frame`) in one kernel."""
    import drjit as dr

    reference.checked_unit_square(u)
    n = reference.checked_lobe_exponent(n)
    axis = reference.checked_directions(axis)
    batch = Batch(precision, np.asarray(u), axis)
    ux, uy = batch.columns(u, "u", 2)
    ax, ay, az = batch.columns(axis, "axis", 3)
    cos_a = dr.power(ux, 1 / (n + 1))
    sin_a = dr.sqrt(dr.maximum(0, 1 - cos_a * cos_a))
    s, c = dr.sincos(2 * dr.pi * uy)
    lx, ly = sin_a * c, sin_a * s
    sign = dr.select(az >= 0, 1.0, -1.0)
    a = -1 / (sign + az)
    b = ax * ay * a
    frame_s = (1 + sign * ax * ax * a, sign * b, -sign * ax)
    frame_t = (b, sign + ay * ay * a, -ay)
    axis_n = (ax, ay, az)
    return batch.result([lx * frame_s[k] + ly * frame_t[k] + cos_a * axis_n[k] for k in range(3)])


@falls_back_to(reference.sample_parallelogram)
def sample_parallelogram(u, corner, e1, e2, *, precision: str = "float64") -> np.ndarray:
    """Fast :func:`fgraphics.rendering.sampling.sample_parallelogram` (Notes: §4.1.3)."""
    reference.checked_unit_square(u)
    c, a, b = (v.vectors(x, name, 3) for x, name in ((corner, "corner"), (e1, "e1"), (e2, "e2")))
    batch = Batch(precision, np.asarray(u), c, a, b)
    ux, uy = batch.columns(u, "u", 2)
    C, A, B = (batch.columns(x, name, 3) for x, name in ((c, "corner"), (a, "e1"), (b, "e2")))
    return batch.result([C[k] + ux * A[k] + uy * B[k] for k in range(3)])


@falls_back_to(reference.sample_uniform_triangle)
def sample_uniform_triangle(u, p0, p1, p2, *, precision: str = "float64") -> np.ndarray:
    """Fast :func:`fgraphics.rendering.sampling.sample_uniform_triangle` (Notes: §4.1.3): t = √(1 − u_x),
    barycentrics (1 − t, t u_y) on (p1, p2)."""
    import drjit as dr

    reference.checked_unit_square(u)
    (a, b, c), _ = reference.checked_triangle(p0, p1, p2)  # the reference's degenerate-triangle check
    batch = Batch(precision, np.asarray(u), a, b, c)
    ux, uy = batch.columns(u, "u", 2)
    A, B, C = (batch.columns(x, name, 3) for x, name in ((a, "p0"), (b, "p1"), (c, "p2")))
    t = dr.sqrt(1 - ux)
    b1, b2 = 1 - t, t * uy
    return batch.result([A[k] * (1 - b1 - b2) + B[k] * b1 + C[k] * b2 for k in range(3)])
