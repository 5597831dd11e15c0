"""scipy oracle for §2.1.4 (point set surfaces): the point of the analytic surface nearest each query point, by
minimising ‖ψ(u, v) − r‖² over the surface's own parameters (``scipy.optimize.least_squares``, Levenberg–Marquardt
on the residual ψ(u, v) − r) from the parameters the query was made at. The samples' MLS surface approximates the analytic one to its bias, O(h²) in the
curvature, plus the sampling's irregularity; the tolerance says how much.

A case's ``data``: ``{"surface": "ellipsoid", "axes": (a, b, c)}`` or ``{"surface": "torus", "R": R, "r": r}``,
and ``"uv"`` (K, 2), the parameters near which each of the K query points lies.
"""

from __future__ import annotations

import numpy as np


def surface_point(data: dict, u, v) -> np.ndarray:
    """ψ(u, v): the ellipsoid (a cos u sin v, b sin u sin v, c cos v) or the torus ((R + r cos v) cos u,
    (R + r cos v) sin u, r sin v)."""
    u, v = np.asarray(u, dtype=np.float64), np.asarray(v, dtype=np.float64)
    if data["surface"] == "ellipsoid":
        a, b, c = data["axes"]
        return np.stack([a * np.cos(u) * np.sin(v), b * np.sin(u) * np.sin(v), c * np.cos(v)], -1)
    R, r = data["R"], data["r"]
    return np.stack([(R + r * np.cos(v)) * np.cos(u), (R + r * np.cos(v)) * np.sin(u), r * np.sin(v)], -1)


def closest_point(case) -> np.ndarray:
    """The nearest point of the analytic surface to each query point ``r`` (K, 3)."""
    from scipy.optimize import least_squares

    data = case.data
    out = []
    for x, start in zip(np.asarray(case.inputs["r"], dtype=np.float64), np.asarray(data["uv"], dtype=np.float64)):
        result = least_squares(lambda p: surface_point(data, p[0], p[1]) - x, start, method="lm", xtol=1e-15,
                               ftol=1e-15, gtol=1e-15)
        out.append(surface_point(data, *result.x))
    return np.array(out)
