"""In-house checks: second routes to a quantity that run some fgraphics code (each registry entry that uses one
says ``kind="in-house"`` and names that code in ``uses=``). They are not independent oracles."""

from __future__ import annotations

import numpy as np


def world_dualquats(case):
    """σ_world(i) = σ_world(parent) σ_local(i), walking up from each joint; back to matrices."""
    from fgraphics import dualquat

    parents = np.asarray(case.inputs["parents"])
    local = np.asarray(case.inputs["local"], dtype=np.float64)
    sigma = dualquat.dualquat_from_matrix(local)
    out = []
    for i in range(len(parents)):
        s, j = sigma[i], parents[i]
        while j >= 0:
            s = dualquat.multiply(sigma[j], s)
            j = parents[j]
        out.append(dualquat.matrix_from_dualquat(s, normalize=True))
    return np.stack(out)
