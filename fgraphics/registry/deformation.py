"""Registry, chapters 3.0–3.2: animation, deformation, keyframing and rigging."""

from __future__ import annotations

import numpy as np

from .. import animation, deformation, kinematics, splines
from ..fast import deformation as fast_deformation
from ..oracles import in_house
from ..oracles.closed_form import deformation as closed_form_deformation
from ..oracles.pytransform3d import transformations as pytransform3d_transformations
from ..oracles.scipy import deformation as scipy_deformation
from ..oracles.scipy import splines as scipy_splines
from . import readers
from .cases import deformation as cases
from .core import Case, Derivation, Oracle, Regime, Tolerance
from .equations import Equation

_ROUNDING = Tolerance(1e-12, "float64 rounding; the same curve evaluated in another basis")


def _simulate(x, velocity, masses, springs, stiffness, rest, dt, steps, damping=0.0, method="symplectic"):
    return deformation.mass_spring_simulate(x, velocity, masses, springs, stiffness, rest, dt, steps,
                                            damping=damping, method=method)[0][-1]


def _mvc_3d(V, F, points):
    return deformation.mean_value_coordinates_3d(V, F, points)


def _off_cage(case: Case) -> bool:
    """The quadrature's domain: points off the cage (its kernel is singular on it)."""
    return not case.undefined and "vertex" not in case.name


def _scipy(function, value=1e-12, reason="float64 rounding; scipy's own construction"):
    return Oracle("scipy", function, Tolerance(value, reason), requires=("scipy.interpolate",))


def _winding(case: Case) -> np.ndarray:
    return cases.winding(case.inputs["cage"], case.inputs["points"])


def _convex_inside(case: Case) -> bool:
    """A convex cage with every point strictly inside (where the quadrature oracle's rays hit the cage once)."""
    return cases.is_convex(case.inputs["cage"]) and bool(np.all(np.abs(_winding(case)) == 1))


DERIVATIONS = (
    Derivation("def-3.0.1", "Definition 3.0.1", "Animation: a keyframed state q(t) driving a model p = f(q)",
               "implemented", reference=animation.animate,
               functions=(animation.animate, animation.keyframed_joint_rotations,
                          animation.keyframed_positions, animation.SkinnedMesh,
                          animation.CageMesh),
               cases=cases.animation_cases, tolerance=Tolerance(1e-12, "slerps and products of rigid motions: rounding"),
               oracles=(Oracle("scipy", scipy_deformation.animation,
                               Tolerance(1e-10, "scipy's Slerp (via rotation vectors) and Rotation composition: "
                                               "rounding, measured ≤ 1e-14"), ("scipy", "pytransform3d")),),
               equation=Equation(r"\mathbf{p}(t) = f(\mathbf{q}(t)),\quad t = 0, 1, \dots, \text{FRAMES} - 1")),
    Derivation(
        "def-3.2.1", "Definition 3.2.1", "Keyframing: a C¹ Catmull–Rom animation curve through the keys",
        "implemented", reference=splines.catmull_rom,
        functions=(splines.catmull_rom, splines.catmull_rom_derivative,
                   splines.catmull_rom_segments, splines.c1_jumps,
                   splines.constant_speed_samples),
        cases=cases.keys_cases, tolerance=_ROUNDING, oracles=(_scipy(scipy_splines.catmull_rom),),
        equation=Equation(r"\gamma(u) = h_{00}(u)\mathbf{q}_i + h_{10}(u)\mathbf{m}_i + h_{01}(u)\mathbf{q}_{i+1}"
                          r" + h_{11}(u)\mathbf{m}_{i+1},\quad \mathbf{m}_i = \frac{\mathbf{q}_{i+1} -"
                          r" \mathbf{q}_{i-1}}{2},\quad \gamma \in C^1"),
    ),
    Derivation(
        "sec-3.2-bezier-curves", "§3.2", "Bézier animation curves (de Casteljau)", "implemented",
        reference=splines.bezier, functions=(splines.bezier, splines.bezier_derivative),
        cases=cases.bezier_cases, tolerance=_ROUNDING,
        oracles=(_scipy(scipy_splines.bezier, 1e-12, "Bernstein basis (scipy BPoly) vs de Casteljau: rounding"),),
        equation=Equation(r"\gamma(t) = \sum_{i=0}^{n} \binom{n}{i} t^i (1 - t)^{n - i}"
                          r" \mathbf{P}_i"),
    ),
    Derivation(
        "sec-3.2-keyframed-rotations", "§3.2", "Keyframed rotations: slerp between consecutive keys",
        "implemented", reference=splines.keyframed_rotation, cases=cases.rotation_key_cases, tolerance=_ROUNDING,
        oracles=(Oracle("scipy", scipy_splines.same_sign_as(scipy_splines.keyframed_rotation),
                        Tolerance(1e-12, "scipy's Slerp through rotation vectors: rounding"),
                        requires=("scipy.spatial.transform",)),),
        equation=Equation(r"q(t) = \operatorname{slerp}(\tau; q_i, q_{i+1}),\quad \tau ="
                          r" \frac{t - t_i}{t_{i+1} - t_i}"),
    ),
    Derivation("sec-3.1-free-form-deformation", "§3.1", "Free-form deformation by a trivariate Bernstein lattice",
               "implemented", reference=deformation.ffd_deform,
               functions=(deformation.ffd_deform, deformation.ffd_coordinates,
                          deformation.ffd_lattice),
               cases=cases.ffd_cases, tolerance=Tolerance(1e-12, "a tensor-product Bernstein sum: rounding"),
               oracles=(Oracle("de-casteljau", closed_form_deformation.ffd_de_casteljau,
                               Tolerance(1e-12, "repeated linear interpolation of the same lattice: rounding")),
                        Oracle("scipy", scipy_deformation.ffd,
                               Tolerance(1e-12, "scipy's BPoly Bernstein basis, tensor-contracted: rounding"),
                               ("scipy.interpolate",))),
               equation=Equation(r"\mathbf{x}' = \sum_{i=0}^{l}\sum_{j=0}^{m}\sum_{k=0}^{n}"
                                 r" B_i^l(s) B_j^m(t) B_k^n(u)\, \mathbf{P}_{ijk},\quad B_i^l(s) ="
                                 r" \binom{l}{i} s^i (1 - s)^{l - i}")),
    Derivation("sec-3.1-cage-deformation", "§3.1", "Cage-based deformation with 2-D mean value coordinates",
               "implemented", reference=deformation.mean_value_coordinates,
               functions=(deformation.mean_value_coordinates, deformation.cage_deform,
                          deformation.check_polygon),
               cases=cases.mvc_cases, tolerance=Tolerance(1e-12, "tangents of half angles: rounding"),
               oracles=(Oracle("quadrature", closed_form_deformation.mvc_quadrature,
                               Tolerance(1e-6, "the defining integral over 2·10⁵ directions by the midpoint rule: "
                                               "O(N⁻²) away from the cage, measured 4e-10"),
                               domain=lambda c: not c.undefined and _convex_inside(c)),
                        Oracle("hormann-floater", closed_form_deformation.mvc_hormann_floater,
                               Tolerance(1e-12, "Hormann and Floater's area form: rounding (outside the cage λ "
                                                "grows with the distance: relative to the largest)"),
                               domain=lambda c: not c.undefined and not np.any(np.isnan(_winding(c))))),
               regimes=(Regime("a convex cage, points inside", _convex_inside, "a formula right only there"),
                        Regime("a non-convex cage, points inside", lambda c: not cases.is_convex(c.inputs["cage"])
                               and np.all(np.abs(_winding(c)) == 1),
                               "angles by arccos (never negative): right for convex cages only"),
                        Regime("points outside the cage", lambda c: np.any(_winding(c) == 0),
                               "angles by arccos, or weights clipped to [0, 1]"),
                        Regime("a point on the cage", lambda c: np.any(np.isnan(_winding(c))),
                               "the 0/0 at an edge or vertex not taken to its limit")),
               equation=Equation(r"\mathbf{x}' = \sum_i \lambda_i(\mathbf{x})\mathbf{c}'_i,\quad \lambda_i"
                                 r" = \frac{w_i}{\sum_j w_j},\quad w_i = \frac{\tan(\alpha_{i-1}/2) +"
                                 r" \tan(\alpha_i/2)}{\|\mathbf{c}_i - \mathbf{x}\|}")),
    Derivation("sec-3.1-cage-deformation-3d", "§3.1",
               "Cage-based deformation with 3-D mean value coordinates (closed triangle cages)", "implemented",
               reference=_mvc_3d, public=deformation.mean_value_coordinates_3d,
               functions=(deformation.mean_value_coordinates_3d, deformation.check_cage,
                          deformation.cage_deform),
               cases=cases.mvc_3d_cases, tolerance=Tolerance(1e-12, "arcsines and sines of the same angles: rounding"),
               fast=fast_deformation.mean_value_coordinates_3d,
               fast_tolerance=Tolerance(1e-10, "the same float64 closed forms summed in another order; the form "
                                               "divides by sᵢ, small near a face's plane (measured ≤ 2e-10 for "
                                               "points outside a 1k-face sphere, 1e-14 inside)"),
               oracles=(Oracle("quadrature", closed_form_deformation.mvc_3d_quadrature,
                               Tolerance(1e-9, "the area form by 160² (faces nearer than 1.5 diameters) or 48² "
                                               "Gauss–Legendre nodes per face: spectral away from the cage "
                                               "(measured ≤ 1e-12; 128² leaves 1e-10 at 0.085 from a face)"),
                               domain=_off_cage),),
               equation=Equation(r"\mathbf{x}' = \sum_j \lambda_j(\mathbf{x})\mathbf{c}'_j,\quad"
                                 r" \lambda_j = \frac{w_j}{\sum_k w_k},\quad w_j(\mathbf{x}) ="
                                 r" \int_{\mathcal{S}^2} \frac{\phi_j(\mathbf{y}(\omega))}{\|\mathbf{y}"
                                 r"(\omega) - \mathbf{x}\|}\, d\omega")),
    Derivation("sec-3.1-mass-spring", "§3.1", "Elastic deformation: a mass–spring system (Hooke's law, damping)",
               "implemented", reference=_simulate, public=deformation.mass_spring_simulate,
               answer=readers.last_positions,
               functions=(deformation.mass_spring_step, deformation.spring_forces,
                          deformation.spring_energy, deformation.spring_jacobians,
                          deformation.mass_spring_simulate, deformation.stability_limit),
               cases=cases.spring_cases, tolerance=Tolerance(1e-12, "the same steps: rounding"),
               oracles=(Oracle("scipy", scipy_deformation.mass_spring_ivp,
                               Tolerance(1e-4, "symplectic and backward Euler are first order: h = 1e-4 over "
                                               "T ≤ 0.1 leaves a global error O(hT) ≤ 1e-5 (measured 8e-6)"),
                               ("scipy",)),),
               equation=Equation(r"m_i \ddot{\mathbf{x}}_i = \sum_{j} \left(-k_{ij}(\|\mathbf{x}_i -"
                                 r" \mathbf{x}_j\| - l_{ij})\hat{\mathbf{d}}_{ij} - c_{ij}((\dot{\mathbf{x}}_i -"
                                 r" \dot{\mathbf{x}}_j) \cdot \hat{\mathbf{d}}_{ij})\hat{\mathbf{d}}_{ij}\right)"
                                 r" + \mathbf{f}_i")),
    Derivation("def-3.2.2", "Definition 3.2.2", "Rigging: the joint hierarchy's world and skinning transforms",
               "implemented", reference=kinematics.world_transforms,
               functions=(kinematics.world_transforms, kinematics.joint_order,
                          kinematics.skinning_transforms, kinematics.local_transforms,
                          kinematics.joint_positions),
               cases=cases.skeleton_cases, tolerance=Tolerance(1e-12, "products of a few 4 × 4 matrices: rounding"),
               oracles=(Oracle("pytransform3d", pytransform3d_transformations.world,
                               Tolerance(1e-12, "TransformManager's graph composition: rounding"),
                               ("pytransform3d",)),
                        Oracle("dual-quaternions", in_house.world_dualquats,
                               Tolerance(1e-12, "unit dual quaternions composed along each path: rounding"),
                               kind="in-house",
                               uses="fgraphics.dualquat (matrix ↔ dual quaternion, the product)")),
               equation=Equation(r"\mathbf{p}' = \left(\sum_{i=1}^n w_i \mathbf{T}_i\right)\mathbf{p},\quad w_i \geq 0,"
                                 r"\ \sum_i w_i = 1,\quad \mathbf{T}_i = \mathbf{W}_i \mathbf{B}_i^{-1}")),
)
