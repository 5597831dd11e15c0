"""Mitsuba 3 renders with per-pixel variance, the oracle of the numpy reference renderer (§4.2, §4.2.2).

Mitsuba's ``moment`` integrator wraps any integrator and reports each pixel's first and second moments — in CIE
XYZ, so comparisons with it are made in XYZ (a linear map of RGB: unbiasedness carries over). With a box filter
each sample lands in one pixel, and the variance of the pixel mean is (m₂ − m₁²)/(spp − 1).

Semantics to mind: Mitsuba's ``max_depth`` counts path vertices (k bounces: k + 1), ``direct`` is one emitter and
one BSDF sample with MIS, and ``path`` does next-event estimation with MIS and Russian roulette from ``rr_depth``
(5 by default).
"""

from __future__ import annotations

import numpy as np

from ...rendering.integrators import Image


def render_moments(scene_dict: dict, integrator: dict, spp: int, seed: int = 0) -> Image:
    """Render ``scene_dict`` with ``integrator`` (a Mitsuba integrator dict) under ``moment``: the XYZ mean and
    the variance of the mean, per pixel. Runs in the current Mitsuba variant (set it first)."""
    import mitsuba as mi

    if spp < 2:
        raise ValueError(f"spp: the variance needs at least 2 samples per pixel, got {spp}")
    scene = mi.load_dict({**scene_dict, "integrator": {"type": "moment", "nested": integrator}}, optimize=False)
    mi.render(scene, spp=int(spp), seed=int(seed))
    layers = dict(scene.sensors()[0].film().bitmap().split())
    m1 = np.asarray(layers["nested"], dtype=np.float64)
    m2 = np.asarray(layers["m2_nested"], dtype=np.float64)
    # m₂ − m₁² cancels in float32: it is known only to a few ulps of m₂, so that is the variance's floor (without
    # it a pixel the sphere's silhouette barely touches reports variance 0 and a 1e-5 difference fails the z-test)
    variance = np.maximum(m2 - m1 * m1, 4 * np.finfo(np.float32).eps * m2) / (spp - 1)
    return Image(m1, variance, int(spp))
