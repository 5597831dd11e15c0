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


def mvc_quadrature(case, samples: int = 200_000):
    """Mean value coordinates from their defining integral (convex cages): wᵢ ∝ ∫ φᵢ(θ) / r(θ) dθ over the circle
    of directions, r(θ) the distance to the cage along θ and φᵢ the hat function of vertex i at the hit point;
    midpoint rule in θ (error O(1/samples²) away from the cage)."""
    V = np.asarray(case.inputs["cage"], dtype=np.float64)
    X = np.atleast_2d(np.asarray(case.inputs["points"], dtype=np.float64))
    theta = (np.arange(samples) + 0.5) * 2 * np.pi / samples
    u = np.stack([np.cos(theta), np.sin(theta)], -1)
    n = len(V)
    out = []
    for x in X:
        W = np.zeros(n)
        a, b = V - x, np.roll(V, -1, axis=0) - x  # edge i from a_i to b_i
        for i in range(n):
            e = b[i] - a[i]
            # x + r u = a + s e  →  r u − s e = a
            det = u[:, 0] * (-e[1]) - u[:, 1] * (-e[0])
            with np.errstate(divide="ignore", invalid="ignore"):
                r = (a[i, 0] * (-e[1]) - a[i, 1] * (-e[0])) / det
                s = (u[:, 0] * a[i, 1] - u[:, 1] * a[i, 0]) / det
            hit = (np.abs(det) > 1e-15) & (r > 0) & (s >= 0) & (s < 1)
            W[i] += np.sum((1 - s[hit]) / r[hit])
            W[(i + 1) % n] += np.sum(s[hit] / r[hit])
        out.append(W / W.sum())
    return np.array(out).reshape(np.shape(case.inputs["points"])[:-1] + (n,))
