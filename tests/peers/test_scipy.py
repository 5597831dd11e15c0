"""scipy's own rotation test vectors (scipy/scipy, scipy/spatial/transform/tests/test_rotation.py), converted from
scipy's scalar-last (x, y, z, w) quaternions to fgraphics's scalar-first ones."""

import numpy as np
import pytest

from fgraphics import icp
from fgraphics import quaternion as Q
from peers.vectors import ALMOST_EQUAL, EXACT, SEVEN_DIGITS, Vector, close, euler, wxyz

FILE = "scipy/scipy: scipy/spatial/transform/tests/test_rotation.py"


def v(test, name, check):
    return Vector("scipy", f"{FILE}::{test}", name, check)


def _matrix(q_xyzw, expected, atol=EXACT):
    return lambda: close(Q.matrix_from_quaternion(wxyz(q_xyzw), normalize=True), expected, atol)


def _from_rotvec(r, q_xyzw, atol=SEVEN_DIGITS):
    return lambda: close(Q.quaternion_from_rotation_vector(r), wxyz(q_xyzw), atol)


def _scipy_round_trip():
    # the conversion itself, against scipy's own scalar_first option
    from scipy.spatial.transform import Rotation

    q = np.random.default_rng(0).normal(size=(5, 4))
    close(wxyz(Rotation.from_quat(q).as_quat()), Rotation.from_quat(q).as_quat(scalar_first=True), 0)


_MATRIX_312 = {  # test_from_euler_intrinsic_rotation_312, extrinsic_312, intrinsic_313, extrinsic_313
    "ZXY": [[[0.3061862, -0.2500000, 0.9185587], [0.8838835, 0.4330127, -0.1767767],
             [-0.3535534, 0.8660254, 0.3535534]],
            [[0.5334936, -0.2500000, 0.8080127], [0.8080127, 0.4330127, -0.3995191],
             [-0.2500000, 0.8660254, 0.4330127]],
            [[0.0473672, -0.6123725, 0.7891491], [0.6597396, 0.6123725, 0.4355958],
             [-0.7500000, 0.5000000, 0.4330127]]],
    "ZXZ": [[[0.43559574, -0.78914913, 0.4330127], [0.65973961, -0.04736717, -0.750000],
             [0.61237244, 0.61237244, 0.500000]],
            [[0.6250000, -0.64951905, 0.4330127], [0.64951905, 0.1250000, -0.750000],
             [0.4330127, 0.750000, 0.500000]],
            [[-0.1767767, -0.91855865, 0.35355339], [0.88388348, -0.30618622, -0.35355339],
             [0.4330127, 0.25000000, 0.8660254]]],
    "zxy": [[[0.91855865, 0.1767767, 0.35355339], [0.25000000, 0.4330127, -0.8660254],
             [-0.30618622, 0.88388348, 0.35355339]],
            [[0.96650635, -0.0580127, 0.2500000], [0.25000000, 0.4330127, -0.8660254],
             [-0.0580127, 0.89951905, 0.4330127]],
            [[0.65973961, -0.04736717, 0.7500000], [0.61237244, 0.61237244, -0.5000000],
             [-0.43559574, 0.78914913, 0.4330127]]],
    "zxz": [[[0.43559574, -0.65973961, 0.61237244], [0.78914913, -0.04736717, -0.61237244],
             [0.4330127, 0.75000000, 0.500000]],
            [[0.62500000, -0.64951905, 0.4330127], [0.64951905, 0.12500000, -0.750000],
             [0.4330127, 0.75000000, 0.500000]],
            [[-0.1767767, -0.88388348, 0.4330127], [0.91855865, -0.30618622, -0.250000],
             [0.35355339, 0.35355339, 0.8660254]]],
}
_ANGLES = [[30, 60, 45], [30, 60, 30], [45, 30, 60]]

MATRIX_Z90 = [[0, -1, 0], [1, 0, 0], [0, 0, 1]]
MATRIX_X90 = [[1, 0, 0], [0, 0, -1], [0, 1, 0]]

VECTORS = [
    v("test_generic_quat_matrix", "from_quat [3, 4, 0, 0] normalised",
      lambda: close(Q.normalize(wxyz([3, 4, 0, 0])), wxyz([0.6, 0.8, 0, 0]), EXACT)),
    v("test_generic_quat_matrix", "from_quat [5, 12, 0, 0] normalised",
      lambda: close(Q.normalize(wxyz([5, 12, 0, 0])), wxyz(np.array([5, 12, 0, 0]) / 13), EXACT)),
    *[v("test_from_square_quat_matrix", f"normalise {q}", (lambda q=q, n=n: close(Q.normalize(wxyz(q)),
                                                                                   wxyz(np.array(q) / n), EXACT)))
      for q, n in (([3, 0, 0, 4], 5), ([5, 0, 12, 0], 13), ([0, 0, 0, 1], 1), ([-1, -1, -1, 1], 2),
                   ([0, 0, 0, -1], 1), ([-1, -1, -1, -1], 2))],
    *[v("test_quat_double_to_canonical_single_cover", f"canonical {q}",
        (lambda q=q: close(Q.canonical(Q.normalize(wxyz(q))), wxyz(np.abs(q) / np.linalg.norm(q)), EXACT)))
      for q in ([-1, 0, 0, 0], [0, -1, 0, 0], [0, 0, -1, 0], [0, 0, 0, -1], [-1, -1, -1, -1])],
    v("test_as_matrix_single_2d_quaternion", "[0, 0, 1, 1] is 90° about z", _matrix([0, 0, 1, 1], MATRIX_Z90)),
    v("test_as_matrix_from_square_input", "[0, 1, 0, 1] is 90° about y",
      _matrix([0, 1, 0, 1], [[0, 0, 1], [0, 1, 0], [-1, 0, 0]])),
    v("test_as_matrix_from_square_input", "[0, 0, 0, -1] is the identity", _matrix([0, 0, 0, -1], np.eye(3))),
    v("test_as_matrix_from_generic_input", "[1, 2, 3, 4]",
      _matrix([1, 2, 3, 4], np.array([[0.4, -2, 2.2], [2.8, 1, 0.4], [-1, 2, 2]]) / 3)),
    v("test_from_single_2d_matrix", "the cyclic permutation matrix",
      lambda: close(Q.quaternion_from_matrix([[0, 0, 1], [1, 0, 0], [0, 1, 0]]), wxyz([0.5] * 4), EXACT)),
    v("test_from_matrix_calculation", "a matrix printed to 7 digits (projected onto SO(3))",
      lambda: close(Q.quaternion_from_matrix([[-0.8974359, -0.2564103, 0.3589744],
                                              [0.3589744, -0.8974359, 0.2564103],
                                              [0.2564103, 0.3589744, 0.8974359]], project=True),
                    wxyz(np.array([1, 1, 6, 1]) / np.sqrt(39)), SEVEN_DIGITS)),
    v("test_from_1d_single_rotvec", "rotvec [1, 0, 0]", _from_rotvec([1, 0, 0], [0.4794255, 0, 0, 0.8775826])),
    v("test_from_generic_rotvec", "rotvec [1, 2, 2]",
      _from_rotvec([1, 2, 2], [0.3324983, 0.6649967, 0.6649967, 0.0707372])),
    v("test_from_generic_rotvec", "rotvec [1, -1, 0.5]",
      _from_rotvec([1, -1, 0.5], [0.4544258, -0.4544258, 0.2272129, 0.7316889])),
    v("test_from_generic_rotvec", "rotvec 0", _from_rotvec([0, 0, 0], [0, 0, 0, 1], 0)),
    v("test_from_rotvec_small_angle", "rotvec of length 5e-4: cos(θ/2) → 1, sin(θ/2)/θ → ½ (scipy's rtol 1e-7)",
      lambda: (lambda r, q: (close(q[0], 1, 1e-7), close(q[1:], r / 2, 1e-7 * np.abs(r / 2).max())))(
          np.array([5e-4, -5e-4, 5e-4]) / np.sqrt(3),
          Q.quaternion_from_rotation_vector(np.array([5e-4, -5e-4, 5e-4]) / np.sqrt(3)))),
    v("test_from_rotvec_small_angle", "rotvec [0.2, 0.3, 0.4]",
      _from_rotvec([0.2, 0.3, 0.4], [0.09879603932153465, 0.14819405898230198, 0.19759207864306931, 0.9639685])),
    v("test_as_rotvec_single_1d_input", "rotvec of [1, 2, -3, 2]",
      lambda: close(Q.rotation_vector_from_quaternion(wxyz([1, 2, -3, 2]), normalize=True),
                    [0.5772381, 1.1544763, -1.7317144], SEVEN_DIGITS)),
    v("test_as_rotvec_degrees", "the cyclic permutation is 120° about (1, 1, 1)",
      lambda: close(Q.rotation_vector_from_quaternion(Q.quaternion_from_matrix([[0, 0, 1], [1, 0, 0], [0, 1, 0]])),
                    np.full(3, np.radians(120) / np.sqrt(3)), EXACT)),
    *[v("test_rotvec_calc_pipeline", f"rotvec round trip {r}",
        (lambda r=r: close(Q.rotation_vector_from_quaternion(Q.quaternion_from_rotation_vector(r)), r, EXACT)))
      for r in ([0, 0, 0], [1, -1, 2], [-3e-4, 3.5e-4, 7.5e-5])],
    v("test_from_euler_single_rotation", "90° about z",
      lambda: close(euler("z", [90], degrees=True), wxyz(np.array([0, 0, 1, 1]) / np.sqrt(2)), EXACT)),
    v("test_from_euler_elementary_extrinsic_rotation", "extrinsic zx 90°, 90°",
      lambda: close(Q.matrix_from_quaternion(euler("zx", [90, 90], degrees=True)),
                    [[0, -1, 0], [0, 0, -1], [1, 0, 0]], EXACT)),
    *[v(f"test_from_euler_{'intrinsic' if seq.isupper() else 'extrinsic'}_rotation_{'312' if 'Y' in seq.upper() else '313'}",
        f"{seq} {angles}°", (lambda seq=seq, k=k, angles=angles: close(
            Q.matrix_from_quaternion(euler(seq, angles, degrees=True)), _MATRIX_312[seq][k], ALMOST_EQUAL)))
      for seq in _MATRIX_312 for k, angles in enumerate(_ANGLES)],
    v("test_magnitude", "magnitudes of the basis quaternions",
      lambda: close([Q.axis_angle_from_quaternion(wxyz(q), undefined="nan")[1] for q in np.eye(4)],
                    [np.pi, np.pi, np.pi, 0], EXACT)),
    v("test_apply_single_rotation_multiple_points", "90° about z applied and inverted",
      lambda: (close(Q.rotate(Q.quaternion_from_matrix(MATRIX_Z90), [[1, 2, 3], [4, 5, 6]]),
                     [[-2, 1, 3], [-5, 4, 6]], EXACT),
               close(Q.rotate(Q.conjugate(Q.quaternion_from_matrix(MATRIX_Z90)), [[1, 2, 3], [4, 5, 6]]),
                     [[2, -1, 3], [5, -4, 6]], EXACT))),
    v("test_apply_multiple_rotations_multiple_points", "two rotations, two points",
      lambda: close(Q.rotate(Q.quaternion_from_matrix(np.array([MATRIX_Z90, MATRIX_X90])), [[1, 2, 3], [4, 5, 6]]),
                    [[-2, 1, 3], [4, -6, 5]], EXACT)),
    v("test_align_vectors_improper_rotation", "two vector pairs (issue 10444): uncentred Horn",
      lambda: (lambda x, y: close(icp.horn(y, x, centre=False)(y), x, 1e-6))(
          np.array([[0.89299824, -0.44372674, 0.0752378], [0.60221789, -0.47564102, -0.6411702]]),
          np.array([[0.02386536, -0.82176463, 0.5693271], [-0.27654929, -0.95191427, -0.1318321]]))),
    v("test_align_vectors_rssd_sensitivity", "the root sum of squared distances 0.141421356237308",
      lambda: (lambda a, b, T: close(np.sqrt(icp.registration_error(T.R, T.t, b, a)), 0.141421356237308, 1e-6))(
          np.array([[0, 1, 0], [0, 1, 1], [0, 1, 1]], float), np.array([[1, 0, 0], [1, 1.1, 0], [1, 0.9, 0]]),
          icp.horn(np.array([[1, 0, 0], [1, 1.1, 0], [1, 0.9, 0]]), np.array([[0, 1, 0], [0, 1, 1], [0, 1, 1]], float),
                   centre=False))),
    v("test_from_quat_scalar_first", "scalar-last to scalar-first, against scipy's own option", _scipy_round_trip),
]


@pytest.mark.parametrize("vector", VECTORS, ids=lambda x: x.name)
def test_scipy_vector(vector):
    vector.check()
