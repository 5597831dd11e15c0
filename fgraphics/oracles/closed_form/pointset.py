"""Point set surfaces (§2.1.4) for the checks: the closed form on the unit sphere (the nearest point is r/‖r‖), and
the notes' projection procedure written again from the notes (brute-force neighbours, an SVD plane, a QR fit), one
step and iterated to its fixed point."""

from __future__ import annotations

import numpy as np


def mls_sphere(case):
    """The analytic projection onto the unit sphere the points were sampled from: r/‖r‖."""
    r = np.asarray(case.inputs["r"], dtype=np.float64)
    return r / np.linalg.norm(r, axis=-1, keepdims=True)


#: the neighbourhood of a step: points within 3h (their weight θ = e^{-9} ≈ 1.2e-4 there); fgraphics.pointset states
#: the same convention, so the two fits use the same points
NEIGHBOURHOOD = 3.0


def notes_step(P: np.ndarray, r: np.ndarray, h: float) -> np.ndarray:
    """One step of the notes' projection procedure from r, written for the check: the neighbours by brute force;
    the reference plane through the weighted centroid c with n̂ the last right singular vector of the weighted,
    centred neighbours √θᵢ (pᵢ − c) (the least-squares plane); a = r − ((r − c)·n̂) n̂; the total-degree-2
    polynomial g(x, y) = Σ cₖ x^i y^j fitted to zᵢ = n̂·(pᵢ − a) in the plane's frame (the other two singular
    vectors) with weights θ(‖pᵢ − a‖), by a QR factorisation; r' = a + g(0, 0) n̂."""
    d2 = np.sum((P - r) ** 2, axis=1)
    near = d2 <= (NEIGHBOURHOOD * h) ** 2
    q, w = P[near], np.exp(-d2[near] / h**2)
    c = w @ q / w.sum()
    _, _, Vt = np.linalg.svd(np.sqrt(w)[:, None] * (q - c), full_matrices=False)
    e1, e2, n = Vt
    a = r - ((r - c) @ n) * n
    d = q - a
    x, y, z = d @ e1, d @ e2, d @ n
    root = np.sqrt(np.exp(-np.sum(d * d, axis=1) / h**2))
    A = np.stack([np.ones_like(x), x, y, x * x, x * y, y * y], axis=1) * root[:, None]
    Q, R = np.linalg.qr(A)
    coefficients = np.linalg.solve(R, Q.T @ (z * root))
    return a + coefficients[0] * n


def mls_step(case) -> np.ndarray:
    """:func:`notes_step` from each of the case's query points."""
    P, r = (np.asarray(case.inputs[k], dtype=np.float64) for k in ("points", "r"))
    return np.stack([notes_step(P, x, case.inputs["h"]) for x in r.reshape(-1, 3)]).reshape(r.shape)


def mls_fixed_point(case) -> np.ndarray:
    """:func:`notes_step` repeated from each query point until it moves less than 1e-13 h: the projection F(r)."""
    P, r = (np.asarray(case.inputs[k], dtype=np.float64) for k in ("points", "r"))
    h = case.inputs["h"]
    out = []
    for x in r.reshape(-1, 3):
        for _ in range(200):
            y = notes_step(P, x, h)
            moved, x = np.linalg.norm(y - x), y
            if moved < 1e-13 * h:
                break
        out.append(x)
    return np.stack(out).reshape(r.shape)
