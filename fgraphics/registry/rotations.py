"""Registry, chapters 3.3–3.4: quaternions, dual numbers, dual quaternions and screw motion."""

from __future__ import annotations

import numpy as np

from .. import quaternion
from ..fast import quaternion as fast_quaternion
from ..oracles import drjit_rotations, npquaternion, pytransform3d_rotations, scipy_rotations
from .core import Case, Derivation, Oracle, Tolerance, planned

_D = "planned: the quaternion issue (fgraphics/dual.py, fgraphics/dualquat.py)"

# ------------------------------------------------------------------------------------------------------- cases


def random_quaternions(rng: np.random.Generator, n: int, unit: bool) -> np.ndarray:
    """n quaternions from a 4-D normal (uniform on S³ when normalised), both hemispheres (q0 < 0 included)."""
    q = rng.normal(size=(n, 4))
    return q / np.linalg.norm(q, axis=-1, keepdims=True) if unit else q


def special_unit_quaternions() -> dict[str, np.ndarray]:
    """Named unit quaternions at the limits: the identity, θ = π, θ near 0 and near π, both signs."""
    c, s = np.cos, np.sin
    u = np.array([1.0, 2.0, 2.0]) / 3.0
    return {
        "identity": np.array([1.0, 0.0, 0.0, 0.0]),
        "minus identity": np.array([-1.0, 0.0, 0.0, 0.0]),
        "half turn about z (q0 = 0)": np.array([0.0, 0.0, 0.0, 1.0]),
        "θ = 1e-12 about (1, 2, 2)/3": np.r_[c(5e-13), s(5e-13) * u],
        "θ = π − 1e-9": np.r_[c(0.5 * (np.pi - 1e-9)), s(0.5 * (np.pi - 1e-9)) * u],
        "90° about x": np.array([c(np.pi / 4), s(np.pi / 4), 0.0, 0.0]),
        "antipodal 90° about x (q0 < 0)": -np.array([c(np.pi / 4), s(np.pi / 4), 0.0, 0.0]),
    }


def _unit_cases(make, n: int, seed: int, *, batch: int = 8) -> list[Case]:
    """``make(name, q, rng)`` → Case for each named limit, one batch, and ``n`` random unit quaternions."""
    rng = np.random.default_rng(seed)
    out = [make(name, q, rng) for name, q in special_unit_quaternions().items()]
    out.append(make(f"batch of {batch} random unit quaternions", random_quaternions(rng, batch, True), rng))
    out += [make(f"random unit quaternion #{i}", q, rng) for i, q in enumerate(random_quaternions(rng, n, True))]
    return out


def _general_cases(make, n: int, seed: int, *, zero_undefined: bool) -> list[Case]:
    """Unit limits plus general (non-unit) quaternions, and the zero quaternion."""
    rng = np.random.default_rng(seed + 1000)
    out = _unit_cases(make, n, seed)
    out += [make(f"random quaternion #{i}", q, rng) for i, q in enumerate(random_quaternions(rng, n, False))]
    zero = make("zero quaternion", np.zeros(4), rng)
    out.append(Case(zero.name, zero.inputs, zero.data, undefined=zero_undefined))
    return out


def _one(name):
    def cases(n: int = 20, seed: int = 0) -> list[Case]:
        return _general_cases(lambda label, q, rng: Case(label, {name: q}), n, seed,
                              zero_undefined=name == "q_inverse")

    return cases


def _product_cases(unit: bool):
    def cases(n: int = 20, seed: int = 0) -> list[Case]:
        make = lambda label, q, rng: Case(label, {"p": random_quaternions(rng, 1, unit)[0] if q.ndim == 1  # noqa: E731
                                                  else random_quaternions(rng, len(q), unit), "q": q})
        return _unit_cases(make, n, seed) if unit else _general_cases(make, n, seed, zero_undefined=False)

    return cases


def _q_cases(undefined_zero: bool, general: bool):
    def cases(n: int = 20, seed: int = 0) -> list[Case]:
        make = lambda label, q, rng: Case(label, {"q": q})  # noqa: E731
        if general:
            return _general_cases(make, n, seed, zero_undefined=undefined_zero)
        return _unit_cases(make, n, seed)

    return cases


def _rotate_cases(n: int = 20, seed: int = 0) -> list[Case]:
    make = lambda label, q, rng: Case(label, {"q": q, "vector": rng.normal(size=np.shape(q)[:-1] + (3,))})  # noqa
    return _unit_cases(make, n, seed)


def _axis_angle_cases(n: int = 20, seed: int = 0) -> list[Case]:
    rng = np.random.default_rng(seed)
    named = [("0 about x", [1.0, 0, 0], 0.0), ("π about (1, 1, 0)", [1.0, 1, 0], np.pi),
             ("1e-12 about z", [0, 0, 1.0], 1e-12), ("3π/2 about y (q0 < 0)", [0, 2.0, 0], 1.5 * np.pi),
             ("−π/3 about (1, 2, 3)", [1.0, 2, 3], -np.pi / 3)]
    out = [Case(name, {"axis": np.array(a), "angle": t}) for name, a, t in named]
    out.append(Case("batch of 8", {"axis": rng.normal(size=(8, 3)), "angle": rng.uniform(-2 * np.pi, 2 * np.pi, 8)}))
    # (a zero axis raises here; pytransform3d returns the identity: tested in tests/test_quaternion.py)
    out += [Case(f"random #{i}", {"axis": rng.normal(size=3), "angle": float(rng.uniform(-2 * np.pi, 2 * np.pi))})
            for i in range(n)]
    return out


def _matrix_cases(n: int = 20, seed: int = 0) -> list[Case]:
    make = lambda label, q, rng: Case(label, {"R": quaternion.matrix_from_quaternion(q)})  # noqa: E731
    return _unit_cases(make, n, seed)


def _power_cases(n: int = 20, seed: int = 0) -> list[Case]:
    """Canonical (q0 ≥ 0) unit quaternions and |ρ| ≤ 1, where R^ρ (scipy) and q^ρ agree; plus general q."""
    make = lambda label, q, rng: Case(label, {"q": quaternion.canonical(q), "rho": float(rng.uniform(-1, 1))})  # noqa
    return _unit_cases(make, n, seed)


def _log_cases(n: int = 20, seed: int = 0) -> list[Case]:
    """Log of general quaternions away from 0 and the negative reals, where ln has no principal value: we raise,
    numpy-quaternion answers πi and scipy's logm is singular (both limits are tested in tests/test_quaternion.py)."""
    make = lambda label, q, rng: Case(label, {"q": q})  # noqa: E731
    return [c for c in _general_cases(make, n, seed, zero_undefined=True)
            if c.name not in ("minus identity", "zero quaternion")]


_ROUNDING = Tolerance(1e-12, "float64 rounding of a few products and sums")
_SCIPY = "scipy"
_PT3D = "pytransform3d"
_NPQ = "numpy-quaternion"
_DRJIT = "drjit"
_FAST = Tolerance(1e-12, "drjit float64 kernels of the same formulas: rounding only")


def _has_vector_part(case: Case) -> bool:
    """drjit's exp/log are NaN where **q** = 0 (they divide by ‖**q**‖)."""
    return bool(np.all(np.linalg.norm(np.asarray(case.inputs["q"])[..., 1:], axis=-1) > 0))


def _oracle(name, function, value=1e-12, reason="float64 rounding; same quantity computed independently", domain=None):
    requires = {_SCIPY: ("scipy.spatial.transform",), _PT3D: ("pytransform3d.rotations",), _NPQ: ("quaternion",),
                _DRJIT: ("drjit.scalar",)}
    return Oracle(name, function, Tolerance(value, reason), requires=requires[name], domain=domain)


DERIVATIONS = (
    Derivation(
        "def-3.3.1", "Definition 3.3.1", "Quaternion and the Hamilton product", "implemented",
        reference=quaternion.multiply, functions=("fgraphics.quaternion.multiply", "fgraphics.quaternion.pure"),
        cases=_product_cases(unit=False), tolerance=_ROUNDING, fast=fast_quaternion.multiply, fast_tolerance=_FAST,
        oracles=(_oracle(_PT3D, pytransform3d_rotations.multiply), _oracle(_NPQ, npquaternion.multiply),
                 _oracle(_DRJIT, drjit_rotations.multiply)),
    ),
    Derivation(
        "sec-3.3.2-composition", "§3.3.2", "Composition of rotations L_q ∘ L_p = L_qp", "implemented",
        reference=quaternion.multiply, cases=_product_cases(unit=True), tolerance=_ROUNDING,
        oracles=(_oracle(_SCIPY, scipy_rotations.multiply),),
    ),
    Derivation(
        "def-3.3.2", "Definition 3.3.2", "Quaternion conjugate", "implemented",
        reference=quaternion.conjugate, cases=_q_cases(False, True), tolerance=_ROUNDING,
        oracles=(_oracle(_PT3D, pytransform3d_rotations.conjugate), _oracle(_NPQ, npquaternion.conjugate)),
    ),
    Derivation(
        "def-3.3.3", "Definition 3.3.3", "Quaternion norm", "implemented",
        reference=quaternion.norm, functions=("fgraphics.quaternion.norm", "fgraphics.quaternion.normalize"),
        cases=_q_cases(False, True), tolerance=_ROUNDING, oracles=(_oracle(_NPQ, npquaternion.norm),),
    ),
    Derivation(
        "def-3.3.4", "Definition 3.3.4", "Quaternion inverse", "implemented",
        reference=quaternion.inverse, cases=_q_cases(True, True), tolerance=_ROUNDING,
        oracles=(_oracle(_NPQ, npquaternion.inverse), ),
    ),
    Derivation(
        "sec-3.3.2-unit-inverse", "§3.3.1", "Inverse of a unit quaternion is its conjugate (rotation inverse)",
        "implemented", reference=quaternion.inverse, cases=_q_cases(False, False), tolerance=_ROUNDING,
        oracles=(_oracle(_SCIPY, scipy_rotations.inverse),),
    ),
    Derivation(
        "def-3.3.5", "Definition 3.3.5", "Quaternion rotation operator L_q(v) = q v q*", "implemented",
        reference=quaternion.rotate,
        functions=("fgraphics.quaternion.rotate", "fgraphics.quaternion.rotate_sandwich",
                   "fgraphics.quaternion.canonical", "fgraphics.quaternion.same_rotation"),
        cases=_rotate_cases, tolerance=_ROUNDING, fast=fast_quaternion.rotate, fast_tolerance=_FAST,
        oracles=(_oracle(_SCIPY, scipy_rotations.rotate), _oracle(_PT3D, pytransform3d_rotations.rotate),
                 _oracle(_NPQ, npquaternion.rotate)),
    ),
    Derivation(
        "sec-3.3.2-rotation-matrix", "§3.3.2", "Rotation matrix of a unit quaternion", "implemented",
        reference=quaternion.matrix_from_quaternion, cases=_q_cases(False, False), tolerance=_ROUNDING,
        oracles=(_oracle(_SCIPY, scipy_rotations.matrix_from_quaternion),
                 _oracle(_PT3D, pytransform3d_rotations.matrix_from_quaternion)),
    ),
    Derivation(
        "sec-3.3.2-quaternion-from-matrix", "§3.3.2", "Unit quaternion of a rotation matrix (q0 ≥ 0)",
        "implemented", reference=quaternion.quaternion_from_matrix, cases=_matrix_cases, tolerance=_ROUNDING,
        oracles=(_oracle(_SCIPY, scipy_rotations.quaternion_from_matrix, 1e-9,
                         "both pick q0 ≥ 0; at θ = π − 1e-9 either branch loses ~1e-9 to conditioning"),),
    ),
    Derivation(
        "thm-3.3.1", "Theorem 3.3.1", "L_q rotates by θ about û for q = cos(θ/2) + û sin(θ/2)", "implemented",
        reference=quaternion.quaternion_from_axis_angle,
        functions=("fgraphics.quaternion.quaternion_from_axis_angle",
                   "fgraphics.quaternion.axis_angle_from_quaternion"),
        cases=_axis_angle_cases, tolerance=_ROUNDING,
        oracles=(_oracle(_SCIPY, scipy_rotations.quaternion_from_axis_angle),
                 _oracle(_PT3D, pytransform3d_rotations.quaternion_from_axis_angle)),
    ),
    Derivation(
        "sec-3.3.3-rotation-vector", "§3.3.3", "Rotation vector θû = 2 ln q (q0 ≥ 0)", "implemented",
        reference=quaternion.rotation_vector_from_quaternion, cases=_q_cases(False, False), tolerance=_ROUNDING,
        oracles=(_oracle(_SCIPY, scipy_rotations.rotation_vector),),
    ),
    Derivation(
        "def-3.3.6", "Definition 3.3.6", "Quaternion exponential (the series)", "implemented",
        reference=quaternion.exp, cases=_q_cases(False, True), tolerance=_ROUNDING,
        oracles=(_oracle(_SCIPY, scipy_rotations.exp, 1e-12,
                         "the series summed by scipy.linalg.expm (Padé, scaling and squaring): ~1e-15"),),
    ),
    Derivation(
        "thm-3.3.2", "Theorem 3.3.2", "Closed form e^q = e^{q0}(cos θ + û sin θ)", "implemented",
        reference=quaternion.exp, cases=_q_cases(False, True), tolerance=_ROUNDING,
        oracles=(_oracle(_NPQ, npquaternion.exp), _oracle(_DRJIT, drjit_rotations.exp, domain=_has_vector_part)),
    ),
    Derivation(
        "sec-3.3.3-logarithm", "§3.3.3", "Quaternion logarithm ln q = ln|q| + ûθ", "implemented",
        reference=quaternion.log, cases=_log_cases, tolerance=_ROUNDING,
        oracles=(_oracle(_SCIPY, scipy_rotations.log, 1e-9,
                         "scipy.linalg.logm (inverse scaling and squaring) is accurate to ~1e-12 relative"),
                 _oracle(_NPQ, npquaternion.log), _oracle(_DRJIT, drjit_rotations.log, domain=_has_vector_part)),
    ),
    Derivation(
        "def-3.3.7", "Definition 3.3.7", "Quaternion power q^ρ = |q|^ρ(cos ρθ + û sin ρθ)", "implemented",
        reference=quaternion.power, cases=_power_cases, tolerance=_ROUNDING,
        oracles=(_oracle(_SCIPY, scipy_rotations.power, 1e-10, "scipy goes through the rotation vector: ~1e-15"),
                 _oracle(_NPQ, npquaternion.power, 1e-12)),
    ),
    planned("def-3.4.1", "Definition 3.4.1", "Dual number", _D),
    planned("def-3.4.2", "Definition 3.4.2", "Dual number inverse", _D),
    planned("def-3.4.3", "Definition 3.4.3", "Dual quaternion", _D),
    planned("def-3.4.4", "Definition 3.4.4", "Dual conjugate", _D),
    planned("def-3.4.5", "Definition 3.4.5", "Quaternion conjugate of a dual quaternion", _D),
    planned("def-3.4.6", "Definition 3.4.6", "Composite conjugate", _D),
    planned("def-3.4.7", "Definition 3.4.7", "Unit dual quaternion", _D),
    planned("def-3.4.8", "Definition 3.4.8", "Dual quaternion operator", _D),
    planned("thm-3.4.1", "Theorem 3.4.1", "Unit dual quaternions are rigid transformations", _D),
    planned("def-3.4.9", "Definition 3.4.9", "Screw coordinates of a line", _D),
    planned("thm-3.4.2", "Theorem 3.4.2", "Screw axis of a rigid transformation", _D),
    planned("thm-3.4.3", "Theorem 3.4.3", "Screw form of a unit dual quaternion", _D),
    planned("def-3.4.10", "Definition 3.4.10", "Dual quaternion exponential", _D),
    planned("def-3.4.11", "Definition 3.4.11", "Dual quaternion power", _D),
    planned("thm-3.4.4", "Theorem 3.4.4", "Closed form of the dual quaternion exponential", _D),
)
