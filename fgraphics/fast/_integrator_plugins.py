"""The Mitsuba plugin classes behind :mod:`fgraphics.fast.integrators` (imported by its ``register()``, so that
importing the fast package never needs Mitsuba). ``@dr.syntax`` compiles ``sample``'s while loop into a drjit
symbolic loop; it resolves names in this module's globals, hence the module-level imports
(the classes are built by :func:`plugin_classes` once a variant is set).
"""

from __future__ import annotations

import drjit as dr
import mitsuba as mi

from ..rendering.integrators import STRATEGIES


def power(a, b):
    a2, b2 = a * a, b * b
    return dr.select(a2 + b2 > 0, a2 / (a2 + b2), 0.0)

def plugin_classes():
    """The integrator classes, built when called (``mi.SamplingIntegrator`` exists only once a variant is set)."""

    class NotesPath(mi.SamplingIntegrator):
        def __init__(self, props, max_depth: int | None = None):
            mi.SamplingIntegrator.__init__(self, props)
            self.max_depth = int(props.get("max_depth", 5)) if max_depth is None else max_depth
            self.rr_depth = int(props.get("rr_depth", 5))
            self.strategy = str(props.get("strategy", "mis"))
            if self.strategy not in STRATEGIES:
                raise ValueError(f"fg_path: strategy must be one of {STRATEGIES}, got {self.strategy!r}")
            if self.max_depth < 1:
                raise ValueError(f"fg_path: max_depth must be ≥ 1, got {self.max_depth}")

        @dr.syntax
        def sample(self, scene, sampler, ray, medium=None, active=True):
            ctx = mi.BSDFContext()
            ray = mi.Ray3f(ray)
            L = mi.Spectrum(0.0)
            beta = mi.Spectrum(1.0)
            depth = mi.UInt32(0)
            active = mi.Bool(active)
            prev_si = dr.zeros(mi.SurfaceInteraction3f)
            prev_pdf = mi.Float(1.0)
            prev_delta = mi.Bool(True)
            nee = self.strategy != "bsdf"
            use_mis = self.strategy == "mis"
            while active:
                si = scene.ray_intersect(ray, ray_flags=mi.RayFlags.All, coherent=depth == 0)
                # emission where the ray lands, weighted as the strategy says
                ds = mi.DirectionSample3f(scene, si=si, ref=prev_si)
                w = mi.Float(1.0)
                if dr.hint(use_mis, mode="scalar"):
                    em_pdf = scene.pdf_emitter_direction(prev_si, ds, ~prev_delta)
                    w = dr.select(prev_delta, 1.0, power(prev_pdf, em_pdf))
                elif dr.hint(nee, mode="scalar"):
                    w = dr.select(prev_delta, 1.0, 0.0)
                L += beta * w * si.emitter(scene).eval(si)
                active_next = (depth + 1 < self.max_depth) & si.is_valid()
                bsdf = si.bsdf(ray)
                # a shadow ray to a sampled emitter point
                if dr.hint(nee, mode="scalar"):
                    active_em = active_next & mi.has_flag(bsdf.flags(), mi.BSDFFlags.Smooth)
                    ds_em, em_weight = scene.sample_emitter_direction(si, sampler.next_2d(), True, active_em)
                    active_em &= ds_em.pdf != 0.0
                    value, pdf = bsdf.eval_pdf(ctx, si, si.to_local(ds_em.d), active_em)
                    w_em = dr.select(ds_em.delta, 1.0, power(ds_em.pdf, pdf)) if use_mis else mi.Float(1.0)
                    L[active_em] += beta * w_em * value * em_weight
                # the scatter ray
                bs, weight = bsdf.sample(ctx, si, sampler.next_1d(), sampler.next_2d(), active_next)
                beta *= weight
                prev_si = mi.SurfaceInteraction3f(si)
                prev_pdf = mi.Float(bs.pdf)
                prev_delta = mi.has_flag(bs.sampled_type, mi.BSDFFlags.Delta)
                ray = si.spawn_ray(si.to_world(bs.wo))
                depth[si.is_valid()] += 1
                beta_max = dr.max(beta)
                q = dr.minimum(beta_max, 0.95)
                rr = depth >= self.rr_depth if dr.hint(self.rr_depth >= 0, mode="scalar") else mi.Bool(False)
                survive = sampler.next_1d() < q
                beta[rr] *= dr.rcp(q)
                active = active_next & (~rr | survive) & (beta_max != 0.0)
            return L, depth != 0, []

        def aov_names(self):
            return []

        def to_string(self):
            return f"NotesPath[max_depth={self.max_depth}, strategy={self.strategy}, rr_depth={self.rr_depth}]"

    class NotesAO(mi.SamplingIntegrator):
        def __init__(self, props):
            mi.SamplingIntegrator.__init__(self, props)
            self.distance = float(props.get("distance", float("inf")))
            if not self.distance > 0:
                raise ValueError(f"fg_ao: distance must be positive, got {self.distance}")

        def sample(self, scene, sampler, ray, medium=None, active=True):
            si = scene.ray_intersect(mi.Ray3f(ray), ray_flags=mi.RayFlags.All, coherent=True, active=active)
            hit = active & si.is_valid()
            n = dr.select(dr.dot(si.n, ray.d) < 0, si.n, -si.n)  # the side the camera sees
            d = mi.Frame3f(n).to_world(mi.warp.square_to_cosine_hemisphere(sampler.next_2d()))
            shadow = si.spawn_ray(d)
            shadow.maxt = self.distance
            visible = ~scene.ray_test(shadow, hit)
            return mi.Spectrum(dr.select(hit, dr.select(visible, 1.0, 0.0), 1.0)), mi.Bool(True), []

        def aov_names(self):
            return []

        def to_string(self):
            return f"NotesAO[distance={self.distance}]"

    class NotesRecursive(mi.SamplingIntegrator):
        """The notes' recursive ray tracer: N scatter rays at every vertex up to ``max_depth`` vertices, as the
        average of the tree's N^(M−1) root-to-leaf paths; leaves that share a prefix share its random numbers (a
        PCG32 stream per (vertex, prefix)), so the tree's correlations are the recursion's, not independent paths'.
        ``strategy`` ``bsdf`` (emission wherever a ray lands) or ``emitter`` (the accurate direct lighting: a
        shadow ray per vertex, scatter rays count emission only after a delta bounce)."""

        MAX_LEAVES = 256

        def __init__(self, props):
            mi.SamplingIntegrator.__init__(self, props)
            self.max_depth = int(props.get("max_depth", 3))
            self.N = int(props.get("N", 2))
            self.strategy = str(props.get("strategy", "bsdf"))
            if self.strategy not in ("bsdf", "emitter"):
                raise ValueError(f"fg_recursive: strategy must be 'bsdf' or 'emitter', got {self.strategy!r}")
            if self.max_depth < 1 or self.N < 1:
                raise ValueError(f"fg_recursive: max_depth and N must be ≥ 1, got {self.max_depth}, {self.N}")
            if self.N ** (self.max_depth - 1) > self.MAX_LEAVES:
                raise ValueError(f"fg_recursive: N^(max_depth − 1) = {self.N ** (self.max_depth - 1)} paths per "
                                 f"sample; at most {self.MAX_LEAVES}")

        def _stream(self, base, vertex: int, prefix: int, purpose: int):
            key = ((vertex * 1_000_003 + prefix) * 4 + purpose) % 2**63
            return mi.PCG32(size=dr.width(base), initstate=base, initseq=mi.UInt64(key))

        def sample(self, scene, sampler, ray, medium=None, active=True):
            ctx = mi.BSDFContext()
            M, N, nee = self.max_depth, self.N, self.strategy == "emitter"
            base = mi.UInt64(mi.UInt32(sampler.next_1d() * 4294967040.0)) * 4294967296 + mi.UInt64(
                mi.UInt32(sampler.next_1d() * 4294967040.0))
            leaves = N ** (M - 1)
            L = mi.Spectrum(0.0)
            seen = mi.Bool(False)
            for leaf in range(leaves):
                r, beta, alive, prev_delta = mi.Ray3f(ray), mi.Spectrum(1.0), mi.Bool(active), mi.Bool(True)
                for vertex in range(1, M + 1):  # Mitsuba's depth count: the camera's first hit is vertex 1
                    si = scene.ray_intersect(r, ray_flags=mi.RayFlags.All, coherent=vertex == 1, active=alive)
                    if vertex == 1:
                        seen = si.is_valid()
                    w = dr.select(prev_delta, 1.0, 0.0) if nee else mi.Float(1.0)
                    L += beta * w * si.emitter(scene).eval(si, alive)
                    alive &= si.is_valid()
                    if vertex == M:
                        break
                    bsdf = si.bsdf(r)
                    if nee:  # one shadow ray per vertex: shared by every leaf through it
                        g = self._stream(base, vertex, leaf // N ** (M - vertex), 0)
                        active_em = alive & mi.has_flag(bsdf.flags(), mi.BSDFFlags.Smooth)
                        ds, em_weight = scene.sample_emitter_direction(
                            si, mi.Point2f(g.next_float32(), g.next_float32()), True, active_em)
                        active_em &= ds.pdf != 0.0
                        value = bsdf.eval(ctx, si, si.to_local(ds.d), active_em)
                        L[active_em] += beta * value * em_weight
                    g = self._stream(base, vertex, leaf // N ** (M - 1 - vertex), 1)  # the leaf's branch here
                    bs, weight = bsdf.sample(ctx, si, g.next_float32(), mi.Point2f(g.next_float32(),
                                                                                   g.next_float32()), alive)
                    beta *= weight
                    prev_delta = mi.has_flag(bs.sampled_type, mi.BSDFFlags.Delta)
                    r = si.spawn_ray(si.to_world(bs.wo))
                    alive &= dr.max(beta) > 0.0
            return L / leaves, seen, []

        def aov_names(self):
            return []

        def to_string(self):
            return f"NotesRecursive[max_depth={self.max_depth}, N={self.N}, strategy={self.strategy}]"

    return NotesPath, NotesAO, NotesRecursive
