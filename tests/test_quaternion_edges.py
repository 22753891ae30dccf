"""Quaternion corners that random samples rarely reach, against scipy (scalar last there): a matrix
whose largest candidate pivot is an off-diagonal entry, and `about` over an array of angles."""
import numpy as np
import pytest
from scipy.spatial.transform import Rotation, Slerp

from widgets import quaternion as quat


@pytest.mark.parametrize("q", [
    # w x y z, each with one vector part exactly 0 and an off-diagonal entry of the matrix (0.8)
    # just above every diagonal candidate (trace 0, the diagonal entries 0.78 and below).
    [0.5, 0.0, np.sqrt(0.11), -0.8],   # x = 0: m01 = 0.8 tops m00, m11, m22 and the trace
    [0.5, -0.8, 0.0, np.sqrt(0.11)],   # y = 0: m12 = 0.8 tops them
    [0.5, np.sqrt(0.11), -0.8, 0.0],   # z = 0: m20 = 0.8 tops them
    [0.5, 0.0, np.sqrt(0.11), 0.8],    # x = 0: m10 = 0.8 tops them (the pivot 4x² is 0 there)
])
def test_from_matrix_pivots_on_the_largest_diagonal_candidate(q):
    m = Rotation.from_quat(np.roll(q, -1)).as_matrix()
    assert np.allclose(quat.from_matrix(m), q, atol=1e-12)


def test_about_turns_each_angle_of_an_array_into_its_own_quaternion():
    axis = np.array([0.0, 0.6, 0.8])
    angles = np.radians([0.0, 30.0, 90.0, 180.0])
    q = quat.about(axis, angles)
    assert q.shape == (4, 4)
    expected = np.roll(Rotation.from_rotvec(angles[:, None] * axis).as_quat(), 1, axis=1)
    assert np.allclose(q, expected, atol=1e-12)
    assert np.allclose(quat.about(axis, np.pi / 3), [np.cos(np.pi / 6), *(np.sin(np.pi / 6) * axis)], atol=1e-12)


@pytest.mark.parametrize("axis", [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0], [0.0, 0.6, 0.8]])
def test_a_half_turn_keeps_the_sign_scipy_gives_it(axis):
    # w = 0: q and -q both have w ≥ 0; the one kept is scipy's canonical one (first non-zero part > 0).
    # A half-turn about u is 2 u uᵀ - I (by hand: symmetric, so w is exactly 0).
    m = 2.0 * np.outer(axis, axis) - np.eye(3)
    q = quat.from_matrix(m)
    assert q[0] == 0.0 and np.allclose(q[1:], axis, atol=1e-12)
    assert np.allclose(np.roll(Rotation.from_matrix(m).as_quat(canonical=True), 1), q, atol=1e-12)


def test_a_quaternion_with_no_rotation_is_refused_saying_why():
    with pytest.raises(ValueError, match=r"^a quaternion of length zero is no rotation$"):
        quat.normalise([0, 0, 0, 0])
    for q in ([0.0, np.inf, 0.0, 0.0], [np.nan, 1.0, 0.0, 0.0]):
        with pytest.raises(ValueError):
            quat.normalise(q)


def test_a_quaternion_of_whole_numbers_is_normalised_to_floats():
    q = quat.normalise([0, 3, 0, 4])  # |q| = 5 by hand
    assert q.dtype == np.float64 and q.tolist() == [0.0, 0.6, 0.0, 0.8]


def test_slerp_between_quaternions_at_right_angles_keeps_the_arc_to_q_as_scipy_does():
    # p · q = 0: the identity and a half-turn about x. Both arcs are as long; scipy's Slerp (and ours)
    # takes the one to q as given, so half way is a quarter turn about +x, not about −x.
    half_turn = [0.0, 1.0, 0.0, 0.0]
    ours = quat.slerp(quat.IDENTITY, half_turn, 0.5)
    theirs = Slerp([0.0, 1.0], Rotation.from_quat([[0, 0, 0, 1], [1, 0, 0, 0]]))([0.5]).as_quat()[0]
    assert np.allclose(ours, np.roll(theirs, 1), atol=1e-12)
    assert np.allclose(ours, [np.sqrt(0.5), np.sqrt(0.5), 0.0, 0.0], atol=1e-12)
