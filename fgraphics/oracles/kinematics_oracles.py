"""Oracles for forward kinematics: pytransform3d's ``TransformManager`` (a graph of frames: the world transform of
joint i is ``get_transform(i, "world")``), and composition of unit dual quaternions along each path."""

from __future__ import annotations

import numpy as np


def world_pytransform3d(case):
    from pytransform3d.transform_manager import TransformManager

    parents, local = np.asarray(case.inputs["parents"]), np.asarray(case.inputs["local"], dtype=np.float64)
    tm = TransformManager(check=False)
    for i, p in enumerate(parents):
        tm.add_transform(i, "world" if p < 0 else int(p), local[i])  # joint i's frame in its parent's
    return np.stack([tm.get_transform(i, "world") for i in range(len(parents))])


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
