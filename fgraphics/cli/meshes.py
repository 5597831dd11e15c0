"""``fgraphics mesh | icp | horn | mls``: meshes and point sets of §1.6, §2.1 and §2.2, in float64 with the
reference.

A mesh is a file (OBJ, PLY, OFF, STL: the ``mesh`` extra) or a built-in solid: ``tetrahedron``, ``cube``,
``octahedron``, ``icosahedron``, ``dodecahedron`` (inscribed in the unit sphere), ``sphere[:RINGS,SEGMENTS]``
(a UV sphere, default 16,32), ``torus[:R,r[,NU,NV]]`` (default 2,1,32,16) or ``bumpy-torus``. Points are a text
file of three numbers per line or any mesh file's vertices.
"""

from __future__ import annotations

import csv
import io
import json
import re
import sys

import numpy as np

from . import answers, expressions

__all__ = ["add_parser", "mesh", "points", "mesh_answer", "per_vertex", "icp_answer", "horn_answer", "mls_answer",
           "SOLIDS"]

SOLIDS = ("tetrahedron", "cube", "octahedron", "icosahedron", "dodecahedron", "sphere", "torus", "bumpy-torus")
_FORMS = {"sphere": "sphere:RINGS,SEGMENTS (e.g. sphere:16,32)", "torus": "torus:R,r[,NU,NV] (e.g. torus:2,1,32,16)"}


def _numbers(text: str, name: str, kinds: list[type], least: int) -> list:
    parts = text.split(",")
    if not least <= len(parts) <= len(kinds) or not all(p.strip() for p in parts):
        raise ValueError(f"{name}: expected {_FORMS[name]}, got {name}:{text}")
    out = []
    for part, kind in zip(parts, kinds):
        value = answers.to_float(expressions.parse_number(part), name)
        if kind is int:
            if value != int(value):
                raise ValueError(f"{name}: expected whole numbers of vertices, got {part.strip()}")
            value = int(value)
        out.append(value)
    return out


def mesh(source: str):
    """(V, F) of a mesh file or a built-in solid (see the module's description)."""
    from ..mesh import generate
    from ..mesh import io as mesh_io

    name, _, parameters = source.partition(":")
    if name in generate.PLATONIC and not parameters:
        return generate.platonic(name)
    if name == "sphere":
        n, m = _numbers(parameters, "sphere", [int, int], 2) if parameters else (16, 32)
        return generate.uv_sphere(1.0, n, m)
    if name == "torus":
        values = _numbers(parameters, "torus", [float, float, int, int], 2) if parameters else []
        return generate.torus(*values)
    if name == "bumpy-torus" and not parameters:
        return generate.bumpy_torus()
    if ":" in source or "." not in source:
        raise ValueError(f"mesh: expected a file or one of {', '.join(SOLIDS)}, got {source!r}"
                         f"{expressions.suggest(name, SOLIDS)}")
    return mesh_io.load_mesh(source)


def points(source: str) -> np.ndarray:
    """The points of a file (text or mesh vertices) or of a built-in solid."""
    from ..mesh import io as mesh_io

    name = source.partition(":")[0]
    if name in SOLIDS:
        return mesh(source)[0]
    X = mesh_io.load_points(source)
    if len(X) == 0:
        raise ValueError(f"{source}: no points in the file")
    return X


def mesh_answer(source: str) -> dict[str, dict]:
    """Counts, χ, genus, manifoldness, the Gauss–Bonnet total Σ Θ, and the range of the discrete H and K.

    Notes: Definition 2.1.3 and §1.6.1.
    """
    from ..mesh import curvature, topology

    V, F = mesh(source)
    report = topology.is_manifold(V, F)
    n = answers.numeric_entry
    out = {"vertices": n(len(V), label="V"), "faces": n(len(F), label="F"),
           "edges": n(len(topology.edges(F)), label="E"),
           "euler_characteristic": n(topology.euler_characteristic(F), label="χ = V − E + F"),
           "boundary_loops": n(len(topology.boundary_loops(F)), label="boundary loops"),
           "manifold": {"exact": "yes" if report.is_manifold else "no: " + "; ".join(report.reasons),
                        "value": float(report.is_manifold), "label": "manifold"}}
    if report.is_manifold:
        out["genus"] = n(topology.genus(F), label="g")
        defect = curvature.angle_defect(V, F)
        out["total_gaussian_curvature"] = n(np.sum(defect), label="Σ Θ (= 2πχ when closed)")
        H = curvature.mean_curvature(V, F)
        K = curvature.gaussian_curvature(V, F)
        out["H_min_max"] = n([H.min(), H.max()], label="min, max H")
        out["K_min_max"] = n([K.min(), K.max()], label="min, max K")
    return out


PER_VERTEX = ("x", "y", "z", "angle_defect", "area", "H", "K", "boundary")
#: what the per-vertex table says of its boundary vertices
BOUNDARY_NOTE = ("{count} boundary vertex(es) (boundary = 1): their angle_defect is π − Σθ, the Gauss–Bonnet "
                 "boundary rule (docs/conventions.md), and K = angle_defect / area there")


def per_vertex(source: str) -> dict[str, list]:
    """Per vertex: position, angle defect Θ (2π − Σ angles; the boundary rule of Gauss–Bonnet), Voronoi area A,
    the discrete mean curvature H = ‖Δx‖/2 signed, K = Θ/A, and 1 on the boundary (else 0).

    Notes: §1.6.1 (discrete Gaussian curvature) and the cotangent Laplacian's H (§1.6).
    """
    from ..mesh import curvature, laplacian, topology

    V, F = mesh(source)
    edges, vertices = topology.non_manifold_edges(F), topology.non_manifold_vertices(F)
    if len(edges) or len(vertices):  # the quantities are local: self-intersections elsewhere do not matter
        raise ValueError(f"--per-vertex needs manifold edges and vertices: {len(edges)} non-manifold edge(s), "
                         f"{len(vertices)} non-manifold vertex(es)")
    on_boundary = np.zeros(len(V))
    on_boundary[topology.boundary_vertices(F)] = 1
    columns = [V[:, 0], V[:, 1], V[:, 2], curvature.angle_defect(V, F), laplacian.vertex_areas(V, F),
               curvature.mean_curvature(V, F), curvature.gaussian_curvature(V, F), on_boundary]
    return {name: np.asarray(c, dtype=np.float64).tolist() for name, c in zip(PER_VERTEX, columns)}


def icp_answer(source: str, target: str, *, weights: str = "notes", method: str = "point-to-point",
               max_iterations: int = 100) -> dict[str, dict]:
    """ICP of two point sets or meshes: the motion source → target, the last error, iterations.

    Notes: §2.2.1 and Theorem 2.2.1.
    """
    from .. import icp
    from ..mesh import normals

    VS = points(source)
    options = {"weights": weights, "method": method, "max_iterations": max_iterations}
    if method == "point-to-plane":
        VT, FT = mesh(target)
        options["target_normals"] = normals.vertex_normals(VT, FT)
    else:
        VT = points(target)
    result = icp.icp(VS, VT, **options)
    return {"R": answers.numeric_entry(result.transform.R, label="R", matrix=True),
            "t": answers.numeric_entry(result.transform.t, label="t"),
            "error": answers.numeric_entry(result.errors[-1], label="Σ w ‖R p + t − q‖² / Σ w"),
            "iterations": answers.numeric_entry(result.iterations, label="iterations"),
            "stopped": {"exact": result.reason, "value": float(result.converged), "label": "converged"}}


def horn_answer(source: str, target: str, *, weights: str | None = None) -> dict[str, dict]:
    """Horn's closed form for known correspondences: row i of ``source`` goes to row i of ``target``; the
    rotation as R and as the unit quaternion, t, and the residual.

    Notes: Theorem 2.2.1 (t = q̄ − R p̄, not the notes' R p̄ − q̄: E2.2-1).
    """
    from .. import icp

    P, Q = points(source), points(target)
    if P.shape != Q.shape:
        raise ValueError(f"horn pairs row i of the first file with row i of the second: {len(P)} and {len(Q)} points")
    w = None if weights is None else answers.floats(weights, len(P), "--weights")
    T = icp.horn(P, Q, w)
    from .. import quaternion

    return {"R": answers.numeric_entry(T.R, label="R", matrix=True),
            "q": answers.numeric_entry(quaternion.quaternion_from_matrix(T.R), label="q (q0 ≥ 0)"),
            "t": answers.numeric_entry(T.t, label="t = q̄ − R p̄"),
            "error": answers.numeric_entry(icp.registration_error(T.R, T.t, P, Q, w), label="Σ w ‖R p + t − q‖²")}


def mls_answer(source: str, point: str, h: str, *, degree: int = 2) -> dict[str, dict]:
    """The MLS projection F(r) of a point r onto the point-set surface of a file's (or a solid's) points: the
    projected point, the reference plane's normal (sign arbitrary), the distance moved and the residual
    ‖F(F(r)) − F(r)‖ of the projection property.

    Notes: Definition 2.1.4 and §2.1.4 (Gaussian weights θ(d) = exp(−d²/h²), a bivariate polynomial of ``degree``).
    """
    from .. import pointset

    P = points(source)
    r = answers.floats(point, 3, "--point")
    width = answers.to_float(expressions.parse_number(h), "--h")
    projected, normal = pointset.mls_project(P, r, width, degree=degree)
    again, _ = pointset.mls_project(P, projected, width, degree=degree)
    n = answers.numeric_entry
    return {"projected": n(projected, label="F(r)"), "normal": n(normal, label="n (sign arbitrary)"),
            "distance": n(np.linalg.norm(projected - r), label="‖F(r) − r‖"),
            "projection_residual": n(np.linalg.norm(again - projected), label="‖F(F(r)) − F(r)‖")}


EXAMPLES = {
    "mesh": """\
examples:
  fgraphics mesh icosahedron --expect euler_characteristic=2 --expect total_gaussian_curvature=4pi
  fgraphics mesh torus:2,1,32,16 --expect genus=1
  fgraphics mesh octahedron --per-vertex                      angle defect, area, H, K of each vertex
  fgraphics mesh model.obj --per-vertex --csv                CSV of each vertex of a mesh file""",
    "icp": """\
examples:
  fgraphics icp scan.ply model.obj
  fgraphics icp scan.ply model.obj --method point-to-plane --max-iterations 30""",
    "horn": """\
examples:
  fgraphics horn P.txt Q.txt                         row i of P.txt goes to row i of Q.txt (three numbers a line)
  fgraphics horn P.txt Q.txt --weights 1,1,2,1""",
    "mls": """\
examples:
  fgraphics mls sphere:32,64 --point 0.1,0.2,1.3 --h 0.2
  fgraphics mls points.xyz --point 0,0,1.1 --h 0.3 --degree 1   a point file: three numbers a line""",
}


def per_vertex_checks(table: dict[str, list], expectations: list[str], tolerance: float | None) -> tuple[dict, list]:
    """``--expect`` on the per-vertex table: ``NAME=VALUE`` checks every vertex (and reports the worst),
    ``NAME[i]=VALUE`` vertex i; the rules of :func:`answers.check`. Returns (the entries checked, the checks)."""
    entries, out = {}, []
    for item in expectations:
        name, _, text = item.partition("=")
        match = re.fullmatch(r"\s*(\w+)\s*(?:\[\s*(\d+)\s*\])?\s*", name)
        if not _ or match is None:
            raise ValueError(f"--expect: expected NAME=VALUE or NAME[i]=VALUE, got {item!r}")
        column, index = match.group(1), match.group(2)
        if column not in table:
            raise ValueError(f"--expect: no per-vertex quantity {column!r}{expressions.suggest(column, table)}; "
                             f"--per-vertex answers {', '.join(table)} (NAME for every vertex, NAME[i] for vertex i)")
        values = table[column]
        if index is not None and int(index) >= len(values):
            raise ValueError(f"--expect: {column}[{index}]: the mesh has vertices 0 to {len(values) - 1}")
        vertices = [int(index)] if index is not None else range(len(values))
        rows = {f"{column}[{i}]": {"exact": "—", "value": values[i]} for i in vertices}
        checks = answers.check(rows, [f"{label}={text}" for label in rows], tolerance)
        worst = max(checks, key=lambda c: (not c["ok"], c.get("difference") or 0))
        failed = sum(not c["ok"] for c in checks)
        where = (f"at vertex {index}" if index is not None else
                 f"at every vertex: {failed} of {len(checks)} fail, the worst {worst['name']}" if failed else
                 f"at every vertex ({len(checks)}), the worst {worst['name']}")
        entries.update(rows)
        out.append(worst | {"name": name.strip(), "entry": worst["name"], "where": where, "vertices": len(checks),
                            "failed": failed, "ok": failed == 0})
    return entries, out


def _per_vertex_report(args) -> int:
    table = answers_run(args, lambda: per_vertex(args.source))
    entries, checks = per_vertex_checks(table, args.expect, args.tolerance)
    rows = list(zip(*table.values()))
    count = int(sum(table["boundary"]))
    note = BOUNDARY_NOTE.format(count=count) if count else ""
    if args.json:
        json.dump({"command": "mesh", "per_vertex": table, "checks": checks} | ({"note": note} if note else {}),
                  sys.stdout, indent=2)
        print()
        return 0 if all(c["ok"] for c in checks) else 1
    elif args.csv:
        out = io.StringIO()
        writer = csv.writer(out, lineterminator="\n")
        writer.writerow(PER_VERTEX)
        writer.writerows([[answers.format_number(x) for x in row] for row in rows])
        sys.stdout.write(out.getvalue())
    else:
        print("  ".join(f"{name:>12}" for name in ("vertex",) + PER_VERTEX))
        for i, row in enumerate(rows):
            print("  ".join([f"{i:>12}"] + [f"{x:>12.6g}" for x in row]))
    if note and not args.csv:
        print(f"note: {note}")
    return answers.print_checks(entries, checks)


def answers_run(args, compute):
    """``compute()`` under the budget (float64 work: no exact form to fall back from)."""
    result, _ = answers.answer(args, compute)
    return result


def add_parser(sub) -> None:
    from . import parsers

    me = parsers.command(sub, "mesh", "topology, manifoldness and discrete curvature of a mesh", EXAMPLES["mesh"])
    me.add_argument("source", help="a mesh file (OBJ, PLY, OFF, STL) or a solid: " + ", ".join(SOLIDS))
    me.add_argument("--per-vertex", action="store_true", help="a table of each vertex: " + ", ".join(PER_VERTEX))
    me.add_argument("--csv", action="store_true", help="with --per-vertex: CSV instead of a table (the PASS/FAIL "
                    "lines of --expect follow it)")
    answers.homework_options(me, at=None, names="vertices, faces, edges, euler_characteristic, boundary_loops, "
                             "manifold, genus, total_gaussian_curvature, H_min_max, K_min_max; with --per-vertex "
                             "NAME (every vertex) or NAME[i] (vertex i), NAME one of " + ", ".join(PER_VERTEX),
                             numeric=False,
                             latex=False, seconds=300)
    me.set_defaults(run=lambda a: _per_vertex_report(a) if a.per_vertex else answers.report(
        a, answers_run(a, lambda: mesh_answer(a.source))))
    ic = parsers.command(sub, "icp", "register one point set or mesh onto another (Horn's ICP)", EXAMPLES["icp"])
    ic.add_argument("source", help="the points to move: a point file or a mesh")
    ic.add_argument("target", help="the points to reach (a mesh for point-to-plane: its normals are used)")
    ic.add_argument("--weights", choices=("notes", "uniform"), default="notes",
                    help="correspondence weights: the notes' w = 1 − d/d_max (default) or all 1")
    ic.add_argument("--method", choices=("point-to-point", "point-to-plane"), default="point-to-point",
                    help="the error minimised at each step (default point-to-point, Horn's closed form)")
    ic.add_argument("--max-iterations", type=int, default=100, help="stop after this many iterations (default 100)")
    answers.homework_options(ic, at=None, names="R, t, error, iterations, stopped", numeric=False, latex=False,
                             seconds=300)
    ic.set_defaults(run=lambda a: answers.report(a, answers_run(a, lambda: icp_answer(
        a.source, a.target, weights=a.weights, method=a.method, max_iterations=a.max_iterations))))
    ho = parsers.command(sub, "horn", "Horn's closed form for known correspondences (row i → row i)",
                         EXAMPLES["horn"])
    ho.add_argument("source", help="the points p: a text file of three numbers a line, or a mesh's vertices")
    ho.add_argument("target", help="the points q, in the same order")
    ho.add_argument("--weights", metavar="W1,W2,...", help="one weight per pair (default all 1)")
    answers.homework_options(ho, at=None, names="R, q, t, error", numeric=False, latex=False,
                             seconds=300)
    ho.set_defaults(run=lambda a: answers.report(a, answers_run(a, lambda: horn_answer(a.source, a.target,
                                                                                       weights=a.weights))))
    ml = parsers.command(sub, "mls", "project a point onto the MLS surface of a point set", EXAMPLES["mls"])
    ml.add_argument("source", help="a point or mesh file, or a solid: " + ", ".join(SOLIDS))
    ml.add_argument("--point", required=True, metavar="X,Y,Z", help="the point r to project")
    ml.add_argument("--h", required=True, help="the Gaussian weight's width h (θ(d) = exp(−d²/h²))")
    ml.add_argument("--degree", type=int, default=2, help="degree of the local polynomial (default 2)")
    answers.homework_options(ml, at=None, names="projected, normal, distance, projection_residual", numeric=False,
                             latex=False, seconds=300)
    ml.set_defaults(run=lambda a: answers.report(a, answers_run(a, lambda: mls_answer(a.source, a.point, a.h,
                                                                                      degree=a.degree))))
