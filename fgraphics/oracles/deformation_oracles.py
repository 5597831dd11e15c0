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


def animation_scipy(case):
    """The frames of a skinned skeleton by an independent route: scipy's ``Slerp`` of each joint's key rotations
    (shortest arc between consecutive keys), world rotations and joint positions composed along the chain with
    ``Rotation`` objects — joint j moves x to R_j (x − b_j) + p_j, b_j its rest position — then the vertices
    blended by their weights: LBS as Σ wⱼ (R_j (x − b_j) + p_j); DQS with pytransform3d's dual quaternions of
    the joints' motions, aligned to the heaviest joint's hemisphere, summed, normalised and applied."""
    from pytransform3d.transformations import dq_prod_vector, dual_quaternion_from_transform, norm_dual_quaternion
    from scipy.spatial.transform import Rotation, Slerp

    i = case.inputs
    parents = np.asarray(i["parents"])
    offsets, X = (np.asarray(i[k], dtype=np.float64) for k in ("offsets", "vertices"))
    W = np.asarray(i["weights"], dtype=np.float64)
    keys = np.asarray(i["keys"], dtype=np.float64)
    slerps = [Slerp(i["times"], Rotation.from_quat(keys[:, j], scalar_first=True)) for j in range(len(parents))]
    rest = np.zeros_like(offsets)
    for j in range(len(parents)):  # parents are listed before their children in these cases
        rest[j] = offsets[j] + (rest[parents[j]] if parents[j] >= 0 else 0.0)
    frames = []
    for t in np.asarray(i["frame_times"], dtype=np.float64):
        world, position = [None] * len(parents), np.zeros_like(offsets)
        for j, p in enumerate(parents):
            local = slerps[j](t)
            if p < 0:
                world[j], position[j] = local, offsets[j]
            else:
                world[j], position[j] = world[p] * local, position[p] + world[p].apply(offsets[j])
        motions = []
        for j in range(len(parents)):
            A = np.eye(4)
            A[:3, :3] = world[j].as_matrix()
            A[:3, 3] = position[j] - world[j].apply(rest[j])
            motions.append(A)
        if i.get("method", "dqs") == "lbs":
            frames.append(np.stack([sum(w[j] * (motions[j][:3, :3] @ x + motions[j][:3, 3]) for j in range(len(w)))
                                    for x, w in zip(X, W)]))
            continue
        S = np.stack([dual_quaternion_from_transform(A) for A in motions])
        out = []
        for x, w in zip(X, W):
            pivot = S[np.argmax(w)]
            aligned = np.where((S[:, :4] @ pivot[:4] < 0)[:, None], -S, S)
            out.append(dq_prod_vector(norm_dual_quaternion(w @ aligned), x))
        frames.append(np.stack(out))
    return np.stack(frames)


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


def _lattice_coordinates(i):
    """(s, t, u) of the case's points in its lattice box, by least squares in numpy, and the lattice."""
    o = np.asarray(i["origin"], dtype=np.float64)
    M = np.stack([np.asarray(i[k], dtype=np.float64) for k in ("S", "T", "U")], -1)
    X = np.atleast_2d(np.asarray(i["points"], dtype=np.float64))
    return np.linalg.lstsq(M, (X - o).T, rcond=None)[0].T, np.asarray(i["lattice"], dtype=np.float64)


def ffd_de_casteljau(case):
    """The trivariate Bézier volume by de Casteljau's algorithm (repeated linear interpolation), an independent
    evaluation of Σ B B B P; lattice coordinates by least squares in numpy."""
    i = case.inputs
    stu, P = _lattice_coordinates(i)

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


def ffd_scipy(case):
    """The trivariate Bézier volume with scipy's Bernstein polynomials: ``BPoly`` with identity coefficients
    evaluates the degree-d Bernstein basis B_i^d on [0, 1] along each lattice axis, and the tensor product is
    contracted with the lattice; lattice coordinates by least squares in numpy."""
    from scipy.interpolate import BPoly

    i = case.inputs
    stu, P = _lattice_coordinates(i)
    basis = [BPoly(np.eye(d + 1)[:, None, :], [0.0, 1.0])(np.clip(stu[:, k], 0.0, 1.0))
             for k, d in enumerate(np.array(P.shape[:3]) - 1)]  # (points, d + 1) each
    out = np.einsum("pi,pj,pk,ijkc->pc", *basis, P)
    return out.reshape(np.shape(i["points"]))


def _hooke_forces(x, vel, springs, stiffness, rest, damping):
    """The notes' Hooke's law with dashpot damping, written here spring by spring: for a spring (i, j) with
    d = xᵢ − xⱼ, L = ‖d‖, û = d/L, the force on i is −[k(L − L₀) + c (vᵢ − vⱼ)·û] û and on j its opposite."""
    F = np.zeros_like(x)
    k = np.broadcast_to(np.asarray(stiffness, dtype=np.float64), (len(springs),))
    L0 = np.broadcast_to(np.asarray(rest, dtype=np.float64), (len(springs),))
    for s, (i, j) in enumerate(np.asarray(springs)):
        d = x[i] - x[j]
        L = np.sqrt(d @ d)
        u = d / L
        pull = k[s] * (L - L0[s]) + damping * ((vel[i] - vel[j]) @ u)
        F[i] -= pull * u
        F[j] += pull * u
    return F


def mass_spring_ivp(case):
    """The positions at T = steps · dt of m ẍ = F(x, ẋ) with F from :func:`_hooke_forces` (not fgraphics's force
    law), integrated by scipy's DOP853 at rtol 1e-11."""
    from scipy.integrate import solve_ivp

    i = case.inputs
    x0, v0, m = (np.asarray(i[k], dtype=np.float64) for k in ("x", "velocity", "masses"))
    n = len(x0)

    def rhs(_, y):
        x, vel = y[: 3 * n].reshape(n, 3), y[3 * n:].reshape(n, 3)
        a = _hooke_forces(x, vel, i["springs"], i["stiffness"], i["rest"], i.get("damping", 0.0)) / m[:, None]
        return np.r_[vel.reshape(-1), a.reshape(-1)]

    T = i["dt"] * i["steps"]
    y = solve_ivp(rhs, (0, T), np.r_[x0.reshape(-1), v0.reshape(-1)], method="DOP853", rtol=1e-11, atol=1e-12).y
    return y[: 3 * n, -1].reshape(n, 3)


def _duffy_rule(order: int):
    """Gauss–Legendre nodes on [0, 1]² mapped to the triangle by Duffy's map y = p₁ + a(p₂ − p₁) + ab(p₃ − p₂):
    (a, b, weight with the Jacobian a, the three corners' hat functions)."""
    g, gw = np.polynomial.legendre.leggauss(order)
    g, gw = (g + 1) / 2, gw / 2
    a, b = (m.reshape(-1) for m in np.meshgrid(g, g, indexing="ij"))
    return a, b, np.outer(gw, gw).reshape(-1) * a, np.stack([1 - a, a * (1 - b), a * b], -1)


def mvc_3d_quadrature(case, near_order: int = 160, far_order: int = 48):
    """3-D mean value coordinates from their defining integral by an independent route: the area form
    wⱼ ∝ Σ_T ∫_T φⱼ(y) n̂_T·(y − x) / ‖y − x‖⁴ dA (dω = n̂·(y − x) dA / ‖y − x‖³, signed, so that a non-convex
    cage's overlapping projections cancel), each face by a Duffy map of [0, 1]² and a Gauss–Legendre rule —
    spectral convergence away from the cage, not Ju et al.'s spherical closed form. Faces closer to x than their
    own diameter get ``near_order``² nodes (the kernel peaks there), the others ``far_order``²."""
    V = np.asarray(case.inputs["V"], dtype=np.float64)
    F = np.asarray(case.inputs["F"], dtype=np.int64)
    X = np.atleast_2d(np.asarray(case.inputs["points"], dtype=np.float64))
    p1, p2, p3 = V[F[:, 0]], V[F[:, 1]], V[F[:, 2]]
    normal = np.cross(p2 - p1, p3 - p1)  # 2·area · n̂
    centroid = (p1 + p2 + p3) / 3
    diameter = np.max(np.linalg.norm(np.stack([p2 - p1, p3 - p2, p1 - p3]), axis=-1), axis=0)
    rules = {order: _duffy_rule(order) for order in (near_order, far_order)}
    out = []
    for x in X:
        W = np.zeros(len(V))
        near = np.linalg.norm(centroid - x, axis=-1) < 1.5 * diameter
        for faces, (a, b, weight, phi) in ((near, rules[near_order]), (~near, rules[far_order])):
            q1, q2, q3 = p1[faces], p2[faces], p3[faces]
            R = q1[:, None] + a[None, :, None] * (q2 - q1)[:, None] + (a * b)[None, :, None] * (q3 - q2)[:, None] - x
            kernel = np.einsum("fk,fqk->fq", normal[faces], R) / np.sum(R * R, -1) ** 2 * weight
            np.add.at(W, F[faces], kernel @ phi)
        out.append(W / W.sum())
    return np.array(out).reshape(np.shape(case.inputs["points"])[:-1] + (len(V),))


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
