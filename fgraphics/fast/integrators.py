"""The reference renderer's estimators as Mitsuba 3 integrators (the rendering fast path): drjit compiles them
into one kernel per render on ``llvm_ad_rgb`` (``cuda_ad_rgb`` when a GPU is present), on any Mitsuba scene.

* ``fg_path`` — path tracing with ``max_depth`` (Mitsuba's count of path vertices), ``strategy`` ``bsdf`` (the
  notes' plain path tracing), ``emitter`` (the notes' accurate direct lighting: shadow rays, and scatter rays
  that hit an emitter do not count it) or ``mis`` (power heuristic), Russian roulette from ``rr_depth`` (−1: off).
* ``fg_direct`` — direct illumination (Def 4.2.1): ``fg_path`` with ``max_depth = 2``.
* ``fg_ao`` — ambient occlusion (Def 4.2.3), cosine-sampled, ray length ``distance`` (unbounded by default); 1
  where the camera sees no surface.
* ``fg_recursive`` — the notes' recursive ray tracing (§4.2.2): ``N`` scatter rays at each of ``max_depth``
  vertices, the tree's N^(M−1) paths with shared random numbers along shared prefixes; ``strategy`` ``bsdf`` or
  ``emitter`` (accurate direct lighting). No Russian roulette (the notes' tracer stops at depth M).

The same estimators as :mod:`fgraphics.rendering.integrators` (which documents them and the notes' slips),
except for the emitter sampling, which is Mitsuba's (``scene.sample_emitter_direction``): unbiased either way.
Call :func:`register` after choosing the variant; it also registers ``fg_lobe``.
"""

from __future__ import annotations

from . import lobe_bsdf

__all__ = ["register", "variant"]

_REGISTERED: set[str] = set()


def variant() -> str | None:
    """The Mitsuba variant the fast integrators run on here, or None (no usable drjit backend).

    Notes: §4.2.2.
    """
    from . import backend

    b = backend()
    return None if not b else ("cuda_ad_rgb" if b.name == "cuda" else "llvm_ad_rgb")


def register() -> None:
    """Register ``fg_path``, ``fg_direct``, ``fg_ao``, ``fg_recursive`` (and ``fg_lobe``) for the current Mitsuba
    variant.

    Notes: §4.2.2 (path tracing), Defs 4.2.1 and 4.2.3.
    """
    import mitsuba as mi

    current = mi.variant()
    if current is None:
        raise ValueError("register: call mi.set_variant(...) first (Mitsuba plugins are per variant)")
    lobe_bsdf.register()
    if current in _REGISTERED:
        return
    from ._integrator_plugins import plugin_classes

    path, ao, recursive = plugin_classes()
    mi.register_integrator("fg_path", lambda props: path(props))
    mi.register_integrator("fg_recursive", lambda props: recursive(props))
    mi.register_integrator("fg_direct", lambda props: path(props, max_depth=2))
    mi.register_integrator("fg_ao", lambda props: ao(props))
    _REGISTERED.add(current)
