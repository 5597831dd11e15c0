"""Comparing an implementation's output with the reference's: the error measure and "undefined" agreement."""

from __future__ import annotations

import dataclasses
from typing import Any

import numpy as np

#: Exceptions by which an implementation may say "undefined here" on an edge case (the reference says ValueError).
UNDEFINED_EXCEPTIONS = (ValueError, ArithmeticError)


def leaves(value: Any) -> list:
    """Flatten tuples, lists, NamedTuples and dataclasses (e.g. a dual number) into array/scalar/None leaves."""
    if isinstance(value, (tuple, list)):
        return [leaf for item in value for leaf in leaves(item)]
    if dataclasses.is_dataclass(value) and not isinstance(value, type):
        return [leaf for f in dataclasses.fields(value) for leaf in leaves(getattr(value, f.name))]
    return [value]


def mixed_error(got: Any, expected: Any) -> float:
    """max |got − expected| / max(1, |expected|) over every leaf; ``inf`` when the shapes or None-ness differ."""
    g, e = leaves(got), leaves(expected)
    if len(g) != len(e):
        return np.inf
    worst = 0.0
    for a, b in zip(g, e):
        if a is None or b is None:
            if a is not b:
                return np.inf
            continue
        a = np.asarray(a, dtype=np.float64)
        b = np.asarray(b, dtype=np.float64)
        if a.shape != b.shape:
            return np.inf
        if a.size == 0:
            continue
        if not (np.all(np.isfinite(a)) and np.all(np.isfinite(b))):
            same = (np.isnan(a) & np.isnan(b)) | (a == b)
            if not np.all(same | (np.isfinite(a) & np.isfinite(b))):
                return np.inf
            keep = np.isfinite(a) & np.isfinite(b)
            a, b = a[keep], b[keep]
            if a.size == 0:
                continue
        worst = max(worst, float(np.max(np.abs(a - b) / np.maximum(1.0, np.abs(b)))))
    return worst


def reports_undefined(value: Any) -> bool:
    """Whether an output marks the quantity as undefined: some leaf is non-finite."""
    for leaf in leaves(value):
        if leaf is None:
            continue
        try:
            a = np.asarray(leaf, dtype=np.float64)
        except (TypeError, ValueError):
            return False
        if not np.all(np.isfinite(a)):
            return True
    return False


def shape_mismatch(got: Any, expected: Any) -> str | None:
    """A one-line description of a structural difference, or None."""
    g, e = leaves(got), leaves(expected)
    if len(g) != len(e):
        return f"expected {len(e)} outputs, got {len(g)}"
    for i, (a, b) in enumerate(zip(g, e)):
        if (a is None) != (b is None):
            return f"output {i}: expected {'None' if b is None else 'an array'}, got {'None' if a is None else 'an array'}"
        if a is not None and np.shape(a) != np.shape(b):
            return f"output {i}: expected shape {np.shape(b)}, got shape {np.shape(a)}"
    return None


def describe(value: Any, limit: int = 400) -> str:
    """Short printable form of an input or output (callables by name, arrays to 6 digits)."""
    if callable(value) and not isinstance(value, np.ndarray):
        name = getattr(value, "__qualname__", None) or repr(value)
        return f"<callable {name}>"
    if isinstance(value, dict):
        text = ", ".join(f"{k}={describe(v, limit)}" for k, v in value.items())
    elif isinstance(value, (tuple, list)) and not isinstance(value, np.ndarray):
        text = "(" + ", ".join(describe(v, limit) for v in value) + ")"
    elif value is None:
        text = "None"
    else:
        text = np.array2string(np.asarray(value), precision=6, separator=", ", threshold=12)
    return text if len(text) <= limit else text[: limit - 3] + "..."
