"""Closed-form closest points on the curves of the Def 2.1.2 cases (the oracle of
:func:`fgraphics.parametric.closest_parameter`): the circle by the point's polar angle, the parabola (t, t²) by
the real roots of the cubic 4t³ + (2 − 4y)t − 2x = 0 (numpy's companion-matrix roots), each against the domain's
end points."""

from __future__ import annotations

import numpy as np


def closest_circle(x, radius: float, domain):
    """t* on γ(t) = R(cos t, sin t), t ∈ [a, b]: the polar angle of x when the domain holds it, else an end."""
    a, b = domain
    angle = np.arctan2(x[1], x[0])
    candidates = [np.clip(a + np.mod(angle - a, 2 * np.pi), a, b), a, b]
    points = [radius * np.array([np.cos(t), np.sin(t)]) for t in candidates]
    k = int(np.argmin([np.linalg.norm(p - x) for p in points]))
    return candidates[k], float(np.linalg.norm(points[k] - x))


def closest_parabola(x, domain):
    """t* on γ(t) = (t, t²), t ∈ [a, b]: the stationary points solve 4t³ + (2 − 4y)t − 2x = 0."""
    a, b = domain
    roots = np.roots([4.0, 0.0, 2.0 - 4.0 * x[1], -2.0 * x[0]])
    real = roots[np.abs(roots.imag) < 1e-9].real
    candidates = np.r_[real[(real >= a) & (real <= b)], a, b]
    distance = np.hypot(candidates - x[0], candidates**2 - x[1])
    k = int(np.argmin(distance))
    return candidates[k], float(distance[k])


def closest(case):
    """(t*, distance) per point of a registry case, by the closed forms above."""
    i = case.inputs
    X = np.atleast_2d(np.asarray(i["points"], dtype=np.float64))
    if case.data["curve"] == "circle":
        rows = [closest_circle(x, 2.0, i["domain"]) for x in X]
    else:
        rows = [closest_parabola(x, i["domain"]) for x in X]
    t, d = (np.array(c) for c in zip(*rows))
    lead = np.shape(i["points"])[:-1]
    return t.reshape(lead), d.reshape(lead)
