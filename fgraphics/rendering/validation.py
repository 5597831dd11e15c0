"""Statistical comparison of two renders: a per-pixel Welch z-test on their means, using both sides' variance
images, with a Šidák-corrected significance level (§4.2.1: the estimators are unbiased, so two renders of the
same scene differ only by noise).

Mitsuba's own render tests compare against a reference with the reference's variance alone, which is valid only
when both sides run the same estimator; here the two sides may use different estimators (MIS against emitter
sampling, the notes' recursive tracer against Mitsuba's ``path``), so each side contributes its own variance:
z = (μ_a − μ_b) / √(σ²_a + σ²_b).
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np
from scipy import special, stats

from .. import _validate as v

__all__ = ["Comparison", "welch_test", "tile_means", "SRGB_TO_XYZ", "xyz_from_rgb", "RESOLUTION"]

#: Relative resolution of a pixel value (float32 films round to ~6e-8; Mitsuba's moments to a little more).
RESOLUTION = 1e-6

#: Linear sRGB (Rec. 709, D65) → CIE XYZ, the matrix Mitsuba's ``srgb_to_xyz`` uses (its ``moment`` integrator
#: reports first and second moments in XYZ).
SRGB_TO_XYZ = np.array([[0.412453, 0.357580, 0.180423],
                        [0.212671, 0.715160, 0.072169],
                        [0.019334, 0.119193, 0.950227]])


def xyz_from_rgb(rgb) -> np.ndarray:
    """(..., 3) linear sRGB → CIE XYZ (a linear map, so it commutes with averaging).

    Notes: §4.2.2 (comparing renders in the colour space of Mitsuba's moments).

    Parameters
    ----------
    rgb : (..., 3) array
        Linear sRGB.

    Returns
    -------
    (..., 3) array
        CIE XYZ.

    Examples
    --------
    >>> xyz_from_rgb([1.0, 1.0, 1.0]).round(4).tolist()  # white: the D65 white point, Y = 1
    [0.9505, 1.0, 1.0888]
    """
    return v.vectors(rgb, "rgb", 3) @ SRGB_TO_XYZ.T


class Comparison(NamedTuple):
    """z-scores (H, W, C), the per-pixel p-values (two-sided, the smallest over channels), the Šidák-corrected
    level α_px, the fraction of pixels whose every channel passes, and whether that fraction reaches the bar."""

    z: np.ndarray
    p: np.ndarray
    alpha_pixel: float
    pass_fraction: float
    passed: bool

    def summary(self) -> str:
        return (f"{'PASS' if self.passed else 'FAIL'}: {100 * self.pass_fraction:.2f}% of pixels pass "
                f"(per-pixel α = {self.alpha_pixel:.2e}; max |z| = {np.max(np.abs(self.z)):.2f})")


def tile_means(mean, variance, k) -> tuple[np.ndarray, np.ndarray]:
    """The means of k × k tiles of an image (or k_y × k_x tiles) and the variance of each tile's mean:
    m̄ = (1/n) Σ mᵢ and σ̄² = (1/n²) Σ σᵢ² over its n pixels (the pixels' estimates are independent). A tile's mean
    averages n × spp samples, so its sample variance is trustworthy where a pixel's few samples are not (a rare
    bright path, a small light).

    Notes: §4.2.1 (the variance of a mean of independent estimates), §4.2.2 (validating the renderers).

    Parameters
    ----------
    mean, variance : (H, W, C) arrays
        A render's mean image and per-pixel variance of the mean; H and W multiples of the tile's sides.
    k : int or (int, int)
        The tile's side in pixels (or its height and width), ≥ 1; ``(H, W)`` is the whole image.

    Returns
    -------
    (mean, variance) : two (H/k_y, W/k_x, C) arrays
    """
    m, var = v.finite_array(mean, "mean"), v.as_array(variance, "variance")
    if m.ndim != 3 or var.shape != m.shape:
        raise ValueError(f"mean, variance: expected two (H, W, C) arrays of one shape, got {m.shape}, {var.shape}")
    ky, kx = (k, k) if np.ndim(k) == 0 else tuple(k)
    if any(isinstance(x, bool) or not isinstance(x, (int, np.integer)) or x < 1 for x in (ky, kx)) or (
            m.shape[0] % ky or m.shape[1] % kx):
        raise ValueError(f"k: expected tile sides ≥ 1 dividing the image's {m.shape[0]} × {m.shape[1]}, got {k!r}")
    H, W, C = m.shape
    return (m.reshape(H // ky, ky, W // kx, kx, C).mean(axis=(1, 3)),
            var.reshape(H // ky, ky, W // kx, kx, C).sum(axis=(1, 3)) / (ky * kx) ** 2)


def welch_test(mean_a, variance_a, mean_b, variance_b, *, alpha: float = 0.01,
               min_pass_fraction: float = 0.9975, n_a: int | None = None, n_b: int | None = None,
               same_estimator: bool = False) -> Comparison:
    """Per-pixel Welch test of H₀: E[a] = E[b], z = (a − b)/√(σ²_a + σ²_b), two-sided; the level is Šidák-
    corrected over the pixels, α_px = 1 − (1 − α)^(1/P), and the render passes when at least ``min_pass_fraction``
    of the pixels pass in every channel (Mitsuba's render-test criterion).

    With the samples per pixel ``n_a`` and ``n_b`` the p-value is Student's t with the Welch–Satterthwaite degrees
    of freedom ν = (σ²_a + σ²_b)² / (σ⁴_a/(n_a − 1) + σ⁴_b/(n_b − 1)) — at 16 spp the estimated variances are
    themselves noisy and the normal tail is far too thin (|z| = 4.65 has p = 3e-6 under the normal, 3e-4 under t
    with ν = 15); without them, the normal (ν = ∞).

    ``same_estimator=True`` (with the sample counts) says both sides run the same estimator, so b's per-sample
    variance n_b σ²_b also estimates a's: σ²_a is taken as max(σ²_a, n_b σ²_b / n_a). A path tracer's pixel values
    are skewed — rare bright paths — and a's few samples often underestimate their variance, which a
    high-spp b (a golden render) does not; this is how Mitsuba's own render tests judge against a reference.

    A side whose pixel has *zero* sample variance while the other's has some (with the sample counts given) has
    not shown that its variance is 0 — 16 ambient-occlusion samples that all see the sky, a recursive tracer's
    pixel whose few rays all hit the same wall — so that side's variance is taken from the other side's per-sample
    variance, σ²_a = n_b σ²_b / n_a (the render passed to ``fgraphics render --compare`` false-failed 16 of 20
    seeds for ``ao`` at 16², 20 of 20 for ``recursive`` without this).

    Notes: §4.2.1 (Monte Carlo estimates are approximately normal with the sample variance: the z-test on means),
    §4.2.2 (validating the renderers).
    σ has a floor of ``RESOLUTION`` · |μ| (float32 films), so noiseless pixels pass iff they agree to 1e-6 relative.

    Parameters
    ----------
    mean_a, variance_a : (H, W, C) arrays
        One render's mean image and per-pixel variance of the mean.
    mean_b, variance_b : (H, W, C) arrays
        The other's.
    alpha : float
        The family-wise level.
    min_pass_fraction : float
        The fraction of pixels that must pass.
    n_a, n_b : int or None
        Samples per pixel of each (for Student's t and the variance floors).
    same_estimator : bool
        Both sides run the same estimator (as above).

    Returns
    -------
    Comparison
        ``z`` and ``p`` per pixel (H, W, C), the per-pixel level ``alpha_pixel``, ``pass_fraction`` and ``passed``.
    """
    a, b = v.finite_array(mean_a, "mean_a"), v.finite_array(mean_b, "mean_b")
    va, vb = v.as_array(variance_a, "variance_a"), v.as_array(variance_b, "variance_b")
    if not (a.shape == b.shape == va.shape == vb.shape) or a.ndim != 3:
        raise ValueError(f"means and variances: expected four (H, W, C) arrays of one shape, got {a.shape}, "
                         f"{va.shape}, {b.shape}, {vb.shape}")
    if np.any(np.isnan(va)) or np.any(np.isnan(vb)) or np.any(va < 0) or np.any(vb < 0):
        raise ValueError("variances: expected values ≥ 0 (inf allowed: that pixel cannot fail)")
    if not (0 < alpha < 1) or not (0 < min_pass_fraction <= 1):
        raise ValueError(f"alpha, min_pass_fraction: expected values in (0, 1), got {alpha}, {min_pass_fraction}")
    if same_estimator:
        if n_a is None or n_b is None:
            raise ValueError("same_estimator: needs the sample counts n_a and n_b")
        va = np.maximum(va, vb * n_b / n_a)
    if n_a is not None and n_b is not None:  # a zero sample variance is not a zero variance: borrow the other's
        va, vb = np.where((va == 0) & (vb > 0), vb * n_b / n_a, va), np.where((vb == 0) & (va > 0), va * n_a / n_b, vb)
    # float32 films (Mitsuba's) resolve a pixel to ~1e-7 relative: σ gets a floor of 1e-6 |μ|, so noiseless pixels
    # (the sky, a zero-variance estimator) pass when they agree to that resolution and fail otherwise
    sigma = np.maximum(np.sqrt(va + vb), RESOLUTION * np.maximum(np.abs(a), np.abs(b)) + 1e-12)
    z = (a - b) / sigma
    if (n_a is None) != (n_b is None):
        raise ValueError("n_a, n_b: give both sample counts (Student's t) or neither (the normal)")
    if n_a is None:
        p = special.erfc(np.abs(z) / np.sqrt(2)).min(axis=-1)
    else:
        if min(n_a, n_b) < 2:
            raise ValueError(f"n_a, n_b: expected at least 2 samples per pixel, got {n_a}, {n_b}")
        with np.errstate(divide="ignore", invalid="ignore"):
            nu = (va + vb) ** 2 / (va**2 / (n_a - 1) + vb**2 / (n_b - 1))
        nu = np.where(np.isfinite(nu) & (nu > 0), np.maximum(nu, min(n_a, n_b) - 1), np.inf)  # noiseless: normal
        p = (2 * stats.t.sf(np.abs(z), nu)).min(axis=-1)
    pixels = p.size
    alpha_pixel = float(-np.expm1(np.log1p(-alpha) / pixels))
    fraction = float(np.mean(p >= alpha_pixel))
    return Comparison(z, p, alpha_pixel, fraction, fraction >= min_pass_fraction)
