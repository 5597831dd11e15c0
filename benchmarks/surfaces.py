"""surface_curvatures: principal curvatures and directions of 10⁶ points of a torus (Notes Def 1.4.2), batched —
the reference (LAPACK 2 × 2 symmetric eigen-solves) is the anchor, against the drjit closed form."""

import numpy as np

from fgraphics import fast, surfaces
from fgraphics.fast import surfaces as fast_surfaces

from . import Benchmark, Implementation

SIZE = 1_000_000


def setup():
    rng = np.random.default_rng(0)
    u, v = rng.uniform(0, 2 * np.pi, SIZE), rng.uniform(0, 2 * np.pi, SIZE)
    R, r = 2.0, 1.0
    cu, su, cv, sv = np.cos(u), np.sin(u), np.cos(v), np.sin(v)
    psi_u = np.stack([-(R + r * cv) * su, (R + r * cv) * cu, 0 * u], -1)
    psi_v = np.stack([-r * sv * cu, -r * sv * su, r * cv], -1)
    psi_uu = np.stack([-(R + r * cv) * cu, -(R + r * cv) * su, 0 * u], -1)
    psi_uv = np.stack([r * sv * su, -r * sv * cu, 0 * u], -1)
    psi_vv = np.stack([-r * cv * cu, -r * cv * su, -r * sv], -1)
    return psi_u, psi_v, psi_uu, psi_uv, psi_vv


BENCHMARKS = (
    Benchmark(
        "surface_curvatures", SIZE, setup,
        (
            Implementation("fgraphics", "anchor", surfaces.principal_curvatures),
            Implementation("fgraphics.fast", "ours", fast_surfaces.principal_curvatures, fast.available),
            Implementation("fgraphics.fast[float32]", "ours",
                           lambda *j: fast_surfaces.principal_curvatures(*j, precision="float32"), fast.available),
        ),
        "κ1, κ2, e1, e2 of 10⁶ torus points (no umbilics)",
    ),
)
