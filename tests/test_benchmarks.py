"""The benchmark harness runs and writes the contract's JSON shape (timings are never asserted)."""

import numpy as np
import pytest

from benchmarks import Benchmark
from benchmarks import __main__ as harness
from benchmarks import curve_frames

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


def test_the_results_file_says_where_it_comes_from(tmp_path):
    out = tmp_path / "r.json"
    assert harness.main(["--only", "curve_frames", "--json", str(out), "--runs", "5"]) == 0
    data = __import__("json").loads(out.read_text())
    assert {"results", "skipped", "machine", "date", "commit", "versions"} <= set(data)
    assert data["versions"]["numpy"] == np.__version__ and data["results"]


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
