"""Registry, chapter 3.4: dual numbers, dual quaternions, rigid transformations as unit dual quaternions, and screw
motion."""

from __future__ import annotations

import numpy as np

from .. import dual, dualquat, interop
from ..fast import dualquat as fast_dualquat
from ..oracles.pytransform3d import transformations as pytransform3d_transformations
from ..oracles.scipy import dualquat as scipy_dualquat
from ..oracles.sympy import dual as sympy_dual
from .cases import dualquat as cases
from .core import Case, Derivation, Oracle, Tolerance, defined, every_case
from .equations import Equation

_ROUNDING = Tolerance(1e-12, "float64 rounding of a few products and sums")
_FAST = Tolerance(1e-12, "drjit float64 kernels of the same formulas: rounding only")


def _dq_oracle(function, value=1e-12, reason="float64 rounding; the same quantity computed independently",
               domain=defined):
    return Oracle("pytransform3d", function, Tolerance(value, reason), requires=("pytransform3d.transformations",),
                  domain=domain)


def _single(case: Case) -> bool:
    """pytransform3d's screw functions take one dual quaternion at a time."""
    return all(np.ndim(x) <= 1 for x in case.inputs.values())


_SYMPY = lambda f, value=1e-13: Oracle("sympy", f, Tolerance(value, "exact arithmetic at 30 digits"),  # noqa: E731
                                       requires=("sympy",), domain=every_case)

DERIVATIONS = (
    Derivation(
        "def-3.4.1", "Definition 3.4.1", "Dual number and its product (ε² = 0)", "implemented",
        reference=dual.multiply, functions=(dual.multiply, dual.Dual),
        cases=cases.dual_cases, tolerance=_ROUNDING, oracles=(_SYMPY(sympy_dual.multiply),),
        equation=Equation(r"\bar{d} = a + \epsilon b,\ \epsilon^2 = 0,\quad (a_1 + \epsilon b_1)(a_2 + \epsilon"
                          r" b_2) = a_1 a_2 + \epsilon(a_1 b_2 + b_1 a_2)"),
    ),
    Derivation(
        "def-3.4.2", "Definition 3.4.2", "Dual number inverse", "implemented",
        reference=dual.inverse, cases=cases.dual_inverse_cases, tolerance=_ROUNDING,
        oracles=(_SYMPY(sympy_dual.inverse),),
        equation=Equation(r"\bar{d}^{-1} = \frac{1}{a}\left(1 - \epsilon\frac{b}{a}\right),\quad a \neq 0"),
    ),
    Derivation(
        "sec-3.4.1-dual-functions", "§3.4.1", "f(a + εb) = f(a) + ε b f'(a): forward-mode derivatives",
        "implemented", reference=dual.derivative,
        functions=(dual.derivative, dual.sin, dual.cos, dual.tan,
                   dual.exp, dual.log, dual.sqrt, dual.power),
        cases=cases.dual_function_cases, tolerance=_ROUNDING,
        oracles=(_SYMPY(sympy_dual.derivative, 1e-12),),
        equation=Equation(r"f(a + \epsilon b) = f(a) + \epsilon b\frac{f''(a)}{1!} + \epsilon^2"
                          r" b^2\frac{f''(a)}{2!} + \dots",
                          corrected=r"f(a + \epsilon b) = f(a) + \epsilon b f'(a)",
                          errata=("E3.4-1",)),
    ),
    Derivation(
        "def-3.4.3", "Definition 3.4.3", "Dual quaternion and its product", "implemented",
        reference=dualquat.multiply, cases=cases.general_dq_cases(("sigma1", "sigma2")), tolerance=_ROUNDING,
        oracles=(_dq_oracle(pytransform3d_transformations.multiply),),
        equation=Equation(r"\sigma = p + \epsilon q,\quad \sigma_1 \otimes \sigma_2 = p_1 p_2 + \epsilon(p_1 q_2 +"
                          r" q_1 p_2)"),
    ),
    Derivation(
        "def-3.4.4", "Definition 3.4.4", "Dual conjugate σ• = p − εq", "implemented",
        reference=dualquat.dual_conjugate, cases=cases.general_dq_cases(("sigma",)), tolerance=_ROUNDING,
        oracles=(Oracle("matrix-form", scipy_dualquat.dual_conjugate,
                        Tolerance(1e-12, "an 8 × 8 diagonal sign matrix (numpy)")),),
        equation=Equation(r"\sigma^\bullet = p - \epsilon q"),
    ),
    Derivation(
        "def-3.4.5", "Definition 3.4.5", "Quaternion conjugate σ* = p* + εq*", "implemented",
        reference=dualquat.quaternion_conjugate, cases=cases.general_dq_cases(("sigma",)), tolerance=_ROUNDING,
        oracles=(_dq_oracle(pytransform3d_transformations.quaternion_conjugate),),
        equation=Equation(r"\sigma^* = p^* + \epsilon q^*"),
    ),
    Derivation(
        "def-3.4.6", "Definition 3.4.6", "Composite conjugate σ° = p* − εq*", "implemented",
        reference=dualquat.composite_conjugate, cases=cases.general_dq_cases(("sigma",)), tolerance=_ROUNDING,
        oracles=(_dq_oracle(pytransform3d_transformations.composite_conjugate),),
        equation=Equation(r"\sigma^\circ = (\sigma^*)^\bullet = p^* - \epsilon q^*"),
    ),
    Derivation(
        "def-3.4.7", "Definition 3.4.7", "Unit dual quaternion and the dual-number norm", "implemented",
        reference=dualquat.norm,
        functions=(dualquat.norm, dualquat.is_unit, dualquat.normalize),
        cases=cases.general_dq_cases(("sigma",)), tolerance=_ROUNDING,
        oracles=(Oracle("matrix-form", scipy_dualquat.norm,
                        Tolerance(1e-12, "√ of the dual number σσ* from the 8 × 8 product matrix (numpy)")),),
        equation=Equation(r"\sigma \times \sigma^* = 1",
                          corrected=r"\sigma \otimes \sigma^* = 1 \iff |p| = 1,\ p_0 q_0 + \mathbf{p} \cdot"
                          r" \mathbf{q} = 0,\quad \|\sigma\| = \sqrt{\sigma \otimes \sigma^*} = |p| + \epsilon"
                          r"\frac{p_0 q_0 + \mathbf{p} \cdot \mathbf{q}}{|p|}",
                          errata=("E3.4-3",)),
    ),
    Derivation(
        "sec-3.4.2-inverse", "§3.4.2", "Dual quaternion inverse σ⁻¹ = p⁻¹(1 − ε q p⁻¹)", "implemented",
        reference=dualquat.inverse, cases=cases.general_dq_cases(("sigma",)), tolerance=_ROUNDING,
        oracles=(Oracle("matrix-form", scipy_dualquat.inverse,
                        Tolerance(1e-10, "inverse of the 8 × 8 product matrix (numpy LU): conditioning of |p|")),),
        equation=Equation(r"\sigma^{-1} = p^{-1}(1 - \epsilon q p^{-1}),\quad p \neq 0"),
    ),
    Derivation(
        "def-3.4.8", "Definition 3.4.8", "Dual quaternion operator L_σ(v) = 𝔇⁻¹(σ 𝔇(v) σ°)", "implemented",
        reference=dualquat.transform,
        functions=(dualquat.transform, dualquat.transform_sandwich,
                   dualquat.canonical),
        cases=cases.dq_unit_cases(cases.rotate_points), tolerance=_ROUNDING, fast=fast_dualquat.transform,
        fast_tolerance=_FAST, oracles=(_dq_oracle(pytransform3d_transformations.transform),),
        equation=Equation(r"L_\sigma(\mathbf{v}) = \mathfrak{D}^{-1}(\sigma \otimes \mathfrak{D}(\mathbf{v})"
                          r" \otimes \sigma^\circ),\quad \mathfrak{D}(\mathbf{v}) = 1 + \epsilon\mathbf{v}"),
    ),
    Derivation(
        "thm-3.4.1", "Theorem 3.4.1", "σ = r + (ε/2) t r is the rigid motion L_r(x) + t", "implemented",
        reference=dualquat.dualquat_from_rotation_translation,
        functions=(dualquat.dualquat_from_rotation_translation,
                   dualquat.rotation_translation_from_dualquat),
        cases=cases.rt_cases, tolerance=_ROUNDING, oracles=(_dq_oracle(pytransform3d_transformations.from_rotation_translation),),
        equation=Equation(r"\sigma = r + \frac{\epsilon}{2}\mathbf{t}r\ \Rightarrow\ L_\sigma(\mathbf{v}) ="
                          r" L_r(\mathbf{v}) + \mathbf{t}"),
    ),
    Derivation(
        "sec-3.4.3-homogeneous-matrix", "§3.4.3", "Homogeneous matrix of a unit dual quaternion", "implemented",
        reference=dualquat.matrix_from_dualquat,
        functions=(dualquat.matrix_from_dualquat, dualquat.dualquat_from_matrix),
        cases=cases.dq_unit_cases(), tolerance=_ROUNDING, oracles=(_dq_oracle(pytransform3d_transformations.matrix),),
        equation=Equation(r"\mathbf{T}(\sigma) = \begin{bmatrix} R(r) & \mathbf{t} \\"
                          r" \mathbf{0}^T & 1 \end{bmatrix},\quad \mathbf{t} = 2\, q r^*"),
    ),
    Derivation(
        "def-3.4.9", "Definition 3.4.9", "Screw coordinates (l̂, m = p × l̂) of a line", "implemented",
        reference=dualquat.screw_coordinates, cases=cases.line_cases, tolerance=_ROUNDING,
        oracles=(_dq_oracle(pytransform3d_transformations.screw_coordinates, domain=every_case),),
        equation=Equation(r"(\hat{\mathbf{l}}, \mathbf{m}),\quad \mathbf{m} = \mathbf{p} \times \hat{\mathbf{l}},"
                          r"\quad \mathbf{p}_\perp = \hat{\mathbf{l}} \times \mathbf{m}"),
    ),
    Derivation(
        "thm-3.4.2", "Theorem 3.4.2", "Screw axis (l̂, m), angle θ and translation d of a rigid motion",
        "implemented", reference=dualquat.screw_from_dualquat,
        functions=(dualquat.screw_from_dualquat, dualquat.screw_from_transform,
                   interop.screw_to_pytransform3d, interop.screw_from_pytransform3d),
        cases=cases.screw_cases, tolerance=Tolerance(1e-9, "cot(θ/2) amplifies rounding near θ = 0; (l̂, m, θ, d) ≡ "
                                                     "(−l̂, −m, −θ, −d), the same screw", up_to_sign=True),
        equivalent_mutants={"sign": "(−l̂, −m, −θ, −d) is the same screw motion: judged up to sign"},
        # pytransform3d gives the identity the axis (1, 0, 0) by convention; we raise: not asked of it
        oracles=(_dq_oracle(pytransform3d_transformations.screw_from_dualquat, 1e-9,
                            "cot(θ/2) and atan2 near θ = 1e-12 amplify rounding in both",
                            domain=lambda case: not case.undefined),),
        equation=Equation(r"\hat{\mathbf{l}} = \hat{\mathbf{u}},\quad \mathbf{m} = \frac{1}{2}\left(\mathbf{t}"
                          r" \times \hat{\mathbf{l}} - \hat{\mathbf{l}} \times (\hat{\mathbf{l}} \times \mathbf{t})"
                          r"\cot\frac{\theta}{2}\right),\quad d = \mathbf{t} \cdot \hat{\mathbf{l}}",
                          errata=("E3.4-2", "Naming-pitch")),
    ),
    Derivation(
        "thm-3.4.3", "Theorem 3.4.3", "Screw form σ = cos(θ̄/2) + sin(θ̄/2) l", "implemented",
        reference=dualquat.dualquat_from_screw, cases=cases.from_screw_cases, tolerance=_ROUNDING,
        oracles=(_dq_oracle(pytransform3d_transformations.dualquat_from_screw, 1e-10,
                            "pytransform3d goes through the pitch h = d/θ: rounding grows as θ → 0"),),
        equation=Equation(r"\sigma = \cos\frac{\bar{\theta}}{2} + \sin\frac{\bar{\theta}}{2}\, l,\quad"
                          r" \bar{\theta} = \theta + \epsilon d,\ l = \hat{\mathbf{l}} + \epsilon\mathbf{m}",
                          errata=("E3.4-2",)),
    ),
    Derivation(
        "def-3.4.10", "Definition 3.4.10", "Dual quaternion exponential (the series)", "implemented",
        reference=dualquat.exp, cases=cases.dq_exp_cases, tolerance=_ROUNDING,
        fast=fast_dualquat.exp, fast_tolerance=_FAST,
        oracles=(Oracle("scipy", scipy_dualquat.exp,
                        Tolerance(1e-12, "the series summed by scipy.linalg.expm of the 8 × 8 product matrix"),
                        requires=("scipy",)),),
        equation=Equation(r"e^\sigma = \sum_{k=0}^{\infty} \frac{\sigma^k}{k!}"),
    ),
    Derivation(
        "thm-3.4.4", "Theorem 3.4.4", "Closed form e^{(θ̄/2) l} = cos(θ̄/2) + sin(θ̄/2) l", "implemented",
        reference=dualquat.exp, cases=cases.dq_exp_cases, tolerance=_ROUNDING,
        oracles=(Oracle("power-series", scipy_dualquat.exp_by_series,
                        Tolerance(1e-12, "Σ σᵏ/k! summed with dual quaternion products to 60 terms"),
                        requires=("scipy",)),),
        equation=Equation(r"e^{\frac{\bar{\theta}}{2} l} = \cos\frac{\bar{\theta}}{2} +"
                          r" \sin\frac{\bar{\theta}}{2}\, l"),
    ),
    Derivation(
        "sec-3.4.5-logarithm", "§3.4.5", "Dual quaternion logarithm ln σ = (θ̄/2) l", "implemented",
        reference=dualquat.log, cases=cases.canonical_sigma(cases.dq_unit_cases()), tolerance=_ROUNDING,
        fast=fast_dualquat.log, fast_tolerance=_FAST,
        oracles=(Oracle("scipy", scipy_dualquat.log,
                        Tolerance(1e-8, "scipy.linalg.logm of a defective 8 × 8 matrix: ~1e-9 relative"),
                        requires=("scipy",)),),
        equation=Equation(r"\ln\sigma = \frac{\bar{\theta}}{2}\, l"),
    ),
    Derivation(
        "def-3.4.11", "Definition 3.4.11", "Dual quaternion power σ^ρ (screw motion scaled by ρ)", "implemented",
        reference=dualquat.power, cases=cases.canonical_sigma(cases.dq_unit_cases(cases.dq_rho)), tolerance=_ROUNDING,
        oracles=(_dq_oracle(pytransform3d_transformations.power, 1e-9, "pytransform3d goes through (q, s, h, θ)",
                            domain=_single),),
        equation=Equation(r"\sigma^\rho = \cos\frac{\rho\bar{\theta}}{2} + \sin\frac{\rho\bar{\theta}}{2}\, l,"
                          r"\quad \rho \in \mathbb{R}"),
    ),
)
