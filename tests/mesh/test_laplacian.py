"""§1.6.1 discrete Laplacians and curvature: closed forms, the operators' identities, convergence, errata."""

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st
from numpy.testing import assert_allclose
from strategies import rotations

from fgraphics.mesh import curvature, generate, laplacian

EQUILATERAL = (np.array([[0.0, 0, 0], [1, 0, 0], [0.5, np.sqrt(3) / 2, 0]]), np.array([[0, 1, 2]]))


def noisy_sphere(seed, n=6, scale=0.05):
    V, F = generate.uv_sphere(1.0, n, 2 * n)
    return V + np.random.default_rng(seed).normal(scale=scale, size=V.shape), F


@pytest.mark.notes("sec-1.6.1-cotangent-laplacian", "sec-1.6.1-mass-matrix")
def test_one_equilateral_triangle():
    # every angle is 60°: each edge has one cotangent 1/√3, so C_ij = 1/(2√3), C_ii = −1/√3;
    # area √3/4, non-obtuse: each vertex's Voronoi part is a third, √3/12
    V, F = EQUILATERAL
    C = laplacian.cotangent_laplacian(V, F).toarray()
    c = 1 / (2 * np.sqrt(3))
    assert_allclose(C, [[-2 * c, c, c], [c, -2 * c, c], [c, c, -2 * c]], rtol=1e-14)
    assert_allclose(laplacian.mass_matrix(V, F).diagonal(), np.sqrt(3) / 12, rtol=1e-14)
    E, w = laplacian.cotangent_weights(V, F)
    assert E.tolist() == [[0, 1], [0, 2], [1, 2]] and np.allclose(w, c)
    assert_allclose(laplacian.uniform_laplacian(V, F).toarray(), [[-1, .5, .5], [.5, -1, .5], [.5, .5, -1]])


@pytest.mark.notes("sec-1.6.1-mass-matrix")
def test_obtuse_triangle_uses_the_mixed_rule():
    # angle at vertex 0 is obtuse: it gets half the area, the others a quarter each (Meyer et al. 2003)
    V, F = np.array([[0.0, 0, 0], [1, 0.2, 0], [-1, 0.2, 0]]), np.array([[0, 1, 2]])
    area = 0.5 * 2 * 0.2
    assert_allclose(laplacian.mass_matrix(V, F).diagonal(), [area / 2, area / 4, area / 4], rtol=1e-14)


@pytest.mark.notes("sec-1.6.1-mass-matrix")
def test_erratum_pure_voronoi_areas_fail_on_obtuse_triangles():
    # notes: A(v) "the Voronoi area around v". In an obtuse triangle the circumcentre lies outside: the Voronoi
    # formula ⅛(|PR|² cot Q + |PQ|² cot R) is negative at the acute corners. Meyer's mixed rule keeps A(v) > 0.
    V = np.array([[0.0, 0, 0], [1, 0.2, 0], [-1, 0.2, 0]])
    T = V[[0, 1, 2]]
    cot = lambda a, b, c: np.dot(b - a, c - a) / np.linalg.norm(np.cross(b - a, c - a))  # noqa: E731  (angle at a)
    P, Q, R = T[1], T[2], T[0]  # corner 1 (acute) with the obtuse corner R = vertex 0
    pure = (np.sum((P - R) ** 2) * cot(Q, R, P) + np.sum((P - Q) ** 2) * cot(R, P, Q)) / 8
    assert pure < 0
    assert np.all(laplacian.mass_matrix(V, [[0, 1, 2]]).diagonal() > 0)


@pytest.mark.notes("sec-1.6.1-cotangent-laplacian", "sec-1.6.1-mass-matrix")
@given(st.integers(0, 1000), rotations(), st.floats(0.1, 10))
def test_operator_identities_and_invariances(seed, R, s):
    V, F = noisy_sphere(seed)
    C = laplacian.cotangent_laplacian(V, F)
    assert abs(C - C.T).max() < 1e-14  # symmetric
    assert np.abs(C @ np.ones(len(V))).max() < 1e-12  # rows sum to 0 (constants are harmonic)
    x = np.random.default_rng(seed).normal(size=len(V))
    assert x @ (C @ x) <= 1e-12  # negative semi-definite
    # rigid motions change nothing; uniform scaling by s leaves C, scales M by s² and Δx by 1/s
    W = s * V @ R.T + 1.0
    assert abs(laplacian.cotangent_laplacian(W, F) - C).max() < 1e-9 * abs(C).max()
    assert_allclose(laplacian.mass_matrix(W, F).diagonal(), s * s * laplacian.mass_matrix(V, F).diagonal(),
                    rtol=1e-10)
    assert_allclose(curvature.mean_curvature_normal(W, F), curvature.mean_curvature_normal(V, F) @ R.T / s,
                    atol=1e-9 * max(1, 1 / s) * np.abs(curvature.mean_curvature_normal(V, F)).max())
    # both mass matrices sum to the surface area
    T = V[F]
    area = 0.5 * np.linalg.norm(np.cross(T[:, 1] - T[:, 0], T[:, 2] - T[:, 0]), axis=1).sum()
    for kind in ("voronoi", "barycentric"):
        assert_allclose(laplacian.mass_matrix(V, F, kind).diagonal().sum(), area, rtol=1e-12)


@pytest.mark.notes("sec-1.6.1-cotangent-laplacian")
def test_degenerate_and_unreferenced_input():
    V = np.array([[0.0, 0, 0], [1, 0, 0], [2, 0, 0], [0, 1, 0]])
    with pytest.raises(ValueError, match="degenerate"):
        laplacian.cotangent_laplacian(V, [[0, 1, 2], [0, 1, 3]])
    with pytest.raises(ValueError, match="zero area"):
        laplacian.cotangent_laplace_beltrami(np.r_[EQUILATERAL[0], [[5.0, 5, 5]]], EQUILATERAL[1])
    with pytest.raises(ValueError, match="in no face"):
        laplacian.uniform_laplacian(np.r_[EQUILATERAL[0], [[5.0, 5, 5]]], EQUILATERAL[1])
    with pytest.raises(ValueError, match="kind"):
        laplacian.mass_matrix(*EQUILATERAL, kind="hybrid")
    with pytest.raises(ValueError, match="boundary"):
        curvature.angle_defect(*EQUILATERAL, boundary="vcg")


@pytest.mark.notes("sec-1.6.1-cotangent-laplacian", "sec-1.6.1-discrete-curvature", "sec-1.6.1-mean-curvature-normal")
def test_fast_paths_agree_and_keep_the_checks(fast_backend):
    from fgraphics.fast import mesh as fast_mesh

    V, F = generate.grid_mesh(lambda u, v: np.stack([u, v, np.sin(u) * v], -1), (0, 2), (0, 1), 9, 7)  # open
    assert abs(fast_mesh.cotangent_laplacian(V, F) - laplacian.cotangent_laplacian(V, F)).max() < 1e-12
    for kind in ("voronoi", "barycentric"):
        assert abs(fast_mesh.mass_matrix(V, F, kind) - laplacian.mass_matrix(V, F, kind)).max() < 1e-15
    for rule in ("gauss-bonnet", "interior"):
        assert_allclose(fast_mesh.angle_defect(V, F, boundary=rule), curvature.angle_defect(V, F, boundary=rule),
                        atol=1e-13)
    assert_allclose(fast_mesh.mean_curvature(V, F), curvature.mean_curvature(V, F), atol=1e-11)
    flat = np.array([[0.0, 0, 0], [1, 0, 0], [2, 0, 0], [0, 1, 0]])
    with pytest.raises(ValueError, match="degenerate"):
        fast_mesh.angle_defect(flat, [[0, 1, 2], [0, 1, 3]])


def _non_manifold_meshes():
    # a book (three pages on the spine 0–1: a non-manifold edge) and two pyramids joined at their apex 0 (a vertex
    # where two closed fans meet)
    book = (np.array([[0, 0, 0], [0, 0, 1], [1, 0, 0.3], [-0.5, 0.8, 0.5], [-0.4, -0.9, 0.6]], float),
            np.array([[0, 1, 2], [1, 0, 3], [0, 1, 4]]))
    base = np.array([[1, 0, 1], [0, 1, 1.2], [-1, 0, 0.9], [0, -1, 1.1]])
    pinched = (np.concatenate([[[0.0, 0, 0]], base, -base * [1, 1, 0.8]]),
               np.array([[0, k % 4 + 1, (k + 1) % 4 + 1] for k in range(4)]
                        + [[0, (k + 1) % 4 + 5, k % 4 + 5] for k in range(4)]))
    return {"book": book, "pinched": pinched}


@pytest.mark.notes("sec-1.6.1-cotangent-laplacian", "sec-1.6.1-mass-matrix", "sec-1.6.1-discrete-curvature")
@pytest.mark.parametrize("name", ["book", "pinched"])
def test_non_manifold_meshes_follow_libigls_rule_and_gauss_bonnet_refuses_them(name):
    import igl

    from fgraphics.mesh import normals, topology

    V, F = _non_manifold_meshes()[name]
    assert not topology.is_manifold(V, F).is_manifold
    assert_allclose(laplacian.cotangent_laplacian(V, F).toarray(), igl.cotmatrix(V, F).toarray(), atol=1e-14)
    assert_allclose(laplacian.mass_matrix(V, F).diagonal(),
                    igl.massmatrix(V, F, igl.MASSMATRIX_TYPE_VORONOI).diagonal(), rtol=1e-13)
    assert_allclose(curvature.angle_defect(V, F, boundary="interior"), igl.gaussian_curvature(V, F), atol=1e-14)
    assert_allclose(normals.vertex_normals(V, F, "angle"),
                    igl.per_vertex_normals(V, F, igl.PER_VERTEX_NORMALS_WEIGHTING_TYPE_ANGLE), atol=1e-14)
    with pytest.raises(ValueError, match="not a manifold: " + ("edge" if name == "book" else "vertex 0")):
        curvature.gauss_bonnet_defect(V, F)


def _dense(x):
    return x.toarray() if hasattr(x, "toarray") else np.asarray(x)


def _scaled_quantities():
    from fgraphics.mesh import normals

    # each mesh quantity with its units (the power of length it scales by)
    return {"face areas": (normals.face_areas, 2), "face normals": (normals.face_normals, 0),
            "vertex normals": (lambda V, F: normals.vertex_normals(V, F, "angle"), 0),
            "cotangent Laplacian": (laplacian.cotangent_laplacian, 0),
            "mass matrix": (lambda V, F: laplacian.mass_matrix(V, F).diagonal(), 2),
            "pointwise L_cot of f": (lambda V, F: laplacian.cotangent_laplace_beltrami(V, F, V[:, 0] ** 0 + V[:, 1]
                                                                                        / np.abs(V).max()), -2),
            "angle defect": (curvature.angle_defect, 0), "Gaussian curvature": (curvature.gaussian_curvature, -2),
            "mean curvature": (curvature.mean_curvature, -1),
            "principal curvatures": (lambda V, F: np.stack(curvature.principal_curvatures(V, F)), -1)}


@pytest.mark.notes("sec-1.6.1-cotangent-laplacian", "sec-1.6.1-mass-matrix", "sec-1.6.1-discrete-curvature",
                   "sec-1.6.1-mean-curvature-normal")
@pytest.mark.parametrize("name", list(_scaled_quantities()))
@given(st.integers(0, 100), st.floats(-1, 1))
def test_mesh_quantities_scale_with_the_mesh_from_1e_minus_300_to_1e300(name, seed, t):
    # V × s gives the quantity × s^k for s from 1e-300 to 1e300 wherever s^k stays a float64 (|k| ≤ 2: the exponent
    # is limited to ±300/|k|); at 1e±200 √(a·a) alone would underflow to 0 or overflow (a valid face "degenerate")
    f, k = _scaled_quantities()[name]
    V, F = noisy_sphere(seed)
    exponent = round(t * (300 // max(abs(k), 1)))
    s = 10.0**exponent
    base = _dense(f(V, F))
    assert_allclose(_dense(f(V * s, F)) / s**k, base, rtol=1e-12, atol=1e-12 * np.abs(base).max())


@pytest.mark.notes("def-1.6.1", "sec-1.6.1-cotangent-laplacian")
def test_erratum_the_laplacian_is_div_grad_not_the_gradient():
    # notes (Def 1.6.1): "∇f = div ∇f = Σ ∂²f/∂x_i²". The Laplacian is Δf = div ∇f, a scalar; ∇f is the vector of
    # first derivatives. For f = x² + y² on a flat grid: ∇f = (2x, 2y) varies from vertex to vertex, while the
    # pointwise cotangent Laplacian gives Δf = 4 at every interior vertex (exact for quadratics on this grid)
    V, F = generate.grid_mesh(lambda u, v: np.stack([u, v, 0 * u], -1), (-1, 1), (-1, 1), 9, 9)
    f = V[:, 0] ** 2 + V[:, 1] ** 2
    interior = (np.abs(V[:, 0]) < 1 - 1e-9) & (np.abs(V[:, 1]) < 1 - 1e-9)
    delta = laplacian.cotangent_laplace_beltrami(V, F, f)
    assert_allclose(delta[interior], 4.0, rtol=1e-12)
    gradient = 2 * V[interior, :2]
    assert np.ptp(gradient[:, 0]) > 1 and gradient.shape[1] == 2  # a vector field, not the constant scalar 4


@pytest.mark.notes("def-2.1.3", "sec-1.6.1-cotangent-laplacian")
def test_erratum_meshes_are_continuous_but_not_differentiable():
    # notes (§1.6.1): "triangle meshes are discontinuous". A mesh is continuous — two faces that share an edge
    # give the same points along it — but not differentiable there: its normal jumps (90° across a cube's edge)
    from fgraphics.mesh import normals, topology

    V, F = generate.cube(1.0)
    E, _, incidence = topology.edge_faces(F)
    n = normals.face_normals(V, F)
    jumps = []
    for e, (i, j) in enumerate(E):
        f1, f2 = np.flatnonzero((incidence == e).any(axis=1))
        for s in np.linspace(0, 1, 5):  # the point (1 − s) v_i + s v_j, by barycentric interpolation in each face
            point = (1 - s) * V[i] + s * V[j]
            for face in (f1, f2):
                b = np.zeros(3)
                b[list(F[face]).index(i)], b[list(F[face]).index(j)] = 1 - s, s
                assert_allclose(b @ V[F[face]], point, atol=1e-15)
        jumps.append(np.degrees(np.arccos(np.clip(n[f1] @ n[f2], -1, 1))))
    assert np.isclose(max(jumps), 90) and np.isclose(min(jumps), 0, atol=1e-6)  # cube edges; face diagonals


@pytest.mark.notes("sec-1.6.1-cotangent-laplacian", "sec-1.6.1-mass-matrix", "sec-1.6.1-discrete-curvature")
def test_a_mesh_in_the_plane_may_be_given_in_two_dimensions():
    from fgraphics.mesh import normals

    V, F = generate.grid_mesh(lambda u, v: np.stack([u + 0.3 * v * v, v, 0 * u], -1), (0, 1), (0, 2), 5, 6)
    flat = V[:, :2]
    assert_allclose(laplacian.cotangent_laplacian(flat, F).toarray(), laplacian.cotangent_laplacian(V, F).toarray(),
                    atol=0)
    assert_allclose(laplacian.mass_matrix(flat, F).diagonal(), laplacian.mass_matrix(V, F).diagonal(), atol=0)
    assert_allclose(curvature.angle_defect(flat, F), curvature.angle_defect(V, F), atol=0)
    assert_allclose(normals.face_areas(flat, F), normals.face_areas(V, F), atol=0)
    assert_allclose(normals.face_normals(flat, F), np.tile([0, 0, 1.0], (len(F), 1)), atol=1e-15)
    with pytest.raises(ValueError, match=r"V: expected shape"):
        laplacian.cotangent_laplacian(np.zeros((4, 4)), F[:1])
