"""Case families for §3.0–§3.2: keyframes, Bézier and Catmull–Rom controls, rotation keys, joint hierarchies, the
animation loop, free-form deformation lattices, mass–spring systems and mean value coordinate cages (2-D and 3-D)."""

from __future__ import annotations

import numpy as np

from ... import animation, deformation, kinematics
from ..core import Case
from .quaternion import random_quaternions


def keys_cases(n: int = 20, seed: int = 0) -> list[Case]:
    rng = np.random.default_rng(seed)
    out = [Case("three keys on a line", {"keys": np.array([[0.0, 0], [1, 1], [2, 2]]), "u": np.linspace(0, 2, 9)}),
           Case("two keys (a line)", {"keys": np.array([[0.0, 1, 2], [3, 4, 5]]), "u": np.array([0.0, 0.5, 1])})]
    for i in range(n):
        k = 3 + i % 5
        out.append(Case(f"{k} random keys #{i}", {"keys": rng.normal(size=(k, 3)), "u": rng.uniform(0, k - 1, 11)}))
    return out


def bezier_cases(n: int = 20, seed: int = 0) -> list[Case]:
    rng = np.random.default_rng(seed)
    out = [Case("the doctest cubic", {"control_points": np.array([[0.0, 0], [1, 2], [3, 2], [4, 0]]),
                                      "t": np.linspace(0, 1, 5)})]
    out += [Case(f"degree {2 + i % 4} #{i}", {"control_points": rng.normal(size=(3 + i % 4, 3)),
                                              "t": rng.uniform(0, 1, 9)}) for i in range(n)]
    return out


def rotation_key_cases(n: int = 20, seed: int = 0) -> list[Case]:
    rng = np.random.default_rng(seed)
    out = []
    for i in range(n + 1):
        k = 2 + i % 4
        times = np.cumsum(rng.uniform(0.2, 1.0, k))
        out.append(Case(f"{k} keyed rotations #{i}", {"times": times, "rotations": random_quaternions(rng, k, True),
                                                      "t": rng.uniform(times[0], times[-1], 7)}))
    return out


def skeleton_cases(n: int = 20, seed: int = 0) -> list[Case]:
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


def animation_cases(n: int = 20, seed: int = 0) -> list[Case]:
    """The loop of Def 3.0.1 as :func:`animation.animate` takes it — a state t ↦ q(t) and a model q ↦ p — for chains
    of 2 and 3 joints with random key rotations (both hemispheres) at 3–4 key times, vertices blended over the
    joints with random convex weights (a few rigidly on one joint), frames at and between the keys, DQS and LBS —
    which differ wherever a vertex has several joints. ``data`` holds the rig and the keys, for the oracle. No frame
    times, and a model whose vertex count changes between frames, are undefined."""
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
        rig = {"times": times, "keys": keys, "vertices": X, "weights": weights, "parents": np.array(parents),
               "offsets": rng.normal(size=(k, 3)), "frame_times": np.r_[times, rng.uniform(0, 2, 5)],
               "method": "dqs" if i % 4 < 2 else "lbs"}
        state = animation.keyframed_joint_rotations(rig["times"], rig["keys"])
        model = animation.SkinnedMesh(X, weights, rig["parents"], rig["offsets"], method=rig["method"])
        out.append(Case(f"a chain of {k}, {n_keys} keys, {rig['method']} #{i}",
                        {"state": state, "model": model, "times": rig["frame_times"]}, rig))
    first = out[0].inputs
    out.append(Case("no frame times", {**first, "times": np.zeros(0)}, undefined=True))
    out.append(Case("a model whose vertex count changes between frames",
                    {**first, "model": lambda q: np.zeros((3 + int(10 * abs(q[0, 1])), 3))}, undefined=True))
    return out


def ffd_cases(n: int = 20, seed: int = 0) -> list[Case]:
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


def spring_cases(n: int = 20, seed: int = 0) -> list[Case]:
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


def is_convex(cage) -> bool:
    """Whether a polygon turns the same way at every vertex (a convex cage)."""
    P = np.asarray(cage, dtype=np.float64)
    e, f = np.roll(P, -1, axis=0) - P, np.roll(P, -2, axis=0) - np.roll(P, -1, axis=0)
    turn = e[:, 0] * f[:, 1] - e[:, 1] * f[:, 0]
    return bool(np.all(turn >= 0) or np.all(turn <= 0))


def winding(cage, points) -> np.ndarray:
    """The winding number of the cage about each point (0 outside, ±1 inside), from the signed angles its edges
    subtend; NaN for a point on the cage."""
    P = np.asarray(cage, dtype=np.float64)
    X = np.atleast_2d(np.asarray(points, dtype=np.float64))
    a = P[None] - X[:, None]
    b = np.roll(P, -1, axis=0)[None] - X[:, None]
    cross = a[..., 0] * b[..., 1] - a[..., 1] * b[..., 0]
    dot = np.sum(a * b, axis=-1)
    on = np.any((np.abs(cross) <= 1e-12) & (dot <= 0), axis=-1)
    total = np.sum(np.arctan2(cross, dot), axis=-1) / (2 * np.pi)
    return np.where(on, np.nan, np.round(total))


def mvc_cases(n: int = 20, seed: int = 0) -> list[Case]:
    """Convex cages (a pentagon, a random convex polygon) with points inside; non-convex cages (an L, a star) with
    points inside where some angle αᵢ is negative; points outside; a point on an edge and at a vertex; a
    degenerate cage (undefined)."""
    rng = np.random.default_rng(seed)
    pentagon = np.array([[0.0, 0], [2, 0], [2, 1], [1, 2], [0, 1]])
    ell = np.array([[0.0, 0], [2, 0], [2, 1], [1, 1], [1, 2], [0, 2]])
    star = np.array([[np.cos(t) * (1.0 if k % 2 == 0 else 0.4), np.sin(t) * (1.0 if k % 2 == 0 else 0.4)]
                     for k, t in enumerate(np.linspace(0, 2 * np.pi, 10, endpoint=False))])
    out = [Case("pentagon, points inside", {"cage": pentagon, "points": rng.uniform([0.2, 0.2], [1.8, 0.9], (6, 2))},
),
           Case("pentagon, a point on an edge and one at a vertex",
                {"cage": pentagon, "points": np.array([[1.0, 0.0], [2.0, 1.0]])}),
           Case("an L-shaped cage (non-convex), points inside both arms",
                {"cage": ell, "points": np.array([[1.6, 0.4], [0.4, 1.6], [0.5, 0.5]])}),
           Case("a five-pointed star (non-convex), points in its tips and core",
                {"cage": star, "points": np.array([[0.0, 0.0], [0.75, 0.05], [-0.2, 0.55]])}),
           Case("pentagon, points outside", {"cage": pentagon, "points": np.array([[3.0, -1.0], [-0.5, 2.5]])})]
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


def mvc_3d_cases(n: int = 20, seed: int = 0) -> list[Case]:
    """Closed cages — the octahedron (centre: 1/6 each), a cube, a coarse sphere, a torus (non-convex) — with
    points inside and outside (0.15 or more from the cage, where the quadrature oracle converges); points at a
    vertex, on a face and on an edge (the reference's limits; no oracle); an open cage (undefined)."""
    from ...mesh import generate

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
