"""Rotations and rigid motions as people write them, for the commands of §3.3–§3.5: a quaternion
``q0 + q1 i + q2 j + q3 k`` or four numbers (``--scalar-last``: x, y, z, w), a 3×3 rotation matrix; a dual
quaternion ``p + eps q`` or eight numbers, a rigid 4×4 (or 3×4) matrix. Exact (sympy) throughout; a rounded unit
quaternion is accepted with ``--normalize``, which says how far from unit it was. Reflections (det = −1) are refused
by name.
"""

from __future__ import annotations

from . import answers, expressions

__all__ = ["quaternion", "unit_quaternion", "rotation_from_matrix", "dual_quaternion", "unit_dual_quaternion",
           "motion_from_matrix", "is_matrix", "UNIT_ATOL"]

#: how far from unit a quaternion written with rounded decimals may be and still be taken as one (the reference's
#: :data:`fgraphics.dualquat.UNIT_ATOL`); further off needs ``--normalize``
UNIT_ATOL = 1e-9


is_matrix = expressions.is_matrix


def quaternion(text: str, *, scalar_last: bool = False, what: str = "q") -> list:
    """Four exact coefficients [q0, q1, q2, q3]; a 3×3 matrix becomes its rotation's quaternion (q0 ≥ 0)."""
    if is_matrix(text):
        return rotation_from_matrix(text, what)
    try:
        return expressions.parse_quaternion(text, scalar_last=scalar_last)
    except ValueError as exc:
        raise ValueError(f"{what}: {exc}") from None


def _norm_squared(coefficients) -> object:
    """|q|², exactly (no ``nsimplify``: it would take 2 · 0.707106781² for 1 and pass a rounded quaternion as unit)."""
    import sympy as sp

    return sp.simplify(sum(c**2 for c in coefficients))


def unit_quaternion(text: str, *, normalize: bool = False, scalar_last: bool = False,
                    what: str = "q") -> tuple[list, str]:
    """A unit quaternion's four exact coefficients and a note ("" or how far from unit it was, when
    ``normalize`` divided by |q|). Refused when |q| ≠ 1 beyond :data:`UNIT_ATOL` and ``normalize`` is off."""
    import sympy as sp

    q = quaternion(text, scalar_last=scalar_last, what=what)
    n2 = _norm_squared(q)
    if n2 == 1:
        return q, ""
    size = answers.to_float(sp.sqrt(n2), f"|{what}|")
    if size == 0:
        raise ValueError(f"{what}: the zero quaternion is not a rotation")
    if not normalize and abs(size - 1) > UNIT_ATOL:
        raise ValueError(f"{what}: not a unit quaternion (|{what}| = {answers.format_number(size)}, off by "
                         f"{abs(size - 1):.2g}); --normalize divides by |{what}|")
    # normalised first, then used: the exact and the float64 answers are then of the same unit quaternion
    root = sp.sqrt(n2)
    why = "" if normalize else ", within rounding"
    off = f"{abs(size - 1):.2g}" if size != 1 else "less than float64 resolves"
    return [sp.simplify(c / root) for c in q], (f"{what} normalised: |{what}| was {answers.format_number(size)} "
                                                  f"(off by {off}{why})")


def _orthonormal(M, what: str) -> None:
    """Refuse a matrix that is not a rotation: det = −1 (a reflection) or RᵀR ≠ I beyond rounding."""
    import sympy as sp

    det = answers.to_float(M.det(), f"det {what}")
    residual = max(abs(answers.to_float(x, what)) for x in (M.T * M - sp.eye(M.shape[0])))
    if det < 0:
        raise ValueError(f"{what}: a reflection (det = {answers.format_number(det)}), not a rotation")
    if residual > 1e-6 or abs(det - 1) > 1e-6:
        raise ValueError(f"{what}: not a rotation (RᵀR − I is {residual:.2g} away from 0, det = "
                         f"{answers.format_number(det)})")


def rotation_from_matrix(text: str, what: str = "R") -> list:
    """The unit quaternion (q0 ≥ 0; for a half turn, its first nonzero component > 0) of a 3×3 rotation matrix,
    exactly, by Shepperd's rule: of 4q0² = 1 + tr R and 4qᵢ² = 1 + 2Rᵢᵢ − tr R, the largest is found first (it is
    at least 1, as the four add to 4), the other three from the off-diagonal sums and differences divided by it —
    so half turns (tr R = −1, where q0 = 0) and near half turns are exact too."""
    import sympy as sp

    R = sp.Matrix(expressions.parse_matrix(text, shape=(3, 3)))
    _orthonormal(R, what)
    trace = R[0, 0] + R[1, 1] + R[2, 2]
    squares = [1 + trace] + [1 + 2 * R[i, i] - trace for i in range(3)]  # 4q0², 4q1², 4q2², 4q3²
    k = max(range(4), key=lambda i: answers.to_float(squares[i], what))
    big = sp.sqrt(squares[k]) / 2  # |q_k|
    # 4 q0 qᵢ = R_kj − R_jk (the antisymmetric part), 4 qᵢ qⱼ = Rᵢⱼ + Rⱼᵢ (i ≠ j ≥ 1)
    differences = [R[2, 1] - R[1, 2], R[0, 2] - R[2, 0], R[1, 0] - R[0, 1]]

    def four_product(i, j):
        if i == j:
            return 4 * big**2
        if 0 in (i, j):
            return differences[max(i, j) - 1]
        return R[i - 1, j - 1] + R[j - 1, i - 1]

    c = [sp.simplify(four_product(k, i) / (4 * big)) for i in range(4)]
    first = next(x for x in c if x != 0)
    return [-x for x in c] if answers.to_float(first, what) < 0 else c


#: the shapes a rigid motion is written in: homogeneous 4×4, 3×4 (the last row implied), 3×3 (a rotation, t = 0)
MOTION_SHAPES = [(4, 4), (3, 4), (3, 3)]


def motion_note(text: str) -> str:
    """The note for a rigid motion written as a 3×3 rotation matrix ("" otherwise)."""
    rows = expressions.parse_matrix(text, shape=MOTION_SHAPES)
    return "a 3×3 matrix: the rotation alone, translation 0" if len(rows[0]) == 3 else ""


def motion_matrix(text: str, what: str = "T") -> list:
    """The rows of a rigid motion's 4×4 matrix as written in any of :data:`MOTION_SHAPES` (exact numbers)."""
    rows = expressions.parse_matrix(text, shape=MOTION_SHAPES)
    if len(rows[0]) == 3:
        rows = [r + [0] for r in rows]
    return rows if len(rows) == 4 else rows + [[0, 0, 0, 1]]


def motion_from_matrix(text: str, what: str = "T") -> list:
    """The unit dual quaternion σ = r + (ε/2) t r (r0 ≥ 0) of a rigid 4×4, 3×4 or 3×3 matrix, exactly."""
    import sympy as sp
    from sympy.algebras.quaternion import Quaternion

    M = sp.Matrix(motion_matrix(text, what))
    if M.shape == (4, 4) and list(M[3, :]) != [0, 0, 0, 1]:
        raise ValueError(f"{what}: the last row of a rigid 4×4 matrix is (0, 0, 0, 1)")
    R, t = M[:3, :3], M[:3, 3]
    matrix_text = "; ".join(", ".join(str(x) for x in R.row(i)) for i in range(3))
    r = Quaternion(*rotation_from_matrix(matrix_text, what))
    s = Quaternion(0, *t) * r / 2
    return [r.a, r.b, r.c, r.d] + [sp.simplify(x) for x in (s.a, s.b, s.c, s.d)]


def dual_quaternion(text: str, what: str = "sigma") -> list:
    """Eight exact coefficients [p0..p3, q0..q3]; a rigid matrix becomes its motion's unit dual quaternion."""
    if is_matrix(text):
        return motion_from_matrix(text, what)
    try:
        return expressions.parse_dual_quaternion(text)
    except ValueError as exc:
        raise ValueError(f"{what}: {exc}") from None


def unit_dual_quaternion(text: str, *, normalize: bool = False, what: str = "sigma") -> tuple[list, str]:
    """A unit dual quaternion (|p| = 1, p·q = 0) and a note; ``normalize`` divides by the dual norm
    ‖σ‖ = |p| + ε p·q/|p| (σ/‖σ‖ = p/|p| + ε (q/|p| − p (p·q)/|p|³))."""
    import sympy as sp

    c = dual_quaternion(text, what)
    p, q = c[:4], c[4:]
    n2 = _norm_squared(p)
    dot = sp.simplify(sum(a * b for a, b in zip(p, q)))
    size = answers.to_float(sp.sqrt(n2), f"|{what} real part|")
    if size == 0:
        raise ValueError(f"{what}: the real part is zero: not a rigid motion")
    off = max(abs(size - 1), abs(answers.to_float(dot, f"{what} p·q")))
    if n2 == 1 and dot == 0:
        return c, ""
    if not normalize and off > UNIT_ATOL:
        raise ValueError(f"{what}: not a unit dual quaternion (|p| = {answers.format_number(size)}, p·q = "
                         f"{answers.format_number(answers.to_float(dot, 'p·q'))}; both must be 1 and 0); "
                         "--normalize divides by the dual norm")
    root = sp.sqrt(n2)
    p_unit = [sp.simplify(x / root) for x in p]
    q_unit = [sp.simplify(b / root - a * dot / root**3) for a, b in zip(p, q)]
    why = "" if normalize else ", within rounding"
    return p_unit + q_unit, f"{what} normalised: it was off unit by {off:.2g}{why}"
