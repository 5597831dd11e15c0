"""scipy oracles for §3.0–§3.1: the animation loop through scipy's interpolants, free-form deformation with
``BPoly``'s Bernstein basis, and the mass–spring ODE by ``solve_ivp`` (DOP853) with Hooke's law written here."""

from __future__ import annotations

import numpy as np

from ..conventions import lattice_coordinates


def animation(case):
    """The frames of a skinned skeleton by an independent route: scipy's ``Slerp`` of each joint's key rotations
    (shortest arc between consecutive keys), world rotations and joint positions composed along the chain with
    ``Rotation`` objects — joint j moves x to R_j (x − b_j) + p_j, b_j its rest position — then the vertices
    blended by their weights: LBS as Σ wⱼ (R_j (x − b_j) + p_j); DQS with pytransform3d's dual quaternions of
    the joints' motions, aligned to the heaviest joint's hemisphere, summed, normalised and applied."""
    from pytransform3d.transformations import (
        dq_prod_vector,
        dual_quaternion_from_transform,
        norm_dual_quaternion,
    )
    from scipy.spatial.transform import Rotation, Slerp

    i = case.data  # the rig and the keys behind the case's state and model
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


def ffd(case):
    """The trivariate Bézier volume with scipy's Bernstein polynomials: ``BPoly`` with identity coefficients
    evaluates the degree-d Bernstein basis B_i^d on [0, 1] along each lattice axis, and the tensor product is
    contracted with the lattice; lattice coordinates by least squares in numpy."""
    from scipy.interpolate import BPoly

    i = case.inputs
    stu, P = lattice_coordinates(i)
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
