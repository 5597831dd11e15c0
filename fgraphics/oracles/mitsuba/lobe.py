"""The notes' specular lobe f_r = ρ (R(ω_i)·ω_r)ⁿ (Def 4.1.6) as a Mitsuba 3 BSDF written for the oracle side,
``oracle_lobe``: its value from the definition, and its directions from Mitsuba's own cosine-weighted hemisphere
warp (``mi.warp.square_to_cosine_hemisphere``), not from the lobe's shape. Rendered by Mitsuba's own integrators,
it checks fgraphics' lobe (value, and its lobe-shaped sampling and weight 2πρ cos θ_i/(n + 1)) from outside: a
different sampler of the same f_r converges to the same image only if both are right.

One-sided (the lobe of the upper hemisphere); parameters ``rho`` (sr⁻¹) and ``exponent`` (n ≥ 0). Mitsuba's
``eval`` includes cos θ_i. The plugin carries ``fgraphics_lobe = (ρ, n, False)``, the attribute by which
``fgraphics.rendering.scene.scene_from_mitsuba`` reads a lobe, so that the same scene dict is rendered by both.
Register it with :func:`register` after ``mi.set_variant`` (plugins are per variant; a JIT variant renders it at
a usable speed).
"""

from __future__ import annotations

import math

_REGISTERED: set[str] = set()


def _plugin_class():
    import drjit as dr
    import mitsuba as mi

    class OracleLobe(mi.BSDF):
        def __init__(self, props):
            mi.BSDF.__init__(self, props)
            self.rho = float(props.get("rho", 1.0))
            self.exponent = float(props.get("exponent", 10.0))
            if not (math.isfinite(self.rho) and math.isfinite(self.exponent)) or self.rho < 0 or self.exponent < 0:
                raise ValueError(f"oracle_lobe: expected ρ ≥ 0 and n ≥ 0, got ρ = {self.rho}, n = {self.exponent}")
            self.fgraphics_lobe = (self.rho, self.exponent, False)
            self.m_components = [mi.BSDFFlags.GlossyReflection | mi.BSDFFlags.FrontSide]
            self.m_flags = self.m_components[0]

        def _value(self, si, wo, active):
            """f_r cos θ_i, with R(ω_i) = (−x, −y, z) of ω_i in the local frame (z the normal)."""
            wr, wi = si.wi, wo
            c = -wi.x * wr.x - wi.y * wr.y + wi.z * wr.z
            ok = active & (wr.z > 0) & (wi.z > 0) & (c > 0)
            return ok, dr.select(ok, self.rho * dr.power(dr.maximum(c, 0.0), self.exponent) * wi.z, 0.0)

        def eval(self, ctx, si, wo, active=True):
            return mi.Spectrum(self._value(si, wo, active)[1])

        def pdf(self, ctx, si, wo, active=True):
            ok = active & (si.wi.z > 0) & (wo.z > 0)
            return dr.select(ok, mi.warp.square_to_cosine_hemisphere_pdf(wo), 0.0)

        def eval_pdf(self, ctx, si, wo, active=True):
            return self.eval(ctx, si, wo, active), self.pdf(ctx, si, wo, active)

        def sample(self, ctx, si, sample1, sample2, active=True):
            wo = mi.warp.square_to_cosine_hemisphere(sample2)
            bs = dr.zeros(mi.BSDFSample3f)
            bs.wo = wo
            bs.pdf = mi.warp.square_to_cosine_hemisphere_pdf(wo)
            bs.eta = 1.0
            bs.sampled_type = mi.UInt32(+mi.BSDFFlags.GlossyReflection)
            bs.sampled_component = mi.UInt32(0)
            ok, value = self._value(si, wo, active & (si.wi.z > 0))
            ok = ok & (bs.pdf > 0)
            bs.pdf = dr.select(ok, bs.pdf, 0.0)
            return bs, mi.Spectrum(dr.select(ok, value / dr.select(ok, bs.pdf, 1.0), 0.0))

        def traverse(self, callback):
            pass

        def to_string(self):
            return f"OracleLobe[rho={self.rho}, exponent={self.exponent}]"

    return OracleLobe


def register() -> None:
    """Register ``oracle_lobe`` with Mitsuba for the current variant (idempotent)."""
    import mitsuba as mi

    variant = mi.variant()
    if variant is None:
        raise ValueError("register: call mi.set_variant(...) first (Mitsuba plugins are per variant)")
    if variant in _REGISTERED:
        return
    cls = _plugin_class()
    mi.register_bsdf("oracle_lobe", lambda props: cls(props))
    _REGISTERED.add(variant)
