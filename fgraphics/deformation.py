"""Deformations (§3.1): free-form deformation by a trivariate Bernstein lattice (Sederberg and Parry 1986), and
elastic deformation by a mass–spring system with Hooke's law.

Conventions: the lattice box is origin + s S + t T + u U with (s, t, u) ∈ [0, 1]³ for three independent edge
vectors S, T, U; a lattice of degrees (l, m, n) has (l+1)(m+1)(n+1) control points P_ijk, ``(l+1, m+1, n+1, 3)``;
the rest lattice P_ijk = origin + (i/l) S + (j/m) T + (k/n) U reproduces every point. Points outside the box:
``ValueError`` (the Bernstein form extrapolates, which is not what a deformation cage means).
"""

from __future__ import annotations

import numpy as np
from scipy.special import comb

from . import _validate as v

__all__ = ["ffd_coordinates", "ffd_lattice", "ffd_deform", "spring_forces", "spring_energy", "mass_spring_step"]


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


def spring_forces(x, velocity, springs, stiffness, rest, damping=0.0) -> np.ndarray:
    """Hooke's law with damping on every spring (i, j): F_i = −[k (‖d‖ − L₀) + c (v_i − v_j)·d̂] d̂, d = x_i − x_j,
    and F_j = −F_i, summed per particle, ``(n, 3)``.

    Notes: §3.1 (elastic deformations: "the surface is given elastic properties … simulated physically (using
    Hooke's law)"). ``ValueError`` for coincident spring ends (no direction).
    """
    x = v.vectors(x, "x", 3)
    vel = v.vectors(velocity, "velocity", 3)
    S, k, L0 = _springs(x, springs, stiffness, rest)
    c = v.finite_scalar(damping, "damping")
    d = x[S[:, 0]] - x[S[:, 1]]
    length = np.linalg.norm(d, axis=1)
    v.nonzero_where(length > 0, "x: a spring's two ends coincide (no direction): spring")
    u = d / length[:, None]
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


def mass_spring_step(x, velocity, masses, springs, stiffness, rest, dt, *, damping=0.0,
                     method: str = "symplectic") -> tuple[np.ndarray, np.ndarray]:
    """One time step of m ẍ = F(x, ẋ): ``"symplectic"`` Euler (v ← v + h F(x, v)/m, then x ← x + h v; bounded
    energy error) or ``"explicit"`` Euler (x and v from the old state; energy drifts upward).

    Notes: §3.0 (physics-based animation: "motion determined by mass and force") and §3.1 (Hooke's law).
    ``ValueError`` for non-positive masses or time step, and above the stability limit h > 2/ω_max,
    ω_max = √(max 4k/m), where both explicit steps blow up.
    """
    x = v.vectors(x, "x", 3)
    vel = v.vectors(velocity, "velocity", 3)
    m = v.finite_array(masses, "masses")
    if m.shape != (len(x),):
        raise ValueError(f"masses: expected shape ({len(x)},), got shape {m.shape}")
    v.nonzero_where(m > 0, "masses: expected positive masses")
    h = v.positive_scalar(dt, "dt")
    if method not in ("symplectic", "explicit"):
        raise ValueError(f"method: expected 'symplectic' or 'explicit', got {method!r}")
    S, k, _ = _springs(x, springs, stiffness, rest)
    omega = np.sqrt(np.max(4 * k / np.minimum(m[S[:, 0]], m[S[:, 1]])))
    if h > 2 / omega:
        raise ValueError(f"dt: {h} is beyond the stability limit 2/ω_max = {2 / omega:.3g} of explicit integration")
    a = spring_forces(x, vel, springs, stiffness, rest, damping) / m[:, None]
    if method == "explicit":
        return x + h * vel, vel + h * a
    vel = vel + h * a
    return x + h * vel, vel
