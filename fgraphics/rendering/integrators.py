"""The numpy reference renderer: the rendering equation's estimators over a :class:`~.scene.Scene` (§4.1.3,
§4.2, §4.2.2). Every integrator returns the mean image and the per-pixel variance of that mean.

The estimators
--------------
All are one loop over path vertices (a wavefront: every live path advances one bounce per pass):

* ``path`` — path tracing (§4.2.2: recursive ray tracing with N = 1), ``max_depth`` vertices counted as Mitsuba
  does (1: emitters seen directly; 2: direct illumination; k + 1: k bounces). ``strategy`` picks how the light
  arriving at each vertex is estimated: ``"bsdf"`` (the notes' plain path tracing: scatter rays only),
  ``"emitter"`` (the notes' *accurate direct lighting*: a shadow ray to a sampled emitter point, and scatter rays
  that hit an emitter do not count it again), ``"mis"`` (both, weighted by the power heuristic: Mitsuba's
  ``path``). Russian roulette from ``rr_depth`` (Mitsuba's rule: survive with q = min(max β, 0.95), β ← β/q).
* ``direct`` — direct illumination (Def 4.2.1): ``path`` with ``max_depth = 2``.
* ``recursive`` — the notes' recursive ray tracing: N scatter rays at every vertex, depth M (``max_depth`` =
  M + 1), each ray weighted 1/N, with or without accurate direct lighting (``strategy`` ``"bsdf"``, the default,
  or ``"emitter"``; ``"mis"`` is refused). N^M rays per camera sample.
* ``ao`` — ambient occlusion (Def 4.2.3) at the first hit, cosine-sampled: A = mean of V. Pixels that see no
  surface are 1 (the open sky), as Mitsuba's ``direct`` renders them under a unit environment.

Each sample's contribution is L_e + f_r L cos θ_i / p at every vertex, with the cosine taken at the vertex that
scatters (the notes' pseudocode takes it at the next hit, E4.2-4), and emitters reflect as well as emit (the
notes stop at an emissive object, E4.2-5). Shadow rays weigh the emitter's radiance by f_r G / p_A (the notes'
direct-lighting loop adds L_e alone, E4.2-6).

Conventions: RGB radiance, float64; film sampling with a box filter (one pixel per sample, as Mitsuba with
``rfilter: box``); emitter sampling picks an emissive triangle in proportion to its area (and the environment, if
any, with probability ½), then a uniform point on it (or a uniform direction on the sphere).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import NamedTuple

import numpy as np

from .. import _validate as v
from . import raycast, sampling
from .scene import MATERIALS, Scene, camera_rays
from .validation import SRGB_TO_XYZ

__all__ = ["Image", "INTEGRATORS", "STRATEGIES", "render", "geometry_term", "irradiance_area_form", "Renderer"]

INTEGRATORS = ("ao", "direct", "path", "recursive")
STRATEGIES = ("bsdf", "emitter", "mis")
_DIFFUSE, _MIRROR, _LOBE = (MATERIALS.index(k) for k in ("diffuse", "mirror", "lobe"))
#: A shadow ray to a point at distance r stops at (1 − SHADOW_END) r, so the emitter does not occlude itself.
SHADOW_END = 1e-7


class Image(NamedTuple):
    """The mean radiance (H, W, 3), the variance of that mean per pixel (s²/spp; inf when spp = 1), and spp."""

    mean: np.ndarray
    variance: np.ndarray
    spp: int


def geometry_term(x, n_x, y, n_y, visible=1.0) -> np.ndarray:
    """G(x, x') = V(x, x') cos θ_i cos θ_s / ‖x − x'‖², with cos θ_i = n̂_x·ω, cos θ_s = −n̂_x'·ω, ω = (x' − x)/‖·‖,
    each clamped at 0 (surfaces facing away exchange no light).

    Notes: §4.1.3 (the area form of the reflection integral: L_r = ∫ f_r L G dA). ``ValueError`` where x = x'.

    Parameters
    ----------
    x, n_x : (..., 3) arrays
        Receiving points and their unit normals.
    y, n_y : (..., 3) arrays
        Emitting points and their unit normals.
    visible : float or (...) array
        V(x, x') ∈ {0, 1}.

    Returns
    -------
    (...) array
        G per unit area, in units of 1/length².

    Examples
    --------
    >>> # two points 2 apart facing each other: G = cos θ cos θ' / r² = 1/4
    >>> float(geometry_term([0.0, 0, 0], [0.0, 0, 1], [0.0, 0, 2], [0.0, 0, -1]))
    0.25
    """
    x, y = v.vectors(x, "x", 3), v.vectors(y, "y", 3)
    n_x, n_y = v.unit_vectors(n_x, "n_x", 3, atol=1e-6), v.unit_vectors(n_y, "n_y", 3, atol=1e-6)
    V = v.finite_array(visible, "visible")
    d = y - x
    r2 = np.sum(d * d, -1)
    v.nonzero_where(r2 > 0, "x, y: the two points coincide (G is singular)")
    w = d / np.sqrt(r2)[..., None]
    cos_i = np.maximum(np.sum(n_x * w, -1), 0.0)
    cos_s = np.maximum(-np.sum(n_y * w, -1), 0.0)
    return V * cos_i * cos_s / r2


def irradiance_area_form(radiance, corner, e1, e2, x, n) -> float:
    """H(x) = ∫_A L_e G(x, x') dA' over the parallelogram {corner + a e1 + b e2}, a one-sided Lambertian emitter
    of radiance L_e facing along e1 × e2, unoccluded: adaptive quadrature (scipy ``dblquad``) of the area form.

    Notes: §4.1.3 (dω_i = cos θ_s dA / ‖x − x'‖²: L_r = ∫ f_r L_f G dA; with f_r = ρ/π, L_r = ρ H/π). Equal to
    the solid-angle form's closed form (Lambert's polygon formula, :func:`.radiometry.polygon_irradiance`).

    Parameters
    ----------
    radiance : float
        L_e.
    corner : (3,) array
        One corner of the emitter.
    e1, e2 : (3,) arrays
        Its edges.
    x : (3,) array
        The receiving point.
    n : (3,) array
        Its unit normal.

    Returns
    -------
    float
        H(x).
    """
    from scipy import integrate

    L = v.finite_scalar(radiance, "radiance")
    c, a, b = (v.vectors(p, name, 3) for p, name in ((corner, "corner"), (e1, "e1"), (e2, "e2")))
    x = v.vectors(x, "x", 3)
    n = v.unit_vectors(n, "n", 3, atol=1e-9)
    normal = np.cross(a, b)
    area = float(np.linalg.norm(normal))
    v.nonzero_where(np.asarray(area > 0), "e1, e2: a degenerate parallelogram")
    normal = normal / area
    v.nonzero_where(np.asarray(abs(float((x - c) @ normal)) > 0), "x: the point lies in the emitter's plane")

    def integrand(beta, alpha):
        y = c + alpha * a + beta * b
        return float(geometry_term(x, n, y, normal))

    value, _ = integrate.dblquad(integrand, 0.0, 1.0, 0.0, 1.0, epsabs=1e-13, epsrel=1e-11)
    return L * area * value


def _power(a, b):
    """The power heuristic a² / (a² + b²) (0 where both are 0)."""
    a2, b2 = a * a, b * b
    return np.where(a2 + b2 > 0, a2 / np.maximum(a2 + b2, 1e-300), 0.0)


def _to_world(local, n):
    return np.einsum("...i,...ij->...j", local, sampling.frame(n))


def _dot(a, b):
    return np.einsum("ij,ij->i", a, b)


@dataclass
class Renderer:
    """A scene with its BVH and its emitter distribution; :meth:`radiance` estimates L along camera rays."""

    scene: Scene
    leaf_size: int | None = None  # raycast.build_bvh's default: one leaf for small scenes, else 4

    def __post_init__(self):
        s = self.scene
        self.bvh = raycast.build_bvh(s.triangles, self.leaf_size)
        self.emitters = s.emitters
        self.emitter_area = float(s.areas[self.emitters].sum())
        self.emitter_cdf = np.cumsum(s.areas[self.emitters]) / max(self.emitter_area, 1e-300)
        has_area, has_env = len(self.emitters) > 0, s.has_environment
        self.p_area = 0.5 if has_area and has_env else float(has_area)
        self.p_env = 1.0 - self.p_area if has_env else 0.0

    # -------------------------------------------------------------------------------------------- materials

    def _material(self, tri):
        s = self.scene
        return s.kind[s.shape[tri]], s.reflectance[s.shape[tri]], s.exponent[s.shape[tri]]

    def bsdf(self, tri, n, wi, wo) -> np.ndarray:
        """f_r(x, ω_i, ω_r) (P, 3) for world directions (both away from the surface; 0 for the mirror's delta)."""
        kind, rho, exponent = self._material(tri)
        cos_i, cos_o = _dot(n, wi), _dot(n, wo)
        up = (cos_i > 0) & (cos_o > 0)
        f = np.where((kind == _DIFFUSE)[:, None], rho / np.pi, 0.0)
        lobe = kind == _LOBE
        if np.any(lobe):
            mirror_o = 2 * cos_o[:, None] * n - wo
            c = np.maximum(_dot(wi, mirror_o), 0.0)
            f = np.where(lobe[:, None], rho * (c ** exponent)[:, None], f)
        return np.where(up[:, None], f, 0.0)

    def bsdf_pdf(self, tri, n, wi, wo) -> np.ndarray:
        """The solid-angle density with which :meth:`sample_bsdf` draws ω_i (0 for the mirror's delta)."""
        kind, _, exponent = self._material(tri)
        cos_i, cos_o = _dot(n, wi), _dot(n, wo)
        pdf = np.where(kind == _DIFFUSE, np.maximum(cos_i, 0.0) / np.pi, 0.0)
        lobe = kind == _LOBE
        if np.any(lobe):
            c = np.maximum(_dot(wi, 2 * cos_o[:, None] * n - wo), 0.0)
            pdf = np.where(lobe, (exponent + 1) / (2 * np.pi) * c ** exponent, pdf)
        return np.where(cos_o > 0, pdf, 0.0)

    def sample_bsdf(self, tri, n, wo, u):
        """ω_i, the weight f_r cos θ_i / p (P, 3), p, and whether the sample is a delta (mirror) event: cosine
        sampling for diffuse, the lobe around R(ω_r) for the notes' lobe (weight 2πρ cos θ_i/(n + 1)), R(ω_r)."""
        kind, rho, exponent = self._material(tri)
        cos_o = _dot(n, wo)
        wi = _to_world(sampling.sample_cosine_hemisphere(u), n)
        weight = np.where((kind == _DIFFUSE)[:, None], rho, 0.0)
        mirror_o = 2 * cos_o[:, None] * n - wo
        mirror = kind == _MIRROR
        wi[mirror] = mirror_o[mirror]
        weight[mirror] = rho[mirror]
        for n_lobe in np.unique(exponent[kind == _LOBE]):
            k = (kind == _LOBE) & (exponent == n_lobe)
            axis = mirror_o[k] / np.linalg.norm(mirror_o[k], axis=1, keepdims=True)
            wi[k] = sampling.sample_lobe(u[k], axis, n_lobe)
            cos_i = np.maximum(_dot(n[k], wi[k]), 0.0)
            weight[k] = 2 * np.pi * rho[k] * (cos_i / (n_lobe + 1))[:, None]
        weight[cos_o <= 0] = 0.0
        return wi, weight, self.bsdf_pdf(tri, n, wi, wo), mirror

    # --------------------------------------------------------------------------------------------- emitters

    def _emitted(self, tri, wo) -> np.ndarray:
        """L_e of the hit triangles towards ω_r (front side only)."""
        s = self.scene
        front = _dot(s.normals[tri], wo) > 0
        return np.where(front[:, None], s.emission[s.shape[tri]], 0.0)

    def emitter_pdf(self, x, wi, hit: raycast.Hit) -> np.ndarray:
        """The solid-angle density with which :meth:`sample_emitter` picks the direction ω_i from x that led to
        ``hit``: p_area r²/(A cos θ_s) on an emissive triangle's front, p_env/(4π) for an escaped ray."""
        s = self.scene
        pdf = np.where(hit.valid, 0.0, self.p_env / (4 * np.pi))
        h = np.flatnonzero(hit.valid)
        tri = hit.triangle[h]
        emissive = np.any(s.emission[s.shape[tri]] > 0, axis=1)
        cos_s = -_dot(s.normals[tri], wi[h])
        ok = emissive & (cos_s > 0)
        r2 = hit.t[h] ** 2
        pdf[h] = np.where(ok, self.p_area * r2 / (self.emitter_area * np.where(ok, cos_s, 1.0)), 0.0)
        return pdf

    def sample_emitter(self, x, tri_x, rng):
        """A direction ω_i from each x towards a sampled emitter, its density p (solid angle), the radiance L_e
        arriving along it if unoccluded (P, 3), and the visibility V (shadow rays)."""
        s = self.scene
        P = len(x)
        wi = np.zeros((P, 3))
        pdf = np.zeros(P)
        Le = np.zeros((P, 3))
        t_max = np.full(P, np.inf)
        area = rng.uniform(size=P) < self.p_area
        a = np.flatnonzero(area)
        if a.size:
            k = self.emitters[np.minimum(np.searchsorted(self.emitter_cdf, rng.uniform(size=a.size)),
                                         len(self.emitters) - 1)]
            t = s.triangles[k]
            y = sampling.sample_uniform_triangle(rng.uniform(size=(a.size, 2)), t[:, 0], t[:, 1], t[:, 2])
            d = y - x[a]
            r = np.linalg.norm(d, axis=1)
            r = np.where(r > 0, r, 1e-300)
            w = d / r[:, None]
            cos_s = -_dot(s.normals[k], w)
            ok = cos_s > 0
            wi[a] = w
            pdf[a] = np.where(ok, self.p_area * r**2 / (self.emitter_area * np.where(ok, cos_s, 1.0)), 0.0)
            Le[a] = np.where(ok[:, None], s.emission[s.shape[k]], 0.0)
            t_max[a] = r * (1 - SHADOW_END)
        e = np.flatnonzero(~area)
        if e.size and self.p_env > 0:
            wi[e] = sampling.sample_uniform_sphere(rng.uniform(size=(e.size, 2)))
            pdf[e] = self.p_env / (4 * np.pi)
            Le[e] = s.environment
        live = pdf > 0
        visible = np.zeros(P, dtype=bool)
        if np.any(live):
            visible[live] = ~raycast.occluded(self.bvh, x[live], wi[live], t_max[live], tri_x[live])
        return wi, pdf, Le, visible

    # ------------------------------------------------------------------------------------------ estimators

    def _surface(self, o, d, hit):
        """Hit points, triangles and the shading normal facing the incoming ray (two-sided) or the face normal
        with a front-side mask (one-sided)."""
        s = self.scene
        tri = hit.triangle
        x = o + hit.t[:, None] * d
        n = s.normals[tri]
        facing = -_dot(n, d) > 0
        two = s.two_sided[s.shape[tri]]
        n = np.where((two & ~facing)[:, None], -n, n)
        return x, tri, n, facing | two

    def radiance(self, o, d, t_max, rng, *, max_depth: int, strategy: str = "mis", branching: int = 1,
                 rr_depth: int | None = None) -> np.ndarray:
        """The estimate of L along each ray (R, 3): one path (or a tree of ``branching`` rays per vertex)."""
        s = self.scene
        R = len(o)
        L = np.zeros((R, 3))
        sample = np.arange(R)
        beta = np.ones((R, 3))
        prev_x = np.zeros((R, 3))
        prev_pdf = np.zeros(R)
        prev_delta = np.ones(R, dtype=bool)
        ignore = np.full(R, -1)
        nee = strategy in ("emitter", "mis") and (len(self.emitters) > 0 or s.has_environment)
        for depth in range(max_depth):
            hit = raycast.intersect(self.bvh, o, d, t_max, ignore)
            Le = np.where(hit.valid[:, None], 0.0, s.environment)
            hv = np.flatnonzero(hit.valid)
            Le[hv] = self._emitted(hit.triangle[hv], -d[hv])
            if depth == 0 or strategy == "bsdf":
                w = np.ones(len(o))
            elif strategy == "emitter":
                w = prev_delta.astype(np.float64)
            else:
                w = np.where(prev_delta, 1.0, _power(prev_pdf, self.emitter_pdf(prev_x, d, hit)))
            np.add.at(L, sample, beta * (w[:, None] * Le))
            if depth + 1 >= max_depth:
                break
            x, tri, n, front = self._surface(o[hv], d[hv], raycast.Hit(hit.t[hv], hit.triangle[hv]))
            keep = front
            sample, beta, x, tri, n, wo = sample[hv][keep], beta[hv][keep], x[keep], tri[keep], n[keep], -d[hv][keep]
            if not len(sample):
                break
            delta = self._material(tri)[0] == _MIRROR
            if nee:
                wl, pl, Ll, vis = self.sample_emitter(x, tri, rng)
                ok = vis & ~delta & (pl > 0)
                if np.any(ok):
                    f = self.bsdf(tri[ok], n[ok], wl[ok], wo[ok])
                    cos_i = np.maximum(_dot(n[ok], wl[ok]), 0.0)
                    weight = (_power(pl[ok], self.bsdf_pdf(tri[ok], n[ok], wl[ok], wo[ok]))
                              if strategy == "mis" else np.ones(int(ok.sum())))
                    contribution = beta[ok] * f * Ll[ok] * (weight * cos_i / pl[ok])[:, None]
                    np.add.at(L, sample[ok], contribution)
            if branching > 1:
                sample, beta, x, tri, n, wo = (np.repeat(a, branching, axis=0) for a in (sample, beta, x, tri, n, wo))
                beta = beta / branching
            wi, weight, pdf, delta = self.sample_bsdf(tri, n, wo, rng.uniform(size=(len(tri), 2)))
            beta = beta * weight
            if rr_depth is not None and depth + 1 >= rr_depth:
                q = np.minimum(beta.max(axis=1), 0.95)
                survive = rng.uniform(size=len(q)) < q
                beta = np.where(survive[:, None], beta / np.maximum(q, 1e-300)[:, None], 0.0)
            alive = np.any(beta > 0, axis=1)
            sample, beta, prev_x, wi, prev_pdf, prev_delta, ignore = (
                a[alive] for a in (sample, beta, x, wi, pdf, delta, tri))
            o, d, t_max = prev_x, wi / np.linalg.norm(wi, axis=1, keepdims=True), np.full(len(sample), np.inf)
            if not len(sample):
                break
        return L

    def ambient_occlusion(self, o, d, t_max, rng, *, distance: float = np.inf) -> np.ndarray:
        """A(x) at the first hit of each ray (R, 3), one cosine-sampled visibility ray each; 1 for a miss."""
        hit = raycast.intersect(self.bvh, o, d, t_max)
        A = np.ones(len(o))
        h = np.flatnonzero(hit.valid)
        n = self.scene.normals[hit.triangle[h]]
        n = np.where((_dot(n, d[h]) > 0)[:, None], -n, n)  # the side the camera sees
        x = o[h] + hit.t[h, None] * d[h]
        wi = _to_world(sampling.sample_cosine_hemisphere(rng.uniform(size=(len(h), 2))), n)
        A[h] = ~raycast.occluded(self.bvh, x, wi, distance, hit.triangle[h])
        return np.repeat(A[:, None], 3, axis=1)


def _positive_int(x, name, low=1):
    if isinstance(x, bool) or not isinstance(x, (int, np.integer)) or x < low:
        raise ValueError(f"{name}: expected an integer ≥ {low}, got {x!r}")
    return int(x)


def render(scene: Scene, integrator: str = "path", spp: int = 16, *, seed: int = 0, max_depth: int = 5,
           strategy: str | None = None, N: int = 1, rr_depth: int | None = None, ao_distance: float = np.inf,
           max_rays: int = 2**14, color: str = "rgb", renderer: Renderer | None = None) -> Image:
    """Render ``scene`` with one of :data:`INTEGRATORS`; the mean image and its per-pixel variance.

    Notes: §4.2 (Defs 4.2.1–4.2.3), §4.2.1 (L̂ = L_e + (1/N) Σ f_r L cos θ_i / f_Ω), §4.2.2 (recursive ray tracing,
    path tracing, accurate direct lighting). Options are described in the module docstring: ``max_depth`` (path
    vertices, Mitsuba's convention; the notes' M is ``max_depth − 1``), ``strategy`` (``bsdf``, ``emitter``,
    ``mis``), ``N`` (scatter rays per vertex, ``recursive`` only), ``rr_depth`` (Russian roulette from that depth;
    None: off), ``ao_distance`` (the ray length of ambient occlusion). Pixels are rendered in tiles of at most
    ``max_rays`` rays (times N^M for ``recursive``), which bounds the memory: about 4 KB per ray of a tile (the
    measurement behind the default 2¹⁴ is on docs/benchmarks.md, "Design measurements"). Seeded: the same
    arguments give the same image. ``color="xyz"`` reports CIE XYZ (each sample mapped before the statistics, as
    Mitsuba's ``moment`` integrator does).

    Parameters
    ----------
    scene : Scene
        From :func:`.scene.scene_from_mitsuba` or built directly.
    integrator : str
        One of :data:`INTEGRATORS`.
    spp : int
        Samples per pixel.
    seed : int
        The random seed.
    max_depth : int
        Path vertices (Mitsuba's convention).
    strategy : {"bsdf", "emitter", "mis"} or None
        How direct light is gathered; None: ``"mis"``, or ``"bsdf"`` for ``recursive`` (which has no MIS).
    N : int
        Scatter rays per vertex (``recursive`` only).
    rr_depth : int or None
        Russian roulette from this depth (None: off).
    ao_distance : float
        The ray length of ambient occlusion.
    max_rays : int
        Rays per tile (bounds the memory).
    color : {"rgb", "xyz"}
        The colour space of the statistics.
    renderer : Renderer or None
        The tracing back end (None: the numpy reference).

    Returns
    -------
    Image
        ``mean`` (H, W, 3), ``variance`` of that mean per pixel (H, W, 3), and ``spp``.
    """
    if not isinstance(scene, Scene):
        raise ValueError(f"scene: expected a fgraphics.rendering.scene.Scene, got {type(scene).__name__}")
    if integrator not in INTEGRATORS:
        raise ValueError(f"integrator: expected one of {INTEGRATORS}, got {integrator!r}")
    if strategy is None:
        strategy = "bsdf" if integrator == "recursive" else "mis"
    if strategy not in STRATEGIES:
        raise ValueError(f"strategy: expected one of {STRATEGIES}, got {strategy!r}")
    spp = _positive_int(spp, "spp")
    max_depth = _positive_int(max_depth, "max_depth")
    N = _positive_int(N, "N")
    if rr_depth is not None:
        rr_depth = _positive_int(rr_depth, "rr_depth")
    if integrator != "recursive" and N != 1:
        raise ValueError("N: several scatter rays per vertex belong to the 'recursive' integrator")
    if integrator == "recursive" and strategy == "mis":
        raise ValueError("strategy: the recursive tracer takes 'bsdf' or 'emitter' (MIS belongs to path tracing)")
    if integrator == "direct":
        max_depth = 2
    if color not in ("rgb", "xyz"):
        raise ValueError(f"color: expected 'rgb' or 'xyz', got {color!r}")
    if not (ao_distance > 0):
        raise ValueError(f"ao_distance: expected a positive length (inf allowed), got {ao_distance}")
    renderer = renderer or Renderer(scene)
    cam = scene.camera
    W, H = cam.width, cam.height
    fan_out = N ** (max_depth - 1) if integrator == "recursive" else 1
    if fan_out > max_rays:
        raise ValueError(f"N^M = {fan_out} rays per camera sample exceeds max_rays = {max_rays}")
    pixels_per_tile = max(1, max_rays // (spp * fan_out))
    total = np.zeros((H * W, 3))
    second = np.zeros((H * W, 3))
    streams = np.random.SeedSequence(seed).spawn((H * W + pixels_per_tile - 1) // pixels_per_tile)
    for tile, start in enumerate(range(0, H * W, pixels_per_tile)):
        rng = np.random.default_rng(streams[tile])
        pix = np.arange(start, min(start + pixels_per_tile, H * W))
        p = np.repeat(pix, spp)
        position = np.stack([(p % W + rng.uniform(size=p.size)) / W, (p // W + rng.uniform(size=p.size)) / H], -1)
        o, d, t_max = camera_rays(cam, np.clip(position, 0.0, 1.0))
        if integrator == "ao":
            value = renderer.ambient_occlusion(o, d, t_max, rng, distance=ao_distance)
        else:
            value = renderer.radiance(o, d, t_max, rng, max_depth=max_depth, strategy=strategy,
                                      branching=N if integrator == "recursive" else 1, rr_depth=rr_depth)
        if color == "xyz":
            value = value @ SRGB_TO_XYZ.T
        value = value.reshape(len(pix), spp, 3)
        total[pix] = value.mean(axis=1)
        second[pix] = value.var(axis=1, ddof=1) / spp if spp > 1 else np.inf
    if not np.all(np.isfinite(total)):
        raise ValueError("render: a non-finite pixel (a bug: every estimator term is finite)")
    return Image(total.reshape(H, W, 3), second.reshape(H, W, 3), spp)
