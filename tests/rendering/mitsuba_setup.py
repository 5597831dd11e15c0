"""Choose Mitsuba's variant for the render tests: ``llvm_ad_rgb`` where drjit's LLVM backend is usable (checked
before touching it: libLLVM 15 aborts the process), else ``scalar_rgb``; register our plugins in it."""

import pytest


def mitsuba(jit_only: bool = False):
    """The ``mitsuba`` module in the chosen variant (skips when Mitsuba, or a JIT variant if required, is absent)."""
    mi = pytest.importorskip("mitsuba")
    from fgraphics import fast

    ok, why = fast.available()
    if jit_only and not ok:
        pytest.skip(f"needs a drjit backend: {why}")
    mi.set_variant("llvm_ad_rgb" if ok else "scalar_rgb")
    if ok:
        from fgraphics.fast import integrators

        integrators.register()
    return mi
