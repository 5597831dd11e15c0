"""Implicit curves and surfaces f(x) = 0 (§2.1.1): normals, tangent lines and planes, the inside/on/outside test,
combination, and curvature (Goldman 2005) — from the value, gradient and Hessian of f at a point.

Conventions
-----------
* f < 0 inside, f = 0 on, f > 0 outside (the notes' sign test); the normal ∇f points outward.
* Inputs are arrays: values ``(...)``, gradients ``(..., n)``, Hessians ``(..., n, n)`` with n = 2 (curves) or
  3 (surfaces). A point with ∇f = 0 is singular (no normal, no tangent plane): ``ValueError``.
* "On" means within a distance: |f| / ‖∇f‖ ≤ ``atol`` (the first-order distance to the zero set) when the
  gradient is given, |f| ≤ ``atol`` otherwise.
* Curvature signs match :mod:`fgraphics.surfaces` with N̂ = ∇f/‖∇f‖: a sphere |x|² − r² has κ1 = κ2 = H = −1/r,
  K = 1/r². For plane curves κ = div(∇f/‖∇f‖), +1/r on a circle (the signed curvature of its counter-clockwise
  traversal).
"""

from __future__ import annotations

import numpy as np

from . import _validate as v
from ._linalg import scaled_norm

__all__ = [
    "implicit_normal",
    "tangent_plane_residual",
    "classify",
    "union",
    "intersection",
    "difference",
    "implicit_gaussian_curvature",
    "implicit_mean_curvature",
    "implicit_principal_curvatures",
    "implicit_curve_curvature",
]


def _gradient(gradient, dims=(2, 3)):
    d = v.vectors(gradient, "gradient", dims)
    length = scaled_norm(d)  # ‖∇f‖ from 1e-300 to 1e300 (√(d·d) under- or overflows past 1e∓154)
    v.nonzero_where(length > 0, "gradient: ∇f = 0 is a singular point of f = 0 (no normal)")
    return d, length


def _hessian(gradient, hessian, dim):
    """∇f and H_f divided by m = max |∂f/∂xᵢ| (with ‖∇f‖/m): the curvatures are homogeneous of degree 0 in
    (∇f, H_f) — f and c·f have one zero set — so they are computed at size 1, whatever the scale of f."""
    d, _ = _gradient(gradient, (dim,))
    Hf = v.finite_array(hessian, "hessian")
    if Hf.shape != d.shape + (dim,):
        raise ValueError(f"hessian: expected shape {d.shape + (dim,)}, got shape {Hf.shape}")
    m = np.max(np.abs(d), axis=-1)[..., None]
    d = d / m
    Hf = Hf / m[..., None]
    return d, np.linalg.norm(d, axis=-1), 0.5 * (Hf + np.swapaxes(Hf, -1, -2))


def implicit_normal(gradient, *, unit: bool = True) -> np.ndarray:
    """The normal n = ∇f(p) of f = 0 at p (outward), normalised to ∇f/‖∇f‖ unless ``unit=False``.

    Notes: Definition 2.1.1 and §2.1.1 (n = ∇f(p)).

    Parameters
    ----------
    gradient : (..., 2) or (..., 3) array
        ∇f(p) ≠ 0.
    unit : bool
        Normalise.

    Returns
    -------
    array of the gradient's shape
        n.

    Examples
    --------
    >>> # the unit sphere f = x² + y² + z² − 1 at (0, 0, 1): ∇f = (0, 0, 2)
    >>> implicit_normal([0.0, 0, 2]).tolist()
    [0.0, 0.0, 1.0]
    """
    d, length = _gradient(gradient)
    return d / length[..., None] if unit else d


def tangent_plane_residual(r, p, gradient) -> np.ndarray:
    """(r − p)·∇f(p): zero exactly when r lies on the tangent line (plane) of f = 0 at p.

    Notes: §2.1.1 (the tangent line or plane (r − p)·∇f(p) = 0).

    Parameters
    ----------
    r : (..., n) array
        Points to test.
    p : (..., n) array
        Points of f = 0.
    gradient : (..., n) array
        ∇f(p).

    Returns
    -------
    (...) array

    Examples
    --------
    >>> # the tangent plane of the unit sphere at p = (0, 0, 1): (r − p) · ∇f
    >>> float(tangent_plane_residual([5.0, -3, 1], [0.0, 0, 1], [0.0, 0, 2]))
    0.0
    """
    d, _ = _gradient(gradient)
    r = v.vectors(r, "r", d.shape[-1])
    p = v.vectors(p, "p", d.shape[-1])
    return np.sum((r - p) * d, axis=-1)


def classify(value, gradient=None, *, atol: float = 1e-12) -> np.ndarray:
    """−1 inside (f < 0), 0 on (f = 0 within the tolerance), +1 outside (f > 0), as an int array.

    Notes: §2.1.1 (the sign test). "On" is |f|/‖∇f‖ ≤ ``atol`` with the gradient (a distance), |f| ≤ ``atol``
    without it — an exact f = 0 test is meaningless in floating point.

    Parameters
    ----------
    value : (...) array
        f at the points.
    gradient : (..., n) array or None
        ∇f there (for a distance tolerance).
    atol : float
        The on-surface tolerance.

    Returns
    -------
    (...) int array
        −1, 0 or +1.

    Examples
    --------
    >>> # f = x² + y² − 1 at the centre, on the circle and outside
    >>> classify([-1.0, 0.0, 3.0]).tolist()
    [-1, 0, 1]
    """
    f = v.finite_array(value, "value")
    atol = v.positive_scalar(atol, "atol")
    scale = np.ones_like(f) if gradient is None else _gradient(gradient)[1]
    if scale.shape != f.shape:
        raise ValueError(f"gradient: expected one gradient per value, shape {f.shape} + (n,)")
    return np.where(np.abs(f) / scale <= atol, 0, np.sign(f)).astype(np.int64)


def union(*values) -> np.ndarray:
    """The union of the solids f_i < 0: min_i f_i (zero on the union's boundary).

    Notes: §2.1.1, combination. The notes say implicit surfaces combine "by simply adding them"; f + g = 0 is
    neither the union nor the intersection of f = 0 and g = 0 (docs/errata.md, E2.1-1). min/max are.

    Parameters
    ----------
    *values : arrays
        f_i at the same points (broadcast).

    Returns
    -------
    array
        min_i f_i.

    Examples
    --------
    >>> float(union(0.5, -0.25))  # min: inside either
    -0.25
    """
    if len(values) < 1:
        raise ValueError("union: expected at least one implicit function value")
    return np.minimum.reduce(np.broadcast_arrays(*(v.finite_array(x, "values") for x in values)))


def intersection(*values) -> np.ndarray:
    """The intersection of the solids f_i < 0: max_i f_i.

    Notes: §2.1.1, combination (docs/errata.md, E2.1-1).

    Parameters
    ----------
    *values : arrays
        f_i at the same points (broadcast).

    Returns
    -------
    array
        max_i f_i.

    Examples
    --------
    >>> float(intersection(0.5, -0.25))  # max: inside both
    0.5
    """
    if len(values) < 1:
        raise ValueError("intersection: expected at least one implicit function value")
    return np.maximum.reduce(np.broadcast_arrays(*(v.finite_array(x, "values") for x in values)))


def difference(a, b) -> np.ndarray:
    """The solid a < 0 minus the solid b < 0: max(a, −b).

    Notes: §2.1.1, combination (docs/errata.md, E2.1-1).

    Parameters
    ----------
    a, b : arrays
        The two functions at the same points.

    Returns
    -------
    array
        max(a, −b).

    Examples
    --------
    >>> float(difference(-0.5, -0.25))  # max(a, −b): inside a, outside b
    0.25
    """
    return np.maximum(v.finite_array(a, "a"), -v.finite_array(b, "b"))


def implicit_gaussian_curvature(gradient, hessian) -> np.ndarray:
    """K = −det [[H_f, ∇f], [∇fᵀ, 0]] / ‖∇f‖⁴ on the surface f = 0 (Goldman 2005, eq. 4.1).

    Notes: §2.1.1 with Definition 1.4.3; equal to the parametric K of the same surface.

    Parameters
    ----------
    gradient : (..., 3) array
        ∇f ≠ 0.
    hessian : (..., 3, 3) array
        H_f (symmetrised here).

    Returns
    -------
    (...) array
        K, in units of 1/length².

    Examples
    --------
    >>> # the sphere f = x² + y² + z² − 4 of radius 2 at (0, 0, 2): ∇f = (0, 0, 4), H_f = 2I
    >>> float(implicit_gaussian_curvature([0.0, 0, 4], 2 * np.eye(3)))  # 1/r²
    0.25
    """
    d, length, Hf = _hessian(gradient, hessian, 3)
    bordered = np.zeros(d.shape[:-1] + (4, 4))
    bordered[..., :3, :3] = Hf
    bordered[..., :3, 3] = d
    bordered[..., 3, :3] = d
    return -np.linalg.det(bordered) / length**4


def implicit_mean_curvature(gradient, hessian) -> np.ndarray:
    """H = (∇f H_f ∇fᵀ − ‖∇f‖² tr H_f) / (2‖∇f‖³) = −½ div(∇f/‖∇f‖) (Goldman 2005, eq. 4.2).

    Notes: §2.1.1 with Definition 1.4.3, N̂ = ∇f/‖∇f‖ (a sphere gives −1/r, as in :mod:`fgraphics.surfaces`).

    Parameters
    ----------
    gradient : (..., 3) array
        ∇f ≠ 0.
    hessian : (..., 3, 3) array
        H_f.

    Returns
    -------
    (...) array
        H, in units of 1/length.

    Examples
    --------
    >>> # the sphere f = x² + y² + z² − 4 of radius 2 at (0, 0, 2): ∇f = (0, 0, 4), H_f = 2I
    >>> float(implicit_mean_curvature([0.0, 0, 4], 2 * np.eye(3)))  # −1/r with ∇f pointing out
    -0.5
    """
    d, length, Hf = _hessian(gradient, hessian, 3)
    quadratic = np.einsum("...i,...ij,...j->...", d, Hf, d)
    return (quadratic - length**2 * np.trace(Hf, axis1=-2, axis2=-1)) / (2 * length**3)


def implicit_principal_curvatures(gradient, hessian) -> tuple[np.ndarray, np.ndarray]:
    """κ1,2 = H ± √(H² − K) from Goldman's K and H (H² ≥ K up to rounding, clamped at 0).

    Notes: §2.1.1 with Definition 1.4.2.

    Parameters
    ----------
    gradient : (..., 3) array
        ∇f ≠ 0.
    hessian : (..., 3, 3) array
        H_f.

    Returns
    -------
    (kappa1, kappa2) : two (...) arrays

    Examples
    --------
    >>> # the sphere f = x² + y² + z² − 4 of radius 2 at (0, 0, 2): both −1/r (∇f outward)
    >>> k1, k2 = implicit_principal_curvatures([0.0, 0, 4], 2 * np.eye(3))
    >>> float(k1), float(k2)
    (-0.5, -0.5)
    """
    K = implicit_gaussian_curvature(gradient, hessian)
    H = implicit_mean_curvature(gradient, hessian)
    root = np.sqrt(np.maximum(H * H - K, 0.0))
    return H + root, H - root


def implicit_curve_curvature(gradient, hessian) -> np.ndarray:
    """κ = div(∇f/‖∇f‖) = (f_y² f_xx − 2 f_x f_y f_xy + f_x² f_yy) / ‖∇f‖³ of the plane curve f(x, y) = 0.

    Notes: Definition 2.1.1 (implicit curves) with Definition 1.1.6: +1/r on a circle, the signed curvature of
    the counter-clockwise traversal (inside f < 0 on the left).

    Parameters
    ----------
    gradient : (..., 2) array
        ∇f ≠ 0.
    hessian : (..., 2, 2) array
        H_f.

    Returns
    -------
    (...) array
        κ, in units of 1/length.

    Examples
    --------
    >>> # the circle f = x² + y² − 4 of radius 2 at (2, 0): ∇f = (4, 0), Hess f = 2I, κ = 1/r
    >>> float(implicit_curve_curvature([4.0, 0], 2 * np.eye(2)))
    0.5
    """
    d, length, Hf = _hessian(gradient, hessian, 2)
    fx, fy = d[..., 0], d[..., 1]
    return (fy**2 * Hf[..., 0, 0] - 2 * fx * fy * Hf[..., 0, 1] + fx**2 * Hf[..., 1, 1]) / length**3
