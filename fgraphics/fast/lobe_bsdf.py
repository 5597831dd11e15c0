"""The notes' specular lobe f_r = ρ (R(ω_i)·ω_r)ⁿ as a Mitsuba 3 BSDF plugin, ``fg_lobe`` (Def 4.1.6): Mitsuba
has no Phong-type lobe, so its integrators (and ours, :mod:`fgraphics.fast.integrators`) need this one.

Parameters (scene dict or XML): ``rho`` (the lobe scale ρ, sr⁻¹; 1 by default), ``exponent`` (n ≥ 0; 10 by
default), ``two_sided`` (False). Sampling draws ω_i ∝ (R(ω_r)·ω_i)ⁿ around the mirror direction (pdf
(n + 1)/(2π) cosⁿ α, as :func:`fgraphics.rendering.sampling.sample_lobe`), weight 2πρ cos θ_i/(n + 1) — the same
estimator as the numpy reference's ``Renderer.sample_bsdf``. Mitsuba's ``eval`` includes cos θ_i.

Register it with :func:`register` after ``mi.set_variant`` (plugins are per variant).
"""

from __future__ import annotations

import math

__all__ = ["register"]

_REGISTERED: set[str] = set()


def _plugin_class():
    import drjit as dr
    import mitsuba as mi

    class NotesLobe(mi.BSDF):
        def __init__(self, props):
            mi.BSDF.__init__(self, props)
            self.rho = float(props.get("rho", 1.0))
            self.exponent = float(props.get("exponent", 10.0))
            self.two_sided = bool(props.get("two_sided", False))
            if not (math.isfinite(self.rho) and math.isfinite(self.exponent)) or self.rho < 0 or self.exponent < 0:
                raise ValueError(f"fg_lobe: expected ρ ≥ 0 and n ≥ 0, got ρ = {self.rho}, n = {self.exponent}")
            self.fgraphics_lobe = (self.rho, self.exponent, self.two_sided)
            flags = mi.BSDFFlags.GlossyReflection | mi.BSDFFlags.FrontSide
            if self.two_sided:
                flags = flags | mi.BSDFFlags.BackSide
            self.m_components = [flags]
            self.m_flags = flags

        def _frame(self, si, wo):
            """ω_r, ω_i in the local frame, flipped to the upper side for a two-sided lobe."""
            wr, wi = mi.Vector3f(si.wi), mi.Vector3f(wo)
            if self.two_sided:
                flip = wr.z < 0
                wr.z = dr.select(flip, -wr.z, wr.z)
                wi.z = dr.select(flip, -wi.z, wi.z)
            return wr, wi

        def _cos_alpha(self, wr, wi):
            return wi.x * -wr.x + wi.y * -wr.y + wi.z * wr.z  # R(ω_r)·ω_i = ω_r·R(ω_i)

        def eval(self, ctx, si, wo, active=True):
            wr, wi = self._frame(si, wo)
            c = self._cos_alpha(wr, wi)
            ok = active & (wr.z > 0) & (wi.z > 0) & (c > 0)
            return mi.Spectrum(dr.select(ok, self.rho * dr.power(dr.maximum(c, 0.0), self.exponent) * wi.z, 0.0))

        def pdf(self, ctx, si, wo, active=True):
            wr, wi = self._frame(si, wo)
            c = self._cos_alpha(wr, wi)
            ok = active & (wr.z > 0) & (c > 0)
            n = self.exponent
            return dr.select(ok, (n + 1) / (2 * dr.pi) * dr.power(dr.maximum(c, 0.0), n), 0.0)

        def eval_pdf(self, ctx, si, wo, active=True):
            return self.eval(ctx, si, wo, active), self.pdf(ctx, si, wo, active)

        def sample(self, ctx, si, sample1, sample2, active=True):
            wr = mi.Vector3f(si.wi)
            flip = (wr.z < 0) if self.two_sided else mi.Bool(False)
            wr.z = dr.select(flip, -wr.z, wr.z)
            axis = mi.Vector3f(-wr.x, -wr.y, wr.z)
            cos_a = dr.power(sample2.x, 1 / (self.exponent + 1))
            sin_a = dr.safe_sqrt(1 - cos_a * cos_a)
            s, c = dr.sincos(2 * dr.pi * sample2.y)
            local = mi.Frame3f(axis).to_world(mi.Vector3f(sin_a * c, sin_a * s, cos_a))
            bs = dr.zeros(mi.BSDFSample3f)
            bs.wo = mi.Vector3f(local.x, local.y, dr.select(flip, -local.z, local.z))
            bs.pdf = (self.exponent + 1) / (2 * dr.pi) * dr.power(cos_a, self.exponent)
            bs.eta = 1.0
            bs.sampled_type = mi.UInt32(+mi.BSDFFlags.GlossyReflection)
            bs.sampled_component = mi.UInt32(0)
            ok = active & (wr.z > 0) & (local.z > 0)
            weight = dr.select(ok, 2 * dr.pi * self.rho * local.z / (self.exponent + 1), 0.0)
            bs.pdf = dr.select(ok, bs.pdf, 0.0)
            return bs, mi.Spectrum(weight)

        def traverse(self, callback):
            pass

        def to_string(self):
            return f"NotesLobe[rho={self.rho}, exponent={self.exponent}, two_sided={self.two_sided}]"

    return NotesLobe


def register() -> None:
    """Register ``fg_lobe`` with Mitsuba for the current variant (idempotent).

    Notes: Definition 4.1.6 (the lobe), for the §4.2.2 renderers.
    """
    import mitsuba as mi

    variant = mi.variant()
    if variant is None:
        raise ValueError("register: call mi.set_variant(...) first (Mitsuba plugins are per variant)")
    if variant in _REGISTERED:
        return
    cls = _plugin_class()
    mi.register_bsdf("fg_lobe", lambda props: cls(props))
    _REGISTERED.add(variant)
