"""Registry, chapters 3.3–3.4: quaternions, dual numbers, dual quaternions and screw motion."""

from __future__ import annotations

import numpy as np

from .. import dual, dualquat, quaternion
from ..fast import dualquat as fast_dualquat
from ..fast import quaternion as fast_quaternion
from ..oracles import drjit
from ..oracles import numpy_quaternion
from ..oracles.pytransform3d import rotations as pytransform3d_rotations
from ..oracles.pytransform3d import transformations as pytransform3d_transformations
from ..oracles.scipy import dualquat as scipy_dualquat
from ..oracles.scipy import rotations as scipy_rotations
from ..oracles.sympy import dual as sympy_dual
from .core import Case, Derivation, Oracle, Tolerance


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


# ------------------------------------------------------------------------------------ §3.4 dual numbers, dual quaternions


def _dual_cases(n: int = 20, seed: int = 0) -> list[Case]:
    rng = np.random.default_rng(seed)
    out = [Case("(2 + ε)(3 + 4ε)", {"d1": dual.Dual(2.0, 1.0), "d2": dual.Dual(3.0, 4.0)}),
           Case("ε · ε", {"d1": dual.Dual(0.0, 1.0), "d2": dual.Dual(0.0, 1.0)}),
           Case("batch of 8", {"d1": dual.Dual(rng.normal(size=8), rng.normal(size=8)),
                               "d2": dual.Dual(rng.normal(size=8), rng.normal(size=8))})]
    out += [Case(f"random #{i}", {"d1": dual.Dual(*rng.normal(size=2)), "d2": dual.Dual(*rng.normal(size=2))})
            for i in range(n)]
    return out


def _dual_inverse_cases(n: int = 20, seed: int = 0) -> list[Case]:
    rng = np.random.default_rng(seed)
    out = [Case("1/(2 + ε)", {"d": dual.Dual(2.0, 1.0)}), Case("1/(−0.5 + 3ε)", {"d": dual.Dual(-0.5, 3.0)})]
    out += [Case(f"random #{i}", {"d": dual.Dual(*rng.normal(size=2))}) for i in range(n)]
    out.append(Case("ε (zero real part)", {"d": dual.Dual(0.0, 1.0)}, undefined=True))
    return out


#: (name, f built from fgraphics.dual, the same f in sympy, x values); the last ones are undefined there
_DUAL_FUNCTIONS = (
    ("sin(x)·x", lambda x: dual.sin(x) * x, lambda x: __import__("sympy").sin(x) * x, (0.5, -2.0, 0.0)),
    ("exp(cos x)", lambda x: dual.exp(dual.cos(x)), lambda x: __import__("sympy").exp(__import__("sympy").cos(x)),
     (0.3, 2.0)),
    ("ln(x² + 1)", lambda x: dual.log(x * x + 1), lambda x: __import__("sympy").log(x**2 + 1), (0.0, 1.5, -3.0)),
    ("√x · tan x", lambda x: dual.sqrt(x) * dual.tan(x),
     lambda x: __import__("sympy").sqrt(x) * __import__("sympy").tan(x), (0.25, 1.0)),
    ("x^2.5 / (1 + x)", lambda x: x**2.5 / (1 + x), lambda x: x**__import__("sympy").Rational(5, 2) / (1 + x),
     (0.5, 4.0)),
    ("1/x³", lambda x: 1 / x**3, lambda x: 1 / x**3, (-1.5, 2.0)),
)


def _dual_function_cases(n: int = 20, seed: int = 0) -> list[Case]:
    rng = np.random.default_rng(seed)
    out = [Case(f"d/dx {name} at x = {x}", {"f": f, "x": x}, data=g) for name, f, g, xs in _DUAL_FUNCTIONS for x in xs]
    out += [Case(f"d/dx sin(x)·x at random x #{i}", {"f": _DUAL_FUNCTIONS[0][1], "x": float(rng.uniform(-5, 5))},
                 data=_DUAL_FUNCTIONS[0][2]) for i in range(n)]
    out.append(Case("d/dx √x · tan x at x = 0 (√ not differentiable)", {"f": _DUAL_FUNCTIONS[3][1], "x": 0.0},
                    data=_DUAL_FUNCTIONS[3][2], undefined=True))
    return out


def random_rigid(rng: np.random.Generator, size=None) -> np.ndarray:
    """Unit dual quaternions of random rotations (both hemispheres) and translations of size ~1."""
    shape = () if size is None else (size,)
    r = random_quaternions(rng, int(np.prod(shape)) or 1, True).reshape(shape + (4,))
    return dualquat.dualquat_from_rotation_translation(r, rng.normal(size=shape + (3,)))


def special_rigid() -> dict[str, np.ndarray]:
    """Unit dual quaternions at the limits of the screw parameterisation."""
    rt = dualquat.dualquat_from_rotation_translation
    q = special_unit_quaternions()
    return {
        "identity": rt(q["identity"], np.zeros(3)),
        "pure translation (θ = 0)": rt(q["identity"], np.array([1.0, -2.0, 0.5])),
        "pure rotation by 90° about x": rt(q["90° about x"], np.zeros(3)),
        "half turn about z with translation": rt(q["half turn about z (q0 = 0)"], np.array([0.3, 0.0, 2.0])),
        "θ = 1e-12 with translation": rt(q["θ = 1e-12 about (1, 2, 2)/3"], np.array([0.0, 1.0, 1.0])),
        "antipodal (r0 < 0)": rt(q["antipodal 90° about x (q0 < 0)"], np.array([1.0, 1.0, 0.0])),
    }


def _rigid_cases(make, n: int, seed: int, *, skip=()) -> list[Case]:
    rng = np.random.default_rng(seed)
    out = [make(name, s, rng) for name, s in special_rigid().items() if name not in skip]
    out.append(make("batch of 8 random rigid motions", random_rigid(rng, 8), rng))
    out += [make(f"random rigid motion #{i}", random_rigid(rng), rng) for i in range(n)]
    return out


def _general_dq_cases(arguments: tuple[str, ...]):
    def cases(n: int = 20, seed: int = 0) -> list[Case]:
        rng = np.random.default_rng(seed + 7)
        out = _rigid_cases(lambda name, s, r: Case(name, {a: (s if k == 0 else random_rigid(r, None if s.ndim == 1
                                                                                          else len(s)))
                                                             for k, a in enumerate(arguments)}), n, seed)
        out += [Case(f"random dual quaternion #{i}", {a: rng.normal(size=8) for a in arguments}) for i in range(n)]
        return out

    return cases


def _dq_unit_cases(extra=None, skip=()):
    def cases(n: int = 20, seed: int = 0) -> list[Case]:
        def make(name, s, rng):
            inputs = {"sigma": s}
            if extra:
                inputs.update(extra(s, rng))
            return Case(name, inputs)

        return _rigid_cases(make, n, seed, skip=skip)

    return cases


def _rt_cases(n: int = 20, seed: int = 0) -> list[Case]:
    def make(name, s, rng):
        r, t = dualquat.rotation_translation_from_dualquat(s)
        return Case(name, {"r": r, "t": t})

    return _rigid_cases(make, n, seed)


def _line_cases(n: int = 20, seed: int = 0) -> list[Case]:
    rng = np.random.default_rng(seed)
    out = [Case("z axis through (0, 1, 0)", {"point": np.array([0.0, 1, 0]), "direction": np.array([0, 0, 2.0])}),
           Case("batch of 8", {"point": rng.normal(size=(8, 3)), "direction": rng.normal(size=(8, 3))})]
    out += [Case(f"random line #{i}", {"point": rng.normal(size=3), "direction": rng.normal(size=3)})
            for i in range(n)]
    out.append(Case("zero direction", {"point": np.ones(3), "direction": np.zeros(3)}, undefined=True))
    return out


def _screw_cases(n: int = 20, seed: int = 0) -> list[Case]:
    """Single rigid motions (pytransform3d works one at a time); the identity has no screw axis."""
    out = []
    for c in _dq_unit_cases()(n, seed):
        if np.ndim(c.inputs["sigma"]) == 1:
            out.append(Case(c.name, c.inputs, undefined=c.name == "identity"))
    return out


def _from_screw_cases(n: int = 20, seed: int = 0) -> list[Case]:
    out = []
    for c in _screw_cases(n, seed):
        if c.undefined:
            continue
        l_hat, m, theta, d = dualquat.screw_from_dualquat(c.inputs["sigma"])
        out.append(Case(c.name, {"l_hat": l_hat, "m": m, "theta": float(theta), "d": float(d)}))
    return out


def _dq_exp_cases(n: int = 20, seed: int = 0) -> list[Case]:
    """Logarithms of rigid motions (pure dual vectors (θ̄/2) l) and general dual quaternions."""
    rng = np.random.default_rng(seed + 3)
    out = [Case(f"ln of {c.name}", {"sigma": dualquat.log(c.inputs["sigma"])}) for c in _dq_unit_cases()(n, seed)]
    out += [Case(f"random dual quaternion #{i}", {"sigma": rng.normal(size=8)}) for i in range(n)]
    return out


def _dq_rho(s, rng):
    return {"rho": float(rng.uniform(-1.5, 1.5))}


def _rotate_points(s, rng):
    return {"points": rng.normal(size=np.shape(s)[:-1] + (3,))}


def _dq_oracle(function, value=1e-12, reason="float64 rounding; the same quantity computed independently",
               domain=None):
    return Oracle(_PT3D, function, Tolerance(value, reason), requires=("pytransform3d.transformations",),
                  domain=domain)


def _single(case: Case) -> bool:
    """pytransform3d's screw functions take one dual quaternion at a time."""
    return all(np.ndim(x) <= 1 for x in case.inputs.values())


def _canonical_sigma(cases):
    """The q0 ≥ 0 representative of each σ (ln σ and ln(−σ) differ; scipy's logm takes the principal branch)."""
    def keep(n: int = 20, seed: int = 0) -> list[Case]:
        out = []
        for c in cases(n, seed):
            s = np.asarray(c.inputs["sigma"])
            out.append(Case(c.name, {**c.inputs, "sigma": np.where(s[..., :1] < 0, -s, s)}, c.data, c.undefined))
        return out

    return keep


_SYMPY = lambda f, value=1e-13: Oracle("sympy", f, Tolerance(value, "exact arithmetic at 30 digits"),  # noqa: E731
                                       requires=("sympy",))

DUAL_DERIVATIONS = (
    Derivation(
        "def-3.4.1", "Definition 3.4.1", "Dual number and its product (ε² = 0)", "implemented",
        reference=dual.multiply, functions=("fgraphics.dual.multiply", "fgraphics.dual.Dual"),
        cases=_dual_cases, tolerance=_ROUNDING, oracles=(_SYMPY(sympy_dual.multiply),),
    ),
    Derivation(
        "def-3.4.2", "Definition 3.4.2", "Dual number inverse", "implemented",
        reference=dual.inverse, cases=_dual_inverse_cases, tolerance=_ROUNDING,
        oracles=(_SYMPY(sympy_dual.inverse),),
    ),
    Derivation(
        "sec-3.4.1-dual-functions", "§3.4.1", "f(a + εb) = f(a) + ε b f'(a): forward-mode derivatives",
        "implemented", reference=dual.derivative,
        functions=("fgraphics.dual.derivative", "fgraphics.dual.sin", "fgraphics.dual.cos", "fgraphics.dual.tan",
                   "fgraphics.dual.exp", "fgraphics.dual.log", "fgraphics.dual.sqrt", "fgraphics.dual.power"),
        cases=_dual_function_cases, tolerance=_ROUNDING,
        oracles=(_SYMPY(sympy_dual.derivative, 1e-12),),
    ),
    Derivation(
        "def-3.4.3", "Definition 3.4.3", "Dual quaternion and its product", "implemented",
        reference=dualquat.multiply, cases=_general_dq_cases(("sigma1", "sigma2")), tolerance=_ROUNDING,
        oracles=(_dq_oracle(pytransform3d_transformations.multiply),),
    ),
    Derivation(
        "def-3.4.4", "Definition 3.4.4", "Dual conjugate σ• = p − εq", "implemented",
        reference=dualquat.dual_conjugate, cases=_general_dq_cases(("sigma",)), tolerance=_ROUNDING,
        oracles=(Oracle("matrix-form", scipy_dualquat.dual_conjugate,
                        Tolerance(1e-12, "an 8 × 8 diagonal sign matrix (numpy)")),),
    ),
    Derivation(
        "def-3.4.5", "Definition 3.4.5", "Quaternion conjugate σ* = p* + εq*", "implemented",
        reference=dualquat.quaternion_conjugate, cases=_general_dq_cases(("sigma",)), tolerance=_ROUNDING,
        oracles=(_dq_oracle(pytransform3d_transformations.quaternion_conjugate),),
    ),
    Derivation(
        "def-3.4.6", "Definition 3.4.6", "Composite conjugate σ° = p* − εq*", "implemented",
        reference=dualquat.composite_conjugate, cases=_general_dq_cases(("sigma",)), tolerance=_ROUNDING,
        oracles=(_dq_oracle(pytransform3d_transformations.composite_conjugate),),
    ),
    Derivation(
        "def-3.4.7", "Definition 3.4.7", "Unit dual quaternion and the dual-number norm", "implemented",
        reference=dualquat.norm,
        functions=("fgraphics.dualquat.norm", "fgraphics.dualquat.is_unit", "fgraphics.dualquat.normalize"),
        cases=_general_dq_cases(("sigma",)), tolerance=_ROUNDING,
        oracles=(Oracle("matrix-form", scipy_dualquat.norm,
                        Tolerance(1e-12, "√ of the dual number σσ* from the 8 × 8 product matrix (numpy)")),),
    ),
    Derivation(
        "sec-3.4.2-inverse", "§3.4.2", "Dual quaternion inverse σ⁻¹ = p⁻¹(1 − ε q p⁻¹)", "implemented",
        reference=dualquat.inverse, cases=_general_dq_cases(("sigma",)), tolerance=_ROUNDING,
        oracles=(Oracle("matrix-form", scipy_dualquat.inverse,
                        Tolerance(1e-10, "inverse of the 8 × 8 product matrix (numpy LU): conditioning of |p|")),),
    ),
    Derivation(
        "def-3.4.8", "Definition 3.4.8", "Dual quaternion operator L_σ(v) = 𝔇⁻¹(σ 𝔇(v) σ°)", "implemented",
        reference=dualquat.transform,
        functions=("fgraphics.dualquat.transform", "fgraphics.dualquat.transform_sandwich",
                   "fgraphics.dualquat.canonical"),
        cases=_dq_unit_cases(_rotate_points), tolerance=_ROUNDING, fast=fast_dualquat.transform,
        fast_tolerance=_FAST, oracles=(_dq_oracle(pytransform3d_transformations.transform),),
    ),
    Derivation(
        "thm-3.4.1", "Theorem 3.4.1", "σ = r + (ε/2) t r is the rigid motion L_r(x) + t", "implemented",
        reference=dualquat.dualquat_from_rotation_translation,
        functions=("fgraphics.dualquat.dualquat_from_rotation_translation",
                   "fgraphics.dualquat.rotation_translation_from_dualquat"),
        cases=_rt_cases, tolerance=_ROUNDING, oracles=(_dq_oracle(pytransform3d_transformations.from_rotation_translation),),
    ),
    Derivation(
        "sec-3.4.3-homogeneous-matrix", "§3.4.3", "Homogeneous matrix of a unit dual quaternion", "implemented",
        reference=dualquat.matrix_from_dualquat,
        functions=("fgraphics.dualquat.matrix_from_dualquat", "fgraphics.dualquat.dualquat_from_matrix"),
        cases=_dq_unit_cases(), tolerance=_ROUNDING, oracles=(_dq_oracle(pytransform3d_transformations.matrix),),
    ),
    Derivation(
        "def-3.4.9", "Definition 3.4.9", "Screw coordinates (l̂, m = p × l̂) of a line", "implemented",
        reference=dualquat.screw_coordinates, cases=_line_cases, tolerance=_ROUNDING,
        oracles=(_dq_oracle(pytransform3d_transformations.screw_coordinates),),
    ),
    Derivation(
        "thm-3.4.2", "Theorem 3.4.2", "Screw axis (l̂, m), angle θ and translation d of a rigid motion",
        "implemented", reference=dualquat.screw_from_dualquat,
        functions=("fgraphics.dualquat.screw_from_dualquat", "fgraphics.dualquat.screw_from_transform",
                   "fgraphics.interop.screw_to_pytransform3d", "fgraphics.interop.screw_from_pytransform3d"),
        cases=_screw_cases, tolerance=Tolerance(1e-9, "cot(θ/2) amplifies rounding near θ = 0"),
        # pytransform3d gives the identity the axis (1, 0, 0) by convention; we raise: not asked of it
        oracles=(_dq_oracle(pytransform3d_transformations.screw_from_dualquat, 1e-9,
                            "cot(θ/2) and atan2 near θ = 1e-12 amplify rounding in both",
                            domain=lambda case: not case.undefined),),
    ),
    Derivation(
        "thm-3.4.3", "Theorem 3.4.3", "Screw form σ = cos(θ̄/2) + sin(θ̄/2) l", "implemented",
        reference=dualquat.dualquat_from_screw, cases=_from_screw_cases, tolerance=_ROUNDING,
        oracles=(_dq_oracle(pytransform3d_transformations.dualquat_from_screw, 1e-10,
                            "pytransform3d goes through the pitch h = d/θ: rounding grows as θ → 0"),),
    ),
    Derivation(
        "def-3.4.10", "Definition 3.4.10", "Dual quaternion exponential (the series)", "implemented",
        reference=dualquat.exp, cases=_dq_exp_cases, tolerance=_ROUNDING,
        fast=fast_dualquat.exp, fast_tolerance=_FAST,
        oracles=(Oracle("scipy", scipy_dualquat.exp,
                        Tolerance(1e-12, "the series summed by scipy.linalg.expm of the 8 × 8 product matrix"),
                        requires=("scipy",)),),
    ),
    Derivation(
        "thm-3.4.4", "Theorem 3.4.4", "Closed form e^{(θ̄/2) l} = cos(θ̄/2) + sin(θ̄/2) l", "implemented",
        reference=dualquat.exp, cases=_dq_exp_cases, tolerance=_ROUNDING,
        oracles=(Oracle("power-series", scipy_dualquat.exp_by_series,
                        Tolerance(1e-12, "Σ σᵏ/k! summed with dual quaternion products to 60 terms"),
                        requires=("scipy",)),),
    ),
    Derivation(
        "sec-3.4.5-logarithm", "§3.4.5", "Dual quaternion logarithm ln σ = (θ̄/2) l", "implemented",
        reference=dualquat.log, cases=_canonical_sigma(_dq_unit_cases()), tolerance=_ROUNDING,
        fast=fast_dualquat.log, fast_tolerance=_FAST,
        oracles=(Oracle("scipy", scipy_dualquat.log,
                        Tolerance(1e-8, "scipy.linalg.logm of a defective 8 × 8 matrix: ~1e-9 relative"),
                        requires=("scipy",)),),
    ),
    Derivation(
        "def-3.4.11", "Definition 3.4.11", "Dual quaternion power σ^ρ (screw motion scaled by ρ)", "implemented",
        reference=dualquat.power, cases=_canonical_sigma(_dq_unit_cases(_dq_rho)), tolerance=_ROUNDING,
        oracles=(_dq_oracle(pytransform3d_transformations.power, 1e-9, "pytransform3d goes through (q, s, h, θ)",
                            domain=_single),),
    ),
)
DERIVATIONS = (
    Derivation(
        "def-3.3.1", "Definition 3.3.1", "Quaternion and the Hamilton product", "implemented",
        reference=quaternion.multiply,
        functions=("fgraphics.quaternion.multiply", "fgraphics.quaternion.pure",
                   "fgraphics.interop.quaternion_to_scalar_last", "fgraphics.interop.quaternion_from_scalar_last",
                   "fgraphics.interop.to_numpy_quaternion", "fgraphics.interop.from_numpy_quaternion"),
        cases=_product_cases(unit=False), tolerance=_ROUNDING, fast=fast_quaternion.multiply, fast_tolerance=_FAST,
        oracles=(_oracle(_PT3D, pytransform3d_rotations.multiply), _oracle(_NPQ, numpy_quaternion.multiply),
                 _oracle(_DRJIT, drjit.multiply)),
    ),
    Derivation(
        "sec-3.3.2-composition", "§3.3.2", "Composition of rotations L_q ∘ L_p = L_qp", "implemented",
        reference=quaternion.multiply, cases=_product_cases(unit=True), tolerance=_ROUNDING,
        oracles=(_oracle(_SCIPY, scipy_rotations.multiply),),
    ),
    Derivation(
        "def-3.3.2", "Definition 3.3.2", "Quaternion conjugate", "implemented",
        reference=quaternion.conjugate, cases=_q_cases(False, True), tolerance=_ROUNDING,
        oracles=(_oracle(_PT3D, pytransform3d_rotations.conjugate), _oracle(_NPQ, numpy_quaternion.conjugate)),
    ),
    Derivation(
        "def-3.3.3", "Definition 3.3.3", "Quaternion norm", "implemented",
        reference=quaternion.norm, functions=("fgraphics.quaternion.norm", "fgraphics.quaternion.normalize"),
        cases=_q_cases(False, True), tolerance=_ROUNDING, oracles=(_oracle(_NPQ, numpy_quaternion.norm),),
    ),
    Derivation(
        "def-3.3.4", "Definition 3.3.4", "Quaternion inverse", "implemented",
        reference=quaternion.inverse, cases=_q_cases(True, True), tolerance=_ROUNDING,
        oracles=(_oracle(_NPQ, numpy_quaternion.inverse), ),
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
                   "fgraphics.quaternion.canonical", "fgraphics.quaternion.same_rotation",
                   "fgraphics.interop.to_scipy_rotation", "fgraphics.interop.from_scipy_rotation"),
        cases=_rotate_cases, tolerance=_ROUNDING, fast=fast_quaternion.rotate, fast_tolerance=_FAST,
        oracles=(_oracle(_SCIPY, scipy_rotations.rotate), _oracle(_PT3D, pytransform3d_rotations.rotate),
                 _oracle(_NPQ, numpy_quaternion.rotate)),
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
                   "fgraphics.quaternion.axis_angle_from_quaternion",
                   "fgraphics.quaternion.quaternion_from_rotation_vector"),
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
        fast=fast_quaternion.exp, fast_tolerance=_FAST,
        oracles=(_oracle(_SCIPY, scipy_rotations.exp, 1e-12,
                         "the series summed by scipy.linalg.expm (Padé, scaling and squaring): ~1e-15"),),
    ),
    Derivation(
        "thm-3.3.2", "Theorem 3.3.2", "Closed form e^q = e^{q0}(cos θ + û sin θ)", "implemented",
        reference=quaternion.exp, cases=_q_cases(False, True), tolerance=_ROUNDING,
        oracles=(_oracle(_NPQ, numpy_quaternion.exp), _oracle(_DRJIT, drjit.exp, domain=_has_vector_part)),
    ),
    Derivation(
        "sec-3.3.3-logarithm", "§3.3.3", "Quaternion logarithm ln q = ln|q| + ûθ", "implemented",
        reference=quaternion.log, cases=_log_cases, tolerance=_ROUNDING,
        fast=fast_quaternion.log, fast_tolerance=_FAST,
        oracles=(Oracle(_SCIPY, scipy_rotations.log,
                        Tolerance(1e-9, "scipy.linalg.logm (inverse scaling and squaring): ~1e-12 relative, but "
                                        "absolute at θ → 0 (7.5e-4 relative at θ = 1e-12): compared absolutely below "
                                        "|ln q| = 1", scale=1.0), requires=("scipy.spatial.transform",)),
                 _oracle(_NPQ, numpy_quaternion.log),
                 Oracle(_DRJIT, drjit.log,
                        Tolerance(1e-12, "drjit's log: float64 rounding, but its vector part is absolute near θ = 0 "
                                         "(θ = 1e-12 comes back as 0): compared absolutely below |ln q| = 1",
                                  scale=1.0), requires=("drjit.scalar",), domain=_has_vector_part)),
    ),
    Derivation(
        "def-3.3.7", "Definition 3.3.7", "Quaternion power q^ρ = |q|^ρ(cos ρθ + û sin ρθ)", "implemented",
        reference=quaternion.power, cases=_power_cases, tolerance=_ROUNDING,
        oracles=(_oracle(_SCIPY, scipy_rotations.power, 1e-10, "scipy goes through the rotation vector: ~1e-15"),
                 _oracle(_NPQ, numpy_quaternion.power, 1e-12)),
    ),
    *DUAL_DERIVATIONS,
)
