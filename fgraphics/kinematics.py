"""Forward kinematics of a joint hierarchy (§3.0, Def 3.2.2): world transforms by composition along the
skeleton, joint positions p = f(q), and the skinning transforms that rigging (Def 3.2.2) blends.

Conventions: a skeleton is a ``parents`` array, parents[i] the index of joint i's parent, −1 for a root; joint
transforms are 4 × 4 homogeneous proper rigid motions on columns (:mod:`fgraphics.rigid`); ``local[i]`` maps joint
i's frame into its parent's, so world[i] = world[parents[i]] @ local[i]. The skinning transform of joint i is
world[i] @ bind[i]⁻¹ (bind: the world transforms of the rest pose), which takes a rest-pose point with joint i.
"""

from __future__ import annotations

import numpy as np

from . import _validate as v
from . import quaternion, rigid

__all__ = ["joint_order", "world_transforms", "skinning_transforms", "local_transforms", "joint_positions"]


def joint_order(parents) -> np.ndarray:
    """The joints in an order where every parent comes before its children; ``ValueError`` for a cycle or a
    parent index out of range.

    Notes: Definition 3.2.2 (the joints "ordered into some hierarchy").

    Parameters
    ----------
    parents : (n,) int array
        Each joint's parent, −1 for a root.

    Returns
    -------
    (n,) int array
        The joints, parents first.

    Examples
    --------
    >>> joint_order([-1, 0, 0, 1]).tolist()  # parents before children
    [0, 1, 2, 3]
    """
    p = np.asarray(parents)
    if p.ndim != 1 or len(p) == 0 or not np.issubdtype(p.dtype, np.integer):
        raise ValueError(f"parents: expected a non-empty (n,) integer array, got {p!r}")
    n = len(p)
    if np.any((p < -1) | (p >= n)) or np.any(p == np.arange(n)):
        raise ValueError("parents: each entry must be −1 (a root) or another joint's index")
    order, placed = [], np.zeros(n, dtype=bool)
    while len(order) < n:
        ready = [i for i in range(n) if not placed[i] and (p[i] < 0 or placed[p[i]])]
        if not ready:
            cycle = [i for i in range(n) if not placed[i]]
            raise ValueError(f"parents: the hierarchy has a cycle through joints {cycle}")
        for i in ready:
            placed[i] = True
        order += ready
    return np.array(order)


def world_transforms(parents, local) -> np.ndarray:
    """world[i] = world[parents[i]] @ local[i] (roots: world = local), ``(n, 4, 4)``.

    Notes: Definition 3.2.2 and §3.0 (forward kinematics: the joints' rigid transformations composed along the
    hierarchy). ``local`` must hold proper rigid motions.

    Parameters
    ----------
    parents : (n,) int array
        Each joint's parent, −1 for a root.
    local : (n, 4, 4) array
        Each joint's transform in its parent's frame.

    Returns
    -------
    (n, 4, 4) array

    Examples
    --------
    >>> # a two-link arm along x, the root turned a quarter turn about z
    >>> r = [np.cos(np.pi / 4), 0, 0, np.sin(np.pi / 4)]
    >>> local = local_transforms([[0.0, 0, 0], [1, 0, 0]], [r, [1.0, 0, 0, 0]])
    >>> world_transforms([-1, 0], local)[1, :3, 3].round(12).tolist()  # the child's joint, turned onto y
    [0.0, 1.0, 0.0]
    """
    order = joint_order(parents)
    T = v.finite_array(local, "local")
    if T.shape != (len(order), 4, 4):
        raise ValueError(f"local: expected shape ({len(order)}, 4, 4), got shape {T.shape}")
    rigid.from_homogeneous(T)  # each a proper rigid motion
    p = np.asarray(parents)
    world = np.empty_like(T)
    for i in order:
        world[i] = T[i] if p[i] < 0 else world[p[i]] @ T[i]
    return world


def skinning_transforms(world, bind) -> np.ndarray:
    """S_i = world[i] @ bind[i]⁻¹: the rigid motion of joint i from the rest pose, for the blends of §3.5.

    Notes: Definition 3.2.2 (the transformations T_i applied to the joints, in p' = (Σ wᵢ Tᵢ) p).

    Parameters
    ----------
    world : (n, 4, 4) array
        The posed world transforms.
    bind : (n, 4, 4) array
        The rest (bind) pose's world transforms.

    Returns
    -------
    (n, 4, 4) array

    Examples
    --------
    >>> W = np.eye(4)[None]; W[0, :3, 3] = [0.0, 2, 0]  # a joint bound at (1, 0, 0), now at (0, 2, 0)
    >>> B = np.eye(4)[None]; B[0, :3, 3] = [1.0, 0, 0]
    >>> skinning_transforms(W, B)[0, :3, 3].tolist()  # W B⁻¹
    [-1.0, 2.0, 0.0]
    """
    W = v.finite_array(world, "world")
    B = v.finite_array(bind, "bind")
    if W.shape != B.shape or W.shape[-2:] != (4, 4):
        raise ValueError(f"world, bind: expected two (n, 4, 4) arrays of one shape, got {W.shape}, {B.shape}")
    R, t = rigid.inverse(*rigid.from_homogeneous(B))
    return W @ rigid.homogeneous(R, t)


def local_transforms(offsets, rotations) -> np.ndarray:
    """local[i] = Translate(offsets[i]) · Rotate(rotations[i]): joint i sits at ``offsets[i]`` in its parent's frame
    and turns by the unit quaternion ``rotations[i]`` (the state q of §3.0).

    Notes: Definition 3.2.2 and §3.0 (the state q of a rigged figure: its joints' transformations) with
    Theorem 3.3.1 (L_q as a matrix).

    Parameters
    ----------
    offsets : (n, 3) array
        Each joint's position in its parent's frame.
    rotations : (n, 4) array
        Unit quaternions of the joints.

    Returns
    -------
    (n, 4, 4) array

    Examples
    --------
    >>> T = local_transforms([[0.0, 0, 0], [1, 0, 0]], [[1.0, 0, 0, 0]] * 2)  # identity rotations
    >>> T[1, :3, 3].tolist()  # the child's offset
    [1.0, 0.0, 0.0]
    """
    o = v.vectors(offsets, "offsets", 3)
    R = quaternion.matrix_from_quaternion(rotations)
    if R.shape[:-2] != o.shape[:-1]:
        raise ValueError(f"offsets, rotations: expected one of each per joint, got {o.shape}, {R.shape[:-1]}")
    return rigid.homogeneous(R, o)


def joint_positions(parents, offsets, rotations) -> np.ndarray:
    """p = f(q): the world position of every joint for joint rotations q (unit quaternions), ``(n, 3)``.

    Notes: Definition 3.2.2 and §3.0 ("(forward) kinematics describes the motion of points p = f(q)").

    Parameters
    ----------
    parents : (n,) int array
        Each joint's parent, −1 for a root.
    offsets : (n, 3) array
        Each joint's position in its parent's frame.
    rotations : (n, 4) array
        Unit quaternions of the joints.

    Returns
    -------
    (n, 3) array

    Examples
    --------
    >>> r = [np.cos(np.pi / 4), 0, 0, np.sin(np.pi / 4)]  # the root turned a quarter turn about z
    >>> offsets, identity = [[0.0, 0, 0], [1, 0, 0], [1, 0, 0]], [1.0, 0, 0, 0]
    >>> joint_positions([-1, 0, 1], offsets, [r, identity, identity]).round(12).tolist()
    [[0.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 2.0, 0.0]]
    """
    return world_transforms(parents, local_transforms(offsets, rotations))[:, :3, 3]
