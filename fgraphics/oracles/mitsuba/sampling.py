"""Mitsuba 3 oracles for §4: its warps (``mi.warp.square_to_*``) and its ``diffuse`` BSDF, in the ``scalar_rgb``
variant (float32, one sample at a time: it works without LLVM).

Conventions at the boundary: Mitsuba's ``bsdf.eval`` includes the cosine of the light direction and is
one-sided (zero below the horizon): we divide by cos θ_i. Its triangle warp returns the barycentrics (b1, b2) of
p1 and p2.
"""

from __future__ import annotations

import numpy as np


def _mi():
    import mitsuba as mi

    if mi.variant() != "scalar_rgb":
        mi.set_variant("scalar_rgb")
    return mi


def _warp(name):
    def oracle(case):
        mi = _mi()
        u = np.atleast_2d(np.asarray(case.inputs["u"], dtype=np.float64))
        f = getattr(mi.warp, name)
        out = np.array([list(f(mi.Point2f(float(a), float(b)))) for a, b in u], dtype=np.float64)
        return out.reshape(np.shape(case.inputs["u"])[:-1] + (out.shape[-1],))

    return oracle


uniform_hemisphere = _warp("square_to_uniform_hemisphere")


cosine_hemisphere = _warp("square_to_cosine_hemisphere")


uniform_sphere = _warp("square_to_uniform_sphere")


def uniform_triangle(case):
    mi = _mi()
    u = np.atleast_2d(np.asarray(case.inputs["u"], dtype=np.float64))
    p0, p1, p2 = (np.asarray(case.inputs[k], dtype=np.float64) for k in ("p0", "p1", "p2"))
    b = np.array([list(mi.warp.square_to_uniform_triangle(mi.Point2f(float(x), float(y)))) for x, y in u])
    out = p0 * (1 - b[:, :1] - b[:, 1:]) + p1 * b[:, :1] + p2 * b[:, 1:]
    return out.reshape(np.shape(case.inputs["u"])[:-1] + (3,))


def diffuse_bsdf(case):
    """Mitsuba's ``diffuse`` BSDF: ``bsdf.eval`` with its wo = our ω_i and its si.wi = our ω_r, over cos θ_i."""
    mi = _mi()
    rho = float(case.inputs["rho"])
    bsdf = mi.load_dict({"type": "diffuse", "reflectance": {"type": "rgb", "value": [rho, rho, rho]}})
    wi = np.atleast_2d(case.inputs["wi"])
    wr = np.atleast_2d(case.inputs["wr"])
    out = []
    for a, b in zip(wi, wr):
        si = mi.SurfaceInteraction3f()
        si.wi = mi.Vector3f(*(float(x) for x in b))  # Mitsuba's wi is our viewing direction ω_r
        value = bsdf.eval(mi.BSDFContext(), si, mi.Vector3f(*(float(x) for x in a)))
        out.append(float(value[0]) / a[2] if a[2] > 0 else 0.0)
    return np.array(out).reshape(np.shape(case.inputs["wi"])[:-1])


def mirror_conductor(case):
    """Mitsuba's ``conductor`` with ``material="none"`` and specular reflectance ρ: a perfect mirror sampled with
    ``bsdf.sample`` (pdf 1, weight ρ): (direction, weight)."""
    mi = _mi()
    rho = float(case.inputs["rho"])
    bsdf = mi.load_dict({"type": "conductor", "material": "none",
                         "specular_reflectance": {"type": "rgb", "value": [rho, rho, rho]}})
    wr = np.atleast_2d(case.inputs["wr"])
    directions, weights = [], []
    for w in wr:
        si = mi.SurfaceInteraction3f()
        si.wi = mi.Vector3f(*(float(x) for x in w))
        sample, weight = bsdf.sample(mi.BSDFContext(), si, 0.5, mi.Point2f(0.5, 0.5))
        directions.append(list(sample.wo))
        weights.append(float(weight[0]))
    shape = np.shape(case.inputs["wr"])[:-1]
    return np.array(directions).reshape(shape + (3,)), np.array(weights).reshape(shape)
