"""Registry, chapters 3.0–3.2: animation, deformation, keyframing and rigging."""

from __future__ import annotations

from .. import animation, deformation, kinematics, splines
from ..fast import deformation as fast_deformation
from ..oracles import in_house
from ..oracles.closed_form import deformation as closed_form_deformation
from ..oracles.pytransform3d import transformations as pytransform3d_transformations
from ..oracles.scipy import deformation as scipy_deformation
from ..oracles.scipy import splines as scipy_splines
from . import readers
from .cases import deformation as cases
from .core import Case, Derivation, Oracle, Tolerance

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


DERIVATIONS = (
    Derivation("def-3.0.1", "Definition 3.0.1", "Animation: a keyframed state q(t) driving a model p = f(q)",
               "implemented", reference=animation.animate,
               functions=(animation.animate, animation.keyframed_joint_rotations,
                          animation.keyframed_positions, animation.SkinnedMesh,
                          animation.CageMesh),
               cases=cases.animation_cases, tolerance=Tolerance(1e-12, "slerps and products of rigid motions: rounding"),
               oracles=(Oracle("scipy", scipy_deformation.animation,
                               Tolerance(1e-10, "scipy's Slerp (via rotation vectors) and Rotation composition: "
                                               "rounding, measured ≤ 1e-14"), ("scipy", "pytransform3d"),
                               domain=lambda c: not c.undefined),)),
    Derivation(
        "def-3.2.1", "Definition 3.2.1", "Keyframing: a C¹ Catmull–Rom animation curve through the keys",
        "implemented", reference=splines.catmull_rom,
        functions=(splines.catmull_rom, splines.catmull_rom_derivative,
                   splines.catmull_rom_segments, splines.c1_jumps,
                   splines.constant_speed_samples),
        cases=cases.keys_cases, tolerance=_ROUNDING, oracles=(_scipy(scipy_splines.catmull_rom),),
    ),
    Derivation(
        "sec-3.2-bezier-curves", "§3.2", "Bézier animation curves (de Casteljau)", "implemented",
        reference=splines.bezier, functions=(splines.bezier, splines.bezier_derivative),
        cases=cases.bezier_cases, tolerance=_ROUNDING,
        oracles=(_scipy(scipy_splines.bezier, 1e-12, "Bernstein basis (scipy BPoly) vs de Casteljau: rounding"),),
    ),
    Derivation(
        "sec-3.2-keyframed-rotations", "§3.2", "Keyframed rotations: slerp between consecutive keys",
        "implemented", reference=splines.keyframed_rotation, cases=cases.rotation_key_cases, tolerance=_ROUNDING,
        oracles=(Oracle("scipy", scipy_splines.same_sign_as(scipy_splines.keyframed_rotation),
                        Tolerance(1e-12, "scipy's Slerp through rotation vectors: rounding"),
                        requires=("scipy.spatial.transform",)),),
    ),
    Derivation("sec-3.1-free-form-deformation", "§3.1", "Free-form deformation by a trivariate Bernstein lattice",
               "implemented", reference=deformation.ffd_deform,
               functions=(deformation.ffd_deform, deformation.ffd_coordinates,
                          deformation.ffd_lattice),
               cases=cases.ffd_cases, tolerance=Tolerance(1e-12, "a tensor-product Bernstein sum: rounding"),
               oracles=(Oracle("de-casteljau", closed_form_deformation.ffd_de_casteljau,
                               Tolerance(1e-12, "repeated linear interpolation of the same lattice: rounding"),
                               domain=lambda c: not c.undefined),
                        Oracle("scipy", scipy_deformation.ffd,
                               Tolerance(1e-12, "scipy's BPoly Bernstein basis, tensor-contracted: rounding"),
                               ("scipy.interpolate",), domain=lambda c: not c.undefined))),
    Derivation("sec-3.1-cage-deformation", "§3.1", "Cage-based deformation with 2-D mean value coordinates",
               "implemented", reference=deformation.mean_value_coordinates,
               functions=(deformation.mean_value_coordinates, deformation.cage_deform,
                          deformation.check_polygon),
               cases=cases.mvc_cases, tolerance=Tolerance(1e-12, "tangents of half angles: rounding"),
               oracles=(Oracle("quadrature", closed_form_deformation.mvc_quadrature,
                               Tolerance(1e-6, "the defining integral over 2·10⁵ directions by the midpoint rule: "
                                               "O(N⁻²) away from the cage, measured 4e-10"),
                               domain=lambda c: not c.undefined and "edge" not in c.name),)),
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
                               domain=_off_cage),)),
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
                               ("scipy",),
                               domain=lambda c: not c.undefined),)),
    Derivation("def-3.2.2", "Definition 3.2.2", "Rigging: the joint hierarchy's world and skinning transforms",
               "implemented", reference=kinematics.world_transforms,
               functions=(kinematics.world_transforms, kinematics.joint_order,
                          kinematics.skinning_transforms, kinematics.local_transforms,
                          kinematics.joint_positions),
               cases=cases.skeleton_cases, tolerance=Tolerance(1e-12, "products of a few 4 × 4 matrices: rounding"),
               oracles=(Oracle("pytransform3d", pytransform3d_transformations.world,
                               Tolerance(1e-12, "TransformManager's graph composition: rounding"),
                               ("pytransform3d",), domain=lambda c: not c.undefined),
                        Oracle("dual-quaternions", in_house.world_dualquats,
                               Tolerance(1e-12, "unit dual quaternions composed along each path: rounding"),
                               domain=lambda c: not c.undefined, kind="in-house",
                               uses="fgraphics.dualquat (matrix ↔ dual quaternion, the product)"))),
)
