"""Registry, chapter 2.2: registration and Horn's quaternion ICP."""

from __future__ import annotations

import numpy as np

from .. import icp, quaternion
from ..fast import icp as fast_icp
from ..mesh import generate, normals
from ..oracles.closed_form import registration as closed_form_registration
from ..oracles.libigl import registration as libigl_registration
from ..oracles.scipy import registration as scipy_registration
from ..rigid import RigidTransform
from . import answers
from .core import Case, Derivation, Oracle, Tolerance

_ROUNDING = Tolerance(1e-12, "float64 rounding of sums over the points and of a 4 × 4 eigen-solve")


def random_motion(rng: np.random.Generator, max_angle: float, max_shift: float) -> RigidTransform:
    """A rotation by an angle uniform in [0, max_angle] about a uniform axis, and a shift of length ≤ max_shift."""
    axis, angle = rng.normal(size=3), rng.uniform(0.0, max_angle)
    r = quaternion.quaternion_from_axis_angle(axis, angle)
    shift = rng.normal(size=3)
    shift *= rng.uniform(0, max_shift) / np.linalg.norm(shift)
    return RigidTransform(quaternion.matrix_from_quaternion(r), shift)


# ------------------------------------------------------------------------------------------- Def 2.2.1, Def 3.1.1


def _error_cases(n: int = 20, seed: int = 0) -> list[Case]:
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


# --------------------------------------------------------------------------------------------------- Thm 2.2.1


def _horn_cases(n: int = 20, seed: int = 0) -> list[Case]:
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
    for i in range(n):
        m = int(rng.integers(3, 60))
        p = rng.normal(size=(m, 3)) * rng.uniform(0.1, 3.0, 3)
        q = random_motion(rng, np.pi, 3.0)(p) + rng.normal(scale=rng.choice([0.0, 0.05, 0.5]), size=p.shape)
        w = rng.uniform(0, 1, m) if i % 2 else None
        out.append(Case(f"random pairs #{i}" + (", weighted" if w is not None else ""), {"p": p, "q": q, "w": w}))
    line = np.outer(np.linspace(-1, 1, 7), [1.0, 2.0, 0.5])
    out += [Case("collinear points (rotation about the line is free)", {"p": line, "q": line + 1.0}, undefined=True),
            Case("coincident points", {"p": np.ones((5, 3)), "q": np.zeros((5, 3))}, undefined=True),
            Case("two points", {"p": np.eye(3)[:2], "q": np.eye(3)[:2]}, undefined=True)]
    return out


def _horn_motion(p, q, w=None):
    T = icp.horn(p, q, w)
    return T.R, T.t


def _fast_horn_motion(p, q, w=None):
    T = fast_icp.horn(p, q, w)
    return T.R, T.t


# ---------------------------------------------------------------------------------------------------- §2.2.1 ICP


def _icp_cases(n: int = 20, seed: int = 0) -> list[Case]:
    """Exact moved copies of the bumpy torus (the registration is known: E = 0 at the truth), with each option."""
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
    line = np.outer(np.linspace(-1, 1, 9), [1.0, 2.0, 0.5])
    out.append(Case("collinear clouds", {"source": line, "target": line + 0.1}, undefined=True))
    out.append(Case("no overlap within max_distance", {"source": V, "target": V + 100.0, "max_distance": 1.0},
                    undefined=True))
    return out


def _icp_motion(source, target, **options):
    T = icp.icp(source, target, **options).transform
    return T.R, T.t


def _fast_icp_motion(source, target, **options):
    T = fast_icp.icp(source, target, **options).transform
    return T.R, T.t


def _meshes(case: Case) -> bool:
    return not case.undefined


_ICP_ORACLE = Tolerance(1e-9, "each converges to the exact registration of an exact copy (E = 0); libigl samples "
                              "the source, point-to-plane: measured 2.0e-10 from it (the same at 60, 100 and 200 "
                              "iterations)")

DERIVATIONS = (
    Derivation(
        "def-2.2.1", "Definition 2.2.1", "Registration error E(T) = Σ wᵢ ‖T pᵢ − qᵢ‖² over correspondences",
        "implemented", reference=icp.registration_error,
        functions=("fgraphics.icp.registration_error", "fgraphics.icp.centroid"),
        cases=_error_cases, tolerance=_ROUNDING,
        oracles=(Oracle("scipy", scipy_registration.registration_error, _ROUNDING, ("scipy",)),),
    ),
    Derivation(
        "thm-2.2.1", "Theorem 2.2.1", "Horn's closed-form absolute orientation", "implemented",
        reference=_horn_motion, public=icp.horn, answer=answers.rigid_parts,
        functions=("fgraphics.icp.horn", "fgraphics.icp.horn_matrix", "fgraphics.icp.correspondence_matrices",
                   "fgraphics.icp.optimal_quaternion", "fgraphics.icp.lambda_from_cross_covariance",
                   "fgraphics.fast.icp.horn", "fgraphics.fast.icp.horn_matrix"),
        cases=_horn_cases, tolerance=Tolerance(1e-10, "rounding of Λ and of its top eigenvector, amplified by "
                                                      "1/(λ1 − λ2) ≥ 1e-2 relative on these cases"),
        fast=_fast_horn_motion,
        fast_tolerance=Tolerance(1e-10, "Λ from the 3 × 3 cross-covariance instead of Σ Pᵢᵀ Qᵢ: rounding only"),
        oracles=(Oracle("scipy", scipy_registration.horn, Tolerance(1e-10, "Rotation.align_vectors (SVD): rounding"),
                        ("scipy",), domain=_meshes),
                 Oracle("kabsch-svd", closed_form_registration.horn_kabsch, Tolerance(1e-10, "SVD with the determinant fix: rounding"),
                        domain=_meshes)),
    ),
    Derivation(
        "sec-2.2.1-icp", "§2.2.1", "Iterative closest point loop", "implemented",
        reference=_icp_motion, public=icp.icp, answer=answers.rigid_parts,
        functions=("fgraphics.icp.icp", "fgraphics.icp.correspondence_weights", "fgraphics.fast.icp.icp"),
        cases=_icp_cases, tolerance=Tolerance(1e-9, "the same iterations from the same start: rounding, amplified "
                                                    "over up to 500 iterations"),
        fast=_fast_icp_motion, fast_tolerance=Tolerance(1e-9, "the drjit Horn step differs by rounding per "
                                                              "iteration; both converge to the exact registration"),
        oracles=(Oracle("libigl", libigl_registration.icp, _ICP_ORACLE, ("igl",), domain=_meshes),),
    ),
)
