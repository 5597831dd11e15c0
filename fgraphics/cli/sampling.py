"""``fgraphics estimate``: one Monte Carlo estimator of the reflection integral
L_r(ω_r) = ∫_Ω f_r(ω_i, ω_r) L(ω_i) cos θ_i dω_i at a point (§4.2.1), on a configuration a person writes down,
beside the integral's value by quadrature and the z-score of the estimate.

The shading point sits at the origin with n̂ = +z (the local frame of :mod:`fgraphics.rendering.estimators`).
A configuration is

* a BRDF: ``diffuse:RHO`` (f_r = ρ/π) or ``lobe:RHO,N`` (the notes' lobe ρ (R(ω_i)·ω_r)ⁿ, Definition 4.1.6) seen
  from ω_r (``wr``, default n̂);
* the light: either an environment L(ω_i), a formula in the components ``x, y, z`` of ω_i and its angles
  ``theta, phi`` (default ``1``, a uniform sky), or a one-sided parallelogram emitter ``"CORNER; E1; E2"`` of
  radiance ``light_radiance`` (the sky then black; it emits on the side of E1 × E2).

The reference value is the same integral by adaptive quadrature (scipy ``cubature``, else ``dblquad``, over
(θ, φ) for an environment and over the parallelogram's area form for an emitter), to 1e-10.
"""

from __future__ import annotations

import numpy as np

from . import answers, expressions

__all__ = ["add_parser", "estimate_answer", "ESTIMATORS"]

ESTIMATORS = ("uniform", "cosine", "stratified", "lobe", "emitter", "mis")
_DIRECTION = ("x", "y", "z", "theta", "phi")
QUADRATURE_RTOL = 1e-10
CUBATURE_SUBDIVISIONS = 200  # about 0.6 s of cubature before dblquad takes over (see _quadrature)


def _brdf(text: str, wr: np.ndarray):
    """The BRDF callable ω_i ↦ f_r(ω_i, ω_r) and its lobe exponent (None for diffuse)."""
    from ..rendering import brdf

    kind, _, parameters = text.partition(":")
    if kind == "diffuse":
        (rho,) = answers.floats(parameters or "1", 1, "--brdf")
        brdf.diffuse(rho, np.array([0.0, 0.0, 1.0]), wr)  # validates ρ ∈ [0, 1]
        return (lambda wi: brdf.diffuse(rho, wi, wr)), None
    if kind == "lobe":
        rho, n = answers.floats(parameters, 2, "--brdf")
        brdf.lobe(rho, n, np.array([0.0, 0.0, 1.0]), wr)  # validates ρ, n ≥ 0
        return (lambda wi: brdf.lobe(rho, n, wi, wr)), (rho, n)
    raise ValueError(f"--brdf: expected diffuse:RHO or lobe:RHO,N, got {text!r}")


def _environment(formula: str):
    """L(ω_i) from a formula in x, y, z, theta, phi, as a vectorised function of (N, 3) directions.

    The formula is read by :mod:`fgraphics.cli.expressions` (a whitelist parser); sympy's ``lambdify`` then prints that
    checked sympy expression as numpy code — the user's text itself is never evaluated."""
    import sympy as sp

    expression = expressions.parse(formula, _DIRECTION)
    if expression.has(sp.I):
        raise ValueError(f"--radiance: {formula!r} is complex; radiance is a real number")
    symbols = [sp.Symbol(name, real=True) for name in _DIRECTION]
    f = sp.lambdify(symbols, expression, modules="numpy")

    def radiance(wi):
        wi = np.asarray(wi, dtype=np.float64)
        theta = np.arccos(np.clip(wi[..., 2], -1.0, 1.0))
        phi = np.arctan2(wi[..., 1], wi[..., 0])
        with np.errstate(all="ignore"):
            L = np.broadcast_to(np.asarray(f(wi[..., 0] + 0j, wi[..., 1] + 0j, wi[..., 2] + 0j, theta + 0j,
                                             phi + 0j), dtype=np.complex128), wi.shape[:-1])
        if not np.all(np.isfinite(L)):
            raise ValueError(f"--radiance: {formula!r} is not finite at every sampled direction")
        if np.any(L.imag != 0):
            raise ValueError(f"--radiance: {formula!r} is complex at some directions (outside its real domain)")
        return np.ascontiguousarray(L.real)

    return radiance


def _light(text: str, radiance: str):
    from ..rendering.estimators import AreaLight

    parts = [p for p in text.split(";")]
    if len(parts) != 3:
        raise ValueError("--light: expected 'CORNER; E1; E2' (three vectors separated by ';')")
    corner, e1, e2 = (answers.floats(p, 3, "--light") for p in parts)
    return AreaLight(corner, e1, e2, answers.to_float(expressions.parse_number(radiance), "--light-radiance"))


def _direction(theta, phi):
    s = np.sin(theta)
    return np.stack(np.broadcast_arrays(s * np.cos(phi), s * np.sin(phi), np.cos(theta)), -1)


def _quadrature(integrand, lower, upper) -> float:
    """∫ over the rectangle ``lower``–``upper`` to :data:`QUADRATURE_RTOL`; ``integrand`` maps (N, 2) points to (N,)
    values.

    First scipy's adaptive ``cubature`` (a Gauss–Kronrod product rule, vectorised over its nodes, where nested
    ``dblquad`` calls the integrand once per point: far slower on a sharp lobe). Its product rule
    splits every axis, so an endpoint singularity (a radiance like 1/√z at the horizon) does not converge in
    :data:`CUBATURE_SUBDIVISIONS`; then QUADPACK's ``dblquad``, whose extrapolation handles it, refusing an
    integral that does not converge either (a pole, a non-integrable radiance) instead of returning its last guess.
    """
    import warnings

    from scipy.integrate import IntegrationWarning, cubature, dblquad

    with np.errstate(all="ignore"):
        result = cubature(integrand, lower, upper, rtol=QUADRATURE_RTOL, atol=1e-12,
                          max_subdivisions=CUBATURE_SUBDIVISIONS)
    if result.status == "converged" and np.isfinite(result.estimate):
        return float(result.estimate)

    def pointwise(y, x):
        return float(integrand(np.array([[x, y]]))[0])

    with warnings.catch_warnings(), np.errstate(all="ignore"):
        warnings.simplefilter("error", IntegrationWarning)
        try:
            value, _ = dblquad(pointwise, lower[0], upper[0], lower[1], upper[1], epsabs=1e-12,
                               epsrel=QUADRATURE_RTOL)
        except IntegrationWarning as exc:
            raise ValueError("the reflection integral does not converge by quadrature (is the radiance integrable "
                             f"over the hemisphere?): {str(exc).splitlines()[0]}") from None
    if not np.isfinite(value):
        raise ValueError("the reflection integral is not finite: the radiance is not integrable")
    return value


def _reference_environment(f, L) -> float:
    """∫_0^{2π} ∫_0^{π/2} f L cos θ sin θ dθ dφ by adaptive cubature over (θ, φ)."""
    def integrand(points):
        theta, phi = points[:, 0], points[:, 1]
        w = _direction(theta, phi)
        return f(w) * L(w) * np.cos(theta) * np.sin(theta)

    return _quadrature(integrand, [0.0, 0.0], [np.pi / 2, 2 * np.pi])


def _reference_emitter(f, light) -> float:
    """The area form ∫∫ f L_e cos θ_i cos θ_s / r² dA over the parallelogram (Definition 4.1.4, §4.1.3), by
    adaptive cubature over its (α, β) ∈ [0, 1]²."""
    c, a, b = (np.asarray(x, dtype=np.float64) for x in (light.corner, light.e1, light.e2))
    normal = np.cross(a, b)
    area = np.linalg.norm(normal)
    normal = normal / area

    def integrand(points):
        y = c + points[:, :1] * a + points[:, 1:] * b
        r = np.linalg.norm(y, axis=1)
        w = y / r[:, None]
        cos_s = -w @ normal
        seen = (cos_s > 0) & (w[:, 2] > 0)
        out = np.zeros(len(points))
        if np.any(seen):
            out[seen] = f(w[seen]) * light.radiance * w[seen, 2] * cos_s[seen] / r[seen] ** 2 * area
        return out

    return _quadrature(integrand, [0.0, 0.0], [1.0, 1.0])


def estimate_answer(estimator: str, n: int, *, brdf: str = "diffuse:1", wr: str = "0,0,1", radiance: str = "1",
                    light: str | None = None, light_radiance: str = "1", seed: int = 0,
                    heuristic: str = "balance") -> dict[str, dict]:
    """One run of a §4.2.1 estimator with ``n`` samples: the estimate, its standard error √(σ²/N), the quadrature
    value and z = (estimate − value)/√(standard error² + (1e-10 · max(1, |value|))²), the second term the
    quadrature's tolerance.

    Notes: §4.2.1 (uniform, cosine, stratified — n must be a square, a √n × √n grid — and BRDF importance sampling
    of the lobe), with emitter sampling and MIS of :mod:`fgraphics.rendering.estimators`; the uniform estimator is
    (2π/N) Σ f L cos θ_i, not the notes' 1/(2πN) (E4.2-2).
    """
    from ..rendering import estimators

    if estimator not in ESTIMATORS:
        raise ValueError(f"estimator: expected one of {', '.join(ESTIMATORS)}, got {estimator!r}")
    w_r = answers.floats(wr, 3, "--wr")
    if not np.linalg.norm(w_r) > 0:
        raise ValueError("--wr: the zero vector is not a direction")
    w_r = w_r / np.linalg.norm(w_r)
    f, lobe = _brdf(brdf, w_r)
    rng = np.random.default_rng(seed)
    needs_light = estimator in ("emitter", "mis")
    if needs_light != (light is not None):
        raise ValueError("emitter and mis estimate the light of --light; the others integrate --radiance"
                         if needs_light else f"{estimator} integrates --radiance; --light is for emitter and mis")
    if needs_light:
        area = _light(light, light_radiance)
        result = (estimators.estimate_emitter(f, area, n, rng) if estimator == "emitter"
                  else estimators.estimate_mis(f, area, n, rng, heuristic=heuristic))
        reference = _reference_emitter(f, area)
    else:
        L = _environment(radiance)
        if estimator == "uniform":
            result = estimators.estimate_uniform(f, L, n, rng)
        elif estimator == "cosine":
            result = estimators.estimate_cosine(f, L, n, rng)
        elif estimator == "stratified":
            side = int(round(np.sqrt(n)))
            if side * side != n:
                raise ValueError(f"stratified: n must be a square (a √n × √n grid), got {n}")
            result = estimators.estimate_stratified(f, L, side, side, rng)
        else:
            if lobe is None:
                raise ValueError("the lobe estimator samples the lobe BRDF: give --brdf lobe:RHO,N")
            result = estimators.estimate_lobe(f, L, w_r, lobe[1], n, rng)
        reference = _reference_environment(f, L)
    error = float(np.sqrt(result.variance))
    # z against both uncertainties: the estimator's and the quadrature's (relative tolerance 1e-10)
    spread = np.hypot(error, QUADRATURE_RTOL * max(1.0, abs(reference)))
    z = (result.value - reference) / spread
    if not (np.isfinite(result.value) and np.isfinite(error)):
        raise ValueError("the estimate or its variance is not finite: the integrand is not square-integrable under "
                         "this sampling")
    n = answers.numeric_entry
    return {"estimate": n(result.value, label="⟨L_r⟩"), "standard_error": n(error, label="√(σ²/N)"),
            "reference": n(reference, label="L_r by quadrature"), "z": n(z, label="(estimate − reference)/spread"),
            "samples": n(result.n, label="N")}


EXAMPLES = """\
examples:
  fgraphics estimate cosine --brdf diffuse:0.5 --radiance z --n 1024
  fgraphics estimate stratified --brdf diffuse:1 --radiance "1 + x" --n 256
  fgraphics estimate lobe --brdf lobe:0.8,20 --wr 0,0.6,0.8 --n 4096
  fgraphics estimate emitter --brdf diffuse:1 --light "-0.5,-0.5,1; 0,1,0; 1,0,0" --n 4096
  fgraphics estimate mis --brdf lobe:0.8,20 --light "-0.5,-0.5,1; 0,1,0; 1,0,0" --n 2048 --heuristic power"""


def add_parser(sub) -> None:
    from . import parsers

    es = parsers.command(sub, "estimate", "a Monte Carlo estimator of the reflection integral, against quadrature",
                         EXAMPLES)
    es.add_argument("estimator", choices=ESTIMATORS, metavar="ESTIMATOR", help=", ".join(ESTIMATORS))
    es.add_argument("--n", type=int, required=True, help="samples (stratified: a square; mis: per technique)")
    es.add_argument("--brdf", default="diffuse:1", help="diffuse:RHO or lobe:RHO,N (default diffuse:1)")
    es.add_argument("--wr", default="0,0,1", metavar="X,Y,Z", help="the outgoing direction ω_r (n̂ = +z; default n̂)")
    es.add_argument("--radiance", default="1", help="the incident radiance L(ω_i): a formula in x, y, z, theta, phi "
                    "(default 1, a uniform sky)")
    es.add_argument("--light", metavar="C; E1; E2",
                    help="emitter, mis: a one-sided parallelogram light C + a E1 + b E2")
    es.add_argument("--light-radiance", default="1", help="the light's radiance L_e (default 1)")
    es.add_argument("--heuristic", choices=("balance", "power"), default="balance", help="mis weights (default "
                    "balance)")
    es.add_argument("--seed", type=int, default=0, help="the random generator's seed (default 0)")
    answers.homework_options(es, at=None, names="estimate, standard_error, reference, z, samples", numeric=False,
                             latex=False, seconds=120)
    es.set_defaults(run=_run)


def _run(args) -> int:
    expressions.require_sympy()
    result, _ = answers.answer(args, lambda: estimate_answer(
        args.estimator, args.n, brdf=args.brdf, wr=args.wr, radiance=args.radiance, light=args.light,
        light_radiance=args.light_radiance, seed=args.seed, heuristic=args.heuristic))
    return answers.report(args, result)
