"""numpy-quaternion's own test vectors (moble/quaternion, tests/test_quaternion.py): scalar-first, Hamilton
product, as fgraphics's."""

import numpy as np
import pytest

from fgraphics import quaternion as Q
from peers.vectors import Vector, close

FILE = "moble/quaternion: tests/test_quaternion.py"
ONE, X, Y, Z = np.eye(4)
QQ = np.array([1.1, 2.2, 3.3, 4.4])
# the peer's qlogexp_precision: 4e-15 on |difference|
LOGEXP = 4e-15


def v(test, name, check):
    return Vector("numpy-quaternion", f"{FILE}::{test}", name, check)


_TABLE = [("x", X, "x", X, -ONE), ("x", X, "y", Y, Z), ("x", X, "z", Z, -Y), ("y", Y, "x", X, -Z),
          ("y", Y, "y", Y, -ONE), ("y", Y, "z", Z, X), ("z", Z, "x", X, Y), ("z", Z, "y", Y, -X),
          ("z", Z, "z", Z, -ONE)]
_DIVISION = [("x", X, "x", X, ONE), ("x", X, "y", Y, -Z), ("x", X, "z", Z, Y), ("y", Y, "x", X, Z),
             ("y", Y, "y", Y, ONE), ("y", Y, "z", Z, -X), ("z", Z, "x", X, -Y), ("z", Z, "y", Y, X),
             ("z", Z, "z", Z, ONE)]

VECTORS = [
    v("make_Qs", "log(1.1, 2.2, 3.3, 4.4)",
      lambda: close(Q.log(QQ), [1.7959088706354, 0.515190292664085, 0.772785438996128, 1.03038058532817],
                    LOGEXP)),
    v("make_Qs", "exp(1.1, 2.2, 3.3, 4.4)",
      lambda: close(Q.exp(QQ), [2.81211398529184, -0.392521193481878, -0.588781790222817, -0.785042386963756],
                    LOGEXP)),
    v("make_Qs", "(1.1, 2.2, 3.3, 4.4) normalised",
      lambda: close(Q.normalize(QQ), [0.18257418583505537115232326093360, 0.36514837167011074230464652186720,
                                      0.54772255750516611345696978280080, 0.73029674334022148460929304373440],
                    4e-16)),
    v("test_quaternion_log_exp", "exp(log q) = q", lambda: close(Q.exp(Q.log(QQ)), QQ, LOGEXP)),
    v("test_quaternion_log_exp", "log 1 = 0", lambda: close(Q.log(ONE), np.zeros(4), 0)),
    *[v("test_quaternion_log_exp", f"log {name} = (π/2) {name}", (lambda q=q: close(Q.log(q), np.pi / 2 * q, 0)))
      for name, q in (("x", X), ("y", Y), ("z", Z))],
    # numpy-quaternion gives log(−1) = π x (an axis chosen for it); fgraphics refuses: θ = π has no axis
    v("test_quaternion_log_exp", "log(−1): refused here (numpy-quaternion: π x)",
      lambda: pytest.raises(ValueError, Q.log, -ONE)),
    *[v("test_quaternion_multiply", f"{a} {b} = {tuple(r)}", (lambda p=p, q=q, r=r: close(Q.multiply(p, q), r, 0)))
      for a, p, b, q, r in _TABLE],
    *[v("test_quaternion_divide", f"{a} / {b} = {tuple(r)}",
        (lambda p=p, q=q, r=r: close(Q.multiply(p, Q.inverse(q)), r, 0))) for a, p, b, q, r in _DIVISION],
    v("test_quaternion_power", "q^0.5 q^0.5 = q",
      lambda: close(Q.multiply(Q.power(QQ, 0.5), Q.power(QQ, 0.5)), QQ, 4 * np.finfo(float).eps * 6.03)),
    v("test_quaternion_power", "q^-1 = q⁻¹", lambda: close(Q.power(QQ, -1.0), Q.inverse(QQ), 1e-15)),
    v("test_quaternion_power", "q² = q q", lambda: close(Q.power(QQ, 2.0), Q.multiply(QQ, QQ), 1e-13)),
]


@pytest.mark.parametrize("vector", VECTORS, ids=lambda x: x.name)
def test_numpy_quaternion_vector(vector):
    vector.check()
