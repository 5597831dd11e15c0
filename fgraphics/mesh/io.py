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


#: the mesh formats read (trimesh's), and the point files of :func:`load_points`
MESH_SUFFIXES = (".obj", ".ply", ".stl", ".off", ".glb", ".gltf")


def _number(word: str) -> float | None:
    try:
        return float(word)
    except ValueError:
        return None


def _obj_triangles(text: str, name: str) -> int:
    """Check an OBJ file line by line — each ``v`` three (or four) finite numbers, each ``f`` at least three
    vertex indices within the file's vertices (1-based, or negative: counted back from the line) — and return the
    triangles it holds (a polygon of k corners is k − 2 of them); ``ValueError`` naming the line at fault."""
    total = sum(1 for line in text.splitlines() if line.split()[:1] == ["v"])
    vertices = triangles = 0
    for number, line in enumerate(text.splitlines(), 1):
        words = line.split("#", 1)[0].split()
        if not words:
            continue
        if words[0] == "v":
            values = [_number(w) for w in words[1:]]
            if len(values) not in (3, 4, 6, 7) or any(x is None or not np.isfinite(x) for x in values):
                raise ValueError(f"{name}, line {number}: a vertex needs three finite numbers, got {line.strip()!r}")
            vertices += 1
        elif words[0] == "f":
            corners = [w.split("/")[0] for w in words[1:]]
            if len(corners) < 3 or not all(c.lstrip("-").isdigit() for c in corners):
                raise ValueError(f"{name}, line {number}: a face needs three or more vertex indices, got "
                                 f"{line.strip()!r}")
            for c in map(int, corners):
                if c == 0 or c > total or c < -vertices:  # negative: counted back from this line
                    raise ValueError(f"{name}, line {number}: vertex index {c} does not exist (the file defines "
                                     f"vertices 1 to {total}; {vertices} before this line)")
            triangles += len(corners) - 2
    return triangles


def _off_triangles(text: str, name: str) -> int:
    """Check an OFF file (the header, then the counted vertices and faces) and return its triangles."""
    lines = [(n, l.split("#", 1)[0].split()) for n, l in enumerate(text.splitlines(), 1)]
    lines = [(n, w) for n, w in lines if w]
    if not lines or lines[0][1][0] != "OFF":
        raise ValueError(f"{name}, line 1: an OFF file starts with 'OFF'")
    header = lines[0][1][1:] or (lines.pop(1)[1] if len(lines) > 1 else [])
    counts = [_number(w) for w in header[:2]]
    if len(counts) < 2 or any(c is None or c < 0 or c != int(c) for c in counts):
        raise ValueError(f"{name}: the OFF header needs the vertex and face counts, got {' '.join(header)!r}")
    n_vertices, n_faces = map(int, counts)
    body = lines[1:]
    if len(body) < n_vertices + n_faces:
        raise ValueError(f"{name}: truncated: the header announces {n_vertices} vertices and {n_faces} faces, "
                         f"the file holds {len(body)} lines of them")
    for n, words in body[:n_vertices]:
        values = [_number(w) for w in words[:3]]
        if len(values) < 3 or any(x is None or not np.isfinite(x) for x in values):
            raise ValueError(f"{name}, line {n}: a vertex needs three finite numbers")
    triangles = 0
    for n, words in body[n_vertices:n_vertices + n_faces]:
        k = _number(words[0])
        corners = [_number(w) for w in words[1:1 + int(k or 0)]]
        if k is None or k < 3 or len(corners) < k or any(c is None or not 0 <= c < n_vertices for c in corners):
            raise ValueError(f"{name}, line {n}: a face needs a count k ≥ 3 and k vertex indices in [0, "
                             f"{n_vertices})")
        triangles += int(k) - 2
    return triangles


def load_mesh(path) -> tuple[np.ndarray, np.ndarray]:
    """(V, F) of a mesh file (OBJ, PLY, STL, OFF, glTF — whatever trimesh reads), as float64 and int64 arrays.

    Notes: Definition 2.1.3 (a triangle mesh as vertices and faces). Several objects in one file are concatenated;
    polygons are triangulated by trimesh. OBJ and OFF files are checked line by line first, so that a damaged file
    (an index beyond the vertices, a truncated list, a NaN) is refused naming the line at fault, and a file whose
    faces do not all load is refused rather than read in part.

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
    suffix = path.suffix.lower()
    if suffix not in MESH_SUFFIXES:
        points = f"; {path.name} looks like a point file (read by `fgraphics mls`)" if suffix in POINT_SUFFIXES \
            else ""
        raise ValueError(f"{path.name}: not a mesh format read here ({', '.join(MESH_SUFFIXES)}){points}")
    expected = None
    if suffix in (".obj", ".off"):
        text = path.read_text(encoding="utf-8", errors="replace")
        expected = (_obj_triangles if suffix == ".obj" else _off_triangles)(text, path.name)
    try:
        geometry = _trimesh().load(path, process=False, force="mesh")
    except (ValueError, IndexError, KeyError, TypeError, AttributeError) as exc:  # trimesh's parse errors
        raise ValueError(f"{path.name}: cannot read it as {suffix[1:].upper()} ({type(exc).__name__}: {exc})") from None
    V = v.finite_array(np.asarray(geometry.vertices, dtype=np.float64).reshape(-1, 3), "vertices")
    F = np.asarray(getattr(geometry, "faces", np.zeros((0, 3))), dtype=np.int64).reshape(-1, 3)
    if expected is not None and len(F) != expected:
        raise ValueError(f"{path.name}: the file holds {expected} triangles but {len(F)} loaded: damaged faces?")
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
