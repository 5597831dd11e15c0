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
import importlib
import os
import warnings
from dataclasses import dataclass

import numpy as np

from .. import _validate as v

__all__ = ["Backend", "Batch", "available", "backend", "falls_back_to", "FastPathUnavailable", "MIN_LLVM_MAJOR"]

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


#: Which backend ``FGRAPHICS_BACKEND`` may ask for: ``auto`` (CUDA where a device is present, else LLVM), or one.
BACKEND_CHOICES = ("auto", "llvm", "cuda")


@functools.lru_cache(maxsize=1)
def backend() -> Backend:
    """Probe drjit once per process, without compiling any kernel: CUDA where a device is present, else LLVM on
    the CPU — or the one ``FGRAPHICS_BACKEND`` names (``llvm`` or ``cuda``; unusable: no backend, with why)."""
    if os.environ.get("FGRAPHICS_FAST", "1").strip().lower() in ("0", "false", "no", "off"):
        return Backend(None, "switched off by FGRAPHICS_FAST=0")
    wanted = os.environ.get("FGRAPHICS_BACKEND", "auto").strip().lower() or "auto"
    if wanted not in BACKEND_CHOICES:
        return Backend(None, f"FGRAPHICS_BACKEND={wanted!r}: expected one of {', '.join(BACKEND_CHOICES)}")
    try:
        import drjit as dr
        import drjit.detail
    except ImportError as exc:
        return Backend(None, f"drjit is not installed ({exc}); pip install 'fgraphics[fast]'")
    if wanted != "llvm" and dr.has_backend(dr.JitBackend.CUDA):
        return Backend("cuda", "CUDA device present")
    if wanted == "cuda":
        return Backend(None, "FGRAPHICS_BACKEND=cuda, but drjit finds no CUDA device")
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


def falls_back_to(reference_function):
    """Decorator of a fast function: when no drjit backend is usable, warn (:class:`FastPathUnavailable`) and
    return ``reference_function`` of the same arguments (less the fast path's own ``precision``)."""

    def decorate(fast_function):
        @functools.wraps(fast_function)
        def run(*args, **kwargs):
            precision = kwargs.get("precision", "float64")
            if precision not in ("float64", "float32"):
                raise ValueError(f"precision: expected 'float64' or 'float32', got {precision!r}")
            if backend():
                return fast_function(*args, **kwargs)
            warnings.warn(
                f"{fast_function.__module__}.{fast_function.__name__}: no usable drjit backend "
                f"({backend().reason}); using the numpy reference",
                FastPathUnavailable,
                stacklevel=2,
            )
            kwargs.pop("precision", None)
            return reference_function(*args, **kwargs)

        return run

    return decorate


class Batch:
    """Moves (lead..., k) numpy arrays in and out of drjit: the kernel gathers each component from the flat
    array-of-structures buffer (no transposed copy on the way in); its output columns come back as numpy's
    (lead..., k) layout."""

    def __init__(self, precision: str, *arrays):
        module = importlib.import_module(f"drjit.{backend().name}")
        self.Float = module.Float64 if precision == "float64" else module.Float
        self.dtype = np.float64 if precision == "float64" else np.float32
        self.lead = np.broadcast_shapes(*(np.shape(a)[:-1] for a in arrays))
        self.n = int(np.prod(self.lead, dtype=np.int64))
        self.index = module.UInt32 if self.n < 2**32 // 8 else module.UInt64
        import drjit as dr

        self.i = dr.arange(self.index, self.n)

    def columns(self, a, name: str, width: int):
        """The components of ``a`` (shape checked here; values are checked in the kernel)."""
        import drjit as dr

        a = v.vectors(a, name, width, finite=False)
        if a.ndim == 1 and self.lead:  # one vector for every row: its components broadcast in the kernel
            return [dr.opaque(self.Float, float(x)) for x in a]  # (opaque: a kernel input, so kernels are reused)
        flat = np.ascontiguousarray(np.broadcast_to(a, self.lead + (width,)), dtype=self.dtype).reshape(-1)
        buffer = self.Float(flat)
        return [dr.gather(self.Float, buffer, self.i * width + k) for k in range(width)]

    def result(self, columns, ok=True) -> np.ndarray | None:
        """The outputs as a (lead..., k) float64 array, or None when the in-kernel check ``ok`` failed."""
        out = self.results([columns], ok)
        return None if out is None else out[0]

    def results(self, groups, ok=True) -> list[np.ndarray] | None:
        """Several outputs in one kernel: each group of k columns becomes a (lead..., k) array; a group given as a
        single drjit array (not a list) becomes a (lead...) array.

        Every column and ``ok`` are evaluated together — one kernel — and the columns interleaved afterwards in
        numpy: scattering them into one buffer inside the kernel made drjit run the whole kernel once per scatter
        (each scatter into the buffer a pending scatter had dirtied evaluated it first)."""
        import drjit as dr

        ok = ok if not isinstance(ok, bool) else dr.full(dr.mask_t(self.Float), ok, self.n)
        groups = [(list(g), True) if isinstance(g, (list, tuple)) else ([g], False) for g in groups]
        dr.eval(ok, *(c for columns, _ in groups for c in columns))
        if not bool(dr.all(ok)):
            return None
        out = []
        for columns, vector in groups:
            stacked = np.stack([np.asarray(c, dtype=np.float64) for c in columns], -1)
            out.append(stacked.reshape(self.lead + ((len(columns),) if vector else ())))
        return out
