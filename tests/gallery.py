"""A gallery of student implementations, written from the notes without fgraphics code (the renderers excepted:
they wrap the reference's tracer, changing what a student's own would change): for each chapter, right ones and
wrong ones of the kinds students (and the notes' own misprints) produce. ``tests/test_gallery.py``
checks each through the conformance runner exactly as ``fgraphics conformance --subject`` calls it.

Each entry: ``(item id, function, right?)``. Scalar (one-point) functions are allowed: the runner calls them
element by element on a batch.
"""

import math

import numpy as np

from fgraphics.rendering import integrators

# ------------------------------------------------------------------------------------ chapter 1: curves, surfaces


def curvature_right(gamma_prime, gamma_second):
    """κ = ‖γ′ × γ″‖ / ‖γ′‖³, one point at a time (γ′, γ″ of 2 or 3 components); undefined at zero speed."""
    d1 = np.append(np.asarray(gamma_prime, float), [0.0] * (3 - len(gamma_prime)))
    d2 = np.append(np.asarray(gamma_second, float), [0.0] * (3 - len(gamma_second)))
    speed = math.sqrt(d1 @ d1)
    if speed == 0:
        raise ValueError("zero speed")
    return math.sqrt(np.sum(np.cross(d1, d2) ** 2)) / speed**3


def curvature_no_cross_product(gamma_prime, gamma_second):
    """‖γ″‖ / ‖γ′‖²: right only where γ″ ⊥ γ′ (constant speed)."""
    d1, d2 = np.asarray(gamma_prime, float), np.asarray(gamma_second, float)
    return np.linalg.norm(d2, axis=-1) / np.linalg.norm(d1, axis=-1) ** 2


def curvature_speed_squared(gamma_prime, gamma_second):
    """‖γ′ × γ″‖ / ‖γ′‖²: one power of the speed short (3-D only)."""
    d1, d2 = np.asarray(gamma_prime, float), np.asarray(gamma_second, float)
    return np.linalg.norm(np.cross(d1, d2), axis=-1) / np.linalg.norm(d1, axis=-1) ** 2


def torsion_right(gamma_prime, gamma_second, gamma_third):
    """τ = (γ′ × γ″) · γ‴ / ‖γ′ × γ″‖²; NaN where the curvature vanishes."""
    c = np.cross(gamma_prime, gamma_second)
    with np.errstate(invalid="ignore", divide="ignore"):
        return np.sum(c * np.asarray(gamma_third), axis=-1) / np.sum(c * c, axis=-1)


def torsion_wrong_order(gamma_prime, gamma_second, gamma_third):
    """(γ″ × γ′) · γ‴ / ‖γ′ × γ″‖²: the cross product taken the other way round (the sign of τ flips)."""
    c = np.cross(gamma_second, gamma_prime)
    with np.errstate(invalid="ignore", divide="ignore"):
        return np.sum(c * np.asarray(gamma_third), axis=-1) / np.sum(c * c, axis=-1)


def torsion_norm_not_squared(gamma_prime, gamma_second, gamma_third):
    """(γ′ × γ″) · γ‴ / ‖γ′ × γ″‖: the denominator not squared."""
    c = np.cross(gamma_prime, gamma_second)
    with np.errstate(invalid="ignore", divide="ignore"):
        return np.sum(c * np.asarray(gamma_third), axis=-1) / np.linalg.norm(c, axis=-1)


def gaussian_curvature_right(psi_u, psi_v, psi_uu, psi_uv, psi_vv):
    """K = (eg − f²) / (EG − F²) with e, f, g along N̂ = ψ_u × ψ_v / ‖ψ_u × ψ_v‖."""
    n = np.cross(psi_u, psi_v)
    n = n / np.linalg.norm(n, axis=-1, keepdims=True)
    E, F, G = (np.sum(a * b, axis=-1) for a, b in ((psi_u, psi_u), (psi_u, psi_v), (psi_v, psi_v)))
    e, f, g = (np.sum(np.asarray(a) * n, axis=-1) for a in (psi_uu, psi_uv, psi_vv))
    return (e * g - f * f) / (E * G - F * F)


def gaussian_curvature_no_metric(psi_u, psi_v, psi_uu, psi_uv, psi_vv):
    """eg − f²: the division by det I forgotten (right only for an orthonormal chart)."""
    n = np.cross(psi_u, psi_v)
    n = n / np.linalg.norm(n, axis=-1, keepdims=True)
    e, f, g = (np.sum(np.asarray(a) * n, axis=-1) for a in (psi_uu, psi_uv, psi_vv))
    return e * g - f * f


def gaussian_curvature_plus_f(psi_u, psi_v, psi_uu, psi_uv, psi_vv):
    """(eg + f²) / (EG − F²): the sign inside det II slipped."""
    n = np.cross(psi_u, psi_v)
    n = n / np.linalg.norm(n, axis=-1, keepdims=True)
    E, F, G = (np.sum(a * b, axis=-1) for a, b in ((psi_u, psi_u), (psi_u, psi_v), (psi_v, psi_v)))
    e, f, g = (np.sum(np.asarray(a) * n, axis=-1) for a in (psi_uu, psi_uv, psi_vv))
    return (e * g + f * f) / (E * G - F * F)


def euler_formula_right(kappa1, kappa2, theta):
    """κ_n(θ) = κ1 cos²θ + κ2 sin²θ, θ from the first principal direction."""
    if not np.all(np.isfinite([kappa1, kappa2, theta])):
        raise ValueError("κ1, κ2 and θ must be finite")
    return kappa1 * np.cos(theta) ** 2 + kappa2 * np.sin(theta) ** 2


def euler_formula_swapped(kappa1, kappa2, theta):
    """κ1 sin²θ + κ2 cos²θ: θ measured from the second principal direction."""
    return kappa1 * np.sin(theta) ** 2 + kappa2 * np.cos(theta) ** 2


def euler_formula_unsquared(kappa1, kappa2, theta):
    """κ1 cos θ + κ2 sin θ: the squares forgotten."""
    return kappa1 * np.cos(theta) + kappa2 * np.sin(theta)


def euler_formula_double_angle(kappa1, kappa2, theta):
    """H + ((κ1 − κ2)/2) cos θ: the double-angle form with θ where 2θ belongs."""
    return (kappa1 + kappa2) / 2 + (kappa1 - kappa2) / 2 * np.cos(theta)


# ------------------------------------------------------------------------- chapter 2: registration (Def 2.2.1)


def registration_error_right(R, t, p, q, w=None):
    """E = Σ wᵢ ‖R pᵢ + t − qᵢ‖² (wᵢ = 1 when not given), summed point by point."""
    w = np.ones(len(p)) if w is None else np.asarray(w, float)
    return float(sum(wi * np.sum((np.asarray(R) @ pi + t - qi) ** 2) for wi, pi, qi in zip(w, p, q)))


def registration_error_mean(R, t, p, q, w=None):
    """The mean instead of the sum: 1/n Σ wᵢ ‖T pᵢ − qᵢ‖²."""
    return registration_error_right(R, t, p, q, w) / len(p)


def registration_error_not_squared(R, t, p, q, w=None):
    """Σ wᵢ ‖T pᵢ − qᵢ‖: distances, not squared distances."""
    w = np.ones(len(p)) if w is None else np.asarray(w, float)
    r = np.asarray(p) @ np.asarray(R).T + t - q
    return float(np.sum(w * np.linalg.norm(r, axis=1)))


def registration_error_transposed(R, t, p, q, w=None):
    """Rᵀ pᵢ + t: the rotation applied the wrong way (row vectors times R)."""
    return registration_error_right(np.asarray(R).T, t, p, q, w)


def brioschi_right(E, F, G, E_u, E_v, F_u, F_v, G_u, G_v, E_vv, F_uv, G_uu):
    """Brioschi's formula written out with numpy determinants, from the notes' §1.4.3."""
    A = np.array([[-E_vv / 2 + F_uv - G_uu / 2, E_u / 2, F_u - E_v / 2], [F_v - G_u / 2, E, F], [G_v / 2, F, G]])
    B = np.array([[0.0, E_v / 2, G_u / 2], [E_v / 2, E, F], [G_u / 2, F, G]])
    return (np.linalg.det(A) - np.linalg.det(B)) / (E * G - F * F) ** 2


def brioschi_determinants_added(E, F, G, E_u, E_v, F_u, F_v, G_u, G_v, E_vv, F_uv, G_uu):
    """det A + det B: the second determinant's sign lost."""
    A = np.array([[-E_vv / 2 + F_uv - G_uu / 2, E_u / 2, F_u - E_v / 2], [F_v - G_u / 2, E, F], [G_v / 2, F, G]])
    B = np.array([[0.0, E_v / 2, G_u / 2], [E_v / 2, E, F], [G_u / 2, F, G]])
    return (np.linalg.det(A) + np.linalg.det(B)) / (E * G - F * F) ** 2


def brioschi_not_squared(E, F, G, E_u, E_v, F_u, F_v, G_u, G_v, E_vv, F_uv, G_uu):
    """Divided by EG − F² once: right only where the metric's determinant is 1."""
    return brioschi_right(E, F, G, E_u, E_v, F_u, F_v, G_u, G_v, E_vv, F_uv, G_uu) * (E * G - F * F)


def horn_by_svd_right(p, q, w=None):
    """Kabsch: centre both sets (weighted), SVD of the cross-covariance, the determinant fixed; returns (R, t)
    with q ≈ R p + t. It answers on 2 points too (the reference refuses there): counted apart."""
    p, q = np.asarray(p, float), np.asarray(q, float)
    w = np.ones(len(p)) if w is None else np.asarray(w, float)
    pc, qc = (w @ p) / w.sum(), (w @ q) / w.sum()
    H = ((p - pc) * w[:, None]).T @ (q - qc)
    U, _, Vt = np.linalg.svd(H)
    D = np.diag([1.0, 1.0, np.sign(np.linalg.det(Vt.T @ U.T))])
    R = Vt.T @ D @ U.T
    return R, qc - R @ pc


def horn_without_centring(p, q, w=None):
    """The SVD of Σ pᵢ qᵢᵀ without subtracting the centroids: right only when both sets are centred already."""
    p, q = np.asarray(p, float), np.asarray(q, float)
    U, _, Vt = np.linalg.svd(p.T @ q)
    R = Vt.T @ np.diag([1.0, 1.0, np.sign(np.linalg.det(Vt.T @ U.T))]) @ U.T
    return R, q.mean(0) - R @ p.mean(0)


def horn_no_reflection_fix(p, q, w=None):
    """Kabsch without the determinant fix: a reflection where the best orthogonal map is improper, and R
    transposed (the SVD factors swapped)."""
    p, q = np.asarray(p, float), np.asarray(q, float)
    pc, qc = p.mean(0), q.mean(0)
    U, _, Vt = np.linalg.svd((p - pc).T @ (q - qc))
    R = U @ Vt
    return R, qc - R @ pc


def cotangent_laplacian_right(V, F):
    """The stiffness matrix C: C_ij = ½(cot αᵢⱼ + cot βᵢⱼ) for each edge, C_ii = −Σⱼ C_ij, as scipy.sparse."""
    import scipy.sparse

    V, F = np.asarray(V, float), np.asarray(F)
    rows, cols, vals = [], [], []
    for k in range(3):
        i, j, o = F[:, (k + 1) % 3], F[:, (k + 2) % 3], F[:, k]  # the edge (i, j) opposite corner o
        a, b = V[i] - V[o], V[j] - V[o]
        cot = np.sum(a * b, 1) / np.linalg.norm(np.cross(a, b), axis=1)
        rows += [i, j, i, j]
        cols += [j, i, i, j]
        vals += [cot / 2, cot / 2, -cot / 2, -cot / 2]
    n = len(V)
    return scipy.sparse.coo_matrix((np.concatenate(vals), (np.concatenate(rows), np.concatenate(cols))),
                                   shape=(n, n)).tocsr()


def cotangent_laplacian_without_half(V, F):
    """cot α + cot β without the ½."""
    return 2 * cotangent_laplacian_right(V, F)


def cotangent_laplacian_no_diagonal(V, F):
    """The off-diagonal weights only (rows do not sum to 0)."""
    C = cotangent_laplacian_right(V, F).tolil()
    C.setdiag(0)
    return C.tocsr()


def cotangent_laplacian_tangent(V, F):
    """tan instead of cot of the opposite angles."""
    import scipy.sparse

    V, F = np.asarray(V, float), np.asarray(F)
    n = len(V)
    C = scipy.sparse.csr_matrix((n, n))
    for k in range(3):
        i, j, o = F[:, (k + 1) % 3], F[:, (k + 2) % 3], F[:, k]
        a, b = V[i] - V[o], V[j] - V[o]
        tan = np.linalg.norm(np.cross(a, b), axis=1) / np.sum(a * b, 1)
        C = C + scipy.sparse.coo_matrix((np.r_[tan, tan, -tan, -tan] / 2, (np.r_[i, j, i, j], np.r_[j, i, i, j])),
                                        shape=(n, n))
    return C.tocsr()


# ------------------------------------------------- chapter 2: implicit surfaces (§2.1.1) and triangle meshes (§2.1.3)


def implicit_mean_curvature_right(gradient, hessian):
    """H = (∇f H_f ∇fᵀ − ‖∇f‖² tr H_f) / (2‖∇f‖³), one point at a time (N̂ = ∇f/‖∇f‖)."""
    g, Hf = np.asarray(gradient, float), np.asarray(hessian, float)
    n = math.sqrt(g @ g)
    if n == 0:
        raise ValueError("∇f = 0: no tangent plane")
    return (g @ Hf @ g - n * n * np.trace(Hf)) / (2 * n**3)


def implicit_mean_curvature_trace_only(gradient, hessian):
    """−tr H_f / (2‖∇f‖): the Laplacian of f alone, the curvature of f along ∇f itself not taken off."""
    g, Hf = np.asarray(gradient, float), np.asarray(hessian, float)
    return -np.trace(Hf) / (2 * math.sqrt(g @ g))


def implicit_mean_curvature_plus(gradient, hessian):
    """(∇f H_f ∇fᵀ + ‖∇f‖² tr H_f) / (2‖∇f‖³): a sign slipped inside the divergence."""
    g, Hf = np.asarray(gradient, float), np.asarray(hessian, float)
    n = math.sqrt(g @ g)
    return (g @ Hf @ g + n * n * np.trace(Hf)) / (2 * n**3)


def _edge_counts(F):
    counts = {}
    for face in np.asarray(F).tolist():
        for a, b in ((face[0], face[1]), (face[1], face[2]), (face[2], face[0])):
            counts[(min(a, b), max(a, b))] = counts.get((min(a, b), max(a, b)), 0) + 1
    return counts


def non_manifold_edges_right(F):
    """The edges in more than two faces, counted in a dictionary; a face with a repeated vertex refused."""
    if any(len(set(face)) < 3 for face in np.asarray(F).tolist()):
        raise ValueError("a face repeats a vertex")
    return np.array([e for e, k in _edge_counts(F).items() if k > 2], dtype=np.int64).reshape(-1, 2)


def non_manifold_edges_two_or_more(F):
    """Edges in two or more faces: every interior edge of a closed mesh reported."""
    return np.array([e for e, k in _edge_counts(F).items() if k >= 2], dtype=np.int64).reshape(-1, 2)


def non_manifold_edges_directed(F):
    """Directed edges (a, b) counted apart from (b, a): an edge in three faces is seen at most twice one way."""
    counts = {}
    for face in np.asarray(F).tolist():
        for e in ((face[0], face[1]), (face[1], face[2]), (face[2], face[0])):
            counts[e] = counts.get(e, 0) + 1
    return np.array([e for e, k in counts.items() if k > 2], dtype=np.int64).reshape(-1, 2)


def non_manifold_edges_boundary(F):
    """Edges in one face (the boundary) taken for the non-manifold ones."""
    return np.array([e for e, k in _edge_counts(F).items() if k == 1], dtype=np.int64).reshape(-1, 2)


# ----------------------------------------------------------------------------- chapter 3: quaternions (§3.3)


def multiply_right(p, q):
    """(p₀q₀ − p⃗·q⃗, p₀q⃗ + q₀p⃗ + p⃗ × q⃗) for one pair of scalar-first quaternions."""
    p, q = np.asarray(p, float), np.asarray(q, float)
    return np.r_[p[0] * q[0] - p[1:] @ q[1:], p[0] * q[1:] + q[0] * p[1:] + np.cross(p[1:], q[1:])]


def multiply_cross_reversed(p, q):
    """q⃗ × p⃗ in the vector part: the product qp, not pq."""
    p, q = np.asarray(p, float), np.asarray(q, float)
    return np.r_[p[0] * q[0] - p[1:] @ q[1:], p[0] * q[1:] + q[0] * p[1:] + np.cross(q[1:], p[1:])]


def multiply_plus_dot(p, q):
    """p₀q₀ + p⃗·q⃗ in the scalar part (i² = +1)."""
    p, q = np.asarray(p, float), np.asarray(q, float)
    return np.r_[p[0] * q[0] + p[1:] @ q[1:], p[0] * q[1:] + q[0] * p[1:] + np.cross(p[1:], q[1:])]


def multiply_scalar_last(p, q):
    """The right product on quaternions read scalar-last (x, y, z, w) — another library's convention."""
    p, q = np.roll(np.asarray(p, float), -1), np.roll(np.asarray(q, float), -1)
    out = np.r_[p[3] * q[:3] + q[3] * p[:3] + np.cross(p[:3], q[:3]), p[3] * q[3] - p[:3] @ q[:3]]
    return out


def rotate_right(q, vector):
    """L_q(v) = q v q* for a unit q, by quaternion products."""
    v = np.r_[0.0, np.asarray(vector, float)]
    q = np.asarray(q, float)
    return multiply_right(multiply_right(q, v), q * [1, -1, -1, -1])[1:]


def rotate_inverse(q, vector):
    """q* v q: the inverse rotation."""
    v = np.r_[0.0, np.asarray(vector, float)]
    q = np.asarray(q, float)
    return multiply_right(multiply_right(q * [1, -1, -1, -1], v), q)[1:]


def rotate_half_angle_twice(q, vector):
    """Rodrigues' formula with the quaternion's half angle taken as the rotation angle."""
    q = np.asarray(q, float)
    half = 2 * math.atan2(np.linalg.norm(q[1:]), q[0]) / 2
    axis = q[1:] / np.linalg.norm(q[1:]) if np.linalg.norm(q[1:]) > 0 else np.array([1.0, 0, 0])
    v = np.asarray(vector, float)
    return v * math.cos(half) + np.cross(axis, v) * math.sin(half) + axis * (axis @ v) * (1 - math.cos(half))


# ---------------------------------------------------------------------------- chapter 3: the animation loop (Def 3.0.1)


def animate_right(state, model, times):
    """for t in times: render(S, q(t)) — here the model's vertices p = f(q(t)), stacked."""
    if len(times) == 0:
        raise ValueError("no frames")
    return np.stack([np.asarray(model(state(t)), float) for t in times])


def animate_first_state(state, model, times):
    """q evaluated once, before the loop: every frame is the first one."""
    q = state(times[0])
    return np.stack([np.asarray(model(q), float) for _ in times])


def animate_frame_numbers(state, model, times):
    """The notes' loop variable t = 0, 1, 2, … taken for the time: q(frame number), not q(t)."""
    return np.stack([np.asarray(model(state(min(float(k), float(times[-1])))), float) for k in range(len(times))])


# ------------------------------------------------------------------------------ chapter 4: radiometry (§4.1)

PLANCK, LIGHT = 6.62607015e-34, 299_792_458.0  # exact SI values (2019)


def photon_energy_right(wavelength):
    """q = h c / λ."""
    lam = np.asarray(wavelength, float)
    if np.any(lam <= 0):
        raise ValueError("wavelength must be positive")
    return PLANCK * LIGHT / lam


def photon_energy_times_lambda(wavelength):
    """h c λ: the wavelength in the numerator."""
    return PLANCK * LIGHT * np.asarray(wavelength, float)


def photon_energy_rounded_h(wavelength):
    """h rounded to 6.6e-34 J s: 0.4% off — invisible to an absolute 1e-15 check of a 1e-19 quantity."""
    return 6.6e-34 * LIGHT / np.asarray(wavelength, float)


def photon_energy_frequency(wavelength):
    """h / λ: the speed of light forgotten (f taken as 1/λ)."""
    return PLANCK / np.asarray(wavelength, float)


def diffuse_right(rho, wi, wr):
    """f_r = ρ/π for every pair of directions above the surface (both z > 0), 0 otherwise."""
    wi, wr = np.asarray(wi, float), np.asarray(wr, float)
    above = (wi[..., 2] > 0) & (wr[..., 2] > 0)
    return np.where(above, np.asarray(rho, float) / math.pi, 0.0)


def diffuse_no_pi(rho, wi, wr):
    """f_r = ρ: the 1/π normalisation forgotten."""
    wi, wr = np.asarray(wi, float), np.asarray(wr, float)
    return np.where((wi[..., 2] > 0) & (wr[..., 2] > 0), np.asarray(rho, float), 0.0)


def diffuse_two_pi(rho, wi, wr):
    """f_r = ρ/(2π): normalised over the hemisphere's solid angle instead of its projected solid angle."""
    wi, wr = np.asarray(wi, float), np.asarray(wr, float)
    return np.where((wi[..., 2] > 0) & (wr[..., 2] > 0), np.asarray(rho, float) / (2 * math.pi), 0.0)


def diffuse_cosine_weighted(rho, wi, wr):
    """f_r = ρ cos θᵢ / π: the cosine of the reflection integral folded into the BRDF."""
    wi, wr = np.asarray(wi, float), np.asarray(wr, float)
    return np.where((wi[..., 2] > 0) & (wr[..., 2] > 0), np.asarray(rho, float) * wi[..., 2] / math.pi, 0.0)


# ------------------------------------------------------------------ chapter 4: Monte Carlo estimators (§4.2.1)


def _hemisphere_uniform(rng, n):
    """Directions uniform on the upper hemisphere: z = u₁, φ = 2π u₂ (pdf 1/2π)."""
    u = rng.random((n, 2))
    z, phi = u[:, 0], 2 * np.pi * u[:, 1]
    r = np.sqrt(np.maximum(0.0, 1 - z * z))
    return np.stack([r * np.cos(phi), r * np.sin(phi), z], -1)


def uniform_estimator_right(brdf, radiance, n, rng):
    """L̂ = (2π/N) Σ f L cos θ over uniform hemisphere directions; (value, variance of the mean)."""
    if n < 2:
        raise ValueError("need at least 2 samples")
    wi = _hemisphere_uniform(rng, n)
    g = 2 * np.pi * brdf(wi) * radiance(wi) * wi[:, 2]
    return float(g.mean()), float(g.var(ddof=1) / n)


def uniform_estimator_notes_normalisation(brdf, radiance, n, rng):
    """The notes' printed 1/(2πN) instead of 2π/N (erratum E4.2-2)."""
    value, variance = uniform_estimator_right(brdf, radiance, n, rng)
    return value / (4 * np.pi**2), variance / (16 * np.pi**4)


def uniform_estimator_no_cosine(brdf, radiance, n, rng):
    """The cos θ of the reflection integral dropped."""
    wi = _hemisphere_uniform(rng, n)
    g = 2 * np.pi * brdf(wi) * radiance(wi)
    return float(g.mean()), float(g.var(ddof=1) / n)


def uniform_estimator_overconfident(brdf, radiance, n, rng):
    """Right mean, but the variance of one sample reported as the variance of the mean ÷ N again."""
    value, variance = uniform_estimator_right(brdf, radiance, n, rng)
    return value, variance / n


def uniform_estimator_slightly_biased(brdf, radiance, n, rng):
    """Directions from z = u₁² (denser near the horizon) weighted as if uniform: a bias of a few per cent."""
    u = rng.random((n, 2))
    z, phi = u[:, 0] ** 1.05, 2 * np.pi * u[:, 1]
    r = np.sqrt(np.maximum(0.0, 1 - z * z))
    wi = np.stack([r * np.cos(phi), r * np.sin(phi), z], -1)
    g = 2 * np.pi * brdf(wi) * radiance(wi) * wi[:, 2]
    return float(g.mean()), float(g.var(ddof=1) / n)


def cosine_estimator_right(brdf, radiance, n, rng):
    """Malley's method: a uniform point on the disk lifted to the hemisphere (pdf cos θ/π); L̂ = (π/N) Σ f L."""
    if n < 2:
        raise ValueError("need at least 2 samples")
    u = rng.random((n, 2))
    r, phi = np.sqrt(u[:, 0]), 2 * np.pi * u[:, 1]
    wi = np.stack([r * np.cos(phi), r * np.sin(phi), np.sqrt(np.maximum(0.0, 1 - r * r))], -1)
    g = np.pi * brdf(wi) * radiance(wi)
    return float(g.mean()), float(g.var(ddof=1) / n)


def cosine_estimator_pdf_forgotten(brdf, radiance, n, rng):
    """Cosine-distributed directions averaged as if uniform: (1/N) Σ f L cos θ, the pdf never divided out."""
    u = rng.random((n, 2))
    r, phi = np.sqrt(u[:, 0]), 2 * np.pi * u[:, 1]
    wi = np.stack([r * np.cos(phi), r * np.sin(phi), np.sqrt(np.maximum(0.0, 1 - r * r))], -1)
    g = brdf(wi) * radiance(wi) * wi[:, 2]
    return float(g.mean()), float(g.var(ddof=1) / n)


def cosine_estimator_radius_not_square_rooted(brdf, radiance, n, rng):
    """r = u₁ instead of √u₁ on the disk: the directions are not cosine-distributed, the weights still π f L."""
    u = rng.random((n, 2))
    r, phi = u[:, 0], 2 * np.pi * u[:, 1]
    wi = np.stack([r * np.cos(phi), r * np.sin(phi), np.sqrt(np.maximum(0.0, 1 - r * r))], -1)
    g = np.pi * brdf(wi) * radiance(wi)
    return float(g.mean()), float(g.var(ddof=1) / n)



# ------------------------------------------------------------ chapter 4: renderers (§4.2.2), judged by their images
# A renderer is a large program; these wrap the reference's tracer the way a student's own would differ from it.


def render_own_stream(scene, integrator="path", spp=16, *, seed=0, **options):
    """A right renderer with its own random stream: the reference's estimator driven by other seeds."""
    return integrators.render(scene, integrator, spp, seed=10_007 * seed + 3, **options)


def render_one_bounce_more(scene, integrator="path", spp=16, *, seed=0, max_depth=5, **options):
    """The notes' M (bounces) taken for Mitsuba's max_depth (path vertices): one bounce too many."""
    return integrators.render(scene, integrator, spp, seed=10_007 * seed + 3, max_depth=max_depth + 1, **options)


def render_rgb_always(scene, integrator="path", spp=16, *, seed=0, color="rgb", **options):
    """The colour space argument ignored: RGB returned where XYZ was asked for."""
    return integrators.render(scene, integrator, spp, seed=10_007 * seed + 3, color="rgb", **options)


def render_fixed_seed(scene, integrator="path", spp=16, *, seed=0, **options):
    """The seed argument ignored (a generator seeded once with 0): every run is the same image."""
    return integrators.render(scene, integrator, spp, seed=0, **options)

GALLERY = (
    ("sec-1.1.3-curvature", curvature_right, True),
    ("sec-1.1.3-curvature", curvature_no_cross_product, False),
    ("sec-1.1.3-curvature", curvature_speed_squared, False),
    ("def-1.1.8", torsion_right, True),
    ("def-1.1.8", torsion_wrong_order, False),
    ("def-1.1.8", torsion_norm_not_squared, False),
    ("thm-1.4.2", euler_formula_right, True),
    ("thm-1.4.2", euler_formula_swapped, False),
    ("thm-1.4.2", euler_formula_unsquared, False),
    ("thm-1.4.2", euler_formula_double_angle, False),
    ("def-1.4.3", gaussian_curvature_right, True),
    ("def-1.4.3", gaussian_curvature_no_metric, False),
    ("def-1.4.3", gaussian_curvature_plus_f, False),
    ("def-2.2.1", registration_error_right, True),
    ("def-2.2.1", registration_error_mean, False),
    ("def-2.2.1", registration_error_not_squared, False),
    ("def-2.2.1", registration_error_transposed, False),
    ("thm-2.2.1", horn_by_svd_right, True),
    ("thm-2.2.1", horn_without_centring, False),
    ("thm-2.2.1", horn_no_reflection_fix, False),
    ("sec-1.4.3-brioschi", brioschi_right, True),
    ("sec-1.4.3-brioschi", brioschi_determinants_added, False),
    ("sec-1.4.3-brioschi", brioschi_not_squared, False),
    ("sec-1.6.1-cotangent-laplacian", cotangent_laplacian_right, True),
    ("sec-1.6.1-cotangent-laplacian", cotangent_laplacian_without_half, False),
    ("sec-1.6.1-cotangent-laplacian", cotangent_laplacian_no_diagonal, False),
    ("sec-1.6.1-cotangent-laplacian", cotangent_laplacian_tangent, False),
    ("sec-2.1.1-implicit-mean-curvature", implicit_mean_curvature_right, True),
    ("sec-2.1.1-implicit-mean-curvature", implicit_mean_curvature_trace_only, False),
    ("sec-2.1.1-implicit-mean-curvature", implicit_mean_curvature_plus, False),
    ("def-2.1.3", non_manifold_edges_right, True),
    ("def-2.1.3", non_manifold_edges_two_or_more, False),
    ("def-2.1.3", non_manifold_edges_directed, False),
    ("def-2.1.3", non_manifold_edges_boundary, False),
    ("def-3.0.1", animate_right, True),
    ("def-3.0.1", animate_first_state, False),
    ("def-3.0.1", animate_frame_numbers, False),
    ("def-3.3.1", multiply_right, True),
    ("def-3.3.1", multiply_cross_reversed, False),
    ("def-3.3.1", multiply_plus_dot, False),
    ("def-3.3.1", multiply_scalar_last, False),
    ("def-3.3.5", rotate_right, True),
    ("def-3.3.5", rotate_inverse, False),
    ("def-3.3.5", rotate_half_angle_twice, False),
    ("sec-4.1.1-photon-energy", photon_energy_right, True),
    ("sec-4.1.1-photon-energy", photon_energy_times_lambda, False),
    ("sec-4.1.1-photon-energy", photon_energy_rounded_h, False),
    ("sec-4.1.1-photon-energy", photon_energy_frequency, False),
    ("def-4.1.6", diffuse_right, True),
    ("def-4.1.6", diffuse_no_pi, False),
    ("def-4.1.6", diffuse_two_pi, False),
    ("def-4.1.6", diffuse_cosine_weighted, False),
    ("sec-4.2.1-uniform-estimator", uniform_estimator_right, True),
    ("sec-4.2.1-uniform-estimator", cosine_estimator_right, True),  # another right estimator of the same integral
    ("sec-4.2.1-uniform-estimator", uniform_estimator_notes_normalisation, False),
    ("sec-4.2.1-uniform-estimator", uniform_estimator_no_cosine, False),
    ("sec-4.2.1-uniform-estimator", uniform_estimator_overconfident, False),
    ("sec-4.2.1-uniform-estimator", uniform_estimator_slightly_biased, False),
    ("sec-4.2.1-importance-estimator", cosine_estimator_right, True),
    ("sec-4.2.1-importance-estimator", cosine_estimator_pdf_forgotten, False),
    ("sec-4.2.1-importance-estimator", cosine_estimator_radius_not_square_rooted, False),
    ("sec-4.2.2-path-tracing", render_own_stream, True),
    ("sec-4.2.2-path-tracing", render_one_bounce_more, False),
    ("sec-4.2.2-path-tracing", render_rgb_always, False),
    ("sec-4.2.2-path-tracing", render_fixed_seed, False),
)
