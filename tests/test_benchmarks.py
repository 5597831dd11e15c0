"""The benchmark harness runs and writes the contract's JSON shape (timings are never asserted)."""

import numpy as np
import pytest

from benchmarks import Benchmark, curve_frames
from benchmarks import __main__ as harness

KEYS = ["benchmark", "size", "implementation", "role", "median_s", "runs"]


def test_measure_gives_one_row_per_usable_implementation():
    full = curve_frames.BENCHMARKS[0]
    small = Benchmark(full.name, 100, lambda: tuple(x[:100] for x in curve_frames.setup()), full.implementations)
    rows = harness.measure(small, runs=5)
    assert rows and all(list(r) == KEYS for r in rows)
    assert {r["role"] for r in rows} <= {"ours", "anchor"} and any(r["role"] == "anchor" for r in rows)
    assert all(r["runs"] == 5 and r["median_s"] > 0 for r in rows)


def test_benchmarks_are_discovered_and_unknown_names_refused(tmp_path):
    assert "curve_frames" in {b.name for b in harness.discover()}
    with pytest.raises(SystemExit):
        harness.main(["--only", "no_such_benchmark", "--json", str(tmp_path / "x.json")])
    with pytest.raises(SystemExit):
        harness.main(["--runs", "3"])


def test_setup_is_the_registry_helix():
    d1, d2, d3 = curve_frames.setup()
    assert d1.shape == (curve_frames.SIZE, 3)
    assert np.allclose(np.linalg.norm(d1[:10], axis=-1), np.sqrt(5.0))


def test_a_benchmark_without_its_data_is_skipped():
    missing = Benchmark("needs_data", 1, lambda: 1 / 0, (), "", lambda: (False, "no sample meshes"))
    assert harness.measure(missing, runs=5) == []


def test_a_benchmark_whose_anchor_is_missing_is_skipped_not_ratioed_against_another():
    from benchmarks import Implementation

    other = Implementation("numpy", "anchor", np.ones)
    missing = Implementation("open3d", "anchor", np.ones, lambda: (False, "open3d is not installed"))
    ours = Implementation("fgraphics", "ours", np.arange)
    assert harness.measure(Benchmark("b", 10, lambda: (10,), (missing, ours, other)), runs=5) == []
    rows = harness.measure(Benchmark("b", 10, lambda: (10,), (other, ours, missing)), runs=5)
    assert [r["implementation"] for r in rows] == ["numpy", "fgraphics"]


def test_the_results_file_says_where_it_comes_from(tmp_path, monkeypatch):
    from benchmarks import Implementation

    tiny = Benchmark("tiny", 10, lambda: (10,), (Implementation("numpy", "anchor", np.ones),
                                                 Implementation("fgraphics", "ours", np.arange)))
    monkeypatch.setattr(harness, "discover", lambda: [tiny])
    out = tmp_path / "r.json"
    assert harness.main(["--only", "tiny", "--json", str(out), "--runs", "5"]) == 0
    data = __import__("json").loads(out.read_text())
    assert {"results", "skipped", "machine", "date", "commit", "versions"} <= set(data)
    assert data["versions"]["numpy"] == np.__version__ and data["results"]


def test_an_answer_that_differs_from_the_anchor_is_recorded_and_fails_the_run(tmp_path, monkeypatch):
    from benchmarks import Implementation

    def difference(ours, anchor, args):
        return float(np.max(np.abs(ours - anchor)))

    anchor_ = Implementation("numpy", "anchor", np.ones)
    same, off = Implementation("fgraphics", "ours", np.ones), Implementation("fgraphics.fast", "ours", np.zeros)
    bench = Benchmark("agree", 10, lambda: (10,), (anchor_, same, off), agreement=difference,
                      agreement_tolerance=1e-12)
    rows = harness.measure(bench, runs=5)
    assert "agreement" not in rows[0]  # the anchor is not compared with itself
    assert rows[1]["agreement"] == {"anchor": "numpy", "difference": 0.0, "tolerance": 1e-12, "agrees": True}
    assert rows[2]["agreement"]["agrees"] is False and rows[2]["agreement"]["difference"] == 1.0
    monkeypatch.setattr(harness, "discover", lambda: [bench])
    assert harness.main(["--only", "agree", "--json", str(tmp_path / "r.json"), "--runs", "5"]) == 1


def test_the_backend_asked_for_is_the_one_the_fast_paths_use_and_the_record_names(tmp_path, monkeypatch):
    from benchmarks import Implementation
    from fgraphics import fast

    monkeypatch.setenv("FGRAPHICS_BACKEND", "auto")  # restored after the test; main sets it from --backend
    fast_row = Implementation("fgraphics.fast", "ours", np.arange, fast.available)
    tiny = Benchmark("tiny", 10, lambda: (10,), (Implementation("numpy", "anchor", np.ones), fast_row))
    monkeypatch.setattr(harness, "discover", lambda: [tiny])
    out = tmp_path / "r.json"
    try:
        assert harness.main(["--only", "tiny", "--json", str(out), "--runs", "5", "--backend", "llvm"]) == 0
        record = __import__("json").loads(out.read_text())
        assert record["fast_backend"] == {"name": fast.backend().name, "reason": fast.backend().reason}
        if not fast.available()[0]:
            pytest.skip(f"no usable LLVM backend here: {fast.available()[1]}")
        assert record["fast_backend"]["name"] == "llvm"
        assert [r["implementation"] for r in record["results"]] == ["numpy", "fgraphics.fast"]
    finally:
        fast.backend.cache_clear()


def test_peak_memory_is_measured_where_asked():
    from benchmarks import Implementation
    from benchmarks._memory import peak_bytes

    peak = peak_bytes(lambda n: np.ones(n), 10**7)  # 80 MB, resident once written
    if peak is None:
        pytest.skip("no /proc/self/clear_refs here")
    assert 75e6 < peak < 120e6
    assert peak_bytes(lambda: None) < 20e6
    bench = Benchmark("memory", 10**6, lambda: (10**6,), (Implementation("numpy", "anchor", np.ones),
                                                          Implementation("fgraphics", "ours", np.arange)), memory=True)
    rows = harness.measure(bench, runs=5)
    assert all(list(r) == [*KEYS, "peak_memory_bytes"] and r["peak_memory_bytes"] > 4e6 for r in rows)


def test_the_report_takes_ratios_against_the_first_anchor_of_each_benchmark():
    from benchmarks import report

    rows = [{"benchmark": "b", "size": 1000, "implementation": "open3d", "role": "anchor", "median_s": 0.2, "runs": 5},
            {"benchmark": "b", "size": 1000, "implementation": "fgraphics", "role": "ours", "median_s": 0.5, "runs": 5},
            {"benchmark": "b", "size": 1000, "implementation": "fgraphics.fast", "role": "ours", "median_s": 0.1,
             "runs": 5},
            {"benchmark": "b", "size": 1000, "implementation": "libigl", "role": "anchor", "median_s": 0.8, "runs": 5},
            {"benchmark": "c", "size": 10, "implementation": "fgraphics", "role": "anchor", "median_s": 2.0, "runs": 5,
             "peak_memory_bytes": 100},
            {"benchmark": "c", "size": 10, "implementation": "fgraphics.fast", "role": "ours", "median_s": 0.5,
             "runs": 5, "peak_memory_bytes": 25}]
    text = report.table({"results": rows, "skipped": ["d"], "date": "2026-12-18", "machine": "m", "commit": "abc",
                         "versions": {"numpy": "2"}})
    assert "| `b` | 1,000 | open3d 200 ms | 2.50× | 0.50× | libigl 4.00× |" in text
    assert "| `c` | 10 | fgraphics 2 s | — | 0.25× (mem 0.25×) | — |" in text
    assert "Recorded 2026-12-18 on m at commit abc (numpy 2)" in text and "`d`" in text
    page = f"intro\n{report.START}\nold\n{report.END}\nrest\n"
    assert report.update(page, {"results": rows}).startswith(f"intro\n{report.START}\nRecorded")
    with pytest.raises(ValueError, match="section"):
        report.update("no markers", {"results": rows})


def test_sweep_fits_the_exponents_and_the_largest_size_that_fits():
    from benchmarks import sweep

    rows = [{"sweep": "s", "unit": "points", "size": n, "implementation": "fgraphics", "role": "ours",
             "seconds": 1e-6 * n**1.5, "peak_memory_bytes": 1000 * n} for n in (1_000, 10_000, 100_000)]
    rows.append({**rows[0], "size": 100, "seconds": 1e-4})  # below 2 ms: left out of the time fit
    (fit,) = sweep.fits(rows)
    assert abs(fit["time_exponent"] - 1.5) < 1e-12 and abs(fit["memory_exponent"] - 1.0) < 1e-9
    assert fit["sizes"] == [100, 100_000]
    assert abs(fit["largest_size_in_24_GiB"] - 24 * 2**30 / 1000) <= 2


def test_sweep_measures_every_size_and_writes_the_contract(tmp_path):
    from benchmarks import Implementation, sweep

    s = sweep.Sweep("ones", "entries", (1_000, 100_000), lambda n: ((n,), (
        Implementation("numpy", "anchor", np.ones), Implementation("fgraphics", "ours", np.arange),
        Implementation("missing", "ours", np.ones, lambda: (False, "not installed")))))
    rows = sweep.measure(s, runs=1)
    assert [(r["size"], r["implementation"]) for r in rows] == [(1_000, "numpy"), (1_000, "fgraphics"),
                                                                (100_000, "numpy"), (100_000, "fgraphics")]
    assert all(r["seconds"] > 0 and set(r) >= {"sweep", "unit", "role", "peak_memory_bytes"} for r in rows)
    assert len(sweep.SWEEPS) >= 8 and all(max(x.sizes) >= 100 * min(x.sizes) for x in sweep.SWEEPS)
    with pytest.raises(SystemExit):
        harness.main(["--sweep", "--only", "no_such_sweep", "--json", str(tmp_path / "s.json")])


def test_the_docs_tables_are_generated_from_the_committed_records():
    import json
    from pathlib import Path

    from benchmarks import report

    root = Path(__file__).parent.parent
    page = (root / "docs" / "benchmarks.md").read_text(encoding="utf-8")
    record = json.loads((root / "benchmarks" / "results" / "recorded.json").read_text(encoding="utf-8"))
    assert report.update(page, record) == page, "docs/benchmarks.md is stale: make bench-record"
    assert {"machine", "date", "commit", "versions"} <= set(record) and record["versions"].get("open3d")
    sweep = json.loads((root / "benchmarks" / "results" / "sweep-recorded.json").read_text(encoding="utf-8"))
    assert report.update(page, sweep, report.SWEEP_START, report.SWEEP_END, report.sweep_table) == page, (
        "docs/benchmarks.md is stale: make sweep-record")
    assert (root / "docs" / "plots" / "sweep.png").is_file()
