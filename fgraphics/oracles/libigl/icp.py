"""libigl's ICP (``igl.iterative_closest_point``) as an oracle for §2.2.1.

Conventions at the boundary: libigl uses row vectors — ``VX @ R + t ≈ VY`` — so our R is its transpose."""

from __future__ import annotations

import numpy as np


def icp(case):
    """libigl's ICP (point-to-plane on the target mesh, random samples of the source), 60 iterations (it runs all
    ``max_iters``: at 60, 100 and 200 the largest error against the reference is 2.03e-10 alike, so more only costs
    time)."""
    import igl

    VX, FX = case.data["source"]
    VY, FY = case.data["target"]
    R, t = igl.iterative_closest_point(np.asarray(VX, dtype=np.float64), np.asarray(FX, dtype=np.int64),
                                       np.asarray(VY, dtype=np.float64), np.asarray(FY, dtype=np.int64),
                                       num_samples=2000, max_iters=60)
    return np.asarray(R).T, np.asarray(t).reshape(3)
