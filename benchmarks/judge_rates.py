"""How often the conformance judges of the Monte Carlo items fail a right estimator, and how often they catch a
wrong one: every estimator item over many seeds. The table in docs/monte-carlo.md comes from this; the results
are written to ``benchmarks/results/judge-rates.json``.

    python -m benchmarks.judge_rates --seeds 20

For each item and seed it runs

- the item's **oracle row** (the reference at N = 10⁶ against the closed form, each case by its own z);
- the **subject judge** (``fgraphics conformance --subject``) on the item's own public estimator (a right
  subject), on that estimator with its estimate × 1.01 and × 1.05 (a 1% and a 5% bias), plus N(0, 1e3) noise,
  and called with 2 samples whatever n is.

A false failure is a right estimator's failing row; a detection is a wrong one's.
"""

from __future__ import annotations

import argparse
import json
import sys
import time

#: the wrong estimators, by name: (what it is, how it changes the public estimator's call)
WRONG = {
    "bias 1%": "the estimate × 1.01",
    "bias 5%": "the estimate × 1.05",
    "noise": "the estimate + N(0, 1e3)",
    "2 samples": "2 samples whatever n is",
}


def wrong(public, name: str):
    """The public estimator made wrong as ``WRONG[name]`` says."""

    def subject(*args, **kwargs):
        if name == "2 samples":
            kwargs = {**kwargs, **({"n_u": 1, "n_v": 2} if "n_u" in kwargs else {"n": 2})}
        e = public(*args, **kwargs)
        if name.startswith("bias"):
            return e._replace(value=e.value * (1.05 if name.endswith("5%") else 1.01))
        if name == "noise":
            return e._replace(value=e.value + kwargs["rng"].normal(0, 1e3))
        return e

    return subject


def rates(item: str, seeds: int) -> dict:
    from fgraphics import conformance, registry

    d = registry.get(item)
    public = d.monte_carlo.public
    counts = {"oracle": 0, "right": 0, **{name: 0 for name in WRONG}}
    for seed in range(seeds):
        (oracle,) = conformance.run_derivation(d, seed=seed, against=["closed-form"])
        counts["oracle"] += oracle.status != "pass"
        for name, subject in (("right", public), *((n, wrong(public, n)) for n in WRONG)):
            (row,) = conformance.run_derivation(d, n_cases=5, seed=seed, subject=subject, subject_name=name)
            counts[name] += row.status != "pass"
    return {"item": item, "seeds": seeds, "oracle_false_failures": counts["oracle"],
            "subject_false_failures": counts["right"],
            "detections": {name: counts[name] for name in WRONG}}


def markdown(rows: list[dict]) -> str:
    out = ["| item | oracle row: false failures | right subject: false failures | "
           + " | ".join(f"detections: {WRONG[n]}" for n in WRONG) + " |",
           "| --- | --- | --- | " + " | ".join("---" for _ in WRONG) + " |"]
    for r in rows:
        s = r["seeds"]
        out.append(f"| {r['item']} | {r['oracle_false_failures']}/{s} | {r['subject_false_failures']}/{s} | "
                   + " | ".join(f"{r['detections'][n]}/{s}" for n in WRONG) + " |")
    return "\n".join(out)


def main(argv=None) -> int:
    from fgraphics import registry

    parser = argparse.ArgumentParser(prog="python -m benchmarks.judge_rates", description=__doc__.split("\n")[0])
    parser.add_argument("--seeds", type=int, default=20)
    parser.add_argument("--only", nargs="*", default=None, help="item ids (default: every Monte Carlo item)")
    parser.add_argument("--json", default="benchmarks/results/judge-rates.json")
    args = parser.parse_args(argv)
    items = args.only or [d.id for d in registry.derivations() if d.monte_carlo is not None]
    start = time.perf_counter()
    rows = []
    for item in items:
        rows.append(rates(item, args.seeds))
        print(json.dumps(rows[-1]), file=sys.stderr)
    from .provenance import write_record

    write_record(args.json, {"seconds": round(time.perf_counter() - start, 1), "rows": rows})
    print(markdown(rows))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
