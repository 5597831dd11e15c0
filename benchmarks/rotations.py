"""rotate_vectors: 10⁶ vectors rotated by 10⁶ unit quaternions (Notes Def 3.3.5) — anchor scipy ``Rotation``.

scipy stores quaternions scalar-last; ``from_quat(q, scalar_first=True)`` converts (and normalises) at the
boundary, which is part of what a user of scipy pays. numpy-quaternion is timed too, with its conversions.
"""

import numpy as np

from fgraphics import fast, quaternion
from fgraphics.fast import quaternion as fast_quaternion

from . import Benchmark, Implementation, requires

SIZE = 1_000_000


def setup(n: int = SIZE):
    rng = np.random.default_rng(0)
    q = rng.normal(size=(n, 4))
    return q / np.linalg.norm(q, axis=-1, keepdims=True), rng.normal(size=(n, 3))


def _scipy(q, vec):
    from scipy.spatial.transform import Rotation

    return Rotation.from_quat(q, scalar_first=True).apply(vec)


def _numpy_quaternion(q, vec):
    import quaternion as npq

    h = npq.from_float_array(q)
    return npq.as_vector_part(h * npq.from_vector_part(vec) * np.conjugate(h))


BENCHMARKS = (
    Benchmark(
        "rotate_vectors", SIZE, setup,
        (
            Implementation("scipy", "anchor", _scipy),
            Implementation("fgraphics", "ours", quaternion.rotate),
            Implementation("fgraphics.fast", "ours", fast_quaternion.rotate, fast.available),
            Implementation("fgraphics.fast[float32]", "ours",
                           lambda q, vec: fast_quaternion.rotate(q, vec, precision="float32"), fast.available),
            Implementation("numpy-quaternion", "anchor", _numpy_quaternion, requires("quaternion")),
        ),
        "L_q(v) for one quaternion per vector",
    ),
)
