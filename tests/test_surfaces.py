"""§1.2–§1.6 surfaces: closed forms, the notes' theorems as properties, discrete oracles' convergence, bad input,
errata."""

import numpy as np
import pytest
from hypothesis import assume, given
from hypothesis import strategies as st
from numpy.testing import assert_allclose
from strategies import rotations

from fgraphics import curves, surfaces
from fgraphics.registry.cases.surfaces import FAMILY, numeric

sp = pytest.importorskip("sympy")
from fgraphics.symbolic import SymbolicSurface  # noqa: E402

U, V = sp.symbols("u v", real=True)


def jet(name, u, v):
    return numeric(name).jet(u, v).second


def graph(c):
    """z = h(u, v) = Σ c_ij uⁱ vʲ (i + j ≤ 3): ψ = (u, v, h) and its derivatives at (u, v) as numpy arrays."""
    from numpy.polynomial import polynomial as P

    C = np.zeros((4, 4))
    k = 0
    for i in range(4):
        for j in range(4 - i):
            C[i, j] = c[k]
            k += 1

    def h(u, v, du=0, dv=0):
        D = P.polyder(P.polyder(C, du, axis=0), dv, axis=1) if (du or dv) else C
        return P.polyval2d(u, v, D)

    return h


def graph_jet(h, u, v):
    e = lambda a, b, z: np.array([a, b, z])  # noqa: E731
    return (e(1, 0, h(u, v, 1, 0)), e(0, 1, h(u, v, 0, 1)), e(0, 0, h(u, v, 2, 0)), e(0, 0, h(u, v, 1, 1)),
            e(0, 0, h(u, v, 0, 2)))


coefficients = st.lists(st.floats(-1.5, 1.5, allow_nan=False), min_size=10, max_size=10)
points = st.tuples(st.floats(-0.8, 0.8), st.floats(-0.8, 0.8))


# ------------------------------------------------------------------------------------------------ closed forms


@pytest.mark.notes("def-1.4.3", "def-1.4.2")
def test_sphere_cylinder_torus_closed_forms():
    # sphere r = 2, outward N̂ (ψ_u × ψ_v = r² sin u x̂): κ1 = κ2 = H = −1/2, K = 1/4, umbilic everywhere
    j = jet("sphere r = 2", 0.7, 0.3)
    assert_allclose(surfaces.gaussian_curvature(*j), 0.25, rtol=1e-14)
    assert_allclose(surfaces.mean_curvature(*j), -0.5, rtol=1e-14)
    with pytest.raises(ValueError, match="umbilic"):
        surfaces.principal_curvatures(*j)
    p = surfaces.principal_curvatures(*j, umbilic="nan")
    assert_allclose([p.kappa1, p.kappa2], [-0.5, -0.5], rtol=1e-12) and np.all(np.isnan(p.e1))
    # cylinder r = 1: κ = 0 along the axis (e1 = ±z), −1 around it; K = 0, H = −1/2
    p = surfaces.principal_curvatures(*jet("cylinder r = 1", 1.0, 2.0))
    assert_allclose([p.kappa1, p.kappa2], [0.0, -1.0], atol=1e-15)
    assert_allclose(np.abs(p.e1), [0, 0, 1], atol=1e-15)
    # torus R = 2, r = 1: K = cos v / (r (R + r cos v)): 1/3 outside (v = 0), −1 inside (v = π), 0 on top
    for v, K in ((0.0, 1 / 3), (np.pi, -1.0), (np.pi / 2, 0.0)):
        assert_allclose(surfaces.gaussian_curvature(*jet("torus R = 2, r = 1", 0.4, v)), K, atol=1e-15)


@pytest.mark.notes("def-1.4.3")
@pytest.mark.parametrize("name, point, K", [
    ("helicoid", (1.2, -1.0), -1 / (1 + 1.0) ** 2),  # K = −1/(1 + v²)²
    ("catenoid", (1.0, 0.8), -1 / np.cosh(0.8) ** 4),
    ("Enneper", (0.5, 0.3), -4 / (1 + 0.25 + 0.09) ** 4),
])
def test_minimal_surfaces_have_zero_mean_curvature(name, point, K):
    j = jet(name, *point)
    assert abs(surfaces.mean_curvature(*j)) < 1e-14
    assert abs(surfaces.mean_of_normal_curvatures(*j)) < 1e-14
    assert_allclose(surfaces.gaussian_curvature(*j), K, rtol=1e-13)


@pytest.mark.notes("def-1.3.1", "def-1.3.2")
def test_paraboloid_forms_at_the_vertex():
    # z = u² + v² at 0: g = I, L = 2I (N̂ = +z, ψ_uu = (0, 0, 2)), κ1 = κ2 = 2 (an umbilic), K = 4, H = 2
    j = jet("paraboloid z = u² + v²", 0.0, 0.0)
    assert_allclose(surfaces.first_fundamental_form(*j[:2]), np.eye(2))
    assert_allclose(surfaces.second_fundamental_form(*j), 2 * np.eye(2))
    assert_allclose(surfaces.shape_operator(*j), -2 * np.eye(2))
    assert_allclose(surfaces.gaussian_curvature(*j), 4.0)
    assert_allclose(surfaces.normal_curvature(*j, [3.0, -1.0]), 2.0)


@pytest.mark.notes("sec-1.3-area-element", "sec-1.4.3-brioschi")
def test_areas_and_gauss_bonnet():
    sphere, torus = numeric("sphere r = 2"), numeric("torus R = 2, r = 1")
    assert_allclose(surfaces.surface_area(sphere, (0, np.pi), (0, 2 * np.pi)), 16 * np.pi, rtol=1e-13)
    assert_allclose(surfaces.surface_area(torus, (0, 2 * np.pi), (0, 2 * np.pi)), 8 * np.pi**2, rtol=1e-13)
    # Gauss–Bonnet: ∫∫ K dA = 2πχ — 4π on the sphere, 0 on the torus
    assert_allclose(surfaces.total_gaussian_curvature(sphere, (0, np.pi), (0, 2 * np.pi)), 4 * np.pi, rtol=1e-13)
    assert abs(surfaces.total_gaussian_curvature(torus, (0, 2 * np.pi), (0, 2 * np.pi))) < 1e-12


@pytest.mark.notes("def-1.3.1")
def test_lengths_through_the_first_fundamental_form():
    # a latitude circle u = u0 on the sphere r = 2 is 2π r sin u0 long; a helix (t, t/2) on the unit cylinder
    # has ds/dt = √(1 + ¼); on the torus the outer equator (t, 0) is 2π(R + r)
    sphere, cylinder, torus = (numeric(k) for k in ("sphere r = 2", "cylinder r = 1", "torus R = 2, r = 1"))
    lat = surfaces.length_on_surface(sphere, lambda t: (1.0 + 0 * t, t), lambda t: (0 * t, 1 + 0 * t), (0, 2 * np.pi))
    assert_allclose(lat, 2 * np.pi * 2 * np.sin(1.0), rtol=1e-14)
    helix = surfaces.length_on_surface(cylinder, lambda t: (t, t / 2), lambda t: (1 + 0 * t, 0.5 + 0 * t), (0, 3.0))
    assert_allclose(helix, 3 * np.sqrt(1.25), rtol=1e-14)
    eq = surfaces.length_on_surface(torus, lambda t: (t, 0 * t), lambda t: (1 + 0 * t, 0 * t), (0, 2 * np.pi))
    assert_allclose(eq, 2 * np.pi * 3, rtol=1e-14)
    # the speed through I equals ‖γ'‖ of the curve in ℝ³
    j = jet("torus R = 2, r = 1", 0.3, 1.1)
    assert_allclose(surfaces.first_form_speed(j[0], j[1], 0.7, -0.4), np.linalg.norm(0.7 * j[0] - 0.4 * j[1]))


@pytest.mark.notes("def-1.5.2", "def-1.5.4")
def test_great_and_latitude_circles():
    sphere = numeric("sphere r = 2")
    t = np.linspace(0, 2 * np.pi, 7)
    for u0, kappa_g in ((np.pi / 2, 0.0), (1.0, np.cos(1.0) / np.sin(1.0) / 2)):  # |κ_g| = cot(u0)/r
        c = surfaces.curve_on_surface(*sphere.jet(np.full_like(t, u0), t).second, 0 * t, 1 + 0 * t, 0 * t, 0 * t)
        assert_allclose(np.abs(surfaces.geodesic_curvature(c.gamma_1, c.gamma_2, c.normal)), kappa_g, atol=1e-15)
        assert np.all(surfaces.is_geodesic(c.gamma_1, c.gamma_2, c.normal)) == (kappa_g == 0)
        # κ_n = −1/r on every curve of the sphere, τ_g = 0 (every direction is principal)
        assert_allclose(surfaces.curve_normal_curvature(c.gamma_1, c.gamma_2, c.normal), -0.5, rtol=1e-14)
        assert np.max(np.abs(surfaces.geodesic_torsion(c.gamma_1, c.normal, c.normal_1))) < 1e-15


@pytest.mark.notes("thm-1.5.1", "def-1.5.4")
def test_geodesic_equation_on_the_torus_has_zero_geodesic_curvature():
    torus = numeric("torus R = 2, r = 1")
    g = surfaces.geodesic(torus, 0.2, 0.4, 0.3, 0.9, 6.0, n=25)
    jets = torus.jet(g.u, g.v)
    # u'' from the equation itself: −Γ(u', u')
    Gamma = surfaces.christoffel_symbols(*jets.second)
    w = np.stack([g.du, g.dv], -1)
    acc = -np.einsum("nkij,ni,nj->nk", Gamma, w, w)
    c = surfaces.curve_on_surface(*jets.second, g.du, g.dv, acc[:, 0], acc[:, 1])
    assert np.max(np.abs(surfaces.geodesic_curvature(c.gamma_1, c.gamma_2, c.normal))) < 1e-13
    speed = np.linalg.norm(c.gamma_1, axis=-1)
    assert np.ptp(speed) < 1e-9  # constant speed (ODE tolerance 1e-12 over t = 6)


# ------------------------------------------------------------------------------------- properties (hypothesis)


@pytest.mark.notes("def-1.4.3")
@given(coefficients, points, rotations(), st.tuples(*[st.floats(-2, 2)] * 4))
def test_curvatures_are_invariant(c, p, R, A):
    # K is invariant under rigid motions and reparameterisation; H too when the Jacobian is positive, and H
    # changes sign when it is negative (the normal flips)
    A = np.array(A).reshape(2, 2)
    assume(abs(np.linalg.det(A)) > 0.1)
    j = graph_jet(graph(c), *p)
    K, H = surfaces.gaussian_curvature(*j), surfaces.mean_curvature(*j)
    moved = [x @ R.T for x in j]
    assert_allclose(surfaces.gaussian_curvature(*moved), K, atol=1e-9 * max(1, abs(K)))
    assert_allclose(surfaces.mean_curvature(*moved), H, atol=1e-9 * max(1, abs(H)))
    # (u, v) = A (s, t): ψ_s = A₁₁ψ_u + A₂₁ψ_v, ..., second derivatives ψ_ab = Σ A_ia A_jb ψ_ij
    pu, pv, puu, puv, pvv = j
    first = [A[0, k] * pu + A[1, k] * pv for k in range(2)]
    H2 = np.array([[puu, puv], [puv, pvv]])
    second = {(a, b): np.einsum("i,j,ijx->x", A[:, a], A[:, b], H2) for a in range(2) for b in range(2)}
    re = (*first, second[0, 0], second[0, 1], second[1, 1])
    assert_allclose(surfaces.gaussian_curvature(*re), K, atol=1e-8 * max(1, abs(K)))
    assert_allclose(surfaces.mean_curvature(*re), np.sign(np.linalg.det(A)) * H, atol=1e-8 * max(1, abs(H)))


@pytest.mark.notes("thm-1.4.2", "def-1.4.2", "thm-1.4.1")
@given(coefficients, points, st.floats(0, 2 * np.pi))
def test_euler_formula_and_principal_directions(c, p, theta):
    j = graph_jet(graph(c), *p)
    pc = surfaces.principal_curvatures(*j, umbilic="nan")
    assume(np.all(np.isfinite(pc.e1)) and pc.kappa1 - pc.kappa2 > 1e-6)
    N = surfaces.gauss_map(*j[:2])
    # e1, e2 are unit, tangent, orthogonal, right-handed with N̂
    assert_allclose(np.linalg.det(np.stack([pc.e1, pc.e2, N])), 1.0, atol=1e-12)
    x = np.cos(theta) * pc.e1 + np.sin(theta) * pc.e2
    coordinates = np.linalg.lstsq(np.stack(j[:2], -1), x, rcond=None)[0]
    kn = surfaces.normal_curvature(*j, coordinates)
    assert_allclose(kn, surfaces.euler_formula(pc.kappa1, pc.kappa2, theta), atol=1e-9 * max(1, abs(pc.kappa2)))
    assert pc.kappa2 - 1e-9 <= kn <= pc.kappa1 + 1e-9  # κ1 and κ2 are the extremes
    S = -surfaces.shape_operator(*j)  # g⁻¹L
    assert_allclose(pc.kappa1 * pc.kappa2, np.linalg.det(S), atol=1e-9 * max(1, abs(np.linalg.det(S))))
    assert_allclose(pc.kappa1 + pc.kappa2, np.trace(S), atol=1e-9 * max(1, abs(np.trace(S))))


@pytest.mark.notes("sec-1.4.3-brioschi")
@given(coefficients, points)
def test_theorema_egregium(c, p):
    # K from E, F, G and their derivatives only equals det L / det g, on a random cubic graph z = h(u, v)
    h = graph(c)
    d = {(a, b): h(*p, a, b) for a in range(4) for b in range(4 - a)}
    hu, hv, huu, huv, hvv = d[1, 0], d[0, 1], d[2, 0], d[1, 1], d[0, 2]
    huuv, huvv = d[2, 1], d[1, 2]
    E, F, G = 1 + hu**2, hu * hv, 1 + hv**2
    values = (E, F, G, 2 * hu * huu, 2 * hu * huv, huu * hv + hu * huv, huv * hv + hu * hvv, 2 * hv * huv,
              2 * hv * hvv, 2 * (huv**2 + hu * huvv), huuv * hv + huu * hvv + huv**2 + hu * huvv,
              2 * (huv**2 + hv * huuv))
    K = surfaces.gaussian_curvature(*graph_jet(h, *p))
    assert_allclose(surfaces.brioschi_gaussian_curvature(*values), K, atol=1e-10 * max(1, abs(K)))


@pytest.mark.notes("thm-1.6.1", "def-1.6.1")
@given(coefficients, points)
def test_laplace_beltrami_of_the_position_is_twice_h_times_n(c, p):
    j = graph_jet(graph(c), *p)
    expected = 2 * surfaces.mean_curvature(*j) * surfaces.gauss_map(*j[:2])
    assert_allclose(surfaces.laplace_beltrami_of_position(*j), expected, atol=1e-10 * max(1, np.abs(expected).max()))


@pytest.mark.notes("sec-1.5.2-christoffel-symbols")
@given(coefficients, points)
def test_christoffel_symbols_extrinsic_equals_intrinsic(c, p):
    j = graph_jet(graph(c), *p)
    from fgraphics.oracles.in_house import christoffel_from_metric

    assert_allclose(surfaces.christoffel_symbols(*j), christoffel_from_metric(*j), atol=1e-10)


@pytest.mark.notes("def-1.5.1", "def-1.5.2", "def-1.5.3")
@given(coefficients, points, st.tuples(*[st.floats(-2, 2)] * 4))
def test_darboux_frame_and_equations(c, p, rates):
    du, dv, ddu, ddv = rates
    assume(du * du + dv * dv > 1e-2)
    j = graph_jet(graph(c), *p)
    cj = surfaces.curve_on_surface(*j, du, dv, ddu, ddv)
    f = surfaces.darboux_frame(cj.gamma_1, cj.normal)
    assert_allclose(np.stack(f) @ np.stack(f).T, np.eye(3), atol=1e-12)
    assert_allclose(np.cross(f.T, f.U), f.N, atol=1e-12)  # right-handed
    kn = surfaces.curve_normal_curvature(cj.gamma_1, cj.gamma_2, cj.normal)
    kg = surfaces.geodesic_curvature(cj.gamma_1, cj.gamma_2, cj.normal)
    tg = surfaces.geodesic_torsion(cj.gamma_1, cj.normal, cj.normal_1)
    s = np.linalg.norm(cj.gamma_1)
    # κ_s² = κ_n² + κ_g² with the curve's own curvature (§1.1)
    assert_allclose(kn**2 + kg**2, curves.curvature(cj.gamma_1, cj.gamma_2) ** 2, atol=1e-9 * max(1, kn**2 + kg**2))
    # rows 1 and 3 of the Darboux equations: T̂' = s'(κ_g Û + κ_n N̂), N̂' = s'(−κ_n T̂ − τ_g Û)
    A = surfaces.darboux_matrix(kg, kn, tg, s)
    dT = (cj.gamma_2 - (cj.gamma_2 @ f.T) * f.T) / s
    assert_allclose(dT, A[0] @ np.stack(f), atol=1e-9 * max(1, np.abs(dT).max()))
    assert_allclose(cj.normal_1, A[2] @ np.stack(f), atol=1e-9 * max(1, np.abs(cj.normal_1).max()))
    # Thm 1.4.1: κ_n of the curve is II(T̂)/I(T̂) of the surface
    assert_allclose(kn, surfaces.normal_curvature(*j, [du, dv]), atol=1e-9 * max(1, abs(kn)))


@pytest.mark.notes("thm-1.2.1", "def-1.2.4", "def-1.2.6")
def test_chain_rule_and_chart_independence():
    # d(g ∘ f) = dg ∘ df for f: polar → plane, g: plane → paraboloid
    f = lambda x: np.array([x[0] * np.cos(x[1]), x[0] * np.sin(x[1])])  # noqa: E731
    g = lambda y: np.array([y[0], y[1], y[0] ** 2 + y[1] ** 2])  # noqa: E731
    x = np.array([1.3, 0.4])
    assert_allclose(surfaces.differential(lambda z: g(f(z)), x),
                    surfaces.differential(g, f(x)) @ surfaces.differential(f, x), atol=1e-10)
    # the paraboloid as a graph and in polar coordinates: the same tangent plane at the same point
    polar = lambda x: g(f(x))  # noqa: E731
    J_polar, J_graph = surfaces.differential(polar, x), surfaces.differential(g, f(x))
    assert_allclose(surfaces.tangent_projector(*J_polar.T), surfaces.tangent_projector(*J_graph.T), atol=1e-10)


@pytest.mark.notes("def-1.6.1")
def test_laplace_beltrami_of_coordinate_functions_on_the_sphere():
    # on a sphere of radius r, Δ x_i = −2 x_i / r² (the coordinates are eigenfunctions with eigenvalue −2/r²)
    j = numeric("sphere r = 2").jet(0.9, 0.4)
    assert_allclose(surfaces.laplace_beltrami_of_position(*j.second), -2 * j.psi / 4, atol=1e-14)


# ---------------------------------------------------------------------------- discrete oracles (convergence)


def _torus_grid(nu):
    from fgraphics.mesh import generate

    V, F = generate.torus(2.0, 1.0, nu, nu // 2)
    Uu, Vv = np.meshgrid(np.linspace(0, 2 * np.pi, nu, endpoint=False),
                         np.linspace(0, 2 * np.pi, nu // 2, endpoint=False), indexing="ij")
    return V, F, jet("torus R = 2, r = 1", Uu.ravel(), Vv.ravel())


@pytest.mark.notes("def-1.4.2", "def-1.4.3")
def test_libigl_and_pymeshlab_converge_to_the_analytic_curvatures():
    # libigl's principal_curvature (quadric fitting; positive on convex parts with outward normals, so −κ here)
    # and pymeshlab's discrete Gaussian curvature converge at second order on refined torus grids.
    igl = pytest.importorskip("igl")
    pymeshlab = pytest.importorskip("pymeshlab")
    errors_igl, errors_pm = [], []
    for nu in (32, 64, 128):
        V, F, j = _torus_grid(nu)
        pc = surfaces.principal_curvatures(*j)
        _, _, k1, k2, _ = igl.principal_curvature(V, F)
        errors_igl.append(np.max(np.abs(np.sort(-np.c_[k1, k2], 1) - np.c_[pc.kappa2, pc.kappa1])))
        ms = pymeshlab.MeshSet()
        ms.add_mesh(pymeshlab.Mesh(V, F.astype(np.int32)))
        ms.compute_scalar_by_discrete_curvature_per_vertex(curvaturetype="Gaussian Curvature")
        errors_pm.append(np.max(np.abs(ms.current_mesh().vertex_scalar_array() - surfaces.gaussian_curvature(*j))))
    order_igl = np.log2(np.array(errors_igl[:-1]) / errors_igl[1:])
    order_pm = np.log2(np.array(errors_pm[:-1]) / errors_pm[1:])
    # measured: libigl 0.73, 0.22, 0.052 (order 1.7, 2.1); pymeshlab 0.021, 0.0054, 0.0014 (order 2.0, 2.0)
    assert np.all(order_igl > 1.5) and np.all(order_pm > 1.8), (errors_igl, errors_pm)


# ------------------------------------------------------------------------------------------------- bad input


@pytest.mark.notes("def-1.2.7", "def-1.3.1")
def test_singular_points_and_bad_input():
    pole = jet("sphere r = 2", 0.0, 0.4)
    for f in (surfaces.gauss_map, surfaces.first_fundamental_form, surfaces.tangent_basis):
        with pytest.raises(ValueError, match="singular"):
            f(*pole[:2])
    with pytest.raises(ValueError, match="singular"):
        surfaces.gaussian_curvature(*pole)
    j = jet("torus R = 2, r = 1", 0.3, 0.2)
    with pytest.raises(ValueError, match="finite"):
        surfaces.mean_curvature(j[0] * np.nan, *j[1:])
    with pytest.raises(ValueError, match="shape"):
        surfaces.second_fundamental_form(j[0], j[1], j[2][:2], j[3], j[4])
    with pytest.raises(ValueError, match="zero vector"):
        surfaces.normal_curvature(*j, [0.0, 0.0])
    c = surfaces.curve_on_surface(*j, 0.0, 0.0, 1.0, 0.0)
    with pytest.raises(ValueError, match="zero speed"):
        surfaces.geodesic_curvature(c.gamma_1, c.gamma_2, c.normal)
    with pytest.raises(ValueError, match="not tangent"):
        surfaces.darboux_frame(c.normal, c.normal)
    with pytest.raises(ValueError, match="umbilic"):
        surfaces.principal_curvatures(*j, umbilic="ignore")
    with pytest.raises(ValueError, match="initial velocity"):
        surfaces.geodesic(numeric("torus R = 2, r = 1"), 0, 0, 0, 0, 1.0)


@pytest.mark.notes("def-1.3.1")
def test_symbolic_surface_exact_answers():
    torus = SymbolicSurface(lambda u, v: ((2 + sp.cos(v)) * sp.cos(u), (2 + sp.cos(v)) * sp.sin(u), sp.sin(v)))
    a = torus.at(0, sp.pi)
    assert (a.exact["K"], a.exact["H"], a.exact["kappa1"], a.exact["kappa2"]) == (-1, 0, 1, -1)
    assert SymbolicSurface([U, V, U * V]).at(0, 0).exact["K"] == -1
    assert "K" in SymbolicSurface(FAMILY["sphere r = 2"][0](sp, U, V), U, V).at(0, 0).undefined
    with pytest.raises(ValueError):
        SymbolicSurface([U, V])


@pytest.mark.notes("def-1.4.3")
def test_symbolic_principal_curvatures_for_every_u_v_are_the_paraboloid_s_closed_forms():
    """z = u² + v² (r² = u² + v²): κ1 = 2/√(1 + 4r²) along the parallel, κ2 = 2/(1 + 4r²)^(3/2) along the
    meridian. √(H² − K) is taken of the factored H² − K, a perfect square, so the forms come out simplified."""
    a = SymbolicSurface([U, V, U**2 + V**2], U, V).at(U, V)
    w = 1 + 4 * (U**2 + V**2)
    assert sp.simplify(a.exact["kappa1"] - 2 / sp.sqrt(w)) == 0
    assert sp.simplify(a.exact["kappa2"] - 2 / w**sp.Rational(3, 2)) == 0
    assert not a.exact["kappa1"].has(sp.Abs) and sp.count_ops(a.exact["kappa1"]) <= sp.count_ops(2 / sp.sqrt(w))


# ------------------------------------------------------------------------------------------------------- errata


@pytest.mark.notes("def-1.4.2")
def test_erratum_principal_directions_are_not_eigenvectors_of_l():
    # notes: "the principal directions are the eigenvectors of the second fundamental form". On the torus at
    # (u, v) = (0.4, 0.5) in a sheared chart (g ≠ I), κ_n along L's eigenvectors is not κ1, κ2.
    pu, pv, puu, puv, pvv = jet("torus R = 2, r = 1", 0.4, 0.5)
    A = np.array([[1.0, 0.7], [0.0, 1.0]])  # (u, v) = A (s, t): ψ_s = ψ_u, ψ_t = 0.7 ψ_u + ψ_v
    sheared = (pu, 0.7 * pu + pv, puu, 0.7 * puu + puv, 0.49 * puu + 1.4 * puv + pvv)
    L = surfaces.second_fundamental_form(*sheared)
    _, vectors = np.linalg.eigh(L)
    kn_on_L_vectors = [surfaces.normal_curvature(*sheared, vectors[:, k]) for k in range(2)]
    pc = surfaces.principal_curvatures(*sheared)
    assert min(abs(kn_on_L_vectors[1] - pc.kappa1), abs(kn_on_L_vectors[0] - pc.kappa2)) > 0.01
    assert np.linalg.norm(A) > 0  # (the shear is the only change: principal curvatures are chart-free)
    assert_allclose([pc.kappa1, pc.kappa2], surfaces.principal_curvatures(pu, pv, puu, puv, pvv)[:2], atol=1e-12)


@pytest.mark.notes("def-1.3.2")
def test_erratum_second_form_expansion_sign():
    # notes: II_p(x) = −x·d_pN̂(x) = … = −Σ x_i L_ij x_j. With L_ij = −N̂_j·ψ_i the expansion is +Σ x_i L_ij x_j:
    # on the sphere (κ_n = −1/r by Def 1.4.1 with outward N̂) the printed sign gives +1/r.
    j = jet("sphere r = 2", 1.0, 0.5)
    x = np.array([0.3, 0.8])
    L, g = surfaces.second_fundamental_form(*j), surfaces.first_fundamental_form(*j[:2])
    printed = -(x @ L @ x) / (x @ g @ x)
    assert_allclose(surfaces.normal_curvature(*j, x), -0.5, rtol=1e-14)
    assert_allclose(printed, +0.5, rtol=1e-14)


@pytest.mark.notes("thm-1.6.1")
def test_erratum_laplace_beltrami_sign():
    # notes: Δ_M x = −2H N̂. With the notes' κ_n (H = −1/r on a sphere with outward N̂) Δ_M x = −(2/r²) x = +2H N̂.
    j = jet("sphere r = 2", 0.9, 0.4)
    H, N = surfaces.mean_curvature(*j), surfaces.gauss_map(*j[:2])
    delta = surfaces.laplace_beltrami_of_position(*j)
    assert_allclose(delta, 2 * H * N, atol=1e-15)
    assert np.linalg.norm(delta - (-2 * H * N)) > 1.9  # the printed form is off by 4|H| = 2


@pytest.mark.notes("thm-1.5.1")
def test_erratum_geodesics_are_only_locally_shortest():
    # notes: "γ minimises the arc length if and only if γ is geodesic". A great circle followed past the antipode
    # is a geodesic (κ_g = 0) from a to b, of length 1.5 π r; the other arc of the same circle is 0.5 π r.
    sphere = numeric("sphere r = 2")
    g = surfaces.geodesic(sphere, np.pi / 2, 0.0, 0.0, 1.0, 1.5 * np.pi, n=7)  # along the equator, speed r = 2
    a, b = g.x[0], g.x[-1]
    length = 2 * 1.5 * np.pi
    chord_angle = np.arccos(np.clip(a @ b / 4, -1, 1))
    assert_allclose(chord_angle, 0.5 * np.pi, atol=1e-9)
    assert length > 2.9 * (2 * chord_angle)  # the geodesic is three times the shortest path
    # and it is a geodesic all along
    c = surfaces.curve_on_surface(*sphere.jet(g.u, g.v).second, g.du, g.dv, 0 * g.t, 0 * g.t)
    assert np.all(surfaces.is_geodesic(c.gamma_1, c.gamma_2, c.normal))


@pytest.mark.notes("def-1.2.7")
def test_erratum_gauss_map_lands_in_the_two_sphere():
    # notes: N̂ : U → S³. The unit normals of a surface in ℝ³ are points of S² ⊂ ℝ³ (three components).
    N = surfaces.gauss_map(*jet("torus R = 2, r = 1", np.linspace(0, 6, 5), np.linspace(0, 3, 5))[:2])
    assert N.shape == (5, 3)
    assert_allclose(np.linalg.norm(N, axis=-1), 1.0, rtol=1e-15)


@pytest.mark.notes("def-1.2.6")
def test_erratum_differential_map_diagram():
    # notes' diagram: the top arrow T_pM → T_f(p)N is labelled d₀f' and the bottom ℝᵏ → ℝ^ℓ. But d₀f' maps
    # coordinates ℝⁿ → ℝᵐ (here 2 × 2) and d_pf maps tangent planes in ℝ³ (3 × 3 on T_pM): the labels are swapped
    # and the bottom spaces are ℝⁿ, ℝᵐ.
    from fgraphics.registry.cases.surfaces import differential_map_cases

    case = differential_map_cases(3, 0)[0]
    assert case.inputs["df_coordinates"].shape == (2, 2)
    dpf = surfaces.differential_map(**case.inputs)
    assert dpf.shape == (3, 3)
    R, p = case.data
    assert_allclose(dpf, R @ (np.eye(3) - np.outer(p, p)), atol=1e-12)


# ------------------------------------------------------------------------------------------------- fast path


@pytest.mark.notes("def-1.4.2")
def test_fast_principal_curvatures_agree_and_keep_the_checks(fast_backend):
    from fgraphics.fast import surfaces as fast_surfaces

    rng = np.random.default_rng(1)
    j = jet("torus R = 2, r = 1", rng.uniform(0, 6, 500), rng.uniform(0, 6, 500))
    ref, got = surfaces.principal_curvatures(*j), fast_surfaces.principal_curvatures(*j)
    for a, b in zip(ref, got):
        assert_allclose(b, a, atol=1e-12)
    # float32 kernels: ~1e-7 relative rounding of O(1) curvatures
    for a, b in zip(ref, fast_surfaces.principal_curvatures(*j, precision="float32")):
        assert_allclose(b, a, atol=5e-6)
    sphere = jet("sphere r = 2", 0.7, 0.3)
    with pytest.raises(ValueError, match="umbilic"):
        fast_surfaces.principal_curvatures(*sphere)
    assert np.all(np.isnan(fast_surfaces.principal_curvatures(*sphere, umbilic="nan").e1))
    with pytest.raises(ValueError, match="singular"):
        fast_surfaces.principal_curvatures(*jet("sphere r = 2", 0.0, 0.3))


@pytest.mark.notes("def-1.2.7", "def-1.3.2")
def test_erratum_the_shape_operator_is_minus_the_differential_of_the_gauss_map():
    # notes (§1.2.2): d_pN̂ "is known as the Shape Operator". With the notes' L_ij = −N̂_j·ψ_i its eigenvalues are
    # −κ1, −κ2: on a sphere of radius 2 (outward N̂) d_pN̂ = +½ I while κ_n = −½ in every direction; the operator
    # whose eigenvalues are the principal curvatures is −d_pN̂ = g⁻¹L
    j = jet("sphere r = 2", 1.0, 0.5)
    dN = surfaces.shape_operator(*j)  # the matrix of d_pN̂ in the basis (ψ_u, ψ_v)
    g, L = surfaces.first_fundamental_form(*j[:2]), surfaces.second_fundamental_form(*j)
    assert_allclose(np.linalg.eigvals(dN), [0.5, 0.5], atol=1e-14)
    assert_allclose(np.linalg.eigvals(np.linalg.solve(g, L)), [-0.5, -0.5], atol=1e-14)
    assert_allclose(surfaces.normal_curvature(*j, np.array([0.3, 0.8])), -0.5, rtol=1e-14)
    # the same on the torus, where κ1 ≠ κ2
    j = jet("torus R = 2, r = 1", 0.4, 0.5)
    pc = surfaces.principal_curvatures(*j)
    assert_allclose(np.sort(np.linalg.eigvals(surfaces.shape_operator(*j)).real), np.sort([-pc.kappa1, -pc.kappa2]),
                    atol=1e-13)


@pytest.mark.notes("def-1.5.3")
@pytest.mark.parametrize("c", [0.5, -1.5])
def test_erratum_geodesic_torsion_is_minus_the_turn_of_the_normal_towards_u(c):
    # notes: "geodesic torsion is the rate of change N̂' in the direction Û", i.e. N̂'·Û = s'τ_g. Def 1.5.3 says
    # Û'·N̂ = s'τ_g, and Û·N̂ = 0 gives N̂'·Û = −Û'·N̂ = −s'τ_g. On the cylinder (r cos u, r sin u, v) along the
    # helix u = t, v = ct (outward N̂ = (cos t, sin t, 0)): Û = (c sin t, −c cos t, r)/s', τ_g = c/(r² + c²)
    r, t = 2.0, np.linspace(0, 6, 7)
    s = np.hypot(r, c)
    gamma_1 = np.stack([-r * np.sin(t), r * np.cos(t), np.full_like(t, c)], -1)
    N = np.stack([np.cos(t), np.sin(t), 0 * t], -1)
    N_1 = np.stack([-np.sin(t), np.cos(t), 0 * t], -1)
    U = surfaces.darboux_frame(gamma_1, N).U
    U_1 = np.stack([c * np.cos(t), c * np.sin(t), 0 * t], -1) / s  # d/dt of Û, by hand
    assert_allclose(U, np.stack([c * np.sin(t), -c * np.cos(t), np.full_like(t, r)], -1) / s, atol=1e-15)
    tau_g = surfaces.geodesic_torsion(gamma_1, N, N_1)
    assert_allclose(tau_g, c / (r * r + c * c), rtol=1e-14)
    assert_allclose(np.sum(U_1 * N, -1), s * tau_g, rtol=1e-14)  # Def 1.5.3
    assert_allclose(np.sum(N_1 * U, -1), -s * tau_g, rtol=1e-14)  # the rate of N̂ towards Û: the opposite sign


@pytest.mark.notes("def-1.5.2")
def test_erratum_geodesic_curvature_belongs_to_the_curve_not_the_surface():
    # notes (Def 1.5.2): "the geodesic curvature of M". Through the same point of the same sphere (radius 2) in the
    # same direction, the great circle has κ_g = 0 and the circle of latitude 60° has κ_g = tan(60°)/2: κ_g is a
    # property of the curve γ on M (both have κ_n = −1/2, the surface's, in that direction)
    R, lat = 2.0, np.radians(60)
    p = R * np.array([np.cos(lat), 0, np.sin(lat)])
    N, T = p / R, np.array([0.0, 1, 0])
    great_2 = -p / R**2  # unit speed along the great circle through p in direction T
    latitude_2 = -np.array([1.0, 0, 0]) / (R * np.cos(lat))  # unit speed round the z axis, radius R cos(lat)
    assert_allclose(surfaces.geodesic_curvature(T, great_2, N), 0, atol=1e-15)
    assert_allclose(abs(surfaces.geodesic_curvature(T, latitude_2, N)), np.tan(lat) / R, rtol=1e-14)
    for second in (great_2, latitude_2):
        assert_allclose(surfaces.curve_normal_curvature(T, second, N), -1 / R, rtol=1e-14)


def _scaled_surface_quantities():
    return {"N̂": (lambda *j: surfaces.gauss_map(*j[:2]), 0), "g": (lambda *j: surfaces.first_fundamental_form(*j[:2]), 2),
            "area element": (lambda *j: surfaces.area_element(*j[:2]), 2),
            "L": (surfaces.second_fundamental_form, 1), "shape operator": (surfaces.shape_operator, -1),
            "κ_n": (lambda *j: surfaces.normal_curvature(*j, np.array([0.3, 0.8])), -1),
            "κ1, κ2": (lambda *j: np.stack(surfaces.principal_curvatures(*j)[:2]), -1),
            "K": (surfaces.gaussian_curvature, -2), "H": (surfaces.mean_curvature, -1),
            "mean of κ_n": (surfaces.mean_of_normal_curvatures, -1), "Γ": (surfaces.christoffel_symbols, 0),
            "Δ_M x": (surfaces.laplace_beltrami_of_position, -1)}


@pytest.mark.notes("def-1.3.1", "def-1.3.2", "def-1.4.2", "def-1.4.3", "thm-1.6.1")
@pytest.mark.parametrize("name", list(_scaled_surface_quantities()))
@given(st.floats(0.1, 6.0), st.floats(0.1, 3.0), st.floats(-1, 1))
def test_surface_quantities_scale_with_the_surface_from_1e_minus_300_to_1e300(name, u, w, t):
    # ψ × s gives each quantity × s^k (k its length units) for s = 10^e, |e| ≤ 300/|k| so that the answer stays a
    # float64; computed unscaled, ψ_u × ψ_v under- or overflowed past 1e∓154 and every quantity was refused
    f, k = _scaled_surface_quantities()[name]
    j = jet("torus R = 2, r = 1", u, w)
    s = 10.0 ** round(t * (300 // max(abs(k), 1)))
    assert_allclose(f(*(x * s for x in j)) / s**k, f(*j), rtol=1e-12, atol=1e-13 * np.abs(f(*j)).max())
