"""Case families for §3.5 and §3.1.1: rigid transforms (proper, improper, 2-D), key pairs for slerp, ScLERP and DLB
(near and antipodal keys), weighted key sets for QLB and matrix blending, and skinned meshes for LBS and DQS."""

from __future__ import annotations

import numpy as np

from ... import dualquat, quaternion
from ..core import Case
from .dualquat import random_rigid
from .quaternion import random_quaternions

TAUS = (0.0, 0.25, 0.5, 1.0)


def rigid_cases(n: int = 20, seed: int = 0) -> list[Case]:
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


def pairs(n: int, seed: int, unit_keys, near) -> list[tuple[str, np.ndarray, np.ndarray]]:
    """Named key pairs at the limits (identical, antipodal, ``near(a)``) and random pairs (both hemispheres)."""
    rng = np.random.default_rng(seed)
    a = unit_keys(rng)
    out = [("identical keys", a, a.copy()), ("antipodal keys (the same rotation)", a, -a),
           ("keys 2e-9 apart", a, near(a))]
    out += [(f"random pair #{i}", unit_keys(rng), unit_keys(rng)) for i in range(n)]
    return out


def rotation_key(rng):
    return random_quaternions(rng, 1, True)[0]


def near_rotation(r):
    return quaternion.multiply(r, quaternion.quaternion_from_axis_angle([1.0, 2, 3], 2e-9))


def near_rigid(s):
    step = dualquat.dualquat_from_rotation_translation(quaternion.quaternion_from_axis_angle([1.0, 2, 3], 2e-9),
                                                       [1e-9, 0, 0])
    return dualquat.multiply(s, step)


def slerp_cases(n: int = 20, seed: int = 0) -> list[Case]:
    out = []
    for name, r1, r2 in pairs(n, seed, rotation_key, near_rotation):
        for tau in TAUS:
            out.append(Case(f"{name}, τ = {tau}", {"r1": r1, "r2": r2, "tau": tau}))
    r1, r2 = pairs(1, seed + 1, rotation_key, near_rotation)[-1][1:]
    out.append(Case("random pair at 7 values of τ", {"r1": r1, "r2": r2, "tau": np.linspace(0, 1, 7)}))
    return out


def naive_cases(n: int = 20, seed: int = 0) -> list[Case]:
    """Single τ (scipy's geometric_slerp is called per case); no antipodal axes (undefined, tested apart)."""
    return [c for c in slerp_cases(n, seed) if np.ndim(c.inputs["tau"]) == 0 and "antipodal" not in c.name]


def rigid_key(rng):
    return random_rigid(rng)


def dq_pair_cases(n: int = 20, seed: int = 0) -> list[Case]:
    out = []
    for name, s1, s2 in pairs(n, seed, rigid_key, near_rigid):
        for tau in TAUS:
            out.append(Case(f"{name}, τ = {tau}", {"sigma1": s1, "sigma2": s2, "tau": tau}))
    return out


def weights(rng, shape):
    w = rng.random(shape) ** 2
    return w / w.sum(axis=-1, keepdims=True)


def qlb_cases(n: int = 20, seed: int = 0) -> list[Case]:
    rng = np.random.default_rng(seed)
    out = [Case("one key with weight 1", {"weights": np.array([1.0, 0.0]),
                                          "rotations": random_quaternions(rng, 2, True)})]
    out += [Case(f"{k} random keys #{i}", {"weights": weights(rng, k), "rotations": random_quaternions(rng, k, True)})
            for i in range(n) for k in (2 + i % 4,)]
    return out


def matrix_cases(n: int = 20, seed: int = 0) -> list[Case]:
    rng = np.random.default_rng(seed)
    out = []
    for i in range(n + 1):
        k = 2 + i % 3
        T = dualquat.matrix_from_dualquat(random_rigid(rng, k))
        out.append(Case(f"{k} rigid keys #{i}", {"weights": weights(rng, k), "matrices": T}))
    return out


def _skinned(n: int, seed: int, *, dual: bool) -> list[Case]:
    rng = np.random.default_rng(seed)
    out = []
    for i in range(max(5, n // 4)):
        bones = 2 + i % 3
        sigmas = random_rigid(rng, bones)
        inputs = {"vertices": rng.normal(size=(25, 3)), "weights": weights(rng, (25, bones))}
        inputs["sigmas" if dual else "transforms"] = sigmas if dual else dualquat.matrix_from_dualquat(sigmas)
        out.append(Case(f"25 vertices, {bones} bones #{i}", inputs))
    if dual:
        for i in range(2):  # rotations of at most 80°: every pair of bones in one hemisphere (libigl's domain)
            axes = rng.normal(size=(3 + i, 3))
            r = quaternion.quaternion_from_axis_angle(axes, rng.uniform(0, np.radians(80), 3 + i))
            sigmas = dualquat.dualquat_from_rotation_translation(r, rng.normal(size=(3 + i, 3)))
            out.append(Case(f"25 vertices, {3 + i} bones within 80° of the rest pose #{i}",
                            {"vertices": rng.normal(size=(25, 3)), "weights": weights(rng, (25, 3 + i)),
                             "sigmas": sigmas}))
    return out


def linear_blend_skinning_cases(n: int = 20, seed: int = 0) -> list[Case]:
    """Skinned meshes (25 vertices, 2–4 bones, random convex weights) with the bones as 4 × 4 matrices."""
    return _skinned(n, seed, dual=False)


def dual_quaternion_skinning_cases(n: int = 20, seed: int = 0) -> list[Case]:
    """The same skinned meshes with the bones as unit dual quaternions, plus poses within 80° of the rest pose
    (every pair of bones in one hemisphere: libigl's domain)."""
    return _skinned(n, seed, dual=True)
