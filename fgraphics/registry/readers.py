"""How the answer of an item's public function is read into the quantity the registry compares.

Where an item's reference is a registry adapter (a rigid motion as (R, t), one array out of a tuple), a
``--subject`` is called like the public function instead, and one of these reads its answer — accepting the forms
a person would return (a transform object, an (R, t) pair, a 4 × 4 matrix).
"""

from __future__ import annotations

from typing import Any

import numpy as np


def rigid_parts(value: Any, inputs: dict | None = None) -> tuple[np.ndarray, np.ndarray]:
    """(R, t) of a rigid motion given as an object with ``.R`` and ``.t`` (or ``.transform``, an ICP result), an
    (R, t) pair, or a 4 × 4 homogeneous matrix."""
    value = getattr(value, "transform", value)
    if hasattr(value, "R") and hasattr(value, "t"):
        return np.asarray(value.R, dtype=np.float64), np.asarray(value.t, dtype=np.float64)
    if isinstance(value, (tuple, list)) and len(value) == 2:
        return np.asarray(value[0], dtype=np.float64), np.asarray(value[1], dtype=np.float64)
    M = np.asarray(value, dtype=np.float64)
    if M.shape == (4, 4):
        return M[:3, :3], M[:3, 3]
    raise ValueError(f"expected a rigid motion (.R and .t, an (R, t) pair or a 4 × 4 matrix), got {type(value).__name__}")


def first(value: Any, inputs: dict | None = None) -> Any:
    """The first part of a tuple answer (the points of ``(points, normals)``), or the answer itself."""
    return value[0] if isinstance(value, tuple) else value


def last_positions(value: Any, inputs: dict | None = None) -> np.ndarray:
    """The final positions ``(n, 3)`` of a simulation answered as (positions over time, ...) or as the positions
    over time alone ``(steps + 1, n, 3)``."""
    positions = np.asarray(value[0] if isinstance(value, tuple) else value, dtype=np.float64)
    return positions[-1] if positions.ndim == 3 else positions


def path_points(value: Any, inputs: dict | None = None) -> np.ndarray:
    """The points of a geodesic answered as an object with ``.x`` or as the points ``(n, 3)``."""
    return np.asarray(getattr(value, "x", value), dtype=np.float64)


def face_flags(value: Any, inputs: dict) -> np.ndarray:
    """A 0/1 flag per face from the intersecting face pairs ``(k, 2)`` (or the flags themselves)."""
    a = np.asarray(value)
    flags = np.zeros(len(inputs["F"]))
    if a.ndim == 1 and len(a) == len(inputs["F"]):
        return a.astype(np.float64)
    flags[a.reshape(-1).astype(np.int64)] = 1.0
    return flags


def edge_set(value: Any, inputs: dict | None = None) -> np.ndarray:
    """Edges answered as index pairs in any order and orientation (an array, a list or a set of pairs), as the
    sorted unique rows {i, j}, i < j."""
    a = np.asarray([tuple(e) for e in value] if isinstance(value, (set, frozenset)) else value)
    if a.size and (a.ndim != 2 or a.shape[-1] != 2 or not np.issubdtype(a.dtype, np.integer)):
        raise ValueError(f"expected edges as a (k, 2) int array, got {a.dtype} of shape {a.shape}")
    return np.unique(np.sort(a.reshape(-1, 2).astype(np.int64), axis=1), axis=0).reshape(-1, 2)


def index_set(value: Any, inputs: dict | None = None) -> np.ndarray:
    """Indices answered in any order (an array, a list or a set), or as a boolean mask, as the sorted unique
    indices."""
    a = np.asarray(sorted(value) if isinstance(value, (set, frozenset)) else value)
    if a.dtype == bool:
        return np.flatnonzero(a)
    if a.size and (a.ndim != 1 or not np.issubdtype(a.dtype, np.integer)):
        raise ValueError(f"expected indices as a 1-D int array, got {a.dtype} of shape {a.shape}")
    return np.unique(a.astype(np.int64))
