"""The gallery's second room: student implementations that are right everywhere but in one regime of their item's
domain, beside right ones that differ from the reference in what does not matter (a sign that defines the same
rotation, another formula that loses digits, options left out, another sampling map), written from the notes
without fgraphics code (the renderers excepted, as in ``tests/gallery.py``).

Each entry: ``(item id, function, right?, regime)``: for a wrong one, the name (or names) of the item's
:class:`fgraphics.registry.Regime` where it is wrong — ``tests/test_gallery.py`` checks that the item declares
them and that the smallest failing case lies in one; for a right one, None.
"""

import math

import numpy as np

from fgraphics.rendering import integrators

# ----------------------------------------------------------------------------- §3.3 quaternions: power, ±q


def _log_parts(q):
    """(|q|, θ, û) of q = |q|(cos θ + û sin θ), θ = atan2(‖**q**‖, q0) ∈ [0, π]; ValueError at 0 and the
    negative reals (no principal logarithm)."""
    q = np.asarray(q, dtype=float)
    norm = np.linalg.norm(q, axis=-1)
    v = np.linalg.norm(q[..., 1:], axis=-1)
    if np.any(norm == 0) or np.any((v == 0) & (q[..., 0] < 0)):
        raise ValueError("no principal logarithm")
    theta = np.arctan2(v, q[..., 0])
    u = q[..., 1:] / np.where(v > 0, v, 1.0)[..., None]
    return norm, theta, u


def power_right(q, rho):
    """q^ρ = |q|^ρ (cos ρθ + û sin ρθ)."""
    norm, theta, u = _log_parts(q)
    rho = np.asarray(rho, dtype=float)
    return np.concatenate([(norm**rho * np.cos(rho * theta))[..., None],
                           (norm**rho * np.sin(rho * theta))[..., None] * u], -1)


def power_without_modulus(q, rho):
    """cos ρθ + û sin ρθ: the factor |q|^ρ dropped (right for unit q only)."""
    _, theta, u = _log_parts(q)
    rho = np.asarray(rho, dtype=float)
    return np.concatenate([np.cos(rho * theta)[..., None], np.sin(rho * theta)[..., None] * u], -1)


def power_of_the_canonical_twin(q, rho):
    """(±q)^ρ with the sign making q0 ≥ 0 first, as for a rotation: wrong where q0 < 0 (q^ρ ≠ (−q)^ρ)."""
    q = np.asarray(q, dtype=float)
    return power_right(np.where(q[..., :1] < 0, -q, q), rho)


def quaternion_from_matrix_other_sign(R):
    """The quaternion of R with q0 ≤ 0 (−q of the usual one, by the trace and the largest pivot): the same
    rotation."""
    R = np.asarray(R, dtype=float)
    flat = R.reshape(-1, 3, 3)
    out = []
    for M in flat:
        trace = np.trace(M)
        if trace > 0:
            s = 2 * math.sqrt(1 + trace)
            q = [s / 4, (M[2, 1] - M[1, 2]) / s, (M[0, 2] - M[2, 0]) / s, (M[1, 0] - M[0, 1]) / s]
        else:
            i = int(np.argmax(np.diag(M)))
            j, k = (i + 1) % 3, (i + 2) % 3
            s = 2 * math.sqrt(1 + M[i, i] - M[j, j] - M[k, k])
            q = [0.0] * 4
            q[0], q[1 + i] = (M[k, j] - M[j, k]) / s, s / 4
            q[1 + j], q[1 + k] = (M[j, i] + M[i, j]) / s, (M[k, i] + M[i, k]) / s
        q = np.array(q)
        out.append(-q if q[0] > 0 else q)
    return np.array(out).reshape(R.shape[:-2] + (4,))


def qlb_aligned_to_the_first_key(weights, rotations):
    """Σ wᵢ rᵢ / ‖Σ wᵢ rᵢ‖ with every key aligned to the *first* key's hemisphere (the reference picks the
    heaviest): the same rotation, perhaps the other sign."""
    R = np.asarray(rotations, dtype=float)
    R = np.where((R @ R[0] < 0)[:, None], -R, R)
    s = np.asarray(weights, dtype=float) @ R
    return s / np.linalg.norm(s, axis=-1, keepdims=True)


def quaternion_log_right(q):
    """ln q = ln|q| + û atan2(‖**q**‖, q0), û θ → **q**/q0 as ‖**q**‖ → 0 (ValueError at 0 and the negative reals)."""
    q = np.asarray(q, float)
    norm, theta, u = _log_parts(q)
    n = np.linalg.norm(q[..., 1:], axis=-1)
    ratio = np.where(n > 0, theta / np.where(n > 0, n, 1.0), 1.0 / np.where(q[..., 0] > 0, q[..., 0], 1.0))
    log_norm = 0.5 * np.log1p((q[..., 0] - 1) * (q[..., 0] + 1) + n * n)  # accurate near |q| = 1
    return np.concatenate([np.where(np.abs(norm - 1) < 0.5, log_norm, np.log(norm))[..., None],
                           q[..., 1:] * ratio[..., None]], -1)


def quaternion_log_by_arccos(q):
    """θ = arccos(q0/|q|), as the notes write it: loses half the digits as θ → 0."""
    norm, _, u = _log_parts(q)
    theta = np.arccos(np.clip(np.asarray(q, float)[..., 0] / norm, -1, 1))
    return np.concatenate([np.log(norm)[..., None], u * theta[..., None]], -1)


def quaternion_from_matrix_by_the_trace(R):
    """q0 = ½√(1 + tr R), **q** = (R₃₂ − R₂₃, R₁₃ − R₃₁, R₂₁ − R₁₂)/(4q0): 0/0 at a half turn, digits lost near it."""
    R = np.asarray(R, float)
    q0 = 0.5 * np.sqrt(np.maximum(0, 1 + np.trace(R, axis1=-2, axis2=-1)))
    v = np.stack([R[..., 2, 1] - R[..., 1, 2], R[..., 0, 2] - R[..., 2, 0], R[..., 1, 0] - R[..., 0, 1]], -1)
    return np.concatenate([q0[..., None], v / (4 * q0[..., None])], -1)


def _slerp(r1, r2, tau, flip):
    r1, r2, tau = np.asarray(r1, float), np.asarray(r2, float), np.asarray(tau, float)
    if flip:
        r2 = np.where(np.sum(r1 * r2, -1, keepdims=True) < 0, -r2, r2)
    c = np.clip(np.sum(r1 * r2, -1), -1, 1)
    phi = np.arccos(c)
    s = np.sin(phi)
    tiny = s < 1e-12
    a = np.where(tiny, 1 - tau, np.sin((1 - tau) * phi) / np.where(tiny, 1, s))
    b = np.where(tiny, tau, np.sin(tau * phi) / np.where(tiny, 1, s))
    return a[..., None] * r1 + b[..., None] * r2


def slerp_right(r1, r2, tau):
    """sin((1 − τ)φ)/sin φ r₁ + sin(τφ)/sin φ r₂ with r₂ flipped to r₁'s hemisphere first (the shorter arc)."""
    return _slerp(r1, r2, tau, flip=True)


def slerp_the_long_way(r1, r2, tau):
    """The same without the flip: right where r₁·r₂ > 0, the long way round where it is negative."""
    return _slerp(r1, r2, tau, flip=False)


# ---------------------------------------------------------------------------- §1.1 arc length, signed curvature


def arc_length_right(gamma_prime, a, b):
    """s = ∫ₐᵇ ‖γ′‖ dt (signed: b < a gives −s(b, a)), scipy's adaptive quadrature."""
    from scipy.integrate import quad

    return quad(lambda t: float(np.linalg.norm(gamma_prime(t))), a, b, epsabs=0, epsrel=1e-13, limit=200)[0]


def arc_length_unsigned(gamma_prime, a, b):
    """∫ over [min, max]: the length as a distance, positive whichever way the interval runs."""
    return arc_length_right(gamma_prime, min(a, b), max(a, b))


def signed_curvature_right(gamma_prime, gamma_second):
    """κₛ = (x′y″ − y′x″)/(x′² + y′²)^{3/2}."""
    d1, d2 = np.asarray(gamma_prime, float), np.asarray(gamma_second, float)
    speed = np.hypot(d1[..., 0], d1[..., 1])
    if np.any(speed == 0):
        raise ValueError("zero speed")
    return (d1[..., 0] * d2[..., 1] - d1[..., 1] * d2[..., 0]) / speed**3


def signed_curvature_unsigned(gamma_prime, gamma_second):
    """|x′y″ − y′x″|/(x′² + y′²)^{3/2}: the sign dropped (right wherever the curve turns left)."""
    return np.abs(signed_curvature_right(gamma_prime, gamma_second))


def quaternion_inverse_right(q):
    """q⁻¹ = q*/|q|² (ValueError at q = 0)."""
    q = np.asarray(q, float)
    n2 = np.sum(q * q, axis=-1, keepdims=True)
    if np.any(n2 == 0):
        raise ValueError("q = 0 has no inverse")
    return q * np.array([1.0, -1, -1, -1]) / n2


def quaternion_inverse_by_conjugate(q):
    """q* alone: the inverse of a unit quaternion, not of any other."""
    q = np.asarray(q, float)
    if np.any(np.sum(q * q, axis=-1) == 0):
        raise ValueError("q = 0 has no inverse")
    return q * np.array([1.0, -1, -1, -1])


def rotation_vector_right(q):
    """θû = 2 ln q of the representative with q₀ ≥ 0: θ = 2 atan2(‖**q**‖, |q₀|) ∈ [0, π]."""
    q = np.asarray(q, float)
    q = np.where(q[..., :1] < 0, -q, q)
    n = np.linalg.norm(q[..., 1:], axis=-1)
    theta = 2 * np.arctan2(n, q[..., 0])
    ratio = np.where(n > 0, theta / np.where(n > 0, n, 1.0), 2.0 / q[..., 0])
    return q[..., 1:] * ratio[..., None]


def rotation_vector_without_the_hemisphere(q):
    """2 ln q of q as given: θ ∈ [0, 2π], past π for q₀ < 0 (the same rotation, the other rotation vector)."""
    q = np.asarray(q, float)
    n = np.linalg.norm(q[..., 1:], axis=-1)
    theta = 2 * np.arctan2(n, q[..., 0])
    ratio = np.where(n > 0, theta / np.where(n > 0, n, 1.0), 2.0 / np.where(q[..., 0] != 0, q[..., 0], 1.0))
    return q[..., 1:] * ratio[..., None]


def _kabsch(p, q, w):
    p, q = np.asarray(p, float), np.asarray(q, float)
    w = np.ones(len(p)) if w is None else np.asarray(w, float)
    pb, qb = w @ p / w.sum(), w @ q / w.sum()
    H = ((p - pb) * w[:, None]).T @ (q - qb)
    U, S, Vt = np.linalg.svd(H)
    if S[1] < 1e-9 * max(S[0], 1e-300):
        raise ValueError("degenerate: collinear or coincident points")
    D = np.diag([1.0, 1.0, np.sign(np.linalg.det(Vt.T @ U.T))])
    R = Vt.T @ D @ U.T
    return R, qb - R @ pb


def horn_weighted_kabsch(p, q, w=None):
    """The weighted Kabsch solution: centroids and cross-covariance with wᵢ, SVD with the determinant fix (the same
    minimiser of Σ wᵢ‖R pᵢ + t − qᵢ‖² as Horn's quaternion)."""
    return _kabsch(p, q, w)


def horn_weights_ignored(p, q, w=None):
    """The same with every wᵢ = 1: right on unweighted pairs only."""
    return _kabsch(p, q, None)


def registration_error_weights_ignored(R, t, p, q, w=None):
    """Σ ‖R pᵢ + t − qᵢ‖² whatever the weights."""
    residual = np.asarray(p, float) @ np.asarray(R, float).T + t - np.asarray(q, float)
    return float(np.sum(residual * residual))


# --------------------------------------------------------------------- §3.1 mean value coordinates of a cage


def _mvc(cage, points, angle):
    V = np.asarray(cage, float)
    X = np.atleast_2d(np.asarray(points, float))
    if len(V) < 3:
        raise ValueError("a cage needs 3 vertices")
    out = []
    for x in X:
        s = V - x
        r = np.linalg.norm(s, axis=1)
        if np.any(r == 0):  # at a vertex: that vertex's coordinate is 1
            out.append((r == 0).astype(float))
            continue
        after = np.roll(s, -1, axis=0)
        alpha = angle(s, after)  # the angle at x from vᵢ to vᵢ₊₁
        on = np.isclose(np.abs(alpha), np.pi)
        if np.any(on):  # on edge i: linear interpolation between its ends
            i = int(np.argmax(on))
            lam = np.zeros(len(V))
            t = r[i] / (r[i] + r[(i + 1) % len(V)])
            lam[i], lam[(i + 1) % len(V)] = 1 - t, t
            out.append(lam)
            continue
        tan_half = np.tan(alpha / 2)
        w = (np.roll(tan_half, 1) + tan_half) / r
        out.append(w / w.sum())
    return np.array(out).reshape(np.shape(points)[:-1] + (len(V),))


def mean_value_coordinates_right(cage, points):
    """λᵢ = wᵢ/Σw, wᵢ = (tan(αᵢ₋₁/2) + tan(αᵢ/2))/rᵢ with the *signed* angles αᵢ = atan2(sᵢ × sᵢ₊₁, sᵢ·sᵢ₊₁)."""
    return _mvc(cage, points, lambda a, b: np.arctan2(a[:, 0] * b[:, 1] - a[:, 1] * b[:, 0], np.sum(a * b, 1)))


def mean_value_coordinates_by_arccos(cage, points):
    """The angles by arccos(sᵢ·sᵢ₊₁/rᵢrᵢ₊₁), never negative: right where every αᵢ > 0 (a convex cage, x inside)."""
    def angle(a, b):
        c = np.sum(a * b, 1) / (np.linalg.norm(a, axis=1) * np.linalg.norm(b, axis=1))
        return np.arccos(np.clip(c, -1, 1))

    return _mvc(cage, points, angle)


# ------------------------------------------------------------------------------------------- §2.2.1 ICP


def _icp(source, target, weights, trim, max_iterations):
    from scipy.spatial import cKDTree
    from scipy.spatial.transform import Rotation

    P, Q = np.asarray(source, float), np.asarray(target, float)
    if np.linalg.matrix_rank(P - P.mean(axis=0)) < 2:
        raise ValueError("collinear clouds")
    tree, R, t = cKDTree(Q), np.eye(3), np.zeros(3)
    size = float(np.max(np.ptp(Q, axis=0)))
    for _ in range(max(max_iterations, 3000)):
        X = P @ R.T + t
        d, j = tree.query(X)
        keep = d <= np.quantile(d, trim) if trim is not None else np.ones(len(d), bool)
        x, y, dk = X[keep], Q[j[keep]], d[keep]
        w = 1 - dk**2 / dk.max() ** 2 if weights == "notes" and dk.max() > 0 else np.ones(len(dk))
        xb, yb = w @ x / w.sum(), w @ y / w.sum()
        S = Rotation.align_vectors(y - yb, x - xb, weights=w)[0].as_matrix()
        R, t, moved = S @ R, S @ (t - xb) + yb, np.max(np.abs(S - np.eye(3)))
        if moved < 1e-15 and np.max(np.abs(S @ xb - xb)) < 1e-15 * size:
            break
    return R, t


def icp_notes_loop(source, target, weights="notes", max_iterations=100, relative_tolerance=1e-10, trim=None):
    """The notes' loop (nearest neighbours, the notes' weights, the trim quantile, the weighted Horn step) to its
    fixed point, point-to-point only: no method=, max_distance= or target_normals= (judged without them)."""
    return _icp(source, target, weights, trim, max_iterations)


def icp_weights_ignored(source, target, weights="notes", max_iterations=100, relative_tolerance=1e-10, trim=None):
    """The same loop with every weight 1 whatever ``weights`` says: right on exact copies, wrong on noisy ones."""
    return _icp(source, target, "uniform", trim, max_iterations)


# ------------------------------------------------------------------------- §1.6 the angle defect's boundary


def _angle_sums(V, F):
    V, F = np.asarray(V, float), np.asarray(F)
    sums = np.zeros(len(V))
    for k in range(3):
        a, b, c = V[F[:, k]], V[F[:, (k + 1) % 3]], V[F[:, (k + 2) % 3]]
        u, w = b - a, c - a
        np.add.at(sums, F[:, k], np.arctan2(np.linalg.norm(np.cross(u, w), axis=1), np.sum(u * w, axis=1)))
    return sums


def _refuse_degenerate_faces(V, F):
    if np.any(np.linalg.norm(np.cross(V[F[:, 1]] - V[F[:, 0]], V[F[:, 2]] - V[F[:, 0]]), axis=1) == 0):
        raise ValueError("degenerate face")


def _boundary(F, n):
    edges = np.sort(np.concatenate([F[:, [0, 1]], F[:, [1, 2]], F[:, [2, 0]]]), axis=1)
    unique, counts = np.unique(edges, axis=0, return_counts=True)
    on = np.zeros(n, bool)
    on[unique[counts == 1].ravel()] = True
    return on


def angle_defect_notes_rule(V, F):
    """Θ = 2π − Σθ inside and π − Σθ on the boundary (Gauss–Bonnet): no boundary= option, the notes' rule only;
    ValueError on a degenerate face."""
    V, F = np.asarray(V, float), np.asarray(F)
    _refuse_degenerate_faces(V, F)
    return np.where(_boundary(F, len(V)), np.pi, 2 * np.pi) - _angle_sums(V, F)


def angle_defect_two_pi_on_the_boundary(V, F):
    """2π − Σθ everywhere: the interior rule at boundary vertices too (wrong on open meshes only)."""
    V, F = np.asarray(V, float), np.asarray(F)
    _refuse_degenerate_faces(V, F)
    return 2 * np.pi - _angle_sums(V, F)


# --------------------------------------------------------------------- §4.1 radiometry and the diffuse BRDF


def sphere_irradiance_through_the_cone(radiance, radius, distance):
    """π L (1 − cos²α), cos α = √(d² − r²)/d: right, and losing (d/r)² × rounding far away."""
    r, d = np.asarray(radius, float), np.asarray(distance, float)
    if np.any(d <= r):
        raise ValueError("inside the sphere")
    c = np.sqrt(d * d - r * r) / d
    return np.pi * np.asarray(radiance, float) * (1 - c * c)


def sphere_irradiance_to_the_tangent_point(radiance, radius, distance):
    """π L r²/(d² + r²): the distance to the tangent point where the centre's belongs."""
    r, d = np.asarray(radius, float), np.asarray(distance, float)
    if np.any(d <= r):
        raise ValueError("inside the sphere")
    return np.pi * np.asarray(radiance, float) * r * r / (d * d + r * r)


def _lambert(radiance, vertices, x, normal):
    u = np.asarray(vertices, float) - x
    u = u / np.linalg.norm(u, axis=1, keepdims=True)
    if np.any(np.all(u == 0, axis=1)) or np.any(u @ normal < -1e-12):
        raise ValueError("a vertex at x, or the polygon below the horizon")
    w = np.roll(u, -1, axis=0)
    c = np.cross(u, w)
    s = np.linalg.norm(c, axis=1)
    gamma = np.arctan2(s, np.sum(u * w, axis=1))
    return abs(0.5 * radiance * np.sum(gamma * (c @ normal) / s))


def polygon_irradiance_right(radiance, vertices, x, n):
    """Lambert: H = (L/2) Σ γₖ n̂·(uₖ × uₖ₊₁)/‖uₖ × uₖ₊₁‖."""
    if np.linalg.norm(np.asarray(vertices, float) - x, axis=1).min() == 0:
        raise ValueError("a vertex at x")
    return _lambert(radiance, vertices, np.asarray(x, float), np.asarray(n, float))


def polygon_irradiance_receiver_facing_z(radiance, vertices, x, n):
    """Lambert's sum with n̂ taken as +z: right only for a receiver facing up."""
    if np.linalg.norm(np.asarray(vertices, float) - x, axis=1).min() == 0:
        raise ValueError("a vertex at x")
    return _lambert(radiance, vertices, np.asarray(x, float), np.array([0.0, 0, 1]))


def polygon_irradiance_receiver_at_the_origin(radiance, vertices, x, n):
    """Lambert's sum with the directions taken from the origin: right only for a receiver there."""
    if np.linalg.norm(np.asarray(vertices, float) - x, axis=1).min() == 0:
        raise ValueError("a vertex at x")
    return _lambert(radiance, vertices, np.zeros(3), np.asarray(n, float))


def point_source_irradiance_right(intensity, distance, cos_theta):
    """The inverse square law H = I cos θ / d² (ValueError at d = 0)."""
    d = np.asarray(distance, float)
    if np.any(d <= 0):
        raise ValueError("the receiver is at the source")
    return np.asarray(intensity, float) * np.asarray(cos_theta, float) / (d * d)


def diffuse_only_incident_side(rho, wi, wr):
    """ρ/π where ω_i is above the horizon: ω_r's side forgotten."""
    rho = np.asarray(rho, float)
    if np.any((rho < 0) | (rho > 1)):
        raise ValueError("ρ must be an albedo in [0, 1]")
    return np.where(np.asarray(wi)[..., 2] > 0, rho / np.pi, 0.0)


# ---------------------------------------------------------------------- §4.2 estimators, judged statistically


def _cosine_directions(n, rng, phi_range=2 * np.pi):
    """Malley's method by polar coordinates (not the reference's concentric map): r = √ξ₁, φ = 2πξ₂."""
    u = rng.uniform(size=(n, 2))
    r, phi = np.sqrt(u[:, 0]), phi_range * u[:, 1]
    return np.stack([r * np.cos(phi), r * np.sin(phi), np.sqrt(np.maximum(0, 1 - u[:, 0]))], -1)


def _uniform_directions(n, rng):
    """Uniform on the hemisphere: z = ξ₁, φ = 2πξ₂."""
    z, phi = rng.uniform(size=n), 2 * np.pi * rng.uniform(size=n)
    s = np.sqrt(np.maximum(0, 1 - z * z))
    return np.stack([s * np.cos(phi), s * np.sin(phi), z], -1)


def _estimate(g):
    return float(g.mean()), float(g.var(ddof=1) / len(g))


def cosine_estimator_polar_map(brdf, radiance, n, rng):
    """(1/N) Σ f L cos θ / (cos θ/π) with cosine directions from the polar map: right."""
    if n < 2:
        raise ValueError("n ≥ 2")
    w = _cosine_directions(n, rng)
    return _estimate(brdf(w) * radiance(w) * np.pi)


def cosine_estimator_half_the_azimuths(brdf, radiance, n, rng):
    """φ ∈ [0, π) only: right under a sky symmetric about the normal, biased under one that is not."""
    if n < 2:
        raise ValueError("n ≥ 2")
    w = _cosine_directions(n, rng, np.pi)
    return _estimate(brdf(w) * radiance(w) * np.pi)


def uniform_estimator_with_noise(brdf, radiance, n, rng):
    """The uniform estimator plus N(0, 1e3): its mean is right, its variance 10¹¹ times too large."""
    if n < 2:
        raise ValueError("n ≥ 2")
    w = _uniform_directions(n, rng)
    return float(np.mean(2 * np.pi * brdf(w) * radiance(w) * w[:, 2])) + rng.normal(0, 1e3)


def uniform_estimator_two_samples(brdf, radiance, n, rng):
    """The uniform estimator of 2 samples whatever n is."""
    if n < 2:
        raise ValueError("n ≥ 2")
    w = _uniform_directions(2, rng)
    return _estimate(2 * np.pi * brdf(w) * radiance(w) * w[:, 2])


def ambient_occlusion_uniform_without_cosine(visible, n, rng, sampling_kind="cosine"):
    """Uniform samples averaged without their cos θ weight (the solid-angle fraction): right under cosine
    sampling and on a half-space, wrong for a cone."""
    if n < 2 or sampling_kind not in ("cosine", "uniform"):
        raise ValueError("n ≥ 2 and sampling_kind 'cosine' or 'uniform'")
    if sampling_kind == "cosine":
        return _estimate(visible(_cosine_directions(n, rng)).astype(float))
    return _estimate(visible(_uniform_directions(n, rng)).astype(float))


def cosine_hemisphere_by_malley_polar(u):
    """Malley's method by polar coordinates, r = √u₁, φ = 2πu₂, z = √(1 − u₁): cosine-distributed, though not the
    reference's concentric map (the notes fix the density, not the map)."""
    u = np.asarray(u, float)
    if np.any((u < 0) | (u > 1)):
        raise ValueError("u outside [0, 1]²")
    r, phi = np.sqrt(u[..., 0]), 2 * np.pi * u[..., 1]
    return np.stack([r * np.cos(phi), r * np.sin(phi), np.sqrt(np.maximum(0.0, 1 - u[..., 0]))], -1)


def cosine_hemisphere_uniform_instead(u):
    """z = u₁ (uniform on the hemisphere) where cos θ/π is asked for."""
    u = np.asarray(u, float)
    if np.any((u < 0) | (u > 1)):
        raise ValueError("u outside [0, 1]²")
    z, phi = u[..., 0], 2 * np.pi * u[..., 1]
    s = np.sqrt(np.maximum(0.0, 1 - z * z))
    return np.stack([s * np.cos(phi), s * np.sin(phi), z], -1)


def render_with_noise(scene, integrator="path", spp=16, *, seed=0, **options):
    """The reference's image plus N(0, 1e3) per pixel: the right mean, no use as an image."""
    image = integrators.render(scene, integrator, spp, seed=10_007 * seed + 3, **options).mean
    return image + np.random.default_rng(seed).normal(0, 1e3, image.shape)


REGIME_GALLERY = (
    ("def-3.3.7", power_right, True, None),
    ("def-3.3.7", power_without_modulus, False, "|q| ≠ 1"),
    ("def-3.3.7", power_of_the_canonical_twin, False, "unit q, q₀ < 0"),
    ("sec-3.3.2-quaternion-from-matrix", quaternion_from_matrix_other_sign, True, None),
    ("sec-3.3.2-quaternion-from-matrix", quaternion_from_matrix_by_the_trace, False, "θ near π (tr R near −1)"),
    ("def-3.3.4", quaternion_inverse_right, True, None),
    ("def-3.3.4", quaternion_inverse_by_conjugate, False, "|q| ≠ 1"),
    ("sec-3.3.3-rotation-vector", rotation_vector_right, True, None),
    ("sec-3.3.3-rotation-vector", rotation_vector_without_the_hemisphere, False, "q₀ < 0"),
    ("thm-2.2.1", horn_weighted_kabsch, True, None),
    ("thm-2.2.1", horn_weights_ignored, False, "weighted pairs"),
    ("def-2.2.1", registration_error_weights_ignored, False, "weighted pairs"),
    ("sec-3.3.3-logarithm", quaternion_log_right, True, None),
    ("sec-3.3.3-logarithm", quaternion_log_by_arccos, False, ("θ near 0", "just below the series switch")),
    ("sec-3.5.2-slerp", slerp_right, True, None),
    ("sec-3.5.2-slerp", slerp_the_long_way, False, "keys in opposite hemispheres (r₁·r₂ < 0)"),
    ("sec-1.1.1-arc-length", arc_length_right, True, None),
    ("sec-1.1.1-arc-length", arc_length_unsigned, False, "b < a (a signed length)"),
    ("def-1.1.6", signed_curvature_right, True, None),
    ("def-1.1.6", signed_curvature_unsigned, False, "turning right (κₛ < 0)"),
    ("sec-3.5.2-qlb", qlb_aligned_to_the_first_key, True, None),
    ("sec-2.2.1-icp", icp_notes_loop, True, None),
    ("sec-2.2.1-icp", icp_weights_ignored, False,
     ("a noisy copy, the notes' weights", "a partial, noisy copy, trimmed")),
    ("sec-1.6.1-discrete-curvature", angle_defect_notes_rule, True, None),
    ("sec-1.6.1-discrete-curvature", angle_defect_two_pi_on_the_boundary, False, "an open mesh (boundary vertices)"),
    ("sec-3.1-cage-deformation", mean_value_coordinates_right, True, None),
    ("sec-3.1-cage-deformation", mean_value_coordinates_by_arccos, False,
     ("a non-convex cage, points inside", "points outside the cage")),
    ("sec-4.1.1-sphere-irradiance", sphere_irradiance_through_the_cone, True, None),
    ("sec-4.1.1-sphere-irradiance", sphere_irradiance_to_the_tangent_point, False, None),
    ("sec-4.1.3-polygon-irradiance", polygon_irradiance_right, True, None),
    ("sec-4.1.3-polygon-irradiance", polygon_irradiance_receiver_facing_z, False,
     "receiver elsewhere, facing elsewhere"),
    ("sec-4.1.3-polygon-irradiance", polygon_irradiance_receiver_at_the_origin, False,
     "receiver elsewhere, facing elsewhere"),
    ("def-4.1.3", point_source_irradiance_right, True, None),
    ("def-4.1.6", diffuse_only_incident_side, False, "ω_r below, ω_i above"),
    ("sec-4.2.1-hemisphere-sampling", cosine_hemisphere_by_malley_polar, True, None),
    ("sec-4.2.1-hemisphere-sampling", cosine_hemisphere_uniform_instead, False, None),
    ("sec-4.2.1-importance-estimator", cosine_estimator_polar_map, True, None),
    ("sec-4.2.1-importance-estimator", cosine_estimator_half_the_azimuths, False, "a sky not symmetric about n̂"),
    ("sec-4.2.1-uniform-estimator", uniform_estimator_with_noise, False, None),
    ("sec-4.2.1-uniform-estimator", uniform_estimator_two_samples, False, None),
    ("def-4.2.3", ambient_occlusion_uniform_without_cosine, False, "uniform sampling, V not a half-space"),
    ("sec-4.2.2-path-tracing", render_with_noise, False, None),
)
