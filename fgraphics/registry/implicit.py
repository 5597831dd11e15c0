"""Registry, §2.1.1–§2.1.2: implicit surfaces (normal, tangent plane, sign tests, curvature from the gradient and
Hessian) and parameterised curves (sampling and the closest parameter)."""

from __future__ import annotations

from .. import implicit, parametric
from ..oracles.closed_form import parametric as closed_form_parametric
from ..oracles.sympy import surfaces as sympy_surfaces
from .cases import implicit as cases
from .core import Derivation, Oracle, Tolerance
from .equations import Equation

_CURVATURE = Tolerance(1e-10, "float64 rounding of Goldman's formulas in the gradient and the Hessian (a 3 × 3 adjugate "
                              "and |∇f|⁴); the curvatures of the cases are O(0.1–1)")


def _chart(oracle):
    return (Oracle("sympy-parametric-chart", oracle,
                   Tolerance(1e-9, "the chart's principal curvatures at 30 digits vs Goldman's formula in float64"),
                   ("sympy", "mpmath")),)


DERIVATIONS = (
    Derivation("def-2.1.1", "Definition 2.1.1", "Implicit surface: normal, tangent plane, sign test; Gaussian curvature",
               "implemented", reference=implicit.implicit_gaussian_curvature,
               functions=(implicit.implicit_gaussian_curvature,
                          implicit.implicit_principal_curvatures, implicit.implicit_normal,
                          implicit.tangent_plane_residual, implicit.classify,
                          implicit.union, implicit.intersection,
                          implicit.difference, implicit.implicit_curve_curvature),
               cases=cases.implicit_cases, tolerance=_CURVATURE,
               oracles=_chart(sympy_surfaces.implicit_gaussian_curvature_parametric),
               equation=Equation(r"S = \{\mathbf{x} : f(\mathbf{x}) = 0\},\quad \mathbf{n} = \nabla f(\mathbf{p}),\quad"
                                 r" K = \frac{\nabla f^T \operatorname{adj}(\nabla^2 f)\nabla f}{\|\nabla f\|^4}",
                                 errata=("E2.1-1",))),
    Derivation("sec-2.1.1-implicit-mean-curvature", "§2.1.1 (Definition 2.1.1)",
               "Mean curvature of an implicit surface, H = −½ div(∇f/‖∇f‖)", "implemented",
               reference=implicit.implicit_mean_curvature, functions=(implicit.implicit_mean_curvature,),
               cases=cases.implicit_cases, tolerance=_CURVATURE,
               oracles=_chart(sympy_surfaces.implicit_mean_curvature_parametric),
               equation=Equation(r"H = \frac{\nabla f \, \nabla^2 f \, \nabla f^T - \|\nabla f\|^2"
                                 r" \operatorname{tr} \nabla^2 f}{2\|\nabla f\|^3}")),
    Derivation("def-2.1.2", "Definition 2.1.2", "Parameterised curve: sampling, and the closest parameter t*",
               "implemented", reference=parametric.closest_parameter,
               functions=(parametric.closest_parameter, parametric.on_curve,
                          parametric.sample_curve),
               cases=cases.parametric_cases,
               tolerance=Tolerance(1e-12, "Newton to rounding on the same curve"),
               oracles=(Oracle("closed-form", closed_form_parametric.closest,
                               Tolerance(1e-9, "the circle's polar angle; the parabola's cubic by numpy's "
                                               "companion-matrix roots (≈ 1e-12 relative)")),),
               equation=Equation(r"C = \{\gamma(t) : t \in \mathcal{D}\},\quad t^* = \operatorname{argmin}_{t \in \mathcal{D}}"
                                 r" \|\gamma(t) - \mathbf{x}\|")),
)
