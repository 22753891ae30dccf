"""Every display formula of the article, each checked by a test. FORMULAS maps the start of a
formula's TeX (as in docs/article.*.md) to the test that checks it; a formula added to the
article without a test, or a test left without its formula, fails test_every_formula_is_checked."""
import re

import numpy as np
from hypothesis import given
from hypothesis import strategies as st
from scipy.spatial.transform import Rotation, Slerp

from tests.conftest import ROOT
from tests.site_map import ORDER
from widgets.rotations import euler_matrix, rot

angle = st.floats(-np.pi, np.pi, allow_nan=False)
axis_letter = st.sampled_from("xyz")
TOL = 1e-12
HALF_PI = np.pi / 2
E_X, E_Y, E_Z = np.eye(3)


def about(axis_vector, theta):
    """Rotation by theta about any unit axis (scipy's rotation vector, i.e. Rodrigues)."""
    return Rotation.from_rotvec(theta * np.asarray(axis_vector)).as_matrix()


@given(theta=angle)
def test_elementary_matrices(theta):
    c, s = np.cos(theta), np.sin(theta)
    assert np.allclose(rot("x", theta), [[1, 0, 0], [0, c, -s], [0, s, c]], atol=TOL)
    assert np.allclose(rot("y", theta), [[c, 0, s], [0, 1, 0], [-s, 0, c]], atol=TOL)
    assert np.allclose(rot("z", theta), [[c, -s, 0], [s, c, 0], [0, 0, 1]], atol=TOL)


@given(a=st.tuples(angle, angle, angle), v=st.tuples(angle, angle, angle))
def test_column_vectors_multiplied_on_the_left(a, v):
    e = euler_matrix("xyz", "intrinsic", a)
    v = np.array(v)
    assert np.allclose(e @ v, sum(v[i] * e[:, i] for i in range(3)), atol=TOL)  # columns are images


@given(yaw=angle, pitch=angle, roll=angle)
def test_extrinsic_xyz(yaw, pitch, roll):
    expected = Rotation.from_euler("xyz", [pitch, roll, yaw]).as_matrix()  # lower case: extrinsic
    assert np.allclose(rot("z", yaw) @ rot("y", roll) @ rot("x", pitch), expected, atol=TOL)


@given(yaw=angle, pitch=angle, roll=angle)
def test_intrinsic_xyz(yaw, pitch, roll):
    expected = Rotation.from_euler("XYZ", [pitch, roll, yaw]).as_matrix()  # upper case: intrinsic
    assert np.allclose(rot("x", pitch) @ rot("y", roll) @ rot("z", yaw), expected, atol=TOL)
    assert np.allclose(euler_matrix("xyz", "intrinsic", (pitch, roll, yaw)), expected, atol=TOL)


@given(beta=angle)
def test_quarter_turn_about_y_and_its_product_with_rz(beta):
    assert np.allclose(rot("y", HALF_PI), [[0, 0, 1], [0, 1, 0], [-1, 0, 0]], atol=TOL)
    c, s = np.cos(beta), np.sin(beta)
    assert np.allclose(rot("y", HALF_PI) @ rot("z", beta), [[0, 0, 1], [s, c, 0], [-c, s, 0]], atol=TOL)


@given(alpha=angle, beta=angle)
def test_lock_derivation(alpha, beta):
    ca, sa, cb, sb = np.cos(alpha), np.sin(alpha), np.cos(beta), np.sin(beta)
    e = rot("x", alpha) @ rot("y", HALF_PI) @ rot("z", beta)
    cos_terms = np.array([[0, 0, 1], [ca * sb, ca * cb, 0], [-ca * cb, ca * sb, 0]])  # the terms with cos(α)
    sin_terms = np.array([[0, 0, 0], [sa * cb, -sa * sb, 0], [sa * sb, sa * cb, 0]])  # and those with sin(α)
    s, c = np.sin(alpha + beta), np.cos(alpha + beta)
    assert np.allclose(e, cos_terms + sin_terms, atol=TOL)
    assert np.allclose(e, [[0, 0, 1], [s, c, 0], [-c, s, 0]], atol=TOL)
    assert np.allclose(e, rot("x", alpha + beta) @ rot("y", HALF_PI), atol=TOL)


@given(alpha=angle, beta=angle)
def test_body_z_stays_on_world_x(alpha, beta):
    assert np.allclose(euler_matrix("xyz", "intrinsic", (alpha, HALF_PI, beta)) @ E_Z, E_X, atol=TOL)


@given(alpha=angle, beta=angle, gamma=angle)
def test_fourth_gimbal(alpha, beta, gamma):
    e4 = rot("x", alpha) @ rot("y", HALF_PI) @ rot("z", beta) @ rot("x", gamma)
    assert np.allclose(e4, rot("x", alpha + beta) @ rot("y", HALF_PI) @ rot("x", gamma), atol=TOL)
    scipy = Rotation.from_euler("XYZ", [alpha, HALF_PI, beta]) * Rotation.from_euler("X", gamma)
    assert np.allclose(e4, scipy.as_matrix(), atol=TOL)


@given(alpha=angle, beta=angle)
def test_rotation_about_the_moved_axis_is_a_conjugate(alpha, beta):
    y_moved = rot("x", alpha) @ E_Y
    assert np.allclose(about(y_moved, beta), rot("x", alpha) @ rot("y", beta) @ rot("x", alpha).T, atol=TOL)


@given(alpha=angle, beta=angle)
def test_intrinsic_xy_multiplies_in_the_order_applied(alpha, beta):
    y_moved = rot("x", alpha) @ E_Y
    assert np.allclose(about(y_moved, beta) @ rot("x", alpha), rot("x", alpha) @ rot("y", beta), atol=TOL)


@given(steps=st.lists(st.tuples(axis_letter, angle), min_size=2, max_size=5))
def test_induction_for_more_rotations(steps):
    m = np.eye(3)  # M_k: the rotations so far, each about the axis where the body has it now
    for letter, theta in steps:
        moved_axis = m @ np.eye(3)["xyz".index(letter)]
        conjugate = m @ rot(letter, theta) @ m.T
        assert np.allclose(about(moved_axis, theta), conjugate, atol=TOL)
        m_next = conjugate @ m
        assert np.allclose(m_next, m @ rot(letter, theta), atol=TOL)
        m = m_next
    product = np.linalg.multi_dot([np.eye(3)] + [rot(letter, theta) for letter, theta in steps])
    assert np.allclose(m, product, atol=TOL)


def hamilton(p, q):
    """The quaternion product pq, scalar first, written out by hand."""
    (w1, x1, y1, z1), (w2, x2, y2, z2) = p, q
    return np.array([w1 * w2 - x1 * x2 - y1 * y2 - z1 * z2, w1 * x2 + x1 * w2 + y1 * z2 - z1 * y2,
                     w1 * y2 - x1 * z2 + y1 * w2 + z1 * x2, w1 * z2 + x1 * y2 - y1 * x2 + z1 * w2])


def about_axis(letter, theta):
    """q_x(θ) = cos(θ/2) + sin(θ/2) i, and likewise with j for y and k for z (scalar first)."""
    q = np.zeros(4)
    q[0], q["xyz".index(letter) + 1] = np.cos(theta / 2), np.sin(theta / 2)
    return q


def scalar_first(rotation):
    x, y, z, w = rotation.as_quat()  # scipy puts the scalar last
    return np.array([w, x, y, z])


unit_vector = st.tuples(angle, angle, angle).filter(lambda v: np.linalg.norm(v) > 1e-3).map(
    lambda v: np.array(v) / np.linalg.norm(v))


@given(phi=angle, u=unit_vector, a=st.tuples(angle, angle, angle))
def test_quaternion_of_a_turn_about_an_axis(phi, u, a):
    q = np.concatenate([[np.cos(phi / 2)], np.sin(phi / 2) * u])
    turn = Rotation.from_rotvec(phi * u)
    assert np.isclose(np.linalg.norm(q), 1.0, atol=TOL)
    assert np.allclose(q, scalar_first(turn), atol=TOL) or np.allclose(q, -scalar_first(turn), atol=TOL)
    for sign in (1, -1):  # q and -q: the same rotation, and -q is the turn by phi + 360°
        assert np.allclose(Rotation.from_quat(np.roll(sign * q, -1)).as_matrix(), turn.as_matrix(), atol=TOL)
    minus = np.concatenate([[np.cos((phi + 2 * np.pi) / 2)], np.sin((phi + 2 * np.pi) / 2) * u])
    assert np.allclose(minus, -q, atol=TOL)
    for letter in "xyz":  # the per-axis quaternions
        assert np.allclose(about_axis(letter, phi), scalar_first(Rotation.from_euler(letter, phi)), atol=TOL)
    # q_x(a1) q_y(a2) q_z(a3) is the rotation R_x(a1) R_y(a2) R_z(a3): products in the order of the matrices
    product = hamilton(hamilton(about_axis("x", a[0]), about_axis("y", a[1])), about_axis("z", a[2]))
    matrices = rot("x", a[0]) @ rot("y", a[1]) @ rot("z", a[2])
    assert np.allclose(Rotation.from_quat(np.roll(product, -1)).as_matrix(), matrices, atol=TOL)


@given(alpha=angle, beta=angle)
def test_quaternions_at_the_lock_depend_on_the_sum_alone(alpha, beta):
    q = hamilton(hamilton(about_axis("x", alpha), about_axis("y", HALF_PI)), about_axis("z", beta))
    half = (alpha + beta) / 2
    # √2/2 (cos(half) (1 + j) + sin(half) (i + k)), as (w, x, y, z)
    closed = np.sqrt(2) / 2 * np.array([np.cos(half), np.sin(half), np.cos(half), np.sin(half)])
    assert np.allclose(q, hamilton(about_axis("x", alpha + beta), about_axis("y", HALF_PI)), atol=TOL)
    assert np.allclose(q, closed, atol=TOL)
    assert np.allclose(hamilton(about_axis("y", HALF_PI), about_axis("z", beta)),
                       hamilton(about_axis("x", beta), about_axis("y", HALF_PI)), atol=TOL)
    scipy = scalar_first(Rotation.from_euler("XYZ", [alpha, HALF_PI, beta]))  # intrinsic: q_x q_y q_z
    assert np.allclose(closed, scipy, atol=TOL) or np.allclose(closed, -scipy, atol=TOL)
    assert np.allclose(Rotation.from_quat(np.roll(closed, -1)).as_matrix(), rot("x", alpha + beta) @ rot("y", HALF_PI),
                       atol=TOL)


@given(t1=angle, t2=st.floats(-1.5, 1.5), t3=angle)
def test_angles_recovered_from_the_matrix(t1, t2, t3):
    e = Rotation.from_euler("XYZ", [t1, t2, t3]).as_matrix()
    assert np.isclose(np.arctan2(e[0, 2], np.hypot(e[0, 0], e[0, 1])), t2, atol=1e-9)
    assert np.isclose(np.arctan2(-e[1, 2], e[2, 2]), t1, atol=1e-9)
    assert np.isclose(np.arctan2(-e[0, 1], e[0, 0]), t3, atol=1e-9)


@given(t=st.tuples(angle, angle, angle))
def test_angular_velocity_of_the_angle_rates(t):
    h = 1e-6
    rotation = Rotation.from_euler("XYZ", t)
    j = np.column_stack([E_X, rot("x", t[0]) @ E_Y, rot("x", t[0]) @ rot("y", t[1]) @ E_Z])
    for n in range(3):  # ω for a unit rate of angle n alone, by a finite difference of scipy's rotations
        moved = Rotation.from_euler("XYZ", np.add(t, h * np.eye(3)[n]))
        assert np.allclose((moved * rotation.inv()).as_rotvec() / h, j[:, n], atol=1e-5)
    assert np.isclose(np.linalg.det(j), np.cos(t[1]), atol=TOL)


@given(a=st.tuples(angle, angle, angle), b=st.tuples(angle, angle, angle), t=st.floats(0, 1))
def test_slerp_formula(a, b, t):
    q0, q1 = (Rotation.from_euler("XYZ", x).as_quat() for x in (a, b))
    if q0 @ q1 < 0:
        q1 = -q1
    omega = np.arccos(min(1.0, q0 @ q1))
    if omega < 1e-6:
        return
    q = (np.sin((1 - t) * omega) * q0 + np.sin(t * omega) * q1) / np.sin(omega)
    want = Slerp([0, 1], Rotation.from_quat([q0, q1]))([t]).as_matrix()[0]
    assert np.allclose(Rotation.from_quat(q).as_matrix(), want, atol=1e-9)
    assert np.isclose(2 * omega, (Rotation.from_quat(q0).inv() * Rotation.from_quat(q1)).magnitude(), atol=1e-7)


@given(t=st.tuples(angle, st.floats(-1.5, 1.5), angle), w=st.tuples(angle, angle, angle))
def test_angle_rates_from_the_angular_velocity(t, w):
    """The rates the lock-flight page solves for, written as it writes them, turn the body at ω:
    stepping scipy's angles by h times them moves it by h ω, to first order."""
    a, b, _ = t
    c_dot = (w[2] * np.cos(a) - w[1] * np.sin(a)) / np.cos(b)
    rates = (w[0] - c_dot * np.sin(b), w[1] * np.cos(a) + w[2] * np.sin(a), c_dot)
    h = 1e-7
    moved = Rotation.from_euler("XYZ", np.add(t, np.multiply(h, rates)))
    assert np.allclose((moved * Rotation.from_euler("XYZ", t).inv()).as_rotvec() / h, w, atol=1e-4 * (1 + abs(c_dot)))


# The start of each display formula in the article, and the test that checks it.
FORMULAS = [
    (r"R_x(\theta) = \begin{bmatrix}", test_elementary_matrices),
    (r"R_y(\theta) = \begin{bmatrix}", test_elementary_matrices),
    (r"R_z(\theta) = \begin{bmatrix}", test_elementary_matrices),
    (r"\mathbf{v}' = E\,\mathbf{v}", test_column_vectors_multiplied_on_the_left),
    (r"E_{\text{extrinsic},xyz}", test_extrinsic_xyz),
    (r"E_{\text{intrinsic},xyz}", test_intrinsic_xyz),
    (r"E(\text{yaw},\text{pitch},\text{roll})", test_intrinsic_xyz),
    (r"E(\theta_1,\theta_2,\theta_3)", test_intrinsic_xyz),
    (r"R_y\left(\frac{\pi}{2}\right) = \begin{bmatrix}", test_quarter_turn_about_y_and_its_product_with_rz),
    (r"\begin{aligned}" "\n" r"E\left(\alpha,\frac{\pi}{2},\beta\right) &= R_x(\alpha)R_y\left(\frac{\pi}{2}\right)R_z(\beta) \\" "\n&= \\begin{bmatrix}", test_lock_derivation),
    (r"E\left(\alpha,\frac{\pi}{2},\beta\right)\mathbf{e}_z", test_body_z_stays_on_world_x),
    (r"\begin{aligned}" "\n" r"E\left(\alpha,\frac{\pi}{2},\beta,\gamma\right)", test_fourth_gimbal),
    (r"\begin{aligned}" "\n" r"E\left(\alpha,\frac{\pi}{2},\beta\right) &= R_x(\alpha)R_y\left(\frac{\pi}{2}\right)R_z(\beta) \\" "\n&= R_x(\\alpha+\\beta)", test_lock_derivation),
    (r"E_{\text{intrinsic},xy}", test_intrinsic_xy_multiplies_in_the_order_applied),
    (r"R_{y'}(\beta) = R_x(\alpha)R_y(\beta)R_x(\alpha)^{-1}", test_rotation_about_the_moved_axis_is_a_conjugate),
    (r"\begin{aligned}" "\n" r"R_{y'}(\beta)R_x(\alpha)", test_intrinsic_xy_multiplies_in_the_order_applied),
    (r"q = \cos\left(\frac{\varphi}{2}\right)", test_quaternion_of_a_turn_about_an_axis),
    (r"\begin{aligned}" "\n" r"q_x(\alpha)q_y", test_quaternions_at_the_lock_depend_on_the_sum_alone),
    (r"\begin{aligned}" "\n" r"M_{k+1}", test_induction_for_more_rotations),
    (r"E_{\text{intrinsic}} = R_{a_1}", test_induction_for_more_rotations),
    (r"\begin{gathered}" "\n" r"\theta_2 = \operatorname{atan2}\left(E_{13},", test_angles_recovered_from_the_matrix),
    (r"\boldsymbol{\omega} = \dot\theta_1", test_angular_velocity_of_the_angle_rates),
    (r"\operatorname{slerp}(q_0, q_1; t)", test_slerp_formula),
    (r"\dot\theta_2 = \omega_y\cos\theta_1", test_angle_rates_from_the_angular_velocity),
]


def test_every_formula_is_checked():
    for lang in ("zh", "en"):
        # The article and its companion pages: every display formula of the site.
        md = "\n".join((ROOT / "docs" / f"{page}.{lang}.md").read_text(encoding="utf-8") for page in ORDER)
        shown = re.findall(r"^\$\$\n(.*?)\n\$\$$", md, re.M | re.S)
        matched = [[start for start, _ in FORMULAS if tex.startswith(start)] for tex in shown]
        assert [len(m) for m in matched] == [1] * len(shown), [tex[:60] for tex, m in zip(shown, matched) if len(m) != 1]
        assert len(shown) == len(FORMULAS)
