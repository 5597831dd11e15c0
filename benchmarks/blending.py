"""slerp: 10⁶ pairs of unit quaternions (Notes §3.5.2) — anchor numpy-quaternion, (r₂r₁⁻¹)^τ r₁ by its ufuncs.
dqs_skinning: 10⁵ vertices with 4 (and 32) bones each (§3.5.3) — anchor ``igl.dqs`` of libigl 2.5.1 (libigl 2.6
has no binding; 2.5.1 runs in its own environment, ``make igl251``, timed inside that process), beside linear
blend skinning with libigl 2.6's ``lbs_matrix`` (the cheaper, artefact-prone alternative)."""

import numpy as np

from fgraphics import blending, dualquat, fast, quaternion
from fgraphics.fast import blending as fast_blending

from fgraphics.oracles.libigl import dqs as libigl_dqs

from . import Benchmark, Implementation, requires

PAIRS = 1_000_000
VERTICES = 100_000


def setup_slerp():
    rng = np.random.default_rng(0)
    r1, r2 = (quaternion.normalize(rng.normal(size=(PAIRS, 4))) for _ in range(2))
    return r1, r2, rng.random(PAIRS)


def _slerp_numpy_quaternion(r1, r2, tau):
    """(r₂r₁⁻¹)^τ r₁ with numpy-quaternion's exp/log ufuncs (its ``slerp_evaluate`` takes one pair at a time)."""
    import quaternion as npq

    r2 = np.where((np.sum(r1 * r2, -1) < 0)[:, None], -r2, r2)  # the same shortest-path rule
    a, b = npq.from_float_array(r1), npq.from_float_array(r2)
    return npq.as_float_array(np.exp(tau * np.log(b * np.conjugate(a))) * a)


def setup_skinning(bones: int, vertices: int = VERTICES):
    def setup():
        rng = np.random.default_rng(1)
        sigmas = dualquat.dualquat_from_rotation_translation(quaternion.normalize(rng.normal(size=(bones, 4))),
                                                            rng.normal(size=(bones, 3)))
        w = rng.random((vertices, bones)) ** 4
        return rng.normal(size=(vertices, 3)), w / w.sum(axis=1, keepdims=True), sigmas

    return setup


def _igl251_available():
    why = libigl_dqs.unavailable()
    return (why is None, why or "")


def _lbs_libigl(vertices, weights, sigmas):
    import igl

    T = dualquat.matrix_from_dualquat(sigmas)
    stack = np.concatenate([Tj[:3, :4].T for Tj in T], axis=0)
    return igl.lbs_matrix(vertices, weights) @ stack


def _lbs_ours(vertices, weights, sigmas):
    return blending.linear_blend_skinning(vertices, weights, dualquat.matrix_from_dualquat(sigmas))


def _skinning(bones: int) -> Benchmark:
    return Benchmark(
        f"dqs_skinning_{bones}_bones", VERTICES, setup_skinning(bones),
        (
            Implementation("libigl-2.5.1 dqs", "anchor", libigl_dqs.dqs, _igl251_available,
                           timed=lambda V, W, S: libigl_dqs.dqs_seconds(V, W, S, repeats=5)),
            Implementation("libigl lbs", "anchor", _lbs_libigl, requires("igl")),
            Implementation("fgraphics", "ours", blending.dual_quaternion_skinning),
            Implementation("fgraphics.fast", "ours", fast_blending.dual_quaternion_skinning, fast.available),
            Implementation("fgraphics[lbs]", "ours", _lbs_ours),
        ),
        "DQS (ours) against igl.dqs (libigl 2.5.1) and LBS (libigl) on the same weights",
        repeats=5,  # igl.dqs is the median of 5 back-to-back calls in its process: ours are timed alike
    )


BENCHMARKS = (
    Benchmark(
        "slerp", PAIRS, setup_slerp,
        (
            Implementation("numpy-quaternion", "anchor", _slerp_numpy_quaternion, requires("quaternion")),
            Implementation("fgraphics", "ours", blending.slerp),
            Implementation("fgraphics.fast", "ours", fast_blending.slerp, fast.available),
        ),
        "Slerp(τ; r1, r2), one τ per pair",
    ),
    _skinning(4),
    _skinning(32),
)
