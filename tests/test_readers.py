"""How a subject's answer is read into the compared quantity (fgraphics.registry.readers): the forms a person
returns are accepted, and anything else is refused with a reason (a failing case, not a crash)."""

import numpy as np
import pytest

from fgraphics.registry import readers


@pytest.mark.notes("def-2.1.3")
def test_edges_are_read_as_a_set_in_any_order_and_orientation():
    expected = np.array([[0, 6], [3, 12]])
    for value in (np.array([[12, 3], [6, 0]]), [(3, 12), (0, 6), (6, 0)], {(6, 0), (12, 3)}, expected):
        np.testing.assert_array_equal(readers.edge_set(value), expected)
    assert readers.edge_set([]).shape == (0, 2) and readers.edge_set(np.zeros((0, 2), int)).shape == (0, 2)
    for wrong in (np.array([[0.5, 6.0]]), np.array([0, 6, 3]), "0-6"):
        with pytest.raises(ValueError, match="edges"):
            readers.edge_set(wrong)


@pytest.mark.notes("sec-2.1.3-non-manifold-vertices")
def test_indices_are_read_as_a_set_or_from_a_mask():
    for value in ([3, 0, 3], {0, 3}, np.array([True, False, False, True])):
        np.testing.assert_array_equal(readers.index_set(value), [0, 3])
    with pytest.raises(ValueError, match="indices"):
        readers.index_set(np.array([[0, 3]]))
