"""Registry, chapter 3.5 (and §3.1.1): blending rigid transformations and skinning."""

from __future__ import annotations

import numpy as np

from .. import blending, dualquat, quaternion, rigid
from ..fast import blending as fast_blending
from ..oracles.libigl import skinning as libigl_skinning
from ..oracles import numpy_quaternion
from ..oracles.pytransform3d import rotations as pytransform3d_rotations
from ..oracles.pytransform3d import transformations as pytransform3d_transformations
from ..oracles.scipy import blending as scipy_blending
from ..oracles.sympy import blending as sympy_blending
from ..oracles.libigl import dqs as libigl_dqs
from ..oracles.scipy import registration as scipy_registration
from .core import Case, Derivation, Oracle, Tolerance
from .rotations import random_quaternions, random_rigid

_ROUNDING = Tolerance(1e-12, "float64 rounding of the same blend computed independently")
_FAST = Tolerance(1e-12, "drjit float64 kernels of the same formulas: rounding only")
_TAUS = (0.0, 0.25, 0.5, 1.0)


def _oracle(name, function, requires, value=1e-12, reason="float64 rounding; independent implementation",
            domain=None):
    return Oracle(name, function, Tolerance(value, reason), requires=requires, domain=domain)


def _rigid_cases(n: int = 20, seed: int = 0) -> list[Case]:
    """Motions in 3-D (single, batched) and 2-D; a reflection and a scaled rotation, which are not rigid motions."""
    rng = np.random.default_rng(seed)
    out = []
    for i in range(n):
        r = quaternion.matrix_from_quaternion(random_quaternions(rng, 1, True)[0])
        out.append(Case(f"random motion #{i}", {"R": r, "t": rng.normal(size=3),
                                                 "points": rng.normal(size=(int(rng.integers(1, 6)), 3))}))
    batch = quaternion.matrix_from_quaternion(random_quaternions(rng, 4, True))
    out.append(Case("batch of 4 motions, one point each", {"R": batch, "t": rng.normal(size=(4, 3)),
                                                           "points": rng.normal(size=(4, 3))}))
    c, s = np.cos(0.7), np.sin(0.7)
    out.append(Case("2-D rotation by 0.7", {"R": np.array([[c, -s], [s, c]]), "t": np.array([1.0, -2.0]),
                                             "points": rng.normal(size=(3, 2))}))
    out.append(Case("reflection (det −1)", {"R": np.diag([1.0, 1.0, -1.0]), "t": np.zeros(3),
                                            "points": np.ones((1, 3))}, undefined=True))
    out.append(Case("scaled rotation", {"R": 2 * np.eye(3), "t": np.zeros(3), "points": np.ones((1, 3))},
                    undefined=True))
    return out


def _proper_3d(case: Case) -> bool:
    return not case.undefined and np.shape(case.inputs["R"]) == (3, 3)


def _pairs(n: int, seed: int, unit_keys, near) -> list[tuple[str, np.ndarray, np.ndarray]]:
    """Named key pairs at the limits (identical, antipodal, ``near(a)``) and random pairs (both hemispheres)."""
    rng = np.random.default_rng(seed)
    a = unit_keys(rng)
    out = [("identical keys", a, a.copy()), ("antipodal keys (the same rotation)", a, -a),
           ("keys 2e-9 apart", a, near(a))]
    out += [(f"random pair #{i}", unit_keys(rng), unit_keys(rng)) for i in range(n)]
    return out


def _rotation_key(rng):
    return random_quaternions(rng, 1, True)[0]


def _near_rotation(r):
    return quaternion.multiply(r, quaternion.quaternion_from_axis_angle([1.0, 2, 3], 2e-9))


def _near_rigid(s):
    step = dualquat.dualquat_from_rotation_translation(quaternion.quaternion_from_axis_angle([1.0, 2, 3], 2e-9),
                                                       [1e-9, 0, 0])
    return dualquat.multiply(s, step)


def _slerp_cases(n: int = 20, seed: int = 0) -> list[Case]:
    out = []
    for name, r1, r2 in _pairs(n, seed, _rotation_key, _near_rotation):
        for tau in _TAUS:
            out.append(Case(f"{name}, τ = {tau}", {"r1": r1, "r2": r2, "tau": tau}))
    r1, r2 = _pairs(1, seed + 1, _rotation_key, _near_rotation)[-1][1:]
    out.append(Case("random pair at 7 values of τ", {"r1": r1, "r2": r2, "tau": np.linspace(0, 1, 7)}))
    return out


def _naive_cases(n: int = 20, seed: int = 0) -> list[Case]:
    """Single τ (scipy's geometric_slerp is called per case); no antipodal axes (undefined, tested apart)."""
    return [c for c in _slerp_cases(n, seed) if np.ndim(c.inputs["tau"]) == 0 and "antipodal" not in c.name]


def _rigid_key(rng):
    return random_rigid(rng)


def _dq_pair_cases(n: int = 20, seed: int = 0) -> list[Case]:
    out = []
    for name, s1, s2 in _pairs(n, seed, _rigid_key, _near_rigid):
        for tau in _TAUS:
            out.append(Case(f"{name}, τ = {tau}", {"sigma1": s1, "sigma2": s2, "tau": tau}))
    return out


def _weights(rng, shape):
    w = rng.random(shape) ** 2
    return w / w.sum(axis=-1, keepdims=True)


def _qlb_cases(n: int = 20, seed: int = 0) -> list[Case]:
    rng = np.random.default_rng(seed)
    out = [Case("one key with weight 1", {"weights": np.array([1.0, 0.0]),
                                          "rotations": random_quaternions(rng, 2, True)})]
    out += [Case(f"{k} random keys #{i}", {"weights": _weights(rng, k), "rotations": random_quaternions(rng, k, True)})
            for i in range(n) for k in (2 + i % 4,)]
    return out


def _matrix_cases(n: int = 20, seed: int = 0) -> list[Case]:
    rng = np.random.default_rng(seed)
    out = []
    for i in range(n + 1):
        k = 2 + i % 3
        T = dualquat.matrix_from_dualquat(random_rigid(rng, k))
        out.append(Case(f"{k} rigid keys #{i}", {"weights": _weights(rng, k), "matrices": T}))
    return out


def _skinning_cases(dual: bool):
    def cases(n: int = 20, seed: int = 0) -> list[Case]:
        rng = np.random.default_rng(seed)
        out = []
        for i in range(max(5, n // 4)):
            bones = 2 + i % 3
            sigmas = random_rigid(rng, bones)
            inputs = {"vertices": rng.normal(size=(25, 3)), "weights": _weights(rng, (25, bones))}
            inputs["sigmas" if dual else "transforms"] = sigmas if dual else dualquat.matrix_from_dualquat(sigmas)
            out.append(Case(f"25 vertices, {bones} bones #{i}", inputs))
        if dual:
            for i in range(2):  # rotations of at most 80°: every pair of bones in one hemisphere (libigl's domain)
                axes = rng.normal(size=(3 + i, 3))
                r = quaternion.quaternion_from_axis_angle(axes, rng.uniform(0, np.radians(80), 3 + i))
                sigmas = dualquat.dualquat_from_rotation_translation(r, rng.normal(size=(3 + i, 3)))
                out.append(Case(f"25 vertices, {3 + i} bones within 80° of the rest pose #{i}",
                                {"vertices": rng.normal(size=(25, 3)), "weights": _weights(rng, (25, 3 + i)),
                                 "sigmas": sigmas}))
        return out

    return cases


_SCIPY, _PT3D, _NPQ = ("scipy.spatial.transform",), ("pytransform3d.transformations",), ("quaternion",)

DERIVATIONS = (
    Derivation(
        "def-3.1.1", "Definition 3.1.1", "Rigid-body transformation T(x) = R x + t (proper: det R = +1)",
        "implemented", reference=rigid.apply,
        functions=("fgraphics.rigid.apply", "fgraphics.rigid.check_rigid", "fgraphics.rigid.compose",
                   "fgraphics.rigid.inverse", "fgraphics.rigid.homogeneous", "fgraphics.rigid.from_homogeneous"),
        cases=_rigid_cases, tolerance=_ROUNDING,
        oracles=(_oracle("scipy", scipy_registration.apply, ("scipy",), 1e-13, "RigidTransform.apply: rounding", _proper_3d),
                 _oracle("pytransform3d", pytransform3d_transformations.apply, ("pytransform3d",), 1e-13,
                         "homogeneous 4 × 4 product: rounding", _proper_3d)),
    ),
    Derivation(
        "sec-3.5.1-matrix-blending", "§3.5.1", "Homogeneous matrix blending Σ wᵢTᵢ", "implemented",
        reference=blending.matrix_blend,
        functions=("fgraphics.blending.matrix_blend", "fgraphics.blending.rigidity_defect"),
        cases=_matrix_cases, tolerance=_ROUNDING,
        oracles=(_oracle("sympy", sympy_blending.matrix_blend, ("sympy",), 1e-14, "exact rational arithmetic"),),
    ),
    Derivation(
        "sec-3.5.1-linear-blend-skinning", "§3.5.1", "Linear blend skinning", "implemented",
        reference=blending.linear_blend_skinning, cases=_skinning_cases(False), tolerance=_ROUNDING,
        oracles=(_oracle("libigl", libigl_skinning.lbs, ("igl",)),),
    ),
    Derivation(
        "sec-3.5.2-naive-interpolation", "§3.5.2", "Naive axis–angle interpolation", "implemented",
        reference=blending.naive_interpolation, cases=_naive_cases,
        tolerance=Tolerance(1e-9, "the axis of a key 2e-9 from another is conditioned like 1/θ"),
        oracles=(_oracle("scipy", scipy_blending.naive, ("scipy.spatial",), 1e-9,
                         "geometric_slerp on S²; axes of nearly equal keys are ill-conditioned"),),
    ),
    Derivation(
        "sec-3.5.2-slerp", "§3.5.2", "Slerp (sin form and power form, shortest path)", "implemented",
        reference=blending.slerp, functions=("fgraphics.blending.slerp", "fgraphics.blending.slerp_power"),
        cases=_slerp_cases, tolerance=_ROUNDING, fast=fast_blending.slerp, fast_tolerance=_FAST,
        oracles=(_oracle("scipy", scipy_blending.slerp, _SCIPY),
                 _oracle("pytransform3d", pytransform3d_rotations.slerp, ("pytransform3d.rotations",)),
                 _oracle("numpy-quaternion", numpy_quaternion.slerp, _NPQ)),
    ),
    Derivation(
        "sec-3.5.2-qlb", "§3.5.2", "Quaternion linear blending (normalised)", "implemented",
        reference=blending.qlb, cases=_qlb_cases, tolerance=_ROUNDING,
        oracles=(_oracle("numpy-quaternion", numpy_quaternion.qlb, _NPQ),),
    ),
    Derivation(
        "sec-3.5.3-sclerp", "§3.5.3", "Screw linear interpolation (ScLERP)", "implemented",
        reference=blending.sclerp, cases=_dq_pair_cases,
        tolerance=Tolerance(1e-9, "through the screw parameters; cot(θ/2) near θ = 0"),
        oracles=(_oracle("pytransform3d", pytransform3d_transformations.sclerp, _PT3D, 1e-9,
                         "pytransform3d goes through (q, s, h, θ): rounding grows as θ → 0"),),
    ),
    Derivation(
        "sec-3.5.3-dlb", "§3.5.3", "Dual quaternion linear blending (dual-number norm)", "implemented",
        reference=blending.dlb, functions=("fgraphics.blending.dlb", "fgraphics.blending.dlb_n"),
        cases=_dq_pair_cases, tolerance=_ROUNDING,
        oracles=(_oracle("pytransform3d", pytransform3d_transformations.dlb, _PT3D),),
    ),
    Derivation(
        "sec-3.5.3-dual-quaternion-skinning", "§3.5.3", "Dual quaternion skinning", "implemented",
        reference=blending.dual_quaternion_skinning, cases=_skinning_cases(True), tolerance=_ROUNDING,
        fast=fast_blending.dual_quaternion_skinning, fast_tolerance=_FAST,
        oracles=(_oracle("pytransform3d", pytransform3d_transformations.dqs, _PT3D),
                 Oracle("libigl-2.5.1", libigl_dqs.dqs_case,
                        Tolerance(1e-12, "igl.dqs in its own environment (float64, no hemisphere flips): rounding"),
                        domain=libigl_dqs.one_hemisphere, needs=libigl_dqs.unavailable)),
    ),
)
