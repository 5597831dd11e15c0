"""Parameterised curves as a geometry representation (Def 2.1.2): C = {γ(t) : t ∈ D}. The notes weigh the
representation: points on C are easy to generate (sample D), but whether a given point lies on C "requires solving
for t". Both sides are here: :func:`sample_curve`, and :func:`closest_parameter` — t* = argmin_{t ∈ D} ‖γ(t) − x‖
by a dense sample of D and Newton's method on the stationarity condition (γ(t) − x)·γ'(t) = 0 — with
:func:`on_curve` built on it.

Conventions: ``gamma``, ``gamma_prime``, ``gamma_second`` are vectorised callables of a 1-D array of parameters
returning ``(len(t), n)``; D = [a, b] is closed, so the closest point may be an end point; the closest parameter of
a point equidistant from several parts of C is one of them (the first found on the sample grid).
"""

from __future__ import annotations

from typing import Callable

import numpy as np

from . import _validate as v

__all__ = ["sample_curve", "closest_parameter", "on_curve"]


def _domain(domain) -> tuple[float, float]:
    a, b = (float(x) for x in v.finite_array(domain, "domain").reshape(-1))
    if not b > a:
        raise ValueError(f"domain: expected an interval [a, b] with b > a, got [{a}, {b}]")
    return a, b


def _evaluate(f: Callable, t: np.ndarray, name: str, dim: int | None = None) -> np.ndarray:
    out = v.finite_array(np.asarray(f(t), dtype=np.float64), f"{name}(t)")
    if out.ndim != 2 or out.shape[0] != len(t) or (dim is not None and out.shape[1] != dim):
        raise ValueError(f"{name}: expected a ({len(t)}, n) array for {len(t)} parameters, got shape {out.shape}")
    return out


def sample_curve(gamma: Callable, domain, n: int) -> tuple[np.ndarray, np.ndarray]:
    """n points γ(tᵢ) at equally spaced tᵢ ∈ [a, b] (end points included): ``(t (n,), points (n, dim))``.

    Notes: Definition 2.1.2 ("easy to generate points on the curve by sampling the parameter domain").

    Parameters
    ----------
    gamma : callable
        t ↦ γ(t) for an array of t.
    domain : (2,) array
        [a, b].
    n : int
        The number of samples ≥ 2.

    Returns
    -------
    (t, points) : (n,) and (n, dim) arrays

    Examples
    --------
    >>> # the unit circle γ(t) = (cos t, sin t), t ∈ [0, 2π]
    >>> g = lambda t: np.stack([np.cos(t), np.sin(t)], -1)
    >>> t, x = sample_curve(g, (0.0, 2 * np.pi), 5)
    >>> (t / np.pi).tolist(), (x.round(12) + 0.0).tolist()[:2]
    ([0.0, 0.5, 1.0, 1.5, 2.0], [[1.0, 0.0], [0.0, 1.0]])
    """
    a, b = _domain(domain)
    if isinstance(n, bool) or not isinstance(n, (int, np.integer)) or n < 2:
        raise ValueError(f"n: expected an integer ≥ 2, got {n!r}")
    t = np.linspace(a, b, int(n))
    return t, _evaluate(gamma, t, "gamma")


def closest_parameter(gamma: Callable, gamma_prime: Callable, gamma_second: Callable, points, domain, *,
                      samples: int = 512, iterations: int = 50) -> tuple[np.ndarray, np.ndarray]:
    """t* = argmin_{t ∈ [a, b]} ‖γ(t) − x‖ for each point x, and the distance ‖γ(t*) − x‖.

    Notes: Definition 2.1.2 (deciding whether a point lies on a parametric curve "requires solving for the
    parameters t"). The best of ``samples`` equally spaced parameters brackets the minimum; Newton's method on
    g(t) = (γ(t) − x)·γ'(t), g'(t) = ‖γ'‖² + (γ(t) − x)·γ''(t), kept inside the bracket (bisection where a step
    leaves it), refines it to rounding; an end point wins when it is closer. ``ValueError`` for bad input.

    Parameters
    ----------
    gamma, gamma_prime, gamma_second : callables
        γ and its derivatives for an array of t.
    points : (..., dim) array
        Points x.
    domain : (2,) array
        [a, b].
    samples : int
        Coarse samples before Newton refinement.
    iterations : int
        Newton iterations at most.

    Returns
    -------
    (t, distance) : two (...) arrays

    Examples
    --------
    >>> # the unit circle γ(t) = (cos t, sin t), t ∈ [0, 2π]
    >>> g = lambda t: np.stack([np.cos(t), np.sin(t)], -1)
    >>> dg = lambda t: np.stack([-np.sin(t), np.cos(t)], -1)
    >>> ddg = lambda t: -g(t)
    >>> t, distance = closest_parameter(g, dg, ddg, [[0.0, 3.0]], (0.0, 2 * np.pi))
    >>> round(float(t[0] / np.pi), 9), round(float(distance[0]), 9)  # t* = π/2, distance 3 − 1
    (0.5, 2.0)
    """
    a, b = _domain(domain)
    X = v.finite_array(points, "points")
    flat = np.atleast_2d(X)
    t_grid = np.linspace(a, b, int(samples))
    curve = _evaluate(gamma, t_grid, "gamma")
    if flat.shape[-1] != curve.shape[1]:
        raise ValueError(f"points: expected {curve.shape[1]} coordinates (the curve's dimension), got {flat.shape}")
    squared = ((flat[:, None, :] - curve[None, :, :]) ** 2).sum(-1)  # (m, samples)
    k = np.argmin(squared, axis=1)
    lo, hi = t_grid[np.maximum(k - 1, 0)], t_grid[np.minimum(k + 1, len(t_grid) - 1)]
    t = t_grid[k].copy()
    for _ in range(iterations):
        r = _evaluate(gamma, t, "gamma") - flat
        d1 = _evaluate(gamma_prime, t, "gamma_prime", flat.shape[1])
        d2 = _evaluate(gamma_second, t, "gamma_second", flat.shape[1])
        g = np.sum(r * d1, axis=1)
        dg = np.sum(d1 * d1, axis=1) + np.sum(r * d2, axis=1)
        # shrink the bracket [lo, hi] around the root of g: the distance grows where g > 0
        hi = np.where(g > 0, np.minimum(hi, t), hi)
        lo = np.where(g < 0, np.maximum(lo, t), lo)
        with np.errstate(divide="ignore", invalid="ignore"):
            step = np.where(dg > 0, g / dg, np.nan)
        new = t - step
        outside = ~np.isfinite(new) | (new < lo) | (new > hi)
        new = np.where(outside, 0.5 * (lo + hi), new)
        if np.all(np.abs(new - t) <= 1e-15 * (1 + np.abs(t))):
            t = new
            break
        t = new
    candidates = np.stack([t, np.full_like(t, a), np.full_like(t, b)], axis=1)  # (m, 3): interior root, ends
    distance = np.stack([np.linalg.norm(_evaluate(gamma, c, "gamma") - flat, axis=1) for c in candidates.T], 1)
    best = np.argmin(distance, axis=1)
    rows = np.arange(len(flat))
    t_star, d_star = candidates[rows, best], distance[rows, best]
    lead = X.shape[:-1]
    return t_star.reshape(lead), d_star.reshape(lead)


def on_curve(gamma: Callable, gamma_prime: Callable, gamma_second: Callable, points, domain, *,
             atol: float = 1e-9) -> np.ndarray:
    """Whether each point lies on C: ‖γ(t*) − x‖ ≤ atol · (1 + ‖x‖) with t* from :func:`closest_parameter`.

    Notes: Definition 2.1.2 (the membership test of a parametric representation).

    Parameters
    ----------
    gamma, gamma_prime, gamma_second : callables
        γ and its derivatives for an array of t.
    points : (..., dim) array
        Points x.
    domain : (2,) array
        [a, b].
    atol : float
        The tolerance, relative to 1 + ‖x‖.

    Returns
    -------
    (...) bool array

    Examples
    --------
    >>> # the unit circle γ(t) = (cos t, sin t), t ∈ [0, 2π]
    >>> g = lambda t: np.stack([np.cos(t), np.sin(t)], -1)
    >>> dg = lambda t: np.stack([-np.sin(t), np.cos(t)], -1)
    >>> ddg = lambda t: -g(t)
    >>> on_curve(g, dg, ddg, [[0.6, 0.8], [0.6, 0.9]], (0.0, 2 * np.pi)).tolist()
    [True, False]
    """
    atol = v.positive_scalar(atol, "atol")
    X = v.finite_array(points, "points")
    _, d = closest_parameter(gamma, gamma_prime, gamma_second, X, domain)
    return d <= atol * (1 + np.linalg.norm(X, axis=-1))
