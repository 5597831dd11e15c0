"""Judging a renderer written by someone else: by the statistics of its images, not by our random stream.

A right renderer that draws its samples differently gives different pixels from the reference on the same seed,
so its image cannot be compared to 1e-15. Instead, for each case of a rendering item
(:class:`fgraphics.registry.Images`), the subject renders the case R times with R independent seeds at spp/R
samples per pixel (together the work of one render), and each run is reduced to its **summaries**: the mean of
each colour channel over the whole image and over each quadrant (2 × 2 blocks of pixels, which see a mirrored or
shifted image; a 4 × 4 image has quadrants of 2 × 2 pixels). Across the runs, each summary is compared

- with the exact image where a closed form exists (the glowing box), by Student's t with the runs' own spread,
  t = (m − e)/(s/√R), R − 1 degrees of freedom;
- elsewhere (the room) with R runs of the reference at fresh seeds, by Welch's t (Welch–Satterthwaite degrees of
  freedom);
- and where the runs do not vary (an exact estimator, the glowing box under cosine sampling), the summaries must
  equal the expected ones to ``exact_tolerance`` (relative) — a renderer that ignores its ``seed`` is told so;
- and their spread with that of R runs of the reference, by a one-sided F-test (R − 1, R − 1 degrees of
  freedom): a test of the means alone has no power against noise (an image plus N(0, 1e3) passes it), so a
  renderer noisier than the notes' estimator at the same spp fails — where the reference does not vary at all
  (cosine sampling in the glowing box is exact), a renderer that does is told that the item's estimator is exact
  there.

The per-pixel variance a subject reports plays no part, so a renderer cannot pass by overstating its noise. Each
test is made at level α per item, split over the tests and cases by Šidák's correction, so a right renderer fails
an item with probability ≤ α if the summaries are normal (a mean over ≥ 16 pixels × spp/R samples; the false
failures measured are in docs/cli.md).
"""

from __future__ import annotations

import time
from typing import Any, Callable, Sequence

import numpy as np

from ..registry import Case, Derivation
from .compare import describe, sidak
from .results import row
from .subject import Outcome, call

#: per-run summaries of an (H, W, 3) image with even sides: 3 channel means of the image and of each quadrant
SUMMARIES = 15
#: the tests made on each summary (its mean, its spread), over which α is split
TESTS_PER_SUMMARY = 2


def mean_image(answer: Any) -> np.ndarray:
    """The (H, W, 3) mean image of a renderer's answer: an object with ``.mean`` (``Image``), a (mean, variance,
    ...) tuple or the array itself; ``ValueError`` when it is none of these or not finite."""
    if isinstance(answer, tuple) and not hasattr(answer, "mean"):
        answer = answer[0] if len(answer) else None
    elif not isinstance(answer, np.ndarray) and hasattr(answer, "mean") and not callable(answer.mean):
        answer = answer.mean
    try:
        image = np.asarray(answer, dtype=np.float64)
    except (TypeError, ValueError) as exc:
        raise ValueError(f"not an image ({type(answer).__name__}: {exc})") from None
    if image.ndim != 3 or image.shape[-1] != 3:
        raise ValueError(f"expected an (H, W, 3) image, got shape {image.shape}")
    if not np.all(np.isfinite(image)):
        raise ValueError("the image has NaN or infinite pixels")
    return image


def summaries(image: np.ndarray) -> np.ndarray:
    """The channel means of the whole image and (sides even) of its four quadrants: shape (15,) or (3,)."""
    H, W, _ = image.shape
    whole = image.mean(axis=(0, 1))
    if H % 2 or W % 2:
        return whole
    quadrants = image.reshape(2, H // 2, 2, W // 2, 3).mean(axis=(1, 3)).reshape(-1)
    return np.concatenate([whole, quadrants])


def seeds(seed: int, index: int, side: int, runs: int) -> list[int]:
    """``runs`` independent integer seeds for case ``index`` (side 0: the subject, 1: the reference)."""
    return [int(s) for s in np.random.SeedSequence([seed, index, side]).generate_state(runs)]


def renders(function: Callable, case: Case, run_seeds: Sequence[int]) -> list[Outcome]:
    """``function(**inputs)`` once per seed, at spp/R samples per pixel."""
    spp = max(1, case.inputs["spp"] // len(run_seeds))
    return [call(function, **{**case.inputs, "spp": spp, "seed": s}) for s in run_seeds]


def _two_sided_t(t: np.ndarray, dof: np.ndarray) -> np.ndarray:
    from scipy import stats as st

    return 2 * st.t.sf(np.abs(t), dof)


def compare(runs: np.ndarray, expected: np.ndarray, reference_runs: np.ndarray | None, exact_tolerance: float):
    """Per summary: (p value, t) of the subject's runs (R, k) against the exact summaries (k,) or the reference's
    runs (R', k). Summaries that vary in neither get p = 1 where they agree to ``exact_tolerance`` and p = 0
    where they do not (t = ±inf)."""
    R = len(runs)
    m, s2 = runs.mean(0), runs.var(0, ddof=1)
    if reference_runs is None:
        e, se2, dof = expected, s2 / R, np.full(m.shape, R - 1.0)
    else:
        e, r2, Rr = reference_runs.mean(0), reference_runs.var(0, ddof=1), len(reference_runs)
        se2 = s2 / R + r2 / Rr
        with np.errstate(divide="ignore", invalid="ignore"):
            dof = se2**2 / ((s2 / R) ** 2 / (R - 1) + (r2 / Rr) ** 2 / (Rr - 1))
    scale = np.maximum(np.abs(m), np.abs(e))
    still = np.sqrt(se2) <= 1e-12 * scale  # no run varies (beyond rounding): an exact comparison
    with np.errstate(divide="ignore", invalid="ignore"):
        t = np.where(still, 0.0, (m - e) / np.sqrt(np.where(still, 1.0, se2)))
        p = np.where(still, 1.0, _two_sided_t(t, np.where(still, 1.0, dof)))
    off = still & (np.abs(m - e) > exact_tolerance * scale)
    return np.where(off, 0.0, p), np.where(off, np.copysign(np.inf, m - e), t), still


def judge(d: Derivation, name: str, function: Callable, cases: Sequence[Case], *, kind: str, strict: bool = False,
          seed: int = 0):
    """The result row of renderer ``function`` (called like ``d.reference``) on ``d``'s cases, judged by the
    statistics above; cases marked undefined must be refused (ValueError) — answers there are counted apart for a
    subject unless ``strict``."""
    spec = d.images
    start = time.perf_counter()
    defined = [c for c in cases if not c.undefined]
    alpha = sidak(spec.alpha, TESTS_PER_SUMMARY * SUMMARIES * len(defined))
    failures, answered_undefined, worst = [], [], 0.0
    for index, case in enumerate(cases):
        if case.undefined:
            if call(function, **case.inputs).error is None:
                if kind == "subject" and not strict:
                    answered_undefined.append(case.name)
                else:
                    failures.append((case, "undefined here, but an image was returned"))
            continue
        why, t = _verdict(d, function, case, index, seed, alpha)
        worst = max(worst, t)
        if why:
            failures.append((case, why))
            if kind != "subject":  # a mutant is killed by its first failing case
                break
    method = (f"{spec.runs} runs per case at spp/{spec.runs}, independent seeds: the channel means of the image "
              f"and of its quadrants, t-tested against the closed form or Welch-tested against {spec.runs} "
              f"reference runs, and their spread F-tested against the reference runs', each at p ≥ {alpha:.2g} "
              f"(α = {spec.alpha:g} per item, Šidák over {TESTS_PER_SUMMARY * SUMMARIES * len(defined)} tests); "
              "max_error is the largest |t|")
    return row(d, name, kind, cases, failures, answered_undefined, worst, alpha, start, method,
               lambda case: describe(case.inputs, 300), lambda case: "see why")


def _verdict(d: Derivation, function: Callable, case: Case, index: int, seed: int, alpha: float):
    """(why the case fails or None, the largest |t|)."""
    spec = d.images
    outcomes = renders(function, case, seeds(seed, index, 0, spec.runs))
    for o in outcomes:
        if o.error is not None:
            first = str(o.error).splitlines()[0][:200] if str(o.error) else ""
            return f"raised {type(o.error).__name__}: {first}", 0.0
    exact = spec.exact(case)
    reference = [mean_image(o.value) for o in renders(d.reference, case, seeds(seed, index, 1, spec.runs))]
    ours = np.array([summaries(x) for x in reference])
    reference_runs = None
    if exact is None:
        exact, reference_runs = reference[0], ours
    try:
        images = [mean_image(o.value) for o in outcomes]
    except ValueError as exc:
        return f"the answer is not an image: {exc}", 0.0
    if images[0].shape != exact.shape:
        return f"expected an image of shape {exact.shape}, got {images[0].shape}", 0.0
    runs = np.array([summaries(x) for x in images])
    p, t, still = compare(runs, summaries(exact) if reference_runs is None else None, reference_runs,
                          spec.exact_tolerance)
    k = int(np.argmin(p))
    largest = float(np.max(np.abs(t)))
    if p[k] >= alpha:
        return _spread(runs, ours, alpha), largest
    what = _summary_name(k)
    m = runs[:, k].mean()
    e = summaries(exact)[k] if reference_runs is None else reference_runs[:, k].mean()
    if still[k]:
        return (f"{what}: every run gives {m:.10g}, expected {e:.10g} (the runs do not vary: an exact estimator here, "
                f"or a renderer that ignores its seed)"), largest
    return (f"{what}: mean of {len(runs)} runs {m:.6g} vs {e:.6g} expected, t = {t[k]:.2f} (p = {p[k]:.2g} < "
            f"{alpha:.2g})"), largest


def spread(runs: np.ndarray, reference_runs: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Per summary: (one-sided p value, F) of the subject's runs' variance (R, k) exceeding the reference runs'
    (R', k). Where the reference does not vary (beyond rounding) and the runs do, p = 0 (F = inf)."""
    from scipy import stats as st

    s2, r2 = runs.var(0, ddof=1), reference_runs.var(0, ddof=1)
    scale = np.maximum(np.abs(runs.mean(0)), np.abs(reference_runs.mean(0)))
    floor = (1e-12 * scale) ** 2  # rounding-level spread counts as none
    with np.errstate(divide="ignore", invalid="ignore"):
        F = np.where(s2 <= floor, 0.0, s2 / np.maximum(r2, floor))
        F = np.where((r2 <= floor) & (s2 > floor), np.inf, F)
    return st.f.sf(F, len(runs) - 1, len(reference_runs) - 1), F


def _spread(runs: np.ndarray, reference_runs: np.ndarray, alpha: float) -> str | None:
    """Why the runs are noisier than the reference's at level ``alpha``, or None."""
    p, F = spread(runs, reference_runs)
    k = int(np.argmin(p))
    if p[k] >= alpha:
        return None
    what, s2, r2 = _summary_name(k), runs[:, k].var(ddof=1), reference_runs[:, k].var(ddof=1)
    if not np.isfinite(F[k]):
        return (f"{what}: the runs vary (variance {s2:.3g}) where the item's estimator is exact (every reference run "
                "gives the same value): not the notes' estimator, or noise added")
    return (f"{what}: too noisy — the runs vary by {s2:.3g}, the reference's by {r2:.3g} at the same spp (F = "
            f"{F[k]:.3g}, p = {p[k]:.2g} < {alpha:.2g}): fewer samples than spp, or noise added")


def _summary_name(k: int) -> str:
    channel = k % 3
    if k < 3:
        return f"image mean, channel {channel}"
    quadrant = ("top left", "top right", "bottom left", "bottom right")[(k - 3) // 3]
    return f"{quadrant} quadrant mean, channel {channel}"


def scaled(reference: Callable, factor: float) -> Callable:
    """A wrong renderer: ``reference``'s mean image × ``factor`` (an albedo or emission off by that factor)."""

    def wrong(*args, **kwargs):
        return mean_image(reference(*args, **kwargs)) * factor

    return wrong


def mirrored(reference: Callable) -> Callable:
    """A wrong renderer: ``reference``'s mean image mirrored left to right (a camera axis flipped)."""

    def wrong(*args, **kwargs):
        return mean_image(reference(*args, **kwargs))[:, ::-1]

    return wrong


def mutants(d: Derivation) -> dict[str, tuple[Callable, str]]:
    """The rendering items' own wrong renderers, judged as a subject is."""
    return {"dimmer": (scaled(d.reference, 0.97), "the image 3% darker"),
            "mirrored": (mirrored(d.reference), "the image mirrored left to right")}
