"""Judging a Monte Carlo estimator written by someone else: by its answers' statistics, not by our random stream.

A right estimator that samples differently (cosine instead of uniform directions, its own generator calls) gives
different numbers from the reference on the same seed, so it cannot be compared to 1e-15. Instead, for each case
of a Monte Carlo item (:class:`fgraphics.registry.MonteCarlo`), the subject is run ``runs`` times with fresh
generators, and

- **bias**: the mean of its runs is compared with the exact value (a closed form) by Student's t with the runs'
  own spread (t = (mean − exact) / (s/√R), R − 1 degrees of freedom) — what the subject reports as its variance
  plays no part, so a subject cannot pass by overstating its error;
- **reported variance**, when the subject returns one (a ``variance`` field, the estimate's σ²/N): the runs'
  sample variance s² may not exceed the mean reported variance significantly (one-sided χ² test with R − 1
  degrees of freedom) — an estimator that claims more precision than it has fails; a conservative one passes;
- **spread**: the runs' sample variance s² may not exceed that of ``runs`` runs of the item's own estimator (the
  public one, at the same arguments and fresh seeds) significantly (one-sided F-test, R − 1 and R − 1 degrees of
  freedom): a test of the mean alone has no power against noise, so an estimate plus N(0, 1e3), or one that uses
  2 samples whatever n is, would pass it. A *less* noisy estimator (stratified where the item is uniform) passes;
- **zero spread**: runs that all return the same number (a zero-variance importance sampler) must equal the exact
  value to ``exact_tolerance``.

Each test is made at level α per item, split over the cases and the three tests by Šidák's correction
(1 − (1 − α)^(1/k)), so a right estimator fails an item with probability ≤ α (measured over 20 seeds:
docs/monte-carlo.md).
"""

from __future__ import annotations

import math
import time
from typing import Any, Callable, Sequence

import numpy as np

from ..registry import Case, Derivation, MonteCarlo
from .compare import describe, sidak
from .results import row
from .subject import Outcome, call


def _value_and_variance(answer: Any) -> tuple[float, float | None]:
    """(estimate, reported variance or None) from an Estimate-like answer, a (value, variance, ...) tuple or a
    number; ``TypeError``/``ValueError`` when it is none of these."""
    if hasattr(answer, "value"):
        value, variance = answer.value, getattr(answer, "variance", None)
    elif isinstance(answer, (tuple, list)) and len(answer) >= 1:
        value, variance = answer[0], (answer[1] if len(answer) >= 2 else None)
    else:
        value, variance = answer, None
    value = float(np.asarray(value, dtype=np.float64).reshape(()))
    variance = None if variance is None else float(np.asarray(variance, dtype=np.float64).reshape(()))
    if not math.isfinite(value) or (variance is not None and not (math.isfinite(variance) and variance >= 0)):
        raise ValueError(f"not a finite estimate: value {value}, variance {variance}")
    return value, variance


def runs_of(function: Callable, mc: MonteCarlo, case: Case, index: int, seed: int, side: int = 0) -> list[Outcome]:
    """``mc.runs`` calls of ``function(**mc.arguments(case), rng=...)`` with independent generators (side 0: the
    function judged, 1: the item's own estimator, whose streams are independent of the judged one's)."""
    arguments = mc.arguments(case)
    streams = np.random.SeedSequence([seed, index, side]).spawn(mc.runs)
    return [call(function, **arguments, rng=np.random.default_rng(s)) for s in streams]


#: the tests made on each case (bias, reported variance, spread), over which α is split
TESTS_PER_CASE = 3


def verdict(outcomes: Sequence[Outcome], exact: float, mc: MonteCarlo, alpha: float,
            reference: Sequence[Outcome] = ()) -> tuple[str | None, dict]:
    """Why these runs are wrong at level ``alpha`` (None when they pass), and the statistics; ``reference`` are
    runs of the item's own estimator, whose spread the runs may not exceed significantly."""
    for o in outcomes:
        if o.error is not None:
            return f"raised {type(o.error).__name__}: {str(o.error).splitlines()[0][:200] if str(o.error) else ''}", {}
    try:
        pairs = [_value_and_variance(o.value) for o in outcomes]
    except (TypeError, ValueError) as exc:
        return f"the answer is not an estimate ({exc})", {}
    values = np.array([p[0] for p in pairs])
    mean, s = float(values.mean()), float(values.std(ddof=1))
    stats = {"mean": mean, "exact": exact, "runs": len(values), "sd": s}
    from scipy import stats as st

    if s <= 1e-15 * max(1.0, abs(mean)):  # every run gave the same number
        err = abs(mean - exact) / max(abs(exact), 1e-300)
        stats["relative_error"] = err
        if err > mc.exact_tolerance:
            return (f"every run returns {mean:.10g}, exact {exact:.10g} (relative error {err:.2g} > "
                    f"{mc.exact_tolerance:g})"), stats
        return None, stats
    t = (mean - exact) / (s / math.sqrt(len(values)))
    p_bias = 2 * float(st.t.sf(abs(t), len(values) - 1))
    stats.update(t=t, p_bias=p_bias)
    if p_bias < alpha:
        return (f"biased: mean of {len(values)} runs {mean:.6g} vs exact {exact:.6g}, t = {t:.2f} "
                f"(p = {p_bias:.2g} < {alpha:.2g})"), stats
    reported = [p[1] for p in pairs]
    if all(r is not None for r in reported):
        claimed = float(np.mean(reported))
        chi2 = (len(values) - 1) * s * s / max(claimed, 1e-300)
        p_var = float(st.chi2.sf(chi2, len(values) - 1))
        stats.update(reported_variance=claimed, run_variance=s * s, p_variance=p_var)
        if p_var < alpha:
            return (f"understates its variance: reports {claimed:.3g}, the runs vary by {s * s:.3g} "
                    f"(χ² = {chi2:.1f} on {len(values) - 1} dof, p = {p_var:.2g} < {alpha:.2g})"), stats
    ours = [_value_and_variance(o.value)[0] for o in reference if o.error is None]
    if len(ours) >= 2:
        r2 = float(np.var(ours, ddof=1))
        F = s * s / max(r2, 1e-300 * max(1.0, mean * mean))
        p_spread = float(st.f.sf(F, len(values) - 1, len(ours) - 1))
        stats.update(reference_run_variance=r2, F=F, p_spread=p_spread)
        if p_spread < alpha:
            return (f"too noisy: its runs vary by {s * s:.3g}, the item's estimator's by {r2:.3g} at the same n "
                    f"(F = {F:.3g} on {len(values) - 1}, {len(ours) - 1} dof, p = {p_spread:.2g} < {alpha:.2g}): "
                    "fewer samples than n, or noise added"), stats
    return None, stats


def judge(d: Derivation, name: str, function: Callable, cases: Sequence[Case], *, kind: str, strict: bool = False,
          seed: int = 0):
    """The result row of ``function`` (called like ``d.monte_carlo.public``) on ``d``'s cases, judged by the
    statistics above; cases marked undefined must be refused (ValueError) — answers there are counted apart for
    a subject unless ``strict``."""
    mc = d.monte_carlo
    start = time.perf_counter()
    defined = [c for c in cases if not c.undefined]
    alpha = sidak(mc.alpha, TESTS_PER_CASE * len(defined))
    failures, answered_undefined = [], []
    worst = 0.0
    for index, case in enumerate(cases):
        if case.undefined:
            outcome = call(function, **mc.arguments(case), rng=np.random.default_rng(index))
            if outcome.error is None:
                if kind == "subject" and not strict:
                    answered_undefined.append(case.name)
                else:
                    failures.append((case, "undefined here (too few samples), but an estimate was returned"))
            continue
        why, stats = verdict(runs_of(function, mc, case, index, seed), mc.exact(case), mc, alpha,
                             runs_of(mc.public, mc, case, index, seed, side=1))
        worst = max(worst, abs(stats.get("t", 0.0)))
        if why:
            failures.append((case, why))
    method = (f"{mc.runs} independent runs per case: t-test of the mean against the exact value, one-sided χ² of "
              f"the reported variance, one-sided F-test of the runs' spread against {mc.runs} runs of the item's "
              f"estimator, each at p ≥ {alpha:.2g} (α = {mc.alpha:g} per item, Šidák over "
              f"{TESTS_PER_CASE * len(defined)} tests); max_error is the largest |t|")

    def expected(case):
        return f"{mc.exact(case):.10g}" if not case.undefined else "ValueError (undefined)"

    return row(d, name, kind, cases, failures, answered_undefined, worst, alpha, start, method,
               lambda case: describe(mc.arguments(case)), expected)


def biased(public: Callable, bias: Callable[[Any], float]) -> Callable:
    """A wrong estimator: ``public``'s estimate moved by ``bias(estimate)`` (its variance unchanged)."""

    def wrong(*args, **kwargs):
        e = public(*args, **kwargs)
        return e._replace(value=e.value + bias(e))

    return wrong


def understated(public: Callable, factor: float = 0.25) -> Callable:
    """A wrong estimator: ``public``'s estimate with its variance × ``factor``."""

    def wrong(*args, **kwargs):
        e = public(*args, **kwargs)
        return e._replace(variance=e.variance * factor)

    return wrong
