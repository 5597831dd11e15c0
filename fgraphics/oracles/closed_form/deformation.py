"""Closed forms and quadratures for §3.1: de Casteljau's algorithm for free-form deformation (an independent
evaluation of the trivariate Bézier volume) and mean value coordinates by quadrature over the circle (2-D) and
the sphere (3-D)."""

from __future__ import annotations

import numpy as np

from ..conventions import lattice_coordinates


def ffd_de_casteljau(case):
    """The trivariate Bézier volume by de Casteljau's algorithm (repeated linear interpolation), an independent
    evaluation of Σ B B B P; lattice coordinates by least squares in numpy."""
    i = case.inputs
    stu, P = lattice_coordinates(i)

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


def mvc_hormann_floater(case):
    """Mean value coordinates of any planar polygon by Hormann and Floater's trigonometry-free form (2006, ACM TOG
    25(4), doi:10.1145/1183287.1183295): with sᵢ = vᵢ − x, rᵢ = ‖sᵢ‖, Aᵢ = det(sᵢ, sᵢ₊₁)/2 and
    Bᵢ = det(sᵢ₋₁, sᵢ₊₁)/2, wᵢ = (rᵢ₋₁Aᵢ − rᵢBᵢ + rᵢ₊₁Aᵢ₋₁)/(Aᵢ₋₁Aᵢ) and λ = w/Σw. Valid for non-convex cages
    and points outside, wherever no Aᵢ is 0 (x not on the line of an edge)."""
    V = np.asarray(case.inputs["cage"], dtype=np.float64)
    X = np.atleast_2d(np.asarray(case.inputs["points"], dtype=np.float64))
    out = []
    for x in X:
        s = V - x
        r = np.linalg.norm(s, axis=1)
        after, before = np.roll(s, -1, axis=0), np.roll(s, 1, axis=0)
        A = 0.5 * (s[:, 0] * after[:, 1] - s[:, 1] * after[:, 0])
        B = 0.5 * (before[:, 0] * after[:, 1] - before[:, 1] * after[:, 0])
        A_before = np.roll(A, 1)
        w = (np.roll(r, 1) * A - r * B + np.roll(r, -1) * A_before) / (A_before * A)
        out.append(w / w.sum())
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
