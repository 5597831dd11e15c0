"""The tables of ``docs/benchmarks.md``, generated from results files (never typed by hand):
``python -m benchmarks.report [RESULTS] [--markdown docs/benchmarks.md]`` — the ratio table from a benchmark
record, or the growth table from a sweep record (``benchmarks/results/sweep-recorded.json``).

``RESULTS`` defaults to the committed record ``benchmarks/results/recorded.json`` (``make bench-record`` writes
it: review, then commit). The table goes between the ``<!-- benchmarks:table -->`` and
``<!-- /benchmarks:table -->`` markers of the page, with the record's machine, date, commit and versions.
"""

from __future__ import annotations

import argparse
import json
import re
import sys
from pathlib import Path

RECORDED = Path(__file__).parent / "results" / "recorded.json"
START, END = "<!-- benchmarks:table -->", "<!-- /benchmarks:table -->"
SWEEP_START, SWEEP_END = "<!-- benchmarks:sweep -->", "<!-- /benchmarks:sweep -->"

# what each benchmark must show: time of the reference / of the fast path over the anchor's
TARGETS = {
    "cotangent_laplacian": "≤ 1.2× / ≤ 0.5×",
    "mass_voronoi": "≤ 1.2× / ≤ 0.5×",
    "gaussian_curvature": "≤ 1.2× / ≤ 0.5×",
    "mean_curvature": "≤ 1.2× / ≤ 0.5×",
    "dqs_skinning_4_bones": "≤ 10× / ≤ 1.0×",
    "dqs_skinning_32_bones": "≤ 10× / ≤ 1.0×",
    "slerp": "≤ 1.0× / ≤ 0.2×",
    "icp_iteration": "≤ 2.5× / ≤ 1.0×",
    "icp_iteration_scan": "≤ 2.5× / ≤ 1.0×",
    "render_cornell_depth5": "— / ≤ 1.25× (≥ 0.8× Mitsuba's rate)",
    "render_cornell_depth2": "— / ≤ 1.25× (≥ 0.8× Mitsuba's rate)",
}


def _ms(seconds: float) -> str:
    return f"{seconds * 1e3:.3g} ms" if seconds < 1 else f"{seconds:.3g} s"


def _ratio(row: dict | None, anchor: dict) -> str:
    if row is None:
        return "—"
    text = f"{row['median_s'] / anchor['median_s']:.2f}×"
    if row.get("peak_memory_bytes") and anchor.get("peak_memory_bytes"):
        text += f" (mem {row['peak_memory_bytes'] / anchor['peak_memory_bytes']:.2f}×)"
    return text


def table(record: dict) -> str:
    """The markdown table of one results file: per benchmark, its anchor (the first listed, measured in the same
    run), the reference's and the fast path's time over the anchor's, and the target."""
    rows = record["results"]
    names = list(dict.fromkeys(r["benchmark"] for r in rows))
    versions = ", ".join(f"{k} {v}" for k, v in record.get("versions", {}).items())
    out = [f"Recorded {record.get('date', '?')} on {record.get('machine', '?')} at commit "
           f"{record.get('commit', '?')} ({versions}); medians of {rows[0]['runs'] if rows else '?'} rounds.", "",
           "| benchmark | size | anchor | reference | fast path | other implementations | target (ref / fast) |",
           "| --- | --- | --- | --- | --- | --- | --- |"]
    for name in names:
        mine = [r for r in rows if r["benchmark"] == name]
        anchor = next(r for r in mine if r["role"] == "anchor")
        by_name = {r["implementation"]: r for r in mine}
        reference = None if anchor["implementation"] == "fgraphics" else by_name.get("fgraphics")
        others = [r for r in mine if r is not anchor and r["implementation"] not in ("fgraphics", "fgraphics.fast")]
        if len(others) > 5:  # one row per command (cli_homework): their range
            ratios = [r["median_s"] / anchor["median_s"] for r in others]
            other = f"{len(others)} implementations: {min(ratios):.2f}–{max(ratios):.2f}×"
        else:
            other = "<br>".join(f"{r['implementation']} {_ratio(r, anchor)}" for r in others) or "—"
        out.append(f"| `{name}` | {mine[0]['size']:,} | {anchor['implementation']} {_ms(anchor['median_s'])} | "
                   f"{_ratio(reference, anchor)} | {_ratio(by_name.get('fgraphics.fast'), anchor)} | {other} | "
                   f"{TARGETS.get(name, '—')} |")
    skipped = record.get("skipped", [])
    if skipped:
        out += ["", f"Skipped in this record (anchor or data missing): {', '.join(f'`{s}`' for s in skipped)}."]
    return "\n".join(out)


def sweep_table(record: dict) -> str:
    """The growth table of a sweep record (:mod:`benchmarks.sweep`): per sweep and implementation, the sizes, the
    exponents of time and memory, and the largest size that fits in 24 GiB."""
    versions = ", ".join(f"{k} {v}" for k, v in record.get("versions", {}).items())
    out = [f"Recorded {record.get('date', '?')} on {record.get('machine', '?')} at commit {record.get('commit', '?')} "
           f"({versions}).", "",
           "| sweep | implementation | sizes | time ∝ nᵏ, k = | memory ∝ nᵏ, k = | largest size in 24 GiB |",
           "| --- | --- | --- | --- | --- | --- |"]
    units = {r["sweep"]: r["unit"] for r in record["sweeps"]}
    for f in record["fits"]:
        k_time = "–" if f["time_exponent"] is None else f"{f['time_exponent']:.2f}"
        k_mem = "–" if f["memory_exponent"] is None else f"{f['memory_exponent']:.2f}"
        largest = f"{f['largest_size_in_24_GiB']:.2g}" if f["largest_size_in_24_GiB"] else "–"
        out.append(f"| `{f['sweep']}` | {f['implementation']} | {f['sizes'][0]:,}–{f['sizes'][1]:,} "
                   f"{units[f['sweep']]} | {k_time} | {k_mem} | {largest} |")
    return "\n".join(out)


def update(page: str, record: dict, start: str = START, end: str = END, render=table) -> str:
    """``page`` with its generated section (between ``start`` and ``end``) replaced by ``render(record)``."""
    pattern = re.compile(re.escape(start) + r".*?" + re.escape(end), re.S)
    if not pattern.search(page):
        raise ValueError(f"no {start} … {end} section in the page")
    return pattern.sub(lambda _: f"{start}\n{render(record)}\n{end}", page)


def main(argv=None) -> int:
    p = argparse.ArgumentParser(prog="python -m benchmarks.report", description=__doc__)
    p.add_argument("results", nargs="?", default=str(RECORDED), help=f"a results file ({RECORDED})")
    p.add_argument("--markdown", metavar="PAGE", help="rewrite the generated section of this page")
    args = p.parse_args(argv)
    record = json.loads(Path(args.results).read_text(encoding="utf-8"))
    sweep = "sweeps" in record
    render, start, end = (sweep_table, SWEEP_START, SWEEP_END) if sweep else (table, START, END)
    if args.markdown:
        page = Path(args.markdown)
        page.write_text(update(page.read_text(encoding="utf-8"), record, start, end, render), encoding="utf-8")
        print(f"wrote {page}")
    else:
        print(render(record))
    return 0


if __name__ == "__main__":
    sys.exit(main())
