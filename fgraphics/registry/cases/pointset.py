"""Case families for §2.1.4 point set surfaces: exact samples of the unit sphere (exact closest points) and of an
ellipsoid and a torus, with query points off the surface (no case is noisy: the oracles compare with the analytic
surface)."""

import numpy as np

from ...oracles.scipy import pointset as scipy_pointset
from ..core import Case


def mls_cases(n: int = 20, seed: int = 0) -> list[Case]:
    """Points on the unit sphere (a 6000-point Fibonacci lattice); query points off the surface; too few
    neighbours."""
    rng = np.random.default_rng(seed)
    k = np.arange(6000) + 0.5
    z, phi = 1 - 2 * k / 6000, np.pi * (1 + 5**0.5) * k
    S = np.stack([np.sqrt(1 - z * z) * np.cos(phi), np.sqrt(1 - z * z) * np.sin(phi), z], -1)
    out = []
    for i in range(max(4, n // 5)):
        q = rng.normal(size=(4, 3))
        q *= rng.uniform(0.9, 1.1, (4, 1)) / np.linalg.norm(q, axis=1, keepdims=True)
        out.append(Case(f"unit sphere, 4 points off it #{i}", {"points": S, "r": q, "h": 0.12}))
    out += mls_shape_cases(rng)
    out.append(Case("bandwidth far too small", {"points": S, "r": np.array([1.0, 0, 0]), "h": 1e-4}, undefined=True))
    return out


#: Surfaces with curvature that varies (and, for the torus, changes sign), for the point set surface's cases.
MLS_SHAPES = ({"surface": "ellipsoid", "axes": (1.0, 0.7, 0.5)}, {"surface": "torus", "R": 1.0, "r": 0.4})


def mls_shape_cases(rng) -> list[Case]:
    """8000 random samples of an ellipsoid and of a torus (twice each, with h = 0.08), 4 query points each 5–10%
    of the shape's size off the surface along its normal, on either side; ``data`` has the analytic surface and
    the parameters each query point was made at."""
    out = []
    for shape in MLS_SHAPES:
        for k in range(2):
            u = rng.uniform(0, 2 * np.pi, 8000)
            v = np.arccos(rng.uniform(-1, 1, 8000)) if shape["surface"] == "ellipsoid" else rng.uniform(0, 2 * np.pi,
                                                                                                          8000)
            P = scipy_pointset.surface_point(shape, u, v)
            uv = np.stack([rng.uniform(0, 2 * np.pi, 4), rng.uniform(0.4, 2.7, 4)], -1)
            p = scipy_pointset.surface_point(shape, uv[:, 0], uv[:, 1])
            du = scipy_pointset.surface_point(shape, uv[:, 0] + 1e-6, uv[:, 1]) - scipy_pointset.surface_point(
                shape, uv[:, 0] - 1e-6, uv[:, 1])
            dv = scipy_pointset.surface_point(shape, uv[:, 0], uv[:, 1] + 1e-6) - scipy_pointset.surface_point(
                shape, uv[:, 0], uv[:, 1] - 1e-6)
            n = np.cross(du, dv)
            n /= np.linalg.norm(n, axis=1, keepdims=True)
            r = p + n * rng.uniform(0.05, 0.1, (4, 1)) * np.array([[1], [-1], [1], [-1]])
            out.append(Case(f"{shape['surface']}, 8000 random samples, 4 points off it #{k}",
                            {"points": P, "r": r, "h": 0.08}, {**shape, "uv": uv}))
    return out

