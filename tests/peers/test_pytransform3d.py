"""pytransform3d's own test vectors (dfki-ric/pytransform3d, pytransform3d/rotations/test/): its quaternions are
scalar-first (w, x, y, z) with the Hamilton product, as fgraphics's."""

import numpy as np
import pytest

from fgraphics import blending as B
from fgraphics import quaternion as Q
from peers.vectors import EXACT, Vector, close

QUATERNION = "dfki-ric/pytransform3d: pytransform3d/rotations/test/test_quaternion.py"
SLERP = "dfki-ric/pytransform3d: pytransform3d/rotations/test/test_slerp.py"

I, J, K, ONE = (np.eye(4)[i] for i in (1, 2, 3, 0))
AXIS = np.array([1.0, 2.0, 3.0]) / np.sqrt(14)


def v(file, test, name, check):
    return Vector("pytransform3d", f"{file}::{test}", name, check)


def _refused(f, match):
    def check():
        with pytest.raises(ValueError, match=match):
            f()
    return check


VECTORS = [
    *[v(QUATERNION, "test_matrix_from_quaternion_extreme_magnitudes", f"[2, -3, 4, 1] × {scale:g}",
        (lambda scale=scale: close(Q.matrix_from_quaternion(np.array([2.0, -3, 4, 1]) * scale, normalize=True),
                                   np.array([[-2, -14, 5], [-10, 5, 10], [-11, -2, -10]]) / 15, EXACT)))
      for scale in (1e-200, 1e200)],
    v(QUATERNION, "test_quaternion_hamilton", "ij = k", lambda: close(Q.multiply(I, J), K, 0)),
    v(QUATERNION, "test_quaternion_hamilton", "ijk = −1", lambda: close(Q.multiply(Q.multiply(I, J), K), -ONE, 0)),
    v(QUATERNION, "test_concatenate_quaternions_list_array", "1 · k = k",
      lambda: close(Q.multiply([1, 0, 0, 0], np.array([0, 0, 0, 1.0])), K, 0)),
    v(QUATERNION, "test_quaternion_invert", "q q* = 1 for an 8-digit unit quaternion",
      lambda: close(Q.multiply(Q.normalize([0.58183503, -0.75119889, -0.24622332, 0.19116072]),
                               Q.conjugate(Q.normalize([0.58183503, -0.75119889, -0.24622332, 0.19116072]))),
                    ONE, EXACT)),
    *[v(QUATERNION, "test_axis_angle_from_quaternion_small_angle", f"axis (1, 2, 3), angle {angle:g}",
        (lambda angle=angle: (lambda axis, theta: (close(axis, AXIS, 1e-12), close(theta, angle, 1e-12 * angle)))(
            *Q.axis_angle_from_quaternion(Q.quaternion_from_axis_angle(AXIS, angle)))))
      for angle in (1e-4, 1e-6, 1e-8, 1e-10)],
    *[v(QUATERNION, "test_axis_angle_from_quaternion_small_angle", f"compact axis-angle, angle {angle:g}",
        (lambda angle=angle: close(Q.rotation_vector_from_quaternion(Q.quaternion_from_axis_angle(AXIS, angle)),
                                   AXIS * angle, 1e-12 * angle)))
      for angle in (1e-4, 1e-6, 1e-8, 1e-10)],
    # pytransform3d gives the identity the axis (1, 0, 0); fgraphics refuses or returns NaN (conventions differ)
    v(QUATERNION, "test_conversions_matrix_quaternion", "the identity has no axis here (pytransform3d: x)",
      _refused(lambda: Q.axis_angle_from_quaternion(Q.quaternion_from_matrix(np.eye(3))), "no axis")),
    *[v(SLERP, "test_interpolate_shortest_path_same_quaternion", f"slerp(q, −q, ½) = q for q = {name}",
        (lambda q=q: close(B.slerp(q, -q, 0.5), q, EXACT)))
      for name, q in (("j", J), ("k", K), ("i", I))],
    # pytransform3d's default path between antipodal keys picks a great circle; fgraphics refuses (not unique)
    v(SLERP, "test_quaternion_slerp_antipodal_default_path", "antipodal keys without the shortest path",
      _refused(lambda: B.slerp(np.full(4, 0.5), -np.full(4, 0.5), 0.5, shortest=False), "not unique")),
    v(SLERP, "test_quaternion_slerp_antipodal_default_path", "antipodal keys, shortest path: the same rotation",
      lambda: close(B.slerp(np.full(4, 0.5), -np.full(4, 0.5), 0.5), np.full(4, 0.5), EXACT)),
]


@pytest.mark.parametrize("vector", VECTORS, ids=lambda x: x.name)
def test_pytransform3d_vector(vector):
    vector.check()
