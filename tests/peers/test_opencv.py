"""OpenCV's own quaternion and dual quaternion test vectors (opencv/opencv, modules/core/test/test_quaternion.cpp
and test_dualquaternion.cpp). cv::Quat is scalar-first with the Hamilton product; cv::DualQuat is p + εq with
p the rotation and q = ½ t p, as fgraphics's σ = r + (ε/2) t r. OpenCV's EXPECT_EQ on quaternions compares to
CV_QUAT_EPS = 1e-6, and its expected values are printed to 6–12 digits: 1e-6 here."""

import numpy as np
import pytest

from fgraphics import blending as B
from fgraphics import dualquat as DQ
from fgraphics import quaternion as Q
from peers.vectors import EXACT, Vector, close, euler, same_rotation

QUAT = "opencv/opencv: modules/core/test/test_quaternion.cpp"
DUAL = "opencv/opencv: modules/core/test/test_dualquaternion.cpp"
CV_EPS = 1e-6

q1 = np.array([1.0, 2, 3, 4])
q2 = np.array([2.5, -2, 3.5, 4])
UNIT_AXIS = np.full(3, 1 / np.sqrt(3))
q3 = Q.quaternion_from_axis_angle([1, 1, 1], np.pi)  # createFromAngleAxis(π, (1, 1, 1))


def v(file, test, name, check):
    return Vector("OpenCV", f"{file}::{test}", name, check)


def _dq(angle, axis, t):
    """createFromAngleAxisTrans(angle, axis, t): rotate, then translate."""
    return DQ.dualquat_from_rotation_translation(Q.quaternion_from_axis_angle(axis, angle), t)


dq1 = np.arange(1.0, 9.0)
dq2 = _dq(2 * np.pi / 3, [1, 1, 1], [0, 0, 5])
IDENTITY = np.eye(8)[0]

_R3 = [[0.818181818181, 0.181818181818, 0.54545455454], [0.545454545545, -0.54545454545, -0.6363636364],
       [0.181818181818, 0.818181818182, -0.5454545455]]
_R4 = [[0.818181818181, -0.181818181818, 0.54545455454], [0.545454545545, 0.54545454545, -0.6363636364],
       [-0.181818181818, 0.818181818182, 0.5454545455]]

_EULER = {  # TEST_F(QuatTest, EulerAngles), angles (0.523598, 0.78539, 1.04719)
    "XYZ": [0.7233214, 0.3919013, 0.2005605, 0.5319728], "XZY": [0.8223654, 0.0222635, 0.3604221, 0.4396766],
    "XZX": [0.653285, 0.65328, 0.0990435, 0.369641], "XYX": [0.653285, 0.65328, 0.369641, -0.0990435],
    "YXZ": [0.822365, 0.439677, 0.0222635, 0.360422], "YZX": [0.723321, 0.531973, 0.391901, 0.20056],
    "YXY": [0.653285, -0.0990435, 0.65328, 0.369641], "YZY": [0.653285, 0.369641, 0.65328, 0.0990435],
    "ZXY": [0.723321, 0.20056, 0.531973, 0.391901], "ZYX": [0.822365, 0.360422, 0.439677, 0.0222635],
    "ZXZ": [0.653285, 0.369641, -0.0990435, 0.65328], "ZYZ": [0.653285, 0.0990435, 0.369641, 0.65328],
    "xyz": [0.822365, 0.0222635, 0.439677, 0.360422], "xzy": [0.723321, 0.391901, 0.531973, 0.20056],
    "xzx": [0.653285, 0.65328, -0.0990435, 0.369641], "xyx": [0.653285, 0.65328, 0.369641, 0.0990435],
    "yxz": [0.723321, 0.20056, 0.391901, 0.531973], "yzx": [0.822365, 0.360422, 0.0222635, 0.439677],
    "yxy": [0.653285, 0.369641, 0.65328, -0.0990435], "yzy": [0.653285, 0.0990435, 0.65328, 0.369641],
    "zxy": [0.822365, 0.439677, 0.360422, 0.0222635], "zyx": [0.723321, 0.531973, 0.20056, 0.391901],
    "zxz": [0.653285, 0.369641, 0.0990435, 0.65328], "zyz": [0.653285, -0.0990435, 0.369641, 0.65328],
}
# the angles and expected values are printed to 6 digits; their rounding moves q by up to 2e-6
EULER_DIGITS = 2e-6
# OpenCV's INT_YXY is the composition q_y q_z q_y and its INT_YZY is q_y q_x q_y: those two intrinsic sequences
# come out swapped against the composition their names say, while the other 22 (the four other proper
# sequences, all six Tait–Bryan, all twelve extrinsic) agree with it. Measured here, and kept as a test of that
# difference rather than hidden
OPENCV_NAMES = {"YXY": "YZY", "YZY": "YXY"}


def _dqs():
    origin = np.array([[1.0, 1, 1], [2, 1, 3], [1, 2, 3]])
    keys = np.stack([_dq(np.pi / 2, [1, 1, 1], [2, 3, 4]), _dq(np.pi, [0, 0, 1], [0, 0, 0]),
                     _dq(np.pi / 2, [0, 0, 1], [2, 3, 4])])
    weights = np.array([[0.1, 0, 0.9], [0, 0, 0], [0.2, 0.3, 0.5]])  # vertex 1 is bound to no bone
    moved, normals = B.dual_quaternion_skinning(origin, weights, keys, normals=origin, unweighted="identity")
    close(moved, [[1.1683658, 4.0395427, 5.1080332], [2, 1, 3], [-0.63677007, 2.7560391, 6.5008297]], CV_EPS)
    close(normals, [[-0.83163416, 1.0395426, 1.1080325], [2, 1, 3], [-1.4042857, 0.33521342, 3.4519]], CV_EPS)


VECTORS = [
    v(QUAT, "constructor", "createFromAngleAxis(π, (1, 1, 1))", lambda: close(q3, np.r_[0, UNIT_AXIS], EXACT)),
    v(QUAT, "constructor", "a zero axis is refused", lambda: pytest.raises(
        ValueError, Q.quaternion_from_axis_angle, [0, 0, 0], np.pi)),
    v(QUAT, "constructor", "createFromRotMat(R1) = q3",
      lambda: same_rotation(Q.quaternion_from_matrix(np.array([[-1, 2, 2], [2, -1, 2], [2, 2, -1]]) / 3), q3, EXACT)),
    v(QUAT, "constructor", "createFromRotMat(R2)",
      lambda: same_rotation(Q.quaternion_from_matrix(np.array([[-2, -2, -1], [-2, 1, 2], [-1, 2, -2]]) / 3),
                            [0, -0.408248290463, 0.816496580927, 0.408248904638], CV_EPS)),
    v(QUAT, "constructor", "createFromRotMat(R3), printed to 10 digits",
      lambda: same_rotation(Q.quaternion_from_matrix(_R3, project=True),
                            [-0.426401432711, -0.852802865422, -0.213200716355, -0.2132007163], CV_EPS)),
    v(QUAT, "constructor", "createFromRotMat(R4), printed to 10 digits",
      lambda: same_rotation(Q.quaternion_from_matrix(_R4, project=True),
                            [0.852802865422, 0.426401432711221, 0.2132007163556, 0.2132007163], CV_EPS)),
    v(QUAT, "constructor", "createFromRvec(π/√3 (1, 1, 1))",
      lambda: close(Q.quaternion_from_rotation_vector(np.pi * UNIT_AXIS), np.r_[0, UNIT_AXIS], EXACT)),
    v(QUAT, "constructor", "createFromRvec(0) is the identity",
      lambda: close(Q.quaternion_from_rotation_vector([0, 0, 0]), [1, 0, 0, 0], 0)),
    v(QUAT, "basicfuns", "‖q1‖ = √30", lambda: close(Q.norm(q1), np.sqrt(30), EXACT)),
    v(QUAT, "basicfuns", "q1 normalised",
      lambda: close(Q.normalize(q1), [1 / np.sqrt(30), np.sqrt(2 / 15), np.sqrt(3 / 10), 2 * np.sqrt(2 / 15)],
                    EXACT)),
    v(QUAT, "basicfuns", "q1 conjugate", lambda: close(Q.conjugate(q1), [1, -2, -3, -4], 0)),
    v(QUAT, "basicfuns", "q1 inverse", lambda: close(Q.inverse(q1), [1 / 30, -1 / 15, -1 / 10, -2 / 15], EXACT)),
    v(QUAT, "basicfuns", "q1⁻¹ q1 = 1", lambda: close(Q.multiply(Q.inverse(q1), q1), [1, 0, 0, 0], EXACT)),
    v(QUAT, "basicfuns", "the zero quaternion has no inverse", lambda: pytest.raises(ValueError, Q.inverse, [0] * 4)),
    v(QUAT, "basicfuns", "q1's rotation matrix",
      lambda: close(Q.matrix_from_quaternion(q1, normalize=True),
                    [[-2 / 3, 2 / 15, 11 / 15], [2 / 3, -1 / 3, 2 / 3], [1 / 3, 14 / 15, 2 / 15]], EXACT)),
    v(QUAT, "basicfuns", "π about z moves (1, 0, 0), (1, 0, 1) to (−1, 0, 0), (−1, 0, 1)",
      lambda: close(Q.rotate(Q.quaternion_from_axis_angle([0, 0, 1], np.pi), [[1, 0, 0], [1, 0, 1]]),
                    [[-1, 0, 0], [-1, 0, 1]], EXACT)),
    v(QUAT, "basicfuns", "q3's rotation vector π/√3 (1, 1, 1)",
      lambda: close(Q.rotation_vector_from_quaternion(q3), np.pi * UNIT_AXIS, CV_EPS)),
    v(QUAT, "basicfuns", "log q3 = (0, π/2 û)", lambda: close(Q.log(q3), np.r_[0, np.pi / 2 * UNIT_AXIS], EXACT)),
    v(QUAT, "basicfuns", "log 1 = 0", lambda: close(Q.log([1, 0, 0, 0]), np.zeros(4), 0)),
    v(QUAT, "basicfuns", "log e = 1", lambda: close(Q.log([np.e, 0, 0, 0]), [1, 0, 0, 0], EXACT)),
    v(QUAT, "basicfuns", "log 0 is refused", lambda: pytest.raises(ValueError, Q.log, [0] * 4)),
    v(QUAT, "basicfuns", "exp 1 = e", lambda: close(Q.exp([1, 0, 0, 0]), [np.e, 0, 0, 0], EXACT)),
    v(QUAT, "basicfuns", "exp 0 = 1", lambda: close(Q.exp([0, 0, 0, 0]), [1, 0, 0, 0], 0)),
    v(QUAT, "basicfuns", "exp(π/2 û) = q3", lambda: close(Q.exp(np.r_[0, np.pi / 2 * UNIT_AXIS]), q3, EXACT)),
    v(QUAT, "basicfuns", "q3² is the rotation by 2π", lambda: close(Q.power(q3, 2.0), [-1, 0, 0, 0], EXACT)),
    v(QUAT, "basicfuns", "(½, ½, ½, ½)² = (−½, ½, ½, ½)",
      lambda: close(Q.power(np.full(4, 0.5), 2.0), [-0.5, 0.5, 0.5, 0.5], EXACT)),
    v(QUAT, "basicfuns", "(½, ½, ½, ½)⁻² = (−½, −½, −½, −½)",
      lambda: close(Q.power(np.full(4, 0.5), -2.0), [-0.5, -0.5, -0.5, -0.5], EXACT)),
    v(QUAT, "operator", "q1 q2 = (−20, 1, −5, 27)", lambda: close(Q.multiply(q1, q2), [-20, 1, -5, 27], 0)),
    v(QUAT, "operator", "q1 / q1 = 1", lambda: close(Q.multiply(q1, Q.inverse(q1)), [1, 0, 0, 0], EXACT)),
    v(QUAT, "quatAttrs", "q1's angle 2 acos(1/√30) and axis",
      lambda: (lambda axis, theta: (close(theta, 2 * np.arccos(1 / np.sqrt(30)), EXACT),
                                    close(axis, [0.3713906763541037, 0.557086014, 0.742781352], CV_EPS)))(
          *Q.axis_angle_from_quaternion(q1, normalize=True))),
    v(QUAT, "interpolation", "slerp(1, q1, ½)",
      lambda: close(B.slerp([1, 0, 0, 0], q1, 0.5, normalize=True), [0.76895194, 0.2374325, 0.35614876, 0.47486501],
                    CV_EPS)),
    v(QUAT, "interpolation", "slerp(−1, q1, ½): the shortest path, the same rotation",
      lambda: same_rotation(B.slerp([-1, 0, 0, 0], q1, 0.5, normalize=True),
                            [0.76895194, 0.2374325, 0.35614876, 0.47486501], CV_EPS)),
    *[v(QUAT, "EulerAngles", f"{'INT' if seq.isupper() else 'EXT'}_{seq.upper()}",
        (lambda seq=seq, q=q: same_rotation(euler(OPENCV_NAMES.get(seq, seq), [0.523598, 0.78539, 1.04719]), q,
                                            EULER_DIGITS)))
      for seq, q in _EULER.items()],
    v(DUAL, "operator", "dq1 dq2 = (−4, 1, 3, 2, −15.5, 0, −3, 8.5)",
      lambda: close(DQ.multiply(dq1, dq2), [-4, 1, 3, 2, -15.5, 0, -3, 8.5], 1e-13)),
    v(DUAL, "constructor", "dq2 moves (3, 0, 0) to (0, 3, 5)", lambda: close(DQ.transform(dq2, [3, 0, 0]), [0, 3, 5],
                                                                             EXACT)),
    v(DUAL, "constructor", "dq2's translation (0, 0, 5)",
      lambda: close(DQ.rotation_translation_from_dualquat(dq2)[1], [0, 0, 5], EXACT)),
    v(DUAL, "basic_ops", "dq2⁻¹ = dq2*", lambda: close(DQ.inverse(dq2), DQ.quaternion_conjugate(dq2), EXACT)),
    v(DUAL, "basic_ops", "dq1⁻¹ dq1 = 1", lambda: close(DQ.multiply(DQ.inverse(dq1), dq1), IDENTITY, 1e-13)),
    v(DUAL, "basic_ops", "the zero dual quaternion has no inverse",
      lambda: pytest.raises(ValueError, DQ.inverse, np.zeros(8))),
    v(DUAL, "basic_ops", "dualNumber2² = (16, 0, 0, 0, 40.8, 0, 0, 0)",
      lambda: close(DQ.power([4, 0, 0, 0, 5.1, 0, 0, 0], 2.0, unit=False), [16, 0, 0, 0, 40.8, 0, 0, 0], 1e-13)),
    v(DUAL, "basic_ops", "dq1² = exp(2 log dq1) for the non-unit dq1",
      lambda: close(DQ.power(dq1, 2.0, unit=False), DQ.exp(2.0 * DQ.log(dq1, unit=False)), 1e-12)),
    v(DUAL, "basic_ops", "exp(log dq1) = dq1 for the non-unit dq1",
      lambda: close(DQ.exp(DQ.log(dq1, unit=False)), dq1, 1e-13)),
    v(DUAL, "basic_ops", "exp(log dualNumber2) = dualNumber2",
      lambda: close(DQ.exp(DQ.log([4, 0, 0, 0, 5.1, 0, 0, 0], unit=False)), [4, 0, 0, 0, 5.1, 0, 0, 0], 1e-14)),
    v(DUAL, "basic_ops", "dq2^(3/2) then ^(4/3) = dq2 dq2",
      lambda: close(DQ.power(DQ.power(dq2, 1.5), 4 / 3), DQ.multiply(dq2, dq2), 1e-13)),
    v(DUAL, "basic_ops", "(dq2^(−1/2))² = dq2⁻¹", lambda: close(DQ.power(DQ.power(dq2, -0.5), 2.0), DQ.inverse(dq2),
                                                            1e-13)),
    v(DUAL, "basic_ops", "exp 0 = 1", lambda: close(DQ.exp(np.zeros(8)), IDENTITY, 0)),
    v(DUAL, "basic_ops", "log 1 = 0", lambda: close(DQ.log(IDENTITY), np.zeros(8), 0)),
    v(DUAL, "basic_ops", "exp(log dq2) = dq2", lambda: close(DQ.exp(DQ.log(dq2)), dq2, EXACT)),
    v(DUAL, "basic_ops", "dq2's matrix moves (3, 0, 0, 1) to (0, 3, 5, 1)",
      lambda: close(DQ.matrix_from_dualquat(dq2) @ [3, 0, 0, 1], [0, 3, 5, 1], EXACT)),
    v(DUAL, "interpolation", "ScLERP(1, dq2, 0.4)",
      lambda: close(B.sclerp(IDENTITY, dq2, 0.4, shortest=False),
                    [0.91354546, 0.23482951, 0.23482951, 0.23482951, -0.23482951, -0.47824988, 0.69589767,
                     0.69589767], CV_EPS)),
    v(DUAL, "interpolation", "DLB(1, dq2, 0.4)",
      lambda: close(B.dlb(IDENTITY, dq2, 0.4),
                    [0.91766294, 0.22941573, 0.22941573, 0.22941573, -0.21130397, -0.48298049, 0.66409818,
                     0.66409818], CV_EPS)),
    v(DUAL, "interpolation", "ScLERP(1, dq2, 1) = dq2", lambda: close(B.sclerp(IDENTITY, dq2, 1.0), dq2, EXACT)),
    # OpenCV's shortest path negates the first key (ScLERP(1, dq, 0) = −1); fgraphics negates the second, so τ = 0
    # gives +1: the same motion
    v(DUAL, "interpolation", "ScLERP(1, dq, 0) is the identity motion (OpenCV writes it −1)",
      lambda: close(DQ.transform(B.sclerp(IDENTITY, _dq(8 * np.pi / 5, [0, 0, 1], [0, 0, 10]), 0.0),
                                 [[1, 2, 3]]), [[1, 2, 3]], EXACT)),
    v(DUAL, "interpolation", "gdqblend(1, dq, dq2; 0.4, 0, 0.6) = DLB(1, dq2, 0.6)",
      lambda: close(B.dlb_n([0.4, 0, 0.6], np.stack([IDENTITY, _dq(8 * np.pi / 5, [0, 0, 1], [0, 0, 10]), dq2])),
                    B.dlb(IDENTITY, dq2, 0.6), EXACT)),
    v(DUAL, "dqs", "DQS of three vertices and their normals (one vertex with no bones)", _dqs),
]


@pytest.mark.parametrize("vector", VECTORS, ids=lambda x: x.name)
def test_opencv_vector(vector):
    vector.check()
