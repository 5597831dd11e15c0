"""Mesh files in and out through trimesh (``pip install 'fgraphics[mesh]'``), and pymeshlab's sample meshes.

No hand-written parser, and not libigl's ``read_triangle_mesh`` (it aborts the interpreter on pymeshlab's
``bone.ply``). Files are read with ``process=False``: vertices are neither merged nor reordered, so indices match
the file. Point clouds (a PLY without faces) come back with an empty ``(0, 3)`` face array.
"""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np

from .. import _validate as v

__all__ = ["load_mesh", "load_points", "save_mesh", "sample_mesh_path"]


def _trimesh():
    try:
        import trimesh
    except ImportError as exc:
        raise ImportError("reading mesh files needs trimesh: pip install 'fgraphics[mesh]'") from exc
    return trimesh


def load_mesh(path) -> tuple[np.ndarray, np.ndarray]:
    """(V, F) of a mesh file (OBJ, PLY, STL, OFF, ... — whatever trimesh reads), as float64 and int64 arrays.

    Notes: Definition 2.1.3 (a triangle mesh as vertices and faces). Several objects in one file are concatenated;
    polygons are triangulated by trimesh.

    Parameters
    ----------
    path : str or Path
        A mesh file.

    Returns
    -------
    (V, F) : (n, 3) float64 and (m, 3) int64 arrays.
    """
    path = Path(path)
    if not path.is_file():
        raise ValueError(f"path: no such mesh file {str(path)!r}")
    geometry = _trimesh().load(path, process=False, force="mesh")
    V = v.finite_array(np.asarray(geometry.vertices, dtype=np.float64).reshape(-1, 3), "vertices")
    F = np.asarray(getattr(geometry, "faces", np.zeros((0, 3))), dtype=np.int64).reshape(-1, 3)
    return V, v.faces(F, "faces", len(V))


POINT_SUFFIXES = (".txt", ".xyz", ".csv", ".pts", ".asc")


def load_points(path) -> np.ndarray:
    """The ``(n, 3)`` points of a file: a text file of three numbers per line (``.txt .xyz .csv .pts .asc``,
    separated by spaces or commas, ``#`` comments) or the vertices of any file trimesh reads, faces or not (a
    vertex-only OBJ or PLY is a point cloud).

    Notes: Definition 2.1.4 (a point set).

    Parameters
    ----------
    path : str or Path
        A text point file, or a mesh file whose vertices are taken.

    Returns
    -------
    (n, 3) float64 array.
    """
    path = Path(path)
    if not path.is_file():
        raise ValueError(f"path: no such file {str(path)!r}")
    if path.suffix.lower() in POINT_SUFFIXES:
        text = path.read_text(encoding="utf-8", errors="replace").replace(",", " ")
        try:
            X = np.loadtxt(text.splitlines(), comments="#", ndmin=2)
        except ValueError as exc:
            raise ValueError(f"{path.name}: expected three numbers per line ({exc})") from None
        if X.shape[1] != 3:
            raise ValueError(f"{path.name}: expected three numbers per line, got {X.shape[1]}")
        return v.finite_array(X, path.name)
    geometry = _trimesh().load(path, process=False)
    vertices = getattr(geometry, "vertices", None)
    if vertices is None:  # a scene: every geometry's vertices
        vertices = np.concatenate([np.asarray(g.vertices) for g in geometry.geometry.values()]) if getattr(
            geometry, "geometry", None) else np.zeros((0, 3))
    return v.finite_array(np.asarray(vertices, dtype=np.float64).reshape(-1, 3), path.name)


def save_mesh(path, V, F) -> None:
    """Write (V, F) to ``path``; the format follows the suffix.

    Notes: Definition 2.1.3.

    Parameters
    ----------
    path : str or Path
        The file to write; its suffix picks the format.
    V : (n, 3) array
    F : (m, 3) int array

    Returns
    -------
    None
    """
    V = v.vectors(V, "V", 3)
    F = v.faces(F, "F", len(V))
    _trimesh().Trimesh(V, F, process=False).export(str(path))


def sample_mesh_path(name: str) -> Path:
    """The path of one of pymeshlab's installed sample meshes (``bunny.obj``, ``cow.obj``, ``airplane.obj``,
    ``bone.ply``, ``rangemaps/face000.ply``, ...), located at run time — never copied into this repository.

    Notes: Definition 2.1.3 (test data). ``ValueError`` when pymeshlab or the file is missing.

    Parameters
    ----------
    name : str
        A file name under pymeshlab's ``tests/sample_meshes``.

    Returns
    -------
    Path
        The installed file (``ValueError`` naming the choices if it is not there).
    """
    try:
        import pymeshlab
    except ImportError as exc:
        raise ValueError("sample meshes come with pymeshlab: pip install 'fgraphics[oracles]'") from exc
    folder = Path(os.path.dirname(pymeshlab.__file__)) / "tests" / "sample_meshes"
    path = folder / name
    if not path.is_file():
        found = sorted(str(p.relative_to(folder)) for p in folder.rglob("*") if p.suffix in (".obj", ".ply"))
        raise ValueError(f"name: no sample mesh {name!r} in {folder}; there are {', '.join(found)}")
    return path
