"""§3.2 animation curves: keys interpolated, C¹ joins checked, constant speed, keyframed rotations."""

import numpy as np
import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st
from numpy.testing import assert_allclose

from fgraphics import quaternion as Q
from fgraphics import splines as S
from fgraphics.curves import ArcLengthParameterization

keys = st.integers(3, 7).flatmap(lambda k: st.lists(st.tuples(*[st.floats(-3, 3)] * 3), min_size=k, max_size=k)
                                  ).map(np.array)


@pytest.mark.notes("sec-3.2-bezier-curves")
def test_cubic_bezier_closed_form():
    P = np.array([[0.0, 0], [1, 2], [3, 2], [4, 0]])
    # B(½) = (P0 + 3P1 + 3P2 + P3)/8, B'(0) = 3(P1 − P0), B'(1) = 3(P3 − P2)
    assert_allclose(S.bezier(P, 0.5), (P[0] + 3 * P[1] + 3 * P[2] + P[3]) / 8)
    assert_allclose(S.bezier_derivative(P, [0.0, 1.0]), [3 * (P[1] - P[0]), 3 * (P[3] - P[2])])


@pytest.mark.notes("def-3.2.1")
@given(keys)
def test_catmull_rom_interpolates_the_keys_and_is_c1(Qk):
    K = len(Qk)
    assert_allclose(S.catmull_rom(Qk, np.arange(K, dtype=float)), Qk, atol=1e-12)
    gap, jump = S.c1_jumps(S.catmull_rom_segments(Qk))
    assert np.all(gap < 1e-12) and np.all(jump < 1e-11)
    # the derivative from both sides of each interior key agrees with a central difference
    u = np.arange(1, K - 1, dtype=float)
    h = 1e-6
    fd = (S.catmull_rom(Qk, u + h) - S.catmull_rom(Qk, u - h)) / (2 * h)
    assert_allclose(S.catmull_rom_derivative(Qk, u), fd, atol=1e-6 * (1 + np.abs(Qk).max()))


@pytest.mark.notes("def-3.2.1")
def test_c1_check_detects_a_kink():
    seg = np.array([[[0.0, 0], [1, 0], [2, 0], [3, 0]], [[3.0, 0], [3, 1], [3, 2], [3, 3]]])  # a right angle
    gap, jump = S.c1_jumps(seg)
    assert gap[0] == 0 and jump[0] == pytest.approx(3 * np.sqrt(2))


@pytest.mark.notes("def-3.2.1")
@settings(max_examples=20)  # not the profile's 60: 2001 samples and a 64-panel arc length cost 1 s an example
@given(keys)
def test_constant_speed_samples_are_equally_spaced_in_arc_length(Qk):
    derivative = S.catmull_rom_derivative
    speeds = np.linalg.norm(derivative(Qk, np.linspace(0, len(Qk) - 1, 4001)), axis=-1)
    # near a stop (repeated or back-tracking keys) the curve turns back within one step and chords undercut arcs
    assume(speeds.min() > 0.05 * speeds.mean())
    # many samples: consecutive chords equal the arc-length step up to O(κ²h³), and their sum is the length
    pts = S.constant_speed_samples(Qk, 2001)
    chords = np.linalg.norm(np.diff(pts, axis=0), axis=-1)
    length = ArcLengthParameterization(lambda u: derivative(Qk, np.clip(u, 0, len(Qk) - 1)), 0.0,
                                       len(Qk) - 1.0, panels=64).length
    step = length / 2000
    assert np.all(chords <= step * (1 + 1e-9))  # a chord never exceeds its arc
    # chords fall short of arcs only by κ²h²/24 where the curve turns sharply: almost all are equal to the step
    assert np.mean(np.abs(chords / step - 1) < 1e-4) > 0.95
    assert chords.sum() == pytest.approx(length, rel=1e-3)


@pytest.mark.notes("sec-3.2-keyframed-rotations")
def test_keyframed_rotations_hit_the_keys_and_slerp_between():
    R = np.stack([Q.quaternion_from_axis_angle([0, 0, 1.0], a) for a in (0.0, 1.0, 2.5)])
    times = np.array([0.0, 2.0, 3.0])
    assert_allclose(S.keyframed_rotation(times, R, times), R, atol=1e-15)
    assert_allclose(S.keyframed_rotation(times, R, 1.0), Q.quaternion_from_axis_angle([0, 0, 1.0], 0.5), atol=1e-15)
    assert_allclose(S.keyframed_rotation(times, R, 2.5), Q.quaternion_from_axis_angle([0, 0, 1.0], 1.75), atol=1e-15)


@pytest.mark.parametrize("call, message", [
    (lambda: S.bezier([[0.0, 0]], 0.5), "k ≥ 2"),
    (lambda: S.bezier([[0.0, 0], [1, 1]], 1.5), r"t: expected values in \[0, 1\]"),
    (lambda: S.catmull_rom([[0.0], [1.0]], 2.0), r"u: expected values in \[0, 1\]"),
    (lambda: S.c1_jumps(np.zeros((1, 4, 2))), "S ≥ 2"),
    (lambda: S.constant_speed_samples([[0.0], [1.0]], 1), "count"),
    (lambda: S.keyframed_rotation([0.0, 0.0], np.eye(4)[:2], 0.0), "strictly increasing"),
    (lambda: S.keyframed_rotation([0.0, 1.0], np.eye(4)[:2], 2.0), "t: expected values"),
])
def test_bad_input(call, message):
    with pytest.raises(ValueError, match=message):
        call()


@pytest.mark.notes("def-3.2.1")
@settings(max_examples=4, deadline=None)  # each example tabulates two arc-length functions (~0.5 s)
@given(st.integers(0, 100), st.integers(-300, 300))
def test_constant_speed_samples_scale_with_the_keys(seed, e):
    keys = np.random.default_rng(seed).normal(size=(5, 3))
    s = 10.0**e
    assert_allclose(S.constant_speed_samples(keys * s, 7) / s, S.constant_speed_samples(keys, 7), atol=1e-12)
