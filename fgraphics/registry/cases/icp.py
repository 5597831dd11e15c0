"""Case families for §2.2 and Def 3.1.1: random rigid motions, point sets with their registrations (Horn's closed
form), and ICP problems on generated and sample meshes."""

from __future__ import annotations

import numpy as np

from ... import quaternion
from ...mesh import generate, normals
from ...rigid import RigidTransform
from ..core import Case


def random_motion(rng: np.random.Generator, max_angle: float, max_shift: float) -> RigidTransform:
    """A rotation by an angle uniform in [0, max_angle] about a uniform axis, and a shift of length ≤ max_shift."""
    axis, angle = rng.normal(size=3), rng.uniform(0.0, max_angle)
    r = quaternion.quaternion_from_axis_angle(axis, angle)
    shift = rng.normal(size=3)
    shift *= rng.uniform(0, max_shift) / np.linalg.norm(shift)
    return RigidTransform(quaternion.matrix_from_quaternion(r), shift)


def error_cases(n: int = 20, seed: int = 0) -> list[Case]:
    rng = np.random.default_rng(seed)
    out = []
    for i in range(n + 2):
        T = random_motion(rng, np.pi, 2.0)
        p = rng.normal(size=(int(rng.integers(3, 30)), 3))
        q = T(p) + (0.0 if i == 0 else rng.normal(scale=0.1, size=p.shape))
        w = None if i < 2 else rng.uniform(0, 1, len(p))
        label = "exact correspondences (E = 0)" if i == 0 else f"noisy pairs #{i}"
        label += ", weighted" if w is not None else ""
        out.append(Case(label, {"R": T.R, "t": T.t, "p": p, "q": q, "w": w}))
    return out


def horn_cases(n: int = 20, seed: int = 0) -> list[Case]:
    rng = np.random.default_rng(seed)
    out = []
    p = rng.normal(size=(3, 3))
    out.append(Case("three points, exact", {"p": p, "q": random_motion(rng, np.pi, 1.0)(p)}))
    p = rng.normal(size=(40, 3))
    out.append(Case("reflected target q = −p: −λ4 > λ1 (the notes' SVD picks v4)", {"p": p, "q": -p * [1.0, 1.2, 0.8]}))
    p = rng.normal(size=(6, 3)) * [5.0, 1.0, 0.0]
    out.append(Case("planar points", {"p": p, "q": random_motion(rng, np.pi, 1.0)(p)}))
    p = rng.normal(size=(30, 3)) + 1e3
    out.append(Case("cloud 1000 units from the origin", {"p": p, "q": random_motion(rng, np.pi, 5.0)(p)}))
    p = rng.normal(size=(25, 3))
    w = np.r_[np.full(5, 10.0), rng.uniform(0, 0.2, 20)]  # five heavy pairs decide; the noisy rest barely count
    out.append(Case("noisy pairs, five of them heavy (weighted)", {"p": p, "q": random_motion(rng, np.pi, 2.0)(p)
                                                                   + rng.normal(scale=0.3, size=p.shape), "w": w}))
    for i in range(n):
        m = int(rng.integers(3, 60))
        p = rng.normal(size=(m, 3)) * rng.uniform(0.1, 3.0, 3)
        q = random_motion(rng, np.pi, 3.0)(p) + rng.normal(scale=rng.choice([0.0, 0.05, 0.5]), size=p.shape)
        w = rng.uniform(0, 1, m) if i % 2 else None
        out.append(Case(f"random pairs #{i}" + (", weighted" if w is not None else ""), {"p": p, "q": q, "w": w}))
    # Horn's problem without a unique answer: the reference refuses; every minimiser of E(T) is right. Each target
    # is an exact rigid motion of its source (a quarter turn about z and a shift, so the identity is not among the
    # answers), so min E = 0 (``data``): points on a line, the rotation about it free; five coincident points (any
    # R, with t = q̄ − R p̄); two points (the rotation about the line through them free).
    quarter = lambda x: x @ np.array([[0.0, -1, 0], [1, 0, 0], [0, 0, 1]]).T + [1.0, -2.0, 0.5]  # noqa: E731
    line = np.outer(np.linspace(-1, 1, 7), [1.0, 2.0, 0.5])
    minimum = {"E_min": 0.0}
    out += [Case("collinear points (rotation about the line is free)", {"p": line, "q": quarter(line)}, minimum,
                 undefined=True, many_answers=True),
            Case("coincident points", {"p": np.ones((5, 3)), "q": np.zeros((5, 3))}, minimum, undefined=True,
                 many_answers=True),
            Case("two points", {"p": np.eye(3)[:2], "q": quarter(np.eye(3)[:2])}, minimum, undefined=True,
                 many_answers=True)]
    return out


def icp_cases(n: int = 20, seed: int = 0) -> list[Case]:
    """Exact moved copies of the bumpy torus (the registration is known: E = 0 at the truth), with each option; a
    noisy copy under either weighting and a partial copy trimmed (``data["noisy"]``: the answer is the loop's
    fixed point, not the truth)."""
    rng = np.random.default_rng(seed)
    V, F = generate.bumpy_torus()
    out = []
    variants = [("point-to-point, uniform weights, ≤ 5°", np.radians(5), {"weights": "uniform"}),
                ("point-to-plane, ≤ 30°", np.radians(30), {"weights": "uniform", "method": "point-to-plane"}),
                ("point-to-plane, the notes' weights, ≤ 20°", np.radians(20), {"method": "point-to-plane"})]
    for i in range(max(1, n // 4)):
        for label, angle, options in variants:
            T = random_motion(rng, angle, 0.3)
            Q = T(V)
            inputs = {"source": V, "target": Q, "max_iterations": 500, **options}
            if options.get("method") == "point-to-plane":
                inputs["target_normals"] = normals.vertex_normals(Q, F)
            data = {"source": (V, F), "target": (Q, F), "truth": T}
            out.append(Case(f"bumpy torus, {label} #{i}", inputs, data=data))
    # where the weights and the rejection decide the answer: a noisy target, and a partial overlap trimmed; each
    # run to a tight stop (relative change 1e-15) so that the converged motion is the loop's fixed point
    tight = {"max_iterations": 3000, "relative_tolerance": 1e-15}
    T = random_motion(rng, np.radians(8), 0.2)
    noisy = T(V) + rng.normal(scale=0.02, size=V.shape)
    for weights in ("notes", "uniform"):
        out.append(Case(f"bumpy torus onto a noisy copy (σ = 0.02), {weights} weights",
                        {"source": V, "target": noisy, "weights": weights, **tight}, data={"truth": T, "noisy": True}))
    T = random_motion(rng, np.radians(8), 0.2)
    part = T(V)[V[:, 0] > -0.8]  # the target sees only part of the source, noisily
    part = part + rng.normal(scale=0.01, size=part.shape)
    for weights, trim in (("notes", 0.7), ("uniform", 0.6)):
        out.append(Case(f"bumpy torus onto a part of it, trimmed to the closest {trim:.0%}, {weights} weights",
                        {"source": V, "target": part, "weights": weights, "trim": trim, **tight},
                        data={"truth": T, "noisy": True}))
    line = np.outer(np.linspace(-1, 1, 9), [1.0, 2.0, 0.5])
    out.append(Case("collinear clouds", {"source": line, "target": line + 0.1}, undefined=True))
    out.append(Case("no overlap within max_distance", {"source": V, "target": V + 100.0, "max_distance": 1.0},
                    undefined=True))
    return out
