"""Ray casting for the reference renderer: Möller–Trumbore ray–triangle intersection behind a bounding volume
hierarchy, vectorised over rays in float64 (§4.2.2's ``scene.intersect`` and the visibility V(x, x') of §4.1.3).

Conventions
-----------
* A ray is x + λ ω with λ ∈ (λ_min, λ_max); λ_min = ``EPSILON`` · (1 + ‖x‖), with x in the scene's units (moved
  and scaled to size 1: :class:`BVH`), keeps a ray leaving a surface from hitting it again (together with
  ``ignore``, the index of the triangle the ray leaves, which is never hit).
* Triangles are two-sided for visibility: a hit is a hit whichever way the triangle faces.
* The BVH splits at the median centroid along the widest axis, down to ``leaf_size`` triangles per leaf. Its
  traversal is a wavefront over (ray, node) pairs: every level tests all live pairs' slabs at once, a pair is
  dropped when its box starts beyond the ray's nearest hit so far, and the (ray, leaf) pairs test their leaf's
  triangles slot by slot. A scene no larger than one leaf is tested triangle by triangle against every ray.
* Arrays are coordinates-first inside (x, y and z rows of length R): one gather per coordinate, and the arithmetic
  on whole rows.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import NamedTuple

import numpy as np

from .. import _validate as v
from .._linalg import bounding_box

__all__ = ["BVH", "Hit", "build_bvh", "intersect", "occluded", "EPSILON", "ONE_LEAF"]

#: Scenes with at most this many triangles get a one-leaf BVH by default: testing every triangle against every
#: ray (the triangle's data shared by the whole wavefront) beats descending boxes that nearly every ray of an
#: enclosed scene enters — the Cornell box (36 triangles) path-traces at 0.081 Msamples/s with one leaf, 0.020 with
#: leaves of 4; a 2208-triangle sphere at 0.096 with leaves of 4, 0.062 with leaves of 64.
ONE_LEAF = 64

#: Relative ray offset: λ_min = EPSILON (1 + ‖x‖) in the scene's units (float64 rounding of the hit point is
#: ~1e-16 ‖x‖).
EPSILON = 1e-9


@dataclass(frozen=True)
class BVH:
    """Flat BVH: node boxes ``lo``/``hi`` (3, K); inner nodes have ``left``/``right`` children and ``count`` 0;
    leaves hold ``count`` triangles ``order[start:start + count]``. Triangles as p0 and edges e1, e2 (3, T).
    Everything is stored moved and scaled to the scene's size 1 (world = ``centre`` + ``size`` · stored), so that
    the intersection tests neither under- nor overflow for scenes from 1e-300 to 1e300; rays are mapped the same
    way and distances scaled back."""

    lo: np.ndarray
    hi: np.ndarray
    left: np.ndarray
    right: np.ndarray
    start: np.ndarray
    count: np.ndarray
    order: np.ndarray
    p0: np.ndarray
    e1: np.ndarray
    e2: np.ndarray
    centre: np.ndarray = field(default_factory=lambda: np.zeros(3))
    size: float = 1.0


class Hit(NamedTuple):
    """The nearest hit of each ray: distance λ (inf for a miss) and triangle index (−1 for a miss)."""

    t: np.ndarray
    triangle: np.ndarray

    @property
    def valid(self) -> np.ndarray:
        return self.triangle >= 0


def build_bvh(triangles, leaf_size: int | None = None) -> BVH:
    """The BVH of triangles (T, 3, 3): median splits along the widest centroid axis, down to ``leaf_size``
    triangles per leaf (default: one leaf for T ≤ :data:`ONE_LEAF`, else 4).

    Notes: §4.2.2 (scene.intersect needs the nearest surface along a ray; a hierarchy makes it O(log T)).

    Parameters
    ----------
    triangles : (T, 3, 3) array
        Corner positions of each triangle.
    leaf_size : int or None
        Triangles per leaf (default as above).

    Returns
    -------
    BVH
        The hierarchy (flat node arrays and the triangles in leaf order).

    Examples
    --------
    >>> V = np.array([[0.0, 0, 0], [1, 0, 0], [0, 1, 0]])  # one triangle in the plane z = 0
    >>> bvh = build_bvh(V[None])
    >>> bvh.lo.shape, bvh.count.tolist()  # one node, a leaf holding the one triangle
    ((3, 1), [1])
    """
    tri = v.finite_array(triangles, "triangles")
    if tri.ndim != 3 or tri.shape[1:] != (3, 3) or len(tri) == 0:
        raise ValueError(f"triangles: expected a (T, 3, 3) array with T ≥ 1, got shape {tri.shape}")
    if leaf_size is None:
        leaf_size = len(tri) if len(tri) <= ONE_LEAF else 4
    if isinstance(leaf_size, bool) or not isinstance(leaf_size, (int, np.integer)) or leaf_size < 1:
        raise ValueError(f"leaf_size: expected a positive integer, got {leaf_size!r}")
    centre, size = bounding_box(tri.reshape(-1, 3))
    tri = (tri - centre) / size
    t_lo, t_hi, centroid = tri.min(axis=1), tri.max(axis=1), tri.mean(axis=1)
    order = np.arange(len(tri))
    lo, hi, left, right, start, count = [], [], [], [], [], []

    def node(first: int, last: int) -> int:
        k = len(lo)
        idx = order[first:last]
        lo.append(t_lo[idx].min(axis=0)), hi.append(t_hi[idx].max(axis=0))
        left.append(-1), right.append(-1), start.append(first), count.append(last - first)
        if last - first > leaf_size:
            c = centroid[idx]
            axis = int(np.argmax(c.max(axis=0) - c.min(axis=0)))
            half = (last - first) // 2
            order[first:last] = idx[np.argpartition(c[:, axis], half)]
            count[k] = 0
            left[k] = node(first, first + half)
            right[k] = node(first + half, last)
        return k

    import sys

    depth = sys.getrecursionlimit()
    sys.setrecursionlimit(max(depth, 10_000))
    try:
        node(0, len(tri))
    finally:
        sys.setrecursionlimit(depth)
    def rows(a):  # coordinates-first
        return np.ascontiguousarray(np.asarray(a).T)

    return BVH(rows(lo), rows(hi), np.array(left), np.array(right), np.array(start), np.array(count), order,
               rows(tri[:, 0]), rows(tri[:, 1] - tri[:, 0]), rows(tri[:, 2] - tri[:, 0]), centre, size)


def _rays(origins, directions, t_max, ignore):
    o = v.vectors(origins, "origins", 3)
    d = v.unit_vectors(directions, "directions", 3, atol=1e-6)
    if o.ndim != 2 or d.shape != o.shape:
        raise ValueError(f"origins, directions: expected two (R, 3) arrays, got {o.shape} and {d.shape}")
    t_max = np.broadcast_to(v.as_array(t_max, "t_max"), o.shape[:1]).astype(np.float64)
    if np.any(np.isnan(t_max)) or np.any(t_max <= 0):
        raise ValueError("t_max: expected positive ray lengths (inf allowed)")
    ignore = np.broadcast_to(np.asarray(-1 if ignore is None else ignore, dtype=np.int64), o.shape[:1])
    return o, d, t_max, ignore


def _cross(a, b):
    """a × b for vectors given as (x, y, z) rows."""
    return a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]


def _dot(a, b):
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


def _triangle_distance(bvh: BVH, o, d, tri, t_min):
    """Möller–Trumbore: P = ω × e₂, det = e₁·P, s = x − p₀, Q = s × e₁, b₁ = s·P/det, b₂ = ω·Q/det, λ = e₂·Q/det —
    the λ of each (ray, triangle) pair's hit, inf where it misses (b₁, b₂ ≥ 0, b₁ + b₂ ≤ 1) or λ ≤ t_min.
    ``o``, ``d``: (3, P); ``tri``: (P,) indices, or one index that every pair shares."""
    e1, e2, p0 = bvh.e1[:, tri], bvh.e2[:, tri], bvh.p0[:, tri]
    P = _cross(d, e2)
    det = _dot(e1, P)
    ok = np.abs(det) > 1e-300
    inv = np.where(ok, 1 / np.where(ok, det, 1.0), 0.0)
    s = (o[0] - p0[0], o[1] - p0[1], o[2] - p0[2])
    b1 = _dot(s, P) * inv
    Q = _cross(s, e1)
    b2 = _dot(d, Q) * inv
    t = _dot(e2, Q) * inv
    hit = ok & (b1 >= 0) & (b2 >= 0) & (b1 + b2 <= 1) & (t > t_min)
    return np.where(hit, t, np.inf)


def _slabs(bvh: BVH, o, inv_d, node):
    """Entry and exit distances of each ray's box: the slab test, NaN-safe (0 · ∞ where a ray lies in a slab's
    plane is ignored, as fmin/fmax ignore NaN). ``o``, ``inv_d``: (3, P)."""
    a = (bvh.lo[:, node] - o) * inv_d
    b = (bvh.hi[:, node] - o) * inv_d
    return np.fmax.reduce(np.fmin(a, b), axis=0), np.fmin.reduce(np.fmax(a, b), axis=0)


def _leaf_hits(bvh: BVH, o, d, ray, leaf, t_min, ignore, best, tri_best):
    """Test each (ray, leaf) pair's triangles, slot k of every leaf at once (a leaf with fewer triangles repeats
    its last), and lower ``best``/``tri_best`` in place where a hit is nearer."""
    O, D, near = o[:, ray], d[:, ray], t_min[ray]
    first, last = bvh.start[leaf], bvh.start[leaf] + bvh.count[leaf] - 1
    shared = leaf.min() == leaf.max()  # every pair in one leaf: its triangles are shared by all pairs
    for k in range(bvh.count[leaf].max()):
        tri = bvh.order[first[0] + k] if shared else bvh.order[np.minimum(first + k, last)]
        t = _triangle_distance(bvh, O, D, tri, near)
        t[tri == ignore[ray]] = np.inf
        closer = t < best[ray]
        r, t = ray[closer], t[closer]
        np.minimum.at(best, r, t)  # a ray may sit in several leaves of one level
        winner = t == best[r]
        tri_best[r[winner]] = tri if shared else tri[closer][winner]


def _traverse(bvh: BVH, o, d, t_max, ignore, any_hit: bool):
    o, t_max = (o - bvh.centre) / bvh.size, t_max / bvh.size  # into the BVH's units (directions unchanged)
    o, d = np.ascontiguousarray(o.T), np.ascontiguousarray(d.T)
    R = o.shape[1]
    best = t_max.copy()
    tri_best = np.full(R, -1, dtype=np.int64)
    t_min = EPSILON * (1 + np.sqrt(_dot(o, o)))
    with np.errstate(divide="ignore", invalid="ignore"):
        inv_d = 1 / d
    ray, node = np.arange(R), np.zeros(R, dtype=np.int64)
    while ray.size:
        with np.errstate(invalid="ignore"):
            near, far = _slabs(bvh, o[:, ray], inv_d[:, ray], node)
        live = (near <= far) & (far > t_min[ray]) & (near < best[ray])
        ray, node = ray[live], node[live]
        leaf = bvh.count[node] > 0
        if np.any(leaf):
            _leaf_hits(bvh, o, d, ray[leaf], node[leaf], t_min, ignore, best, tri_best)
        inner = ~leaf
        ray, node = ray[inner], node[inner]
        if any_hit:
            keep = tri_best[ray] < 0
            ray, node = ray[keep], node[keep]
        ray = np.concatenate([ray, ray])
        node = np.concatenate([bvh.left[node], bvh.right[node]])
    return Hit(np.where(tri_best >= 0, best * bvh.size, np.inf), tri_best)


def intersect(bvh: BVH, origins, directions, t_max=np.inf, ignore=None) -> Hit:
    """The nearest hit along each ray x + λ ω, λ ∈ (λ_min, t_max), skipping triangle ``ignore`` (per ray).

    Notes: §4.2.2 (``scene.intersect(x, ω)``: the point r(x, ω) of §4.2). Directions must be unit vectors, so
    λ is the distance.

    Parameters
    ----------
    bvh : BVH
        From :func:`build_bvh`.
    origins, directions : (R, 3) arrays
        Ray origins and unit directions.
    t_max : float or (R,) array
        The farthest distance considered.
    ignore : None or (R,) int array
        A triangle to skip per ray (the one a ray leaves), −1 for none.

    Returns
    -------
    Hit
        ``t`` (R,) distances (inf for a miss) and ``triangle`` (R,) indices (−1 for a miss).

    Examples
    --------
    >>> V = np.array([[0.0, 0, 0], [1, 0, 0], [0, 1, 0]])  # one triangle in the plane z = 0
    >>> bvh = build_bvh(V[None])
    >>> hit = intersect(bvh, [[0.25, 0.25, 1.0]], [[0.0, 0, -1]])  # straight down onto it
    >>> hit.t.tolist(), hit.triangle.tolist()
    ([1.0], [0])
    """
    o, d, t_max, ignore = _rays(origins, directions, t_max, ignore)
    return _traverse(bvh, o, d, t_max, ignore, any_hit=False)


def occluded(bvh: BVH, origins, directions, t_max=np.inf, ignore=None) -> np.ndarray:
    """Whether anything lies along each ray before ``t_max`` (shadow rays: V(x, x') = 1 − occluded).

    Notes: §4.1.3 (the visibility term V of the geometry term G), §4.2.2 (shadow rays). For a shadow ray to a point x' on an emitter,
    pass t_max = (1 − 1e-7)‖x' − x‖ so the emitter itself does not occlude.

    Parameters
    ----------
    bvh : BVH
        From :func:`build_bvh`.
    origins, directions : (R, 3) arrays
        Ray origins and unit directions.
    t_max : float or (R,) array
        The segment's length.
    ignore : None or (R,) int array
        A triangle to skip per ray, −1 for none.

    Returns
    -------
    (R,) bool array
        True where something lies on the ray before t_max.

    Examples
    --------
    >>> V = np.array([[0.0, 0, 0], [1, 0, 0], [0, 1, 0]])  # one triangle in the plane z = 0
    >>> bvh = build_bvh(V[None])
    >>> # the triangle blocks a ray from above; a ray beside it passes
    >>> occluded(bvh, [[0.25, 0.25, 1.0], [2.0, 2, 1]], [[0.0, 0, -1], [0.0, 0, -1]]).tolist()
    [True, False]
    """
    o, d, t_max, ignore = _rays(origins, directions, t_max, ignore)
    return _traverse(bvh, o, d, t_max, ignore, any_hit=True).valid
