"""``fgraphics quat``: quaternion arithmetic of §3.3, exactly with sympy's ``Quaternion`` (Hamilton product, scalar
first) and in float64 with :mod:`fgraphics.quaternion` beside it (the two must agree; a disagreement is an
internal error, exit 3).

Operations: ``mul conj inv norm rotate exp log pow`` on any quaternion (rotate on a unit one), ``matrix`` and
``axis-angle`` of a unit quaternion, and ``from-axis-angle`` / ``from-matrix`` (3×3) to build one.
"""

from __future__ import annotations

import contextvars
from typing import Callable

import numpy as np

from . import answers, expressions, rotations
from .budget import InternalError

__all__ = ["add_parser", "quaternion_answer", "OPERATIONS", "agree", "float64_only", "float64_mode"]

OPERATIONS = ("mul", "conj", "inv", "norm", "rotate", "exp", "log", "pow", "matrix", "axis-angle",
              "from-axis-angle", "from-matrix")


#: Set while :func:`float64_only` runs a computation: :func:`agree` then gives the reference's value alone.
_FLOAT64_ONLY = contextvars.ContextVar("float64_only", default=False)


def float64_only(compute: Callable[[], tuple[dict, str]]) -> Callable[[], tuple[dict, str]]:
    """``compute`` with every :func:`agree` answering the float64 reference's value alone, without the exact form
    (whose simplification is the slow part): the fallback of an exact command past its budget, and ``--numeric``.
    The values are the ones the exact run reports (its values are the reference's too)."""

    def run():
        token = _FLOAT64_ONLY.set(True)
        try:
            return compute()
        finally:
            _FLOAT64_ONLY.reset(token)

    return run


def float64_mode() -> bool:
    """Whether a computation runs under :func:`float64_only` (exact forms are not wanted)."""
    return _FLOAT64_ONLY.get()


def agree(exact_value, value, *, label: str = "", matrix: bool = False) -> dict:
    """The exact answer as an entry after checking that the float64 reference ``value`` gives the same numbers
    (to 1e-12, relative to max(1, |x|)); the entry's float value is the reference's. Under :func:`float64_only`:
    the reference's value alone."""
    import sympy as sp

    if _FLOAT64_ONLY.get():
        return answers.numeric_entry(value, label=label, matrix=matrix)
    if matrix:
        exact_value = sp.Matrix(exact_value)
    out = answers.exact_entry(exact_value, label or "the answer", label=label)
    got = np.asarray(value, dtype=np.float64).reshape(-1)
    expected = np.asarray(out["value"], dtype=np.float64).reshape(-1)
    if expected.shape != got.shape or not np.allclose(expected, got, rtol=1e-12, atol=1e-12):
        raise InternalError(f"sympy ({out['value']}) and the fgraphics reference ({got.tolist()}) disagree")
    out["value"] = got.tolist() if np.ndim(value) or isinstance(exact_value, (list, tuple, sp.MatrixBase)) \
        else float(got[0])
    return out


def _floats(exact) -> np.ndarray:
    return np.array([answers.to_float(x, "q") for x in exact], dtype=np.float64)


def quaternion_answer(operation: str, q: str | None, *, other: str | None = None, vector: str | None = None,
                      rho: str | None = None, axis: str | None = None, angle: str | None = None,
                      matrix: str | None = None, normalize: bool = False, scalar_last: bool = False,
                      degrees: bool = False) -> tuple[dict, str]:
    """One quaternion operation, exactly and in float64; returns (answers, a note).

    Notes: §3.3 (Definitions 3.3.1–3.3.5, Theorem 3.3.1; exp, log and power of §3.3.3).
    """
    import sympy as sp
    from sympy.algebras.quaternion import Quaternion

    from .. import quaternion as Q

    if operation not in OPERATIONS:
        raise ValueError(f"operation: expected one of {', '.join(OPERATIONS)}, got {operation!r}"
                         f"{expressions.suggest(operation, OPERATIONS)}")
    if operation == "from-axis-angle":
        if axis is None or angle is None:
            raise ValueError("from-axis-angle needs --axis X,Y,Z and --angle (90deg, pi/2)")
        u = sp.Matrix(expressions.parse_numbers(axis, length=3))
        theta = expressions.parse_angle(angle, degrees=degrees)
        length = sp.sqrt(sp.simplify(u.dot(u)))
        if length == 0:
            if sp.simplify(theta) != 0:
                raise ValueError("--axis: the zero vector has no direction (only the angle 0 may have any axis)")
            exact = [sp.Integer(1), 0, 0, 0]
            return {"q": agree(exact, [1.0, 0, 0, 0], label="q")}, ""
        exact = [sp.cos(theta / 2)] + list(sp.sin(theta / 2) * u / length)
        return {"q": agree(exact, Q.quaternion_from_axis_angle(_floats(list(u)), answers.to_float(theta, "θ")),
                           label="q = cos(θ/2) + û sin(θ/2)")}, ""
    if operation == "from-matrix":
        text = matrix or q
        if text is None:
            raise ValueError('from-matrix needs a 3×3 rotation matrix: --matrix "r11,r12,r13; r21,r22,r23; ..."')
        exact = rotations.rotation_from_matrix(text)
        R = np.array([[answers.to_float(x, "R") for x in row] for row in expressions.parse_matrix(text, shape=(3, 3))])
        return {"q": agree(exact, Q.quaternion_from_matrix(R, atol=1e-6), label="q (q0 ≥ 0)")}, ""
    if q is None:
        raise ValueError(f"{operation} needs a quaternion, e.g. \"1 + 2i - 3j + k\"")
    note = ""
    if operation in ("rotate", "matrix", "axis-angle"):
        a, note = rotations.unit_quaternion(q, normalize=normalize, scalar_last=scalar_last)
    else:
        a = rotations.quaternion(q, scalar_last=scalar_last)
    qa = Quaternion(*a)
    numeric = _floats(a)

    def as_list(x: Quaternion):
        return [x.a, x.b, x.c, x.d]

    if operation == "mul":
        if other is None:
            raise ValueError("mul needs a second quaternion (--with)")
        b = rotations.quaternion(other, scalar_last=scalar_last, what="--with")
        return {"result": agree(as_list(qa * Quaternion(*b)), Q.multiply(numeric, _floats(b)), label="q p")}, note
    if operation == "conj":
        return {"result": agree(as_list(qa.conjugate()), Q.conjugate(numeric), label="q*")}, note
    if operation == "inv":
        if all(x == 0 for x in a):
            raise ValueError("the zero quaternion has no inverse")
        return {"result": agree(as_list(qa.inverse()), Q.inverse(numeric), label="q⁻¹ = q*/|q|²")}, note
    if operation == "norm":
        return {"result": agree(qa.norm(), Q.norm(numeric), label="|q|")}, note
    if operation == "rotate":
        if vector is None:
            raise ValueError("rotate needs a vector (--vector x,y,z)")
        x = expressions.parse_numbers(vector, length=3)
        exact = list(Quaternion.rotate_point(tuple(x), qa))
        return {"result": agree(exact, Q.rotate(numeric, _floats(x)), label="q v q*")}, note
    if operation == "matrix":
        return {"R": agree(qa.to_rotation_matrix(), Q.matrix_from_quaternion(numeric), label="R(q)",
                           matrix=True)}, note
    if operation == "axis-angle":
        c = [-x for x in a] if answers.to_float(a[0], "q0") < 0 else a
        s = sp.sqrt(sp.simplify(sum(x**2 for x in c[1:])))
        if s == 0:
            return {"angle": agree(0, 0.0, label="θ"),
                    "axis": answers.undefined_entry("the identity rotation has no axis", label="û")}, note
        axis_value, theta_value = Q.axis_angle_from_quaternion(numeric, normalize=True)
        return {"axis": agree([x / s for x in c[1:]], axis_value, label="û"),
                "angle": agree(2 * sp.atan2(s, c[0]), theta_value, label="θ (radians, in [0, π])")}, note
    if operation == "exp":
        return {"result": agree(as_list(qa.exp()), Q.exp(numeric), label="exp q")}, note
    if operation == "log":
        if all(x == 0 for x in a):
            raise ValueError("log of the zero quaternion is undefined")
        return {"result": agree(as_list(qa.log()), Q.log(numeric), label="log q")}, note
    if rho is None:
        raise ValueError("pow needs an exponent (--rho)")
    if all(x == 0 for x in a):
        raise ValueError("a power of the zero quaternion is undefined here (log 0)")
    r = expressions.parse_number(rho)
    exact = as_list((sp.simplify(r) * qa.log()).exp())
    return {"result": agree(exact, Q.power(numeric, answers.to_float(r, "--rho")), label="q^ρ = exp(ρ log q)")}, note


EXAMPLES = """\
examples:
  fgraphics quat mul "1 + 2i - 3j + k" --with i --expect "result=-2 + i + j + 3k"
  fgraphics quat rotate "cos(pi/4) + sin(pi/4) k" --vector 1,0,0 --expect result=0,1,0
  fgraphics quat rotate "0.7071 + 0.7071k" --vector 1,0,0 --normalize     a rounded unit quaternion
  fgraphics quat matrix "0, 0, 0.70710678118654752, 0.70710678118654752" --scalar-last
  fgraphics quat from-axis-angle --axis 0,0,1 --angle 90deg
  fgraphics quat from-matrix --matrix "0,-1,0; 1,0,0; 0,0,1"
  fgraphics quat axis-angle "cos(pi/8) + sin(pi/8) j" --expect angle=45deg
  fgraphics quat pow "cos(pi/4) + sin(pi/4) k" --rho 1/2"""


def add_parser(sub) -> None:
    from . import parsers

    qu = parsers.command(sub, "quat", "quaternion arithmetic, exactly (scalar first, Hamilton product)", EXAMPLES)
    qu.add_argument("operation", choices=OPERATIONS, metavar="OPERATION", help=", ".join(OPERATIONS))
    qu.add_argument("q", nargs="?", help='a quaternion: "1 + 2i - 3j + k", "cos(pi/4) + sin(pi/4) k", four numbers '
                    '"q0, q1, q2, q3", or a 3×3 rotation matrix "r11,r12,r13; r21,r22,r23; r31,r32,r33"')
    qu.add_argument("--with", dest="other", metavar="P", help="mul: the second factor")
    qu.add_argument("--vector", metavar="X,Y,Z", help="rotate: the vector to turn")
    qu.add_argument("--rho", metavar="R", help="pow: the exponent")
    qu.add_argument("--axis", metavar="X,Y,Z", help="from-axis-angle: the rotation axis (any length)")
    qu.add_argument("--angle", help="from-axis-angle: the angle (90deg, pi/2, 1.2 radians)")
    qu.add_argument("--degrees", action="store_true", help="read a bare --angle in degrees")
    qu.add_argument("--matrix", metavar="ROWS", help="from-matrix: the 3×3 rotation matrix, rows separated by ';'")
    qu.add_argument("--normalize", action="store_true", help="divide a rounded unit quaternion by its norm (the "
                    "note says how far off it was) instead of refusing it")
    qu.add_argument("--scalar-last", action="store_true", help="four numbers are x, y, z, w (scipy's order), not "
                    "q0, q1, q2, q3")
    answers.homework_options(qu, at=None, names="result (mul conj inv norm rotate exp log pow), R (matrix), "
                             "axis and angle (axis-angle), q (from-axis-angle, from-matrix)")
    qu.set_defaults(run=_run)


def _run(args) -> int:
    expressions.require_sympy()

    def compute():
        return quaternion_answer(args.operation, args.q, other=args.other, vector=args.vector, rho=args.rho,
                                 axis=args.axis, angle=args.angle, matrix=args.matrix, normalize=args.normalize,
                                 scalar_last=args.scalar_last, degrees=args.degrees)

    result, note = answers.answer(args, compute, float64_only(compute))
    return answers.report(args, result, note)
