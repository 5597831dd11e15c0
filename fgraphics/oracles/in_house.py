"""In-house checks: second routes to a quantity that run some fgraphics code (each registry entry that uses one
says ``kind="in-house"`` and names that code in ``uses=``). They are not independent oracles."""

from __future__ import annotations

import numpy as np

from fgraphics import dualquat, surfaces


def world_dualquats(case):
    """In-house (uses ``fgraphics.dualquat``): σ_world(i) = σ_world(parent) σ_local(i), walking up from each joint;
    back to matrices."""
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


def christoffel_from_metric(psi_u, psi_v, psi_uu, psi_uv, psi_vv) -> np.ndarray:
    """In-house (uses ``surfaces.christoffel_symbols_from_metric``): Γ through the intrinsic formula, with g_u, g_v
    from the second derivatives (∂_k g_ij = ψ_ik·ψ_j + ψ_i·ψ_jk)."""
    first = np.stack([psi_u, psi_v], -2)
    second = np.stack([np.stack([psi_uu, psi_uv], -2), np.stack([psi_uv, psi_vv], -2)], -3)  # [i, k]
    g = np.einsum("...ix,...jx->...ij", first, first)
    dg = [np.einsum("...ix,...jx->...ij", second[..., :, k, :], first)
          + np.einsum("...ix,...jx->...ij", first, second[..., :, k, :]) for k in range(2)]
    return surfaces.christoffel_symbols_from_metric(g, dg[0], dg[1])


def intrinsic_christoffel(case) -> np.ndarray:
    """:func:`christoffel_from_metric` at the case's jet (ψ_u, ψ_v, ψ_uu, ψ_uv, ψ_vv)."""
    return christoffel_from_metric(**case.inputs)


def mean_over_directions(case) -> np.ndarray:
    """In-house (uses ``surfaces.mean_of_normal_curvatures``, the reference's second fundamental form): H as the
    mean of κ_n over the directions of the tangent plane."""
    return surfaces.mean_of_normal_curvatures(**case.inputs)
