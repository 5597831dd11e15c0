"""Generated triangle meshes with known geometry: a parametric surface sampled on a (u, v) grid, the UV sphere,
the torus and the five Platonic solids.

Conventions: faces are counter-clockwise seen from the side ψ_u × ψ_v points to (outward for the sphere and the
torus below); periodic directions are stitched, so a torus grid is closed; sphere poles are single vertices.
"""

from __future__ import annotations

import numpy as np

from .. import _validate as v

__all__ = ["grid_mesh", "uv_sphere", "cube", "torus", "bumpy_torus", "platonic", "PLATONIC"]


def _count(n, name: str, least: int) -> int:
    if isinstance(n, bool) or not isinstance(n, (int, np.integer)) or n < least:
        raise ValueError(f"{name}: expected an integer ≥ {least}, got {n!r}")
    return int(n)


def _grid_faces(nu: int, nv: int, periodic_u: bool, periodic_v: bool) -> np.ndarray:
    """Two counter-clockwise triangles per cell of an nu × nv vertex grid (vertex (i, j) is i·nv + j)."""
    cu, cv = (nu if periodic_u else nu - 1), (nv if periodic_v else nv - 1)
    i, j = np.meshgrid(np.arange(cu), np.arange(cv), indexing="ij")
    a = i * nv + j
    b = ((i + 1) % nu) * nv + j
    c = ((i + 1) % nu) * nv + (j + 1) % nv
    d = i * nv + (j + 1) % nv
    return np.concatenate([np.stack([a, b, c], -1).reshape(-1, 3), np.stack([a, c, d], -1).reshape(-1, 3)])


def grid_mesh(psi, u_range, v_range, nu: int, nv: int, *, periodic_u: bool = False,
              periodic_v: bool = False) -> tuple[np.ndarray, np.ndarray]:
    """Triangulate ψ(u, v) on an nu × nv grid of [u0, u1] × [v0, v1]: (V, F), two triangles per cell.

    Notes: Definition 2.1.3 (a triangle mesh) sampling a parametric surface (Definition 1.2.3). ``psi`` maps two
    equal-shape arrays u, v to a ``(..., 3)`` array. A periodic direction leaves out its end value and stitches
    the last column to the first.

    Parameters
    ----------
    psi : callable
        ψ(u, v) for two equal-shape arrays, returning (..., 3) points.
    u_range, v_range : (2,) arrays
        [u0, u1] and [v0, v1].
    nu, nv : int
        Samples along u and v (≥ 2, or ≥ 3 when periodic).
    periodic_u, periodic_v : bool
        Stitch the last column (row) to the first.

    Returns
    -------
    (V, F) : (nu·nv, 3) float array and (2(nu − 1)(nv − 1), 3) int array (fewer cells' worth when periodic).
    """
    nu, nv = _count(nu, "nu", 2 + periodic_u), _count(nv, "nv", 2 + periodic_v)
    (u0, u1), (v0, v1) = (tuple(v.finite_array(r, name)) for r, name in ((u_range, "u_range"), (v_range, "v_range")))
    u = np.linspace(u0, u1, nu, endpoint=not periodic_u)
    w = np.linspace(v0, v1, nv, endpoint=not periodic_v)
    U, W = np.meshgrid(u, w, indexing="ij")
    V = v.vectors(psi(U, W), "psi(u, v)", 3).reshape(-1, 3)
    return V, _grid_faces(nu, nv, periodic_u, periodic_v)


def uv_sphere(radius: float = 1.0, n_latitude: int = 16, n_longitude: int = 32) -> tuple[np.ndarray, np.ndarray]:
    """A sphere of the given radius: ``n_latitude − 1`` rings of ``n_longitude`` vertices plus the two poles.

    Notes: Definition 2.1.3; the sphere ψ(θ, φ) = r (sin θ cos φ, sin θ sin φ, cos θ) with outward faces.

    Parameters
    ----------
    radius : float
        r > 0.
    n_latitude, n_longitude : int
        Rings and segments.

    Returns
    -------
    (V, F) : ((n_latitude − 1) n_longitude + 2, 3) float array and (2 (n_latitude − 1) n_longitude, 3) int array, outward.

    Examples
    --------
    >>> V, F = uv_sphere(1.0, 4, 8)
    >>> np.allclose(np.linalg.norm(V, axis=1), 1)
    True
    """
    r = v.positive_scalar(radius, "radius")
    nt, nphi = _count(n_latitude, "n_latitude", 2), _count(n_longitude, "n_longitude", 3)
    theta = np.linspace(0.0, np.pi, nt + 1)[1:-1]
    phi = np.linspace(0.0, 2 * np.pi, nphi, endpoint=False)
    T, P = np.meshgrid(theta, phi, indexing="ij")
    rings = r * np.stack([np.sin(T) * np.cos(P), np.sin(T) * np.sin(P), np.cos(T)], -1).reshape(-1, 3)
    north, south = len(rings), len(rings) + 1
    V = np.concatenate([rings, [[0.0, 0.0, r], [0.0, 0.0, -r]]])
    j = np.arange(nphi)
    caps = [np.stack([np.full(nphi, north), j, (j + 1) % nphi], -1),
            np.stack([np.full(nphi, south), (nt - 2) * nphi + (j + 1) % nphi, (nt - 2) * nphi + j], -1)]
    # ring i at colatitude θ_i: (θ, φ) → (i, j) has ψ_θ × ψ_φ outward, so the grid's (a, b, c) order is outward
    F = np.concatenate([_grid_faces(nt - 1, nphi, False, True), *caps]) if nt > 2 else np.concatenate(caps)
    return V, F


def cube(half: float = 1.0, *, inward: bool = False) -> tuple[np.ndarray, np.ndarray]:
    """The cube [−h, h]³ as 8 vertices and 12 triangles, faces outward (or ``inward``: a closed room seen from
    inside).

    Notes: §2.1.3 (a closed triangle mesh, V − E + F = 2).

    Parameters
    ----------
    half : float
        h > 0, half the edge length.
    inward : bool
        Faces seen from inside (a closed room).

    Returns
    -------
    (V, F) : (8, 3) float array and (12, 3) int array.

    Examples
    --------
    >>> V, F = cube()
    >>> V.shape, F.shape  # 8 corners, 2 triangles on each of 6 sides
    ((8, 3), (12, 3))
    """
    h = v.positive_scalar(half, "half")
    V = h * np.array([[x, y, z] for x in (-1.0, 1.0) for y in (-1.0, 1.0) for z in (-1.0, 1.0)])
    quads = [(0, 1, 3, 2), (4, 6, 7, 5), (0, 4, 5, 1), (2, 3, 7, 6), (0, 2, 6, 4), (1, 5, 7, 3)]
    F = np.array([t for a, b, c, d in quads for t in ((a, b, c), (a, c, d))])
    normal = np.cross(V[F[:, 1]] - V[F[:, 0]], V[F[:, 2]] - V[F[:, 0]])
    outward = np.sum(normal * V[F].mean(axis=1), axis=1) > 0
    F = np.where((outward != inward)[:, None], F, F[:, ::-1])
    return V, F


_GOLDEN = (1 + 5**0.5) / 2
#: the vertices of each Platonic solid, before scaling to the circumradius
PLATONIC = {
    "tetrahedron": [[1, 1, 1], [1, -1, -1], [-1, 1, -1], [-1, -1, 1]],
    "cube": [[x, y, z] for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)],
    "octahedron": [[s * (i == k) for k in range(3)] for i in range(3) for s in (-1, 1)],
    "icosahedron": [list(np.roll([0, a, b * _GOLDEN], k)) for k in range(3) for a in (-1, 1) for b in (-1, 1)],
    "dodecahedron": [[x, y, z] for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)]
    + [list(np.roll([0, a / _GOLDEN, b * _GOLDEN], k)) for k in range(3) for a in (-1, 1) for b in (-1, 1)],
}


def platonic(name: str, radius: float = 1.0) -> tuple[np.ndarray, np.ndarray]:
    """A Platonic solid inscribed in the sphere of the given radius, as a closed triangle mesh with outward faces:
    the triangles of the convex hull of its vertices (the cube's squares and the dodecahedron's pentagons split
    into triangles: 12 and 36 faces). χ = V − E + F = 2.

    Notes: Definition 2.1.3 (closed triangle meshes of genus 0; the total angle defect is 4π, §1.6.1).

    Parameters
    ----------
    name : str
        One of :data:`PLATONIC` (tetrahedron, cube, octahedron, dodecahedron, icosahedron).
    radius : float
        The circumscribed sphere's radius.

    Returns
    -------
    (V, F) : float and int arrays; every vertex on the sphere, faces outward.

    Examples
    --------
    >>> V, F = platonic('icosahedron')
    >>> V.shape, F.shape, np.allclose(np.linalg.norm(V, axis=1), 1)
    ((12, 3), (20, 3), True)
    """
    from scipy.spatial import ConvexHull

    if name not in PLATONIC:
        raise ValueError(f"name: expected one of {', '.join(PLATONIC)}, got {name!r}")
    r = v.positive_scalar(radius, "radius")
    V = np.asarray(PLATONIC[name], dtype=np.float64)
    V = V / np.linalg.norm(V, axis=1, keepdims=True)
    # the hull of the unit solid, then scaled: Qhull's split of a square or a pentagon would depend on the scale
    F = ConvexHull(V).simplices.astype(np.int64)
    V = r * V
    normal = np.cross(V[F[:, 1]] - V[F[:, 0]], V[F[:, 2]] - V[F[:, 0]])
    outward = np.sum(normal * V[F].mean(axis=1), axis=1) > 0
    return V, np.where(outward[:, None], F, F[:, ::-1])


def torus(R: float = 2.0, r: float = 1.0, nu: int = 32, nv: int = 16) -> tuple[np.ndarray, np.ndarray]:
    """The closed torus ψ(u, v) = ((R + r cos v) cos u, (R + r cos v) sin u, r sin v), R > r > 0.

    Notes: Definition 2.1.3 sampling the torus of §1.4 (elliptic outside, hyperbolic inside).

    Parameters
    ----------
    R, r : float
        Centre-line and tube radii, R > r > 0.
    nu, nv : int
        Samples around the centre line and the tube.

    Returns
    -------
    (V, F) : (nu·nv, 3) float array and (2 nu nv, 3) int array, outward.

    Examples
    --------
    >>> V, F = torus(2.0, 1.0, 8, 4)
    >>> V.shape, F.shape  # 8 × 4 vertices, two triangles per quad
    ((32, 3), (64, 3))
    """
    R, r = v.positive_scalar(R, "R"), v.positive_scalar(r, "r")
    if not R > r:
        raise ValueError(f"R, r: expected R > r for a torus without self-intersection, got R = {R}, r = {r}")

    def psi(u, w):
        return np.stack([(R + r * np.cos(w)) * np.cos(u), (R + r * np.cos(w)) * np.sin(u), r * np.sin(w)], -1)

    return grid_mesh(psi, (0.0, 2 * np.pi), (0.0, 2 * np.pi), nu, nv, periodic_u=True, periodic_v=True)


def bumpy_torus(nu: int = 48, nv: int = 24, seed: int = 5) -> tuple[np.ndarray, np.ndarray]:
    """A closed genus-1 surface with no symmetry: a torus with four Gaussian bumps, squashed and sheared, sampled
    on a (u, v) grid jittered by up to 0.4 cells (seeded) so that no grid shift is a near-symmetry of the vertices.

    Notes: Definition 2.1.3; test data for registration (§2.2.1), where symmetric shapes and regular samplings
    give ICP spurious local minima.

    Parameters
    ----------
    nu, nv : int
        Samples around the centre line and the tube.
    seed : int
        The bumps' random placement.

    Returns
    -------
    (V, F) : (nu·nv, 3) float array and (2 nu nv, 3) int array.
    """
    nu, nv = _count(nu, "nu", 3), _count(nv, "nv", 3)
    jitter = np.random.default_rng(seed)
    bumps = ((0.5, 1.0, 0.5, 0.3), (0.3, 3.0, 2.0, 0.5), (0.4, 4.5, -1.0, 0.2), (-0.2, 2.0, 3.0, 0.6))

    def wrap(x):
        return np.angle(np.exp(1j * x))

    def psi(u, w):
        u = u + jitter.uniform(-0.4, 0.4, u.shape) * 2 * np.pi / nu
        w = w + jitter.uniform(-0.4, 0.4, w.shape) * 2 * np.pi / nv
        r = 0.6 + sum(a * np.exp(-(wrap(u - u0) ** 2 + wrap(w - w0) ** 2) / s2) for a, u0, w0, s2 in bumps)
        return np.stack([(2 + r * np.cos(w)) * np.cos(u) * 1.2 + 0.3 * np.sin(w),
                         (2 + r * np.cos(w)) * np.sin(u), 0.8 * r * np.sin(w)], -1)

    return grid_mesh(psi, (0, 2 * np.pi), (0, 2 * np.pi), nu, nv, periodic_u=True, periodic_v=True)
