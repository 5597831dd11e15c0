"""Input checks shared by every public function (layer 0).

Each check converts its argument to a float64 array (or a Python scalar) and raises a ``ValueError`` whose
message names the argument, what was expected and what was given. Reference functions call these first, so bad
input never turns into a silent NaN further down.
"""

from __future__ import annotations

import numbers

import numpy as np

__all__ = [
    "as_array",
    "finite_array",
    "vectors",
    "same_leading_shape",
    "faces",
    "mesh",
    "unit_vectors",
    "unit_norms",
    "positive_scalar",
    "finite_scalar",
    "nonzero_where",
    "describe_index",
]


def _shape_text(shape: tuple[int | None, ...]) -> str:
    return "(" + ", ".join("..." if s is None else str(s) for s in shape) + (",)" if len(shape) == 1 else ")")


def as_array(x, name: str) -> np.ndarray:
    """``x`` as a float64 array; ``ValueError`` naming ``name`` if it is not numeric, or complex with a non-zero
    imaginary part (numpy would drop it with only a warning)."""
    if isinstance(x, np.ndarray) and x.dtype == np.float64:
        return x
    if np.iscomplexobj(x):
        z = np.asarray(x)
        if np.any(z.imag != 0):
            bad = np.argwhere(z.imag != 0)[0]
            raise ValueError(f"{name}: expected real values, got the complex {z[tuple(bad)]} at index "
                             f"{tuple(int(i) for i in bad)}")
        x = z.real
    try:
        a = np.asarray(x, dtype=np.float64)
    except (TypeError, ValueError) as exc:
        raise ValueError(f"{name}: expected a real numeric array, got {type(x).__name__} ({exc})") from None
    return a


def finite_array(x, name: str) -> np.ndarray:
    """``x`` as a float64 array with every entry finite (no NaN, no inf)."""
    a = as_array(x, name)
    if not np.all(np.isfinite(a)):
        bad = np.argwhere(~np.isfinite(a))[0]
        raise ValueError(f"{name}: expected finite values, got {a[tuple(bad)]} at index {tuple(int(i) for i in bad)}")
    return a


def vectors(x, name: str, dim: int | tuple[int, ...] | None = 3, *, finite: bool = True) -> np.ndarray:
    """``x`` as a ``(..., dim)`` float64 array; ``dim=None`` accepts any last axis of length ≥ 1.

    ``dim`` may be a tuple of allowed lengths, e.g. ``(2, 3)``.
    """
    a = finite_array(x, name) if finite else as_array(x, name)
    allowed = (dim,) if isinstance(dim, int) else dim
    if a.ndim == 0 or (allowed is not None and a.shape[-1] not in allowed) or a.shape[-1] == 0:
        want = "(..., n)" if allowed is None else " or ".join(_shape_text((None, d)) for d in allowed)
        raise ValueError(f"{name}: expected shape {want}, got shape {a.shape}")
    return a


def same_leading_shape(**arrays: np.ndarray) -> tuple[int, ...]:
    """Check that the arrays (already ``(..., n)``) agree on their shape; return the leading (batch) shape."""
    items = list(arrays.items())
    first_name, first = items[0]
    for name, a in items[1:]:
        if a.shape != first.shape:
            raise ValueError(
                f"{name}: expected the same shape as {first_name} {first.shape}, got shape {a.shape}"
            )
    return first.shape[:-1]


def faces(f, name: str, n_vertices: int | None = None) -> np.ndarray:
    """``f`` as an ``(n, 3)`` int64 array of vertex indices, each in ``[0, n_vertices)`` when given."""
    a = np.asarray(f)
    if a.ndim != 2 or a.shape[1] != 3:
        raise ValueError(f"{name}: expected shape (n, 3), got shape {a.shape}")
    if a.size and not np.issubdtype(a.dtype, np.integer):
        if not np.all(np.isfinite(a)) or not np.all(a == np.round(a)):
            raise ValueError(f"{name}: expected integer vertex indices, got dtype {a.dtype}")
    a = a.astype(np.int64, copy=False)  # no copy of int64 input (nothing here writes into F)
    if a.size and a.min() < 0:
        raise ValueError(f"{name}: vertex indices must be non-negative, got {a.min()} in face {np.argmin(a) // 3}")
    if n_vertices is not None and a.size and (a.min() < 0 or a.max() >= n_vertices):
        raise ValueError(f"{name}: vertex indices must lie in [0, {n_vertices}), got [{a.min()}, {a.max()}]")
    return a


def mesh(V, F, *, nonempty: bool = True) -> tuple[np.ndarray, np.ndarray]:
    """(V, F) checked: V an ``(n, 3)`` array of finite positions — or ``(n, 2)``, a mesh in the plane, embedded as
    z = 0 — and F ``(m, 3)`` indices into it (at least one face when ``nonempty``)."""
    V = vectors(V, "V", (2, 3))
    if V.ndim != 2:
        raise ValueError(f"V: expected shape (n, 3) or (n, 2), got shape {V.shape}")
    if V.shape[1] == 2:
        V = np.concatenate([V, np.zeros((len(V), 1))], axis=1)
    F = faces(F, "F", len(V))
    if nonempty and len(F) == 0:
        raise ValueError("F: expected at least one face")
    return V, F


def unit_vectors(x, name: str, dim: int = 3, *, atol: float = 1e-9) -> np.ndarray:
    """``(..., dim)`` array of unit vectors: ``| ‖x‖ − 1 | ≤ atol`` for each."""
    a = vectors(x, name, dim)
    unit_norms(np.sqrt(np.einsum("...i,...i->...", a, a)), name, atol=atol)
    return a


def unit_norms(norms: np.ndarray, name: str, *, atol: float = 1e-9) -> None:
    """Raise unless every ``| norm − 1 | ≤ atol``; the message gives the worst norm and where it is."""
    err = np.abs(np.asarray(norms) - 1.0)
    if np.any(err > atol):
        i = np.unravel_index(int(np.argmax(err)), err.shape) if err.ndim else ()
        raise ValueError(
            f"{name}: expected unit norm (tolerance {atol:g}), got norm {float(np.asarray(norms)[i]):.17g}"
            + (f" at index {tuple(int(k) for k in i)}" if i else "")
        )


def finite_scalar(x, name: str) -> float:
    """``x`` as a finite Python float."""
    if isinstance(x, bool) or not isinstance(x, (numbers.Real, np.ndarray, np.generic)):
        raise ValueError(f"{name}: expected a real number, got {type(x).__name__}")
    a = np.asarray(x, dtype=np.float64)
    if a.ndim != 0:
        raise ValueError(f"{name}: expected a scalar, got shape {a.shape}")
    if not np.isfinite(a):
        raise ValueError(f"{name}: expected a finite number, got {float(a)}")
    return float(a)


def positive_scalar(x, name: str) -> float:
    """``x`` as a finite float ``> 0``."""
    v = finite_scalar(x, name)
    if v <= 0:
        raise ValueError(f"{name}: expected a positive number, got {v}")
    return v


def describe_index(index: tuple[int, ...], t=None) -> str:
    """Where in a batch a problem is: ``at t = 0.5`` when the parameter values are known, else the index."""
    if t is not None:
        t_arr = np.asarray(t, dtype=np.float64)
        if t_arr.ndim == 0:
            return f"at t = {float(t_arr)!r}"
        if t_arr.shape and len(index) == t_arr.ndim:
            return f"at t = {float(t_arr[index])!r}"
    return f"at index {index}" if index else "at the given point"


def nonzero_where(ok: np.ndarray, message: str, t=None) -> None:
    """Raise ``ValueError(message + location)`` at the first entry of the boolean array ``ok`` that is False."""
    ok = np.asarray(ok, dtype=bool)
    if not np.all(ok):
        bad = tuple(int(i) for i in np.argwhere(~ok)[0]) if ok.ndim else ()
        raise ValueError(f"{message} {describe_index(bad, t)}")
