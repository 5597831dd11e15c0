"""dq_transform_points: 10⁶ points moved by 10⁶ unit dual quaternions (Notes Def 3.4.8) — anchor pytransform3d's
batch function ``trajectories.batch_dq_prod_vector`` (same (pw, px, py, pz, qw, qx, qy, qz) layout)."""

import numpy as np

from fgraphics import dualquat, fast
from fgraphics.fast import dualquat as fast_dualquat

from . import Benchmark, Implementation, requires

SIZE = 1_000_000


def setup():
    rng = np.random.default_rng(0)
    r = rng.normal(size=(SIZE, 4))
    r /= np.linalg.norm(r, axis=-1, keepdims=True)
    return dualquat.dualquat_from_rotation_translation(r, rng.normal(size=(SIZE, 3))), rng.normal(size=(SIZE, 3))


def _pytransform3d(sigma, points):
    from pytransform3d.trajectories import batch_dq_prod_vector

    return batch_dq_prod_vector(sigma, points)


BENCHMARKS = (
    Benchmark(
        "dq_transform_points", SIZE, setup,
        (
            Implementation("pytransform3d", "anchor", _pytransform3d, requires("pytransform3d.trajectories")),
            Implementation("fgraphics", "ours", dualquat.transform),
            Implementation("fgraphics.fast", "ours", fast_dualquat.transform, fast.available),
            Implementation("fgraphics.fast[float32]", "ours",
                           lambda s, p: fast_dualquat.transform(s, p, precision="float32"), fast.available),
        ),
        "L_σ(v) = L_r(v) + t, one dual quaternion per point",
    ),
)
