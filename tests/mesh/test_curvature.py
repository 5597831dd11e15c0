"""§1.6.1 discrete curvature (fgraphics.mesh.curvature): Gauss–Bonnet, convergence on the sphere, the boundary
rules, and pymeshlab's curvatures."""

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st
from numpy.testing import assert_allclose
from strategies import rotations

from fgraphics.mesh import curvature, generate, laplacian


def noisy_sphere(seed, n=6, scale=0.05):
    V, F = generate.uv_sphere(1.0, n, 2 * n)
    return V + np.random.default_rng(seed).normal(scale=scale, size=V.shape), F


@pytest.mark.notes("sec-1.6.1-discrete-curvature", "def-2.1.3")
@given(st.integers(0, 1000))
def test_gauss_bonnet_on_closed_and_open_meshes(seed):
    V, F = noisy_sphere(seed)
    assert abs(curvature.gauss_bonnet_defect(V, F)) < 1e-11  # Σ Θ = 4π
    V, F = generate.bumpy_torus(12, 6, seed=seed)
    assert abs(np.sum(curvature.angle_defect(V, F))) < 1e-11  # Σ Θ = 0 on a torus
    rng = np.random.default_rng(seed)
    c = rng.normal(size=3)
    V, F = generate.grid_mesh(lambda u, v: np.stack([u, v, c[0] * u * u + c[1] * u * v + c[2] * v * v], -1),
                              (-1, 1), (-1, 1), 6, 7)
    assert abs(curvature.gauss_bonnet_defect(V, F)) < 1e-11  # π − Σθ at the rim: Σ Θ = 2π (a disk)
    libigl_rule = np.sum(curvature.angle_defect(V, F, boundary="interior"))
    assert abs(libigl_rule - 2 * np.pi) > 1.0  # 2π − Σθ at the rim breaks Gauss–Bonnet on open meshes


@pytest.mark.notes("sec-1.6.1-mean-curvature-normal", "sec-1.6.1-discrete-curvature", "thm-1.6.1")
def test_sphere_convergence_and_the_uniform_laplacian_erratum():
    # UV spheres of radius 1 refined: H → −1 (outward normals, E1.6-1's sign) and K → 1 at second order;
    # ½‖L_u x‖, which the notes equate with |H|, goes to 0 like h² (E1.6-2)
    errors_H, errors_K, uniform = [], [], []
    for n in (8, 16, 32, 64):
        V, F = generate.uv_sphere(1.0, n, 2 * n)
        errors_H.append(np.max(np.abs(curvature.mean_curvature(V, F) + 1)))
        errors_K.append(np.max(np.abs(curvature.gaussian_curvature(V, F) - 1)))
        uniform.append(np.median(0.5 * np.linalg.norm(laplacian.uniform_laplacian(V, F) @ V, axis=1)))
        assert_allclose(np.abs(curvature.mean_curvature(V, F, signed=False)), np.abs(curvature.mean_curvature(V, F)),
                        rtol=1e-2)
    order = lambda e: np.log2(np.array(e[:-1]) / e[1:])  # noqa: E731
    # measured: H 0.0122, 0.0035, 0.0010, 0.00027 (order 1.8–1.9); K 0.035, 0.0090, 0.0023, 0.00058 (2.0)
    assert np.all(order(errors_H) > 1.7) and np.all(order(errors_K) > 1.9)
    assert uniform[-1] < 1e-3 and np.all(order(uniform) > 1.9)  # not |H| = 1: it vanishes at second order
    k1, k2 = curvature.principal_curvatures(*generate.uv_sphere(1.0, 64, 128))
    assert np.max(np.abs(k1 + 1)) < 0.05 and np.max(np.abs(k2 + 1)) < 0.05


@pytest.mark.notes("sec-1.6.1-discrete-curvature", "sec-1.6.1-mean-curvature-normal")
def test_pymeshlab_converges_to_the_same_curvatures():
    # pymeshlab (float32 inside, its own discretisation; H with the opposite sign) agrees more closely as the
    # sphere is refined, as both approach H = −1, K = 1
    pymeshlab = pytest.importorskip("pymeshlab")
    gaps = []
    for n in (12, 24, 48):
        V, F = generate.uv_sphere(1.0, n, 2 * n)
        values = {}
        for kind in ("Mean Curvature", "Gaussian Curvature"):
            ms = pymeshlab.MeshSet()
            ms.add_mesh(pymeshlab.Mesh(V, F.astype(np.int32)))
            ms.compute_scalar_by_discrete_curvature_per_vertex(curvaturetype=kind)
            values[kind] = ms.current_mesh().vertex_scalar_array()
        gaps.append((np.max(np.abs(-values["Mean Curvature"] - curvature.mean_curvature(V, F))),
                     np.max(np.abs(values["Gaussian Curvature"] - curvature.gaussian_curvature(V, F)))))
        assert np.max(np.abs(values["Gaussian Curvature"] - 1)) < 0.1
    assert gaps[-1][0] < 1e-3 and gaps[-1][1] < 1e-3, gaps


@pytest.mark.notes("sec-1.6.1-discrete-curvature")
def test_boundary_rules_on_a_square():
    # a unit square in two triangles: every corner has Σθ = φ = π/2 (its angle between the two boundary edges)
    V = np.array([[0.0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]])
    F = np.array([[0, 1, 2], [0, 2, 3]])
    assert_allclose(curvature.angle_defect(V, F), np.full(4, np.pi / 2), atol=1e-15)  # π − Σθ: sums to 2πχ = 2π
    assert_allclose(curvature.angle_defect(V, F, boundary="interior"), np.full(4, 3 * np.pi / 2), atol=1e-15)
    assert_allclose(curvature.angle_defect(V, F, boundary="pymeshlab"), np.full(4, np.pi), atol=1e-15)


@pytest.mark.notes("sec-1.6.1-discrete-curvature")
@given(st.integers(3, 9), st.integers(3, 9), rotations(), st.floats(-0.8, 0.8), st.floats(0.3, 3))
def test_pymeshlab_rule_doubles_the_turning_angle_of_flat_patches(nu, nv, R, shear, stretch):
    # On a planar mesh Σθ = φ at a boundary vertex, so the pymeshlab rule 2π − Σθ − φ is twice the Gauss–Bonnet
    # rule's π − Σθ there (both 0 inside), and its sum is 2πχ + 2π instead of 2πχ.
    V, F = generate.grid_mesh(lambda u, v: np.stack([u + shear * v, stretch * v, 0 * u], -1), (0, 1), (0, 1), nu, nv)
    V = V @ R.T
    gb, pml = curvature.angle_defect(V, F), curvature.angle_defect(V, F, boundary="pymeshlab")
    assert_allclose(pml, 2 * gb, atol=1e-12)
    assert np.isclose(pml.sum(), 4 * np.pi)


@pytest.mark.notes("sec-1.6.1-discrete-curvature", "sec-1.6.1-mean-curvature-normal")
def test_pymeshlab_on_an_open_range_scan():
    # pymeshlab's discrete curvature on a real open range scan (4117 boundary edges; 6 vertices where two boundary
    # fans meet): K with our rule "pymeshlab", |H| with ours, each to float32 rounding (VCG computes in float32)
    pytest.importorskip("pymeshlab")
    from fgraphics.mesh import io
    from fgraphics.oracles import pymeshlab

    V, F = io.load_mesh(io.sample_mesh_path("rangemaps/face000.ply"))
    used, F = np.unique(F, return_inverse=True)  # the scan has vertices in no face: drop them
    V, F = V[used], F.reshape(-1, 3)
    K = curvature.gaussian_curvature(V, F, boundary="pymeshlab")
    theirs = pymeshlab.curvature(V, F, "Gaussian Curvature")
    # float32 angles summed to 2π − Σθ − φ, over areas down to 1e-2 of the mean: measured 2.4e-6 (K), 2.8e-6 (|H|)
    assert np.max(np.abs(theirs - K) / np.maximum(1, np.abs(K))) < 2e-5
    assert np.max(np.abs(theirs - curvature.gaussian_curvature(V, F, boundary="interior"))) > 1  # the rule matters
    H = curvature.mean_curvature(V, F, signed=False)
    assert np.max(np.abs(np.abs(pymeshlab.mean_curvature(V, F)) - H) / np.maximum(1, H)) < 2e-5
