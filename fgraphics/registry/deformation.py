"""Registry, chapters 3.0–3.2: animation, deformation, keyframing and rigging."""

from __future__ import annotations

import numpy as np

from .. import splines
from ..oracles import scipy_splines
from .core import Case, Derivation, Oracle, Tolerance, planned
from .rotations import random_quaternions

_ROUNDING = Tolerance(1e-12, "float64 rounding; the same curve evaluated in another basis")


def _keys_cases(n: int = 20, seed: int = 0) -> list[Case]:
    rng = np.random.default_rng(seed)
    out = [Case("three keys on a line", {"keys": np.array([[0.0, 0], [1, 1], [2, 2]]), "u": np.linspace(0, 2, 9)}),
           Case("two keys (a line)", {"keys": np.array([[0.0, 1, 2], [3, 4, 5]]), "u": np.array([0.0, 0.5, 1])})]
    for i in range(n):
        k = 3 + i % 5
        out.append(Case(f"{k} random keys #{i}", {"keys": rng.normal(size=(k, 3)), "u": rng.uniform(0, k - 1, 11)}))
    return out


def _bezier_cases(n: int = 20, seed: int = 0) -> list[Case]:
    rng = np.random.default_rng(seed)
    out = [Case("the doctest cubic", {"control_points": np.array([[0.0, 0], [1, 2], [3, 2], [4, 0]]),
                                      "t": np.linspace(0, 1, 5)})]
    out += [Case(f"degree {2 + i % 4} #{i}", {"control_points": rng.normal(size=(3 + i % 4, 3)),
                                              "t": rng.uniform(0, 1, 9)}) for i in range(n)]
    return out


def _rotation_key_cases(n: int = 20, seed: int = 0) -> list[Case]:
    rng = np.random.default_rng(seed)
    out = []
    for i in range(n + 1):
        k = 2 + i % 4
        times = np.cumsum(rng.uniform(0.2, 1.0, k))
        out.append(Case(f"{k} keyed rotations #{i}", {"times": times, "rotations": random_quaternions(rng, k, True),
                                                      "t": rng.uniform(times[0], times[-1], 7)}))
    return out


def _scipy(function, value=1e-12, reason="float64 rounding; scipy's own construction"):
    return Oracle("scipy", function, Tolerance(value, reason), requires=("scipy.interpolate",))


DERIVATIONS = (
    planned("def-3.0.1", "Definition 3.0.1", "Animation", "planned: the deformation issue (animation loop)"),
    Derivation(
        "def-3.2.1", "Definition 3.2.1", "Keyframing: a C¹ Catmull–Rom animation curve through the keys",
        "implemented", reference=splines.catmull_rom,
        functions=("fgraphics.splines.catmull_rom", "fgraphics.splines.catmull_rom_derivative",
                   "fgraphics.splines.catmull_rom_segments", "fgraphics.splines.c1_jumps",
                   "fgraphics.splines.constant_speed_samples"),
        cases=_keys_cases, tolerance=_ROUNDING, oracles=(_scipy(scipy_splines.catmull_rom),),
    ),
    Derivation(
        "sec-3.2-bezier-curves", "§3.2", "Bézier animation curves (de Casteljau)", "implemented",
        reference=splines.bezier, functions=("fgraphics.splines.bezier", "fgraphics.splines.bezier_derivative"),
        cases=_bezier_cases, tolerance=_ROUNDING,
        oracles=(_scipy(scipy_splines.bezier, 1e-12, "Bernstein basis (scipy BPoly) vs de Casteljau: rounding"),),
    ),
    Derivation(
        "sec-3.2-keyframed-rotations", "§3.2", "Keyframed rotations: slerp between consecutive keys",
        "implemented", reference=splines.keyframed_rotation, cases=_rotation_key_cases, tolerance=_ROUNDING,
        oracles=(Oracle("scipy", scipy_splines.same_sign_as(scipy_splines.keyframed_rotation),
                        Tolerance(1e-12, "scipy's Slerp through rotation vectors: rounding"),
                        requires=("scipy.spatial.transform",)),),
    ),
    planned("def-3.2.2", "Definition 3.2.2", "Rigging", "planned: the deformation issue (forward kinematics)"),
)
