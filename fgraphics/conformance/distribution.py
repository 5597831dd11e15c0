"""Judging a sampler written by someone else by the distribution of its directions, not by its map.

The notes fix a sampler's density (uniform on the hemisphere, ∝ cos θ, uniform on the sphere), not the map from
[0, 1)² to directions: Malley's method by polar coordinates and the concentric map are both right, and give
different directions for the same u. So a subject of a sampler item (:class:`fgraphics.registry.Distribution`) is
called once on ``samples`` uniform points u, and judged by

- **the domain**: every direction a unit vector (to 1e-9), on the item's domain (z ≥ 0 on a hemisphere);
- **the density**: Pearson's χ² of a histogram of the directions over equal-solid-angle cells in (z, φ) against the
  item's pdf integrated over each cell (cells expecting fewer than 5 samples pooled, as Mitsuba's χ² test does),
  at level α.
"""

from __future__ import annotations

import time
from typing import Callable, Sequence

import numpy as np

from ..registry import Case, Derivation
from .compare import describe
from .results import row
from .subject import call

#: cells of the histogram: equal steps in z = cos θ (equal solid angle) and in φ
Z_CELLS, PHI_CELLS = 20, 40


def expected_fractions(pdf: Callable[[np.ndarray], np.ndarray], domain: str, fine: int = 8) -> np.ndarray:
    """The probability of each (z, φ) cell under ``pdf`` (per steradian), by the midpoint rule on ``fine`` × ``fine``
    points per cell (a cell's solid angle is Δz Δφ)."""
    z0 = 0.0 if domain == "hemisphere" else -1.0
    nz, nphi = Z_CELLS * fine, PHI_CELLS * fine
    z = z0 + (np.arange(nz) + 0.5) * (1 - z0) / nz
    phi = (np.arange(nphi) + 0.5) * 2 * np.pi / nphi
    Z, PHI = np.meshgrid(z, phi, indexing="ij")
    s = np.sqrt(np.maximum(0.0, 1 - Z * Z))
    w = np.stack([s * np.cos(PHI), s * np.sin(PHI), Z], -1)
    mass = pdf(w) * ((1 - z0) / nz) * (2 * np.pi / nphi)
    return mass.reshape(Z_CELLS, fine, PHI_CELLS, fine).sum(axis=(1, 3))


def histogram(directions: np.ndarray, domain: str) -> np.ndarray:
    """Counts of the directions in the (z, φ) cells."""
    z0 = 0.0 if domain == "hemisphere" else -1.0
    z, phi = directions[:, 2], np.mod(np.arctan2(directions[:, 1], directions[:, 0]), 2 * np.pi)
    iz = np.clip(((z - z0) / (1 - z0) * Z_CELLS).astype(int), 0, Z_CELLS - 1)
    iphi = np.clip((phi / (2 * np.pi) * PHI_CELLS).astype(int), 0, PHI_CELLS - 1)
    counts = np.zeros((Z_CELLS, PHI_CELLS))
    np.add.at(counts, (iz, iphi), 1)
    return counts


def chi_square(counts: np.ndarray, fractions: np.ndarray) -> tuple[float, int, float]:
    """(χ², degrees of freedom, p) of observed ``counts`` against expected ``fractions`` of their total, cells
    expecting fewer than 5 pooled into one."""
    from scipy import stats as st

    n = counts.sum()
    expected = (fractions / fractions.sum() * n).ravel()
    observed = counts.ravel()
    small = expected < 5
    e = np.r_[expected[~small], expected[small].sum()] if np.any(small) else expected[~small]
    o = np.r_[observed[~small], observed[small].sum()] if np.any(small) else observed[~small]
    keep = e > 0
    if np.any(o[~keep] > 0):  # samples where the density is 0
        return np.inf, int(keep.sum()) - 1, 0.0
    stat = float(np.sum((o[keep] - e[keep]) ** 2 / e[keep]))
    dof = int(keep.sum()) - 1
    return stat, dof, float(st.chi2.sf(stat, dof))


def verdict(function: Callable, d: Derivation, seed: int) -> tuple[str | None, float]:
    """Why the subject's directions are not the item's distribution (None when they are), and the χ²."""
    spec = d.distribution
    u = np.random.default_rng(np.random.SeedSequence([seed, 17])).uniform(size=(spec.samples, 2))
    outcome = call(function, u)
    if outcome.error is not None:
        return f"raised {type(outcome.error).__name__}: {str(outcome.error).splitlines()[0][:200]}", 0.0
    try:
        w = np.asarray(outcome.value, dtype=np.float64)
    except (TypeError, ValueError) as exc:
        return f"the answer is not directions ({exc})", 0.0
    if w.shape != (spec.samples, 3):
        return f"expected ({spec.samples}, 3) directions for ({spec.samples}, 2) points u, got shape {w.shape}", 0.0
    if not np.all(np.isfinite(w)) or np.max(np.abs(np.linalg.norm(w, axis=1) - 1)) > 1e-9:
        return "not unit vectors (or not finite)", 0.0
    if spec.domain == "hemisphere" and np.min(w[:, 2]) < -1e-12:
        return f"{int(np.sum(w[:, 2] < 0))} directions below the horizon (z < 0) of a hemisphere sampler", 0.0
    stat, dof, p = chi_square(histogram(w, spec.domain), expected_fractions(spec.pdf, spec.domain))
    if p < spec.alpha:
        return (f"not the item's density: χ² = {stat:.1f} on {dof} degrees of freedom over {Z_CELLS} × {PHI_CELLS} "
                f"cells in (cos θ, φ), p = {p:.2g} < {spec.alpha:g}"), stat
    return None, stat


def judge(d: Derivation, name: str, function: Callable, cases: Sequence[Case], *, kind: str, strict: bool = False,
          seed: int = 0):
    """The result row of sampler ``function`` (called with a ``(N, 2)`` array u) on ``d``: its directions' χ²
    against the item's density; cases marked undefined must be refused (answers there counted apart for a
    subject unless ``strict``)."""
    spec = d.distribution
    start = time.perf_counter()
    failures, answered_undefined = [], []
    for case in cases:
        if case.undefined and call(function, **case.inputs).error is None:
            if kind == "subject" and not strict:
                answered_undefined.append(case.name)
            else:
                failures.append((case, "undefined here, but directions were returned"))
    why, stat = verdict(function, d, seed)
    if why:
        failures.insert(0, (Case(f"{spec.samples} uniform points u", {"u": f"({spec.samples}, 2) array"}), why))
    method = (f"{spec.samples} uniform points u: unit directions on the {spec.domain}, and Pearson's χ² of their "
              f"histogram over {Z_CELLS} × {PHI_CELLS} equal-solid-angle cells against the item's density "
              f"(p ≥ {spec.alpha:g}); the map from u is free, as in the notes; max_error is the χ²")
    return row(d, name, kind, list(cases) + ([failures[0][0]] if why else []), failures, answered_undefined, stat,
               spec.alpha, start, method, lambda case: describe(case.inputs, 300), lambda case: "the item's density")


def tilted(sampler: Callable) -> Callable:
    """A wrong sampler: the directions pulled towards the pole (w + 0.3 ẑ, normalised)."""

    def wrong(u, *args, **kwargs):
        w = np.asarray(sampler(u, *args, **kwargs), dtype=np.float64) + [0.0, 0.0, 0.3]
        return w / np.linalg.norm(w, axis=-1, keepdims=True)

    return wrong


def half_azimuths(sampler: Callable) -> Callable:
    """A wrong sampler: y ↦ |y|, every direction folded into φ ∈ [0, π)."""

    def wrong(u, *args, **kwargs):
        w = np.array(sampler(u, *args, **kwargs), dtype=np.float64)
        w[..., 1] = np.abs(w[..., 1])
        return w

    return wrong


def mutants(d: Derivation) -> dict[str, tuple[Callable, str]]:
    """The sampler items' own wrong samplers, judged as a subject is."""
    return {"tilted": (tilted(d.reference), "the directions pulled towards the pole"),
            "half-azimuths": (half_azimuths(d.reference), "every direction folded into φ ∈ [0, π)")}
