"""The ``fgraphics`` command line (layer 5)."""

from __future__ import annotations

import argparse
import json
import signal
import sys
from typing import Sequence

from . import __version__

EPILOG_CONFORMANCE = """\
examples:
  fgraphics conformance                                  every derivation, every oracle and fast path
  fgraphics conformance --id def-1.1 --against sympy     one section, one oracle
  fgraphics conformance --id sec-1.1.3-curvature --subject mymodule:curvature
      check your own function: it is called like the reference (here curvature(gamma_prime, gamma_second))
      on the same cases; on failure the smallest failing input is printed with the expected value.
exit status: 0 when nothing failed or errored, 1 otherwise, 2 on bad usage."""


EPILOG_HOMEWORK = """\
examples:
  fgraphics curve "(cos(t), sin(t), t)" --at 0.5             T, N, B, κ, τ of a helix at t = 1/2, exactly
  fgraphics curve "(2*cos(t), 2*sin(t), t)" --at pi/3 --expect kappa=2/5 --expect tau=1/5
  fgraphics surface "(u, v, u*v)" --at 0,0                   N, E F G, e f g, K, H, κ1, κ2 at (0, 0)
  fgraphics implicit "x**2 + y**2 + z**2 - 4" --at 0,0,2     f, ∇f, N, inside/on/outside, K = 1/4, H = -1/2
  fgraphics quat rotate "cos(pi/4) + sin(pi/4) k" --vector 1,0,0
  fgraphics quat mul "1 + 2i - 3j + k" --with "i"
  fgraphics screw --axis 0,0,1 --angle 90deg --translation 1,0,2
  fgraphics slerp "1" "cos(pi/4) + sin(pi/4) k" --tau 0.5
  fgraphics mesh torus:2,1,32,16 --expect euler_characteristic=0
  fgraphics icp scan.ply model.obj --method point-to-plane
formulas: numbers, the parameter (t; u and v), pi, e, + - * / **, sin cos tan exp log sqrt sinh cosh tanh asin acos
atan atan2 abs; quaternions as q0 + q1 i + q2 j + q3 k. --expect NAME=VALUE checks an answer: PASS or FAIL.
exit status: 0 (all checks pass), 1 (a check failed), 2 (bad input)."""


def _homework_options(parser, *, at: str | None):
    if at:
        parser.add_argument("--at", required=True, metavar=at,
                            help=f"where to evaluate ({at}, exact formulas allowed; write --at=-1,2 when the first "
                                 "value is negative)")
    parser.add_argument("--expect", action="append", default=[], metavar="NAME=VALUE",
                        help="check a quantity (repeatable): PASS/FAIL, exit status 1 on a failure")
    parser.add_argument("--tolerance", type=float, default=1e-9,
                        help="|got − expected| ≤ tolerance · max(1, |expected|) (default 1e-9)")
    parser.add_argument("--json", action="store_true", help="print JSON instead of a table")


def _parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="fgraphics", description="Reference implementation of the Further Graphics "
                                "notes: answers for curves, surfaces and quaternions, conformance runs and the "
                                "catalogue of the notes.")
    p.add_argument("--version", action="version", version=f"fgraphics {__version__}")
    sub = p.add_subparsers(dest="command", required=True)

    c = sub.add_parser("conformance", help="run derivations against oracles, fast paths or your own function",
                       epilog=EPILOG_CONFORMANCE, formatter_class=argparse.RawDescriptionHelpFormatter)
    c.add_argument("--id", action="append", metavar="ID", help="an item id or a prefix (def-1.1, sec-1.1.3); repeatable")
    c.add_argument("--against", action="append", metavar="NAME",
                   help="only these oracles/fast paths (sympy, fgraphics.fast, libigl, ...); repeatable")
    c.add_argument("--cases", type=int, default=20, metavar="N", help="random cases per derivation, besides the "
                   "fixed closed-form and edge cases (default 20)")
    c.add_argument("--seed", type=int, default=0, help="seed of the case generators (default 0)")
    c.add_argument("--subject", metavar="PKG.MODULE:FUNCTION", help="check this function against the reference")
    c.add_argument("--json", nargs="?", const="-", metavar="FILE", help="write the JSON report (to stdout with no FILE)")
    c.add_argument("--markdown", metavar="FILE", help="write the markdown report")
    c.add_argument("--quiet", action="store_true", help="no progress bar and no table")

    h = dict(epilog=EPILOG_HOMEWORK, formatter_class=argparse.RawDescriptionHelpFormatter)
    cu = sub.add_parser("curve", help="§1.1 quantities of a curve at a point, exactly", **h)
    cu.add_argument("formula", help='the curve, e.g. "(cos(t), sin(t), t)" (2 or 3 components)')
    cu.add_argument("--parameter", default="t", help="the parameter's name (default t)")
    _homework_options(cu, at="T")
    su = sub.add_parser("surface", help="§1.2–§1.4 quantities of a surface at a point, exactly", **h)
    su.add_argument("formula", help='the surface ψ(u, v), e.g. "(u, v, u*v)"')
    _homework_options(su, at="U,V")
    im = sub.add_parser("implicit", help="an implicit curve or surface f = 0 at a point, exactly", **h)
    im.add_argument("formula", help='f(x, y) or f(x, y, z), e.g. "x**2 + y**2 + z**2 - 4"')
    _homework_options(im, at="X,Y[,Z]")
    qu = sub.add_parser("quat", help="quaternion arithmetic, exactly (scalar first, Hamilton product)", **h)
    from .homework import QUATERNION_OPERATIONS

    qu.add_argument("operation", choices=QUATERNION_OPERATIONS)
    qu.add_argument("q", help='a quaternion, e.g. "1 + 2i - 3j + k" or "cos(pi/4) + sin(pi/4) k"')
    qu.add_argument("--with", dest="other", metavar="Q", help="the second factor of mul")
    qu.add_argument("--vector", metavar="X,Y,Z", help="the vector that rotate turns")
    qu.add_argument("--rho", metavar="R", help="the exponent of pow")
    _homework_options(qu, at=None)
    sc = sub.add_parser("screw", help="a rotation + translation as a unit dual quaternion and a screw", **h)
    sc.add_argument("--axis", required=True, metavar="X,Y,Z", help="rotation axis through the origin")
    sc.add_argument("--angle", required=True, help="rotation angle: 90deg, pi/2, 1.2")
    sc.add_argument("--translation", default="0,0,0", metavar="X,Y,Z", help="then translate by this")
    _homework_options(sc, at=None)
    sl = sub.add_parser("slerp", help="spherical linear interpolation of two unit quaternions", **h)
    sl.add_argument("q1")
    sl.add_argument("q2")
    sl.add_argument("--tau", required=True, help="the interpolation parameter (0 → q1, 1 → q2)")
    _homework_options(sl, at=None)
    me = sub.add_parser("mesh", help="topology, manifoldness and discrete curvature of a mesh", **h)
    me.add_argument("source", help="a mesh file (OBJ, PLY, OFF, STL) or sphere:RINGS,SEGMENTS or torus:R,r,NU,NV")
    _homework_options(me, at=None)
    ic = sub.add_parser("icp", help="register one mesh onto another (Horn's ICP)", **h)
    ic.add_argument("source")
    ic.add_argument("target")
    ic.add_argument("--weights", choices=("notes", "uniform"), default="notes")
    ic.add_argument("--method", choices=("point-to-point", "point-to-plane"), default="point-to-point")
    ic.add_argument("--max-iterations", type=int, default=100)
    _homework_options(ic, at=None)

    r = sub.add_parser("render", help="render a Mitsuba scene with the numpy reference (and compare with Mitsuba)")
    r.add_argument("scene", help="a test scene (cornell, mirror, lobe, ao, furnace, glowing-box) or a Mitsuba XML file")
    r.add_argument("--integrator", choices=("ao", "direct", "path", "recursive"), default="path")
    r.add_argument("--spp", type=int, default=16)
    r.add_argument("--resolution", type=int, default=64, help="film size of a named test scene (default 64)")
    r.add_argument("--max-depth", type=int, default=5, help="path vertices, Mitsuba's count (k bounces: k + 1)")
    r.add_argument("--strategy", choices=("bsdf", "emitter", "mis"), default="mis")
    r.add_argument("--N", type=int, default=1, help="scatter rays per vertex (recursive)")
    r.add_argument("--seed", type=int, default=0)
    r.add_argument("--out", metavar="F.png", help="write the image (and F.npz with mean and variance)")
    r.add_argument("--compare", action="store_true", help="also render with Mitsuba and run the Welch z-test")
    r.add_argument("--mitsuba-spp", type=int, help="Mitsuba's samples per pixel (default 4 × spp)")
    r.add_argument("--json", action="store_true", help="print the summary as JSON")

    k = sub.add_parser("catalogue", help="every item of the notes with its functions, tests, oracles and status")
    k.add_argument("--json", nargs="?", const="-", metavar="FILE", help="write the JSON catalogue (stdout with no FILE)")
    k.add_argument("--markdown", metavar="FILE", help="write the markdown catalogue (docs/catalogue.md)")
    k.add_argument("--tests", default="tests", metavar="DIR", help="where to look for tests (default tests)")
    return p


def _progress(total: int, enabled: bool):
    """A rich progress bar on stderr (or nothing), as (callback, close)."""
    if not enabled:
        return (lambda d: None), (lambda: None)
    try:
        from rich.console import Console
        from rich.progress import Progress
    except ImportError:
        return (lambda d: print(f"  {d.id}", file=sys.stderr)), (lambda: None)
    progress = Progress(console=Console(stderr=True), transient=True)
    task = progress.add_task("conformance", total=total)
    progress.start()

    def advance(d):
        progress.update(task, advance=1, description=d.id)

    return advance, progress.stop


def _conformance(args) -> int:
    from . import conformance, registry

    if args.cases < 0:
        raise ValueError(f"--cases: expected a non-negative integer, got {args.cases}")
    items = conformance.select(registry.derivations(), args.id)
    subject = None
    if args.subject:
        if not args.id:
            raise ValueError("--subject needs --id: the item whose reference your function is compared with")
        subject = conformance.load_subject(args.subject)
    advance, close = _progress(len(items), not args.quiet and sys.stderr.isatty())
    try:
        results = conformance.run(items, against=args.against, n_cases=args.cases, seed=args.seed,
                                  subject=subject, subject_name=args.subject or conformance.SUBJECT,
                                  progress=advance)
    finally:
        close()
    if args.json == "-":
        json.dump(conformance.as_json(results), sys.stdout, indent=2, ensure_ascii=False)
        print()
    elif args.json:
        conformance.write_json(results, args.json)
    if args.markdown:
        conformance.write_markdown(results, args.markdown)
    if not args.quiet:
        console = None
        if args.json == "-":
            from rich.console import Console

            console = Console(stderr=True)
        conformance.print_table(results, console=console)
        for r in results:
            if r.counterexample:
                out = sys.stderr if args.json == "-" else sys.stdout
                ce = r.counterexample
                print(f"\n{r.against} fails {r.id} ({r.notes}): {ce['why']}\n  smallest failing case: {ce['case']}\n"
                      f"  input:    {ce['input']}\n  expected: {ce['expected']}\n  got:      {ce['got']}", file=out)
    if not results:
        print("nothing to run: no implemented item matches", file=sys.stderr)
    return 1 if any(r.status in ("fail", "error") for r in results) else 0


def _catalogue(args) -> int:
    from . import catalogue

    data = catalogue.write(json_path=None if args.json in (None, "-") else args.json,
                           markdown_path=args.markdown, tests_dir=args.tests)
    if args.json == "-":
        json.dump(data, sys.stdout, indent=2, ensure_ascii=False)
        print()
    elif not args.json and not args.markdown:
        from .registry import derivations

        print(catalogue.coverage(derivations()))
        for item in data["items"]:
            print(f"{item['id']:36} {item['status']:18} {item['title']}")
    return 0


def _homework(args) -> int:
    from . import homework

    if args.command == "curve":
        answers = homework.curve_answer(args.formula, args.at, args.parameter)
    elif args.command == "surface":
        answers = homework.surface_answer(args.formula, args.at)
    elif args.command == "implicit":
        answers = homework.implicit_answer(args.formula, args.at)
    elif args.command == "quat":
        answers = homework.quaternion_answer(args.operation, args.q, args.other, args.vector, args.rho)
    elif args.command == "screw":
        answers = homework.screw_answer(args.axis, args.angle, args.translation)
    elif args.command == "slerp":
        answers = homework.slerp_answer(args.q1, args.q2, args.tau)
    elif args.command == "mesh":
        answers = homework.mesh_answer(args.source)
    else:
        answers = homework.icp_answer(args.source, args.target, weights=args.weights, method=args.method,
                                      max_iterations=args.max_iterations)
    checks = homework.check(answers, args.expect, args.tolerance)
    if args.json:
        json.dump({"command": args.command, "results": answers, "checks": checks}, sys.stdout, indent=2,
                  ensure_ascii=False)
        print()
    else:
        width = max(len(name) for name in answers)
        for name, a in answers.items():
            value = a["value"]
            shown = "—" if value is None else (f"{value:.17g}" if not isinstance(value, list)
                                               else "(" + ", ".join(f"{x:.17g}" for x in value) + ")")
            print(f"{name:{width}}  {a['exact']:40}  {shown}" + (f"  ({a['why']})" if a.get("why") else ""))
        for c in checks:
            verdict = "PASS" if c["ok"] else "FAIL"
            detail = (f"difference {c['difference']:.3g} (tolerance {c['tolerance']:g})" if c.get("difference")
                      is not None else c.get("why", ""))
            print(f"{verdict} {c['name']} = {c['expected']}: {detail}")
    return 0 if all(c["ok"] for c in checks) else 1


def _render(args) -> int:
    from .render_command import render_command

    summary = render_command(args.scene, args.integrator, args.spp, args.out, resolution=args.resolution,
                             max_depth=args.max_depth, strategy=args.strategy, N=args.N, seed=args.seed,
                             compare=args.compare, mitsuba_spp=args.mitsuba_spp)
    if args.json:
        json.dump(summary, sys.stdout, indent=2, ensure_ascii=False)
        print()
    else:
        print(f"{summary['scene']}: {summary['integrator']}, {summary['pixels'][0]}×{summary['pixels'][1]} px, "
              f"{summary['spp']} spp in {summary['seconds']:.2f} s ({summary['samples_per_second'] / 1e6:.3f} "
              "Msamples/s)" + (f" → {summary['out']}" if summary.get("out") else ""))
        if "verdict" in summary:
            print(f"against Mitsuba {summary['mitsuba']['type']}: {summary['verdict']}")
    return 0 if summary.get("passed", True) else 1


def main(argv: Sequence[str] | None = None) -> int:
    if hasattr(signal, "SIGPIPE"):  # `fgraphics catalogue | head`: stop quietly when the reader goes away
        signal.signal(signal.SIGPIPE, signal.SIG_DFL)
    args = _parser().parse_args(argv)
    try:
        commands = {"conformance": _conformance, "catalogue": _catalogue, "render": _render}
        commands.update({name: _homework for name in ("curve", "surface", "implicit", "quat", "screw", "slerp", "mesh",
                                                           "icp")})
        return commands[args.command](args)
    except ValueError as exc:
        print(f"fgraphics {args.command}: {exc}", file=sys.stderr)
        return 2


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
