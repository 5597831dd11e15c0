"""Run the benchmarks and write ``benchmarks/results/latest.json``; ``--sweep`` runs the growth curves instead
(:mod:`benchmarks.sweep`)."""

from __future__ import annotations

import os

# OpenBLAS's worker threads spin for ~2²⁸ cycles after each BLAS call, taking both cores from drjit's thread pool
# when a fast path runs next (measured: the fast DQS 2.4 ms alone, 6 ms after the reference's matmuls); spinning
# 2⁴ cycles keeps BLAS multithreaded without that. Read when OpenBLAS loads, so before numpy is imported.
os.environ.setdefault("OPENBLAS_THREAD_TIMEOUT", "4")

import argparse  # noqa: E402
import importlib
import pkgutil
import statistics
import sys
import time
from pathlib import Path

from . import Benchmark
from ._memory import peak_bytes
from .provenance import write_record

RESULTS = Path(__file__).parent / "results" / "latest.json"


def discover() -> list[Benchmark]:
    found = []
    for info in pkgutil.iter_modules([str(Path(__file__).parent)]):
        if not info.name.startswith("_"):
            found += list(getattr(importlib.import_module(f"{__package__}.{info.name}"), "BENCHMARKS", ()))
    return found


def measure(bench: Benchmark, runs: int) -> list[dict]:
    ok, why = bench.available()
    if not ok:
        print(f"  {bench.name}: skipped ({why})", file=sys.stderr)
        return []
    anchor = next((impl for impl in bench.implementations if impl.role == "anchor"), None)
    if anchor is not None:  # the ratios are against this anchor or none: never against another library
        ok, why = anchor.available()
        if not ok:
            print(f"  {bench.name}: skipped (its anchor {anchor.name} is missing: {why})", file=sys.stderr)
            return []
    args = bench.setup()
    usable = []
    for impl in bench.implementations:
        ok, why = impl.available()
        if ok:
            usable.append(impl)
        else:
            print(f"  {bench.name}: {impl.name} skipped ({why})", file=sys.stderr)
    outputs = {impl.name: impl.run(*args) for impl in usable}  # warm-up: imports, JIT compilation, caches
    times = {impl.name: [] for impl in usable}
    for round_ in range(runs):
        # alternate, so slow drift of the machine hits every implementation alike, and rotate who goes first.
        # A call runs slower right after another implementation's (measured on this 2-core VM: our mean curvature
        # 550 ms straight after libigl's, 310 ms after our fast path's; the fast DQS 4.1 ms after the reference,
        # 2.4 ms after itself) — so each implementation is called once untimed to settle, and then the median
        # of ``bench.repeats`` back-to-back calls is its time in this round (as an anchor timed inside its own
        # process is measured)
        for impl in usable[round_ % len(usable):] + usable[:round_ % len(usable)]:
            if impl.timed is not None:
                times[impl.name].append(impl.timed(*args))
                continue
            impl.run(*args)
            calls = []
            for _ in range(bench.repeats):
                start = time.perf_counter()
                impl.run(*args)
                calls.append(time.perf_counter() - start)
            times[impl.name].append(statistics.median(calls))
    rows = [
        {"benchmark": bench.name, "size": bench.size, "implementation": impl.name, "role": impl.role,
         "median_s": statistics.median(times[impl.name]), "runs": runs}
        for impl in usable
    ]
    if bench.agreement is not None and anchor in usable:
        for row, impl in zip(rows, usable):
            if impl.role == "ours":
                error = float(bench.agreement(outputs[impl.name], outputs[anchor.name], args))
                row["agreement"] = {"anchor": anchor.name, "difference": error,
                                    "tolerance": bench.agreement_tolerance,
                                    "agrees": bool(error <= bench.agreement_tolerance)}
    if bench.memory:
        for row, impl in zip(rows, usable):
            peak = None if impl.timed is not None else peak_bytes(impl.run, *args)  # not another process's
            if peak is not None:
                row["peak_memory_bytes"] = peak
    return rows


def main(argv=None) -> int:
    argv = sys.argv[1:] if argv is None else list(argv)
    if "--sweep" in argv:  # growth curves: benchmarks/sweep.py
        from . import sweep

        return sweep.main([a for a in argv if a != "--sweep"])
    p = argparse.ArgumentParser(prog="python -m benchmarks", description=__doc__)
    p.add_argument("--only", nargs="+", action="extend", metavar="NAME", help="run only these benchmarks")
    p.add_argument("--json", default=str(RESULTS), metavar="FILE", help=f"where to write results ({RESULTS})")
    p.add_argument("--runs", type=int, default=7, help="timed runs per implementation (at least 5; default 7)")
    p.add_argument("--sweep", action="store_true", help="run the growth curves instead (see --sweep --help)")
    p.add_argument("--backend", choices=("auto", "llvm", "cuda"), default=None,
                   help="the drjit backend of the fast paths (default: FGRAPHICS_BACKEND, else auto: CUDA where a "
                        "device is present); where it is unusable the drjit fast paths are skipped, with why")
    args = p.parse_args(argv)
    if args.runs < 5:
        p.error("--runs: at least 5 timed runs are needed for a median worth quoting")
    if args.backend is not None:
        from fgraphics import fast

        os.environ["FGRAPHICS_BACKEND"] = args.backend
        fast.backend.cache_clear()
    benches = discover()
    if args.only:
        unknown = set(args.only) - {b.name for b in benches}
        if unknown:
            p.error(f"--only: unknown benchmark(s) {', '.join(sorted(unknown))}; have {', '.join(b.name for b in benches)}")
        benches = [b for b in benches if b.name in args.only]
    results, skipped = [], []
    for bench in benches:
        rows = measure(bench, args.runs)
        results += rows
        if not rows:
            skipped.append(bench.name)
        anchor = next((r for r in rows if r["role"] == "anchor"), None)  # the first anchor listed (measure checks)
        for r in rows:
            ratio = (f"  {r['median_s'] / anchor['median_s']:.2f}x the time of {anchor['implementation']}"
                     if anchor and r is not anchor else "")
            memory = ""
            if "peak_memory_bytes" in r:
                memory = f"  peak {r['peak_memory_bytes'] / 2**20:7.1f} MiB"
                if anchor and r is not anchor and anchor.get("peak_memory_bytes"):
                    memory += f" ({r['peak_memory_bytes'] / anchor['peak_memory_bytes']:.2f}x)"
            agreement = ""
            if "agreement" in r:
                a = r["agreement"]
                agreement = (f"  {'agrees with' if a['agrees'] else 'DISAGREES with'} {a['anchor']}: "
                             f"{a['difference']:.1e} (≤ {a['tolerance']:.0e})")
            print(f"{r['benchmark']:16} n={r['size']:<9} {r['implementation']:16} {r['role']:6} "
                  f"median {r['median_s'] * 1e3:9.2f} ms over {r['runs']} runs{ratio}{memory}{agreement}")
    write_record(args.json, {"results": results, "skipped": skipped})
    disagree = [f"{r['benchmark']}/{r['implementation']}" for r in results
                if "agreement" in r and not r["agreement"]["agrees"]]
    if disagree:
        print(f"these differ from their anchor beyond tolerance: {', '.join(disagree)}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
