"""Each erratum of docs/errata.md: the notes' form fails numerically, the corrected form holds."""

import numpy as np
import pytest
from numpy.testing import assert_allclose
from strategies import jet

from fgraphics import curves
from fgraphics.registry.cases.curves import circle, helix

R = 2.0
T_VALUES = np.linspace(0.0, 2 * np.pi, 13)


def _unit_speed_circle(R, t):
    """The notes' example γ(t) = (R cos(t/R), R sin(t/R)) and its derivatives."""
    u = t / R
    g1 = np.stack([-np.sin(u), np.cos(u)], -1)
    g2 = -np.stack([np.cos(u), np.sin(u)], -1) / R
    return g1, g2


@pytest.mark.notes("def-1.1.6")
def test_erratum_counter_clockwise_is_positive():
    # notes: "clockwise is positive". Their own example circle runs counter-clockwise (the tangential angle
    # φ = atan2(y', x') increases) and they conclude κ_s = +1/R: counter-clockwise turning is positive.
    g1, g2 = _unit_speed_circle(R, T_VALUES)
    phi = np.unwrap(np.arctan2(g1[:, 1], g1[:, 0]))
    assert np.all(np.diff(phi) > 0)  # counter-clockwise
    assert_allclose(curves.signed_curvature(g1, g2), 1 / R, rtol=1e-14)
    g1c, g2c = jet(circle(R, dim=2, clockwise=True), T_VALUES, (1, 2))
    assert np.all(curves.signed_curvature(g1c, g2c) < 0)  # clockwise is negative


@pytest.mark.notes("def-1.1.6", "def-1.1.4")
def test_erratum_circle_acceleration_sign():
    # notes: γ''(t) = −(1/R) N̂(t) "hence κ_s = 1/R". With N̂ = T̂'/‖T̂'‖ (Def 1.1.4) = −(cos, sin),
    # γ'' = +(1/R) N̂, which is what T̂' = s' κ_s N̂ with κ_s = 1/R requires.
    g1, g2 = _unit_speed_circle(R, T_VALUES)
    N = curves.unit_normal(g1, g2)
    assert np.abs(g2 - (-1 / R) * N).max() > 0.9 / R  # the notes' form is off by 2/R
    assert_allclose(g2, (1 / R) * N, atol=1e-15)


@pytest.mark.notes("def-1.1.6", "def-1.1.4")
def test_erratum_signed_curvature_needs_the_signed_normal():
    # notes (Def 1.1.6): T̂' = s' κ_s N̂ with N̂ = T̂'/‖T̂'‖ from Def 1.1.4. Then κ_s = ‖T̂'‖/s' ≥ 0 always:
    # no sign. For a clockwise circle the coefficient along Def 1.1.4's N̂ is +1/R, the signed curvature −1/R;
    # the sign comes from the normal N̂_s = (−T̂_y, T̂_x), with T̂' = s' κ_s N̂_s.
    g1, g2 = jet(circle(R, dim=2, clockwise=True), T_VALUES, (1, 2))
    s = curves.speed(g1)
    dT = (g2 - np.sum(g2 * curves.unit_tangent(g1), -1, keepdims=True) * curves.unit_tangent(g1)) / s[:, None]
    coefficient_on_def_114_normal = np.sum(dT * curves.unit_normal(g1, g2), -1) / s
    assert np.all(coefficient_on_def_114_normal > 0)
    k_s = curves.signed_curvature(g1, g2)
    assert_allclose(k_s, -1 / R, rtol=1e-14)
    assert_allclose(dT, (s * k_s)[:, None] * curves.signed_unit_normal(g1), atol=1e-15)


@pytest.mark.notes("def-1.1.6")
def test_erratum_tangential_angle_rate_is_per_arc_length():
    # notes: "κ(t) = φ'(t)". Only for unit speed: in general κ_s = φ'(t)/s'(t). The circle (R cos t, R sin t)
    # has φ'(t) = 1 for every R, and κ_s = 1/R.
    g1, g2 = jet(circle(R, dim=2), T_VALUES, (1, 2))
    phi_rate = (g1[:, 0] * g2[:, 1] - g1[:, 1] * g2[:, 0]) / np.sum(g1 * g1, -1)  # dφ/dt of atan2(y', x')
    assert_allclose(phi_rate, 1.0, rtol=1e-14)
    assert_allclose(curves.signed_curvature(g1, g2), phi_rate / curves.speed(g1), rtol=1e-14)
    assert not np.allclose(curves.signed_curvature(g1, g2), phi_rate)


@pytest.mark.notes("sec-1.1.3-frenet-serret")
def test_erratum_tangent_derivative_is_along_the_normal_not_its_derivative():
    # notes: "N̂'(t) = T̂'(t)/‖T̂'(t)‖. Hence T̂'(t) = ‖T̂'(t)‖ N̂'(t)". It is N̂, not N̂': for a helix
    # N̂' = −s'κT̂ + s'τB̂ is perpendicular to T̂' = s'κN̂.
    d = jet(helix(2.0, 1.0), T_VALUES)
    f = curves.frenet_frame(*d)
    dT = (f.speed * f.kappa)[:, None] * f.N
    dN = (f.speed * -f.kappa)[:, None] * f.T + (f.speed * f.tau)[:, None] * f.B
    assert_allclose(np.sum(dT * dN, -1), 0.0, atol=1e-15)
    assert np.abs(dT - np.linalg.norm(dT, axis=-1)[:, None] * dN).max() > 0.1
    assert_allclose(dT, np.linalg.norm(dT, axis=-1)[:, None] * f.N, atol=1e-15)


@pytest.mark.notes("def-1.1.8")
def test_erratum_torsion_identity_is_a_scalar():
    # notes: (γ' × γ'')·γ''' = (s')⁶ κ_s² τ B̂ — a scalar equated with a vector. Correct: (s')⁶ κ² τ.
    d = jet(helix(2.0, 1.0), T_VALUES)
    f = curves.frenet_frame(*d)
    lhs = np.sum(np.cross(d[0], d[1]) * d[2], -1)
    assert_allclose(lhs, f.speed**6 * f.kappa**2 * f.tau, rtol=1e-13)


@pytest.mark.notes("thm-3.3.1")
def test_erratum_rotation_proof_projects_on_the_unit_axis():
    # notes (proof of Thm 3.3.1): v = (v·q)q + (v·n_q)n_q with q the vector part of q = cos(θ/2) + û sin(θ/2).
    # ‖q‖ = sin(θ/2) ≠ 1, so (v·q)q = sin²(θ/2)(v·û)û is not the axial part of v; the decomposition needs û.
    from fgraphics import quaternion as Q

    u, theta, vec = np.array([0.0, 0.0, 1.0]), np.pi / 2, np.array([1.0, 2.0, 3.0])
    qv = Q.quaternion_from_axis_angle(u, theta)[1:]
    n = np.array([1.0, 2.0, 0.0]) / np.sqrt(5)  # the unit normal to the axis in the plane of v
    notes_form = (vec @ qv) * qv + (vec @ n) * n
    assert np.abs(notes_form - vec).max() > 1.0  # off by (1 − sin²(θ/2)) (v·û) = 1.5 along the axis
    assert_allclose((vec @ u) * u + (vec @ n) * n, vec, atol=1e-15)
    # and with û the rest of the proof holds: the axial part is fixed, the normal part turns by θ
    assert_allclose(Q.rotate(Q.quaternion_from_axis_angle(u, theta), vec), [-2.0, 1.0, 3.0], atol=1e-15)


@pytest.mark.notes("sec-3.4.1-dual-functions")
def test_erratum_dual_taylor_expansion_uses_the_first_derivative():
    # notes: f(a + εb) = f(a) + εb f''(a)/1! + ε²b² f''(a)/2! + … — the ε¹ term carries f'(a), not f''(a)
    from fgraphics import dual

    a, b = 0.7, 2.0
    out = dual.sin(dual.Dual(a, b))
    assert out.b == pytest.approx(b * np.cos(a), rel=1e-15)  # f' = cos
    assert abs(out.b - b * -np.sin(a)) > 1.0  # f'' = −sin: the printed form is far off


@pytest.mark.notes("thm-3.4.2", "thm-3.4.3")
def test_erratum_screw_moment_sign():
    # Thm 3.4.2 states m = ½(t × l̂ − l̂ × (l̂ × t) cot θ/2); its proof's last line (and Thm 3.4.3's first line)
    # print "+". Only the statement's m is the moment of the axis: points l̂ × m on it satisfy R p + t = p + d l̂.
    from fgraphics import dualquat
    from fgraphics import quaternion as Q

    r = Q.quaternion_from_axis_angle([1.0, 2.0, 2.0], 1.1)
    t = np.array([0.5, -1.0, 2.0])
    l_hat, m, theta, d = dualquat.screw_from_transform(r, t)
    printed = 0.5 * (np.cross(t, l_hat) + np.cross(l_hat, np.cross(l_hat, t)) / np.tan(theta / 2))

    def axis_error(moment):
        p = np.cross(l_hat, moment)
        return np.abs(Q.rotate(r, p) + t - (p + d * l_hat)).max()

    assert axis_error(m) < 1e-14
    assert axis_error(printed) > 0.5


@pytest.mark.notes("def-3.4.7")
def test_erratum_unit_dual_quaternion_is_a_product_condition():
    # notes: "σ is unit if σ × σ* = 1" — the (dual quaternion) product σσ* is meant; for σ = r + (ε/2) t r,
    # σσ* = 1 exactly, while the cross product of the vector parts is not even a dual quaternion condition.
    from fgraphics import dualquat

    s = dualquat.dualquat_from_rotation_translation([np.cos(0.3), np.sin(0.3), 0.0, 0.0], [1.0, 2.0, 3.0])
    assert_allclose(dualquat.multiply(s, dualquat.quaternion_conjugate(s)), np.eye(8)[0], atol=1e-15)
    assert np.abs(np.cross(s[1:4], -s[1:4])).max() == 0  # p × p* vanishes for every σ: no test at all


@pytest.mark.notes("sec-3.5.2-qlb")
def test_erratum_qlb_needs_normalising():
    # notes: QLB(w, r) = Σ wᵢrᵢ. Unnormalised, L_q scales vectors by |Σ wᵢrᵢ|² (here cos²(π/8) ≈ 0.85)
    from fgraphics import blending
    from fgraphics import quaternion as Q

    keys = np.stack([[1.0, 0, 0, 0], Q.quaternion_from_axis_angle([0, 0, 1.0], np.pi / 2)])
    w = np.array([0.5, 0.5])
    raw = w @ keys
    vec = np.array([1.0, 0, 0])
    scaled = Q.rotate(raw, vec, normalize=True) * Q.norm(raw) ** 2  # q v q* for the raw, non-unit q
    assert_allclose(Q.multiply(Q.multiply(raw, Q.pure(vec)), Q.conjugate(raw))[1:], scaled, atol=1e-15)
    assert np.linalg.norm(scaled) == pytest.approx(np.cos(np.pi / 8) ** 2)
    assert np.linalg.norm(Q.rotate(blending.qlb(w, keys), vec)) == pytest.approx(1.0)


@pytest.mark.notes("sec-3.5.3-dlb")
def test_erratum_dlb_needs_the_dual_number_norm():
    # notes: DLB divides by |(1 − τ)σ₁ + τσ₂|. Dividing by the real part's norm leaves p·q ≠ 0: not a unit dual
    # quaternion, so L_σ is not rigid; the dual-number norm √(σσ*) gives σσ* = 1.
    from fgraphics import blending, dualquat
    from fgraphics import quaternion as Q

    s1 = dualquat.dualquat_from_rotation_translation([1.0, 0, 0, 0], [0.0, 0, 0])
    s2 = dualquat.dualquat_from_rotation_translation(Q.quaternion_from_axis_angle([0, 0, 1.0], 2.0), [3.0, 0, 1.5])
    blend = 0.5 * s1 + 0.5 * s2
    by_real_norm = blend / np.linalg.norm(blend[:4])
    assert abs(by_real_norm[:4] @ by_real_norm[4:]) > 0.1
    assert not dualquat.is_unit(by_real_norm)
    assert dualquat.is_unit(blending.dlb(s1, s2, 0.5))


@pytest.mark.notes("sec-3.5.2-naive-interpolation")
def test_erratum_naive_axis_identity_precedence():
    # notes: û₁ × n̂ = cos φ û₁ − û₂ / sin φ. It is (cos φ û₁ − û₂)/sin φ, with n̂ = û₁ × û₂/‖û₁ × û₂‖
    u1, u2 = np.array([1.0, 0, 0]), np.array([np.cos(1.0), np.sin(1.0), 0])
    phi = 1.0
    n = np.cross(u1, u2) / np.linalg.norm(np.cross(u1, u2))
    assert np.abs(np.cross(u1, n) - (np.cos(phi) * u1 - u2 / np.sin(phi))).max() > 0.1
    assert_allclose(np.cross(u1, n), (np.cos(phi) * u1 - u2) / np.sin(phi), atol=1e-15)


def test_every_erratum_names_a_test_that_exists():
    # docs/errata.md cites a test for each entry ("**Test:** `file::name`" or "`name`"): each must be a test
    # function of the suite, so that a citation of an erratum leads to the evidence
    import re
    from pathlib import Path

    root = Path(__file__).resolve().parents[1]
    text = (root / "docs" / "errata.md").read_text()
    cited = re.findall(r"\*\*Test:\*\* `([^`]+)`", text)
    sources = {p: p.read_text() for p in (root / "tests").rglob("test_*.py")}
    assert len(cited) >= 40
    for ref in cited:
        path, _, name = ref.rpartition("::")
        files = [root / path] if path else list(sources)
        assert any(f"def {name}(" in sources.get(f, "") for f in files), f"errata.md cites {ref}, which is no test"
