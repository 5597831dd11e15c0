"""The ``fgraphics`` command line (layer 5)."""

from __future__ import annotations

import argparse
import json
import signal
import sys
from pathlib import Path
from typing import Sequence

from . import __version__

EPILOG_CONFORMANCE = """\
examples:
  fgraphics conformance                                  every derivation, every oracle and fast path
  fgraphics conformance --id def-3.3 --against scipy     one section, one oracle
  fgraphics conformance --signature sec-1.1.3-curvature   how your function is called, with an example
  fgraphics conformance --id sec-1.1.3-curvature --subject mymodule:curvature
      check your own function: it is called like the reference (here curvature(gamma_prime, gamma_second)),
      by keyword or position, point by point if it takes no batch, on the same cases; estimators are judged by
      a t-test of 32 runs against the exact value; on failure the smallest failing input is printed once.
  fgraphics conformance --id def-3.3.1 --mutants         wrong versions of the reference: each must fail
every row has a kind: oracle (independent), in-house, fast, subject or mutant.
exit status: 0 when nothing failed or errored, 1 otherwise, 2 on bad usage."""


EPILOG_HOMEWORK = """\
examples:
  fgraphics curve "(cos(t), sin(t), t)" --at 0.5             T, N, B, κ, τ of a helix at t = 1/2, exactly
  fgraphics curve "(2*cos(t), 2*sin(t), t)" --at pi/3 --expect kappa=2/5 --expect tau=1/5
  fgraphics surface "(u, v, u*v)" --at 0,0                   N, E F G, e f g, K, H, κ1, κ2 at (0, 0)
  fgraphics implicit "x**2 + y**2 + z**2 - 4" --at 0,0,2     f, ∇f, N, inside/on/outside, K = 1/4, H = -1/2
  fgraphics quat rotate "cos(pi/4) + sin(pi/4) k" --vector 1,0,0
  fgraphics quat mul "1 + 2i - 3j + k" --with "i"
  fgraphics dualquat mul "1 + eps (0.5 i)" --with "cos(pi/4) + sin(pi/4) k"
  fgraphics dualquat apply "cos(pi/4) + sin(pi/4) k + eps (0.5 i)" --point 1,0,0
  fgraphics dualquat from-matrix --matrix "0,-1,0,1; 1,0,0,0; 0,0,1,2"
  fgraphics screw --axis 0,0,1 --angle 90deg --translation 1,0,2
  fgraphics slerp "1" "cos(pi/4) + sin(pi/4) k" --tau 0.5
  fgraphics sclerp "1" "cos(pi/4) + sin(pi/4) k + eps (0.5 i)" --tau 0.5
  fgraphics qlb "1" "i" "j" --weights 0.5,0.25,0.25
  fgraphics dlb "1" "k + eps (0.5 i)" --tau 0.25
  fgraphics mesh torus:2,1,32,16 --expect euler_characteristic=0
  fgraphics icp scan.ply model.obj --method point-to-plane
  fgraphics mls sphere:32,64 --point 0.1,0.2,1.3 --h 0.2
  fgraphics estimate cosine --brdf diffuse:0.5 --radiance "z" --n 1024
  fgraphics estimate emitter --brdf diffuse:1 --light "-0.5,-0.5,1; 0,1,0; 1,0,0" --n 4096
formulas: numbers, the parameter (t; u and v), pi, e, + - * / **, sin cos tan exp log sqrt sinh cosh tanh asin acos
atan atan2 abs; quaternions as q0 + q1 i + q2 j + q3 k; dual quaternions as p + eps q (or ε); matrices row by row,
rows separated by ';'. --expect NAME=VALUE checks an answer: PASS or FAIL; --latex prints the exact forms as LaTeX.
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
    parser.add_argument("--latex", action="store_true", help="show the exact forms as LaTeX")


def _blend_options(parser):
    parser.add_argument("--tau", help="two keys: the interpolation parameter (0 → first key, 1 → second)")
    parser.add_argument("--weights", metavar="W1,W2,...", help="n keys: one weight per key, summing to 1")
    parser.add_argument("--pivot", default="heaviest",
                        help="with --weights: align every key to this key's hemisphere (heaviest, or 1, 2, ...)")


def _parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="fgraphics", description="Reference implementation of the Further Graphics "
                                "notes: exact answers for curves, surfaces, quaternions, dual quaternions, screws, "
                                "blends, meshes, point sets and Monte Carlo estimators; conformance runs against "
                                "oracles; the catalogue of the notes.")
    p.add_argument("--version", action="version", version=f"fgraphics {__version__}")
    sub = p.add_subparsers(dest="command", required=True)

    c = sub.add_parser("conformance", help="run derivations against oracles, fast paths or your own function",
                       epilog=EPILOG_CONFORMANCE, formatter_class=argparse.RawDescriptionHelpFormatter)
    c.add_argument("--id", action="append", metavar="ID",
                   help="an item id or a prefix (def-1.1, sec-1.1.3); repeatable")
    c.add_argument("--against", action="append", metavar="NAME",
                   help="only these oracles/fast paths (sympy, fgraphics.fast, libigl, ...); repeatable")
    c.add_argument("--cases", type=int, default=20, metavar="N", help="random cases per derivation, besides the "
                   "fixed closed-form and edge cases (default 20)")
    c.add_argument("--seed", type=int, default=0, help="seed of the case generators (default 0)")
    c.add_argument("--subject", metavar="PKG.MODULE:FUNCTION", help="check this function against the reference "
                   "(called like the item's reference function: see --signature; the current folder is importable)")
    c.add_argument("--strict", action="store_true", help="with --subject: also fail answers on cases where the "
                   "quantity is undefined (the reference raises ValueError); without it they are only counted")
    c.add_argument("--mutants", action="store_true", help="also run the standard wrong versions of the reference "
                   "(scaled, sign, zeros, constant, component, permuted, neighbour): each must fail; a survivor "
                   "fails the run")
    c.add_argument("--signature", metavar="ID", help="print how a --subject for this item is called, and exit")
    c.add_argument("--json", nargs="?", const="-", metavar="FILE",
                   help="write the JSON report (to stdout with no FILE)")
    c.add_argument("--markdown", metavar="FILE", help="write the markdown report")
    c.add_argument("--libraries", metavar="FILE", help="write the library conformance page (markdown): per library, "
                   "the items it implements, the adapter, the max error, the deviations we document")
    c.add_argument("--from", dest="from_json", metavar="FILE", help="use this saved --json report instead of running "
                   "(with --libraries: docs/libraries.md from docs/conformance.json)")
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
    from .homework_motion import DUALQUAT_OPERATIONS

    dq = sub.add_parser("dualquat", help="dual quaternion algebra, exactly: mul, conj, norm, inv, matrix, apply, "
                        "screw, from-rt, from-matrix", **h)
    dq.add_argument("operation", choices=DUALQUAT_OPERATIONS)
    dq.add_argument("sigma", nargs="?", help='a dual quaternion p + eps q, e.g. "1 + eps (0.5 i)" (not for from-rt, '
                    "from-matrix)")
    dq.add_argument("--with", dest="other", metavar="SIGMA", help="the second factor of mul")
    dq.add_argument("--point", metavar="X,Y,Z", help="the point that apply moves")
    dq.add_argument("--rotation", metavar="Q", help="from-rt: the unit quaternion of the rotation")
    dq.add_argument("--translation", metavar="X,Y,Z", help="from-rt: the translation (after the rotation)")
    dq.add_argument("--matrix", metavar="ROWS", help='from-matrix: a rigid 4×4 (or 3×4) matrix, "r11,r12,r13,t1; ..."')
    _homework_options(dq, at=None)
    sc = sub.add_parser("screw", help="a rigid motion as a unit dual quaternion, a matrix and a screw", **h)
    sc.add_argument("--axis", metavar="X,Y,Z", help="rotation axis through the origin")
    sc.add_argument("--angle", help="rotation angle: 90deg, pi/2, 1.2")
    sc.add_argument("--translation", default="0,0,0", metavar="X,Y,Z", help="then translate by this")
    sc.add_argument("--matrix", metavar="ROWS", help="or: the motion as a rigid 4×4 (or 3×4) matrix, rows by ';'")
    sc.add_argument("--dualquat", metavar="SIGMA", help="or: the motion as a unit dual quaternion p + eps q")
    sc.add_argument("--point", metavar="X,Y,Z", help="also move this point")
    _homework_options(sc, at=None)
    sl = sub.add_parser("slerp", help="spherical linear interpolation of two unit quaternions", **h)
    sl.add_argument("q1")
    sl.add_argument("q2")
    sl.add_argument("--tau", required=True, help="the interpolation parameter (0 → q1, 1 → q2)")
    sl.add_argument("--shortest", action=argparse.BooleanOptionalAction, default=True,
                    help="take the shorter arc (flip q2 when q1·q2 < 0; default) or interpolate the keys as given")
    _homework_options(sl, at=None)
    scl = sub.add_parser("sclerp", help="screw linear interpolation of two unit dual quaternions", **h)
    scl.add_argument("sigma1")
    scl.add_argument("sigma2")
    scl.add_argument("--tau", required=True, help="the interpolation parameter (0 → σ1, 1 → σ2)")
    scl.add_argument("--shortest", action=argparse.BooleanOptionalAction, default=True,
                     help="flip σ2 when the real parts point apart (default)")
    _homework_options(scl, at=None)
    ql = sub.add_parser("qlb", help="quaternion linear blending of unit quaternions (two with --tau, n with --weights)",
                        **h)
    ql.add_argument("rotations", nargs="+", metavar="Q")
    _blend_options(ql)
    _homework_options(ql, at=None)
    dl = sub.add_parser("dlb", help="dual quaternion linear blending (two with --tau, n with --weights)", **h)
    dl.add_argument("sigmas", nargs="+", metavar="SIGMA")
    _blend_options(dl)
    _homework_options(dl, at=None)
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
    ml = sub.add_parser("mls", help="project a point onto the MLS surface of a point set (a file's vertices)", **h)
    ml.add_argument("source", help="a mesh or point-cloud file, or sphere:RINGS,SEGMENTS or torus:R,r,NU,NV")
    ml.add_argument("--point", required=True, metavar="X,Y,Z", help="the point r to project")
    ml.add_argument("--h", required=True, help="the Gaussian weight's width h (θ(d) = exp(−d²/h²))")
    ml.add_argument("--degree", type=int, default=2, help="degree of the local polynomial (default 2)")
    _homework_options(ml, at=None)
    from .homework_sampling import ESTIMATORS

    es = sub.add_parser("estimate", help="a Monte Carlo estimator of the reflection integral, against quadrature",
                        **h)
    es.add_argument("estimator", choices=ESTIMATORS)
    es.add_argument("--n", type=int, required=True, help="samples (stratified: a square; mis: per technique)")
    es.add_argument("--brdf", default="diffuse:1", help="diffuse:RHO or lobe:RHO,N (default diffuse:1)")
    es.add_argument("--wr", default="0,0,1", metavar="X,Y,Z", help="the outgoing direction ω_r (n̂ = +z; default n̂)")
    es.add_argument("--radiance", default="1", help="the incident radiance L(ω_i): a formula in x, y, z, theta, phi "
                    "(default 1, a uniform sky)")
    es.add_argument("--light", metavar="C; E1; E2",
                    help="emitter, mis: a one-sided parallelogram light C + a E1 + b E2")
    es.add_argument("--light-radiance", default="1", help="the light's radiance L_e (default 1)")
    es.add_argument("--heuristic", choices=("balance", "power"), default="balance", help="mis weights")
    es.add_argument("--seed", type=int, default=0)
    _homework_options(es, at=None)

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

    from .animate_command import SCENES

    an = sub.add_parser("animate", help="the animation loop (Def 3.0.1): a keyframed demo rendered to a GIF",
                        epilog="examples:\n  fgraphics animate twist --out twist.gif\n"
                               "  fgraphics animate twist --skinning lbs --out candy-wrapper.gif   the LBS collapse\n"
                               "  fgraphics animate cage --frames 36 --resolution 128 --frames-dir frames/",
                        formatter_class=argparse.RawDescriptionHelpFormatter)
    an.add_argument("scene", choices=SCENES, help="twist: a tube twisted 180° on two joints; bend: bent 90°; "
                    "cage: a sphere carried by a rising, twisting cube cage (3-D mean value coordinates)")
    an.add_argument("--out", required=True, metavar="F.gif", help="the animation (.gif, or .mp4 with imageio-ffmpeg)")
    an.add_argument("--frames", type=int, default=24, help="frames over t ∈ [0, 1] (default 24)")
    an.add_argument("--resolution", type=int, default=96, help="square image size in pixels (default 96)")
    an.add_argument("--spp", type=int, default=8, help="Mitsuba samples per pixel (default 8)")
    an.add_argument("--skinning", choices=("dqs", "lbs"), default="dqs", help="twist and bend: the blend (§3.5)")
    an.add_argument("--frames-dir", metavar="DIR", help="also write every frame as DIR/frame_NNNN.png")
    an.add_argument("--fps", type=float, default=12.0, help="frames per second of the animation (default 12)")
    an.add_argument("--json", action="store_true", help="print the summary as JSON")

    k = sub.add_parser("catalogue", help="every item of the notes with its functions, tests, oracles and status")
    k.add_argument("--json", nargs="?", const="-", metavar="FILE",
                   help="write the JSON catalogue (stdout with no FILE)")
    k.add_argument("--markdown", metavar="FILE", help="write the markdown catalogue (docs/catalogue.md)")
    k.add_argument("--tests", default="tests", metavar="DIR", help="where to look for tests (default tests)")
    k.add_argument("--chapter", metavar="N", help="only this chapter or section of the notes (1, 3.4, 4.2.1)")
    k.add_argument("--search", metavar="TEXT", help="only items whose id, title or functions contain TEXT")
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
    if args.signature:
        print(conformance.signature(registry.get(args.signature)))
        return 0
    if args.from_json:
        if not args.libraries:
            raise ValueError("--from needs --libraries: the page to write from the saved report")
        from .conformance import libraries

        try:
            saved = json.loads(Path(args.from_json).read_text(encoding="utf-8"))
        except (OSError, ValueError) as exc:
            raise ValueError(f"--from: cannot read {args.from_json!r} as a conformance report ({exc})") from None
        Path(args.libraries).write_text(libraries.markdown(registry.derivations(), saved), encoding="utf-8")
        return 0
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
                                  mutants=args.mutants, strict=args.strict, progress=advance)
    finally:
        close()
    data = conformance.as_json(results)  # once: the provenance of the JSON and of the pages made from it agree
    if args.json == "-":
        json.dump(data, sys.stdout, indent=2, ensure_ascii=False)
        print()
    elif args.json:
        Path(args.json).parent.mkdir(parents=True, exist_ok=True)
        Path(args.json).write_text(json.dumps(data, indent=2, ensure_ascii=False) + "\n", encoding="utf-8")
    if args.markdown:
        conformance.write_markdown(results, args.markdown)
    if args.libraries:
        from .conformance import libraries

        Path(args.libraries).write_text(libraries.markdown(items, data), encoding="utf-8")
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
                      f"  input:     {ce['input']}\n  expected:  {ce['expected']}\n  got:       {ce['got']}\n"
                      f"  error:     {ce['error']}\n  tolerance: {ce['tolerance']}", file=out)
    if not results:
        print("nothing to run: no implemented item matches", file=sys.stderr)
    return 1 if any(r.status in ("fail", "error") for r in results) else 0


def _catalogue(args) -> int:
    from . import catalogue
    from .registry import derivations

    if args.chapter or args.search:  # a filtered view: printed (or as JSON), the files are always the whole
        items = catalogue.select(derivations(), args.chapter, args.search)
        if not items:
            raise ValueError("no item matches" + (f" --chapter {args.chapter}" if args.chapter else "")
                             + (f" --search {args.search!r}" if args.search else ""))
        data = catalogue.as_json(items)
    else:
        items = derivations()
        data = catalogue.write(json_path=None if args.json in (None, "-") else args.json,
                               markdown_path=args.markdown, tests_dir=args.tests)
    if args.json == "-" or (args.json and (args.chapter or args.search)):
        json.dump(data, sys.stdout, indent=2, ensure_ascii=False)
        print()
    elif not args.json and not args.markdown:
        print(catalogue.coverage(items))
        for item in data["items"]:
            checks = ", ".join(item["independent_oracles"]) or "no independent oracle"
            extra = (f"; in-house: {', '.join(item['in_house_checks'])}" if item["in_house_checks"] else "") + (
                "; fast path" if item["fast_path"] else "")
            compared = ", ".join(item["functions_compared"])
            print(f"{item['id']:36} {item['status']:18} {item['title']}"
                  + (f"\n{'':36} {compared} — {checks}{extra}" if item["status"] == "implemented" else ""))
    return 0


HOMEWORK_COMMANDS = ("curve", "surface", "implicit", "quat", "dualquat", "screw", "slerp", "sclerp", "qlb", "dlb",
                     "mesh", "icp", "mls", "estimate")


def _homework(args) -> int:
    from . import homework, homework_motion, homework_sampling

    if args.command == "curve":
        answers = homework.curve_answer(args.formula, args.at, args.parameter)
    elif args.command == "surface":
        answers = homework.surface_answer(args.formula, args.at)
    elif args.command == "implicit":
        answers = homework.implicit_answer(args.formula, args.at)
    elif args.command == "quat":
        answers = homework.quaternion_answer(args.operation, args.q, args.other, args.vector, args.rho)
    elif args.command == "dualquat":
        answers = homework_motion.dualquat_answer(args.operation, args.sigma, other=args.other, point=args.point,
                                                  rotation=args.rotation, translation=args.translation,
                                                  matrix=args.matrix)
    elif args.command == "screw":
        answers = homework_motion.screw_answer(args.axis, args.angle, args.translation, matrix=args.matrix,
                                               dualquat=args.dualquat, point=args.point)
    elif args.command == "slerp":
        answers = homework_motion.slerp_answer(args.q1, args.q2, args.tau, shortest=args.shortest)
    elif args.command == "sclerp":
        answers = homework_motion.sclerp_answer(args.sigma1, args.sigma2, args.tau, shortest=args.shortest)
    elif args.command == "qlb":
        answers = homework_motion.qlb_answer(args.rotations, tau=args.tau, weights=args.weights, pivot=args.pivot)
    elif args.command == "dlb":
        answers = homework_motion.dlb_answer(args.sigmas, tau=args.tau, weights=args.weights, pivot=args.pivot)
    elif args.command == "mesh":
        answers = homework.mesh_answer(args.source)
    elif args.command == "mls":
        answers = homework.mls_answer(args.source, args.point, args.h, degree=args.degree)
    elif args.command == "estimate":
        answers = homework_sampling.estimate_answer(args.estimator, args.n, brdf=args.brdf, wr=args.wr,
                                                    radiance=args.radiance, light=args.light,
                                                    light_radiance=args.light_radiance, seed=args.seed,
                                                    heuristic=args.heuristic)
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
        exact_width = 40 if any(a["exact"] != "—" for a in answers.values()) else 1
        for name, a in answers.items():
            value = a["value"]
            shown = "—" if value is None else (f"{value + 0.0:.17g}" if not isinstance(value, list)  # no "-0"
                                               else "(" + ", ".join(f"{x + 0.0:.17g}" for x in value) + ")")
            exact = a.get("latex", a["exact"]) if args.latex else a["exact"]
            print(f"{name:{width}}  {exact:{exact_width}}  {shown}" + (f"  ({a['why']})" if a.get("why") else ""))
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


def _animate(args) -> int:
    from .animate_command import animate_command

    summary = animate_command(args.scene, args.out, n_frames=args.frames, resolution=args.resolution, spp=args.spp,
                              skinning=args.skinning, frames_dir=args.frames_dir, fps=args.fps)
    if args.json:
        json.dump(summary, sys.stdout, indent=2, ensure_ascii=False)
        print()
    else:
        print(f"{summary['scene']}: {summary['frames']} frames, {summary['resolution']}² px, {summary['spp']} spp "
              f"({summary['variant']}) in {summary['seconds']:.2f} s → {summary['out']}")
    return 0


def main(argv: Sequence[str] | None = None) -> int:
    if hasattr(signal, "SIGPIPE"):  # `fgraphics catalogue | head`: stop quietly when the reader goes away
        signal.signal(signal.SIGPIPE, signal.SIG_DFL)
    args = _parser().parse_args(argv)
    try:
        commands = {"conformance": _conformance, "catalogue": _catalogue, "render": _render, "animate": _animate}
        commands.update({name: _homework for name in HOMEWORK_COMMANDS})
        return commands[args.command](args)
    except ValueError as exc:
        print(f"fgraphics {args.command}: {exc}", file=sys.stderr)
        return 2


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
