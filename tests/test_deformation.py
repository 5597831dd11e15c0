"""Free-form deformation (§3.1): identity, affine reproduction, partition of unity, bad input."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from numpy.testing import assert_allclose
from strategies import rotations

from fgraphics import deformation as D

BOX = {"origin": np.array([0.0, 0, 0]), "S": np.array([2.0, 0, 0]), "T": np.array([0.0, 1, 0]),
       "U": np.array([0.0, 0, 3])}


@pytest.mark.notes("sec-3.1-free-form-deformation")
def test_rest_lattice_is_the_identity_and_a_corner_pull():
    rng = np.random.default_rng(0)
    X = rng.uniform(0, 1, (50, 3)) * [2, 1, 3]
    lattice = D.ffd_lattice(**BOX, degrees=(2, 3, 1))
    assert_allclose(D.ffd_deform(X, lattice, **BOX), X, atol=1e-14)
    # moving the control point at the corner (s, t, u) = (1, 1, 1) moves that corner by the same amount and the
    # opposite corner not at all (Bernstein endpoints interpolate)
    moved = lattice.copy()
    moved[-1, -1, -1] += [0.5, 0, 0]
    corners = np.array([[2.0, 1, 3], [0.0, 0, 0]])
    assert_allclose(D.ffd_deform(corners, moved, **BOX), [[2.5, 1, 3], [0, 0, 0]], atol=1e-14)


@pytest.mark.notes("sec-3.1-free-form-deformation")
@given(rotations(), st.floats(0.5, 2.0), st.integers(1, 4), st.integers(0, 100))
def test_an_affine_motion_of_the_lattice_is_that_affine_map(R, scale, degree, seed):
    # Bernstein polynomials reproduce linear functions: A P + b for every control point gives A X + b
    rng = np.random.default_rng(seed)
    A = scale * R @ np.diag([1.0, 0.7, 1.3])
    b = rng.normal(size=3)
    lattice = D.ffd_lattice(**BOX, degrees=(degree, 2, 3))
    X = rng.uniform(0, 1, (20, 3)) * [2, 1, 3]
    assert_allclose(D.ffd_deform(X, lattice @ A.T + b, **BOX), X @ A.T + b, atol=1e-12)
    # partition of unity: a lattice of one point everywhere maps every X to it
    assert_allclose(D.ffd_deform(X, np.ones_like(lattice) * b, **BOX), np.broadcast_to(b, X.shape), atol=1e-13)


@pytest.mark.notes("sec-3.1-free-form-deformation")
def test_bad_input():
    lattice = D.ffd_lattice(**BOX)
    with pytest.raises(ValueError, match="outside"):
        D.ffd_deform([[3.0, 0.5, 0.5]], lattice, **BOX)
    with pytest.raises(ValueError, match="dependent"):
        D.ffd_lattice(BOX["origin"], BOX["S"], 2 * BOX["S"], BOX["U"])
    with pytest.raises(ValueError, match="shape"):
        D.ffd_deform([[1.0, 0.5, 0.5]], lattice[0], **BOX)
    with pytest.raises(ValueError, match="degrees"):
        D.ffd_lattice(**BOX, degrees=(0, 1, 1))


TWO = {"masses": np.ones(2), "springs": np.array([[0, 1]]), "stiffness": 1.0, "rest": 1.0}


@pytest.mark.notes("sec-3.1-mass-spring")
def test_a_single_spring_is_a_harmonic_oscillator():
    # two unit masses, k = 1, rest length 1, stretched to 1.2: the separation oscillates with ω = √(2k/m) = √2,
    # amplitude 0.2, and the centre of mass stays put
    x, vel = np.array([[0.0, 0, 0], [1.2, 0, 0]]), np.zeros((2, 3))
    h, steps = 1e-3, 4443  # a little more than one period 2π/√2 = 4.4429
    separation = []
    for _ in range(steps):
        x, vel = D.mass_spring_step(x, vel, dt=h, **TWO)
        separation.append(x[1, 0] - x[0, 0])
    separation = np.array(separation)
    assert_allclose(separation.max(), 1.2, atol=1e-3)
    assert_allclose(separation.min(), 0.8, atol=1e-3)
    minimum_at = (np.argmin(separation) + 1) * h
    assert_allclose(minimum_at, np.pi / np.sqrt(2), atol=2e-3)  # half a period
    assert_allclose(x.mean(0), [0.6, 0, 0], atol=1e-12)


@pytest.mark.notes("sec-3.1-mass-spring")
def test_symplectic_energy_stays_bounded_and_explicit_drifts():
    x0, v0 = np.array([[0.0, 0, 0], [1.2, 0, 0]]), np.zeros((2, 3))
    E0 = D.spring_energy(x0, v0, **TWO)
    drift = {}
    for method in ("symplectic", "explicit"):
        _, _, energies = D.mass_spring_simulate(x0, v0, dt=1e-2, steps=10_000, method=method, **TWO)
        assert energies[0] == E0
        drift[method] = np.abs(energies - E0).max() / E0
    # measured: symplectic 0.7% (bounded, oscillating), explicit a sevenfold growth
    assert drift["symplectic"] < 0.01 and drift["explicit"] > 1.0


@pytest.mark.notes("sec-3.1-mass-spring")
@given(st.integers(0, 1000))
def test_momentum_is_conserved_without_external_forces(seed):
    rng = np.random.default_rng(seed)
    x, vel, m = rng.normal(size=(5, 3)), rng.normal(size=(5, 3)), rng.uniform(0.5, 2, 5)
    springs = np.array([[0, 1], [1, 2], [2, 3], [3, 4], [4, 0], [0, 2]])
    p0 = m @ vel
    for _ in range(50):
        x, vel = D.mass_spring_step(x, vel, m, springs, 2.0, 1.0, 1e-3, damping=0.3)
    assert_allclose(m @ vel, p0, atol=1e-10)


@pytest.mark.notes("sec-3.1-mass-spring")
@settings(max_examples=20, deadline=None)
@given(st.integers(0, 10_000))
def test_spring_jacobians_are_the_derivatives_of_the_forces(seed):
    rng = np.random.default_rng(seed)
    x, vel = rng.normal(size=(5, 3)), rng.normal(size=(5, 3))
    springs = np.array([[0, 1], [1, 2], [2, 3], [3, 4], [4, 0], [0, 2]])
    k, L0, c = rng.uniform(1, 3, 6), rng.uniform(0.5, 1.5, 6), rng.uniform(0, 1)
    Kx, Kv = D.spring_jacobians(x, vel, springs, k, L0, c)
    eps = 1e-6  # central differences: error O(eps²) ≈ 1e-12 times the third derivative, plus 1e-10 rounding
    for K, f, y in ((Kx, lambda y: D.spring_forces(y.reshape(5, 3), vel, springs, k, L0, c), x),
                    (Kv, lambda y: D.spring_forces(x, y.reshape(5, 3), springs, k, L0, c), vel)):
        J = np.stack([(f(y.reshape(-1) + eps * e) - f(y.reshape(-1) - eps * e)).reshape(-1) / (2 * eps)
                      for e in np.eye(15)], axis=1)
        assert_allclose(K.toarray(), J, atol=1e-7)
        assert_allclose(np.asarray(K.sum(axis=0)).reshape(5, 3).sum(axis=0), 0, atol=1e-12)  # momentum


@pytest.mark.notes("sec-3.1-mass-spring")
def test_implicit_euler_solves_its_equations_and_is_stable():
    from scipy.optimize import root

    rng = np.random.default_rng(2)
    x, vel, m = rng.normal(size=(4, 3)), rng.normal(size=(4, 3)), rng.uniform(0.5, 2, 4)
    springs, k, L0, c, h = np.array([[0, 1], [1, 2], [2, 3], [3, 0], [0, 2]]), 3.0, 1.0, 0.2, 0.05
    x1, v1 = D.mass_spring_step(x, vel, m, springs, k, L0, h, damping=c, method="implicit")
    # the definition: M(v₁ − v₀) = h F(x₀ + h v₁, v₁), x₁ = x₀ + h v₁; and scipy's root finder agrees
    residual = m[:, None] * (v1 - vel) - h * D.spring_forces(x1, v1, springs, k, L0, c)
    assert np.abs(residual).max() < 1e-12 and np.allclose(x1, x + h * v1, atol=1e-15)
    g = lambda w: (m[:, None] * (w.reshape(4, 3) - vel)  # noqa: E731
                   - h * D.spring_forces(x + h * w.reshape(4, 3), w.reshape(4, 3), springs, k, L0, c)).reshape(-1)
    assert_allclose(root(g, vel.reshape(-1), tol=1e-14).x.reshape(4, 3), v1, atol=1e-10)
    # a time step 10× the explicit stability limit: symplectic Euler refuses, implicit Euler runs and (undamped)
    # dissipates energy monotonically instead of blowing up
    two = {"masses": np.ones(2), "springs": np.array([[0, 1]]), "stiffness": 100.0, "rest": 1.0}
    xs, vs = np.array([[0.0, 0, 0], [1.3, 0, 0]]), np.zeros((2, 3))
    h = 10 * 2 / np.sqrt(4 * 100.0)
    with pytest.raises(ValueError, match="stability"):
        D.mass_spring_step(xs, vs, dt=h, **two)
    X, Vs, energies = D.mass_spring_simulate(xs, vs, dt=h, steps=30, method="implicit", **two)
    assert X.shape == Vs.shape == (31, 2, 3) and energies.shape == (31,)
    assert np.all(np.diff(energies) <= 1e-12) and energies[-1] < 0.1 * energies[0]
    xs, vs = X[-1], Vs[-1]
    with pytest.raises(ValueError, match="Newton"):
        D.mass_spring_step(xs + [[0, 0, 0], [0.5, 0, 0]], vs, dt=h, method="implicit", max_iterations=1, **two)


@pytest.mark.notes("sec-3.1-mass-spring")
def test_implicit_euler_is_first_order():
    # the oscillator of test_a_single_spring_is_a_harmonic_oscillator: separation 1 + 0.2 cos(√2 t); halving h
    # halves the error at T = 1 (first order)
    errors = []
    for h in (1e-2, 5e-3, 2.5e-3):
        x, vel = np.array([[0.0, 0, 0], [1.2, 0, 0]]), np.zeros((2, 3))
        for _ in range(round(1 / h)):
            x, vel = D.mass_spring_step(x, vel, dt=h, method="implicit", **TWO)
        errors.append(abs(x[1, 0] - x[0, 0] - (1 + 0.2 * np.cos(np.sqrt(2)))))
    ratios = np.array(errors[:-1]) / np.array(errors[1:])
    assert np.all((ratios > 1.8) & (ratios < 2.2)), ratios


def _chain(n=10):
    x = np.c_[np.arange(n, dtype=float), np.zeros(n), np.zeros(n)]
    return x, np.c_[np.arange(n - 1), np.arange(1, n)], np.ones(n)


def _star():
    # a node joined by six collinear springs, three on each side, all along the x axis
    x = np.c_[np.arange(-3, 4, dtype=float), np.zeros(7), np.zeros(7)]
    return x, np.array([[3, 0], [3, 1], [3, 2], [3, 4], [3, 5], [3, 6]]), np.ones(7)


def _cloth(n=8):
    # an n × n sheet with structural and shear (diagonal) springs, masses 1.5 on the border and 1 inside
    index = np.arange(n * n).reshape(n, n)
    x = np.c_[np.argwhere(index >= 0).astype(float), np.zeros(n * n)]
    springs = np.concatenate([np.c_[index[:-1].ravel(), index[1:].ravel()],
                              np.c_[index[:, :-1].ravel(), index[:, 1:].ravel()],
                              np.c_[index[:-1, :-1].ravel(), index[1:, 1:].ravel()],
                              np.c_[index[1:, :-1].ravel(), index[:-1, 1:].ravel()]])
    m = np.ones(n * n)
    m[[0, n - 1, -n, -1]] = 1.5
    return x, springs, m


SYSTEMS = {"chain": _chain, "collinear star": _star, "cloth with shear springs": _cloth}


def _rest_lengths(x, springs):
    return np.linalg.norm(x[springs[:, 0]] - x[springs[:, 1]], axis=1)


@pytest.mark.notes("sec-3.1-mass-spring")
def test_stability_limit_closed_forms():
    # one spring between m₁ = 1 and m₂ = 3: λ = k(1/m₁ + 1/m₂); undamped h_max = 2/√λ
    x, springs = np.array([[0.0, 0, 0], [1.0, 0, 0]]), np.array([[0, 1]])
    assert_allclose(D.stability_limit(x, [1.0, 3.0], springs, 2.0, 1.0), 2 / np.sqrt(2 * (1 + 1 / 3)), rtol=1e-14)
    # damped: λh² + 2γh = 4 with γ = c(1/m₁ + 1/m₂)
    lam, gamma = 2 * (1 + 1 / 3), 0.5 * (1 + 1 / 3)
    h = D.stability_limit(x, [1.0, 3.0], springs, 2.0, 1.0, damping=0.5)
    assert_allclose(lam * h * h + 2 * gamma * h, 4, rtol=1e-14)
    # a path of n unit masses: the largest Laplacian eigenvalue 2 + 2cos(π/n); the collinear star: 7k/m (the
    # per-spring bound √(4k/m) overstated both limits, the star's by 1/0.756)
    x, springs, m = _chain()
    assert_allclose(D.stability_limit(x, m, springs, 1.0, 1.0), 2 / np.sqrt(2 + 2 * np.cos(np.pi / 10)), rtol=1e-13)
    x, springs, m = _star()
    assert_allclose(D.stability_limit(x, m, springs, 3.0, 1.0), 2 / np.sqrt(7 * 3.0), rtol=1e-13)
    # springs at no tension with no stiff direction: none (a single spring at L = L₀ is stiff along itself)
    assert D.stability_limit(x, m, springs, 1.0, 1.0, damping=-1.0) == D.stability_limit(x, m, springs, 1.0, 1.0)


def _step_matrix_radius(x, m, springs, k, rest, c, h):
    """Spectral radius of symplectic Euler's step map linearised at (x, v = 0), with ∂F/∂x and ∂F/∂v by central
    differences of the forces (not the library's Jacobians or its eigenvalue routine)."""
    n = 3 * len(x)
    eps = 1e-6
    zero = np.zeros_like(x)

    def derivative(of_velocity):
        columns = []
        for e in np.eye(n):
            e = eps * e.reshape(x.shape)
            plus = D.spring_forces(x, zero + e, springs, k, rest, c) if of_velocity else \
                D.spring_forces(x + e, zero, springs, k, rest, c)
            minus = D.spring_forces(x, zero - e, springs, k, rest, c) if of_velocity else \
                D.spring_forces(x - e, zero, springs, k, rest, c)
            columns.append((plus - minus).reshape(-1) / (2 * eps))
        return np.stack(columns, axis=1) / np.repeat(m, 3)[:, None]

    A, B = -derivative(False), -derivative(True)
    eye = np.eye(n)
    J = np.block([[eye - h * h * A, h * (eye - h * B)], [-h * A, eye - h * B]])
    return np.abs(np.linalg.eigvals(J)).max()


@pytest.mark.notes("sec-3.1-mass-spring")
@pytest.mark.parametrize("name", SYSTEMS)
@pytest.mark.parametrize("damping", [0.0, 0.2])
def test_the_stability_limit_is_where_the_step_map_leaves_the_unit_disc(name, damping):
    # damping 0.2 on springs of k = 1 is C ∝ K at rest, where the damped limit is exact too. Tolerance 1e-4: the
    # rigid motions give eigenvalue 1 in Jordan blocks, which a perturbation ε (1e-10 from the central
    # differences) moves by √ε
    x, springs, m = SYSTEMS[name]()
    rest = _rest_lengths(x, springs)
    h = D.stability_limit(x, m, springs, 1.0, rest, damping=damping)
    assert _step_matrix_radius(x, m, springs, 1.0, rest, damping, 0.95 * h) <= 1 + 1e-4
    assert _step_matrix_radius(x, m, springs, 1.0, rest, damping, 1.05 * h) > 1.01


@pytest.mark.notes("sec-3.1-mass-spring")
@pytest.mark.parametrize("name", SYSTEMS)
@pytest.mark.parametrize("steps", [2000, pytest.param(10_000, marks=pytest.mark.slow)])
def test_symplectic_euler_is_stable_at_095_of_the_limit_and_refused_at_105(name, steps):
    x, springs, m = SYSTEMS[name]()
    rest = _rest_lengths(x, springs)
    h = D.stability_limit(x, m, springs, 1.0, rest)
    v0 = 1e-3 * np.random.default_rng(0).normal(size=x.shape)
    X, V, energies = D.mass_spring_simulate(x, v0, m, springs, 1.0, rest, 0.95 * h, steps)
    # bounded: symplectic Euler conserves a modified energy that differs from E by O(hω), so near the limit
    # (hω ≈ 1.9) E oscillates by a factor of a few (measured: at most 2.5 E₀ over 10⁴ steps), while a mode past the
    # limit grows by ≥ 1.8× per step
    assert np.all(np.isfinite(X)) and energies.max() < 4 * energies[0]
    with pytest.raises(ValueError, match="stability limit"):
        D.mass_spring_simulate(x, v0, m, springs, 1.0, rest, 1.05 * h, steps)
    with pytest.raises(ValueError, match="stability limit"):
        D.mass_spring_step(x, v0, m, springs, 1.0, rest, 1.05 * h, method="explicit")


@pytest.mark.notes("sec-3.1-mass-spring")
def test_a_run_is_refused_at_the_step_where_its_state_passes_the_limit():
    # an expanding cloth: stretched springs stiffen sideways (k(1 − L₀/L)), so the limit falls below h = 0.99 h_max
    # after a few steps. A run refuses exactly at the first state whose own limit is below h, as single steps do
    x, springs, m = _cloth()
    rest = _rest_lengths(x, springs)
    h = 0.99 * D.stability_limit(x, m, springs, 1.0, rest)
    state, first = (x, 0.03 * (x - x.mean(0))), None
    for n in range(50):
        if D.stability_limit(state[0], m, springs, 1.0, rest) < h:
            first = n
            break
        state = D.mass_spring_step(*state, m, springs, 1.0, rest, h)
    assert first is not None and first > 1
    X, _, _ = D.mass_spring_simulate(x, 0.03 * (x - x.mean(0)), m, springs, 1.0, rest, h, first)
    assert_allclose(X[-1], state[0], rtol=0, atol=1e-14)
    with pytest.raises(ValueError, match="stability limit"):
        D.mass_spring_simulate(x, 0.03 * (x - x.mean(0)), m, springs, 1.0, rest, h, first + 1)


@pytest.mark.notes("sec-3.1-mass-spring")
def test_bad_springs():
    x, vel = np.array([[0.0, 0, 0], [1.0, 0, 0]]), np.zeros((2, 3))
    with pytest.raises(ValueError, match="positive masses"):
        D.mass_spring_step(x, vel, np.array([1.0, 0.0]), TWO["springs"], 1.0, 1.0, 1e-3)
    with pytest.raises(ValueError, match="stability"):
        D.mass_spring_step(x, vel, dt=10.0, **TWO)
    with pytest.raises(ValueError, match="positive spring"):
        D.spring_forces(x, vel, TWO["springs"], -1.0, 1.0)
    with pytest.raises(ValueError, match="coincide"):
        D.spring_forces(np.zeros((2, 3)), vel, TWO["springs"], 1.0, 1.0)
    with pytest.raises(ValueError, match="distinct"):
        D.spring_forces(x, vel, np.array([[0, 0]]), 1.0, 1.0)


def _convex(rng, k=7):
    angles = np.sort(rng.uniform(0, 2 * np.pi, k))
    return np.stack([np.cos(angles), np.sin(angles)], -1) * rng.uniform(1, 2)


@pytest.mark.notes("sec-3.1-cage-deformation")
@given(st.integers(0, 10_000))
def test_mean_value_coordinates_properties(seed):
    rng = np.random.default_rng(seed)
    cage = _convex(rng)
    x = rng.dirichlet(np.ones(len(cage)), 10) @ cage  # convex combinations of the vertices: inside
    W = D.mean_value_coordinates(cage, x)
    assert_allclose(W.sum(axis=1), 1, atol=1e-12)  # partition of unity
    assert_allclose(W @ cage, x, atol=1e-12)  # linear precision
    assert np.all(W > 0)  # positive inside a convex cage
    assert_allclose(D.mean_value_coordinates(cage, cage), np.eye(len(cage)), atol=1e-12)  # interpolates vertices
    # an affine motion of the cage moves the points by the same affine map
    A, b = rng.normal(size=(2, 2)), rng.normal(size=2)
    assert_allclose(D.cage_deform(W, cage @ A.T + b), x @ A.T + b, atol=1e-10)


@pytest.mark.notes("sec-3.1-cage-deformation")
@settings(max_examples=30)
@given(st.integers(0, 10_000), st.integers(-300, 300))
def test_mean_value_coordinates_do_not_depend_on_the_cages_scale_or_place(seed, exponent):
    rng = np.random.default_rng(seed)
    cage = _convex(rng)
    x = np.concatenate([rng.dirichlet(np.ones(len(cage)), 5) @ cage, cage[:2], [0.5 * (cage[0] + cage[1])]])
    s, shift = 10.0**exponent, rng.normal(size=2)
    assert_allclose(D.mean_value_coordinates((cage + shift) * s, (x + shift) * s), D.mean_value_coordinates(cage, x),
                    atol=1e-11)


@pytest.mark.notes("sec-3.1-cage-deformation")
def test_polygon_cages_that_have_no_coordinates_are_refused_by_name():
    square = np.array([[0.0, 0], [1, 0], [1, 1], [0, 1]])
    for cage, message in ((np.r_[square, square[:1]], "vertices 0 and 4 coincide .*without repeating"),
                          (np.r_[square[:2], square[1:]], "vertices 1 and 2 coincide"),
                          ([[0.0, 0], [1, 0], [2, 0]], "zero area"),
                          ([[0.0, 0], [1, 1], [1, 0], [0, 1]], "edges 0–1 and 2–3 cross"),
                          ([[0.0, 0], [2, 0], [2, 2], [1, 0], [0, 2]], "edges 0–1 and 2–3 cross or touch"),
                          ([[0.0, 0], [1, 0], [np.nan, 1]], "finite"),
                          (np.ones((3, 2)), "all its vertices coincide")):
        with pytest.raises(ValueError, match=message):
            D.mean_value_coordinates(cage, [[0.5, 0.5]])
    # each defect scaled to 1e-200 or 1e200 is the same defect (relative thresholds)
    for s in (1e-200, 1e200):
        with pytest.raises(ValueError, match="vertices 0 and 4 coincide"):
            D.check_polygon(np.r_[square, square[:1]] * s)
        assert_allclose(D.check_polygon(square * s), square * s)


@pytest.mark.notes("sec-3.1-cage-deformation")
def test_mean_value_coordinates_are_continuous_onto_the_cage():
    cage = np.array([[0.0, 0], [2, 0], [2, 1], [1, 2], [0, 1]])
    on_edge = D.mean_value_coordinates(cage, [1.5, 0.0])
    assert_allclose(on_edge, [0.25, 0.75, 0, 0, 0], atol=1e-15)  # linear along the edge
    near = D.mean_value_coordinates(cage, [1.5, 1e-7])
    assert_allclose(near, on_edge, atol=1e-5)
    with pytest.raises(ValueError, match="polygon"):
        D.mean_value_coordinates(cage[:2], [0.5, 0.5])
    with pytest.raises(ValueError, match="one weight per cage vertex"):
        D.cage_deform(on_edge, cage[:3])


def _convex_cage(rng, n=12):
    """The convex hull of random points on an ellipsoid: a closed, consistently oriented triangle cage."""
    from scipy.spatial import ConvexHull

    P = rng.normal(size=(n, 3))
    P = P / np.linalg.norm(P, axis=1, keepdims=True) * rng.uniform(0.5, 2.0, 3)
    hull = ConvexHull(P)
    F = hull.simplices.copy()
    centre = P.mean(axis=0)
    flip = np.einsum("ij,ij->i", np.cross(P[F[:, 1]] - P[F[:, 0]], P[F[:, 2]] - P[F[:, 0]]), P[F[:, 0]] - centre) < 0
    F[flip] = F[flip][:, ::-1]  # outward
    used = np.unique(F)
    remap = np.full(n, -1)
    remap[used] = np.arange(len(used))
    return P[used], remap[F]


@pytest.mark.notes("sec-3.1-cage-deformation-3d")
def test_3d_coordinates_closed_forms():
    from fgraphics.mesh import generate
    from fgraphics.registry.cases.deformation import octahedron

    V, F = octahedron()
    assert_allclose(D.mean_value_coordinates_3d(V, F, np.zeros(3)), np.full(6, 1 / 6), atol=1e-15)  # symmetry
    V, F = generate.cube(1.0)
    # at a vertex: its own coordinate; on a face: that face's barycentric coordinates; on an edge: linear
    W = D.mean_value_coordinates_3d(V, F, [V[3], [0.2, 0.3, 1.0], [1.0, 1.0, 0.3]])
    assert_allclose(W[0], np.eye(8)[3], atol=1e-15)
    assert_allclose(W[1] @ V, [0.2, 0.3, 1.0], atol=1e-14)
    assert np.count_nonzero(W[1]) == 3
    assert_allclose(W[2][[6, 7]], [0.35, 0.65], atol=1e-14)
    assert np.abs(np.delete(W[2], [6, 7])).max() < 1e-15  # sin θ at θ = π: rounding
    # continuity onto the cage: a hair inside and outside the top face
    for dz in (-1e-7, 1e-7):
        assert_allclose(D.mean_value_coordinates_3d(V, F, [0.2, 0.3, 1.0 + dz]), W[1], atol=1e-5)
    # reversing every face's orientation leaves the coordinates alone
    x = np.array([[0.1, -0.3, 0.4], [2.0, 0.5, -1.0]])
    assert_allclose(D.mean_value_coordinates_3d(V, F[:, ::-1], x), D.mean_value_coordinates_3d(V, F, x),
                    atol=1e-14)


@pytest.mark.notes("sec-3.1-cage-deformation-3d")
@settings(max_examples=30, deadline=None)
@given(st.integers(0, 10_000))
def test_3d_coordinates_properties(seed):
    rng = np.random.default_rng(seed)
    V, F = _convex_cage(rng)
    inside = rng.dirichlet(np.ones(len(V)), 8) @ V
    outside = V.mean(axis=0) + 3 * np.ptp(V, axis=0).max() * rng.normal(size=(4, 3))
    X = np.concatenate([inside, outside])
    W = D.mean_value_coordinates_3d(V, F, X)
    assert_allclose(W.sum(axis=1), 1, atol=1e-12)  # partition of unity
    assert_allclose(W @ V, X, atol=1e-9 * np.ptp(V))  # linear precision, inside and outside
    assert np.all(W[:8] > 0)  # positive inside a convex cage (Floater, Kós and Reimers 2005)
    assert_allclose(D.mean_value_coordinates_3d(V, F, V), np.eye(len(V)), atol=1e-12)  # interpolates vertices
    A, b = rng.normal(size=(3, 3)), rng.normal(size=3)
    assert_allclose(D.cage_deform(W, V @ A.T + b), X @ A.T + b, atol=1e-8 * (1 + np.abs(X @ A.T + b).max()))


@pytest.mark.notes("sec-3.1-cage-deformation-3d")
def test_3d_cages_must_be_closed_oriented_and_embedded():
    from fgraphics.mesh import generate

    V, F = generate.cube(1.0)
    with pytest.raises(ValueError, match="open"):
        D.mean_value_coordinates_3d(V, F[1:], np.zeros(3))
    bad = F.copy()
    bad[0] = bad[0, ::-1]
    with pytest.raises(ValueError, match="consistently oriented"):
        D.mean_value_coordinates_3d(V, bad, np.zeros(3))
    V2 = np.concatenate([V, V * 0.5 + [0.5, 0, 0]])  # two cubes that cut through each other
    with pytest.raises(ValueError, match="intersects itself"):
        D.mean_value_coordinates_3d(V2, np.concatenate([F, F + 8]), np.zeros(3))
    with pytest.raises(ValueError, match="points"):
        D.mean_value_coordinates_3d(V, F, [[0.0, np.nan, 0.0]])


@pytest.mark.notes("sec-3.1-cage-deformation-3d")
def test_3d_fast_path_agrees_on_and_off_the_cage(fast_backend):
    from fgraphics.fast import deformation as fast
    from fgraphics.mesh import generate

    V, F = generate.uv_sphere(1.0, 9, 16)
    rng = np.random.default_rng(4)
    X = np.concatenate([rng.uniform(-0.7, 0.7, (200, 3)),  # inside
                        [V[5], V[F[3]].mean(axis=0), V[F[7, :2]].mean(axis=0)]])  # a vertex, a face, an edge
    W = fast.mean_value_coordinates_3d(V, F, X)
    assert_allclose(W, D.mean_value_coordinates_3d(V, F, X), atol=1e-12)  # float64, another summation order
    assert_allclose(W @ V, X, atol=1e-12)
    with pytest.raises(ValueError, match="open"):
        fast.mean_value_coordinates_3d(V, F[1:], X)


@pytest.mark.notes("sec-3.1-cage-deformation")
@settings(max_examples=10, deadline=None)
@given(st.integers(0, 100), st.integers(-300, 300))
def test_mean_value_coordinates_3d_do_not_depend_on_the_cages_scale_or_place(seed, e):
    rng = np.random.default_rng(seed)
    V, F = _convex_cage(rng)
    x = rng.dirichlet(np.ones(len(V)), 4) @ V
    s, shift = 10.0**e, rng.normal(size=3)
    assert_allclose(D.mean_value_coordinates_3d((V + shift) * s, F, (x + shift) * s),
                    D.mean_value_coordinates_3d(V, F, x), atol=1e-11)


@pytest.mark.notes("sec-3.1-free-form-deformation", "sec-3.1-mass-spring")
@given(st.integers(-300, 300), st.integers(0, 100))
def test_ffd_and_spring_forces_scale_with_the_scene(e, seed):
    # the box test and the spring lengths at size 1: a box or a spring network × s is the same deformation × s
    # (det(S, T, U) and √(d·d) under- or overflowed past 1e∓100, calling a box flat or a spring's ends coincident)
    rng = np.random.default_rng(seed)
    s = 10.0**e
    X = rng.uniform(0, 1, (5, 3)) * [2, 1, 3]
    lattice = D.ffd_lattice(**BOX, degrees=(2, 2, 2)) + 0.1 * rng.normal(size=(3, 3, 3, 3))
    scaled_box = {k: val * s for k, val in BOX.items()}
    assert_allclose(D.ffd_deform(X * s, lattice * s, **scaled_box) / s, D.ffd_deform(X, lattice, **BOX), atol=1e-13)
    x, springs = rng.normal(size=(4, 3)), np.array([[0, 1], [1, 2], [2, 3], [3, 0]])
    rest = rng.uniform(0.5, 1.5, 4)
    assert_allclose(D.spring_forces(x * s, 0 * x, springs, 1.0, rest * s) / s,
                    D.spring_forces(x, 0 * x, springs, 1.0, rest), atol=1e-12)
