"""Parameterised curves (Def 2.1.2): sampling, the closest parameter, the membership test."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from numpy.testing import assert_allclose

from fgraphics import parametric as P

R = 2.0
CIRCLE = (lambda t: R * np.stack([np.cos(t), np.sin(t)], -1), lambda t: R * np.stack([-np.sin(t), np.cos(t)], -1),
          lambda t: -R * np.stack([np.cos(t), np.sin(t)], -1))
PARABOLA = (lambda t: np.stack([t, t * t], -1), lambda t: np.stack([np.ones_like(t), 2 * t], -1),
            lambda t: np.stack([np.zeros_like(t), np.full_like(t, 2.0)], -1))


@pytest.mark.notes("def-2.1.2")
def test_circle_closed_form_and_membership():
    # the nearest point of the circle to x is R x/‖x‖: t* is the polar angle, the distance |‖x‖ − R|
    x = np.array([[3.0, 4.0], [0.1, -0.2], [-1.0, 0.0]])
    t, d = P.closest_parameter(*CIRCLE, x, (0.0, 2 * np.pi))
    assert_allclose(d, np.abs(np.linalg.norm(x, axis=1) - R), atol=1e-14)
    assert_allclose(np.cos(t), x[:, 0] / np.linalg.norm(x, axis=1), atol=1e-14)
    # on a quarter arc the point (−1, 0) is closest to the end (0, 2) at t = π/2
    t, d = P.closest_parameter(*CIRCLE, [-1.0, 0.0], (0.0, np.pi / 2))
    assert t == pytest.approx(np.pi / 2) and d == pytest.approx(np.sqrt(5))
    assert P.on_curve(*CIRCLE, [[0.0, 2.0], [0.0, 2.001]], (0.0, 2 * np.pi)).tolist() == [True, False]
    t, pts = P.sample_curve(CIRCLE[0], (0.0, np.pi), 5)
    assert_allclose(pts[2], [0.0, 2.0], atol=1e-15)
    assert t[-1] == np.pi


@pytest.mark.notes("def-2.1.2")
@settings(max_examples=50, deadline=None)
@given(st.floats(-1.4, 1.4), st.floats(0.0, 0.5))
def test_points_off_a_convex_curve_along_its_outer_normal_find_their_foot(t0, delta):
    # the parabola is convex: it lies on one side of its tangent at t0, so a point δ along the outer normal is
    # at distance δ from γ(t0) and farther from every other point of the curve
    normal = np.array([2 * t0, -1.0]) / np.hypot(2 * t0, 1.0)  # away from the centre of curvature
    x = np.array([t0, t0 * t0]) + delta * normal
    t, d = P.closest_parameter(*PARABOLA, x, (-1.5, 1.5))
    assert t == pytest.approx(t0, abs=1e-9) and d == pytest.approx(delta, abs=1e-12)


@pytest.mark.notes("def-2.1.2")
def test_bad_curves_and_points():
    with pytest.raises(ValueError, match="domain"):
        P.closest_parameter(*PARABOLA, [0.0, 0.0], (1.0, 1.0))
    with pytest.raises(ValueError, match="coordinates"):
        P.closest_parameter(*PARABOLA, [0.0, 0.0, 0.0], (0.0, 1.0))
    with pytest.raises(ValueError, match="points"):
        P.closest_parameter(*PARABOLA, [np.nan, 0.0], (0.0, 1.0))
    with pytest.raises(ValueError, match="gamma"):
        P.closest_parameter(lambda t: t, *PARABOLA[1:], [0.0, 0.0], (0.0, 1.0))
    with pytest.raises(ValueError, match="n:"):
        P.sample_curve(PARABOLA[0], (0.0, 1.0), 1)
