"""curve_frames: T̂, N̂, B̂, κ, τ of 10⁶ helix samples (Notes §1.1.3) — numpy reference vs drjit fast path.

There is no independent library computing Frenet frames, so the anchor is the numpy reference itself and the
ratio says what the drjit fast path buys.
"""

import numpy as np

from fgraphics import curves, fast
from fgraphics.fast import curves as fast_curves
from fgraphics.registry.cases.curves import helix

from . import Benchmark, Implementation

SIZE = 1_000_000


def setup():
    """The derivatives of the registry's helix a = 2, b = 1 at 10⁶ parameter values."""
    t = np.linspace(0.0, 100.0, SIZE)
    curve = helix(2.0, 1.0)
    return tuple(curve.derivative(t, r) for r in (1, 2, 3))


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
