"""Deformations (§3.1): free-form deformation by a trivariate Bernstein lattice (Sederberg and Parry 1986),
cage-based deformation with mean value coordinates — 2-D polygons (Floater 2003) and closed 3-D triangle cages (Ju,
Schaefer and Warren 2005) — and elastic deformation by a mass–spring system with Hooke's law.

Conventions: the lattice box is origin + s S + t T + u U with (s, t, u) ∈ [0, 1]³ for three independent edge
vectors S, T, U; a lattice of degrees (l, m, n) has (l+1)(m+1)(n+1) control points P_ijk, ``(l+1, m+1, n+1, 3)``;
the rest lattice P_ijk = origin + (i/l) S + (j/m) T + (k/n) U reproduces every point. Points outside the box:
``ValueError`` (the Bernstein form extrapolates, which is not what a deformation cage means).
"""

from __future__ import annotations

import numpy as np
from scipy.special import comb

from . import _validate as v

__all__ = ["ffd_coordinates", "ffd_lattice", "ffd_deform", "mean_value_coordinates", "mean_value_coordinates_3d",
           "check_cage", "cage_deform",
           "spring_forces", "spring_jacobians", "spring_energy", "mass_spring_step", "mass_spring_simulate"]


def _box(origin, S, T, U):
    o, a, b, c = (v.vectors(x, name, 3) for x, name in ((origin, "origin"), (S, "S"), (T, "T"), (U, "U")))
    M = np.stack([a, b, c], -1)
    if not abs(np.linalg.det(M)) > 1e-12 * np.linalg.norm(a) * np.linalg.norm(b) * np.linalg.norm(c):
        raise ValueError("S, T, U: the lattice edges are linearly dependent (a flat box)")
    return o, M


def ffd_coordinates(points, origin, S, T, U, *, atol: float = 1e-12) -> np.ndarray:
    """(s, t, u) with X = origin + s S + t T + u U, for each point; ``ValueError`` outside [0, 1]³ (to ``atol``).

    Notes: §3.1 (free-form deformation: the points' coordinates in the lattice's frame).
    """
    o, M = _box(origin, S, T, U)
    X = v.vectors(points, "points", 3)
    stu = np.linalg.solve(M, (X - o).reshape(-1, 3).T).T.reshape(X.shape)
    outside = np.any((stu < -atol) | (stu > 1 + atol), axis=-1)
    v.nonzero_where(~outside, "points: a point lies outside the deformation lattice")
    return np.clip(stu, 0.0, 1.0)


def ffd_lattice(origin, S, T, U, degrees=(3, 3, 3)) -> np.ndarray:
    """The rest lattice P_ijk = origin + (i/l) S + (j/m) T + (k/n) U, ``(l+1, m+1, n+1, 3)``.

    Notes: §3.1.
    """
    o, M = _box(origin, S, T, U)
    l, m, n = (int(d) for d in degrees)
    if min(l, m, n) < 1:
        raise ValueError(f"degrees: expected three integers ≥ 1, got {degrees}")
    i, j, k = np.meshgrid(np.linspace(0, 1, l + 1), np.linspace(0, 1, m + 1), np.linspace(0, 1, n + 1),
                          indexing="ij")
    return o + np.stack([i, j, k], -1) @ M.T


def _bernstein(d: int, x: np.ndarray) -> np.ndarray:
    """B_i^d(x) = C(d, i) xⁱ (1 − x)^(d−i), ``(..., d + 1)``."""
    i = np.arange(d + 1)
    return comb(d, i) * x[..., None] ** i * (1 - x[..., None]) ** (d - i)


def ffd_deform(points, lattice, origin, S, T, U) -> np.ndarray:
    """X' = Σ_ijk B_i^l(s) B_j^m(t) B_k^n(u) P_ijk: the points carried by the (moved) lattice.

    Notes: §3.1 (free-form deformation: "modifying the positions of vertices … interpolated to produce the
    modified geometry"). With the rest lattice of :func:`ffd_lattice` this is the identity.
    """
    P = v.finite_array(lattice, "lattice")
    if P.ndim != 4 or P.shape[-1] != 3 or min(P.shape[:3]) < 2:
        raise ValueError(f"lattice: expected shape (l+1, m+1, n+1, 3) with l, m, n ≥ 1, got {P.shape}")
    stu = ffd_coordinates(points, origin, S, T, U)
    l, m, n = (d - 1 for d in P.shape[:3])
    Bs, Bt, Bu = _bernstein(l, stu[..., 0]), _bernstein(m, stu[..., 1]), _bernstein(n, stu[..., 2])
    return np.einsum("...i,...j,...k,ijkx->...x", Bs, Bt, Bu, P)


def _springs(x, springs, stiffness, rest):
    S = np.asarray(springs)
    if S.ndim != 2 or S.shape[1] != 2 or not np.issubdtype(S.dtype, np.integer) or np.any(S < 0) or np.any(
            S >= len(x)) or np.any(S[:, 0] == S[:, 1]):
        raise ValueError("springs: expected an (s, 2) array of distinct particle indices")
    k = np.broadcast_to(v.finite_array(stiffness, "stiffness"), (len(S),))
    L0 = np.broadcast_to(v.finite_array(rest, "rest"), (len(S),))
    v.nonzero_where(k > 0, "stiffness: expected positive spring constants")
    v.nonzero_where(L0 >= 0, "rest: expected non-negative rest lengths")
    return S, k, L0


def _spring_geometry(x, velocity, springs, stiffness, rest, damping):
    """Checked inputs and each spring's length L = ‖x_i − x_j‖ and direction û (``ValueError`` where L = 0)."""
    x = v.vectors(x, "x", 3)
    vel = v.vectors(velocity, "velocity", 3)
    S, k, L0 = _springs(x, springs, stiffness, rest)
    c = v.finite_scalar(damping, "damping")
    d = x[S[:, 0]] - x[S[:, 1]]
    length = np.linalg.norm(d, axis=1)
    v.nonzero_where(length > 0, "x: a spring's two ends coincide (no direction): spring")
    return x, vel, S, k, L0, c, length, d / length[:, None]


def spring_forces(x, velocity, springs, stiffness, rest, damping=0.0) -> np.ndarray:
    """Hooke's law with damping on every spring (i, j): F_i = −[k (‖d‖ − L₀) + c (v_i − v_j)·d̂] d̂, d = x_i − x_j,
    and F_j = −F_i, summed per particle, ``(n, 3)``.

    Notes: §3.1 (elastic deformations: "the surface is given elastic properties … simulated physically (using
    Hooke's law)"). ``ValueError`` for coincident spring ends (no direction).
    """
    x, vel, S, k, L0, c, length, u = _spring_geometry(x, velocity, springs, stiffness, rest, damping)
    magnitude = k * (length - L0) + c * np.sum((vel[S[:, 0]] - vel[S[:, 1]]) * u, axis=1)
    f = -magnitude[:, None] * u
    F = np.zeros_like(x)
    np.add.at(F, S[:, 0], f)
    np.add.at(F, S[:, 1], -f)
    return F


def spring_energy(x, velocity, masses, springs, stiffness, rest) -> float:
    """Kinetic plus elastic energy Σ ½ m ‖v‖² + Σ ½ k (‖d‖ − L₀)².

    Notes: §3.1 (Hooke's law springs); conserved without damping, which the integrators are tested against.
    """
    x = v.vectors(x, "x", 3)
    vel = v.vectors(velocity, "velocity", 3)
    m = v.finite_array(masses, "masses")
    S, k, L0 = _springs(x, springs, stiffness, rest)
    stretch = np.linalg.norm(x[S[:, 0]] - x[S[:, 1]], axis=1) - L0
    return float(0.5 * np.sum(m * np.sum(vel * vel, axis=1)) + 0.5 * np.sum(k * stretch**2))


def spring_jacobians(x, velocity, springs, stiffness, rest, damping=0.0):
    """∂F/∂x and ∂F/∂v of :func:`spring_forces`, as sparse ``(3n, 3n)`` matrices (x flattened particle-major).

    Notes: §3.1 (Hooke's law) — what an implicit step needs. Per spring, with d = x_i − x_j, L = ‖d‖, û = d/L,
    P = I − ûûᵀ and Δv = v_i − v_j: ∂f_i/∂x_i = −k[ûûᵀ + (1 − L₀/L) P] − (c/L)[û Δvᵀ P + (Δv·û) P] and
    ∂f_i/∂v_i = −c ûûᵀ; the (i, j) blocks are their negatives and f_j = −f_i (so every block column sums to 0:
    internal forces conserve momentum).
    """
    from scipy import sparse

    x, vel, S, k, L0, c, L, u = _spring_geometry(x, velocity, springs, stiffness, rest, damping)
    uu = u[:, :, None] * u[:, None, :]
    P = np.eye(3) - uu
    dv = vel[S[:, 0]] - vel[S[:, 1]]
    Kx = (-k[:, None, None] * (uu + (1 - L0 / L)[:, None, None] * P)
          - (c / L)[:, None, None] * (u[:, :, None] * np.einsum("sk,skl->sl", dv, P)[:, None, :]
                                      + np.sum(dv * u, axis=1)[:, None, None] * P))
    Kv = -c * uu

    def assemble(block):
        rows, cols, values = [], [], []
        for a, b, sign in ((0, 0, 1), (1, 1, 1), (0, 1, -1), (1, 0, -1)):  # f_i = f(d), f_j = −f_i; d = x_i − x_j
            r = 3 * S[:, a][:, None, None] + np.arange(3)[None, :, None]
            q = 3 * S[:, b][:, None, None] + np.arange(3)[None, None, :]
            rows.append(np.broadcast_to(r, block.shape).reshape(-1))
            cols.append(np.broadcast_to(q, block.shape).reshape(-1))
            values.append((sign * block).reshape(-1))
        n = 3 * len(x)
        return sparse.csr_matrix((np.concatenate(values), (np.concatenate(rows), np.concatenate(cols))),
                                 shape=(n, n))

    return assemble(Kx), assemble(Kv)


def mass_spring_step(x, velocity, masses, springs, stiffness, rest, dt, *, damping=0.0,
                     method: str = "symplectic", tol: float = 1e-12, max_iterations: int = 50
                     ) -> tuple[np.ndarray, np.ndarray]:
    """One time step of m ẍ = F(x, ẋ): ``"symplectic"`` Euler (v ← v + h F(x, v)/m, then x ← x + h v; bounded
    energy error), ``"explicit"`` Euler (x and v from the old state; energy drifts upward) or ``"implicit"``
    (backward) Euler: v₁ = v₀ + h F(x₁, v₁)/m, x₁ = x₀ + h v₁, solved by Newton's method on v₁ with the exact
    Jacobian M − h ∂F/∂v − h² ∂F/∂x (:func:`spring_jacobians`) until ‖M(v₁ − v₀) − h F‖ ≤ tol · (1 + ‖M v₀‖) —
    stable at any h, dissipating energy (Baraff and Witkin 1998 take one Newton step of it).

    Notes: §3.0 (physics-based animation: "motion determined by mass and force") and §3.1 (Hooke's law).
    ``ValueError`` for non-positive masses or time step, and, for the two explicit methods, above the stability
    limit h > 2/ω_max, ω_max = √(max 4k/m), where both blow up; the implicit step raises if Newton does not
    converge within ``max_iterations``.

    References: Baraff & Witkin 1998 (doi:10.1145/280814.280821).
    """
    x = v.vectors(x, "x", 3)
    vel = v.vectors(velocity, "velocity", 3)
    m = v.finite_array(masses, "masses")
    if m.shape != (len(x),):
        raise ValueError(f"masses: expected shape ({len(x)},), got shape {m.shape}")
    v.nonzero_where(m > 0, "masses: expected positive masses")
    h = v.positive_scalar(dt, "dt")
    if method not in ("symplectic", "explicit", "implicit"):
        raise ValueError(f"method: expected 'symplectic', 'explicit' or 'implicit', got {method!r}")
    S, k, _ = _springs(x, springs, stiffness, rest)
    if method == "implicit":
        return _backward_euler(x, vel, m, springs, stiffness, rest, h, damping, tol, max_iterations)
    omega = np.sqrt(np.max(4 * k / np.minimum(m[S[:, 0]], m[S[:, 1]])))
    if h > 2 / omega:
        raise ValueError(f"dt: {h} is beyond the stability limit 2/ω_max = {2 / omega:.3g} of explicit integration")
    a = spring_forces(x, vel, springs, stiffness, rest, damping) / m[:, None]
    if method == "explicit":
        return x + h * vel, vel + h * a
    vel = vel + h * a
    return x + h * vel, vel


def mass_spring_simulate(x, velocity, masses, springs, stiffness, rest, dt, steps: int, *, damping=0.0,
                         method: str = "symplectic"):
    """``steps`` steps of :func:`mass_spring_step` from (x, v): the positions ``(steps + 1, n, 3)``, the
    velocities ``(steps + 1, n, 3)`` and the energy of every state ``(steps + 1,)`` (:func:`spring_energy`) — the
    energy report by which the integrators are judged (bounded for symplectic Euler, growing for explicit Euler,
    decaying for implicit Euler).

    Notes: §3.0 (physics-based animation) and §3.1 (Hooke's law springs).
    """
    if isinstance(steps, bool) or not isinstance(steps, (int, np.integer)) or steps < 0:
        raise ValueError(f"steps: expected a non-negative integer, got {steps!r}")
    xs, vs = [v.vectors(x, "x", 3)], [v.vectors(velocity, "velocity", 3)]
    energies = [spring_energy(xs[0], vs[0], masses, springs, stiffness, rest)]
    for _ in range(int(steps)):
        xn, vn = mass_spring_step(xs[-1], vs[-1], masses, springs, stiffness, rest, dt, damping=damping,
                                  method=method)
        xs.append(xn)
        vs.append(vn)
        energies.append(spring_energy(xn, vn, masses, springs, stiffness, rest))
    return np.stack(xs), np.stack(vs), np.array(energies)


def _backward_euler(x, v0, m, springs, stiffness, rest, h, damping, tol, max_iterations):
    from scipy import sparse
    from scipy.sparse.linalg import spsolve

    M = sparse.diags(np.repeat(m, 3))
    momentum = M @ v0.reshape(-1)
    v1 = v0.copy()
    for _ in range(max_iterations):
        x1 = x + h * v1
        residual = M @ (v1 - v0).reshape(-1) - h * spring_forces(x1, v1, springs, stiffness, rest, damping).reshape(-1)
        if np.linalg.norm(residual) <= tol * (1 + np.linalg.norm(momentum)):
            return x1, v1
        Kx, Kv = spring_jacobians(x1, v1, springs, stiffness, rest, damping)
        v1 = v1 - spsolve((M - h * Kv - h * h * Kx).tocsc(), residual).reshape(v1.shape)
    raise ValueError(f"implicit step: Newton's method did not converge in {max_iterations} iterations "
                     f"(residual {np.linalg.norm(residual):.3g}); take a smaller dt")


def mean_value_coordinates(cage, points, *, atol: float = 1e-12) -> np.ndarray:
    """Floater's mean value coordinates of 2-D points with respect to a closed polygon cage (counter-clockwise or
    not): wᵢ ∝ (tan(αᵢ₋₁/2) + tan(αᵢ/2)) / ‖vᵢ − x‖, αᵢ the signed angle at x between vᵢ and vᵢ₊₁, normalised to
    Σ wᵢ = 1. ``(m, n)`` for m points and n cage vertices.

    Notes: §3.1 (cage-based deformation, x = Σ wᵢ(x) pᵢ). On the cage the limits are used: at a vertex its own
    coordinate is 1; on an edge the two end coordinates interpolate linearly. Linear precision Σ wᵢ vᵢ = x holds
    everywhere; wᵢ > 0 inside a convex cage.

    References: Floater 2003; Hormann & Floater 2006 (the tan(α/2) = (rᵢ rᵢ₊₁ − dᵢ·dᵢ₊₁)/Aᵢ form used here).
    """
    V = v.vectors(cage, "cage", 2)
    if V.ndim != 2 or len(V) < 3:
        raise ValueError(f"cage: expected a polygon of shape (n, 2), n ≥ 3, got shape {V.shape}")
    X = v.vectors(points, "points", 2)
    flat = X.reshape(-1, 2)
    d = V[None, :, :] - flat[:, None, :]  # dᵢ = vᵢ − x, (m, n, 2)
    r = np.linalg.norm(d, axis=-1)
    d_next = np.roll(d, -1, axis=1)
    r_next = np.roll(r, -1, axis=1)
    A = 0.5 * (d[..., 0] * d_next[..., 1] - d[..., 1] * d_next[..., 0])  # signed area of (x, vᵢ, vᵢ₊₁)
    D = np.sum(d * d_next, axis=-1)
    scale = np.max(np.ptp(V, axis=0))
    W = np.zeros(r.shape)
    at_vertex = r <= atol * scale
    on_edge = (np.abs(A) <= atol * scale * scale) & (D < 0)  # x between vᵢ and vᵢ₊₁
    special = at_vertex.any(axis=1) | on_edge.any(axis=1)
    regular = ~special
    with np.errstate(divide="ignore", invalid="ignore"):
        tan_half = (r * r_next - D) / (2 * A)  # tan(αᵢ/2)
    t = np.where(regular[:, None], tan_half, 0.0)
    W[regular] = ((np.roll(t, 1, axis=1) + t) / np.where(r > 0, r, 1.0))[regular]
    for k in np.flatnonzero(special):
        vertex = np.flatnonzero(at_vertex[k])
        if len(vertex):
            W[k, vertex[0]] = 1.0
            continue
        i = np.flatnonzero(on_edge[k])[0]
        j = (i + 1) % len(V)
        s = r[k, i] / (r[k, i] + r[k, j])
        W[k, i], W[k, j] = 1 - s, s
    total = W.sum(axis=1, keepdims=True)
    v.nonzero_where(np.abs(total[:, 0]) > 0, "points: mean value coordinates are undefined here (Σ w = 0)")
    return (W / total).reshape(X.shape[:-1] + (len(V),))


def check_cage(V, F) -> tuple[np.ndarray, np.ndarray]:
    """A closed, consistently oriented, edge-manifold triangle cage without self-intersections (``ValueError``
    naming the defect otherwise): what 3-D mean value coordinates need.

    Notes: §3.1 (cage-based deformation) with Definition 2.1.3 (manifoldness, boundary, self-intersection).
    """
    from .mesh import topology

    V = v.vectors(V, "V", 3)
    F = v.faces(F, "F", len(V))
    if V.ndim != 2 or len(F) < 4:
        raise ValueError(f"cage: expected a closed triangle mesh (at least 4 faces), got {len(F)} faces")
    if topology.boundary_loops(F):
        raise ValueError("cage: the mesh is open (it has boundary edges); mean value coordinates need a closed cage")
    if len(topology.non_manifold_edges(F)):
        raise ValueError("cage: an edge is shared by more than two faces")
    directed = np.concatenate([F[:, [0, 1]], F[:, [1, 2]], F[:, [2, 0]]])
    if len(np.unique(directed, axis=0)) != len(directed):
        raise ValueError("cage: the faces are not consistently oriented (an edge is traversed twice the same way)")
    if len(topology.self_intersections(V, F)):
        raise ValueError("cage: the mesh intersects itself")
    return V, F


_MVC_PAIRS = 50_000  # (point, face) pairs per vectorised block: its (pairs, 3, 3) arrays stay in cache-sized blocks


def _mvc_3d_block(V, F, incidence, X, eps_length, eps):
    """Ju, Schaefer and Warren's pseudocode (2005, Fig. 3), vectorised over points × faces (corner i of a face
    on the last-but-one axis; i ± 1 by the cyclic index arrays NEXT and PREV)."""
    nxt, prv = [1, 2, 0], [2, 0, 1]
    D = V[None, :, :] - X[:, None, :]  # p_j − x, (c, n, 3)
    d = np.sqrt(np.einsum("cnk,cnk->cn", D, D))
    at_vertex = d <= eps_length
    with np.errstate(divide="ignore", invalid="ignore"):
        U = D / d[..., None]
        u, dF = U[:, F], d[:, F]  # (c, f, 3, 3), (c, f, 3)
        chord = u[:, :, nxt] - u[:, :, prv]
        theta = 2 * np.arcsin(np.minimum(np.sqrt(np.einsum("cfik,cfik->cfi", chord, chord)) / 2, 1.0))  # θᵢ
        h = theta.sum(-1) / 2
        on_face = np.pi - h < eps  # x lies on that face
        sin_t = np.sin(theta)
        c = 2 * np.sin(h)[..., None] * np.sin(h[..., None] - theta) / (sin_t[..., nxt] * sin_t[..., prv]) - 1
        triple = np.einsum("cfk,cfk->cf", u[:, :, 0], np.cross(u[:, :, 1], u[:, :, 2]))  # det(u₁, u₂, u₃)
        s = np.sign(triple)[..., None] * np.sqrt(np.maximum(1 - c**2, 0.0))
        coplanar = np.any(np.abs(s) <= eps, axis=-1) | ~np.isfinite(c).all(axis=-1)  # x in the face's plane
        w = (theta - c[..., nxt] * theta[..., prv] - c[..., prv] * theta[..., nxt]) / (
            dF * sin_t[..., nxt] * s[..., prv])
    w[coplanar | on_face] = 0.0
    W = (incidence @ w.reshape(len(X), -1).T).T  # Σ over the faces at each vertex
    for k in np.flatnonzero(on_face.any(axis=1) & ~at_vertex.any(axis=1)):
        f = np.flatnonzero(on_face[k])[0]  # on the cage: barycentric coordinates on that face
        b = sin_t[k, f] * dF[k, f][prv] * dF[k, f][nxt]
        W[k] = 0.0
        W[k, F[f]] = b / b.sum()
    for k in np.flatnonzero(at_vertex.any(axis=1)):
        W[k] = 0.0
        W[k, np.flatnonzero(at_vertex[k])[0]] = 1.0
    return W


def mean_value_coordinates_3d(V, F, points, *, atol: float = 1e-12) -> np.ndarray:
    """Mean value coordinates of 3-D points with respect to a closed triangle cage (V, F): wⱼ(x) ∝ ∫_{S²} φⱼ(y(ω))
    / ‖y(ω) − x‖ dω, φⱼ the hat function of vertex j and y(ω) where the ray from x in direction ω meets the cage,
    normalised to Σ wⱼ = 1; ``(m, n)`` for m points and n cage vertices.

    Notes: §3.1 (cage-based deformation, x = Σ wᵢ(x) pᵢ), in 3-D. Per face, with uᵢ = (pᵢ − x)/dᵢ, θᵢ the angle
    opposite uᵢ of the spherical triangle, h = Σθᵢ/2: cᵢ = 2 sin h sin(h − θᵢ)/(sin θᵢ₊₁ sin θᵢ₋₁) − 1,
    sᵢ = sgn det(u₁, u₂, u₃) √(1 − cᵢ²), wᵢ += (θᵢ − cᵢ₊₁θᵢ₋₁ − cᵢ₋₁θᵢ₊₁)/(dᵢ sin θᵢ₊₁ sᵢ₋₁) — the robust form of
    Ju et al.'s Fig. 3. On the cage the limits are used: a vertex's own coordinate is 1; on a face (π − h < atol)
    the face's barycentric coordinates; a face whose plane holds x is skipped. Linear precision Σ wⱼ pⱼ = x holds
    everywhere, inside and outside; wⱼ > 0 inside a convex cage. The cage must be closed and consistently
    oriented (:func:`check_cage`); its orientation does not change the coordinates.

    References: Ju, Schaefer & Warren 2005 (doi:10.1145/1073204.1073229); Floater, Kós & Reimers 2005.
    """
    V, F = check_cage(V, F)
    X = v.vectors(points, "points", 3)
    flat = X.reshape(-1, 3)
    from scipy import sparse

    n_faces = len(F)
    incidence = sparse.csr_matrix((np.ones(3 * n_faces), (F.reshape(-1), np.arange(3 * n_faces))),
                                  shape=(len(V), 3 * n_faces))  # vertex j ← corner (f, i)
    eps_length, eps = mvc_tolerances(V, atol)
    chunk = max(1, _MVC_PAIRS // n_faces)
    W = np.concatenate([_mvc_3d_block(V, F, incidence, flat[i:i + chunk], eps_length, eps)
                        for i in range(0, len(flat), chunk)]) if len(flat) else np.zeros((0, len(V)))
    return normalized_coordinates(W, X.shape[:-1])


def mvc_tolerances(V: np.ndarray, atol: float) -> tuple[float, float]:
    """(distance below which x is at a vertex, angular ε of the on-face and in-plane tests) for a cage and
    ``atol``: atol × the cage's size, and √atol (the tests compare 1 − c² and π − h, which lose half the digits)."""
    return atol * float(np.max(np.ptp(V, axis=0))), float(np.sqrt(atol))


def normalized_coordinates(W: np.ndarray, lead: tuple) -> np.ndarray:
    """w / Σ w per point, ``lead + (n,)``; ``ValueError`` where the sum is 0 or not finite."""
    total = W.sum(axis=1, keepdims=True)
    v.nonzero_where(np.isfinite(total[:, 0]) & (np.abs(total[:, 0]) > 0),
                    "points: mean value coordinates are undefined here (Σ w = 0)")
    return (W / total).reshape(tuple(lead) + (W.shape[1],))


def cage_deform(weights, cage_points) -> np.ndarray:
    """x = Σᵢ wᵢ(x) pᵢ: the points carried by the moved cage vertices pᵢ.

    Notes: §3.1 (cage-based deformation, "modifying the positions pᵢ deforms S").
    """
    W = v.finite_array(weights, "weights")
    P = v.vectors(cage_points, "cage_points", None)
    if W.shape[-1] != len(P):
        raise ValueError(f"weights: expected one weight per cage vertex ({len(P)}), got shape {W.shape}")
    return W @ P
