"""``fgraphics mls`` and ``fgraphics estimate``, run as a user runs them, and their answers' properties."""


import numpy as np
import pytest
from cli_run import results, run
from hypothesis import given, settings
from hypothesis import strategies as st

pytest.importorskip("sympy")

from fgraphics.cli import sampling as homework_sampling  # noqa: E402
from fgraphics.rendering import radiometry  # noqa: E402

LIGHT = "-0.5,-0.5,1; 0,1,0; 1,0,0"  # the unit square at height 1 above the point, emitting downwards
Z_BOUND = 5.0  # |z| of a correct unbiased estimator exceeds 5 with probability 6e-7 (fixed seeds besides)




@pytest.mark.notes("def-2.1.4")
def test_mls_projects_onto_the_sphere():
    for point in ("0.1,0.2,1.3", "0.5,-0.5,0.5"):
        r = results("mls", "sphere:32,64", "--point", point, "--h", "0.2")
        p, n = np.array(r["projected"]["value"]), np.array(r["normal"]["value"])
        # the vertices lie on the unit sphere; a quadratic fit over a Gaussian of width h = 0.2 misses it by
        # O(h⁴/R³) ≈ 1.6e-3 at most (measured 2.6e-4 and 4.1e-4)
        assert abs(np.linalg.norm(p) - 1) < 1e-3
        assert abs(abs(n @ p) / np.linalg.norm(p) - 1) < 1e-3  # the normal is radial
        assert r["projection_residual"]["value"] < 1e-9  # F(F(r)) = F(r)
        assert r["distance"]["value"] == pytest.approx(np.linalg.norm(p - np.array(point.split(","), float)))
    assert run("mls", "sphere:8,16", "--point", "0,0,2", "--h", "0").returncode == 2


@pytest.mark.notes("sec-4.2.1-uniform-estimator", "sec-4.2.1-importance-estimator", "sec-4.2.1-stratified-estimator")
def test_estimators_against_their_closed_forms():
    # Lambert under a uniform sky: ∫ (ρ/π) cos θ dω = ρ; cosine sampling is then exact (zero variance)
    r = results("estimate", "cosine", "--brdf", "diffuse:0.5", "--n", "64")
    assert r["estimate"]["value"] == pytest.approx(0.5, abs=1e-15) and r["standard_error"]["value"] < 1e-15
    # L = cos θ: ∫ (ρ/π) cos² θ dω = 2ρ/3
    r = results("estimate", "uniform", "--brdf", "diffuse:0.5", "--radiance", "z", "--n", "4096", "--seed", "3")
    assert r["reference"]["value"] == pytest.approx(1 / 3, abs=1e-12) and abs(r["z"]["value"]) < Z_BOUND
    # the unit square light: (ρ/π) × Lambert's polygon irradiance
    corners = np.array([[-0.5, -0.5, 1], [0.5, -0.5, 1], [0.5, 0.5, 1], [-0.5, 0.5, 1]])
    expected = radiometry.polygon_irradiance(2.0, corners, np.zeros(3), np.array([0, 0, 1.0])) / np.pi
    for estimator in ("emitter", "mis"):
        r = results("estimate", estimator, "--light", LIGHT, "--light-radiance", "2", "--n", "4096")
        assert r["reference"]["value"] == pytest.approx(expected, rel=1e-9) and abs(r["z"]["value"]) < Z_BOUND
    r = results("estimate", "lobe", "--brdf", "lobe:0.5,20", "--wr", "0.6,0,0.8", "--n", "2048")
    assert abs(r["z"]["value"]) < Z_BOUND
    # seen from n̂ the lobe is ρ cosⁿ θ: ∫ ρ cosⁿ⁺¹ θ dω = 2πρ/(n + 2), by the vectorised cubature
    r = results("estimate", "lobe", "--brdf", "lobe:0.5,20", "--n", "256")
    assert r["reference"]["value"] == pytest.approx(np.pi / 22, rel=1e-10)
    # L = 1/√cos θ, singular at the horizon, where the cubature gives way to dblquad: ∫ (ρ/π) √cos θ dω = 4ρ/3
    r = results("estimate", "uniform", "--brdf", "diffuse:0.5", "--radiance", "1/sqrt(z)", "--n", "256")
    assert r["reference"]["value"] == pytest.approx(2 / 3, rel=1e-9)
    r = results("estimate", "stratified", "--radiance", "exp(-theta)*cos(phi)**2", "--n", "1024")
    assert abs(r["z"]["value"]) < Z_BOUND


def test_estimate_refuses_bad_configurations():
    for bad in (["stratified", "--n", "1000"],  # not a square
                ["lobe", "--n", "64"],  # the lobe estimator needs the lobe BRDF
                ["emitter", "--n", "64"],  # no light
                ["uniform", "--n", "64", "--light", LIGHT],  # a light the estimator would ignore
                ["uniform", "--n", "1"],  # one sample has no variance estimate
                ["uniform", "--n", "64", "--brdf", "diffuse:2"],  # ρ > 1 is not energy conserving
                ["uniform", "--n", "64", "--radiance", "log(z - 2)"],  # not finite
                ["uniform", "--n", "64", "--radiance", "__import__('os')"],
                ["uniform", "--n", "64", "--wr", "0,0,0"],
                ["emitter", "--n", "64", "--light", "0,0,1; 1,0,0; 2,0,0"]):  # a degenerate parallelogram
        r = run("estimate", *bad)
        assert r.returncode == 2 and r.stderr.startswith("fgraphics estimate: "), (bad, r.stderr)


@settings(max_examples=10, deadline=None)
@given(st.floats(0.05, 1.0), st.floats(-np.pi, np.pi), st.integers(0, 2**31))
def test_azimuthal_rotation_and_albedo_scaling(rho, alpha, seed):
    """For a Lambertian point, rotating the sky about n̂ leaves L_r unchanged and L_r is linear in ρ; the uniform,
    cosine and stratified estimators agree with the quadrature within their standard errors."""
    sky = "1 + z*cos(phi + {a!r})**2"
    base = homework_sampling.estimate_answer("uniform", 256, brdf="diffuse:1", radiance=sky.format(a=0.0))
    for estimator in ("uniform", "cosine", "stratified"):
        r = homework_sampling.estimate_answer(estimator, 256, brdf=f"diffuse:{rho!r}", radiance=sky.format(a=alpha),
                                              seed=seed)
        assert r["reference"]["value"] == pytest.approx(rho * base["reference"]["value"], rel=1e-9)
        assert abs(r["z"]["value"]) < Z_BOUND
