"""§3.4 through the 8 × 8 matrix of left multiplication: the series of Def 3.4.10 as scipy's matrix exponential,
the principal logarithm (scipy), and the conjugate, norm and inverse in numpy ("matrix-form" oracles).

Left multiplication by σ = p + εq is the 8 × 8 block matrix Λ(σ) = [[Λ(p), 0], [Λ(q), Λ(p)]] on (real, dual)
coordinates, so e^σ = expm(Λ(σ)) e₀ and ln σ = logm(Λ(σ)) e₀.
"""

from __future__ import annotations

import numpy as np

from .quaternion import left_matrix


def _block(sigma: np.ndarray) -> np.ndarray:
    P, Q = left_matrix(sigma[:4]), left_matrix(sigma[4:])
    return np.block([[P, np.zeros((4, 4))], [Q, P]])


def _apply(case, function):
    sigma = np.asarray(case.inputs["sigma"], dtype=np.float64)
    out = np.array([np.real(function(_block(s)))[:, 0] for s in sigma.reshape(-1, 8)])
    return out.reshape(sigma.shape)


def exp(case):
    from scipy.linalg import expm

    return _apply(case, expm)


def log(case):
    from scipy.linalg import logm

    return _apply(case, logm)


_EPS_FLIP = np.diag([1.0, 1, 1, 1, -1, -1, -1, -1])


def dual_conjugate(case):
    """σ• from ε ↦ −ε: the similarity Λ(σ•) = D Λ(σ) D with D = diag(1, 1, 1, 1, −1, −1, −1, −1)."""
    sigma = np.asarray(case.inputs["sigma"], dtype=np.float64)
    out = np.array([(_EPS_FLIP @ _block(s) @ _EPS_FLIP)[:, 0] for s in sigma.reshape(-1, 8)])
    return out.reshape(sigma.shape)


def _star(s):
    return s * np.array([1.0, -1, -1, -1, 1, -1, -1, -1])


def norm(case):
    """√(σσ*) with σσ* = Λ(σ) σ* = a + εb (a dual number), √(a + εb) = √a + ε b/(2√a)."""
    sigma = np.asarray(case.inputs["sigma"], dtype=np.float64)
    rows = []
    for s in sigma.reshape(-1, 8):
        prod = _block(s) @ _star(s)
        if prod[0] == 0:
            raise ZeroDivisionError("zero real part")
        rows.append([np.sqrt(prod[0]), prod[4] / (2 * np.sqrt(prod[0]))])
    return np.array(rows).reshape(sigma.shape[:-1] + (2,))


def inverse(case):
    """σ⁻¹ = Λ(σ)⁻¹ e₀ (the element that σ multiplies to 1)."""
    sigma = np.asarray(case.inputs["sigma"], dtype=np.float64)
    e0 = np.eye(8)[0]
    out = np.array([np.linalg.solve(_block(s), e0) for s in sigma.reshape(-1, 8)])
    return out.reshape(sigma.shape)


def exp_by_series(case):
    """Σ σᵏ/k! with the powers taken as Λ(σ)ᵏ e₀ (numpy matrix products), 80 terms."""
    sigma = np.asarray(case.inputs["sigma"], dtype=np.float64)
    out = []
    for s in sigma.reshape(-1, 8):
        L = _block(s)
        term = np.eye(8)[0]
        total = term.copy()
        for k in range(1, 80):
            term = L @ term / k
            total = total + term
        out.append(total)
    return np.array(out).reshape(sigma.shape)
