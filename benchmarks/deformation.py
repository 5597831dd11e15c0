"""3-D mean value coordinates (Notes §3.1): 10⁵ points against a closed 1k-triangle cage (a UV sphere of 1024
faces, 514 vertices), the numpy reference (the anchor: no library we depend on computes 3-D MVC) against the drjit
fast path. Each run computes the 10⁵ × 514 coordinate matrix and deforms the points with a twisted cage."""

import numpy as np

from fgraphics import deformation, fast
from fgraphics.fast import deformation as fast_deformation
from fgraphics.mesh import generate

from . import Benchmark, Implementation

SIZE = 100_000


def setup():
    V, F = generate.uv_sphere(1.0, 17, 32)
    X = np.random.default_rng(0).uniform(-0.7, 0.7, (SIZE, 3))
    angle = 0.5 * V[:, 2]  # twist the cage about z, more at the top
    c, s = np.cos(angle), np.sin(angle)
    moved = np.stack([c * V[:, 0] - s * V[:, 1], s * V[:, 0] + c * V[:, 1], V[:, 2]], -1)
    return V, F, X, moved


def _deform(coordinates):
    return lambda V, F, X, moved: deformation.cage_deform(coordinates(V, F, X), moved)


BENCHMARKS = (
    Benchmark("mvc_deform", SIZE, setup, (
        Implementation("fgraphics", "anchor", _deform(deformation.mean_value_coordinates_3d)),
        Implementation("fgraphics.fast", "ours", _deform(fast_deformation.mean_value_coordinates_3d), fast.available),
    ), "3-D mean value coordinates of 10⁵ points in a 1k-triangle cage, and the deformation they carry"),
)
