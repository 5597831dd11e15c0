"""Ray casting for the reference renderer: Möller–Trumbore ray–triangle intersection behind a bounding volume
hierarchy, vectorised over rays in float64 (§4.2.2's ``scene.intersect`` and the visibility V(x, x') of §4.1.3).

Conventions
-----------
* A ray is x + λ ω with λ ∈ (λ_min, λ_max); λ_min = ``EPSILON`` · (1 + ‖x‖) keeps a ray leaving a surface from
  hitting it again (together with ``ignore``, the index of the triangle the ray leaves, which is never hit).
* Triangles are two-sided for visibility: a hit is a hit whichever way the triangle faces.
* The BVH splits at the median centroid along the widest axis, down to ``leaf_size`` triangles per leaf. Its
  traversal is a wavefront over (ray, node) pairs: every level tests all live pairs' slabs at once, leaves expand
  into (ray, triangle) pairs, and a pair is dropped when its box starts beyond the ray's nearest hit so far.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import NamedTuple

import numpy as np

from .. import _validate as v
from .._linalg import cross

__all__ = ["BVH", "Hit", "build_bvh", "intersect", "occluded", "EPSILON"]

#: Relative ray offset: λ_min = EPSILON (1 + ‖x‖) (float64 rounding of the hit point is ~1e-16 ‖x‖).
EPSILON = 1e-9


@dataclass(frozen=True)
class BVH:
    """Flat BVH: node boxes ``lo``/``hi`` (K, 3); inner nodes have ``left``/``right`` children and ``count`` 0;
    leaves hold ``count`` triangles ``order[start:start + count]``. Triangles as p0 and edges e1, e2 (T, 3)."""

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


class Hit(NamedTuple):
    """The nearest hit of each ray: distance λ (inf for a miss) and triangle index (−1 for a miss)."""

    t: np.ndarray
    triangle: np.ndarray

    @property
    def valid(self) -> np.ndarray:
        return self.triangle >= 0


def build_bvh(triangles, leaf_size: int = 4) -> BVH:
    """The BVH of triangles (T, 3, 3): median splits along the widest centroid axis.

    Notes: §4.2.2 (scene.intersect needs the nearest surface along a ray; a hierarchy makes it O(log T)).
    """
    tri = v.finite_array(triangles, "triangles")
    if tri.ndim != 3 or tri.shape[1:] != (3, 3) or len(tri) == 0:
        raise ValueError(f"triangles: expected a (T, 3, 3) array with T ≥ 1, got shape {tri.shape}")
    if isinstance(leaf_size, bool) or not isinstance(leaf_size, (int, np.integer)) or leaf_size < 1:
        raise ValueError(f"leaf_size: expected a positive integer, got {leaf_size!r}")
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
    return BVH(np.array(lo), np.array(hi), np.array(left), np.array(right), np.array(start), np.array(count),
               order, tri[:, 0].copy(), tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])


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


def _triangle_distance(bvh: BVH, o, d, tri, t_min):
    """Möller–Trumbore: the λ of each (ray, triangle) pair's hit, inf where it misses or lies outside λ > t_min."""
    e1, e2 = bvh.e1[tri], bvh.e2[tri]
    p = cross(d, e2)
    det = np.einsum("ij,ij->i", e1, p)
    ok = np.abs(det) > 1e-300
    inv = np.where(ok, 1 / np.where(ok, det, 1.0), 0.0)
    s = o - bvh.p0[tri]
    b1 = np.einsum("ij,ij->i", s, p) * inv
    q = cross(s, e1)
    b2 = np.einsum("ij,ij->i", d, q) * inv
    t = np.einsum("ij,ij->i", e2, q) * inv
    hit = ok & (b1 >= 0) & (b2 >= 0) & (b1 + b2 <= 1) & (t > t_min)
    return np.where(hit, t, np.inf)


def _slabs(bvh: BVH, o, inv_d, node):
    """Entry and exit distances of each ray's box: the slab test, NaN-safe (0 · ∞ where a ray lies in a slab's
    plane is ignored, as fmin/fmax ignore NaN)."""
    a = (bvh.lo[node] - o) * inv_d
    b = (bvh.hi[node] - o) * inv_d
    lo, hi = np.fmin(a, b), np.fmax(a, b)
    near = np.fmax(np.fmax(lo[:, 0], lo[:, 1]), lo[:, 2])
    far = np.fmin(np.fmin(hi[:, 0], hi[:, 1]), hi[:, 2])
    return near, far


def _traverse(bvh: BVH, o, d, t_max, ignore, any_hit: bool):
    R = len(o)
    best = t_max.copy()
    tri_best = np.full(R, -1, dtype=np.int64)
    t_min = EPSILON * (1 + np.linalg.norm(o, axis=1))
    with np.errstate(divide="ignore", invalid="ignore"):
        inv_d = 1 / d
    ray, node = np.arange(R), np.zeros(R, dtype=np.int64)
    while ray.size:
        with np.errstate(invalid="ignore"):
            near, far = _slabs(bvh, o[ray], inv_d[ray], node)
        live = (near <= far) & (far > t_min[ray]) & (near < best[ray])
        ray, node = ray[live], node[live]
        leaf = bvh.count[node] > 0
        if np.any(leaf):
            lr, ln = ray[leaf], node[leaf]
            n = bvh.count[ln]
            pair_ray = np.repeat(lr, n)
            offset = np.arange(len(pair_ray)) - np.repeat(np.cumsum(n) - n, n)
            tri = bvh.order[np.repeat(bvh.start[ln], n) + offset]
            t = _triangle_distance(bvh, o[pair_ray], d[pair_ray], tri, t_min[pair_ray])
            t[tri == ignore[pair_ray]] = np.inf
            closer = t < best[pair_ray]
            pair_ray, tri, t = pair_ray[closer], tri[closer], t[closer]
            np.minimum.at(best, pair_ray, t)
            winner = t == best[pair_ray]
            tri_best[pair_ray[winner]] = tri[winner]
        inner = ~leaf
        ray, node = ray[inner], node[inner]
        if any_hit:
            keep = tri_best[ray] < 0
            ray, node = ray[keep], node[keep]
        ray = np.concatenate([ray, ray])
        node = np.concatenate([bvh.left[node], bvh.right[node]])
    return Hit(np.where(tri_best >= 0, best, np.inf), tri_best)


def intersect(bvh: BVH, origins, directions, t_max=np.inf, ignore=None) -> Hit:
    """The nearest hit along each ray x + λ ω, λ ∈ (λ_min, t_max), skipping triangle ``ignore`` (per ray).

    Notes: §4.2.2 (``scene.intersect(x, ω)``: the point r(x, ω) of §4.2). Directions must be unit vectors, so
    λ is the distance.
    """
    o, d, t_max, ignore = _rays(origins, directions, t_max, ignore)
    return _traverse(bvh, o, d, t_max, ignore, any_hit=False)


def occluded(bvh: BVH, origins, directions, t_max=np.inf, ignore=None) -> np.ndarray:
    """Whether anything lies along each ray before ``t_max`` (shadow rays: V(x, x') = 1 − occluded).

    Notes: §4.1.3 (the visibility term V of the geometry term G), §4.2.2 (shadow rays). For a shadow ray to a point x' on an emitter,
    pass t_max = (1 − 1e-7)‖x' − x‖ so the emitter itself does not occlude.
    """
    o, d, t_max, ignore = _rays(origins, directions, t_max, ignore)
    return _traverse(bvh, o, d, t_max, ignore, any_hit=True).valid
