"""fourth-gimbal's data: E4 against scipy, its collapsed form at θ = ±90°, and the rank of the
four rings' Jacobian: 3 at the three-ring lock, 2 when θ and β are both ±90°."""
import numpy as np
import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st
from scipy.spatial.transform import Rotation

from widgets import api
from widgets.fourth_gimbal import render
from widgets.formatting import fmt_matrix
from widgets.gimbals import chain, freedom, snap
from widgets.rotations import rot
from tests.oracles import chain as turns

deg = st.floats(-180, 180, allow_nan=False)
rad = st.floats(-np.pi, np.pi)
TOL = 1e-12


def four(alpha, theta, beta, gamma, az=35.0, el=20.0):
    return render(alpha, theta, beta, gamma, az, el)


def e4(alpha, theta, beta, gamma):
    return chain("xyzx", np.radians([alpha, theta, beta, gamma]))


@settings(deadline=None)
@given(a=deg, t=deg, b=deg, g=deg)
def test_e4_is_scipys_intrinsic_xyz_followed_by_a_turn_about_the_new_x(a, t, b, g):
    oracle = (Rotation.from_euler("XYZ", [a, snap(t), snap(b)], degrees=True)
              * Rotation.from_euler("X", g, degrees=True)).as_matrix()
    _, m = e4(a, snap(t), snap(b), g)
    assert np.allclose(m, oracle, atol=TOL)
    assert four(a, t, b, g)["matrices"]["E4"] == fmt_matrix(m)


@settings(deadline=None)
@given(a=deg, b=deg, g=deg, sign=st.sampled_from((1, -1)))
def test_at_the_lock_e4_is_rx_of_the_sum_or_difference_ry_rx(a, b, g, sign):
    ra, rb, rg = np.radians([a, b, g])
    _, m = e4(a, sign * 90.0, b, g)
    collapsed = rot("x", ra + sign * rb) @ rot("y", sign * np.pi / 2) @ rot("x", rg)
    assert np.allclose(m, collapsed, atol=TOL)
    out = four(a, sign * 89.5, b, g)  # θ snaps to ±90°, and so does β near ±90°
    used = rot("x", np.radians(a + sign * snap(b))) @ rot("y", sign * np.pi / 2) @ rot("x", rg)
    assert out["matrices"]["collapsed"] == fmt_matrix(used)
    assert out["text"]["maxdiff"] == "0.0000" and out["say"]["agree"] == "agree-exact"


@settings(deadline=None)
@given(a=deg, t=deg, b=deg, g=deg)
def test_off_the_lock_e4_is_not_the_collapsed_product(a, t, b, g):
    assume(snap(t) not in (90.0, -90.0) and abs(b) >= 1.0)
    out = four(a, t, b, g)
    assert float(out["text"]["maxdiff"]) > 0 and out["say"]["agree"] != "agree-exact"


@settings(max_examples=60)
@given(q=st.tuples(rad, rad, rad, rad))
def test_the_fourth_column_is_e3_times_ex_and_all_are_angular_velocities(q):
    directions, m = chain("xyzx", q)
    e3 = rot("x", q[0]) @ rot("y", q[1]) @ rot("z", q[2])
    assert np.allclose(directions[3], e3[:, 0], atol=TOL)
    h = 1e-6
    for k in range(4):
        step = np.array(q)
        step[k] += h
        omega = Rotation.from_matrix(chain("xyzx", step)[1] @ m.T).as_rotvec() / h
        assert np.allclose(directions[k], omega, atol=1e-5)


@given(q=st.tuples(rad, rad, rad, rad))
def test_cauchy_binet_the_rank_drops_only_when_cos_theta_and_cos_beta_vanish(q):
    # det(J J^T) is the sum of the squared 3×3 minors: cos²θ, sin²θ cos²β, cos²θ sin²β and cos²β.
    directions, _ = chain("xyzx", q)
    sv, _ = freedom(directions)
    c, s = np.cos(q[1]), np.sin(q[1])
    cb, sb = np.cos(q[2]), np.sin(q[2])
    assert np.prod(sv) ** 2 == pytest.approx(c * c * (1 + sb * sb) + cb * cb * (1 + s * s), abs=1e-9)


@pytest.mark.parametrize("theta", [-90.0, -89.0, 0.0, 45.0, 88.0, 90.0, 91.2, 180.0])
@pytest.mark.parametrize("beta", [-90.0, -88.8, 0.0, 20.0, 88.0, 90.0, 135.0])
def test_rank_and_readings(theta, beta):
    out = four(30.0, theta, beta, 40.0)
    t_lock, b_lock = snap(theta) in (90.0, -90.0), snap(beta) in (90.0, -90.0)
    assert out["text"]["rank"] == ("2" if t_lock and b_lock else "3")
    assert out["text"]["rank3"] == ("2" if t_lock else "3")
    assert out["say"]["pairs"] == {(False, False): "pairs-none", (True, False): "pairs-xz",
                                   (False, True): "pairs-yx", (True, True): "pairs-both"}[(t_lock, b_lock)]
    assert (out["text"]["theta-used"], out["text"]["beta-used"]) == (f"{snap(theta):g}°", f"{snap(beta):g}°")
    sv3 = float(out["text"]["sv3"])
    expected = "dof4-locked" if t_lock and b_lock else ("dof4-near" if sv3 < 0.1 else "dof4-full")
    assert out["say"]["dof"] == expected
    ring_classes = [out["svg"][f"ring{k}-axis"]["class"].split() for k in range(1, 5)]
    assert [("gl-locked" in c) for c in ring_classes] == [t_lock, b_lock, t_lock, b_lock]


@given(a=deg, g=deg, t=st.sampled_from((90.0, -90.0)), b=st.sampled_from((90.0, -90.0)))
def test_at_the_double_lock_the_fourth_axis_lies_along_y_prime(a, g, t, b):
    directions, _ = e4(a, t, b, g)
    assert np.allclose(np.cross(directions[3], directions[1]), 0, atol=TOL)
    assert np.allclose(np.cross(directions[2], directions[0]), 0, atol=TOL)


def test_the_fourth_ring_restores_the_direction_lost_at_theta_90():
    out = four(30.0, 90.0, 20.0, 40.0)
    assert (out["text"]["rank3"], out["text"]["rank"], out["say"]["dof"]) == ("2", "3", "dof4-full")
    out = four(30.0, 90.0, 90.0, 40.0)
    assert (out["text"]["rank"], out["say"]["dof"], out["text"]["sv3"]) == ("2", "dof4-locked", "0.0000")


def test_the_defaults_are_the_three_ring_lock_with_the_fourth_ring_free():
    out = api.call("fourth-gimbal", {})
    assert (out["text"]["theta-used"], out["text"]["beta-used"], out["text"]["sign"]) == ("90°", "20°", "+")
    assert (out["text"]["rank3"], out["text"]["rank"], out["say"]["pairs"]) == ("2", "3", "pairs-xz")
    e4 = turns("xyzx", [30.0, 90.0, 20.0, 40.0])
    assert np.abs(np.array([float(c) for c in out["matrices"]["E4"]]).reshape(3, 3) - e4).max() <= 0.5e-4 + TOL
    assert out["matrices"]["E4"] == out["matrices"]["collapsed"]  # Rx(50°) Ry(90°) Rx(40°)


def angular_velocities(angles_deg) -> np.ndarray:
    """Each ring's axis in the world: the body's angular velocity per unit rate of its angle, by
    differencing scipy's matrices (x, y′, z″, x‴ turns about moved axes)."""
    m, h = turns("xyzx", angles_deg), 1e-6
    columns = []
    for k in range(4):
        step = np.array(angles_deg, dtype=float)
        step[k] += np.degrees(h)
        columns.append(Rotation.from_matrix(turns("xyzx", step) @ m.T).as_rotvec() / h)
    return np.column_stack(columns)


@pytest.mark.parametrize("angles", [(30.0, 60.0, 20.0, 40.0), (10.0, -75.0, 50.0, -20.0), (0.0, 90.0, 20.0, 40.0)])
def test_the_three_singular_values_shown_are_those_of_the_rings_axes(angles):
    out = four(*angles)
    want = np.linalg.svd(angular_velocities(angles), compute_uv=False)
    shown = [float(out["text"][f"sv{k}"]) for k in (1, 2, 3)]
    assert np.allclose(shown, want, atol=5e-5 + 1e-5)
    assert out["attrs"] == {f"sv{k}-meter": {"value": out["text"][f"sv{k}"]} for k in (1, 2, 3)}


@pytest.mark.parametrize("theta, sign", [(90.0, "+"), (-90.0, "\u2212"), (89.0, "+"), (-89.0, "\u2212")])
def test_the_collapsed_form_adds_beta_at_plus_90_and_subtracts_it_at_minus_90(theta, sign):
    # E(α, ±90°, β, γ) = Rx(α ± β) Ry(±90°) Rx(γ): the sign between α and β is θ's.
    assert four(30.0, theta, 20.0, 40.0)["text"]["sign"] == sign
