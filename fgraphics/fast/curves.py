"""drjit fast paths of :mod:`fgraphics.curves` (same signatures, float64 kernels, same errors).

Inputs are validated by the reference's own checks; the kernels compute the same closed forms as the reference
(T̂ = γ'/s', B̂ = γ' × γ''/‖γ' × γ''‖, N̂ = B̂ × T̂, κ = ‖γ' × γ''‖/s'³, τ = B̂·γ'''/‖γ' × γ''‖), and the
degenerate points (zero speed, zero curvature) are reported by the reference's checks on the kernels' norms.
Agreement with the reference: float64 rounding only (the kernels may fuse multiply-adds), see the registry.
"""

from __future__ import annotations

import importlib

import numpy as np

from .. import curves as reference
from . import Batch, backend, falls_back_to

__all__ = ["speed", "unit_tangent", "curvature", "torsion", "frenet_frame"]


def _kernel(d1: np.ndarray, d2: np.ndarray | None = None, d3: np.ndarray | None = None) -> dict[str, np.ndarray]:
    """Evaluate the closed forms for the given derivative arrays; returns numpy arrays shaped like the batch.

    Each derivative is scaled to size 1 first (the reference's :func:`~fgraphics.curves.scaled`, set-up only) and
    the results given their units after (s′ → a s′, κ → (b/a²)κ, τ → (c/(ab))τ), so that 1e±250 curves, whose
    ‖γ′ × γ″‖² is 1e±1000, do not overflow or underflow the float64 kernels."""
    (d1, a), (d2, b), (d3, c) = (reference.scaled(d) if d is not None else (None, None) for d in (d1, d2, d3))
    out = _unscaled_kernel(d1, d2, d3)
    if d2 is not None:
        with np.errstate(over="ignore", under="ignore", invalid="ignore", divide="ignore"):
            # ‖γ''⊥‖ = ‖γ' × γ''‖/s′ in γ″'s units (b), NaN at zero speed: the reference's zero-curvature test
            out["perp_norm"] = out.pop("c_norm") / out["speed"] * b
            out["second_norm"] = out["second_norm"] * b
            out["kappa"] = out["kappa"] * (b / a) / a
            if d3 is not None:
                out["tau"] = out["tau"] * (c / a) / b
    out["speed"] = out["speed"] * a
    return out


def _unscaled_kernel(d1, d2, d3) -> dict[str, np.ndarray]:
    import drjit as dr

    given = [d for d in (d1, d2, d3) if d is not None]
    batch = Batch("float64", *given)
    Vector = importlib.import_module(f"drjit.{backend().name}").Array3f64
    g1, g2, g3 = (Vector(*batch.columns(d, "gamma", 3)) if d is not None else None for d in (d1, d2, d3))
    s = dr.norm(g1)
    out = {"speed": s, "T": g1 / s}
    if g2 is not None:
        c = dr.cross(g1, g2)
        cn = dr.norm(c)
        B = c / cn
        out.update(second_norm=dr.norm(g2), c_norm=cn, B=B, N=dr.cross(B, out["T"]), kappa=cn / (s * s * s))
        if g3 is not None:
            out["tau"] = dr.dot(B, g3) / cn
    names = list(out)
    groups = [[x.x, x.y, x.z] if isinstance(x, Vector) else x for x in out.values()]
    return dict(zip(names, batch.results(groups)))


def _checked(k: dict, t, undefined: str, *, turning: bool) -> dict:
    reference.check_moving(k["speed"], t, undefined)
    if turning:
        with np.errstate(invalid="ignore", divide="ignore"):
            perp_norm = reference.check_turning(k["perp_norm"], k["second_norm"], t, undefined)
        for name in ("N", "B"):
            k[name] = np.where(np.isnan(perp_norm)[..., None], np.nan, k[name])
        if "tau" in k:
            k["tau"] = np.where(np.isnan(perp_norm), np.nan, k["tau"])
    return k


@falls_back_to(reference.speed)
def speed(gamma_prime, *, t=None):
    """Fast :func:`fgraphics.curves.speed` (Notes: Definition 1.1.2)."""
    (d1,) = reference.derivatives(t, ("gamma_prime", gamma_prime), dim=3)
    return _kernel(d1)["speed"]


@falls_back_to(reference.unit_tangent)
def unit_tangent(gamma_prime, *, t=None, undefined="raise"):
    """Fast :func:`fgraphics.curves.unit_tangent` (Notes: Definition 1.1.3)."""
    reference.check_undefined(undefined)
    (d1,) = reference.derivatives(t, ("gamma_prime", gamma_prime), dim=3)
    return _checked(_kernel(d1), t, undefined, turning=False)["T"]


@falls_back_to(reference.curvature)
def curvature(gamma_prime, gamma_second, *, t=None, undefined="raise"):
    """Fast :func:`fgraphics.curves.curvature` for space curves (Notes: §1.1.3)."""
    reference.check_undefined(undefined)
    d1, d2 = reference.derivatives(t, ("gamma_prime", gamma_prime), ("gamma_second", gamma_second), dim=3)
    k = _checked(_kernel(d1, d2), t, undefined, turning=False)
    return reference.check_finite(k["kappa"], "the curvature", t, undefined)


@falls_back_to(reference.torsion)
def torsion(gamma_prime, gamma_second, gamma_third, *, t=None, undefined="raise"):
    """Fast :func:`fgraphics.curves.torsion` (Notes: Definition 1.1.8)."""
    return _frenet_frame(gamma_prime, gamma_second, gamma_third, t, undefined).tau


@falls_back_to(reference.frenet_frame)
def frenet_frame(gamma_prime, gamma_second, gamma_third, *, t=None, undefined="raise"):
    """Fast :func:`fgraphics.curves.frenet_frame` (Notes: Definitions 1.1.3–1.1.8, §1.1.3)."""
    return _frenet_frame(gamma_prime, gamma_second, gamma_third, t, undefined)


def _frenet_frame(gamma_prime, gamma_second, gamma_third, t, undefined):
    reference.check_undefined(undefined)
    d1, d2, d3 = reference.derivatives(
        t, ("gamma_prime", gamma_prime), ("gamma_second", gamma_second), ("gamma_third", gamma_third), dim=3
    )
    k = _checked(_kernel(d1, d2, d3), t, undefined, turning=True)
    kappa = reference.check_finite(k["kappa"], "the curvature", t, undefined)
    tau = reference.check_finite(k["tau"], "the torsion", t, undefined)
    return reference.FrenetFrame(k["T"], k["N"], k["B"], kappa, tau, k["speed"])
