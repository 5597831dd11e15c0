"""curve_frames: T̂, N̂, B̂, κ, τ of 10⁶ helix samples (Notes §1.1.3) — numpy reference vs drjit fast path.

There is no independent library computing Frenet frames, so the anchor is the numpy reference itself and the
ratio says what the drjit fast path buys.
"""

import numpy as np

from fgraphics import curves, fast
from fgraphics.fast import curves as fast_curves

from . import Benchmark, Implementation

SIZE = 1_000_000


def setup():
    t = np.linspace(0.0, 100.0, SIZE)
    a, b = 2.0, 1.0
    c, s = np.cos(t), np.sin(t)
    zero = np.zeros_like(t)
    d1 = np.stack([-a * s, a * c, b + zero], -1)
    d2 = np.stack([-a * c, -a * s, zero], -1)
    d3 = np.stack([a * s, -a * c, zero], -1)
    return d1, d2, d3


BENCHMARKS = (
    Benchmark(
        "curve_frames", SIZE, setup,
        (
            Implementation("fgraphics", "anchor", curves.frenet_frame),
            Implementation("fgraphics.fast", "ours", fast_curves.frenet_frame, fast.available),
        ),
        "Frenet–Serret frame, curvature and torsion of helix samples",
    ),
)
