"""Forward kinematics (§3.0, Def 3.2.2): a closed-form arm, composition along paths, skinning, bad skeletons."""

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st
from numpy.testing import assert_allclose
from strategies import unit_quaternions

from fgraphics import blending, kinematics, quaternion

Z90 = quaternion.quaternion_from_axis_angle([0, 0, 1.0], np.pi / 2)
IDENTITY = np.array([1.0, 0, 0, 0])


@pytest.mark.notes("def-3.2.2")
def test_a_planar_arm():
    # shoulder at the origin turned 90° about z, an upper arm of length 1 along the shoulder's x, the elbow turned
    # 90° again, a forearm of length 1: joints at (0, 0), (0, 1) and the hand at (−1, 1)
    parents = np.array([-1, 0, 1])
    offsets = np.array([[0.0, 0, 0], [1.0, 0, 0], [1.0, 0, 0]])
    positions = kinematics.joint_positions(parents, offsets, np.stack([Z90, Z90, IDENTITY]))
    assert_allclose(positions, [[0, 0, 0], [0, 1, 0], [-1, 1, 0]], atol=1e-15)


@pytest.mark.notes("def-3.2.2")
@given(st.lists(unit_quaternions(), min_size=2, max_size=6), st.integers(0, 1000))
def test_world_transforms_compose_along_the_path(rotations, seed):
    rng = np.random.default_rng(seed)
    n = len(rotations)
    parents = np.array([-1] + [int(rng.integers(0, i)) for i in range(1, n)])
    local = kinematics.local_transforms(rng.normal(size=(n, 3)), np.stack(rotations))
    world = kinematics.world_transforms(parents, local)
    for i in range(n):
        product, j = np.eye(4), i
        while j >= 0:
            product = local[j] @ product
            j = parents[j]
        assert_allclose(world[i], product, atol=1e-12)
    # relabelling the joints (children first) does not change any world transform
    perm = rng.permutation(n)
    inverse = np.argsort(perm)
    relabelled = np.array([inverse[parents[p]] if parents[p] >= 0 else -1 for p in perm])
    assert_allclose(kinematics.world_transforms(relabelled, local[perm]), world[perm], atol=1e-12)


@pytest.mark.notes("def-3.2.2", "sec-3.5.1-linear-blend-skinning")
def test_skinning_the_rest_pose_is_the_identity_and_a_posed_bone_moves_rigidly():
    parents = np.array([-1, 0])
    offsets = np.array([[0.0, 0, 0], [1.0, 0, 0]])
    bind = kinematics.world_transforms(parents, kinematics.local_transforms(offsets, np.stack([IDENTITY] * 2)))
    pose = kinematics.world_transforms(parents, kinematics.local_transforms(offsets, np.stack([IDENTITY, Z90])))
    S = kinematics.skinning_transforms(pose, bind)
    assert_allclose(kinematics.skinning_transforms(bind, bind), np.stack([np.eye(4)] * 2), atol=1e-15)
    # a point at (2, 0, 0) bound fully to the elbow turns about it: (1, 1, 0)
    points = np.array([[2.0, 0, 0]])
    moved = blending.linear_blend_skinning(points, np.array([[0.0, 1.0]]), S)
    assert_allclose(moved, [[1.0, 1.0, 0]], atol=1e-15)


@pytest.mark.notes("def-3.2.2")
def test_bad_skeletons():
    eye = np.stack([np.eye(4)] * 3)
    with pytest.raises(ValueError, match="cycle"):
        kinematics.world_transforms(np.array([2, 0, 1]), eye)
    with pytest.raises(ValueError, match="−1"):
        kinematics.joint_order(np.array([-1, 5, 0]))
    with pytest.raises(ValueError, match="−1"):
        kinematics.joint_order(np.array([0, 0]))  # a joint its own parent
    mirror = eye.copy()
    mirror[1, 0, 0] = -1
    with pytest.raises(ValueError, match="reflection"):
        kinematics.world_transforms(np.array([-1, 0, 1]), mirror)
    with pytest.raises(ValueError, match="shape"):
        kinematics.world_transforms(np.array([-1, 0]), eye)
