"""Animation curves through keyframes (§3.2): Bézier and Catmull–Rom curves, C¹ checks, constant-speed motion,
and keyframed rotations.

Keyframes are ``(K, n)`` arrays of states q₁ … q_K (positions, or any parameter vector). A Catmull–Rom curve is
the C¹ piecewise cubic Hermite curve through them with tangents mᵢ = (q_{i+1} − q_{i−1})/2 (one-sided at the two
ends), evaluated at the global parameter u ∈ [0, K − 1] (segment i is u ∈ [i, i + 1]).

Conventions
-----------
Uniform Catmull–Rom (unit knot spacing). Constant speed — §3.2's "unit-speed parameterisation" — is obtained by
reparameterising the curve by arc length (:func:`constant_speed_samples`), via :mod:`fgraphics.curves`.
"""

from __future__ import annotations

import numpy as np

from . import _validate as v
from . import blending
from ._linalg import bounding_box
from .curves import ArcLengthParameterization

__all__ = ["bezier", "bezier_derivative", "catmull_rom", "catmull_rom_derivative", "catmull_rom_segments",
           "c1_jumps", "constant_speed_samples", "keyframed_rotation"]


def _control(points, name="control_points", minimum=2) -> np.ndarray:
    P = v.vectors(points, name, None)
    if P.ndim != 2 or P.shape[0] < minimum:
        raise ValueError(f"{name}: expected shape (k, n) with k ≥ {minimum}, got shape {P.shape}")
    return P


def bezier(control_points, t) -> np.ndarray:
    """B(t) = Σᵢ C(d, i) tⁱ (1 − t)^(d−i) Pᵢ by de Casteljau's algorithm, t ∈ [0, 1], any degree d.

    Notes: §2.1.2 ("Bezier curves") and Definition 3.2.1 (a parametric animation curve).

    Parameters
    ----------
    control_points : (d + 1, n) array
        P₀ … P_d.
    t : float or (...) array
        Parameters in [0, 1].

    Returns
    -------
    (..., n) array
        B(t).

    Examples
    --------
    >>> bezier([[0.0, 0], [1, 2], [3, 2], [4, 0]], 0.5).tolist()
    [2.0, 1.5]
    """
    P = _control(control_points)
    t = v.finite_array(t, "t")
    if np.any((t < 0) | (t > 1)):
        raise ValueError(f"t: expected values in [0, 1], got [{t.min()}, {t.max()}]")
    pts = np.broadcast_to(P, t.shape + P.shape).copy()
    tt = t[..., None, None]
    for _ in range(P.shape[0] - 1):
        pts = (1 - tt) * pts[..., :-1, :] + tt * pts[..., 1:, :]
    return pts[..., 0, :]


def bezier_derivative(control_points, t) -> np.ndarray:
    """B'(t) = d Σᵢ (P_{i+1} − Pᵢ) b_{i,d−1}(t): the Bézier curve of the scaled differences.

    Notes: §2.1.2 (Bézier curves); used for C¹ joins and arc length.

    Parameters
    ----------
    control_points : (d + 1, n) array
        P₀ … P_d, d ≥ 1.
    t : float or (...) array
        Parameters in [0, 1].

    Returns
    -------
    (..., n) array
        B'(t).

    Examples
    --------
    >>> # a quadratic: B'(t) = 2[(P₁ − P₀)(1 − t) + (P₂ − P₁) t]
    >>> bezier_derivative([[0.0, 0], [1, 2], [2, 0]], [0.0, 0.5]).tolist()
    [[2.0, 4.0], [2.0, 0.0]]
    """
    P = _control(control_points)
    if P.shape[0] == 2:  # a line: constant derivative
        t = v.finite_array(t, "t")
        return np.broadcast_to(P[1] - P[0], t.shape + P.shape[1:]).copy()
    return (P.shape[0] - 1) * bezier(np.diff(P, axis=0), t)


def _tangents(Q: np.ndarray) -> np.ndarray:
    """Catmull–Rom tangents mᵢ = (q_{i+1} − q_{i−1})/2, one-sided at the ends."""
    m = np.empty_like(Q)
    m[1:-1] = 0.5 * (Q[2:] - Q[:-2])
    m[0], m[-1] = Q[1] - Q[0], Q[-1] - Q[-2]
    return m


def _hermite(keys, u, derivative: bool) -> np.ndarray:
    Q = _control(keys, "keys")
    u = v.finite_array(u, "u")
    K = Q.shape[0]
    if np.any((u < 0) | (u > K - 1)):
        raise ValueError(f"u: expected values in [0, {K - 1}] (one unit per segment), got [{u.min()}, {u.max()}]")
    m = _tangents(Q)
    i = np.clip(np.floor(u).astype(int), 0, K - 2)
    s = (u - i)[..., None]
    if derivative:
        h = (6 * s**2 - 6 * s, 3 * s**2 - 4 * s + 1, -6 * s**2 + 6 * s, 3 * s**2 - 2 * s)
    else:
        h = (2 * s**3 - 3 * s**2 + 1, s**3 - 2 * s**2 + s, -2 * s**3 + 3 * s**2, s**3 - s**2)
    return h[0] * Q[i] + h[1] * m[i] + h[2] * Q[i + 1] + h[3] * m[i + 1]


def catmull_rom(keys, u) -> np.ndarray:
    """The uniform Catmull–Rom curve through the keyframes at u ∈ [0, K − 1]: cubic Hermite segments with
    tangents mᵢ = (q_{i+1} − q_{i−1})/2, m₁ = q₂ − q₁, m_K = q_K − q_{K−1}.

    Notes: Definition 3.2.1 (the animation curve through the keyframes must be C¹: Catmull–Rom is).

    Parameters
    ----------
    keys : (K, n) array
        Keyframes, K ≥ 2.
    u : float or (...) array
        Parameters in [0, K − 1].

    Returns
    -------
    (..., n) array

    Examples
    --------
    >>> catmull_rom([[0.0], [1.0], [4.0]], [0.0, 1.0, 2.0]).ravel().tolist()  # passes through every key
    [0.0, 1.0, 4.0]
    """
    return _hermite(keys, u, derivative=False)


def catmull_rom_derivative(keys, u) -> np.ndarray:
    """dγ/du of :func:`catmull_rom` (continuous across the keys).

    Notes: Definition 3.2.1.

    Parameters
    ----------
    keys : (K, n) array
        Keyframes, K ≥ 2.
    u : float or (...) array
        Parameters in [0, K − 1].

    Returns
    -------
    (..., n) array
        dγ/du.
    """
    return _hermite(keys, u, derivative=True)


def catmull_rom_segments(keys) -> np.ndarray:
    """The Catmull–Rom curve as K − 1 cubic Bézier segments (K − 1, 4, n): P₀ = qᵢ, P₁ = qᵢ + mᵢ/3,
    P₂ = q_{i+1} − m_{i+1}/3, P₃ = q_{i+1} (segment i over u ∈ [i, i + 1]).

    Notes: Definition 3.2.1 and §2.1.2 (a Hermite segment is a cubic Bézier curve).

    Parameters
    ----------
    keys : (K, n) array
        Keyframes, K ≥ 2.

    Returns
    -------
    (K − 1, 4, n) array
        Bézier control points per segment.

    Examples
    --------
    >>> segments = catmull_rom_segments([[0.0, 0], [1, 0], [2, 0]])  # keys on a line
    >>> segments.shape, segments[0, [0, 3]].tolist()  # each segment runs from one key to the next
    ((2, 4, 2), [[0.0, 0.0], [1.0, 0.0]])
    """
    Q = _control(keys, "keys")
    m = _tangents(Q)
    return np.stack([Q[:-1], Q[:-1] + m[:-1] / 3, Q[1:] - m[1:] / 3, Q[1:]], axis=1)


def c1_jumps(segments) -> tuple[np.ndarray, np.ndarray]:
    """At each join of a piecewise cubic Bézier curve (S, 4, n): the position gap ‖P₀⁽ᵏ⁺¹⁾ − P₃⁽ᵏ⁾‖ and the
    derivative jump ‖3(P₁⁽ᵏ⁺¹⁾ − P₀⁽ᵏ⁺¹⁾) − 3(P₃⁽ᵏ⁾ − P₂⁽ᵏ⁾)‖ (both zero exactly when the curve is C¹).

    Notes: Definition 3.2.1 (the animation curve must be C¹).

    Parameters
    ----------
    segments : (S, 4, n) array
        Cubic Bézier segments.

    Returns
    -------
    (gaps, jumps) : two (S − 1,) arrays

    Examples
    --------
    >>> gap, kink = c1_jumps(catmull_rom_segments([[0.0, 0], [1, 1], [2, 0], [3, 1]]))
    >>> float(gap.max()), float(kink.max()) < 1e-12  # Catmull–Rom is C¹ at its keys
    (0.0, True)
    """
    S = v.finite_array(segments, "segments")
    if S.ndim != 3 or S.shape[1] != 4 or S.shape[0] < 2:
        raise ValueError(f"segments: expected shape (S ≥ 2, 4, n) of cubic Bézier control points, got {S.shape}")
    gap = np.linalg.norm(S[1:, 0] - S[:-1, 3], axis=-1)
    jump = np.linalg.norm(3 * (S[1:, 1] - S[1:, 0]) - 3 * (S[:-1, 3] - S[:-1, 2]), axis=-1)
    return gap, jump


def constant_speed_samples(keys, count: int) -> np.ndarray:
    """``count`` points of the Catmull–Rom curve equally spaced in arc length (constant speed along the keys).

    Notes: Definition 3.2.1 ("unit-speed parameterisation prevents non-uniform interpolation") with the arc
    length of §1.1.1 and its inverse (Definition 1.1.5).

    Parameters
    ----------
    keys : (K, n) array
        Keyframes, K ≥ 2.
    count : int
        The number of samples ≥ 2.

    Returns
    -------
    (count, n) array
    """
    Q = _control(keys, "keys")
    if not isinstance(count, (int, np.integer)) or count < 2:
        raise ValueError(f"count: expected an integer ≥ 2, got {count!r}")
    centre, size = bounding_box(Q)  # at size 1: the arc-length table's thresholds are relative to it
    U = (Q - centre) / size
    phi = ArcLengthParameterization(lambda u: catmull_rom_derivative(U, np.clip(u, 0, U.shape[0] - 1)),
                                    0.0, float(U.shape[0] - 1), panels=16 * (U.shape[0] - 1))
    return catmull_rom(U, phi.parameter(np.linspace(0, phi.length, count))) * size + centre


def keyframed_rotation(times, rotations, t) -> np.ndarray:
    """The rotation at time t from keyed unit quaternions: slerp (shortest path) between the two keys around t.

    Notes: Definition 3.2.1 with §3.5.2's slerp between consecutive keys.

    Parameters
    ----------
    times : (k,) array
        Strictly increasing key times.
    rotations : (k, 4) array
        Unit quaternions at the keys.
    t : float or (...) array
        Times in [times[0], times[-1]].

    Returns
    -------
    (..., 4) array
        Unit quaternions.
    """
    times = v.finite_array(times, "times")
    if times.ndim != 1 or times.size < 2 or np.any(np.diff(times) <= 0):
        raise ValueError("times: expected at least two strictly increasing key times")
    R = v.vectors(rotations, "rotations", 4)
    if R.shape != (times.size, 4):
        raise ValueError(f"rotations: expected shape ({times.size}, 4), got shape {R.shape}")
    t = v.finite_array(t, "t")
    if np.any((t < times[0]) | (t > times[-1])):
        raise ValueError(f"t: expected values in [{times[0]}, {times[-1]}], got [{t.min()}, {t.max()}]")
    i = np.clip(np.searchsorted(times, t, side="right") - 1, 0, times.size - 2)
    tau = (t - times[i]) / (times[i + 1] - times[i])
    return blending.slerp(R[i], R[i + 1], tau)
