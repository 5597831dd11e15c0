"""The Mitsuba plugin classes behind :mod:`fgraphics.fast.integrators` (imported by its ``register()``, so that
importing the fast package never needs Mitsuba). ``@dr.syntax`` compiles ``sample``'s while loop into a drjit
symbolic loop; it resolves names in this module's globals, hence the module-level imports
(the classes are built by :func:`plugin_classes` once a variant is set).
"""

from __future__ import annotations

import drjit as dr
import mitsuba as mi

from .integrators import STRATEGIES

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

    return NotesPath, NotesAO
