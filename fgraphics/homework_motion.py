"""Answers for the rigid-motion commands of the command line: ``dualquat``, ``screw``, ``slerp``, ``sclerp``,
``qlb`` and ``dlb`` (§3.4–§3.5).

Dual quaternions are written σ = p + εq with ``eps`` (or ε) for the dual unit, e.g. ``"1 + eps (0.5 i)"`` (the
translation (1, 0, 0)); quaternions as ``q0 + q1 i + q2 j + q3 k``; matrices row by row, ``"0,-1,0,1; 1,0,0,0;
0,0,1,2"``. The algebra of ``dualquat`` is exact (sympy) and checked against the float64 reference of
:mod:`fgraphics.dualquat`; the blends are the float64 reference of :mod:`fgraphics.blending`. Answers have the
shape of :mod:`fgraphics.homework` (``name → {"exact", "value"}``).
"""

from __future__ import annotations

import numpy as np

from . import expressions
from .homework import _entry, _floats, _numeric
from .quaternion import quaternion_from_axis_angle

__all__ = ["dualquat_answer", "screw_answer", "slerp_answer", "sclerp_answer", "qlb_answer", "dlb_answer",
           "DUALQUAT_OPERATIONS"]

DUALQUAT_OPERATIONS = ("mul", "conj", "norm", "inv", "matrix", "apply", "screw", "from-rt", "from-matrix")


def _sympy_dualquat(text: str):
    from sympy.algebras.quaternion import Quaternion

    c = expressions.parse_dual_quaternion(text)
    return Quaternion(*c[:4]), Quaternion(*c[4:])


def _coefficients(p, q) -> list:
    return [p.a, p.b, p.c, p.d, q.a, q.b, q.c, q.d]


def _floats_of(exact) -> np.ndarray:
    import sympy as sp

    return np.array([float(sp.N(x, 20)) for x in exact], dtype=np.float64)


def _agree(exact, value) -> dict:
    """The exact answer (a scalar or a list) as an entry, after checking that the float64 reference ``value``
    gives the same numbers; the entry's float value is the reference's."""
    out = _entry(exact)
    got = np.asarray(value, dtype=np.float64).reshape(-1)
    expected = np.asarray(out["value"], dtype=np.float64).reshape(-1)
    if expected.shape != got.shape or not np.allclose(expected, got, rtol=1e-12, atol=1e-12):
        raise ValueError(f"internal disagreement between sympy ({out['value']}) and fgraphics ({got.tolist()})")
    out["value"] = got.tolist() if isinstance(exact, (list, tuple)) else float(got[0])
    return out


def _unit_exact(p, q):
    """Refuse a σ that is not a unit dual quaternion (Definition 3.4.7): |p|² − 1 = 0 and p·q = 0, exactly, or
    within the reference's :data:`fgraphics.dualquat.UNIT_ATOL` when the input was written with rounded decimals."""
    import sympy as sp

    from .dualquat import UNIT_ATOL

    real = sp.simplify(p.a**2 + p.b**2 + p.c**2 + p.d**2 - 1)
    dual = sp.simplify(p.a * q.a + p.b * q.b + p.c * q.c + p.d * q.d)
    if max(abs(float(real)), abs(float(dual))) > UNIT_ATOL:
        raise ValueError(f"not a unit dual quaternion: |p|² − 1 = {real}, p·q = {dual} (both must be 0)")


def _rotation_translation_exact(p, q):
    """R(p) and t = 2 q p* of a unit σ = p + εq (Theorem 3.4.1)."""
    import sympy as sp

    t = 2 * q * p.conjugate()
    return sp.simplify(p.to_rotation_matrix()), sp.Matrix([t.b, t.c, t.d]).applyfunc(sp.simplify)


def _screw_exact(p, t, float_screw) -> dict:
    """(l̂, m, θ, d) exactly from the rotation p (exact unit quaternion) and translation t (exact 3-vector), with
    the conventions of :func:`fgraphics.dualquat.screw_from_transform`: the representative of ±p that the
    reference takes (q0 ≥ 0), l̂ = **p**/|**p**|, θ = 2 atan2(|**p**|, p0), m = ½(t × l̂ − l̂ × (l̂ × t) cot(θ/2)),
    d = t·l̂; θ = 0 is the pure translation l̂ = t/|t|, m = 0, d = |t|. Checked against ``float_screw``."""
    import sympy as sp

    l_float, m_float, theta_float, d_float = float_screw
    p = [sp.nsimplify(x) if isinstance(x, sp.Float) else x for x in p]
    w = sp.Matrix(p[1:])
    t = sp.Matrix(t)
    s = sp.sqrt(sp.simplify(w.dot(w)))
    if sp.simplify(s) == 0:
        length = sp.sqrt(sp.simplify(t.dot(t)))
        l_hat, m, theta, d = t / length, sp.zeros(3, 1), sp.Integer(0), length
    else:
        if float(sp.N(w.dot(sp.Matrix(l_float)))) < 0:  # the reference's representative (q0 ≥ 0; at θ = π, its sign)
            p, w = [-x for x in p], -w
        l_hat = w / s
        theta = 2 * sp.atan2(s, p[0])
        m = (t.cross(l_hat) - l_hat.cross(l_hat.cross(t)) * p[0] / s) / 2
        d = t.dot(l_hat)
    return {"l_hat": _agree(list(l_hat), l_float), "m": _agree(list(m), m_float), "theta": _agree(theta, theta_float),
            "d": _agree(d, d_float)}


def dualquat_answer(operation: str, sigma: str | None = None, *, other: str | None = None,
                    point: str | None = None, rotation: str | None = None, translation: str | None = None,
                    matrix: str | None = None) -> dict[str, dict]:
    """One dual quaternion operation, exactly and in float64.

    ``mul`` σ₁σ₂ = p₁p₂ + ε(p₁q₂ + q₁p₂); ``conj`` the three conjugates σ* = p* + εq*, σ• = p − εq, σ° = p* − εq*;
    ``norm`` ‖σ‖ = |p| + ε (p·q)/|p|; ``inv`` σ⁻¹ = p⁻¹ − ε p⁻¹ q p⁻¹; ``matrix`` the 4×4 matrix of a unit σ;
    ``apply`` the moved point R x + t; ``screw`` (l̂, m, θ, d); ``from-rt`` σ = r + (ε/2) t r; ``from-matrix`` σ of
    a rigid 4×4 matrix (real part q0 ≥ 0).

    Notes: Definitions 3.4.2–3.4.7, Theorems 3.4.1–3.4.3.
    """
    import sympy as sp
    from sympy.algebras.quaternion import Quaternion

    from . import dualquat as dq

    if operation not in DUALQUAT_OPERATIONS:
        raise ValueError(f"operation: expected one of {', '.join(DUALQUAT_OPERATIONS)}, got {operation!r}")
    if operation == "from-rt":
        if rotation is None:
            raise ValueError("from-rt needs --rotation Q (a unit quaternion) and --translation X,Y,Z")
        r = Quaternion(*expressions.parse_quaternion(rotation))
        if sp.simplify(r.a**2 + r.b**2 + r.c**2 + r.d**2 - 1) != 0:
            raise ValueError("--rotation: not a unit quaternion")
        t = expressions.parse_numbers(translation or "0,0,0", length=3)
        s = Quaternion(0, *t) * r / 2
        value = dq.dualquat_from_rotation_translation(_floats_of([r.a, r.b, r.c, r.d]), _floats_of(t))
        return {"sigma": _agree(_coefficients(r, s), value)}
    if operation == "from-matrix":
        if matrix is None:
            raise ValueError("from-matrix needs --matrix (rows separated by ';')")
        rows = expressions.parse_matrix(matrix)
        sigma_value = dq.dualquat_from_matrix(np.array([[float(x) for x in row] for row in rows]))
        return {"sigma": _numeric(sigma_value)}
    if sigma is None:
        raise ValueError(f"{operation} needs a dual quaternion, e.g. \"1 + eps (0.5 i)\"")
    p, q = _sympy_dualquat(sigma)
    numeric = _floats_of(_coefficients(p, q))
    if operation == "mul":
        if other is None:
            raise ValueError("mul needs a second dual quaternion (--with)")
        p2, q2 = _sympy_dualquat(other)
        exact = _coefficients(p * p2, p * q2 + q * p2)
        return {"result": _agree(exact, dq.multiply(numeric, _floats_of(_coefficients(p2, q2))))}
    if operation == "conj":
        pc, qc = p.conjugate(), q.conjugate()
        return {"quaternion_conjugate": _agree(_coefficients(pc, qc), dq.quaternion_conjugate(numeric)),
                "dual_conjugate": _agree(_coefficients(p, -q), dq.dual_conjugate(numeric)),
                "composite_conjugate": _agree(_coefficients(pc, -qc), dq.composite_conjugate(numeric))}
    if operation == "norm":
        modulus = sp.sqrt(p.a**2 + p.b**2 + p.c**2 + p.d**2)
        if modulus == 0:
            raise ValueError("the real part is zero: the dual norm is undefined")
        exact = [modulus, (p.a * q.a + p.b * q.b + p.c * q.c + p.d * q.d) / modulus]
        return {"result": _agree(exact, dq.norm(numeric))}
    if operation == "inv":
        if p.norm() == 0:
            raise ValueError("the real part is zero: σ has no inverse")
        p_inverse = p.inverse()
        return {"result": _agree(_coefficients(p_inverse, -p_inverse * q * p_inverse), dq.inverse(numeric))}
    _unit_exact(p, q)
    R, t = _rotation_translation_exact(p, q)
    if operation == "matrix":
        T = R.row_join(t).col_join(sp.Matrix([[0, 0, 0, 1]]))
        return {"matrix": _agree(list(T), dq.matrix_from_dualquat(numeric))}
    if operation == "apply":
        if point is None:
            raise ValueError("apply needs a point (--point x,y,z)")
        x = sp.Matrix(expressions.parse_numbers(point, length=3))
        return {"point": _agree(list(R * x + t), dq.transform(numeric, _floats_of(list(x))))}
    return _screw_exact(_coefficients(p, q)[:4], list(t), dq.screw_from_dualquat(numeric))


def _motion_entries(p, q, sigma_value, point: str | None) -> dict:
    """σ, its screw, its matrix (and the moved point) of an exact unit σ = p + εq, checked against the reference
    at ``sigma_value``."""
    import sympy as sp

    from . import dualquat as dq

    screw = dq.screw_from_dualquat(sigma_value)  # first: the identity has no screw (ValueError)
    R, t = _rotation_translation_exact(p, q)
    out = {"sigma": _agree(_coefficients(p, q), sigma_value)}
    out.update(_screw_exact(_coefficients(p, q)[:4], list(t), screw))
    T = R.row_join(t).col_join(sp.Matrix([[0, 0, 0, 1]]))
    out["matrix"] = _agree(list(T), dq.matrix_from_dualquat(sigma_value))
    if point is not None:
        x = sp.Matrix(expressions.parse_numbers(point, length=3))
        out["point"] = _agree(list(R * x + t), dq.transform(sigma_value, _floats_of(list(x))))
    return out


def screw_answer(axis: str | None = None, angle: str | None = None, translation: str = "0,0,0", *,
                 matrix: str | None = None, dualquat: str | None = None, point: str | None = None) -> dict[str, dict]:
    """A rigid motion — "rotate by θ about the unit axis through 0, then translate by t", a 4×4 matrix, or a unit
    dual quaternion — as its unit dual quaternion σ = r + (ε/2) t r, its screw (l̂, m, θ, d): axis direction,
    moment, angle, slide, and its matrix; with ``point``, where the motion takes it. Exact for an axis and angle or
    a dual quaternion (a matrix gives floats).

    Notes: Theorems 3.4.1–3.4.3 (with the statement's sign of m, E3.4-2). θ = 0 is a pure translation: l̂ = t/|t|,
    m = 0, d = |t| (the documented limit of :func:`fgraphics.dualquat.screw_from_transform`); the identity has no
    screw axis (``ValueError``).
    """
    import sympy as sp
    from sympy.algebras.quaternion import Quaternion

    from . import dualquat as dq

    given = [name for name, x in (("--axis/--angle", axis if angle is not None else None), ("--matrix", matrix),
                                  ("--dualquat", dualquat)) if x is not None]
    if len(given) != 1:
        raise ValueError("give the motion one way: --axis with --angle (and --translation), --matrix, or --dualquat")
    if matrix is not None:
        rows = expressions.parse_matrix(matrix)
        sigma = dq.dualquat_from_matrix(np.array([[float(x) for x in row] for row in rows]))
        l_hat, m, th, d = dq.screw_from_dualquat(sigma)
        out = {"sigma": _numeric(sigma), "l_hat": _numeric(l_hat), "m": _numeric(m), "theta": _numeric(th),
               "d": _numeric(d), "matrix": _numeric(dq.matrix_from_dualquat(sigma))}
        if point is not None:
            out["point"] = _numeric(dq.transform(sigma, _floats(point, 3)))
        return out
    if dualquat is not None:
        p, q = _sympy_dualquat(dualquat)
        _unit_exact(p, q)
        return _motion_entries(p, q, _floats_of(_coefficients(p, q)), point)
    u = sp.Matrix(expressions.parse_numbers(axis, length=3))
    length = sp.sqrt(sp.simplify(u.dot(u)))
    if length == 0:
        raise ValueError("--axis: the zero vector has no direction")
    theta = expressions.parse_angle(angle)
    t = expressions.parse_numbers(translation, length=3)
    r = Quaternion(sp.cos(theta / 2), *(sp.sin(theta / 2) * u / length))
    q = Quaternion(0, *t) * r / 2
    sigma = dq.dualquat_from_rotation_translation(
        quaternion_from_axis_angle(_floats_of(list(u)), float(theta)), _floats_of(t))
    return _motion_entries(r, q, sigma, point)


def _quaternions(texts) -> np.ndarray:
    return np.array([[float(x) for x in expressions.parse_quaternion(t)] for t in texts], dtype=np.float64)


def _dualquats(texts) -> np.ndarray:
    return np.array([[float(x) for x in expressions.parse_dual_quaternion(t)] for t in texts], dtype=np.float64)


def _tau(text: str) -> float:
    return float(expressions.parse(text))


def _blend_weights(n_keys: int, tau: str | None, weights: str | None, pivot: str):
    """The weights and the pivot: (1 − τ, τ) pivoting on the first key (the two-key shortest-path rule) with
    ``tau``, or the listed weights (one per key) with the given pivot."""
    if (tau is None) == (weights is None):
        raise ValueError("give either --tau (two keys) or --weights (one per key)")
    if tau is None:
        return _floats(weights, n_keys), _pivot(pivot)
    if n_keys != 2:
        raise ValueError(f"--tau blends two keys; got {n_keys} (use --weights)")
    t = _tau(tau)
    return np.array([1 - t, t]), 0


def slerp_answer(q1: str, q2: str, tau: str, *, shortest: bool = True) -> dict[str, dict]:
    """Slerp(τ; r₁, r₂) = r₁ (r₁* r₂)^τ of unit quaternions, on the shorter arc unless ``shortest=False``.

    Notes: §3.5.2.
    """
    from . import blending

    a, b = _quaternions([q1, q2])
    return {"result": _numeric(blending.slerp(a, b, _tau(tau), shortest=shortest))}


def sclerp_answer(sigma1: str, sigma2: str, tau: str, *, shortest: bool = True) -> dict[str, dict]:
    """ScLERP(τ; σ₁, σ₂) = σ₁ (σ₁* σ₂)^τ of unit dual quaternions, with its matrix.

    Notes: §3.5.3.
    """
    from . import blending, dualquat

    a, b = _dualquats([sigma1, sigma2])
    sigma = blending.sclerp(a, b, _tau(tau), shortest=shortest)
    return {"result": _numeric(sigma), "matrix": _numeric(dualquat.matrix_from_dualquat(sigma))}


def _pivot(text: str):
    if text == "heaviest":
        return text
    if not text.isdigit():
        raise ValueError(f"--pivot: expected 'heaviest' or a key index (1 for the first key), got {text!r}")
    return int(text) - 1


def qlb_answer(rotations: list[str], *, tau: str | None = None, weights: str | None = None,
               pivot: str = "heaviest") -> dict[str, dict]:
    """QLB(w; r₁, …, rₙ) = Σ wᵢrᵢ / ‖Σ wᵢrᵢ‖, the keys aligned to the pivot's hemisphere; two keys with τ blend
    with w = (1 − τ, τ), aligned to the first key.

    Notes: §3.5.2 (QLB, with the normalisation the notes omit: docs/errata.md).
    """
    from . import blending

    R = _quaternions(rotations)
    w, key = _blend_weights(len(R), tau, weights, pivot)
    return {"result": _numeric(blending.qlb(w, R, pivot=key))}


def dlb_answer(sigmas: list[str], *, tau: str | None = None, weights: str | None = None,
               pivot: str = "heaviest") -> dict[str, dict]:
    """DLB(w; σ₁, …, σₙ) = Σ wᵢσᵢ / ‖Σ wᵢσᵢ‖ (dual-number norm), keys aligned to the pivot's hemisphere (two keys
    with τ: w = (1 − τ, τ), aligned to the first key, = DLB(τ; σ₁, σ₂)), with its matrix.

    Notes: §3.5.3 (DLB; the dual-number norm the notes write as |·|: docs/errata.md).
    """
    from . import blending, dualquat

    S = _dualquats(sigmas)
    w, key = _blend_weights(len(S), tau, weights, pivot)
    sigma = blending.dlb_n(w, S, pivot=key)
    return {"result": _numeric(sigma), "matrix": _numeric(dualquat.matrix_from_dualquat(sigma))}
