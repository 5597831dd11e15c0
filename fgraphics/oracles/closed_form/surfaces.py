"""Closed forms for §1.2 and Thm 1.5.1: the differential of a rotation restricted to the sphere, and geodesics on
the sphere (great circles) and the cylinder (straight lines in (u, v)), from the case's own sympy chart."""

from __future__ import annotations

import numpy as np


def restricted_rotation_differential(case) -> np.ndarray:
    """d_p f of f = R|_{S²}: R on the tangent plane, zero on the normal — R (I − p pᵀ)."""
    R, p = case.data
    return R @ (np.eye(3) - np.outer(p, p))


def geodesic(case) -> np.ndarray:
    """Great circles x(t) = p cos(ωt) + (w/ω) sin(ωt), ω = ‖w‖/r; helices on the cylinder (straight in (u, v)).
    ψ and its tangents are evaluated from the case's sympy chart (``case.data.psi``), not from fgraphics code."""
    import sympy as sp

    i = case.inputs
    t = np.linspace(0.0, i["t_end"], i["n"])
    u, v = sp.symbols("u v", real=True)
    psi = sp.Matrix(case.data.psi(sp, u, v))
    at = sp.lambdify((u, v), [psi, psi.diff(u), psi.diff(v)], "numpy")
    p, psi_u, psi_v = (np.asarray(m, dtype=np.float64).reshape(3) for m in at(i["u0"], i["v0"]))
    w = i["du0"] * psi_u + i["dv0"] * psi_v
    if case.data.name.startswith("sphere"):
        omega = np.linalg.norm(w) / np.linalg.norm(p)
        return np.cos(omega * t)[:, None] * p + (np.sin(omega * t) / omega)[:, None] * w
    curve = sp.lambdify((u, v), psi, "numpy")
    return np.array([np.asarray(curve(i["u0"] + i["du0"] * s, i["v0"] + i["dv0"] * s), dtype=np.float64).reshape(3)
                     for s in t])
