"""Sampling directions and points for the Monte Carlo estimators of §4.2.1: each a triad ``sample_*`` (warp
from uniform [0, 1)² samples), ``*_pdf`` (density, its measure stated) and ``invert_*`` (the inverse warp)
where it exists.

Conventions
-----------
* Local frame: the surface normal is +z; θ is measured from it, φ counter-clockwise from +x.
* Measures: hemisphere and sphere pdfs are per unit **solid angle** (sr⁻¹); triangle and parallelogram pdfs per
  unit **area**; :func:`solid_angle_pdf` converts area → solid angle, p_ω = p_A ‖x − x'‖² / |cos θ_s| (§4.1.3's
  dω = cos θ_s dA / ‖x − x'‖²).
* The hemisphere, cosine-hemisphere, sphere and triangle warps are the same mappings as Mitsuba 3's
  ``mi.warp.square_to_*`` (Shirley–Chiu concentric disk; z = 1 − 2u_y on the sphere; √(1 − u_x) on the triangle),
  so equal inputs give equal outputs.
* Pdfs are zero outside their domain (below the horizon, outside the lobe's hemisphere of support is *not* cut:
  the lobe pdf lives on the whole sphere around its axis).
"""

from __future__ import annotations

import numpy as np

from .. import _validate as v
from .._linalg import scaled_norm

__all__ = [
    "square_to_disk_concentric", "disk_concentric_to_square",
    "sample_uniform_hemisphere", "uniform_hemisphere_pdf", "invert_uniform_hemisphere",
    "sample_cosine_hemisphere", "cosine_hemisphere_pdf", "invert_cosine_hemisphere",
    "sample_uniform_sphere", "uniform_sphere_pdf", "invert_uniform_sphere",
    "stratified_samples",
    "sample_lobe", "lobe_pdf", "invert_lobe",
    "sample_uniform_triangle", "uniform_triangle_pdf", "invert_uniform_triangle",
    "sample_parallelogram", "parallelogram_pdf",
    "solid_angle_pdf", "frame",
]


def checked_unit_square(u):
    u = v.vectors(u, "u", 2)
    if np.any((u < 0) | (u > 1)):
        raise ValueError("u: expected samples in [0, 1]²")
    return u


def checked_directions(w, name: str = "w"):
    return v.unit_vectors(w, name, 3, atol=1e-6)


def square_to_disk_concentric(u) -> np.ndarray:
    """Shirley–Chiu's concentric map [0, 1]² → unit disk (area-preserving up to the constant π/4 · 4).

    Notes: §4.2.1 (the warp under cosine and hemisphere sampling). x = 2u_x − 1, y = 2u_y − 1; if |x| < |y|:
    r = y, φ = π/2 − (π/4)(x/y), else r = x, φ = (π/4)(y/x); the point is r (cos φ, sin φ).

    Parameters
    ----------
    u : (..., 2) array
        Points of the unit square [0, 1]².

    Returns
    -------
    (..., 2) array
        Points of the unit disk.

    Examples
    --------
    >>> square_to_disk_concentric([[0.5, 0.5], [1.0, 0.5]]).tolist()  # the centre and the right edge
    [[0.0, 0.0], [1.0, 0.0]]
    """
    u = checked_unit_square(u)
    x, y = 2 * u[..., 0] - 1, 2 * u[..., 1] - 1
    steep = np.abs(x) < np.abs(y)
    r = np.where(steep, y, x)
    with np.errstate(invalid="ignore", divide="ignore"):
        phi = np.where(steep, 0.5 * np.pi - 0.25 * np.pi * x / y, 0.25 * np.pi * y / x)
    phi = np.where((x == 0) & (y == 0), 0.0, phi)
    return np.stack([r * np.cos(phi), r * np.sin(phi)], -1)


def disk_concentric_to_square(p) -> np.ndarray:
    """The inverse of :func:`square_to_disk_concentric`.

    Notes: §4.2.1.

    Parameters
    ----------
    p : (..., 2) array
        Points of the closed unit disk.

    Returns
    -------
    (..., 2) array
        u ∈ [0, 1]².

    Examples
    --------
    >>> disk_concentric_to_square([[0.0, 0.0], [1.0, 0.0]]).tolist()
    [[0.5, 0.5], [1.0, 0.5]]
    """
    p = v.vectors(p, "p", 2)
    r = np.hypot(p[..., 0], p[..., 1])
    phi = np.arctan2(p[..., 1], p[..., 0])
    phi = np.where(phi < -0.25 * np.pi, phi + 2 * np.pi, phi)  # φ ∈ [−π/4, 7π/4)
    # the four wedges of the forward map, back to (x, y) ∈ [−1, 1]²
    w1 = phi < 0.25 * np.pi
    w2 = (phi >= 0.25 * np.pi) & (phi < 0.75 * np.pi)
    w3 = (phi >= 0.75 * np.pi) & (phi < 1.25 * np.pi)
    x = np.select([w1, w2, w3], [r, r * (0.5 * np.pi - phi) / (0.25 * np.pi), -r],
                  default=r * (phi - 1.5 * np.pi) / (0.25 * np.pi))
    y = np.select([w1, w2, w3], [r * phi / (0.25 * np.pi), r, -r * (phi - np.pi) / (0.25 * np.pi)], default=-r)
    return np.stack([(x + 1) / 2, (y + 1) / 2], -1)


def sample_uniform_hemisphere(u) -> np.ndarray:
    """A direction uniform over the upper hemisphere: p = disk(u), z = 1 − ‖p‖², (x, y) = p √(1 + z).

    Notes: §4.2.1 (uniform sampling of Ω). Pdf :func:`uniform_hemisphere_pdf` = 1/2π.

    Parameters
    ----------
    u : (..., 2) array
        Points of the unit square [0, 1]².

    Returns
    -------
    (..., 3) array
        Unit directions with z ≥ 0.

    Examples
    --------
    >>> sample_uniform_hemisphere([0.5, 0.5]).tolist()  # the disk's centre p = 0: the pole z = 1 − ‖p‖²
    [0.0, 0.0, 1.0]
    """
    p = square_to_disk_concentric(u)
    z = 1 - np.sum(p * p, -1)
    return np.concatenate([p * np.sqrt(z + 1)[..., None], z[..., None]], -1)


def uniform_hemisphere_pdf(w) -> np.ndarray:
    """1/2π per steradian for z > 0 (zero below the horizon).

    Notes: §4.2.1.

    Parameters
    ----------
    w : (..., 3) array
        Unit directions in the local frame (n̂ = +z).

    Returns
    -------
    (...) array
        The density per steradian.

    Examples
    --------
    >>> float(uniform_hemisphere_pdf([0.0, 0, 1]) * 2 * np.pi)  # 1/(2π) per steradian
    1.0
    """
    w = checked_directions(w)
    return np.where(w[..., 2] > 0, 0.5 / np.pi, 0.0)


def invert_uniform_hemisphere(w) -> np.ndarray:
    """u with ``sample_uniform_hemisphere(u) = w`` (z > 0).

    Notes: §4.2.1.

    Parameters
    ----------
    w : (..., 3) array
        Unit directions in the local frame (n̂ = +z).

    Returns
    -------
    (..., 2) array
        u ∈ [0, 1]².

    Examples
    --------
    >>> invert_uniform_hemisphere([0.0, 0, 1]).tolist()  # the pole comes from the square's centre
    [0.5, 0.5]
    """
    w = checked_directions(w)
    scale = np.sqrt(1 + w[..., 2])
    return disk_concentric_to_square(w[..., :2] / scale[..., None])


def sample_cosine_hemisphere(u) -> np.ndarray:
    """Malley's method: p = disk(u), z = √(1 − ‖p‖²); density cos θ / π.

    Notes: §4.2.1 (importance sampling of the cosine in the reflection integral).

    Parameters
    ----------
    u : (..., 2) array
        Points of the unit square [0, 1]².

    Returns
    -------
    (..., 3) array
        Unit directions with z ≥ 0.

    Examples
    --------
    >>> sample_cosine_hemisphere([0.5, 0.5]).tolist()  # the disk's centre lifts to the pole
    [0.0, 0.0, 1.0]
    """
    p = square_to_disk_concentric(u)
    z = np.sqrt(np.maximum(0.0, 1 - np.sum(p * p, -1)))
    return np.concatenate([p, z[..., None]], -1)


def cosine_hemisphere_pdf(w) -> np.ndarray:
    """cos θ / π per steradian for z > 0, else 0.

    Notes: §4.2.1.

    Parameters
    ----------
    w : (..., 3) array
        Unit directions in the local frame (n̂ = +z).

    Returns
    -------
    (...) array
        The density per steradian.

    Examples
    --------
    >>> round(float(cosine_hemisphere_pdf([0.6, 0, 0.8]) * np.pi), 12)  # cos θ/π
    0.8
    """
    w = checked_directions(w)
    return np.where(w[..., 2] > 0, w[..., 2] / np.pi, 0.0)


def invert_cosine_hemisphere(w) -> np.ndarray:
    """u with ``sample_cosine_hemisphere(u) = w``.

    Notes: §4.2.1.

    Parameters
    ----------
    w : (..., 3) array
        Unit directions in the local frame (n̂ = +z).

    Returns
    -------
    (..., 2) array
        u ∈ [0, 1]².

    Examples
    --------
    >>> invert_cosine_hemisphere([0.0, 0, 1]).tolist()
    [0.5, 0.5]
    """
    return disk_concentric_to_square(checked_directions(w)[..., :2])


def sample_uniform_sphere(u) -> np.ndarray:
    """z = 1 − 2u_y, φ = 2πu_x: a direction uniform over S² (pdf 1/4π).

    Notes: §4.2.1 (and ambient occlusion, Def 4.2.3, over the whole sphere).

    Parameters
    ----------
    u : (..., 2) array
        Points of the unit square [0, 1]².

    Returns
    -------
    (..., 3) array
        Unit directions.

    Examples
    --------
    >>> sample_uniform_sphere([0.0, 0.0]).round(12).tolist()  # u₁ = 0: the north pole
    [0.0, 0.0, 1.0]
    """
    u = checked_unit_square(u)
    z = 1 - 2 * u[..., 1]
    r = np.sqrt(np.maximum(0.0, 1 - z * z))
    phi = 2 * np.pi * u[..., 0]
    return np.stack([r * np.cos(phi), r * np.sin(phi), z], -1)


def uniform_sphere_pdf(w) -> np.ndarray:
    """1/4π per steradian.

    Notes: §4.2.1.

    Parameters
    ----------
    w : (..., 3) array
        Unit directions in the local frame (n̂ = +z).

    Returns
    -------
    (...) array
        1/4π everywhere.

    Examples
    --------
    >>> float(uniform_sphere_pdf([0.0, 0, -1]) * 4 * np.pi)  # 1/(4π)
    1.0
    """
    return np.full(checked_directions(w).shape[:-1], 0.25 / np.pi)


def invert_uniform_sphere(w) -> np.ndarray:
    """u with ``sample_uniform_sphere(u) = w``.

    Notes: §4.2.1.

    Parameters
    ----------
    w : (..., 3) array
        Unit directions in the local frame (n̂ = +z).

    Returns
    -------
    (..., 2) array
        u ∈ [0, 1]².

    Examples
    --------
    >>> invert_uniform_sphere([0.0, 0, 1]).tolist()[0]  # u₁ = (1 − z)/2 = 0 at the north pole
    0.0
    """
    w = checked_directions(w)
    phi = np.mod(np.arctan2(w[..., 1], w[..., 0]), 2 * np.pi)
    return np.stack([phi / (2 * np.pi), (1 - w[..., 2]) / 2], -1)


def stratified_samples(n_u: int, n_v: int, rng: np.random.Generator) -> np.ndarray:
    """Jittered samples: one uniform point in each of the n_u × n_v cells of [0, 1)², ``(n_u · n_v, 2)``.

    Notes: §4.2.1 (the stratified estimator). Feed them to any warp above.

    Parameters
    ----------
    n_u, n_v : int
        The grid's cells along u and v (≥ 1).
    rng : numpy.random.Generator
        The random stream.

    Returns
    -------
    (n_u · n_v, 2) array
        One uniform point per cell, cells in row-major order.

    Examples
    --------
    >>> u = stratified_samples(2, 2, np.random.default_rng(0))  # one point in each quarter of the square
    >>> sorted((np.floor(u * 2) / 2).tolist())
    [[0.0, 0.0], [0.0, 0.5], [0.5, 0.0], [0.5, 0.5]]
    """
    for n, name in ((n_u, "n_u"), (n_v, "n_v")):
        if isinstance(n, bool) or not isinstance(n, (int, np.integer)) or n < 1:
            raise ValueError(f"{name}: expected a positive integer, got {n!r}")
    i, j = np.meshgrid(np.arange(n_u), np.arange(n_v), indexing="ij")
    jitter = rng.uniform(size=(n_u, n_v, 2))
    return np.stack([(i + jitter[..., 0]) / n_u, (j + jitter[..., 1]) / n_v], -1).reshape(-1, 2)


def frame(n) -> np.ndarray:
    """A right-handed orthonormal frame (s, t, n̂) as ``(..., 3, 3)`` rows, from the unit n̂ (Duff et al. 2017).

    Notes: §4.1.3 (the local frame of the reflection integral). ``local @ frame(n)`` takes local directions to
    world space.

    Parameters
    ----------
    n : (..., 3) array
        Unit normals.

    Returns
    -------
    (..., 3, 3) array
        Rows s, t, n̂ (right-handed, orthonormal).

    Examples
    --------
    >>> F = frame([0.0, 0, 1])  # rows s, t, n̂
    >>> F[2].tolist(), bool(np.allclose(F @ F.T, np.eye(3)))
    ([0.0, 0.0, 1.0], True)
    """
    n = checked_directions(n, "n")
    sign = np.where(n[..., 2] >= 0, 1.0, -1.0)
    a = -1 / (sign + n[..., 2])
    b = n[..., 0] * n[..., 1] * a
    s = np.stack([1 + sign * n[..., 0] ** 2 * a, sign * b, -sign * n[..., 0]], -1)
    t = np.stack([b, sign + n[..., 1] ** 2 * a, -n[..., 1]], -1)
    return np.stack([s, t, n], -2)


def checked_lobe_exponent(n):
    n = v.finite_scalar(n, "n")
    if n < 0:
        raise ValueError(f"n: expected a lobe exponent ≥ 0, got {n}")
    return n


def sample_lobe(u, axis, n) -> np.ndarray:
    """Directions with density ∝ (axis·ω)ⁿ on the hemisphere around ``axis``: cos α = u_x^(1/(n+1)),
    φ = 2πu_y, in the axis' frame.

    Notes: Definition 4.1.6 (the notes' specular lobe ρ (R(ω_i)·ω_r)ⁿ, sampled in proportion to it).

    Parameters
    ----------
    u : (..., 2) array
        Points of the unit square [0, 1]².
    axis : (..., 3) array
        The lobe's unit axis (the mirror direction).
    n : float
        The lobe exponent, n ≥ 0.

    Returns
    -------
    (..., 3) array
        Unit directions with axis·ω ≥ 0.

    Examples
    --------
    >>> sample_lobe([1.0, 0.3], [0.0, 0, 1], 10.0).round(12).tolist()  # cos α = u₁^(1/(n+1)) = 1: the axis
    [0.0, 0.0, 1.0]
    """
    u = checked_unit_square(u)
    n = checked_lobe_exponent(n)
    axis = checked_directions(axis, "axis")
    cos_a = u[..., 0] ** (1 / (n + 1))
    sin_a = np.sqrt(np.maximum(0.0, 1 - cos_a * cos_a))
    phi = 2 * np.pi * u[..., 1]
    local = np.stack([sin_a * np.cos(phi), sin_a * np.sin(phi), cos_a], -1)
    return np.einsum("...i,...ij->...j", local, frame(axis))


def lobe_pdf(w, axis, n) -> np.ndarray:
    """(n + 1)/(2π) (axis·ω)ⁿ per steradian where axis·ω > 0, else 0.

    Notes: Definition 4.1.6.

    Parameters
    ----------
    w : (..., 3) array
        Unit directions.
    axis : (..., 3) array
        The lobe's unit axis.
    n : float
        The lobe exponent, n ≥ 0.

    Returns
    -------
    (...) array
        The density per steradian.

    Examples
    --------
    >>> float(lobe_pdf([0.0, 0, 1], [0.0, 0, 1], 2.0) * 2 * np.pi)  # (n + 1)/(2π) cosⁿ α on the axis
    3.0
    """
    w = checked_directions(w)
    axis = checked_directions(axis, "axis")
    n = checked_lobe_exponent(n)
    c = np.sum(w * axis, -1)
    return np.where(c > 0, (n + 1) / (2 * np.pi) * np.maximum(c, 0.0) ** n, 0.0)


def invert_lobe(w, axis, n) -> np.ndarray:
    """u with ``sample_lobe(u, axis, n) = w``.

    Notes: Definition 4.1.6.

    Parameters
    ----------
    w : (..., 3) array
        Unit directions with axis·ω ≥ 0.
    axis : (..., 3) array
        The lobe's unit axis.
    n : float
        The lobe exponent, n ≥ 0.

    Returns
    -------
    (..., 2) array
        u ∈ [0, 1]².

    Examples
    --------
    >>> invert_lobe([0.0, 0, 1], [0.0, 0, 1], 10.0).tolist()[0]  # the axis: u₁ = cos^(n+1) α = 1
    1.0
    """
    w = checked_directions(w)
    n = checked_lobe_exponent(n)
    local = np.einsum("...ij,...j->...i", frame(checked_directions(axis, "axis")), w)
    phi = np.mod(np.arctan2(local[..., 1], local[..., 0]), 2 * np.pi)
    return np.stack([np.clip(local[..., 2], 0, 1) ** (n + 1), phi / (2 * np.pi)], -1)


def checked_triangle(p0, p1, p2):
    p = [v.vectors(x, name, 3) for x, name in ((p0, "p0"), (p1, "p1"), (p2, "p2"))]
    area = 0.5 * scaled_norm(np.cross(p[1] - p[0], p[2] - p[0]))  # no underflow of its square
    v.nonzero_where(area > 0, "p0, p1, p2: a degenerate triangle has no area to sample")
    return p, area


def sample_uniform_triangle(u, p0, p1, p2) -> np.ndarray:
    """A point uniform on the triangle: t = √(1 − u_x), barycentrics (1 − t, t u_y) on (p1, p2).

    Notes: §4.1.3 (the area form of the reflection integral: sampling an emitter's surface).

    Parameters
    ----------
    u : (..., 2) array
        Points of the unit square [0, 1]².
    p0, p1, p2 : (..., 3) arrays
        The triangle's corners (non-degenerate).

    Returns
    -------
    (..., 3) array
        Points of the triangle.

    Examples
    --------
    >>> sample_uniform_triangle([0.0, 0.0], [0.0, 0, 0], [1.0, 0, 0], [0.0, 1, 0]).tolist()
    [0.0, 0.0, 0.0]
    """
    u = checked_unit_square(u)
    (a, b, c), _ = checked_triangle(p0, p1, p2)
    t = np.sqrt(1 - u[..., 0])
    b1, b2 = (1 - t)[..., None], (t * u[..., 1])[..., None]
    return a * (1 - b1 - b2) + b * b1 + c * b2


def invert_uniform_triangle(x, p0, p1, p2, *, atol: float = 1e-9) -> np.ndarray:
    """u with ``sample_uniform_triangle(u, p0, p1, p2) = x``: the barycentrics (b₁, b₂) of x on (p1, p2), then
    t = 1 − b₁, u = (1 − t², b₂/t) (u_y = 0 at x = p1, where t = 0 and every u_y maps there).

    Notes: §4.1.3 (sampling an emitter's surface), the inverse that the other warps have. ``ValueError`` for a
    point off the triangle: farther than ``atol`` · (its longest edge) from its plane or from its edges.

    Parameters
    ----------
    x : (..., 3) array
        Points on the triangle.
    p0, p1, p2 : (..., 3) arrays
        Its corners (non-degenerate).
    atol : float
        The tolerance of "on the triangle", relative to its longest edge.

    Returns
    -------
    (..., 2) array
        u ∈ [0, 1]².

    Examples
    --------
    >>> invert_uniform_triangle([0.0, 0, 0], [0.0, 0, 0], [1.0, 0, 0], [0.0, 1, 0]).tolist()  # the first corner
    [0.0, 0.0]
    """
    x = v.vectors(x, "x", 3)
    (a, b, c), _ = checked_triangle(p0, p1, p2)
    e1, e2, d = b - a, c - a, x - a
    g11, g12, g22 = np.sum(e1 * e1, -1), np.sum(e1 * e2, -1), np.sum(e2 * e2, -1)
    r1, r2 = np.sum(e1 * d, -1), np.sum(e2 * d, -1)
    det = g11 * g22 - g12 * g12
    b1, b2 = (g22 * r1 - g12 * r2) / det, (g11 * r2 - g12 * r1) / det
    size = np.sqrt(np.maximum(np.maximum(g11, g22), np.sum((c - b) ** 2, -1)))
    off_plane = np.linalg.norm(d - b1[..., None] * e1 - b2[..., None] * e2, axis=-1)
    slack = atol * size / np.sqrt(np.minimum(g11, g22))  # atol · size as a barycentric distance, roughly
    v.nonzero_where((off_plane <= atol * size) & (b1 >= -slack) & (b2 >= -slack) & (b1 + b2 <= 1 + slack),
                    "x: not a point of the triangle (p0, p1, p2)")
    b1, b2 = np.clip(b1, 0, 1), np.clip(b2, 0, 1)
    t = np.clip(1 - b1, 0, 1)
    with np.errstate(divide="ignore", invalid="ignore"):
        uy = np.where(t > 0, b2 / t, 0.0)
    return np.stack([1 - t * t, np.clip(uy, 0, 1)], -1)


def uniform_triangle_pdf(p0, p1, p2) -> np.ndarray:
    """1/A per unit area.

    Notes: §4.1.3.

    Parameters
    ----------
    p0, p1, p2 : (..., 3) arrays
        The triangle's corners.

    Returns
    -------
    (...) array
        1/A per unit area.

    Examples
    --------
    >>> float(uniform_triangle_pdf([0.0, 0, 0], [2.0, 0, 0], [0.0, 2, 0]))  # 1/A = 1/2
    0.5
    """
    return 1 / checked_triangle(p0, p1, p2)[1]


def sample_parallelogram(u, corner, e1, e2) -> np.ndarray:
    """x = corner + u_x e1 + u_y e2, uniform on the parallelogram.

    Notes: §4.1.3 (a rectangular area light).

    Parameters
    ----------
    u : (..., 2) array
        Points of the unit square [0, 1]².
    corner : (..., 3) array
        One corner.
    e1, e2 : (..., 3) arrays
        Its two edges from that corner (independent).

    Returns
    -------
    (..., 3) array
        Points of the parallelogram.

    Examples
    --------
    >>> sample_parallelogram([0.5, 0.5], [0.0, 0, 1], [2.0, 0, 0], [0.0, 2, 0]).tolist()  # c + u₁ e₁ + u₂ e₂
    [1.0, 1.0, 1.0]
    """
    u = checked_unit_square(u)
    c, a, b = (v.vectors(x, name, 3) for x, name in ((corner, "corner"), (e1, "e1"), (e2, "e2")))
    return c + u[..., :1] * a + u[..., 1:] * b


def parallelogram_pdf(e1, e2) -> np.ndarray:
    """1/‖e1 × e2‖ per unit area.

    Notes: §4.1.3.

    Parameters
    ----------
    e1, e2 : (..., 3) arrays
        The parallelogram's edges.

    Returns
    -------
    (...) array
        1/A per unit area.

    Examples
    --------
    >>> float(parallelogram_pdf([2.0, 0, 0], [0.0, 2, 0]))  # 1/‖e₁ × e₂‖
    0.25
    """
    area = scaled_norm(np.cross(v.vectors(e1, "e1", 3), v.vectors(e2, "e2", 3)))
    v.nonzero_where(area > 0, "e1, e2: a degenerate parallelogram has no area to sample")
    return 1 / area


def solid_angle_pdf(pdf_area, x, y, n_y) -> np.ndarray:
    """p_ω = p_A ‖x − y‖² / |cos θ_s|, cos θ_s = n̂_y·(x − y)/‖x − y‖: the density of the direction from x to a
    point y sampled on a surface with density p_A.

    Notes: §4.1.3 (dω_i = cos θ_s dA / ‖x − x'‖²). ``ValueError`` where y = x or the surface is seen edge-on.

    Parameters
    ----------
    pdf_area : float or (...) array
        p_A, per unit area.
    x : (..., 3) array
        The shading point.
    y : (..., 3) array
        The sampled surface points.
    n_y : (..., 3) array
        Unit surface normals at y.

    Returns
    -------
    (...) array
        p_ω per steradian.

    Examples
    --------
    >>> # a light point y = (0, 0, 2) facing down at the origin: p_ω = p_A r²/cos θ_s = 1 · 4 / 1
    >>> float(solid_angle_pdf(1.0, [0.0, 0, 0], [0.0, 0, 2], [0.0, 0, -1]))
    4.0
    """
    p = v.finite_array(pdf_area, "pdf_area")
    x, y = v.vectors(x, "x", 3), v.vectors(y, "y", 3)
    n = checked_directions(n_y, "n_y")
    d = x - y
    r2 = np.sum(d * d, -1)
    v.nonzero_where(r2 > 0, "x, y: the sampled point coincides with x")
    cos_s = np.abs(np.sum(n * d, -1)) / np.sqrt(r2)
    v.nonzero_where(cos_s > 0, "n_y: the sampled surface is seen edge-on (cos θ_s = 0): infinite density")
    return p * r2 / cos_s
