"""widgets/gimbals.py's two tolerance rules at their boundary, by hand: a singular value or a
cross product exactly at RANK_TOL already counts as zero (lost freedom, parallel axes)."""
import numpy as np

from widgets.gimbals import RANK_TOL, freedom, parallel


def test_a_singular_value_at_the_tolerance_is_a_lost_freedom():
    sv, rank = freedom([np.array([1.0, 0.0, 0.0]), np.array([0.0, 1.0, 0.0]), np.array([0.0, 0.0, RANK_TOL])])
    np.testing.assert_array_equal(sv, [1.0, 1.0, RANK_TOL])
    assert rank == 2


def test_axes_whose_cross_product_is_the_tolerance_are_not_yet_parallel():
    a, b = np.array([1.0, 0.0, 0.0]), np.array([1.0, RANK_TOL, 0.0])
    assert np.linalg.norm(np.cross(a, b)) == RANK_TOL  # exactly, by hand: (0, 0, RANK_TOL)
    assert not parallel(a, b)
    assert parallel(a, np.array([1.0, RANK_TOL / 2.0, 0.0]))
