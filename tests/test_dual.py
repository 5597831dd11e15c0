"""§3.4.1 dual numbers: arithmetic, inverse, lifted functions as exact forward-mode derivatives."""

import numpy as np
import pytest
from hypothesis import assume, given
from hypothesis import strategies as st
from numpy.testing import assert_allclose

from fgraphics import dual as D

reals = st.floats(-5, 5, allow_nan=False)
duals = st.tuples(reals, reals).map(lambda ab: D.Dual(*ab))


@pytest.mark.notes("def-3.4.1")
def test_epsilon_squares_to_zero_and_products():
    e = D.Dual(0.0, 1.0)
    assert (e * e).parts() == (0.0, 0.0)
    assert (D.Dual(2.0, 1.0) * D.Dual(3.0, 4.0)).parts() == (6.0, 11.0)
    assert (D.Dual(2.0, 1.0) + 3).parts() == (5.0, 1.0)
    assert (2 - D.Dual(2.0, 1.0)).parts() == (0.0, -1.0)


@pytest.mark.notes("def-3.4.2")
def test_inverse_closed_form_and_zero_real_part():
    assert D.inverse(D.Dual(2.0, 1.0)).parts() == (0.5, -0.25)
    with pytest.raises(ValueError, match="zero real part has no inverse"):
        D.inverse(D.Dual(0.0, 3.0))
    with pytest.raises(ValueError, match="zero real part"):
        1 / D.Dual(0.0, 1.0)


@pytest.mark.notes("def-3.4.1")
@given(duals, duals, duals)
def test_ring_axioms(x, y, z):
    def close(u, w):
        assert_allclose(u.parts(), w.parts(), rtol=1e-12, atol=1e-12)

    close(x * y, y * x)
    close((x * y) * z, x * (y * z))
    close(x * (y + z), x * y + x * z)


@pytest.mark.notes("def-3.4.2")
@given(duals)
def test_inverse_times_itself_is_one(x):
    assume(abs(x.a) > 1e-3)
    assert_allclose((x * D.inverse(x)).parts(), (1.0, 0.0), atol=1e-10)


@pytest.mark.notes("sec-3.4.1-dual-functions")
@pytest.mark.parametrize("f, df, x", [
    (D.sin, np.cos, 0.7), (D.cos, lambda a: -np.sin(a), 0.7), (D.exp, np.exp, -1.2),
    (D.log, lambda a: 1 / a, 2.5), (D.sqrt, lambda a: 0.5 / np.sqrt(a), 3.0),
    (D.tan, lambda a: 1 / np.cos(a) ** 2, 0.4), (lambda d: D.power(d, -1.5), lambda a: -1.5 * a**-2.5, 2.0),
])
def test_lifted_functions_carry_the_derivative(f, df, x):
    # f(a + εb) = f(a) + ε b f'(a): the dual part is b·f'(a) exactly
    out = f(D.Dual(x, 3.0))
    assert out.b == pytest.approx(3.0 * df(x), rel=1e-15)


@pytest.mark.notes("sec-3.4.1-dual-functions")
@given(st.floats(0.1, 3.0))
def test_chain_rule_against_central_differences(x):
    # d/dx e^{sin x}·√x·x^{1.5} — forward mode is exact; a central difference agrees to O(h²)
    def f(t):
        return D.exp(D.sin(t)) * D.sqrt(t) * t**1.5

    def g(t):
        return np.exp(np.sin(t)) * np.sqrt(t) * t**1.5

    h = 1e-5
    assert D.derivative(f, x) == pytest.approx((g(x + h) - g(x - h)) / (2 * h), rel=1e-7)


@pytest.mark.notes("sec-3.4.1-dual-functions")
def test_forward_mode_differentiates_the_curve_module_inputs():
    # the derivative arrays of a helix from its position by dual numbers: γ'(t) = (−2 sin t, 2 cos t, 1)
    t = np.linspace(-1, 1, 5)
    gx = D.derivative(lambda u: 2 * D.cos(u), t)
    gy = D.derivative(lambda u: 2 * D.sin(u), t)
    gz = D.derivative(lambda u: u, t)
    assert_allclose(np.stack([gx, gy, gz], -1), np.stack([-2 * np.sin(t), 2 * np.cos(t), np.ones_like(t)], -1))


@pytest.mark.parametrize("call, message", [
    (lambda: D.log(D.Dual(-1.0, 1.0)), "positive real part"),
    (lambda: D.sqrt(D.Dual(0.0, 1.0)), "positive real part"),
    (lambda: D.power(D.Dual(-2.0, 1.0), 0.5), "positive real part"),
    (lambda: D.Dual(np.nan, 1.0), "a: expected finite values"),
    (lambda: D.exp(D.Dual(1000.0, 1.0)), "overflows"),
    (lambda: D.derivative(lambda u: 1.0, 0.5), "returning a Dual"),
])
def test_bad_input(call, message):
    with pytest.raises(ValueError, match=message):
        call()


def test_power_integer_cases():
    assert D.power(D.Dual(0.0, 1.0), 2).parts() == (0.0, 0.0)
    assert D.power(D.Dual(-2.0, 1.0), 3).parts() == (-8.0, 12.0)
    assert D.power(D.Dual(5.0, 1.0), 0).parts() == (1.0, 0.0)
