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
from ._linalg import bounding_box, scaled_norm, unit_size

__all__ = ["ffd_coordinates", "ffd_lattice", "ffd_deform", "mean_value_coordinates", "mean_value_coordinates_3d",
           "check_polygon", "check_cage", "cage_deform",
           "spring_forces", "spring_jacobians", "spring_energy", "stability_limit", "mass_spring_step",
           "mass_spring_simulate"]


def _box(origin, S, T, U):
    o, a, b, c = (v.vectors(x, name, 3) for x, name in ((origin, "origin"), (S, "S"), (T, "T"), (U, "U")))
    M = np.stack([a, b, c], -1)
    unit = M / max(float(np.abs(M).max()), np.finfo(float).tiny)  # the test at size 1: no under/overflow of det
    if not abs(np.linalg.det(unit)) > 1e-12 * np.prod(np.linalg.norm(unit, axis=0)):
        raise ValueError("S, T, U: the lattice edges are linearly dependent (a flat box)")
    return o, M


def ffd_coordinates(points, origin, S, T, U, *, atol: float = 1e-12) -> np.ndarray:
    """(s, t, u) with X = origin + s S + t T + u U, for each point; ``ValueError`` outside [0, 1]³ (to ``atol``).

    Notes: §3.1 (free-form deformation: the points' coordinates in the lattice's frame).

    Parameters
    ----------
    points : (..., 3) array
        Points in the lattice box.
    origin : (3,) array
        The box's corner.
    S, T, U : (3,) arrays
        Its independent edge vectors.
    atol : float
        How far outside [0, 1]³ still counts as inside.

    Returns
    -------
    (..., 3) array
        (s, t, u).

    Examples
    --------
    >>> # (s, t, u) of a point in the box of edges S = 2x̂, T = ŷ, U = 4ẑ at the origin
    >>> ffd_coordinates([[0.5, 0.25, 1.0]], [0.0, 0, 0], [2.0, 0, 0], [0.0, 1, 0], [0.0, 0, 4]).tolist()
    [[0.25, 0.25, 0.25]]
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

    Parameters
    ----------
    origin : (3,) array
        The box's corner.
    S, T, U : (3,) arrays
        Its independent edge vectors.
    degrees : (l, m, n) ints
        The Bernstein degrees, each ≥ 1.

    Returns
    -------
    (l + 1, m + 1, n + 1, 3) array

    Examples
    --------
    >>> P = ffd_lattice([0.0, 0, 0], [1.0, 0, 0], [0.0, 1, 0], [0.0, 0, 1], degrees=(1, 1, 1))
    >>> P.shape, P[1, 1, 1].tolist()  # the corners of the unit box
    ((2, 2, 2, 3), [1.0, 1.0, 1.0])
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

    Parameters
    ----------
    points : (..., 3) array
        Points in the box.
    lattice : (l + 1, m + 1, n + 1, 3) array
        The (moved) control points.
    origin : (3,) array
        The box's corner.
    S, T, U : (3,) arrays
        Its edge vectors.

    Returns
    -------
    (..., 3) array
        X'.

    Examples
    --------
    >>> P = ffd_lattice([0.0, 0, 0], [1.0, 0, 0], [0.0, 1, 0], [0.0, 0, 1], degrees=(1, 1, 1))
    >>> # the lattice doubled doubles every point inside it
    >>> ffd_deform([[0.5, 0.5, 0.5]], 2 * P, [0.0, 0, 0], [1.0, 0, 0], [0.0, 1, 0], [0.0, 0, 1]).tolist()
    [[1.0, 1.0, 1.0]]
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
            S >= x.shape[-2]) or np.any(S[:, 0] == S[:, 1]):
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
    return (x, vel, S, k, L0, c) + _directions(x, S)


def _directions(x, S):
    """Each spring's length L = ‖x_i − x_j‖ and direction û (``ValueError`` where L = 0)."""
    d = x[S[:, 0]] - x[S[:, 1]]
    length = scaled_norm(d)  # from 1e-300 to 1e300 (√(d·d) under- or overflows past 1e∓154)
    v.nonzero_where(length > 0, "x: a spring's two ends coincide (no direction): spring")
    return length, d / length[:, None]


def _hooke(x, vel, S, k, L0, c, length, u):
    magnitude = k * (length - L0) + c * np.sum((vel[S[:, 0]] - vel[S[:, 1]]) * u, axis=1)
    f = -magnitude[:, None] * u
    F = np.zeros_like(x)
    np.add.at(F, S[:, 0], f)
    np.add.at(F, S[:, 1], -f)
    return F


def spring_forces(x, velocity, springs, stiffness, rest, damping=0.0) -> np.ndarray:
    """Hooke's law with damping on every spring (i, j): F_i = −[k (‖d‖ − L₀) + c (v_i − v_j)·d̂] d̂, d = x_i − x_j,
    and F_j = −F_i, summed per particle, ``(n, 3)``.

    Notes: §3.1 (elastic deformations: "the surface is given elastic properties … simulated physically (using
    Hooke's law)"). ``ValueError`` for coincident spring ends (no direction).

    Parameters
    ----------
    x, velocity : (n, 3) arrays
        Positions and velocities.
    springs : (s, 2) int array
        Particle pairs.
    stiffness, rest : float or (s,) arrays
        k > 0 and L₀ ≥ 0.
    damping : float
        c.

    Returns
    -------
    (n, 3) array
        F.

    Examples
    --------
    >>> # one spring of rest length 1 stretched to 2 with k = 3: f = ±k (L − L₀) along it
    >>> spring_forces([[0.0, 0, 0], [2, 0, 0]], np.zeros((2, 3)), [[0, 1]], 3.0, 1.0).tolist()
    [[3.0, 0.0, 0.0], [-3.0, 0.0, 0.0]]
    """
    return _hooke(*_spring_geometry(x, velocity, springs, stiffness, rest, damping))


def spring_energy(x, velocity, masses, springs, stiffness, rest):
    """Kinetic plus elastic energy Σ ½ m ‖v‖² + Σ ½ k (‖d‖ − L₀)².

    Notes: §3.1 (Hooke's law springs); conserved without damping, which the integrators are tested against.

    Parameters
    ----------
    x, velocity : (..., n, 3) arrays
        One state, or a stack of states.
    masses : (n,) array
        Positive masses.
    springs : (s, 2) int array
        Particle pairs.
    stiffness, rest : float or (s,) arrays
        k > 0 and L₀ ≥ 0.

    Returns
    -------
    float or (...) array
        The energy of one state, or of each state of a stack.

    Examples
    --------
    >>> # at rest, one spring stretched from L₀ = 1 to 2 with k = 4: ½ k (L − L₀)² = 2
    >>> float(spring_energy([[0.0, 0, 0], [2, 0, 0]], np.zeros((2, 3)), [1.0, 1.0], [[0, 1]], 4.0, 1.0))
    2.0
    """
    x = v.vectors(x, "x", 3)
    vel = v.vectors(velocity, "velocity", 3)
    if x.ndim < 2 or x.shape != vel.shape:
        raise ValueError(f"x, velocity: expected (..., n, 3) arrays of one shape, got {x.shape} and {vel.shape}")
    m = v.finite_array(masses, "masses")
    S, k, L0 = _springs(x, springs, stiffness, rest)
    stretch = scaled_norm(x[..., S[:, 0], :] - x[..., S[:, 1], :]) - L0
    E = 0.5 * np.sum(m * np.sum(vel * vel, axis=-1), axis=-1) + 0.5 * np.sum(k * stretch**2, axis=-1)
    return float(E) if x.ndim == 2 else E


def _spring_blocks(x, velocity, springs, stiffness, rest, damping):
    """Checked inputs and each spring's blocks ∂f_i/∂x_i and ∂f_i/∂v_i, two ``(s, 3, 3)`` arrays (see
    :func:`spring_jacobians`)."""
    x, vel, S, k, L0, c, L, u = _spring_geometry(x, velocity, springs, stiffness, rest, damping)
    uu = u[:, :, None] * u[:, None, :]
    P = np.eye(3) - uu
    dv = vel[S[:, 0]] - vel[S[:, 1]]
    Kx = (-_stiffness_blocks(k, L0, L, u)
          - (c / L)[:, None, None] * (u[:, :, None] * np.einsum("sk,skl->sl", dv, P)[:, None, :]
                                      + np.sum(dv * u, axis=1)[:, None, None] * P))
    return x, S, Kx, -c * uu


def _stiffness_blocks(k, L0, L, u):
    """Each spring's stiffness block k[ûûᵀ + (1 − L₀/L)(I − ûûᵀ)] = −∂f_i/∂x_i at rest velocity, ``(s, 3, 3)``."""
    uu = u[:, :, None] * u[:, None, :]
    return k[:, None, None] * (uu + (1 - L0 / L)[:, None, None] * (np.eye(3) - uu))


_BLOCK_SIGNS = ((0, 0, 1), (1, 1, 1), (0, 1, -1), (1, 0, -1))  # f_i = f(d), f_j = −f_i with d = x_i − x_j


def spring_jacobians(x, velocity, springs, stiffness, rest, damping=0.0):
    """∂F/∂x and ∂F/∂v of :func:`spring_forces`, as sparse ``(3n, 3n)`` matrices (x flattened particle-major).

    Notes: §3.1 (Hooke's law) — what an implicit step needs. Per spring, with d = x_i − x_j, L = ‖d‖, û = d/L,
    P = I − ûûᵀ and Δv = v_i − v_j: ∂f_i/∂x_i = −k[ûûᵀ + (1 − L₀/L) P] − (c/L)[û Δvᵀ P + (Δv·û) P] and
    ∂f_i/∂v_i = −c ûûᵀ; the (i, j) blocks are their negatives and f_j = −f_i (so every block column sums to 0:
    internal forces conserve momentum).

    Parameters
    ----------
    x, velocity : (n, 3) arrays
        Positions and velocities.
    springs : (s, 2) int array
        Particle pairs.
    stiffness, rest : float or (s,) arrays
        k > 0 and L₀ ≥ 0.
    damping : float
        c.

    Returns
    -------
    (Kx, Kv) : two scipy.sparse.csr_matrix (3n, 3n)
        ∂F/∂x and ∂F/∂v.
    """
    from scipy import sparse

    x, S, Kx, Kv = _spring_blocks(x, velocity, springs, stiffness, rest, damping)

    def assemble(block):
        rows, cols, values = [], [], []
        for a, b, sign in _BLOCK_SIGNS:
            r = 3 * S[:, a][:, None, None] + np.arange(3)[None, :, None]
            q = 3 * S[:, b][:, None, None] + np.arange(3)[None, None, :]
            rows.append(np.broadcast_to(r, block.shape).reshape(-1))
            cols.append(np.broadcast_to(q, block.shape).reshape(-1))
            values.append((sign * block).reshape(-1))
        n = 3 * len(x)
        return sparse.csr_matrix((np.concatenate(values), (np.concatenate(rows), np.concatenate(cols))),
                                 shape=(n, n))

    return assemble(Kx), assemble(Kv)


def _mass_scaled_eigenvalue(S, block, m) -> float:
    """λ_max of M^{-1/2} A M^{-1/2} for the symmetric A assembled from one ``(s, 3, 3)`` block per spring (dense
    for ≤ 3000 unknowns, Lanczos above)."""
    n = len(m)
    A = np.zeros((n, 3, n, 3))
    for a, b, sign in _BLOCK_SIGNS:
        np.add.at(A, (S[:, a], slice(None), S[:, b]), sign * block)
    d = 1 / np.sqrt(m)
    A = (A * d[:, None, None, None] * d[None, None, :, None]).reshape(3 * n, 3 * n)
    if 3 * n <= 3000:
        return float(np.linalg.eigvalsh(A)[-1])
    from scipy import sparse
    from scipy.sparse.linalg import eigsh

    return float(eigsh(sparse.csr_matrix(A), k=1, which="LA", tol=1e-10, return_eigenvectors=False)[0])


def _gershgorin(S, weight, m) -> float:
    """max_i Σ_{springs (i, j)} w (1/m_i + 1/√(m_i m_j)) ≥ λ_max of M^{-1/2} A M^{-1/2} whenever every spring's
    block of A is ≤ w I (as K's is, for w = k: its eigenvalues are k and k(1 − L₀/L) < k)."""
    i, j = S[:, 0], S[:, 1]
    cross = weight / np.sqrt(m[i] * m[j])
    rows = np.bincount(i, weight / m[i] + cross, len(m)) + np.bincount(j, weight / m[j] + cross, len(m))
    return float(rows.max())


def _step_limit(lam: float, gamma: float) -> float:
    """(√(γ² + 4λ) − γ)/λ = 4/(γ + √(γ² + 4λ)), the largest h with λh² + 2γh ≤ 4 (∞ where λ ≤ 0)."""
    if lam <= 0:
        return np.inf
    gamma = max(gamma, 0.0)
    return 4 / (gamma + np.sqrt(gamma * gamma + 4 * lam))


class _StabilityGuard:
    """Refuses an explicit step h beyond :func:`stability_limit` at x, computing λ and γ exactly only when two cheap
    upper bounds cannot clear h: Gershgorin's bound on the spring graph (independent of x), then Weyl's
    λ(x) ≤ λ(x_ref) + ‖A(x) − A(x_ref)‖ from the last state computed exactly, the norm bounded by block
    Gershgorin with each spring's Frobenius norm. One guard follows one run of steps."""

    def __init__(self, m: np.ndarray, h: float):
        self.m, self.h, self.ref = m, h, None

    def check(self, S, k, L0, c, L, u) -> None:
        m, h = self.m, self.h
        if h <= _step_limit(_gershgorin(S, k, m), _gershgorin(S, np.full(len(S), c), m) if c > 0 else 0.0):
            return
        K, C = _stiffness_blocks(k, L0, L, u), c * u[:, :, None] * u[:, None, :]
        if self.ref is not None:
            K0, C0, lam0, gamma0 = self.ref
            lam = lam0 + _gershgorin(S, np.linalg.norm(K - K0, axis=(1, 2)), m)
            gamma = gamma0 + _gershgorin(S, np.linalg.norm(C - C0, axis=(1, 2)), m) if c > 0 else 0.0
            if h <= _step_limit(lam, gamma):
                return
        lam = _mass_scaled_eigenvalue(S, K, m)
        gamma = _mass_scaled_eigenvalue(S, C, m) if c > 0 else 0.0
        self.ref = (K, C, lam, gamma)
        limit = _step_limit(lam, gamma)
        if h > limit:
            raise ValueError(f"dt: {h} is beyond the stability limit {limit:.6g} of explicit integration "
                             f"(h_max = (√(γ² + 4λ) − γ)/λ, λ = {lam:.6g}, γ = {gamma:.6g} for the springs at x); "
                             "take a smaller dt or method='implicit'")


def _masses(m, n: int) -> np.ndarray:
    m = v.finite_array(m, "masses")
    if m.shape != (n,):
        raise ValueError(f"masses: expected shape ({n},), got shape {m.shape}")
    v.nonzero_where(m > 0, "masses: expected positive masses")
    return m


def stability_limit(x, masses, springs, stiffness, rest, *, damping=0.0) -> float:
    """The largest time step h_max at which symplectic Euler is stable for the springs linearised at x:
    h_max = (√(γ² + 4λ) − γ)/λ, which is 2/√λ without damping, with λ = λ_max(M^{-1/2} K M^{-1/2}) for the
    assembled stiffness K = −∂F/∂x and γ = λ_max(M^{-1/2} C M^{-1/2}) for the damping C = −∂F/∂v = Σ c ûûᵀ.

    Notes: §3.1 (Hooke's law springs) with §3.0 (explicit time stepping). Each mode ẍ = −λx − γẋ is stepped by
    symplectic Euler with the matrix [[1 − λh², h(1 − γh)], [−λh, 1 − γh]], whose eigenvalues lie in the unit disc
    exactly when λh² + 2γh ≤ 4 (Jury's test). The limit is exact without damping and where C ∝ K (c/k the same
    for every spring); otherwise it pairs the largest λ with the largest γ. One spring between masses m₁, m₂ has
    λ = k(1/m₁ + 1/m₂); a node joined by six collinear springs to its neighbours has λ = 7k/m, not the per-spring
    4k/m (which overstates the limit by 1/0.756).

    Parameters
    ----------
    x : (n, 3) array
        Particle positions, at which the springs are linearised (a stretched spring's transverse stiffness
        k(1 − L₀/L) counts).
    masses : (n,) array
        Positive masses.
    springs : (s, 2) int array
        Particle pairs.
    stiffness, rest : float or (s,) arrays
        k > 0 and L₀ ≥ 0.
    damping : float
        The damping constant c (negative damping counts as none: it adds energy at any h).

    Returns
    -------
    float
        h_max, ``inf`` where no spring is stiff at x (λ ≤ 0). Exact eigenvalues: dense for ≤ 3000 unknowns,
        Lanczos (scipy ``eigsh``, tolerance 1e-10) above.
    """
    x = v.vectors(x, "x", 3)
    m = _masses(masses, len(x))
    c = v.finite_scalar(damping, "damping")
    x, S, Kx, Kv = _spring_blocks(x, np.zeros_like(x), springs, stiffness, rest, c)
    return _step_limit(_mass_scaled_eigenvalue(S, -Kx, m), _mass_scaled_eigenvalue(S, -Kv, m) if c > 0 else 0.0)


def mass_spring_step(x, velocity, masses, springs, stiffness, rest, dt, *, damping=0.0,
                     method: str = "symplectic", tol: float = 1e-12, max_iterations: int = 50
                     ) -> tuple[np.ndarray, np.ndarray]:
    """One time step of m ẍ = F(x, ẋ): ``"symplectic"`` Euler (v ← v + h F(x, v)/m, then x ← x + h v; bounded
    energy error), ``"explicit"`` Euler (x and v from the old state; energy drifts upward) or ``"implicit"``
    (backward) Euler: v₁ = v₀ + h F(x₁, v₁)/m, x₁ = x₀ + h v₁, solved by Newton's method on v₁ with the exact
    Jacobian M − h ∂F/∂v − h² ∂F/∂x (:func:`spring_jacobians`) until ‖M(v₁ − v₀) − h F‖ ≤ tol · (1 + ‖M v₀‖) —
    stable at any h, dissipating energy (Baraff and Witkin 1998 take one Newton step of it).

    Notes: §3.0 (physics-based animation: "motion determined by mass and force") and §3.1 (Hooke's law).
    ``ValueError`` for non-positive masses or time step, and, for the two explicit methods, for h beyond
    :func:`stability_limit` at x, past which symplectic Euler blows up exponentially. (Explicit Euler is unstable
    for undamped springs at every h: each mode's amplitude grows by √(1 + λh²) per step. The same limit is
    applied to it.) Gershgorin's bound on λ and γ accepts most steps without an eigenvalue computation.

    Parameters
    ----------
    x, velocity : (n, 3) arrays
        The state.
    masses : (n,) array
        Positive masses.
    springs : (s, 2) int array
        Particle pairs.
    stiffness, rest : float or (s,) arrays
        k > 0 and L₀ ≥ 0.
    dt : float
        The time step h > 0.
    damping : float
        c.
    method : {"symplectic", "explicit", "implicit"}
        The integrator.
    tol, max_iterations : float, int
        Newton's tolerance and iteration limit (implicit only).

    Returns
    -------
    (x₁, v₁) : two (n, 3) arrays
        The state after one step.

    References: Baraff & Witkin 1998 (doi:10.1145/280814.280821).
    """
    return _stepper(x, velocity, masses, springs, stiffness, rest, dt, damping, method, tol, max_iterations)()


def _stepper(x, velocity, masses, springs, stiffness, rest, dt, damping, method, tol, max_iterations):
    """The checked inputs, bound into a function that takes one step from the current state each call."""
    state = [v.vectors(x, "x", 3), v.vectors(velocity, "velocity", 3)]
    m = _masses(masses, len(state[0]))
    h = v.positive_scalar(dt, "dt")
    if method not in ("symplectic", "explicit", "implicit"):
        raise ValueError(f"method: expected 'symplectic', 'explicit' or 'implicit', got {method!r}")
    S, k, L0 = _springs(state[0], springs, stiffness, rest)
    c = v.finite_scalar(damping, "damping")
    guard = _StabilityGuard(m, h)

    def step():
        x, vel = state
        if method == "implicit":
            x, vel = _backward_euler(x, vel, m, S, k, L0, h, c, tol, max_iterations)
        else:
            L, u = _directions(x, S)
            guard.check(S, k, L0, c, L, u)
            a = _hooke(x, vel, S, k, L0, c, L, u) / m[:, None]
            x, vel = (x + h * vel, vel + h * a) if method == "explicit" else (x + h * (vel + h * a), vel + h * a)
        state[:] = x, vel
        return x, vel

    return step


def mass_spring_simulate(x, velocity, masses, springs, stiffness, rest, dt, steps: int, *, damping=0.0,
                         method: str = "symplectic"):
    """``steps`` steps of :func:`mass_spring_step` from (x, v): the positions ``(steps + 1, n, 3)``, the
    velocities ``(steps + 1, n, 3)`` and the energy of every state ``(steps + 1,)`` (:func:`spring_energy`) — the
    energy report by which the integrators are judged (bounded for symplectic Euler, growing for explicit Euler,
    decaying for implicit Euler).

    Notes: §3.0 (physics-based animation) and §3.1 (Hooke's law springs).

    Parameters
    ----------
    x, velocity : (n, 3) arrays
        The initial state.
    masses : (n,) array
        Positive masses.
    springs : (s, 2) int array
        Particle pairs.
    stiffness, rest : float or (s,) arrays
        k > 0 and L₀ ≥ 0.
    dt : float
        The time step h > 0.
    steps : int
        The number of steps ≥ 0.
    damping : float
        c.
    method : {"symplectic", "explicit", "implicit"}
        The integrator (:func:`mass_spring_step`).

    Returns
    -------
    (X, V, E) : (steps + 1, n, 3), (steps + 1, n, 3), (steps + 1,) arrays
    """
    if isinstance(steps, bool) or not isinstance(steps, (int, np.integer)) or steps < 0:
        raise ValueError(f"steps: expected a non-negative integer, got {steps!r}")
    xs, vs = [v.vectors(x, "x", 3)], [v.vectors(velocity, "velocity", 3)]
    step = _stepper(xs[0], vs[0], masses, springs, stiffness, rest, dt, damping, method, 1e-12, 50)
    for _ in range(int(steps)):
        xn, vn = step()
        xs.append(xn)
        vs.append(vn)
    X, V = np.stack(xs), np.stack(vs)
    return X, V, spring_energy(X, V, masses, springs, stiffness, rest)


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

    The cage must be a simple polygon (:func:`check_polygon`: ``ValueError`` for repeated vertices, zero area or
    crossing edges, where the coordinates are NaN or unbounded).

    References: Floater 2003; Hormann & Floater 2006 (the tan(α/2) = (rᵢ rᵢ₊₁ − dᵢ·dᵢ₊₁)/Aᵢ form used here).

    Parameters
    ----------
    cage : (n, 2) array
        A simple polygon, n ≥ 3, either orientation.
    points : (..., 2) array
        Points anywhere (the cage included).
    atol : float
        The on-vertex and on-edge tolerance, relative to the cage's size.

    Returns
    -------
    (..., n) array
        Coordinates summing to 1.

    Examples
    --------
    >>> square = np.array([[0.0, 0], [1, 0], [1, 1], [0, 1]])
    >>> mean_value_coordinates(square, [[0.5, 0.5]]).round(12).tolist()  # the centre: ¼ each, by symmetry
    [[0.25, 0.25, 0.25, 0.25]]
    """
    V = check_polygon(cage)
    X = v.vectors(points, "points", 2)
    # the coordinates are invariant under translation and uniform scaling: work in units of the cage's size, so
    # that the squares and products below neither underflow (cages of 1e-300) nor overflow (1e300)
    centre, size = V.mean(axis=0), np.max(np.ptp(V, axis=0))
    V, flat = (V - centre) / size, (X.reshape(-1, 2) - centre) / size
    d = V[None, :, :] - flat[:, None, :]  # dᵢ = vᵢ − x, (m, n, 2)
    r = np.linalg.norm(d, axis=-1)
    d_next = np.roll(d, -1, axis=1)
    r_next = np.roll(r, -1, axis=1)
    A = 0.5 * (d[..., 0] * d_next[..., 1] - d[..., 1] * d_next[..., 0])  # signed area of (x, vᵢ, vᵢ₊₁)
    D = np.sum(d * d_next, axis=-1)
    W = np.zeros(r.shape)
    at_vertex = r <= atol  # atol relative to the cage's size, now 1
    on_edge = (np.abs(A) <= atol) & (D < 0)  # x between vᵢ and vᵢ₊₁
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


def _orientation(a, b, c):
    """Twice the signed area of the triangles (a, b, c), last axis x, y."""
    return (b[..., 0] - a[..., 0]) * (c[..., 1] - a[..., 1]) - (b[..., 1] - a[..., 1]) * (c[..., 0] - a[..., 0])


def check_polygon(cage, *, rtol: float = 1e-12) -> np.ndarray:
    """A simple polygon cage for 2-D mean value coordinates, ``(n, 2)`` (``ValueError`` naming the defect
    otherwise): n ≥ 3 distinct vertices, non-zero area, and no two non-adjacent edges that cross or touch.

    Notes: §3.1 (cage-based deformation), the 2-D counterpart of :func:`check_cage`. Thresholds are relative to
    the cage's size s = max extent: vertices nearer than ``rtol`` · s coincide, an area below ``rtol`` · s² is
    zero, and an orientation below ``rtol`` · s² counts as touching. A closed polygon is written without repeating
    its first vertex (a repeat is refused as coinciding vertices 0 and n − 1).

    Parameters
    ----------
    cage : (n, 2) array
        The polygon's vertices in order, either orientation.
    rtol : float
        The relative threshold above.

    Returns
    -------
    (n, 2) float64 array
        The checked cage.

    Examples
    --------
    >>> # a cage whose last edge runs back over an earlier one is refused
    >>> check_polygon([[0.0, 0], [1, 0], [1, 1], [1, 0.5]])
    Traceback (most recent call last):
        ...
    ValueError: cage: edges 1–2 and 3–0 cross or touch (the polygon is not simple)
    """
    V = v.vectors(cage, "cage", 2)
    if V.ndim != 2 or len(V) < 3:
        raise ValueError(f"cage: expected a polygon of shape (n, 2), n ≥ 3, got shape {V.shape}")
    n, size = len(V), np.max(np.ptp(V, axis=0))
    if not size > 0:
        raise ValueError("cage: all its vertices coincide")
    U = (V - V.mean(axis=0)) / size  # in units of the cage's size s (no under/overflow)
    i, j = np.triu_indices(n, 1)
    close = np.linalg.norm(U[i] - U[j], axis=1) <= rtol
    if np.any(close):
        a, b = int(i[close][0]), int(j[close][0])
        hint = " (a closed polygon is written without repeating its first vertex)" if (a, b) == (0, n - 1) else ""
        raise ValueError(f"cage: vertices {a} and {b} coincide{hint}")
    nxt = np.roll(U, -1, axis=0)
    adjacent = (j == i + 1) | ((i == 0) & (j == n - 1))
    i, j = i[~adjacent], j[~adjacent]
    a, b, c, d = U[i], nxt[i], U[j], nxt[j]
    o = [np.where(np.abs(x) <= rtol, 0.0, np.sign(x)) for x in
         (_orientation(a, b, c), _orientation(a, b, d), _orientation(c, d, a), _orientation(c, d, b))]
    boxes = np.all((np.minimum(a, b) <= np.maximum(c, d) + rtol) & (np.minimum(c, d) <= np.maximum(a, b) + rtol),
                   axis=1)
    meet = (o[0] * o[1] <= 0) & (o[2] * o[3] <= 0) & boxes
    if np.any(meet):
        k = int(np.argmax(meet))
        raise ValueError(f"cage: edges {int(i[k])}–{(int(i[k]) + 1) % n} and {int(j[k])}–{(int(j[k]) + 1) % n} "
                         "cross or touch (the polygon is not simple)")
    if abs(0.5 * np.sum(_orientation(np.zeros(2), U, nxt))) <= rtol:
        raise ValueError("cage: the polygon has zero area (its vertices are collinear)")
    return V


def check_cage(V, F) -> tuple[np.ndarray, np.ndarray]:
    """A closed, consistently oriented, edge-manifold triangle cage without self-intersections (``ValueError``
    naming the defect otherwise): what 3-D mean value coordinates need.

    Notes: §3.1 (cage-based deformation) with Definition 2.1.3 (manifoldness, boundary, self-intersection).

    Parameters
    ----------
    V : (n, 3) array
        The cage's vertices.
    F : (m, 3) int array
        Its faces.

    Returns
    -------
    (V, F) : float64 and int64 arrays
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
    if len(topology.self_intersections(unit_size(V)[0], F)):  # at size 1: its k-d tree and tests are relative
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

    Parameters
    ----------
    V : (n, 3) array
        The cage's vertices.
    F : (m, 3) int array
        Its faces (closed, consistently oriented).
    points : (..., 3) array
        Points anywhere.
    atol : float
        The on-cage tolerance, relative to the cage's size.

    Returns
    -------
    (..., n) array
        Coordinates summing to 1.

    Examples
    --------
    >>> from fgraphics.mesh import generate
    >>> V, F = generate.platonic('octahedron')
    >>> mean_value_coordinates_3d(V, F, [[0.0, 0, 0]]).round(12).tolist()  # the centre: 1/6 each, by symmetry
    [[0.166666666667, 0.166666666667, 0.166666666667, 0.166666666667, 0.166666666667, 0.166666666667]]
    """
    V, F = check_cage(V, F)
    X = v.vectors(points, "points", 3)
    # the coordinates are invariant under translation and uniform scaling: the cage at size 1 (no under/overflow)
    centre, size = bounding_box(V)
    V, flat = (V - centre) / size, (X.reshape(-1, 3) - centre) / size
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

    Parameters
    ----------
    weights : (..., n) array
        Cage coordinates of the points.
    cage_points : (n, d) array
        The moved cage vertices.

    Returns
    -------
    (..., d) array
        The moved points.

    Examples
    --------
    >>> w = [[0.25, 0.25, 0.25, 0.25]]  # the centre of a square cage
    >>> cage_deform(w, [[0.0, 0], [2, 0], [2, 2], [0, 2]]).tolist()  # x = Σ wᵢ cᵢ: the centre of the moved cage
    [[1.0, 1.0]]
    """
    W = v.finite_array(weights, "weights")
    P = v.vectors(cage_points, "cage_points", None)
    if W.shape[-1] != len(P):
        raise ValueError(f"weights: expected one weight per cage vertex ({len(P)}), got shape {W.shape}")
    return W @ P
