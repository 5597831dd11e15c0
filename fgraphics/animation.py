"""The animation loop (Def 3.0.1): a state q(t), keyframed in time (Def 3.2.1), drives a model p = f(q) (§3.0) —
a skinned mesh (Def 3.2.2 with §3.5's blends) or a cage-deformed mesh (§3.1) — frame by frame.

Conventions: states are what the models take — per-joint unit quaternions ``(n_joints, 4)`` for a
:class:`SkinnedMesh`, cage vertex positions ``(n_cage, 3)`` for a :class:`CageMesh`; a frame is the model's
``(n, 3)`` vertex array; :func:`animate` returns ``(frames, n, 3)``. Rendering the frames (Mitsuba) and writing a
GIF is the command line's job (``fgraphics animate``), not this module's.
"""

from __future__ import annotations

from typing import Callable

import numpy as np

from . import _validate as v
from . import blending, deformation, dualquat, kinematics, splines

__all__ = ["animate", "keyframed_joint_rotations", "keyframed_positions", "SkinnedMesh", "CageMesh"]


def animate(state: Callable[[float], np.ndarray], model: Callable[[np.ndarray], np.ndarray], times) -> np.ndarray:
    """p(t) = f(q(t)) at each frame time: the model's vertices for the state at t, ``(frames, n, 3)``.

    Notes: Definition 3.0.1 (an animation is a state q(t) that varies in time and determines the model, here
    through p = f(q): §3.0's forward kinematics, deformation or skinning).

    Parameters
    ----------
    state : callable
        t ↦ q(t).
    model : callable
        q ↦ the model's vertices (n, 3).
    times : (frames,) array
        The frame times.

    Returns
    -------
    (frames, n, 3) array
    """
    t = v.finite_array(times, "times")
    if t.ndim != 1 or t.size == 0:
        raise ValueError(f"times: expected a non-empty 1-D array of frame times, got shape {t.shape}")
    frames = [np.asarray(model(state(float(ti))), dtype=np.float64) for ti in t]
    shapes = {f.shape for f in frames}
    if len(shapes) != 1 or frames[0].ndim != 2 or frames[0].shape[-1] != 3:
        raise ValueError(f"model: expected one (n, 3) vertex array per frame, got shapes {sorted(shapes)}")
    return v.finite_array(np.stack(frames), "frames")


def keyframed_joint_rotations(times, keys) -> Callable[[float], np.ndarray]:
    """q(t) for a skeleton: each joint's unit quaternion slerped between its keys around t (shortest path),
    ``keys (k, n_joints, 4)`` at the k key ``times``.

    Notes: Definition 3.0.1 (the state q(t) of an animation) keyframed by Definition 3.2.1, with §3.5.2's slerp
    between consecutive keys.

    Parameters
    ----------
    times : (k,) array
        Strictly increasing key times.
    keys : (k, n_joints, 4) array
        Unit quaternions at the keys.

    Returns
    -------
    callable
        t ↦ (n_joints, 4) unit quaternions.
    """
    K = v.vectors(keys, "keys", 4)
    T = v.finite_array(times, "times")
    if K.ndim != 3 or K.shape[0] != T.size:
        raise ValueError(f"keys: expected shape ({T.size}, n_joints, 4), got shape {K.shape}")
    splines.keyframed_rotation(T, K[:, 0], T[0])  # validates the times and the first joint's keys

    def q(t: float) -> np.ndarray:
        return np.stack([splines.keyframed_rotation(T, K[:, j], t) for j in range(K.shape[1])])

    return q


def keyframed_positions(times, keys) -> Callable[[float], np.ndarray]:
    """q(t) for a cage: every vertex on the C¹ Catmull–Rom curve through its keyed positions, ``keys (k, n, 3)``
    at the k uniformly spaced key ``times``.

    Notes: Definition 3.0.1 (the state q(t) of an animation) keyframed by Definition 3.2.1 (a C¹ animation curve
    through the keys).

    Parameters
    ----------
    times : (k,) array
        Uniformly spaced key times.
    keys : (k, n, 3) array
        Positions at the keys.

    Returns
    -------
    callable
        t ↦ (n, 3) positions.
    """
    K = v.vectors(keys, "keys", 3)
    T = v.finite_array(times, "times")
    if K.ndim != 3 or K.shape[0] != T.size or T.size < 2:
        raise ValueError(f"keys: expected shape ({T.size}, n, 3) with at least two keys, got shape {K.shape}")
    if not np.allclose(np.diff(T), T[1] - T[0], rtol=1e-9) or T[1] <= T[0]:
        raise ValueError("times: Catmull–Rom keys must be uniformly spaced and increasing")
    flat = K.reshape(len(T), -1)

    def q(t: float) -> np.ndarray:
        if not T[0] <= t <= T[-1]:
            raise ValueError(f"t: expected a time in [{T[0]}, {T[-1]}], got {t}")
        u = (t - T[0]) / (T[1] - T[0])
        return splines.catmull_rom(flat, u).reshape(K.shape[1:])

    return q


class SkinnedMesh:
    """p = f(q) for a rigged mesh: joint rotations q → world transforms along the hierarchy → skinning transforms
    world · bind⁻¹ → each vertex blended by its bone weights, with dual quaternion skinning (``"dqs"``, DLB of the
    joints' unit dual quaternions) or linear blend skinning (``"lbs"``, the candy-wrapper artefact).

    Notes: Definition 3.0.1 with Definition 3.2.2 (rigging), §3.0 (p = f(q)), §3.5.1 (LBS) and §3.5.3 (DQS). The
    rest pose is q = 1 for every joint; ``offsets[i]`` places joint i in its parent's frame.
    """

    def __init__(self, vertices, weights, parents, offsets, *, method: str = "dqs"):
        if method not in ("dqs", "lbs"):
            raise ValueError(f"method: expected 'dqs' or 'lbs', got {method!r}")
        self.vertices = v.vectors(vertices, "vertices", 3)
        self.weights = v.finite_array(weights, "weights")
        kinematics.joint_order(parents)  # validates the hierarchy (one parent each, no cycles)
        self.parents = np.asarray(parents)
        self.offsets = v.vectors(offsets, "offsets", 3)
        n = len(self.offsets)
        if self.weights.shape != (len(self.vertices), n):
            raise ValueError(f"weights: expected shape ({len(self.vertices)}, {n}), got shape {self.weights.shape}")
        self.method = method
        rest = np.tile([1.0, 0, 0, 0], (n, 1))
        self.bind = kinematics.world_transforms(self.parents, kinematics.local_transforms(self.offsets, rest))

    def __repr__(self) -> str:
        return f"SkinnedMesh({len(self.vertices)} vertices, {len(self.offsets)} joints, {self.method!r})"

    def __call__(self, rotations) -> np.ndarray:
        world = kinematics.world_transforms(self.parents, kinematics.local_transforms(self.offsets, rotations))
        S = kinematics.skinning_transforms(world, self.bind)
        if self.method == "lbs":
            return blending.linear_blend_skinning(self.vertices, self.weights, S)
        sigmas = np.stack([dualquat.dualquat_from_matrix(T) for T in S])
        return blending.dual_quaternion_skinning(self.vertices, self.weights, sigmas)


class CageMesh:
    """p = f(q) for a cage-deformed mesh: the mesh's 3-D mean value coordinates in the rest cage, computed once;
    the state q is the moved cage's vertex positions, and p = Σ wⱼ qⱼ.

    Notes: Definition 3.0.1 with §3.1 (cage-based deformation) and §3.0 (p = f(q)).
    """

    def __init__(self, vertices, cage_vertices, cage_faces, *, coordinates=deformation.mean_value_coordinates_3d):
        self.vertices = v.vectors(vertices, "vertices", 3)
        self.weights = coordinates(cage_vertices, cage_faces, self.vertices)  # it checks the cage

    def __repr__(self) -> str:
        return f"CageMesh({len(self.vertices)} vertices, {self.weights.shape[1]} cage vertices)"

    def __call__(self, cage_points) -> np.ndarray:
        return deformation.cage_deform(self.weights, cage_points)
