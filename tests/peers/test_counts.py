"""The peers' vectors as a whole: at least 100 of them from at least 6 projects, each naming where it comes from."""

from peers import (
    test_libigl,
    test_mitsuba,
    test_numpy_quaternion,
    test_opencv,
    test_pytransform3d,
    test_scipy,
)

MODULES = (test_scipy, test_pytransform3d, test_opencv, test_numpy_quaternion, test_mitsuba, test_libigl)


def test_at_least_100_vectors_from_at_least_6_peers_each_with_its_source():
    vectors = [x for m in MODULES for x in m.VECTORS]
    assert len(vectors) >= 100 and len({x.peer for x in vectors}) >= 6
    assert all(": " in x.source and "::" in x.source for x in vectors)  # "owner/repo: path::test"
