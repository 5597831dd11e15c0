"""How often ``fgraphics render --compare`` fails a correct render, and how often it sees a 5% change of albedo:
every test scene × integrator × strategy over many seeds, at one resolution. The tables in docs/cli.md come from
this; the results are written to ``benchmarks/results/compare-rates-<resolution>.json``.

    python -m benchmarks.compare_rates --resolution 16 --seeds 20
    python -m benchmarks.compare_rates --resolution 64 --seeds 20 --only mirror

Each seed renders the scene with our integrator (seed s), the same scene with every reflectance × 0.95 (seed s),
and Mitsuba's reference (4 × the samples, seed s + 1), and judges both of ours with ``fgraphics.cli.render.judge``
— the verdict ``--compare`` prints.
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import sys
import time
from pathlib import Path

#: (scene, integrator, strategy) triples: every estimator of the numpy reference, on the scenes it renders.
CONFIGURATIONS = [(scene, integrator, strategy)
                  for scene in ("cornell", "mirror", "lobe", "furnace")
                  for integrator, strategy in (("direct", "mis"), ("direct", "bsdf"), ("direct", "emitter"),
                                               ("path", "mis"), ("path", "bsdf"), ("path", "emitter"),
                                               ("recursive", "bsdf"))] + [("ao", "ao", "cosine")]

ALBEDO_CHANGE = 0.95


def rates(scene_name: str, integrator: str, strategy: str, *, resolution: int, seeds: int, spp: int = 16,
          factor: int = 4) -> dict:
    """Over ``seeds`` seeds: the false failures of correct renders and the detections of every reflectance × 0.95
    (none for AO, which does not depend on the albedo)."""
    from fgraphics.cli import render as render_cli
    from fgraphics.oracles.mitsuba import render as mitsuba_render
    from fgraphics.rendering import integrators, scene, scenes

    render_cli.set_up_mitsuba()
    d = scenes.SCENES[scene_name](resolution)
    s = scene.scene_from_mitsuba(d)
    changed = dataclasses.replace(s, reflectance=ALBEDO_CHANGE * s.reflectance)
    nested = render_cli.mitsuba_integrator(integrator)
    strategy_option = None if integrator in ("ao", "recursive") else strategy
    false_failures, detections = 0, 0
    for seed in range(seeds):
        reference = mitsuba_render.render_moments(d, nested, factor * spp, seed + 1)
        for target, counts_as in ((s, "correct"), (changed, "changed")):
            if counts_as == "changed" and integrator == "ao":
                continue
            image = integrators.render(target, integrator, spp, seed=seed, strategy=strategy_option, color="xyz")
            passed = render_cli.judge(image, reference, integrator=integrator, strategy=strategy_option, spp=spp,
                                      n_reference=factor * spp)["passed"]
            false_failures += counts_as == "correct" and not passed
            detections += counts_as == "changed" and not passed
    return {"scene": scene_name, "integrator": integrator, "strategy": strategy, "resolution": resolution,
            "spp": spp, "mitsuba_spp": factor * spp, "seeds": seeds, "false_failures": false_failures,
            "detections": None if integrator == "ao" else detections}


def markdown(rows: list[dict]) -> str:
    out = ["| scene | integrator | strategy | false failures | detections of ρ × 0.95 |",
           "| --- | --- | --- | --- | --- |"]
    for r in rows:
        detected = "AO does not depend on ρ" if r["detections"] is None else f"{r['detections']}/{r['seeds']}"
        out.append(f"| {r['scene']} | {r['integrator']} | {r['strategy']} | {r['false_failures']}/{r['seeds']} | "
                   f"{detected} |")
    return "\n".join(out)


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(prog="python -m benchmarks.compare_rates", description=__doc__.split("\n")[0])
    parser.add_argument("--resolution", type=int, default=16)
    parser.add_argument("--seeds", type=int, default=20)
    parser.add_argument("--only", nargs="*", default=None, help="scenes to run (default: all)")
    parser.add_argument("--mitsuba-factor", type=int, default=4, help="Mitsuba's samples per pixel ÷ ours (4)")
    args = parser.parse_args(argv)
    rows = []
    start = time.perf_counter()
    for scene_name, integrator, strategy in CONFIGURATIONS:
        if args.only and scene_name not in args.only:
            continue
        rows.append(rates(scene_name, integrator, strategy, resolution=args.resolution, seeds=args.seeds,
                          factor=args.mitsuba_factor))
        print(f"  {scene_name} {integrator} {strategy}: {rows[-1]['false_failures']}/{args.seeds} false failures, "
              f"{rows[-1]['detections']} detections ({time.perf_counter() - start:.0f} s)", file=sys.stderr)
    path = Path(__file__).parent / "results" / f"compare-rates-{args.resolution}.json"
    if not args.only:
        path.write_text(json.dumps({"date": time.strftime("%Y-%m-%d"), "rows": rows}, indent=1) + "\n")
    print(markdown(rows))
    return 0


if __name__ == "__main__":
    sys.exit(main())
