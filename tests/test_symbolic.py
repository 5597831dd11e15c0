"""Exact answers for curves given as formulas (fgraphics.symbolic)."""

import numpy as np
import pytest
import sympy as sp
from hypothesis import assume, given, settings
from hypothesis import strategies as st
from numpy.testing import assert_allclose
from strategies import well_conditioned

from fgraphics import curves
from fgraphics.registry.cases.curves import TrigPolyCurve
from fgraphics.symbolic import SymbolicCurve

t = sp.Symbol("t", real=True)


@pytest.mark.notes("def-1.1.1", "sec-1.1.3-curvature", "def-1.1.8")
def test_helix_exact_values():
    a = SymbolicCurve([2 * sp.cos(t), 2 * sp.sin(t), t], t).at(sp.pi / 3)
    assert a.exact["kappa"] == sp.Rational(2, 5)
    assert a.exact["tau"] == sp.Rational(1, 5)
    assert a.exact["speed"] == sp.sqrt(5)
    assert sp.simplify(a.exact["N"] - sp.Matrix([-sp.Rational(1, 2), -sp.sqrt(3) / 2, 0])) == sp.zeros(3, 1)


@pytest.mark.notes("def-1.1.8")
def test_twisted_cubic_torsion_is_three_nineteenths():
    a = SymbolicCurve(lambda u: (u, u**2, u**3)).at(1)
    assert a.exact["tau"] == sp.Rational(3, 19)
    assert a.exact["kappa"] == sp.sqrt(266) / 98


@pytest.mark.notes("def-1.1.6")
def test_signed_curvature_of_a_clockwise_circle_is_negative():
    a = SymbolicCurve([3 * sp.cos(t), -3 * sp.sin(t)], t).at(0)
    assert a.exact["kappa_s"] == -sp.Rational(1, 3)
    assert a.exact["kappa"] == sp.Rational(1, 3)
    assert "B" in a.undefined  # not a space curve


@pytest.mark.notes("def-1.1.3", "def-1.1.4")
def test_undefined_quantities_are_named():
    cusp = SymbolicCurve([t**2, t**3, 0], t).at(0)
    assert set(cusp.undefined) >= {"T", "N", "kappa", "B", "tau"} and "speed" in cusp.exact
    line = SymbolicCurve([1 + 2 * t, 3 * t, -t], t).at(sp.Rational(1, 2))
    assert line.exact["kappa"] == 0 and "N" in line.undefined and "tau" in line.undefined


@pytest.mark.notes("sec-1.1.1-arc-length")
def test_arc_length_exact_and_numeric():
    helix = SymbolicCurve([2 * sp.cos(t), 2 * sp.sin(t), t], t)
    assert sp.simplify(helix.arc_length(0, 2 * sp.pi) - 2 * sp.sqrt(5) * sp.pi) == 0
    parabola = SymbolicCurve([t, t**2], t)
    assert sp.simplify(parabola.arc_length(0, 1) - (sp.asinh(2) / 4 + sp.sqrt(5) / 2)) == 0


def test_bad_curves():
    with pytest.raises(ValueError, match="sympy symbol"):
        SymbolicCurve(lambda u: (np.cos(u), np.sin(u)))
    with pytest.raises(ValueError, match="ambiguous"):
        SymbolicCurve([sp.Symbol("a") * t, t])
    with pytest.raises(ValueError, match="at least 2"):
        SymbolicCurve([t], t)
    with pytest.raises(ValueError, match="order"):
        SymbolicCurve([t, t], t).derivative(-1)


polynomial_curves = st.lists(st.tuples(*[st.integers(-8, 8)] * 3), min_size=4, max_size=4)


@pytest.mark.notes("def-1.1.1")
@settings(max_examples=15)
@given(polynomial_curves, st.integers(-4, 4))
def test_exact_answers_agree_with_the_float_reference(coefficients, t_quarters):
    # a cubic with coefficients in ¼ℤ at t ∈ ¼ℤ: every answer is algebraic, so sympy simplifies it quickly
    c = TrigPolyCurve("cubic", tuple(tuple(x / 4 for x in row) for row in coefficients))
    t0 = t_quarters / 4
    d = tuple(c.derivative(t0, r) for r in (1, 2, 3))
    assume(well_conditioned(d[0], d[1], min_sine=1e-2))
    exact = SymbolicCurve(c.sympy(t), t)
    assert_allclose(np.stack(exact.derivatives(t0)), np.stack(d), rtol=1e-15, atol=1e-15)
    a = exact.at(sp.Rational(t_quarters, 4)).numeric()
    f = curves.frenet_frame(*d)
    # the float reference is exact up to rounding of the closed forms, conditioned by sin∠(γ', γ'') ≥ 1e-2
    assert_allclose([a["kappa"], a["tau"]], [f.kappa, f.tau], rtol=1e-9, atol=1e-12)
    assert_allclose(a["B"], f.B, atol=1e-10)
