"""Oracles for §3.0–§3.2: pytransform3d's ``TransformManager`` (the world transform of joint i is
``get_transform(i, "world")``) and unit dual quaternions composed along each path, for forward kinematics;
de Casteljau's algorithm for free-form deformation; scipy's ``solve_ivp`` (DOP853) for the mass–spring ODE."""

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


def ffd_de_casteljau(case):
    """The trivariate Bézier volume by de Casteljau's algorithm (repeated linear interpolation), an independent
    evaluation of Σ B B B P; lattice coordinates by least squares in numpy."""
    i = case.inputs
    o = np.asarray(i["origin"], dtype=np.float64)
    M = np.stack([np.asarray(i[k], dtype=np.float64) for k in ("S", "T", "U")], -1)
    X = np.atleast_2d(np.asarray(i["points"], dtype=np.float64))
    stu = np.linalg.lstsq(M, (X - o).T, rcond=None)[0].T
    P = np.asarray(i["lattice"], dtype=np.float64)

    def casteljau(ctrl, x):  # ctrl (d+1, ...) → value at x along axis 0
        while len(ctrl) > 1:
            ctrl = (1 - x) * ctrl[:-1] + x * ctrl[1:]
        return ctrl[0]

    out = []
    for s, t, u in stu:
        a = casteljau(P, s)  # (m+1, n+1, 3)
        b = casteljau(a, t)  # (n+1, 3)
        out.append(casteljau(b, u))
    return np.array(out).reshape(np.shape(i["points"]))


def mass_spring_ivp(case):
    """The positions at T = steps · dt of m ẍ = F(x, ẋ), integrated by scipy's DOP853 at rtol 1e-11."""
    from scipy.integrate import solve_ivp

    from fgraphics.deformation import spring_forces

    i = case.inputs
    x0, v0, m = (np.asarray(i[k], dtype=np.float64) for k in ("x", "velocity", "masses"))
    n = len(x0)

    def rhs(_, y):
        x, vel = y[: 3 * n].reshape(n, 3), y[3 * n:].reshape(n, 3)
        a = spring_forces(x, vel, i["springs"], i["stiffness"], i["rest"], i.get("damping", 0.0)) / m[:, None]
        return np.r_[vel.reshape(-1), a.reshape(-1)]

    T = i["dt"] * i["steps"]
    y = solve_ivp(rhs, (0, T), np.r_[x0.reshape(-1), v0.reshape(-1)], method="DOP853", rtol=1e-11, atol=1e-12).y
    return y[: 3 * n, -1].reshape(n, 3)
