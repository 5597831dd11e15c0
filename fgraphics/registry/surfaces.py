"""Registry, §1.2–§1.5: manifolds and charts, surfaces (fundamental forms, curvature), curves on surfaces, geodesics
and the intrinsic geometry (Christoffel symbols, Laplace–Beltrami)."""

from __future__ import annotations

import numpy as np

from .. import surfaces
from ..fast import surfaces as fast_surfaces
from ..oracles import in_house
from ..oracles.closed_form import surfaces as closed_form_surfaces
from ..oracles.sympy import surfaces as sympy_surfaces
from . import readers
from .cases import surfaces as cases
from .core import Derivation, Oracle, Tolerance, not_computational

# ------------------------------------------------------------------------------------------ the surface family


def _principal_adapter(psi_u, psi_v, psi_uu, psi_uv, psi_vv):
    return tuple(surfaces.principal_curvatures(psi_u, psi_v, psi_uu, psi_uv, psi_vv))


def _fast_principal_adapter(psi_u, psi_v, psi_uu, psi_uv, psi_vv):
    return tuple(fast_surfaces.principal_curvatures(psi_u, psi_v, psi_uu, psi_uv, psi_vv))




# ------------------------------------------------------------------------------------- curves on surfaces


def _darboux_adapter(gamma_1, normal):
    return tuple(surfaces.darboux_frame(gamma_1, normal))


# ------------------------------------------------------------------------------------------ geodesics (Thm 1.5.1)


def _geodesic_points(surface, u0, v0, du0, dv0, t_end, n=101):
    return surfaces.geodesic(surface, u0, v0, du0, dv0, t_end, n=n).x




# --------------------------------------------------------------------------------------------- implicit (§2.1.1)








# -------------------------------------------------------------------------------------------------- entries


_ROUNDING = Tolerance(1e-12, "float64 rounding of a few products of the derivatives")
_CURVATURE = Tolerance(1e-10, "float64 rounding amplified by 1/(EG − F²) and a 2 × 2 eigen-solve; curvatures of the "
                              "family are O(0.1–10) where nonzero, so below 1e-3 (K on the cone, H on the "
                              "catenoid, κ_g on a great circle: rounding-level zeros) absolute", scale=1e-3)


def _sympy(function, tolerance=_ROUNDING, domain=None):
    return (Oracle("sympy", function, tolerance, ("sympy", "mpmath"),
                   domain=domain or (lambda c: not c.undefined)),)


def _defined_scalar_points(case):
    return not case.undefined and np.ndim(case.data.u) == 0




DERIVATIONS = (
    not_computational(
        "def-1.2.1", "Definition 1.2.1", "Topology",
        "a set-theoretic structure (open sets) with nothing to compute; the combinatorial topology of a mesh "
        "(Def 2.1.3) is its computational counterpart",
    ),
    not_computational("def-1.2.2", "Definition 1.2.2", "Manifold",
                      "a topological space locally homeomorphic to ℝⁿ: nothing to compute for a given chart; its "
                      "discrete counterpart, the manifold test of a triangle mesh, is def-2.1.3 "
                      "(fgraphics.mesh.topology.is_manifold)"),
    not_computational("def-1.2.3", "Definition 1.2.3", "Differentiable manifold",
                      "a property of an atlas (C^k charts); what it licenses — Jacobians of charts and of transition "
                      "maps — is computed by def-1.2.4 and checked chart against chart by thm-1.2.1"),
    Derivation("def-1.2.4", "Definition 1.2.4", "Differential (Jacobian) of a map", "implemented",
               reference=surfaces.differential, cases=cases.differential_cases,
               tolerance=Tolerance(1e-9, "fourth-order central differences: ~1e-12, rounding ε/h amplified"),
               oracles=(Oracle("sympy", sympy_surfaces.jacobian, Tolerance(1e-9, "finite differences vs the exact "
                                                                         "Jacobian: truncation h⁴ and ε/h"),
                               ("sympy",), domain=lambda c: not c.undefined),)),
    Derivation("def-1.2.5", "Definition 1.2.5", "Tangent space T_pM = d₀ψ(ℝ²), as its orthogonal projector",
               "implemented", reference=surfaces.tangent_projector, functions=(surfaces.tangent_projector,),
               cases=cases.surface_cases(first_order=True), tolerance=_ROUNDING,
               oracles=_sympy(sympy_surfaces.tangent_space_projector, domain=_defined_scalar_points)),
    Derivation("def-1.2.6", "Definition 1.2.6", "Differential map between manifolds", "implemented",
               reference=surfaces.differential_map, cases=cases.differential_map_cases, tolerance=_ROUNDING,
               oracles=(Oracle("ambient-restriction", closed_form_surfaces.restricted_rotation_differential,
                               Tolerance(1e-12, "R(I − ppᵀ): rounding"), ()),)),
    Derivation("def-1.2.7", "Definition 1.2.7", "Gauss map N̂ = ψ_u × ψ_v / ‖ψ_u × ψ_v‖ (into S²)", "implemented",
               reference=surfaces.gauss_map, cases=cases.surface_cases(first_order=True), tolerance=_ROUNDING,
               oracles=_sympy(sympy_surfaces.gauss_map)),
    Derivation("thm-1.2.1", "Theorem 1.2.1", "The tangent space is independent of the chart", "implemented",
               reference=surfaces.tangent_projector, cases=cases.chart_cases, tolerance=_ROUNDING,
               oracles=(Oracle("sympy-second-chart", sympy_surfaces.tangent_projector_other_chart,
                               Tolerance(1e-12, "the stereographic chart's tangent plane: rounding"),
                               ("sympy", "mpmath")),)),
    Derivation("thm-1.2.2", "Theorem 1.2.2", "Tangent basis {∂ψ/∂x_i} of a parameterised manifold", "implemented",
               reference=surfaces.tangent_basis, functions=(surfaces.tangent_basis,),
               cases=cases.surface_cases(first_order=True), tolerance=_ROUNDING,
               oracles=_sympy(sympy_surfaces.tangent_basis, domain=_defined_scalar_points)),
    Derivation("def-1.3.1", "Definition 1.3.1", "First fundamental form (E, F, G)", "implemented",
               reference=surfaces.first_fundamental_form,
               functions=(surfaces.first_fundamental_form, surfaces.first_form_speed,
                          surfaces.length_on_surface),
               cases=cases.surface_cases(first_order=True),
               tolerance=_ROUNDING, oracles=_sympy(sympy_surfaces.first_fundamental_form)),
    Derivation("sec-1.3-area-element", "§1.3", "Area element √(EG − F²) and surface integrals", "implemented",
               reference=surfaces.area_element,
               functions=(surfaces.area_element, surfaces.surface_integral,
                          surfaces.surface_area, surfaces.total_gaussian_curvature),
               cases=cases.surface_cases(first_order=True), tolerance=_ROUNDING, oracles=_sympy(sympy_surfaces.area_element)),
    Derivation("def-1.3.2", "Definition 1.3.2", "Second fundamental form (e, f, g)", "implemented",
               reference=surfaces.second_fundamental_form, cases=cases.surface_cases(), tolerance=_ROUNDING,
               oracles=_sympy(sympy_surfaces.second_fundamental_form)),
    Derivation("sec-1.3-shape-operator", "§1.3", "Shape operator a = −g⁻¹L (matrix of d_pN̂)", "implemented",
               reference=surfaces.shape_operator, cases=cases.surface_cases(), tolerance=_CURVATURE,
               oracles=_sympy(sympy_surfaces.shape_operator, _CURVATURE)),
    Derivation("def-1.4.1", "Definition 1.4.1", "Normal curvature κ_n = T̂'·N̂ / s' of a curve on the surface",
               "implemented", reference=surfaces.curve_normal_curvature,
               cases=cases.curve_cases(("gamma_1", "gamma_2", "normal")), tolerance=_CURVATURE,
               oracles=_sympy(sympy_surfaces.curve_normal_curvature, _CURVATURE)),
    Derivation("thm-1.4.1", "Theorem 1.4.1", "κ_n(x) = II(x)/I(x) from the fundamental forms", "implemented",
               reference=surfaces.normal_curvature, cases=cases.surface_cases(cases.direction), tolerance=_CURVATURE,
               oracles=_sympy(sympy_surfaces.normal_curvature_along_curve, _CURVATURE, _defined_scalar_points)),
    Derivation("def-1.4.2", "Definition 1.4.2", "Principal curvatures and directions (eigen-pairs of g⁻¹L)",
               "implemented", reference=_principal_adapter, public=surfaces.principal_curvatures,
               functions=(surfaces.principal_curvatures, fast_surfaces.principal_curvatures),
               cases=cases.surface_cases(umbilic_undefined=True), tolerance=_CURVATURE, fast=_fast_principal_adapter,
               fast_tolerance=Tolerance(1e-9, "closed-form 2 × 2 eigen-pairs vs LAPACK: rounding, amplified by "
                                              "1/(κ1 − κ2) in the directions"),
               oracles=_sympy(sympy_surfaces.principal_curvatures, _CURVATURE)),
    Derivation("thm-1.4.2", "Theorem 1.4.2", "Euler's formula κ_n = κ1 cos²θ + κ2 sin²θ", "implemented",
               reference=surfaces.euler_formula, functions=(surfaces.euler_formula,),
               cases=cases.euler_cases, tolerance=_CURVATURE,
               oracles=_sympy(sympy_surfaces.euler_normal_curvature, _CURVATURE, _defined_scalar_points)),
    Derivation("def-1.4.3", "Definition 1.4.3", "Gaussian and mean curvature K = κ1κ2, H = (κ1 + κ2)/2",
               "implemented", reference=surfaces.gaussian_curvature,
               functions=(surfaces.gaussian_curvature, surfaces.mean_curvature,
                          surfaces.mean_of_normal_curvatures),
               cases=cases.surface_cases(), tolerance=_CURVATURE, oracles=_sympy(sympy_surfaces.gaussian_curvature, _CURVATURE)),
    Derivation("sec-1.4.3-mean-curvature", "§1.4.3", "Mean curvature H = ½ tr(g⁻¹L) = mean of κ_n(θ)",
               "implemented", reference=surfaces.mean_curvature, cases=cases.surface_cases(), tolerance=_CURVATURE,
               oracles=_sympy(sympy_surfaces.mean_curvature, _CURVATURE)
               + (Oracle("mean-over-directions", in_house.mean_over_directions,
                         _CURVATURE, (), domain=lambda c: not c.undefined, kind="in-house",
                         uses="surfaces.mean_of_normal_curvatures (the reference's second fundamental form)"),)),
    Derivation("sec-1.4.3-brioschi", "§1.4.3", "K from the first fundamental form alone (Brioschi)", "implemented",
               reference=surfaces.brioschi_gaussian_curvature, functions=(surfaces.brioschi_gaussian_curvature,),
               cases=cases.brioschi_cases, tolerance=_CURVATURE, oracles=_sympy(sympy_surfaces.brioschi, _CURVATURE)),
    Derivation("def-1.5.1", "Definition 1.5.1", "Darboux frame {T̂, Û = N̂ × T̂, N̂}", "implemented",
               reference=_darboux_adapter, public=surfaces.darboux_frame,
               functions=(surfaces.darboux_frame,
                                                     surfaces.curve_on_surface,
                                                     surfaces.darboux_matrix),
               cases=cases.curve_cases(("gamma_1", "normal")), tolerance=_ROUNDING,
               oracles=_sympy(sympy_surfaces.darboux_frame, _CURVATURE)),
    Derivation("def-1.5.2", "Definition 1.5.2", "Geodesic curvature κ_g = [T̂', N̂, T̂] / s'", "implemented",
               reference=surfaces.geodesic_curvature, cases=cases.curve_cases(("gamma_1", "gamma_2", "normal")),
               tolerance=_CURVATURE, oracles=_sympy(sympy_surfaces.geodesic_curvature, _CURVATURE)),
    Derivation("def-1.5.3", "Definition 1.5.3", "Geodesic torsion τ_g = Û'·N̂ / s'", "implemented",
               reference=surfaces.geodesic_torsion, cases=cases.curve_cases(("gamma_1", "normal", "normal_1")),
               tolerance=_CURVATURE, oracles=_sympy(sympy_surfaces.geodesic_torsion, _CURVATURE)),
    Derivation("def-1.5.4", "Definition 1.5.4", "Geodesic test κ_g = 0", "implemented",
               reference=surfaces.is_geodesic, cases=cases.curve_cases(("gamma_1", "gamma_2", "normal")),
               tolerance=Tolerance(0.5, "booleans: any disagreement is an error of 1", measure="absolute"),
               oracles=_sympy(sympy_surfaces.is_geodesic)),
    Derivation("sec-1.5.2-christoffel-symbols", "§1.5.2", "Christoffel symbols Γᵏᵢⱼ (extrinsic and intrinsic)",
               "implemented", reference=surfaces.christoffel_symbols,
               functions=(surfaces.christoffel_symbols,
                          surfaces.christoffel_symbols_from_metric),
               cases=cases.surface_cases(), tolerance=_CURVATURE,
               oracles=_sympy(sympy_surfaces.christoffel_from_metric, _CURVATURE)
               + (Oracle("intrinsic-formula", in_house.intrinsic_christoffel, _CURVATURE, (),
                         domain=lambda c: not c.undefined, kind="in-house",
                         uses="surfaces.christoffel_symbols_from_metric (Γ from E, F, G and their derivatives)"),)),
    Derivation("thm-1.5.1", "Theorem 1.5.1", "Geodesics by the geodesic equation (locally shortest)", "implemented",
               reference=_geodesic_points, public=surfaces.geodesic, answer=readers.path_points,
               functions=(surfaces.geodesic,), cases=cases.geodesic_cases,
               tolerance=Tolerance(1e-9, "DOP853 at rtol = atol = 1e-12 over t ≤ 3"),
               oracles=(Oracle("closed-form", closed_form_surfaces.geodesic,
                               Tolerance(1e-9, "great circles and helices vs the ODE solution at rtol 1e-12"),
                               ("sympy",),
                               domain=lambda c: not c.undefined),)),
    Derivation("def-1.6.1", "Definition 1.6.1", "Laplace–Beltrami operator in coordinates", "implemented",
               reference=surfaces.laplace_beltrami, cases=cases.surface_cases(cases.scalar_field, exclude=("sphere r = 2",)),
               tolerance=_CURVATURE, oracles=_sympy(sympy_surfaces.laplace_beltrami, _CURVATURE, _defined_scalar_points)),
    Derivation("thm-1.6.1", "Theorem 1.6.1", "Δ_M x = 2H N̂ (with the notes' κ_n sign; printed −2H N̂)",
               "implemented", reference=surfaces.laplace_beltrami_of_position, cases=cases.surface_cases(),
               tolerance=_CURVATURE, oracles=_sympy(sympy_surfaces.laplace_beltrami_of_position, _CURVATURE)),
)
