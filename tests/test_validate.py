"""Layer 0 input checks: messages name the argument, the expectation and what was given."""

import numpy as np
import pytest

from fgraphics import _validate as v


def test_vectors_accepts_and_converts():
    a = v.vectors([[1, 2, 3]], "p")
    assert a.dtype == np.float64 and a.shape == (1, 3)
    assert v.vectors([1.0, 2.0], "p", (2, 3)).shape == (2,)


@pytest.mark.parametrize(
    "call, message",
    [
        (lambda: v.vectors([1.0, 2.0], "p"), r"p: expected shape \(\.\.\., 3\), got shape \(2,\)"),
        (lambda: v.vectors(1.0, "p"), r"got shape \(\)"),
        (lambda: v.vectors([np.nan, 0, 0], "p"), r"p: expected finite values, got nan at index \(0,\)"),
        (lambda: v.vectors([[0, 0, 0], [0, np.inf, 0]], "p"), r"at index \(1, 1\)"),
        (lambda: v.vectors(["a", "b", "c"], "p"), "p: expected a real numeric array"),
        (lambda: v.faces([[0, 1]], "F"), r"F: expected shape \(n, 3\)"),
        (lambda: v.faces([[0, 1, 5]], "F", 3), r"F: vertex indices must lie in \[0, 3\)"),
        (lambda: v.faces([[0, 1, 1.5]], "F"), "integer vertex indices"),
        (lambda: v.unit_vectors([1.0, 1.0, 0.0], "n"), "n: expected unit norm"),
        (lambda: v.positive_scalar(0.0, "R"), "R: expected a positive number, got 0.0"),
        (lambda: v.finite_scalar(np.nan, "a"), "a: expected a finite number"),
        (lambda: v.finite_scalar([1.0, 2.0], "a"), "a: expected a real number"),
        (lambda: v.finite_scalar(True, "a"), "a: expected a real number"),
        (lambda: v.same_leading_shape(a=np.zeros((2, 3)), b=np.zeros((3, 3))), r"b: expected the same shape as a"),
    ],
)
def test_messages(call, message):
    with pytest.raises(ValueError, match=message):
        call()


def test_nonzero_where_names_the_parameter():
    with pytest.raises(ValueError, match=r"bad at t = 0\.5"):
        v.nonzero_where(np.array([True, False]), "bad", t=np.array([0.0, 0.5]))
    v.nonzero_where(np.array([True, True]), "never raised")
