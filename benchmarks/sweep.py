"""Growth curves: ``python -m benchmarks --sweep [--json FILE] [--plot FILE] [--only NAME ...] [--quick]``.

Each sweep times the same work at sizes spanning at least 100× — the mesh kernels (L, M, K, H) on bumpy tori of
10⁴ to 2.6·10⁶ faces, ten ICP iterations on 3·10³ to 3·10⁵ points, quaternion rotation and DQS on 10⁴ to 10⁷
vectors and 10³ to 10⁶ vertices, the numpy path tracer from 12² to 128² pixels — ours (reference and fast path)
and the anchors, with the peak memory of one call (:func:`benchmarks._memory.peak_bytes`). Per implementation, the
time's and the memory's exponent (the slope of a least-squares line through log size and log seconds, over the
sizes that take ≥ 2 ms) and the largest size whose memory, extrapolated along that slope from the largest size
measured, fits in 24 GiB. The results go to ``benchmarks/results/sweep.json`` (``{"sweeps": [rows], "fits":
[…], machine, date, commit, versions}``) and, with ``--plot``, to a log–log figure.

A time is the fastest of ``runs`` calls (default 3) after a warm-up call at the smallest size: the sweep shows how
cost grows, so the floor of each size is what it compares.
"""

from __future__ import annotations

import argparse
import sys
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Callable

import numpy as np

from . import Implementation, requires
from ._memory import peak_bytes
from .provenance import write_record

RESULTS = Path(__file__).parent / "results" / "sweep.json"
MEMORY_LIMIT = 24 * 2**30


@dataclass(frozen=True)
class Sweep:
    name: str
    unit: str
    sizes: tuple[int, ...]
    case: Callable[[int], tuple[tuple, tuple[Implementation, ...]]]  # size → (arguments, implementations)
    available: Callable[[], tuple[bool, str]] = lambda: (True, "")


def _torus(faces: int):
    from fgraphics.mesh import generate

    nv = max(8, int(round(np.sqrt(faces / 4))))
    return generate.bumpy_torus(max(8, faces // (2 * nv)), nv)


def _mesh(kernel: str):
    from . import mesh

    bench = next(b for b in mesh.BENCHMARKS if b.name == kernel)
    keep = tuple(i for i in bench.implementations if i.name in ("libigl", "fgraphics", "fgraphics.fast"))
    return Sweep(kernel, "faces", (10_000, 40_000, 160_000, 640_000, 2_560_000),
                 lambda size: (_torus(size), keep), requires("igl"))


def _icp_case(points: int):
    from . import icp

    V, F = _torus(2 * points)
    keep = tuple(i for i in icp.implementations() if i.name in ("open3d", "fgraphics", "fgraphics.fast"))
    return (V, F, icp.moved(V)), keep


def _rotate_case(n: int):
    from . import rotations

    keep = tuple(i for i in rotations.BENCHMARKS[0].implementations if "float32" not in i.name)
    return rotations.setup(n), keep


def _dqs_case(n: int):
    from . import blending

    bench = next(b for b in blending.BENCHMARKS if b.name == "dqs_skinning_4_bones")
    keep = tuple(i for i in bench.implementations if i.name in ("libigl-2.5.1 dqs", "fgraphics", "fgraphics.fast"))
    return blending.setup_skinning(4, n)(), keep


def _render_case(pixels: int):
    from . import render_cornell

    side = int(round(np.sqrt(pixels)))
    return (), (Implementation("mitsuba", "anchor", render_cornell.mitsuba_renderer({"type": "path", "max_depth": 5}, side, 4),
                               render_cornell.available),
                Implementation("fgraphics", "ours", render_cornell.numpy_renderer(5, side, 4), requires("mitsuba")))


SWEEPS = (
    _mesh("cotangent_laplacian"), _mesh("mass_voronoi"), _mesh("gaussian_curvature"), _mesh("mean_curvature"),
    Sweep("icp_iteration", "points", (3_000, 10_000, 30_000, 100_000, 300_000), _icp_case),
    Sweep("rotate_vectors", "vectors", (10_000, 100_000, 1_000_000, 10_000_000), _rotate_case),
    Sweep("dqs_skinning_4_bones", "vertices", (1_000, 10_000, 100_000, 1_000_000), _dqs_case),
    Sweep("render_cornell_numpy", "pixels (4 spp)", (144, 576, 2_304, 9_216, 16_384), _render_case),
)


def measure(sweep: Sweep, runs: int = 3, sizes=None) -> list[dict]:
    ok, why = sweep.available()
    if not ok:
        print(f"  {sweep.name}: skipped ({why})", file=sys.stderr)
        return []
    rows, warmed = [], set()
    for size in sizes or sweep.sizes:
        args, implementations = sweep.case(size)
        for impl in implementations:
            ok, why = impl.available()
            if not ok:
                print(f"  {sweep.name}: {impl.name} skipped ({why})", file=sys.stderr)
                continue
            if impl.name not in warmed:
                impl.run(*args)
                warmed.add(impl.name)
            if impl.timed is not None:
                seconds = min(impl.timed(*args) for _ in range(runs))
                peak = None
            else:
                calls = []
                for _ in range(runs):
                    start = time.perf_counter()
                    impl.run(*args)
                    calls.append(time.perf_counter() - start)
                seconds, peak = min(calls), peak_bytes(impl.run, *args)
            rows.append({"sweep": sweep.name, "unit": sweep.unit, "size": size, "implementation": impl.name,
                         "role": impl.role, "seconds": seconds, "peak_memory_bytes": peak})
            memory = f"  peak {peak / 2**20:8.1f} MiB" if peak is not None else ""
            print(f"{sweep.name:22} {size:>10,} {sweep.unit:8} {impl.name:18} {seconds * 1e3:10.2f} ms{memory}")
    return rows


def _slope(x, y):
    x, y = np.log(np.asarray(x, float)), np.log(np.asarray(y, float))
    return float(np.polyfit(x, y, 1)[0]) if len(x) >= 2 else None


def fits(rows: list[dict]) -> list[dict]:
    """Per sweep and implementation: the time and memory exponents, and the largest size that fits in 24 GiB."""
    out = []
    for key in dict.fromkeys((r["sweep"], r["implementation"]) for r in rows):
        mine = sorted((r for r in rows if (r["sweep"], r["implementation"]) == key), key=lambda r: r["size"])
        timed = [r for r in mine if r["seconds"] >= 2e-3]
        with_memory = [r for r in mine if r["peak_memory_bytes"]]
        memory_exponent = _slope([r["size"] for r in with_memory[-3:]],
                                 [r["peak_memory_bytes"] for r in with_memory[-3:]]) if len(with_memory) >= 2 else None
        largest = None
        if memory_exponent and memory_exponent > 0.3:
            last = with_memory[-1]
            largest = int(last["size"] * (MEMORY_LIMIT / last["peak_memory_bytes"]) ** (1 / memory_exponent))
        out.append({"sweep": key[0], "implementation": key[1], "role": mine[0]["role"],
                    "sizes": [mine[0]["size"], mine[-1]["size"]],
                    "time_exponent": _slope([r["size"] for r in timed], [r["seconds"] for r in timed])
                    if len(timed) >= 2 else None,
                    "memory_exponent": memory_exponent, "largest_size_in_24_GiB": largest})
    return out


def plot(rows: list[dict], fitted: list[dict], path: str | Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    names = list(dict.fromkeys(r["sweep"] for r in rows))
    columns = 4
    fig, axes = plt.subplots((len(names) + columns - 1) // columns, columns, figsize=(16, 4 * len(names) / columns
                                                                                       + 0.5), squeeze=False)
    slopes = {(f["sweep"], f["implementation"]): f["time_exponent"] for f in fitted}
    for ax, name in zip(axes.flat, names):
        mine = [r for r in rows if r["sweep"] == name]
        for impl in dict.fromkeys(r["implementation"] for r in mine):
            points = sorted((r["size"], r["seconds"]) for r in mine if r["implementation"] == impl)
            slope = slopes.get((name, impl))
            label = f"{impl} (slope {slope:.2f})" if slope is not None else impl
            ax.loglog(*zip(*points), "o-", label=label)
        ax.set_title(name)
        ax.set_xlabel(mine[0]["unit"])
        ax.set_ylabel("seconds")
        ax.legend(fontsize=7)
        ax.grid(True, which="both", alpha=0.3)
    for ax in list(axes.flat)[len(names):]:
        ax.set_axis_off()
    fig.tight_layout()
    fig.savefig(path, dpi=80)
    plt.close(fig)


def main(argv=None) -> int:
    p = argparse.ArgumentParser(prog="python -m benchmarks --sweep", description=__doc__)
    p.add_argument("--json", default=str(RESULTS), metavar="FILE", help=f"where to write the results ({RESULTS})")
    p.add_argument("--plot", metavar="FILE", help="also draw the log–log figure (matplotlib)")
    p.add_argument("--only", nargs="+", action="extend", metavar="NAME", help="run only these sweeps")
    p.add_argument("--runs", type=int, default=3, help="calls per size; the fastest is kept (default 3)")
    p.add_argument("--quick", action="store_true", help="the three smallest sizes of each sweep (a smoke run)")
    args = p.parse_args(argv)
    sweeps = SWEEPS
    if args.only:
        unknown = set(args.only) - {s.name for s in SWEEPS}
        if unknown:
            p.error(f"--only: unknown sweep(s) {', '.join(sorted(unknown))}; have {', '.join(s.name for s in SWEEPS)}")
        sweeps = [s for s in SWEEPS if s.name in args.only]
    rows = []
    for sweep in sweeps:
        rows += measure(sweep, args.runs, sweep.sizes[:3] if args.quick else None)
    fitted = fits(rows)
    for f in fitted:
        exponent = "–" if f["time_exponent"] is None else f"{f['time_exponent']:.2f}"
        print(f"{f['sweep']:22} {f['implementation']:18} time ∝ n^{exponent}  largest in 24 GiB: "
              f"{f['largest_size_in_24_GiB'] or '–'}")
    write_record(args.json, {"sweeps": rows, "fits": fitted})
    if args.plot:
        plot(rows, fitted, args.plot)
        print(f"wrote {args.plot}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
