"""The drjit fast paths: the backend guard, the fallback, and agreement with the reference."""

import os
import subprocess
import sys
import warnings
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from numpy.testing import assert_allclose
from strategies import curves as curve_strategy
from strategies import jet

from fgraphics import curves, fast
from fgraphics.fast import curves as fast_curves

needs_backend = pytest.mark.skipif(not fast.available()[0], reason=f"no drjit backend: {fast.available()[1]}")


@pytest.fixture
def fresh_backend():
    fast.backend.cache_clear()
    yield
    fast.backend.cache_clear()


def test_available_gives_a_reason():
    ok, why = fast.available()
    assert isinstance(ok, bool) and why


def test_switched_off_falls_back_with_a_warning(monkeypatch, fresh_backend):
    monkeypatch.setenv("FGRAPHICS_FAST", "0")
    d = jet(__import__("fgraphics.registry.cases.curves", fromlist=["helix"]).helix(2.0, 1.0), np.linspace(0, 1, 5))
    with pytest.warns(fast.FastPathUnavailable, match="FGRAPHICS_FAST=0"):
        f = fast_curves.frenet_frame(*d)
    assert_allclose(f.kappa, 0.4)


@pytest.mark.parametrize("wanted, cuda_present, expected", [
    ("auto", True, "cuda"), ("auto", False, "llvm"), ("llvm", True, "llvm"), ("cuda", True, "cuda"),
    ("cuda", False, None), ("metal", True, None)])
def test_the_backend_is_cuda_where_a_device_is_present_unless_another_is_asked_for(monkeypatch, fresh_backend,
                                                                                     wanted, cuda_present, expected):
    drjit = pytest.importorskip("drjit")
    if not fast.available()[0]:
        pytest.skip("no usable LLVM backend to fall back on")
    fast.backend.cache_clear()
    real = drjit.has_backend
    monkeypatch.setattr(drjit, "has_backend", lambda b: cuda_present if b == drjit.JitBackend.CUDA else real(b))
    monkeypatch.setenv("FGRAPHICS_BACKEND", wanted)
    b = fast.backend()
    assert b.name == expected
    if expected is None:
        assert ("no CUDA device" if wanted == "cuda" else "expected one of") in b.reason


def test_llvm_15_is_refused_before_any_kernel(monkeypatch, fresh_backend):
    # libLLVM 15 passes drjit's own initialisation and aborts at the first kernel: the guard reads the version
    drjit_detail = pytest.importorskip("drjit.detail")
    drjit = pytest.importorskip("drjit")
    monkeypatch.setattr(drjit, "has_backend", lambda b: b == drjit.JitBackend.LLVM)
    monkeypatch.setattr(drjit_detail, "llvm_version", lambda: (15, 0, 6))
    b = fast.backend()
    assert not b and "libLLVM 15.0.6" in b.reason and "16+" in b.reason


LLVM15 = Path("/usr/lib/x86_64-linux-gnu/libLLVM-15.so.1")


@pytest.mark.may_skip("exercises the guard against Debian's libLLVM 15 where that library is installed")
@pytest.mark.skipif(not LLVM15.exists(), reason="no libLLVM 15 on this machine")
def test_a_real_llvm_15_does_not_kill_the_process():
    # the process must survive and answer from the reference (drjit with LLVM 15 aborts on fminimum kernels)
    pytest.importorskip("drjit")
    code = ("import warnings, numpy as np\n"
            "from fgraphics.fast import curves\n"
            "with warnings.catch_warnings(record=True) as w:\n"
            "    warnings.simplefilter('always')\n"
            "    k = curves.curvature(np.array([[0.0, 2.0, 1.0]]), np.array([[-2.0, 0.0, 0.0]]))\n"
            "print(round(float(k[0]), 12), w[0].category.__name__)\n")
    env = dict(os.environ, DRJIT_LIBLLVM_PATH=str(LLVM15))
    p = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True, timeout=120)
    assert p.returncode == 0, p.stderr
    assert p.stdout.split() == ["0.4", "FastPathUnavailable"]


@needs_backend
@settings(max_examples=20)
@given(st.lists(curve_strategy(), min_size=1, max_size=3), st.integers(1, 50))
def test_fast_frame_agrees_with_the_reference(cs, m):
    t = np.linspace(-1, 1, m)
    d = [np.concatenate(x) for x in zip(*(jet(c, t) for c in cs))]
    ref = curves.frenet_frame(*d, undefined="nan")
    got = fast_curves.frenet_frame(*d, undefined="nan")
    # conditioning as the reference; the kernels differ from numpy only in operation order and FMA
    # τ = (γ' × γ'')·γ'''/‖γ' × γ''‖² loses ε‖γ'''‖/‖γ''⊥‖ relative: compare where that is small
    scale = np.linalg.norm(d[1], axis=-1) + np.linalg.norm(d[2], axis=-1)
    good = np.isfinite(ref.tau) & (ref.kappa * ref.speed**2 > 1e-6 * scale)
    for a, b in zip(got, ref):
        assert_allclose(a[good], b[good], rtol=1e-9, atol=1e-9)
        assert np.array_equal(np.isnan(a[~good]), np.isnan(b[~good])) or not np.any(~good)


@needs_backend
def test_fast_paths_raise_the_reference_errors():
    with pytest.raises(ValueError, match=r"zero speed.*at t = 0\.0"):
        fast_curves.unit_tangent([0.0, 0.0, 0.0], t=0.0)
    with pytest.raises(ValueError, match="zero curvature"):
        fast_curves.torsion([1.0, 0, 0], [2.0, 0, 0], [0, 0, 1.0])
    with pytest.raises(ValueError, match="expected finite values"):
        fast_curves.curvature([np.nan, 0, 0], [0, 1.0, 0])
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        assert fast_curves.speed([3.0, 4.0, 0.0]) == pytest.approx(5.0)


# ------------------------------------------------------------------------------------------------ quaternions

from fgraphics import quaternion as Q  # noqa: E402
from fgraphics.fast import quaternion as fast_q  # noqa: E402


@needs_backend
@settings(max_examples=20)
@given(st.integers(1, 200), st.integers(0, 2**32 - 1))
def test_fast_quaternion_kernels_agree_with_the_reference(m, seed):
    rng = np.random.default_rng(seed)
    q = rng.normal(size=(m, 4))
    q /= np.linalg.norm(q, axis=-1, keepdims=True)
    p, vec = rng.normal(size=(m, 4)), rng.normal(size=(m, 3))
    assert_allclose(fast_q.multiply(p, q), Q.multiply(p, q), rtol=1e-14, atol=1e-14)
    assert_allclose(fast_q.rotate(q, vec), Q.rotate(q, vec), rtol=1e-14, atol=1e-14)
    # float32: a handful of operations at ε₃₂ = 6e-8 on values of size ~|v| ≤ 5
    assert_allclose(fast_q.rotate(q, vec, precision="float32"), Q.rotate(q, vec), atol=5e-6)
    assert_allclose(fast_q.multiply(p, q, precision="float32"), Q.multiply(p, q), atol=5e-6)
    assert_allclose(fast_q.rotate(3 * q, vec, normalize=True), Q.rotate(q, vec), rtol=1e-14, atol=1e-14)


@needs_backend
def test_fast_quaternion_paths_raise_the_reference_errors():
    with pytest.raises(ValueError, match="q: expected unit norm"):
        fast_q.rotate([1.0, 1, 0, 0], [1.0, 0, 0])
    with pytest.raises(ValueError, match="q: expected unit norm"):
        fast_q.rotate([1.0, 1e-4, 0, 0], [1.0, 0, 0], precision="float32")  # |q| − 1 = 5e-9
    with pytest.raises(ValueError, match="p: expected finite values"):
        fast_q.multiply([np.nan, 0, 0, 0], [1.0, 0, 0, 0])
    with pytest.raises(ValueError, match="zero quaternion"):
        fast_q.rotate([0.0, 0, 0, 0], [1.0, 0, 0], normalize=True)
    with pytest.raises(ValueError, match="precision"):
        fast_q.rotate([1.0, 0, 0, 0], [1.0, 0, 0], precision="half")
    assert fast_q.rotate([1.0, 0, 0, 0], [[1.0, 2, 3]] * 4).shape == (4, 3)


# ------------------------------------------------------------------------------------------- dual quaternions

from fgraphics import dualquat as DQ  # noqa: E402
from fgraphics.fast import dualquat as fast_dq  # noqa: E402


@needs_backend
@settings(max_examples=20)
@given(st.integers(1, 200), st.integers(0, 2**32 - 1))
def test_fast_dualquat_transform_agrees_with_the_reference(m, seed):
    rng = np.random.default_rng(seed)
    r = rng.normal(size=(m, 4))
    r /= np.linalg.norm(r, axis=-1, keepdims=True)
    s = DQ.dualquat_from_rotation_translation(r, rng.normal(size=(m, 3)))
    x = rng.normal(size=(m, 3))
    assert_allclose(fast_dq.transform(s, x), DQ.transform(s, x), rtol=1e-13, atol=1e-13)
    # float32: ~10 float32 operations on values of size ≤ ~10
    assert_allclose(fast_dq.transform(s, x, precision="float32"), DQ.transform(s, x), atol=2e-5)


@needs_backend
def test_fast_dualquat_paths_raise_the_reference_errors():
    with pytest.raises(ValueError, match="not a unit dual quaternion"):
        fast_dq.transform([1.0, 0, 0, 0, 1, 0, 0, 0], [0, 0, 0.0])
    with pytest.raises(ValueError, match="expected unit norm"):
        fast_dq.transform([2.0, 0, 0, 0, 0, 0, 0, 0], [0, 0, 0.0], precision="float32")
    with pytest.raises(ValueError, match=r"expected shape \(\.\.\., 8\)"):
        fast_dq.transform([1.0, 0, 0, 0], [0, 0, 0.0])


@needs_backend
@settings(max_examples=20)
@given(st.integers(1, 100), st.integers(0, 2**32 - 1), st.floats(1e-15, 1e-3))
def test_fast_exp_log_agree_including_near_the_identity(m, seed, tiny):
    rng = np.random.default_rng(seed)
    q = rng.normal(size=(m, 4))
    q[0] = [1.0, tiny, -tiny, 0.5 * tiny]  # the series branch
    assert_allclose(fast_q.exp(q), Q.exp(q), rtol=1e-13, atol=1e-13 * np.abs(Q.exp(q)).max())
    assert_allclose(fast_q.log(q), Q.log(q), rtol=1e-13, atol=1e-13)
    assert_allclose(fast_q.log(q, precision="float32"), Q.log(q), atol=1e-5 * (1 + np.abs(Q.log(q)).max()))
    with pytest.raises(ValueError, match="negative real"):
        fast_q.log([-3.0, 0, 0, 0])


# ------------------------------------------------------------------------------------------------ blending

from fgraphics import blending as BL  # noqa: E402
from fgraphics.fast import blending as fast_bl  # noqa: E402


@needs_backend
@settings(max_examples=15)
@given(st.integers(1, 200), st.integers(1, 6), st.integers(0, 2**32 - 1))
def test_fast_blending_agrees_with_the_reference(m, bones, seed):
    rng = np.random.default_rng(seed)
    r1, r2 = (Q.normalize(rng.normal(size=(m, 4))) for _ in range(2))
    r2[0] = r1[0]  # identical keys: the series branch
    tau = rng.random(m)
    assert_allclose(fast_bl.slerp(r1, r2, tau), BL.slerp(r1, r2, tau), atol=1e-13)
    S = DQ.dualquat_from_rotation_translation(Q.normalize(rng.normal(size=(bones, 4))), rng.normal(size=(bones, 3)))
    W = rng.random((m, bones))
    W /= W.sum(axis=1, keepdims=True)
    V = rng.normal(size=(m, 3))
    assert_allclose(fast_bl.dual_quaternion_skinning(V, W, S), BL.dual_quaternion_skinning(V, W, S), atol=1e-12)


@needs_backend
def test_fast_skinning_reuses_its_kernel_for_a_new_pose():
    # the bones are kernel parameters, not constants baked into the program: a new pose is a cache hit
    import drjit as dr

    rng = np.random.default_rng(7)
    V, W = rng.normal(size=(50, 3)), rng.dirichlet(np.ones(3), 50)

    def pose():
        return DQ.dualquat_from_rotation_translation(Q.normalize(rng.normal(size=(3, 4))), rng.normal(size=(3, 3)))

    fast_bl.dual_quaternion_skinning(V, W, pose())
    dr.set_flag(dr.JitFlag.KernelHistory, True)
    try:
        dr.kernel_history()  # clears it
        S = pose()
        assert_allclose(fast_bl.dual_quaternion_skinning(V, W, S), BL.dual_quaternion_skinning(V, W, S), atol=1e-12)
        compiled = [k for k in dr.kernel_history() if k["type"] == dr.KernelType.JIT]
    finally:
        dr.set_flag(dr.JitFlag.KernelHistory, False)
    assert compiled and all(k["cache_hit"] for k in compiled)


@needs_backend
def test_fast_blending_raises_the_reference_errors():
    with pytest.raises(ValueError, match="summing to 1"):
        fast_bl.dual_quaternion_skinning(np.zeros((2, 3)), np.ones((2, 2)), np.tile(np.eye(8)[0], (2, 1)))
    with pytest.raises(ValueError, match=r"tau: expected values in \[0, 1\]"):
        fast_bl.slerp([1.0, 0, 0, 0], [1.0, 0, 0, 0], 2.0)


@needs_backend
@settings(max_examples=15)
@given(st.integers(1, 100), st.integers(0, 2**32 - 1), st.floats(1e-12, 1e-3))
def test_fast_dualquat_exp_log_agree_including_near_the_identity(m, seed, tiny):
    rng = np.random.default_rng(seed)
    s = DQ.dualquat_from_rotation_translation(Q.normalize(rng.normal(size=(m, 4))), rng.normal(size=(m, 3)))
    s[0] = DQ.dualquat_from_rotation_translation(Q.quaternion_from_axis_angle([1.0, 2, 3], tiny), [0.5, 0, 1])
    s = np.where(s[:, :1] < 0, -s, s)
    assert_allclose(fast_dq.log(s), DQ.log(s), atol=1e-12)
    g = rng.normal(size=(m, 8))
    assert_allclose(fast_dq.exp(g), DQ.exp(g), rtol=1e-13, atol=1e-13 * np.abs(DQ.exp(g)).max())
    with pytest.raises(ValueError, match="negative real"):
        fast_dq.log(np.r_[-1.0, 0, 0, 0, 0, 0, 0, 0])
