"""Registry, chapters 3.0–3.2: animation, deformation, keyframing and rigging."""

from __future__ import annotations

import numpy as np

from .. import animation, deformation, kinematics, splines
from ..fast import deformation as fast_deformation
from ..oracles.closed_form import deformation as closed_form_deformation
from ..oracles import in_house
from ..oracles.pytransform3d import transformations as pytransform3d_transformations
from ..oracles.scipy import deformation as scipy_deformation
from ..oracles.scipy import splines as scipy_splines
from . import answers
from .core import Case, Derivation, Oracle, Tolerance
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


def _skeleton_cases(n: int = 20, seed: int = 0) -> list[Case]:
    """Chains, trees and forests with random joint rotations and offsets; a cycle and a reflection (undefined)."""
    rng = np.random.default_rng(seed)
    shapes = {"a chain of 4": [-1, 0, 1, 2], "a tree (spine and two arms)": [-1, 0, 1, 1, 2, 3],
              "joints listed children first": [2, 2, -1, 0], "a forest of two roots": [-1, 0, -1, 2, 3]}
    out = []
    for i in range(max(1, n // 4)):
        for name, parents in shapes.items():
            k = len(parents)
            local = kinematics.local_transforms(rng.normal(size=(k, 3)), random_quaternions(rng, k, True))
            out.append(Case(f"{name} #{i}", {"parents": np.array(parents), "local": local}))
    eye = np.stack([np.eye(4)] * 3)
    out.append(Case("a cycle 0 → 1 → 2 → 0", {"parents": np.array([2, 0, 1]), "local": eye}, undefined=True))
    mirror = eye.copy()
    mirror[1, 2, 2] = -1.0
    out.append(Case("a reflection as a joint transform", {"parents": np.array([-1, 0, 1]), "local": mirror},
                    undefined=True))
    return out


def _animation_cases(n: int = 20, seed: int = 0) -> list[Case]:
    """Chains of 2 and 3 joints with random key rotations (both hemispheres) at 3–4 key times, vertices blended over
    the joints with random convex weights (a few rigidly on one joint), frames at and between the keys, DQS and
    LBS — which differ wherever a vertex has several joints; a cyclic skeleton (undefined)."""
    rng = np.random.default_rng(seed)
    out = []
    for i in range(max(4, n // 4)):
        parents = [-1, 0] if i % 2 == 0 else [-1, 0, 1]
        k, n_keys = len(parents), 3 + i % 2
        times = np.sort(rng.uniform(0, 2, n_keys))
        times[0], times[-1] = 0.0, 2.0
        keys = random_quaternions(rng, n_keys * k, True).reshape(n_keys, k, 4)
        X = rng.normal(size=(12, 3))
        weights = rng.dirichlet(np.ones(k), len(X))
        weights[:3] = np.eye(k)[rng.integers(0, k, 3)]  # some vertices on one joint only
        out.append(Case(f"a chain of {k}, {n_keys} keys, {'dqs' if i % 4 < 2 else 'lbs'} #{i}", {
            "times": times, "keys": keys, "vertices": X, "weights": weights, "parents": np.array(parents),
            "offsets": rng.normal(size=(k, 3)), "frame_times": np.r_[times, rng.uniform(0, 2, 5)],
            "method": "dqs" if i % 4 < 2 else "lbs"}))
    bad = dict(out[0].inputs, parents=np.array([1, 0]))
    out.append(Case("a cyclic skeleton", bad, undefined=True))
    return out


def _animate_skinned(times, keys, vertices, weights, parents, offsets, frame_times, method="dqs"):
    """The loop of Def 3.0.1 on a skinned mesh: keyframed joint rotations → SkinnedMesh → frames."""
    model = animation.SkinnedMesh(vertices, weights, parents, offsets, method=method)
    return animation.animate(animation.keyframed_joint_rotations(times, keys), model, frame_times)


def _ffd_cases(n: int = 20, seed: int = 0) -> list[Case]:
    """A sheared box, random moved lattices of several degrees, points inside; a point outside (undefined)."""
    rng = np.random.default_rng(seed)
    box = {"origin": np.array([-1.0, 0.5, 0.0]), "S": np.array([2.0, 0.0, 0.3]), "T": np.array([0.2, 1.5, 0.0]),
           "U": np.array([0.0, 0.1, 1.0])}
    M = np.stack([box["S"], box["T"], box["U"]], -1)
    out = []
    for i in range(max(4, n // 4)):
        degrees = (1 + i % 3, 2, 3 - i % 2)
        lattice = deformation.ffd_lattice(**box, degrees=degrees)
        moved = lattice + rng.normal(scale=0.2, size=lattice.shape) * (i > 0)
        points = box["origin"] + rng.uniform(0, 1, (7, 3)) @ M.T
        label = "the rest lattice (identity)" if i == 0 else f"a moved lattice of degrees {degrees} #{i}"
        out.append(Case(label, {"points": points, "lattice": moved, **box}))
    lattice = deformation.ffd_lattice(**box)
    out.append(Case("a point outside the box", {"points": box["origin"] - 1.0, "lattice": lattice, **box},
                    undefined=True))
    return out


def _spring_cases(n: int = 20, seed: int = 0) -> list[Case]:
    """A stretched triangle of springs, undamped and damped: 1000 symplectic steps of h = 1e-4, and 300 implicit
    (backward Euler) ones; a zero mass (undefined)."""
    rng = np.random.default_rng(seed)
    out = []
    for i in range(max(2, n // 5)):
        x = np.array([[0.0, 0, 0], [1.0, 0, 0], [0.5, 0.8, 0]]) + rng.normal(scale=0.1, size=(3, 3))
        out.append(Case(f"a stretched triangle #{i}", {
            "x": x, "velocity": rng.normal(scale=0.2, size=(3, 3)), "masses": rng.uniform(0.5, 2, 3),
            "springs": np.array([[0, 1], [1, 2], [2, 0]]), "stiffness": rng.uniform(1, 5, 3), "rest": np.ones(3),
            "dt": 1e-4, "steps": 1000, "damping": 0.1 * (i % 2)}))
    for i in range(2):
        x = np.array([[0.0, 0, 0], [1.0, 0, 0], [0.5, 0.8, 0]]) + rng.normal(scale=0.1, size=(3, 3))
        out.append(Case(f"a stretched triangle, implicit Euler #{i}", {
            "x": x, "velocity": rng.normal(scale=0.2, size=(3, 3)), "masses": rng.uniform(0.5, 2, 3),
            "springs": np.array([[0, 1], [1, 2], [2, 0]]), "stiffness": rng.uniform(1, 5, 3), "rest": np.ones(3),
            "dt": 1e-4, "steps": 300, "damping": 0.1 * i, "method": "implicit"}))
    massless = {"x": np.eye(3), "velocity": np.zeros((3, 3)), "masses": np.array([1.0, 0, 1]),
                "springs": np.array([[0, 1]]), "stiffness": 1.0, "rest": 1.0, "dt": 1e-3, "steps": 2}
    out.append(Case("a massless particle", massless, undefined=True))
    return out


def _simulate(x, velocity, masses, springs, stiffness, rest, dt, steps, damping=0.0, method="symplectic"):
    return deformation.mass_spring_simulate(x, velocity, masses, springs, stiffness, rest, dt, steps,
                                            damping=damping, method=method)[0][-1]


def _mvc_cases(n: int = 20, seed: int = 0) -> list[Case]:
    """Convex cages (a pentagon, a random convex polygon) with points inside; a point on an edge and at a vertex;
    a degenerate cage (undefined)."""
    rng = np.random.default_rng(seed)
    pentagon = np.array([[0.0, 0], [2, 0], [2, 1], [1, 2], [0, 1]])
    out = [Case("pentagon, points inside", {"cage": pentagon, "points": rng.uniform([0.2, 0.2], [1.8, 0.9], (6, 2))}),
           Case("pentagon, a point on an edge and one at a vertex",
                {"cage": pentagon, "points": np.array([[1.0, 0.0], [2.0, 1.0]])})]
    for i in range(max(3, n // 5)):
        angles = np.sort(rng.uniform(0, 2 * np.pi, 7))
        cage = np.stack([np.cos(angles), np.sin(angles)], -1) * rng.uniform(1, 2)
        inside = rng.dirichlet(np.ones(7), 5) @ cage  # convex combinations of the vertices: inside
        out.append(Case(f"random convex heptagon #{i}", {"cage": cage, "points": inside}))
    out.append(Case("a cage of two points", {"cage": np.array([[0.0, 0], [1, 0]]), "points": np.array([0.5, 0.5])},
                    undefined=True))
    return out


def octahedron() -> tuple[np.ndarray, np.ndarray]:
    """The regular octahedron ±x̂, ±ŷ, ±ẑ with outward faces: at its centre every 3-D mean value coordinate is 1/6
    by symmetry."""
    V = np.array([[1.0, 0, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 0], [0, 0, 1], [0, 0, -1]])
    F = np.array([[0, 2, 4], [2, 1, 4], [1, 3, 4], [3, 0, 4], [2, 0, 5], [1, 2, 5], [3, 1, 5], [0, 3, 5]])
    return V, F


def _mvc_3d_cases(n: int = 20, seed: int = 0) -> list[Case]:
    """Closed cages — the octahedron (centre: 1/6 each), a cube, a coarse sphere, a torus (non-convex) — with
    points inside and outside (0.15 or more from the cage, where the quadrature oracle converges); points at a
    vertex, on a face and on an edge (the reference's limits; no oracle); an open cage (undefined)."""
    from ..mesh import generate

    rng = np.random.default_rng(seed)
    octa = octahedron()
    cube = generate.cube(1.0)
    sphere = generate.uv_sphere(1.0, 6, 10)
    torus = generate.torus(2.0, 0.8, 10, 6)
    out = [Case("octahedron, its centre", {"V": octa[0], "F": octa[1], "points": np.zeros(3)}),
           Case("cube, a vertex, a face point and an edge point",
                {"V": cube[0], "F": cube[1], "points": np.array([cube[0][3], [0.2, 0.3, 1.0], [1.0, 1.0, 0.3]])}),
           Case("torus: in the tube, in the hole, outside",
                {"V": torus[0], "F": torus[1], "points": np.array([[2.0, 0, 0], [0, 2.1, 0.1], [0, 0, 0],
                                                                   [3.5, 1, 0.5]])})]
    for i in range(max(1, n // 5)):
        X = rng.uniform(-1.6, 1.6, (40, 3))
        X = X[np.abs(np.abs(X).max(axis=1) - 1) > 0.15][:6]  # at least 0.15 from the surface (the quadrature's need)
        out.append(Case(f"cube, random points inside and outside #{i}", {"V": cube[0], "F": cube[1], "points": X}))
        out.append(Case(f"coarse sphere, random points inside #{i}",
                        {"V": sphere[0], "F": sphere[1], "points": rng.uniform(-0.55, 0.55, (6, 3))}))
    out.append(Case("an open cage (one face removed)", {"V": cube[0], "F": cube[1][1:], "points": np.zeros(3)},
                    undefined=True))
    return out


def _mvc_3d(V, F, points):
    return deformation.mean_value_coordinates_3d(V, F, points)


def _off_cage(case: Case) -> bool:
    """The quadrature's domain: points off the cage (its kernel is singular on it)."""
    return not case.undefined and "vertex" not in case.name


def _scipy(function, value=1e-12, reason="float64 rounding; scipy's own construction"):
    return Oracle("scipy", function, Tolerance(value, reason), requires=("scipy.interpolate",))


DERIVATIONS = (
    Derivation("def-3.0.1", "Definition 3.0.1", "Animation: a keyframed state q(t) driving a model p = f(q)",
               "implemented", reference=_animate_skinned,
               functions=("fgraphics.animation.animate", "fgraphics.animation.keyframed_joint_rotations",
                          "fgraphics.animation.keyframed_positions", "fgraphics.animation.SkinnedMesh",
                          "fgraphics.animation.CageMesh"),
               cases=_animation_cases, tolerance=Tolerance(1e-12, "slerps and products of rigid motions: rounding"),
               oracles=(Oracle("scipy", scipy_deformation.animation,
                               Tolerance(1e-10, "scipy's Slerp (via rotation vectors) and Rotation composition: "
                                               "rounding, measured ≤ 1e-14"), ("scipy", "pytransform3d"),
                               domain=lambda c: not c.undefined),)),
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
    Derivation("sec-3.1-free-form-deformation", "§3.1", "Free-form deformation by a trivariate Bernstein lattice",
               "implemented", reference=deformation.ffd_deform,
               functions=("fgraphics.deformation.ffd_deform", "fgraphics.deformation.ffd_coordinates",
                          "fgraphics.deformation.ffd_lattice"),
               cases=_ffd_cases, tolerance=Tolerance(1e-12, "a tensor-product Bernstein sum: rounding"),
               oracles=(Oracle("de-casteljau", closed_form_deformation.ffd_de_casteljau,
                               Tolerance(1e-12, "repeated linear interpolation of the same lattice: rounding"),
                               domain=lambda c: not c.undefined),
                        Oracle("scipy", scipy_deformation.ffd,
                               Tolerance(1e-12, "scipy's BPoly Bernstein basis, tensor-contracted: rounding"),
                               ("scipy.interpolate",), domain=lambda c: not c.undefined))),
    Derivation("sec-3.1-cage-deformation", "§3.1", "Cage-based deformation with 2-D mean value coordinates",
               "implemented", reference=deformation.mean_value_coordinates,
               functions=("fgraphics.deformation.mean_value_coordinates", "fgraphics.deformation.cage_deform",
                          "fgraphics.deformation.check_polygon"),
               cases=_mvc_cases, tolerance=Tolerance(1e-12, "tangents of half angles: rounding"),
               oracles=(Oracle("quadrature", closed_form_deformation.mvc_quadrature,
                               Tolerance(1e-6, "the defining integral over 2·10⁵ directions by the midpoint rule: "
                                               "O(N⁻²) away from the cage, measured 4e-10"),
                               domain=lambda c: not c.undefined and "edge" not in c.name),)),
    Derivation("sec-3.1-cage-deformation-3d", "§3.1",
               "Cage-based deformation with 3-D mean value coordinates (closed triangle cages)", "implemented",
               reference=_mvc_3d, public=deformation.mean_value_coordinates_3d,
               functions=("fgraphics.deformation.mean_value_coordinates_3d", "fgraphics.deformation.check_cage",
                          "fgraphics.deformation.cage_deform"),
               cases=_mvc_3d_cases, tolerance=Tolerance(1e-12, "arcsines and sines of the same angles: rounding"),
               fast=fast_deformation.mean_value_coordinates_3d,
               fast_tolerance=Tolerance(1e-10, "the same float64 closed forms summed in another order; the form "
                                               "divides by sᵢ, small near a face's plane (measured ≤ 2e-10 for "
                                               "points outside a 1k-face sphere, 1e-14 inside)"),
               oracles=(Oracle("quadrature", closed_form_deformation.mvc_3d_quadrature,
                               Tolerance(1e-9, "the area form by 160² (faces nearer than 1.5 diameters) or 48² "
                                               "Gauss–Legendre nodes per face: spectral away from the cage "
                                               "(measured ≤ 1e-12; 128² leaves 1e-10 at 0.085 from a face)"),
                               domain=_off_cage),)),
    Derivation("sec-3.1-mass-spring", "§3.1", "Elastic deformation: a mass–spring system (Hooke's law, damping)",
               "implemented", reference=_simulate, public=deformation.mass_spring_simulate,
               answer=answers.last_positions,
               functions=("fgraphics.deformation.mass_spring_step", "fgraphics.deformation.spring_forces",
                          "fgraphics.deformation.spring_energy", "fgraphics.deformation.spring_jacobians",
                          "fgraphics.deformation.mass_spring_simulate", "fgraphics.deformation.stability_limit"),
               cases=_spring_cases, tolerance=Tolerance(1e-12, "the same steps: rounding"),
               oracles=(Oracle("scipy", scipy_deformation.mass_spring_ivp,
                               Tolerance(1e-4, "symplectic and backward Euler are first order: h = 1e-4 over "
                                               "T ≤ 0.1 leaves a global error O(hT) ≤ 1e-5 (measured 8e-6)"),
                               ("scipy",),
                               domain=lambda c: not c.undefined),)),
    Derivation("def-3.2.2", "Definition 3.2.2", "Rigging: the joint hierarchy's world and skinning transforms",
               "implemented", reference=kinematics.world_transforms,
               functions=("fgraphics.kinematics.world_transforms", "fgraphics.kinematics.joint_order",
                          "fgraphics.kinematics.skinning_transforms", "fgraphics.kinematics.local_transforms",
                          "fgraphics.kinematics.joint_positions"),
               cases=_skeleton_cases, tolerance=Tolerance(1e-12, "products of a few 4 × 4 matrices: rounding"),
               oracles=(Oracle("pytransform3d", pytransform3d_transformations.world,
                               Tolerance(1e-12, "TransformManager's graph composition: rounding"),
                               ("pytransform3d",), domain=lambda c: not c.undefined),
                        Oracle("dual-quaternions", in_house.world_dualquats,
                               Tolerance(1e-12, "unit dual quaternions composed along each path: rounding"),
                               domain=lambda c: not c.undefined, kind="in-house",
                               uses="fgraphics.dualquat (matrix ↔ dual quaternion, the product)"))),
)
