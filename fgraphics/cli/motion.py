"""``fgraphics dualquat | screw | slerp | sclerp | qlb | dlb``: rigid motions of §3.4–§3.5.

Dual quaternions are written σ = p + εq with ``eps`` (or ε) for the dual unit, e.g. ``"1 + eps (0.5 i)"`` (the
translation (1, 0, 0)), or as eight numbers; a rigid 4×4 (or 3×4, or a 3×3 rotation) matrix row by row, ``"0,-1,0,1; 1,0,0,0;
0,0,1,2"``, is taken wherever a motion is; quaternions as ``q0 + q1 i + q2 j + q3 k`` and 3×3 rotation matrices
wherever a rotation is (:mod:`fgraphics.cli.rotations`). The algebra of ``dualquat`` and ``screw`` is exact
(sympy) and checked against the float64 reference of :mod:`fgraphics.dualquat`; the blends are the float64
reference of :mod:`fgraphics.blending`.
"""

from __future__ import annotations

import argparse

import numpy as np

from ..quaternion import quaternion_from_axis_angle
from . import answers, expressions, rotations
from .quaternions import agree, float64_mode, float64_only

__all__ = ["add_parser", "dualquat_answer", "screw_answer", "slerp_answer", "sclerp_answer", "qlb_answer",
           "dlb_answer", "DUALQUAT_OPERATIONS"]

DUALQUAT_OPERATIONS = ("mul", "conj", "norm", "inv", "matrix", "apply", "screw", "from-rt", "from-matrix")


def _split(c):
    from sympy.algebras.quaternion import Quaternion

    return Quaternion(*c[:4]), Quaternion(*c[4:])


def _coefficients(p, q) -> list:
    return [p.a, p.b, p.c, p.d, q.a, q.b, q.c, q.d]


def _floats(exact, what: str = "σ") -> np.ndarray:
    return np.array([answers.to_float(x, what) for x in exact], dtype=np.float64)


def _rotation_translation_exact(p, q):
    """R(p) and t = 2 q p* of a unit σ = p + εq (Theorem 3.4.1), simplified unless only float64 is wanted."""
    import sympy as sp

    t = 2 * q * p.conjugate()
    R, t = p.to_rotation_matrix(), sp.Matrix([t.b, t.c, t.d])
    return (R, t) if float64_mode() else (sp.simplify(R), t.applyfunc(sp.simplify))


def _homogeneous(R, t):
    import sympy as sp

    return R.row_join(t).col_join(sp.Matrix([[0, 0, 0, 1]]))


def _screw_exact(p, t, float_screw) -> dict:
    """(l̂, m, θ, d), the point of the axis nearest the origin and the pitch, exactly, from the rotation p (exact
    unit quaternion) and translation t, with the conventions of :func:`fgraphics.dualquat.screw_from_transform`:
    the representative of ±p that the reference takes (q0 ≥ 0), l̂ = **p**/|**p**|, θ = 2 atan2(|**p**|, p0),
    m = ½(t × l̂ − l̂ × (l̂ × t) cot(θ/2)), d = t·l̂; the nearest point l̂ × m (m = c × l̂ for every point c of the
    axis) and the pitch d/θ; θ = 0 is the pure translation l̂ = t/|t|, m = 0, d = |t| (no finite pitch). Checked
    against ``float_screw``."""
    import sympy as sp

    l_float, m_float, theta_float, d_float = float_screw
    if float64_mode():
        n = answers.numeric_entry
        return {"l_hat": n(l_float, label="l̂ (axis direction)"), "m": n(m_float, label="m (moment)"),
                "theta": n(theta_float, label="θ (radians)"), "d": n(d_float, label="d (slide along l̂)"),
                "axis_point": n(np.cross(l_float, m_float), label="the axis point nearest 0 (l̂ × m)"),
                "pitch": (answers.undefined_entry("θ = 0: a pure translation has no finite pitch", label="h = d/θ")
                          if theta_float == 0 else n(d_float / theta_float, label="h = d/θ (pitch)"))}
    p = [sp.nsimplify(x) if isinstance(x, sp.Float) else x for x in p]
    w = sp.Matrix(p[1:])
    t = sp.Matrix(t)
    s = sp.sqrt(sp.simplify(w.dot(w)))
    if sp.simplify(s) == 0:
        length = sp.sqrt(sp.simplify(t.dot(t)))
        l_hat, m, theta, d = t / length, sp.zeros(3, 1), sp.Integer(0), length
    else:
        if answers.to_float(w.dot(sp.Matrix(l_float)), "l̂") < 0:  # the reference's representative (q0 ≥ 0)
            p, w = [-x for x in p], -w
        l_hat = w / s
        theta = 2 * sp.atan2(s, p[0])
        m = (t.cross(l_hat) - l_hat.cross(l_hat.cross(t)) * p[0] / s) / 2
        d = t.dot(l_hat)
    nearest = l_hat.cross(m)
    out = {"l_hat": agree(list(l_hat), l_float, label="l̂ (axis direction)"),
           "m": agree(list(m), m_float, label="m (moment)"),
           "theta": agree(theta, theta_float, label="θ (radians)"),
           "d": agree(d, d_float, label="d (slide along l̂)"),
           "axis_point": agree(list(nearest), np.cross(l_float, m_float), label="the axis point nearest 0 (l̂ × m)")}
    out["pitch"] = (answers.undefined_entry("θ = 0: a pure translation has no finite pitch", label="h = d/θ")
                    if theta == 0 else agree(d / theta, d_float / theta_float, label="h = d/θ (pitch)"))
    return out


def _motion_entries(p, q, sigma_value, point: str | None) -> dict:
    """σ, its screw, its matrix (and the moved point) of an exact unit σ = p + εq, checked against the reference
    at ``sigma_value``."""
    import sympy as sp

    from .. import dualquat as dq

    screw = dq.screw_from_dualquat(sigma_value)  # first: the identity has no screw (ValueError)
    R, t = _rotation_translation_exact(p, q)
    out = {"sigma": agree(_coefficients(p, q), sigma_value, label="σ = r + (ε/2) t r")}
    out.update(_screw_exact(_coefficients(p, q)[:4], list(t), screw))
    out["matrix"] = agree(_homogeneous(R, t), dq.matrix_from_dualquat(sigma_value), label="T", matrix=True)
    if point is not None:
        x = sp.Matrix(expressions.parse_numbers(point, length=3))
        out["point"] = agree(list(R * x + t), dq.transform(sigma_value, _floats(list(x), "--point")),
                             label="R x + t")
    return out


def dualquat_answer(operation: str, sigma: str | None = None, *, other: str | None = None,
                    point: str | None = None, rotation: str | None = None, translation: str | None = None,
                    matrix: str | None = None, normalize: bool = False) -> tuple[dict, str]:
    """One dual quaternion operation, exactly and in float64; returns (answers, a note).

    ``mul`` σ₁σ₂ = p₁p₂ + ε(p₁q₂ + q₁p₂); ``conj`` the three conjugates σ* = p* + εq*, σ• = p − εq, σ° = p* − εq*;
    ``norm`` ‖σ‖ = |p| + ε (p·q)/|p|; ``inv`` σ⁻¹ = p⁻¹ − ε p⁻¹ q p⁻¹; ``matrix`` the 4×4 matrix of a unit σ;
    ``apply`` the moved point R x + t; ``screw`` (l̂, m, θ, d); ``from-rt`` σ = r + (ε/2) t r; ``from-matrix`` σ of
    a rigid 4×4 matrix (real part q0 ≥ 0).

    Notes: Definitions 3.4.2–3.4.7, Theorems 3.4.1–3.4.3.
    """
    from sympy.algebras.quaternion import Quaternion

    from .. import dualquat as dq

    if operation not in DUALQUAT_OPERATIONS:
        raise ValueError(f"operation: expected one of {', '.join(DUALQUAT_OPERATIONS)}, got {operation!r}"
                         f"{expressions.suggest(operation, DUALQUAT_OPERATIONS)}")
    if operation == "from-rt":
        if rotation is None:
            raise ValueError("from-rt needs --rotation Q (a unit quaternion or a 3×3 matrix) and --translation X,Y,Z")
        c, note = rotations.unit_quaternion(rotation, normalize=normalize, what="--rotation")
        r = Quaternion(*c)
        t = expressions.parse_numbers(translation or "0,0,0", length=3)
        s = Quaternion(0, *t) * r / 2
        value = dq.dualquat_from_rotation_translation(_floats(c, "--rotation"), _floats(t, "--translation"))
        return {"sigma": agree(_coefficients(r, s), value, label="σ = r + (ε/2) t r")}, note
    if operation == "from-matrix":
        text = matrix or sigma
        if text is None:
            raise ValueError("from-matrix needs --matrix (a rigid 4×4 or 3×4 matrix, or a 3×3 rotation, rows separated by ';')")
        c = rotations.motion_from_matrix(text, "--matrix")
        T = np.array([[answers.to_float(x, "--matrix") for x in row] for row in rotations.motion_matrix(text)])
        return ({"sigma": agree(c, dq.dualquat_from_matrix(T, atol=1e-6), label="σ (real part q0 ≥ 0)")},
                rotations.motion_note(text))
    if sigma is None:
        raise ValueError(f"{operation} needs a dual quaternion, e.g. \"1 + eps (0.5 i)\"")
    note = ""
    if operation in ("matrix", "apply", "screw"):
        c, note = rotations.unit_dual_quaternion(sigma, normalize=normalize)
    else:
        c = rotations.dual_quaternion(sigma)
    p, q = _split(c)
    numeric = _floats(c)
    if operation == "mul":
        if other is None:
            raise ValueError("mul needs a second dual quaternion (--with)")
        c2 = rotations.dual_quaternion(other, "--with")
        p2, q2 = _split(c2)
        exact = _coefficients(p * p2, p * q2 + q * p2)
        return {"result": agree(exact, dq.multiply(numeric, _floats(c2)), label="σ₁σ₂")}, note
    if operation == "conj":
        pc, qc = p.conjugate(), q.conjugate()
        return {"quaternion_conjugate": agree(_coefficients(pc, qc), dq.quaternion_conjugate(numeric), label="σ*"),
                "dual_conjugate": agree(_coefficients(p, -q), dq.dual_conjugate(numeric), label="σ•"),
                "composite_conjugate": agree(_coefficients(pc, -qc), dq.composite_conjugate(numeric),
                                             label="σ°")}, note
    if operation == "norm":
        import sympy as sp

        modulus = sp.sqrt(p.a**2 + p.b**2 + p.c**2 + p.d**2)
        if modulus == 0:
            raise ValueError("the real part is zero: the dual norm is undefined")
        exact = [modulus, (p.a * q.a + p.b * q.b + p.c * q.c + p.d * q.d) / modulus]
        return {"result": agree(exact, dq.norm(numeric), label="‖σ‖ = |p| + ε p·q/|p|")}, note
    if operation == "inv":
        if p.norm() == 0:
            raise ValueError("the real part is zero: σ has no inverse")
        p_inverse = p.inverse()
        return {"result": agree(_coefficients(p_inverse, -p_inverse * q * p_inverse), dq.inverse(numeric),
                                label="σ⁻¹")}, note
    R, t = _rotation_translation_exact(p, q)
    if operation == "matrix":
        return {"matrix": agree(_homogeneous(R, t), dq.matrix_from_dualquat(numeric), label="T",
                                matrix=True)}, note
    if operation == "apply":
        if point is None:
            raise ValueError("apply needs a point (--point x,y,z)")
        import sympy as sp

        x = sp.Matrix(expressions.parse_numbers(point, length=3))
        return {"point": agree(list(R * x + t), dq.transform(numeric, _floats(list(x), "--point")),
                               label="R x + t")}, note
    return _screw_exact(_coefficients(p, q)[:4], list(t), dq.screw_from_dualquat(numeric)), note


def _radians_note(text: str, theta, degrees: bool) -> str:
    """A note when a bare number that reads like degrees was taken in radians."""
    import math
    import re

    if degrees or re.search(r"deg|°|pi|π", text):
        return ""
    value = answers.to_float(theta, "--angle")
    if abs(value) > 2 * math.pi:
        return (f"--angle {text.strip()} was read in radians ({answers.format_number(value)} rad = "
                f"{math.degrees(value):.6g}°); write {text.strip()}deg or --degrees for degrees")
    return ""


def _motion(axis, angle, translation, matrix, dualquat, degrees, normalize):
    """The motion as given — exact (r, q) of σ = r + εq, σ in float64, and a note — from exactly one of
    ``--axis``/``--angle`` (with ``--translation``), ``--matrix`` or ``--dualquat``."""
    import sympy as sp
    from sympy.algebras.quaternion import Quaternion

    from .. import dualquat as dq

    given = [name for name, x in (("--axis/--angle", axis if angle is not None else None), ("--matrix", matrix),
                                  ("--dualquat", dualquat)) if x is not None]
    if len(given) != 1:
        raise ValueError("give the motion one way: --axis with --angle (and --translation), --matrix, or --dualquat")
    if matrix is not None or dualquat is not None:
        note = ""
        if matrix is not None:
            c, note = rotations.motion_from_matrix(matrix, "--matrix"), rotations.motion_note(matrix)
        else:
            c, note = rotations.unit_dual_quaternion(dualquat, normalize=normalize, what="--dualquat")
        p, q = _split(c)
        return p, q, _floats(c), note
    u = sp.Matrix(expressions.parse_numbers(axis, length=3))
    length = sp.sqrt(sp.simplify(u.dot(u)))
    if length == 0:
        raise ValueError("--axis: the zero vector has no direction")
    theta = expressions.parse_angle(angle, degrees=degrees)
    note = _radians_note(angle, theta, degrees)
    t = expressions.parse_numbers(translation, length=3)
    r = Quaternion(sp.cos(theta / 2), *(sp.sin(theta / 2) * u / length))
    sigma = dq.dualquat_from_rotation_translation(
        quaternion_from_axis_angle(_floats(list(u), "--axis"), answers.to_float(theta, "--angle")),
        _floats(t, "--translation"))
    return r, Quaternion(0, *t) * r / 2, sigma, note


def screw_answer(axis: str | None = None, angle: str | None = None, translation: str = "0,0,0", *,
                 matrix: str | None = None, dualquat: str | None = None, point: str | None = None,
                 degrees: bool = False, normalize: bool = False) -> tuple[dict, str]:
    """A rigid motion — "rotate by θ about the axis through 0, then translate by t", a 4×4 matrix, or a unit
    dual quaternion — as its unit dual quaternion σ = r + (ε/2) t r, its screw (l̂, m, θ, d), the axis point
    nearest the origin and the pitch d/θ, and its matrix; with ``point``, where the motion takes it. Exact.

    Notes: Theorems 3.4.1–3.4.3 (with the statement's sign of m, E3.4-2). θ = 0 is a pure translation: l̂ = t/|t|,
    m = 0, d = |t| (the documented limit of :func:`fgraphics.dualquat.screw_from_transform`); the identity has no
    screw axis (``ValueError``).
    """
    r, q, sigma, note = _motion(axis, angle, translation, matrix, dualquat, degrees, normalize)
    return _motion_entries(r, q, sigma, point), note


def _keys(texts, read) -> tuple[np.ndarray, str]:
    """The keys read by ``read(text, what)`` → (exact coefficients, note), as float64 rows, and their notes."""
    keys, notes = [], []
    for n, text in enumerate(texts, 1):
        c, note = read(text, f"key {n}")
        keys.append(_floats(c, f"key {n}"))
        notes.append(note)
    return np.array(keys), "; ".join(x for x in notes if x)


def _unit_quaternions(texts, normalize: bool, scalar_last: bool) -> tuple[np.ndarray, str]:
    return _keys(texts, lambda text, what: rotations.unit_quaternion(text, normalize=normalize,
                                                                     scalar_last=scalar_last, what=what))


def _unit_dualquats(texts, normalize: bool) -> tuple[np.ndarray, str]:
    return _keys(texts, lambda text, what: rotations.unit_dual_quaternion(text, normalize=normalize, what=what))


def _tau(text: str) -> float:
    return answers.to_float(expressions.parse_number(text), "--tau")


def _pivot(text: str):
    if text == "heaviest":
        return text
    if not text.isdigit():
        raise ValueError(f"--pivot: expected 'heaviest' or a key index (1 for the first key), got {text!r}")
    return int(text) - 1


def _blend_weights(n_keys: int, tau: str | None, weights: str | None, pivot: str):
    """The weights and the pivot: (1 − τ, τ) pivoting on the first key (the two-key shortest-path rule) with
    ``tau``, or the listed weights (one per key) with the given pivot."""
    if (tau is None) == (weights is None):
        raise ValueError("give either --tau (two keys) or --weights (one per key)")
    if tau is None:
        return answers.floats(weights, n_keys, "--weights"), _pivot(pivot)
    if n_keys != 2:
        raise ValueError(f"--tau blends two keys; got {n_keys} (use --weights)")
    t = _tau(tau)
    return np.array([1 - t, t]), 0


def _matrix(sigma) -> dict:
    from .. import dualquat

    return answers.numeric_entry(dualquat.matrix_from_dualquat(sigma), label="T", matrix=True)


def slerp_answer(q1: str, q2: str, tau: str, *, shortest: bool = True, normalize: bool = False,
                 scalar_last: bool = False) -> tuple[dict, str]:
    """Slerp(τ; r₁, r₂) = r₁ (r₁* r₂)^τ of unit quaternions, on the shorter arc unless ``shortest=False``.

    Notes: §3.5.2.
    """
    from .. import blending

    (a, b), note = _unit_quaternions([q1, q2], normalize, scalar_last)
    return {"result": answers.numeric_entry(blending.slerp(a, b, _tau(tau), shortest=shortest),
                                            label="r₁ (r₁* r₂)^τ")}, note


def sclerp_answer(sigma1: str, sigma2: str, tau: str, *, shortest: bool = True,
                  normalize: bool = False) -> tuple[dict, str]:
    """ScLERP(τ; σ₁, σ₂) = σ₁ (σ₁* σ₂)^τ of unit dual quaternions, with its matrix.

    Notes: §3.5.3.
    """
    from .. import blending

    (a, b), note = _unit_dualquats([sigma1, sigma2], normalize)
    sigma = blending.sclerp(a, b, _tau(tau), shortest=shortest)
    return {"result": answers.numeric_entry(sigma, label="σ₁ (σ₁* σ₂)^τ"), "matrix": _matrix(sigma)}, note


def qlb_answer(rotations_: list[str], *, tau: str | None = None, weights: str | None = None,
               pivot: str = "heaviest", normalize: bool = False, scalar_last: bool = False) -> tuple[dict, str]:
    """QLB(w; r₁, …, rₙ) = Σ wᵢrᵢ / ‖Σ wᵢrᵢ‖, the keys aligned to the pivot's hemisphere; two keys with τ blend
    with w = (1 − τ, τ), aligned to the first key.

    Notes: §3.5.2 (QLB, with the normalisation the notes omit: docs/errata.md).
    """
    from .. import blending

    R, note = _unit_quaternions(rotations_, normalize, scalar_last)
    w, key = _blend_weights(len(R), tau, weights, pivot)
    return {"result": answers.numeric_entry(blending.qlb(w, R, pivot=key), label="Σ wᵢrᵢ / ‖Σ wᵢrᵢ‖")}, note


def dlb_answer(sigmas: list[str], *, tau: str | None = None, weights: str | None = None,
               pivot: str = "heaviest", normalize: bool = False) -> tuple[dict, str]:
    """DLB(w; σ₁, …, σₙ) = Σ wᵢσᵢ / ‖Σ wᵢσᵢ‖ (dual-number norm), keys aligned to the pivot's hemisphere (two keys
    with τ: w = (1 − τ, τ), aligned to the first key, = DLB(τ; σ₁, σ₂)), with its matrix.

    Notes: §3.5.3 (DLB; the dual-number norm the notes write as |·|: docs/errata.md).
    """
    from .. import blending

    S, note = _unit_dualquats(sigmas, normalize)
    w, key = _blend_weights(len(S), tau, weights, pivot)
    sigma = blending.dlb_n(w, S, pivot=key)
    return {"result": answers.numeric_entry(sigma, label="Σ wᵢσᵢ / ‖Σ wᵢσᵢ‖"), "matrix": _matrix(sigma)}, note


EXAMPLES = {
    "dualquat": """\
examples:
  fgraphics dualquat mul "1 + eps (0.5 i)" --with "cos(pi/4) + sin(pi/4) k"
  fgraphics dualquat apply "cos(pi/4) + sin(pi/4) k + eps (0.5 i)" --point 1,0,0
  fgraphics dualquat from-matrix --matrix "0,-1,0,1; 1,0,0,0; 0,0,1,2"
  fgraphics dualquat from-rt --rotation "0,-1,0; 1,0,0; 0,0,1" --translation 1,0,2""",
    "screw": """\
examples:
  fgraphics screw --axis 0,0,1 --angle 90deg --translation 1,0,2 --expect pitch=4/pi
  fgraphics screw --axis 0,0,1 --angle 90 --degrees --translation 1,0,2
  fgraphics screw --matrix "0,-1,0,1; 1,0,0,0; 0,0,1,2" --expect theta=90deg
  fgraphics screw --dualquat "cos(pi/4) + sin(pi/4) k + eps (0.5 i)" --point 1,0,0""",
    "slerp": """\
examples:
  fgraphics slerp 1 "cos(pi/4) + sin(pi/4) k" --tau 0.5 --expect "result=cos(pi/8) + sin(pi/8) k"
  fgraphics slerp 1 "0.7071 + 0.7071k" --tau 1/3 --normalize""",
    "sclerp": """\
examples:
  fgraphics sclerp 1 "cos(pi/4) + sin(pi/4) k + eps (0.5 i)" --tau 0.5
  fgraphics sclerp 1 "0,-1,0,1; 1,0,0,0; 0,0,1,2" --tau 0.5          the second key as a matrix""",
    "qlb": """\
examples:
  fgraphics qlb 1 i j --weights 0.5,0.25,0.25
  fgraphics qlb 1 "cos(pi/4) + sin(pi/4) k" --tau 0.5""",
    "dlb": """\
examples:
  fgraphics dlb 1 "k + eps (0.5 i)" --tau 0.25
  fgraphics dlb 1 "1 + eps (0.5 i)" "k + eps (0.5 j)" --weights 0.5,0.25,0.25""",
}

_NORMALIZE = "divide rounded unit keys by their norm (the note says how far off they were) instead of refusing them"
_SCALAR_LAST = "keys written as four numbers are x, y, z, w (scipy's order), not q0, q1, q2, q3"
_SIGMA = 'a dual quaternion "p + eps q" (e.g. "1 + eps (0.5 i)"), eight numbers, or a rigid 4×4 matrix'
_Q = 'a unit quaternion ("cos(pi/4) + sin(pi/4) k", four numbers) or a 3×3 rotation matrix'


def _blend_options(parser):
    parser.add_argument("--tau", help="two keys: the interpolation parameter (0 → first key, 1 → second)")
    parser.add_argument("--weights", metavar="W1,W2,...", help="n keys: one weight per key, summing to 1")
    parser.add_argument("--pivot", default="heaviest",
                        help="with --weights: align every key to this key's hemisphere (heaviest, or 1, 2, ...)")


def add_parser(sub) -> None:
    from . import parsers

    dq = parsers.command(sub, "dualquat", "dual quaternion algebra, exactly: " + ", ".join(DUALQUAT_OPERATIONS),
                         EXAMPLES["dualquat"])
    dq.add_argument("operation", choices=DUALQUAT_OPERATIONS, metavar="OPERATION", help=", ".join(
        DUALQUAT_OPERATIONS))
    dq.add_argument("sigma", nargs="?", help=_SIGMA + " (not for from-rt)")
    dq.add_argument("--with", dest="other", metavar="SIGMA", help="mul: the second factor")
    dq.add_argument("--point", metavar="X,Y,Z", help="apply: the point to move")
    dq.add_argument("--rotation", metavar="Q", help="from-rt: " + _Q)
    dq.add_argument("--translation", metavar="X,Y,Z", help="from-rt: the translation (after the rotation)")
    dq.add_argument("--matrix", metavar="ROWS", help='from-matrix: a rigid 4×4 (or 3×4, or a 3×3 rotation) matrix, "r11,r12,r13,t1; ..."')
    dq.add_argument("--normalize", action="store_true", help="divide a rounded unit σ by its dual norm")
    answers.homework_options(dq, at=None, names="result (mul norm inv), quaternion_conjugate, dual_conjugate, "
                             "composite_conjugate (conj), matrix, point (apply), l_hat, m, theta, d, axis_point, "
                             "pitch (screw), sigma (from-rt, from-matrix)")
    dq.set_defaults(run=lambda a: _run(a, lambda: dualquat_answer(
        a.operation, a.sigma, other=a.other, point=a.point, rotation=a.rotation, translation=a.translation,
        matrix=a.matrix, normalize=a.normalize)))

    sc = parsers.command(sub, "screw", "a rigid motion as a unit dual quaternion, a matrix and a screw (axis, "
                         "moment, angle, slide, axis point, pitch)", EXAMPLES["screw"])
    sc.add_argument("--axis", metavar="X,Y,Z", help="rotation axis through the origin (any length)")
    sc.add_argument("--angle", help="rotation angle: 90deg, pi/2, 1.2 (radians unless deg or --degrees)")
    sc.add_argument("--degrees", action="store_true", help="read a bare --angle in degrees")
    sc.add_argument("--translation", default="0,0,0", metavar="X,Y,Z", help="then translate by this")
    sc.add_argument("--matrix", metavar="ROWS", help="or: the motion as a rigid 4×4 (or 3×4, or a 3×3 rotation) matrix, rows by ';'")
    sc.add_argument("--dualquat", metavar="SIGMA", help="or: the motion as a unit dual quaternion p + eps q")
    sc.add_argument("--point", metavar="X,Y,Z", help="also move this point")
    sc.add_argument("--normalize", action="store_true", help="divide a rounded unit --dualquat by its dual norm")
    answers.homework_options(sc, at=None, names="sigma, l_hat, m, theta, d, axis_point, pitch, matrix, point")

    def motion(a):
        return dict(axis=a.axis, angle=a.angle, translation=a.translation, matrix=a.matrix, dualquat=a.dualquat,
                    point=a.point, degrees=a.degrees, normalize=a.normalize)

    sc.set_defaults(run=lambda a: _run(a, lambda: screw_answer(**motion(a))))

    sl = parsers.command(sub, "slerp", "spherical linear interpolation of two unit quaternions", EXAMPLES["slerp"])
    sl.add_argument("q1", help="the first key: " + _Q)
    sl.add_argument("q2", help="the second key")
    sl.add_argument("--tau", required=True, help="the interpolation parameter (0 → q1, 1 → q2)")
    sl.add_argument("--shortest", action=argparse.BooleanOptionalAction, default=True,
                    help="take the shorter arc (flip q2 when q1·q2 < 0; default) or interpolate the keys as given")
    sl.add_argument("--normalize", action="store_true", help=_NORMALIZE)
    sl.add_argument("--scalar-last", action="store_true", help=_SCALAR_LAST)
    answers.homework_options(sl, at=None, names="result", numeric=False, latex=False)
    sl.set_defaults(run=lambda a: _run(a, lambda: slerp_answer(a.q1, a.q2, a.tau, shortest=a.shortest,
                                                               normalize=a.normalize, scalar_last=a.scalar_last)))

    scl = parsers.command(sub, "sclerp", "screw linear interpolation of two unit dual quaternions",
                          EXAMPLES["sclerp"])
    scl.add_argument("sigma1", help="the first key: " + _SIGMA)
    scl.add_argument("sigma2", help="the second key")
    scl.add_argument("--tau", required=True, help="the interpolation parameter (0 → σ1, 1 → σ2)")
    scl.add_argument("--shortest", action=argparse.BooleanOptionalAction, default=True,
                     help="flip σ2 when the real parts point apart (default)")
    scl.add_argument("--normalize", action="store_true", help=_NORMALIZE)
    answers.homework_options(scl, at=None, names="result, matrix", numeric=False, latex=False)
    scl.set_defaults(run=lambda a: _run(a, lambda: sclerp_answer(a.sigma1, a.sigma2, a.tau, shortest=a.shortest,
                                                                 normalize=a.normalize)))

    ql = parsers.command(sub, "qlb", "quaternion linear blending of unit quaternions (two with --tau, n with "
                         "--weights)", EXAMPLES["qlb"])
    ql.add_argument("rotations", nargs="+", metavar="Q", help="the keys: " + _Q)
    _blend_options(ql)
    ql.add_argument("--normalize", action="store_true", help=_NORMALIZE)
    ql.add_argument("--scalar-last", action="store_true", help=_SCALAR_LAST)
    answers.homework_options(ql, at=None, names="result", numeric=False, latex=False)
    ql.set_defaults(run=lambda a: _run(a, lambda: qlb_answer(a.rotations, tau=a.tau, weights=a.weights,
                                                             pivot=a.pivot, normalize=a.normalize,
                                                             scalar_last=a.scalar_last)))

    dl = parsers.command(sub, "dlb", "dual quaternion linear blending (two with --tau, n with --weights)",
                         EXAMPLES["dlb"])
    dl.add_argument("sigmas", nargs="+", metavar="SIGMA", help="the keys: " + _SIGMA)
    _blend_options(dl)
    dl.add_argument("--normalize", action="store_true", help=_NORMALIZE)
    answers.homework_options(dl, at=None, names="result, matrix", numeric=False, latex=False)
    dl.set_defaults(run=lambda a: _run(a, lambda: dlb_answer(a.sigmas, tau=a.tau, weights=a.weights, pivot=a.pivot,
                                                             normalize=a.normalize)))


def _run(args, compute) -> int:
    """Answer exactly under the budget, and in float64 (``compute`` under :func:`float64_only`) past it or with
    ``--numeric``."""
    expressions.require_sympy()
    result, note = answers.answer(args, compute, float64_only(compute))
    return answers.report(args, result, note)
