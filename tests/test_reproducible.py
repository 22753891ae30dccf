"""The reproducible rotation arithmetic: accurate, exact where it should be, formatted right."""
from decimal import Decimal, localcontext

import numpy as np
import pytest
from hypothesis import example, given, settings
from hypothesis import strategies as st
from scipy.spatial.transform import Rotation

from tests.oracles import page_number
from widgets.reproducible import (fmt_difference, largest_difference, matmul, rodrigues, rot_deg,
                                  sin_cos_deg)
from widgets.rotations import rot

deg = st.floats(-180, 180, allow_nan=False)
entries = st.floats(-10, 10, allow_nan=False)
matrix3 = st.lists(entries, min_size=9, max_size=9).map(lambda v: np.array(v).reshape(3, 3))
unit = (st.tuples(entries, entries, entries).map(np.array)
        .filter(lambda v: np.linalg.norm(v) > 1e-3).map(lambda v: v / np.linalg.norm(v)))
PI = Decimal("3.14159265358979323846264338327950288419716939937510582097494459")


def series(d: float) -> tuple:
    """sin and cos of d degrees by Taylor series in 60-digit decimals, rounded to floats."""
    with localcontext() as ctx:
        ctx.prec = 60
        x = Decimal(d) * PI / 180
        s = c = Decimal(0)
        term = Decimal(1)
        for n in range(80):
            if n % 4 == 0:
                c += term
            elif n % 4 == 1:
                s += term
            elif n % 4 == 2:
                c -= term
            else:
                s -= term
            term = term * x / (n + 1)
        return float(s), float(c)


@settings(max_examples=300, deadline=None)
@given(d=deg)
@example(d=14.335501375726096)  # the kernel's ulp and the reduction's rounding add up here
def test_sin_cos_are_within_two_ulps_of_the_exact_value(d):
    # The kernel is within one ulp of sin/cos of its argument, and that argument, (d − 90q)·π/180,
    # is itself rounded once: together at most two ulps (one in ~10⁵ angles needs the second).
    for got, want in zip(sin_cos_deg(d), series(d)):
        # Where the true value is 0 (90°, 180°), the series is off by the digits of PI above.
        assert abs(got - want) <= max(2 * np.spacing(abs(want)), 1e-55)


def cos_of(x: float) -> float:
    """cos of the float x (radians) by its series in 40-digit decimals, rounded once to a float."""
    with localcontext() as ctx:
        ctx.prec = 40
        x, c, term = Decimal(x), Decimal(0), Decimal(1)
        for n in range(0, 60, 2):
            c += term if n % 4 == 0 else -term
            term = term * x * x / ((n + 1) * (n + 2))
        return float(c)


def test_the_cosine_is_correctly_rounded_for_all_but_a_few_arguments():
    # Within ±45° no quadrant is folded in: the kernel gets x = d·π/180 as written here. fdlibm's
    # kernel computes 1 − z/2 and carries that subtraction's rounding error, so it returns the
    # nearest float to cos x for about 95% of arguments (82 misses in these 1,801); without the
    # carried error it misses three times as often, though still within one ulp.
    angles = np.linspace(-45.0, 45.0, 1801)
    misses = sum(sin_cos_deg(d)[1] != cos_of(d * (np.pi / 180)) for d in angles)
    assert misses <= 0.07 * len(angles)


@settings(deadline=None)
@given(d=st.floats(-1e4, 1e4, allow_nan=False))
def test_sin_cos_agree_with_numpy_for_any_angle(d):
    s, c = sin_cos_deg(d)
    assert s == pytest.approx(np.sin(np.radians(d)), abs=2e-12)
    assert c == pytest.approx(np.cos(np.radians(d)), abs=2e-12)


@pytest.mark.parametrize("d, want", [
    (0.0, (0.0, 1.0)), (90.0, (1.0, 0.0)), (180.0, (0.0, -1.0)), (-90.0, (-1.0, 0.0)),
    (-180.0, (0.0, -1.0)), (270.0, (-1.0, 0.0)), (360.0, (0.0, 1.0)), (450.0, (1.0, 0.0)),
])
def test_multiples_of_a_right_angle_are_exact(d, want):
    assert sin_cos_deg(d) == want


@settings(deadline=None)
@given(axis=st.sampled_from("xyz"), d=deg)
def test_elementary_rotations_match_the_shared_ones(axis, d):
    assert np.allclose(rot_deg(axis, d), rot(axis, np.radians(d)), atol=1e-15, rtol=0)


@settings(deadline=None)
@given(a=matrix3, b=matrix3)
def test_matmul_is_the_matrix_product(a, b):
    assert np.allclose(matmul(a, b), a @ b, atol=1e-12, rtol=0)


def test_matmul_sums_left_to_right():
    a = np.array([[1.0, 1e-16, 1e-16]] * 3)
    b = np.array([[1.0] * 3] * 3)
    # (1 + 1e-16) + 1e-16 == 1 in doubles, whereas 1 + (1e-16 + 1e-16) would not be.
    assert (matmul(a, b) == 1.0).all()


@settings(max_examples=200, deadline=None)
@given(axis=unit, d=deg)
def test_rodrigues_is_scipys_rotation_vector(axis, d):
    want = Rotation.from_rotvec(np.radians(d) * axis).as_matrix()
    assert np.allclose(rodrigues(axis, d), want, atol=1e-12, rtol=0)


@settings(deadline=None)
@given(axis=unit, d=deg)
def test_rodrigues_fixes_its_axis_and_is_orthonormal(axis, d):
    r = rodrigues(axis, d)
    assert np.allclose(r @ axis, axis, atol=1e-12)
    assert np.allclose(r.T @ r, np.eye(3), atol=1e-12)
    assert np.linalg.det(r) == pytest.approx(1.0, abs=1e-12)


@pytest.mark.parametrize("x, shown", [
    (0.0, "0"), (2.220446049250313e-16, "2.2\u00a0×\u00a010⁻¹⁶"), (5.551115123125783e-17, "5.6\u00a0×\u00a010⁻¹⁷"),
    (1.2345e-10, "1.2\u00a0×\u00a010⁻¹⁰"), (1e-5, "1.0\u00a0×\u00a010⁻⁵"), (4.9e-5, "4.9\u00a0×\u00a010⁻⁵"), (0.00005, "0.0001"),
    (0.49240387650610395, "0.4924"), (1.0, "1.0000"), (2.0, "2.0000"),
])
def test_fmt_difference(x, shown):
    assert fmt_difference(x) == shown


@settings(deadline=None)
@given(x=st.floats(0, 4, allow_nan=False, allow_infinity=False))
def test_fmt_difference_reads_back_close_to_the_value(x):
    shown = fmt_difference(x)
    back = page_number(shown)
    assert "nan" not in shown and "-" not in shown
    if x >= 0.00005:
        assert abs(back - x) <= 0.00005 + 1e-12
    else:
        assert back == x == 0.0 or abs(back - x) <= 0.05 * x


@settings(deadline=None)
@given(a=matrix3, b=matrix3)
def test_largest_difference(a, b):
    assert largest_difference(a, b) == np.abs(a - b).max() == largest_difference(b, a)
    assert largest_difference(a, a) == 0.0
