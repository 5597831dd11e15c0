"""libigl oracle for §3.5: linear blend skinning by ``lbs_matrix(V, W)``, which multiplies a handle-major stack
of transposed 3 × 4 transforms. (Dual quaternion skinning, ``igl.dqs``, needs libigl 2.5.1: see
:mod:`fgraphics.oracles.libigl.dqs`.)"""

from __future__ import annotations

import numpy as np


def lbs(case):
    import igl

    V = np.ascontiguousarray(case.inputs["vertices"], dtype=np.float64)
    W = np.ascontiguousarray(case.inputs["weights"], dtype=np.float64)
    T = np.asarray(case.inputs["transforms"], dtype=np.float64)
    stack = np.concatenate([Tj[:3, :4].T for Tj in T], axis=0)
    return igl.lbs_matrix(V, W) @ stack
