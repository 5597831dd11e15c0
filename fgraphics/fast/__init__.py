"""drjit fast paths (layer 2): same names and signatures as the reference modules.

A fast path must never kill the process. drjit's LLVM backend passes its own start-up check with libLLVM 15 and
then aborts at the first kernel that uses ``fminimum`` (``LLVM ERROR: Cannot select``), so :func:`available`
reads ``drjit.detail.llvm_version()`` — which loads the library but compiles nothing — and accepts LLVM only from
version 16. CUDA is preferred when a GPU is present. When no backend is usable, every fast function warns
(:class:`FastPathUnavailable`) and returns the reference's answer.

Set ``FGRAPHICS_FAST=0`` to switch the fast paths off.
"""

from __future__ import annotations

import functools
import os
import warnings
from dataclasses import dataclass

__all__ = ["Backend", "available", "backend", "FastPathUnavailable", "MIN_LLVM_MAJOR"]

#: The first libLLVM major version drjit's LLVM backend runs with (15 aborts the process).
MIN_LLVM_MAJOR = 16


class FastPathUnavailable(RuntimeWarning):
    """A fast function ran the numpy reference instead, because no drjit backend is usable."""


@dataclass(frozen=True)
class Backend:
    """The drjit backend the fast paths use: ``name`` is ``"cuda"`` or ``"llvm"``, or None with the ``reason``."""

    name: str | None
    reason: str

    def __bool__(self) -> bool:
        return self.name is not None


@functools.lru_cache(maxsize=1)
def backend() -> Backend:
    """Probe drjit once per process, without compiling any kernel."""
    if os.environ.get("FGRAPHICS_FAST", "1").strip().lower() in ("0", "false", "no", "off"):
        return Backend(None, "switched off by FGRAPHICS_FAST=0")
    try:
        import drjit as dr
        import drjit.detail
    except ImportError as exc:
        return Backend(None, f"drjit is not installed ({exc}); pip install 'fgraphics[fast]'")
    if dr.has_backend(dr.JitBackend.CUDA):
        return Backend("cuda", "CUDA device present")
    major, minor, patch = drjit.detail.llvm_version()
    if major < 0:
        return Backend(None, "drjit found no libLLVM (install Debian's libllvm19, or set DRJIT_LIBLLVM_PATH)")
    if major < MIN_LLVM_MAJOR:
        return Backend(
            None,
            f"libLLVM {major}.{minor}.{patch} aborts drjit kernels; {MIN_LLVM_MAJOR}+ is needed "
            "(apt-get install libllvm19, or point DRJIT_LIBLLVM_PATH at it)",
        )
    if not dr.has_backend(dr.JitBackend.LLVM):
        return Backend(None, f"drjit could not initialise its LLVM backend with libLLVM {major}.{minor}.{patch}")
    return Backend("llvm", f"libLLVM {major}.{minor}.{patch}")


def available() -> tuple[bool, str]:
    """Whether a usable drjit backend exists, and the reason (the backend's description, or why not)."""
    b = backend()
    return bool(b), b.reason


def warn_fallback(function: str) -> None:
    """Warn that ``function`` falls back to the reference."""
    warnings.warn(
        f"fgraphics.fast.{function}: no usable drjit backend ({backend().reason}); using the numpy reference",
        FastPathUnavailable,
        stacklevel=3,
    )


def array_types():
    """(Float64, Array3f64) of the selected backend; call only when :func:`backend` is usable."""
    b = backend()
    if b.name == "cuda":
        from drjit.cuda import Array3f64, Float64
    else:
        from drjit.llvm import Array3f64, Float64
    return Float64, Array3f64
