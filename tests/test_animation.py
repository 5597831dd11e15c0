"""The animation loop (Def 3.0.1): keyframed states driving skinned and cage-deformed meshes, and
``fgraphics animate``."""

import json
import subprocess
import sys

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from numpy.testing import assert_allclose

from fgraphics import animation as A
from fgraphics import quaternion as Q
from fgraphics.cli.animate import tube
from fgraphics.mesh import generate

TWO_JOINTS = {"parents": [-1, 0], "offsets": [[0.0, 0, 0], [1.0, 0, 0]]}


def _twist(method):
    V, _ = tube(nu=41)  # a ring of vertices at x = 1, where the two joints' weights are ½
    share = 1 / (1 + np.exp(-(V[:, 0] - 1.0) / 0.12))
    model = A.SkinnedMesh(V, np.stack([1 - share, share], -1), method=method, **TWO_JOINTS)
    keys = np.stack([[[1.0, 0, 0, 0], Q.quaternion_from_axis_angle([1.0, 0, 0], a)] for a in (0, np.pi / 2, np.pi)])
    return V, model, A.keyframed_joint_rotations([0.0, 0.5, 1.0], keys)


@pytest.mark.notes("def-3.0.1")
def test_a_twisted_tube_keeps_its_radius_with_dqs_and_collapses_with_lbs():
    # the second joint turns 180° about the tube's axis: DQS blends rotations about that axis, so every vertex
    # stays at radius 0.25; LBS averages x and R x, and where the weights are ½ (x = 1) the y, z parts cancel
    V, dqs, q = _twist("dqs")
    frames = A.animate(q, dqs, np.linspace(0, 1, 5))
    assert_allclose(np.linalg.norm(frames[..., 1:], axis=-1), 0.25, atol=1e-12)
    assert_allclose(frames[0], V, atol=1e-15)  # t = 0 is the rest pose
    _, lbs, _ = _twist("lbs")
    end = A.animate(q, lbs, [1.0])[0]
    middle = np.abs(V[:, 0] - 1.0) < 1e-12
    assert middle.any() and np.abs(end[middle, 1:]).max() < 1e-12


@pytest.mark.notes("def-3.0.1")
def test_keys_are_reproduced_and_the_loop_is_the_model_of_the_state():
    rng = np.random.default_rng(0)
    keys = np.stack([Q.normalize(rng.normal(size=(2, 4))) for _ in range(3)])
    q = A.keyframed_joint_rotations([0.0, 1.0, 3.0], keys)
    for t, key in zip((0.0, 1.0, 3.0), keys):
        assert np.all(Q.same_rotation(q(t), key))
    V, _, _ = _twist("dqs")
    model = A.SkinnedMesh(V, np.tile([0.3, 0.7], (len(V), 1)), **TWO_JOINTS)
    frames = A.animate(q, model, [0.5, 2.0])
    assert_allclose(frames[1], model(q(2.0)), atol=0)
    cage = generate.cube(1.0)[0]
    positions = A.keyframed_positions([0.0, 0.5, 1.0], [cage, 2 * cage, cage + 1])
    assert_allclose(positions(0.5), 2 * cage, atol=1e-15)
    assert_allclose(positions(1.0), cage + 1, atol=1e-15)


@pytest.mark.notes("def-3.0.1")
@settings(max_examples=20, deadline=None)
@given(st.integers(0, 10_000))
def test_models_reproduce_rest_poses_and_rigid_motions(seed):
    rng = np.random.default_rng(seed)
    V, _ = tube(nu=8, nv=6)
    W = rng.dirichlet(np.ones(2), len(V))
    r = Q.normalize(rng.normal(size=4))
    for method in ("dqs", "lbs"):
        model = A.SkinnedMesh(V, W, method=method, **TWO_JOINTS)
        assert_allclose(model(np.tile([1.0, 0, 0, 0], (2, 1))), V, atol=1e-13)
        # the root and the child turn together: the whole mesh turns rigidly about the root
        assert_allclose(model(np.stack([r, [1.0, 0, 0, 0]])), Q.rotate(r, V), atol=1e-12)
    sphere, _ = generate.uv_sphere(0.5, 6, 10)
    cage_V, cage_F = generate.cube(1.0)
    model = A.CageMesh(sphere, cage_V, cage_F)
    assert_allclose(model(cage_V), sphere, atol=1e-12)  # linear precision: the rest cage is the identity
    M, b = np.eye(3) + 0.3 * rng.normal(size=(3, 3)), rng.normal(size=3)
    assert_allclose(model(cage_V @ M.T + b), sphere @ M.T + b, atol=1e-11)  # an affine cage motion is that map


@pytest.mark.notes("def-3.0.1")
def test_bad_animations():
    V, _ = tube(nu=4, nv=4)
    with pytest.raises(ValueError, match="cycle"):
        A.SkinnedMesh(V, np.tile([0.5, 0.5], (len(V), 1)), [1, 0], TWO_JOINTS["offsets"])
    with pytest.raises(ValueError, match="weights"):
        A.SkinnedMesh(V, np.ones((len(V), 3)) / 3, **TWO_JOINTS)
    with pytest.raises(ValueError, match="method"):
        A.SkinnedMesh(V, np.tile([0.5, 0.5], (len(V), 1)), method="magic", **TWO_JOINTS)
    cage = generate.cube(1.0)[0]
    with pytest.raises(ValueError, match="uniformly spaced"):
        A.keyframed_positions([0.0, 0.2, 1.0], [cage] * 3)
    with pytest.raises(ValueError, match="t:"):
        A.keyframed_positions([0.0, 1.0], [cage] * 2)(1.5)
    with pytest.raises(ValueError, match="model"):
        A.animate(lambda t: t, lambda q: np.zeros(3), [0.0, 1.0])
    with pytest.raises(ValueError, match="times"):
        A.animate(lambda t: t, lambda q: np.zeros((2, 3)), [])
    with pytest.raises(ValueError, match="open"):
        A.CageMesh(V, *generate.grid_mesh(lambda u, w: np.stack([u, w, 0 * u], -1), (0, 1), (0, 1), 3, 3))


@pytest.mark.notes("def-3.0.1")
def test_fgraphics_animate_writes_the_frames_and_the_gif(tmp_path):
    pytest.importorskip("mitsuba")
    iio = pytest.importorskip("imageio.v3")
    out = tmp_path / "twist.gif"
    r = subprocess.run([sys.executable, "-m", "fgraphics", "animate", "twist", "--frames", "3", "--resolution", "16",
                        "--spp", "2", "--out", str(out), "--frames-dir", str(tmp_path / "frames"), "--json"],
                       capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    summary = json.loads(r.stdout)
    assert summary["frames"] == 3 and summary["variant"] in ("llvm_ad_rgb", "scalar_rgb")
    gif = iio.imread(out, index=None)
    assert gif.shape[:3] == (3, 16, 16) and gif.std() > 0  # three frames with something in them
    assert sorted(p.name for p in (tmp_path / "frames").iterdir()) == [f"frame_000{k}.png" for k in range(3)]
    bad = subprocess.run([sys.executable, "-m", "fgraphics", "animate", "cage", "--out", str(tmp_path / "x.txt")],
                         capture_output=True, text=True, timeout=120)
    assert bad.returncode == 2 and ".gif or .mp4" in bad.stderr
