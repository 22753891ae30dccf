"""gimbal-lock-lab's data and the shared gimbal helpers: the snap, the lock identity, the nudges,
the Jacobian, the rings and the trace, against their definitions and scipy."""
import re

import numpy as np
import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st
from scipy.spatial.transform import Rotation

from widgets import api
from widgets.formatting import fmt_matrix
from tests.oracles import EXTENT, PX, SIZE, circle_residue, ends, path_points, rotation, segment_of, to_svg, xy
from widgets.gimbal_lock_lab import RADII, RING_EXTENT, grid_matrices, render
from widgets.gimbals import chain, distinct, freedom, snap
from widgets.rotations import rot

deg = st.floats(-180, 180, allow_nan=False)
camera = {"az": 35.0, "el": 20.0}
TOL = 1e-12


def lab(alpha, theta, beta, **cam):
    return render(alpha, theta, beta, **{**camera, **cam})


def cells(values) -> np.ndarray:
    return np.array([float(v) for v in values]).reshape(3, 3)


def e_of(alpha, theta, beta) -> np.ndarray:
    return rotation("XYZ", [alpha, theta, beta])


# --- the gentle snap -------------------------------------------------------------------------

@pytest.mark.parametrize("theta, used", [
    (90.0, 90.0), (89.0, 90.0), (91.4, 90.0), (88.5001, 90.0), (88.5, 88.5), (91.5, 91.5),
    (-90.0, -90.0), (-88.6, -90.0), (-91.5, -91.5), (60.0, 60.0), (0.0, 0.0), (180.0, 180.0),
])
def test_the_middle_angle_used_is_shown_and_said(theta, used):
    out = lab(30.0, theta, 20.0)
    assert out["text"]["theta-used"] == f"{used:g}°"
    assert out["say"]["snap"] == ("snap-on" if used != theta else "snap-off")
    assert out["matrices"]["E"] == fmt_matrix(e_of(30.0, used, 20.0))


# --- E, against scipy, and its collapsed form -------------------------------------------------

@settings(max_examples=80, deadline=None)
@given(a=deg, t=deg, b=deg)
def test_e_is_scipys_intrinsic_xyz_with_the_snapped_middle_angle(a, t, b):
    out = lab(a, t, b)
    oracle = Rotation.from_euler("XYZ", [a, snap(t), b], degrees=True).as_matrix()
    assert np.allclose(e_of(a, snap(t), b), oracle, atol=TOL)
    assert np.abs(cells(out["matrices"]["E"]) - oracle).max() <= 0.5e-4 + TOL
    assert all(len(c) == 9 for c in out["matrices"].values())


@settings(deadline=None)
@given(a=deg, b=deg)
def test_at_plus_90_e_collapses_to_rx_of_the_sum_times_ry(a, b):
    ra, rb = np.radians([a, b])
    assert np.allclose(e_of(a, 90.0, b), rot("x", ra + rb) @ rot("y", np.pi / 2), atol=TOL)
    out = lab(a, 90.0, b)
    assert out["text"]["maxdiff"] == "0.0000" and out["say"]["agree"] == "agree-exact"
    assert out["matrices"]["collapsed"] == fmt_matrix(rot("x", ra + rb) @ rot("y", np.pi / 2))
    assert out["text"]["sign"] == "+"


@settings(deadline=None)
@given(a=deg, b=deg)
def test_at_minus_90_e_collapses_to_rx_of_the_difference_times_ry(a, b):
    ra, rb = np.radians([a, b])
    assert np.allclose(e_of(a, -90.0, b), rot("x", ra - rb) @ rot("y", -np.pi / 2), atol=TOL)
    out = lab(a, -90.0, b)
    assert out["text"]["maxdiff"] == "0.0000" and out["say"]["agree"] == "agree-exact"
    assert out["text"]["sign"] == "\u2212"


@settings(deadline=None)
@given(a=deg, t=deg, b=deg)
def test_away_from_the_lock_e_and_the_two_factor_product_differ(a, t, b):
    assume(snap(t) not in (90.0, -90.0) and 1.0 <= abs(b))
    out = lab(a, t, b)
    e = e_of(a, t, b)
    s = 1 if t >= 0 else -1
    two = rot("x", np.radians(a + s * b)) @ rot("y", np.radians(t))
    assert np.abs(e - two).max() > 1e-5
    assert float(out["text"]["maxdiff"]) == pytest.approx(np.abs(e - two).max(), abs=0.5e-4)
    assert out["say"]["agree"] in ("agree-no", "agree-shown")


def test_beta_zero_makes_both_products_the_same_anywhere():
    out = lab(30.0, 40.0, 0.0)
    assert out["matrices"]["E"] == out["matrices"]["collapsed"] and out["say"]["agree"] == "agree-exact"


# --- turning α and β against each other or together ------------------------------------------

@given(a=deg, b=deg, d=st.floats(-90, 90))
def test_at_the_lock_only_the_sum_or_the_difference_matters(a, b, d):
    assert np.allclose(e_of(a + d, 90.0, b - d), e_of(a, 90.0, b), atol=TOL)
    assert np.allclose(e_of(a + d, -90.0, b + d), e_of(a, -90.0, b), atol=TOL)


@given(a=deg, t=deg, b=deg, d=st.floats(5, 30))
def test_off_the_lock_both_nudges_change_e(a, t, b, d):
    assume(snap(t) not in (90.0, -90.0))
    for sign in (1, -1):
        assert np.abs(e_of(a + d, t, b - sign * d) - e_of(a, t, b)).max() > 1e-4


def test_the_nudge_readout_names_what_is_kept():
    assert lab(30.0, 90.0, 20.0)["say"]["nudge"] == "nudge-sum"
    assert lab(30.0, -89.0, 20.0)["say"]["nudge"] == "nudge-diff"
    assert lab(30.0, 60.0, 20.0)["say"]["nudge"] == "nudge-free"
    before, after = lab(30.0, 90.0, 20.0), lab(40.0, 90.0, 10.0)
    assert before["matrices"]["E"] == after["matrices"]["E"]
    assert before["text"]["sum"] == after["text"]["sum"] == "50°"
    assert before["svg"]["ring1-pin"] != after["svg"]["ring1-pin"]  # the outer ring did turn
    assert lab(30.0, 60.0, 20.0)["matrices"]["E"] != lab(40.0, 60.0, 10.0)["matrices"]["E"]


# --- the Jacobian ------------------------------------------------------------------------------

def angular_velocity_columns(a, t, b, h=1e-6):
    """Finite differences, read by scipy: E(q + h e_k) E(q)^T is a small turn about column k."""
    q = np.array([a, t, b])
    e = chain("xyz", q)[1]
    cols = []
    for k in range(3):
        step = q.copy()
        step[k] += h
        cols.append(Rotation.from_matrix(chain("xyz", step)[1] @ e.T).as_rotvec() / h)
    return np.column_stack(cols)


@settings(max_examples=60, deadline=None)
@given(q=st.tuples(*[st.floats(-np.pi, np.pi)] * 3))
def test_the_jacobian_columns_are_the_angular_velocities(q):
    directions, _ = chain("xyz", q)
    assert np.allclose(np.column_stack(directions), angular_velocity_columns(*q), atol=1e-5)


@given(q=st.tuples(*[st.floats(-np.pi, np.pi)] * 3))
def test_det_of_the_jacobian_is_cos_theta(q):
    directions, _ = chain("xyz", q)
    assert np.linalg.det(np.column_stack(directions)) == pytest.approx(np.cos(q[1]), abs=TOL)


@given(q=st.tuples(*[st.floats(-np.pi, np.pi)] * 3))
def test_singular_values_have_their_closed_form(q):
    sv, _ = freedom(chain("xyz", q)[0])
    s = abs(np.sin(q[1]))
    assert np.allclose(sv, [np.sqrt(1 + s), 1.0, np.sqrt(1 - s)], atol=1e-7)


# Every 5° round the circle, and every half degree (and the snap's edges) near ±90°.
RANK_THETAS = sorted({*range(-180, 181, 5), *(s * (88 + k / 2) for s in (1, -1) for k in range(9)),
                      88.4999, 88.5001, -88.4999, -88.5001})


@pytest.mark.parametrize("theta", RANK_THETAS)
def test_rank_is_2_exactly_at_plus_minus_90(theta):
    out = lab(10.0, float(theta), -70.0)
    locked = snap(theta) in (90.0, -90.0)
    assert out["text"]["rank"] == ("2" if locked else "3")
    cos = abs(np.cos(np.radians(snap(theta))))
    expected = "dof-locked" if locked else ("dof-near" if cos < 0.1 else "dof-full")
    assert out["say"]["dof"] == expected
    assert out["text"]["cos"] == f"{cos:.4f}".replace("-", "")
    assert out["attrs"]["sv3-meter"]["value"] == out["text"]["sv3"]


def test_the_meter_reads_near_lock_just_outside_the_snap():
    out = lab(30.0, 88.0, 20.0)
    assert out["text"]["rank"] == "3" and out["say"]["dof"] == "dof-near"
    assert out["text"]["sv3"] == f"{np.sqrt(1 - np.sin(np.radians(88.0))):.4f}"
    assert out["text"]["det"] == f"{np.cos(np.radians(88.0)):.4f}"


# --- the rings ----------------------------------------------------------------------------------

@pytest.mark.parametrize("theta, locked", [(90.0, True), (89.2, True), (-90.0, True), (88.0, False), (0.0, False)])
def test_the_outer_and_inner_rings_are_marked_when_their_axes_line_up(theta, locked):
    out = lab(30.0, theta, 20.0)
    for k, ring_locked in ((1, locked), (2, False), (3, locked)):
        for part in ("front", "back", "axis", "label", "pin"):
            assert ("gl-locked" in out["svg"][f"ring{k}-{part}"]["class"].split()) == ring_locked
    assert out["say"]["rings"] == ("rings-locked" if locked else "rings-free")


def test_at_the_lock_outer_and_inner_rings_lie_in_one_plane():
    svg = lab(30.0, 90.0, 20.0)["svg"]
    # The outer ring turns about world x; at the lock the inner one does too, in the same yz-plane.
    for k in (1, 3):
        points = np.vstack([path_points(svg[f"ring{k}-{half}"]["d"]) for half in ("front", "back")])
        assert circle_residue(points, np.zeros(3), [1.0, 0.0, 0.0], RADII[k - 1], 35.0, 20.0, RING_EXTENT) < 0.02


# --- the trace of the body axes -------------------------------------------------------------------

@pytest.mark.parametrize("theta", [-150.0, -60.0, 0.0, 30.0, 75.0, 88.0, 120.0, 180.0])
def test_grid_matrices_are_scipys_for_every_combination(theta):
    grid = grid_matrices(np.radians(theta))
    angles = np.radians(np.arange(-180.0, 180.0, 15.0))
    a, b = np.meshgrid(angles, angles, indexing="ij")
    q = np.column_stack([a.reshape(-1), np.full(a.size, np.radians(theta)), b.reshape(-1)])
    assert np.allclose(grid, Rotation.from_euler("XYZ", q).as_matrix(), atol=TOL)
    # β never moves the body z axis: its tips lie on the circle of radius |cos θ| at x = sin θ.
    z = grid[:, :, 2]
    assert np.allclose(z[:, 0], np.sin(np.radians(theta)), atol=TOL)
    assert np.allclose(np.hypot(z[:, 1], z[:, 2]), abs(np.cos(np.radians(theta))), atol=TOL)


@pytest.mark.parametrize("theta", [90.0, -90.0, 89.0])
def test_at_the_lock_the_trace_of_body_z_is_one_point_on_world_x(theta):
    out = lab(30.0, theta, 20.0)
    assert (out["text"]["zpoints"], out["text"]["orientations"], out["text"]["combos"]) == ("1", "24", "576")
    assert out["say"]["trace"] == "trace-locked"
    dots = [d for d in (out["svg"]["trace-z-front"]["d"], out["svg"]["trace-z-back"]["d"]) if d]
    x, y = xy([np.sign(theta), 0.0, 0.0], 35.0, 20.0)
    assert dots == [f"M{x:.2f},{y:.2f}h0"]


@pytest.mark.parametrize("theta", [-120.0, 0.0, 45.0, 88.5, 91.5, 180.0])
def test_off_the_lock_every_combination_is_a_different_orientation(theta):
    out = lab(30.0, theta, 20.0)
    assert (out["text"]["zpoints"], out["text"]["orientations"]) == ("24", "576")
    assert out["say"]["trace"] == "trace-free"
    shown = out["svg"]["trace-z-front"]["d"].count("h0") + out["svg"]["trace-z-back"]["d"].count("h0")
    assert shown == 24


def test_distinct_keeps_the_first_of_each_cluster():
    v = np.array([[1.0, 0, 0], [1.0, 1e-9, 0], [0, 1.0, 0], [1.0, 0, 0]])
    assert distinct(v).tolist() == [0, 2]


# --- the data as a whole -------------------------------------------------------------------------

@settings(max_examples=40, deadline=None)
@given(a=deg, t=deg, b=deg, az=deg, el=st.floats(-90, 90))
def test_never_nan_nor_negative_zero(a, t, b, az, el):
    out = lab(a, t, b, az=az, el=el)
    flat = [*sum(out["matrices"].values(), []), *out["text"].values(),
            *(v for group in ("svg", "attrs") for attrs in out[group].values() for v in attrs.values())]
    assert all(isinstance(s, str) for s in flat)
    assert not any("nan" in s.lower() or "inf" in s.lower() for s in flat)
    assert not re.search(r"-0\.0+(?![\d])", " ".join(flat))


def test_the_current_tips_move_with_alpha():
    one, two = lab(0.0, 30.0, 0.0), lab(50.0, 30.0, 0.0)
    assert one["svg"]["trace-z-tip"] != two["svg"]["trace-z-tip"]
    x, y = xy(e_of(50.0, 30.0, 0.0)[:, 2], 35.0, 20.0)
    assert two["svg"]["trace-z-tip"] == {"cx": f"{x:.2f}", "cy": f"{y:.2f}"}


@settings(max_examples=60, deadline=None)
@given(a=deg, t=deg, b=deg)
def test_every_readout_follows_its_formula(a, t, b):
    out = lab(a, t, b)["text"]
    assert float(out["sum"][:-1]) == pytest.approx(a + b, abs=0.0051)
    assert float(out["diff"][:-1]) == pytest.approx(a - b, abs=0.0051)  # α − β, not β − α
    used = snap(t)
    sign = 1 if used >= 0 else -1
    assert out["sign"] == ("+" if sign > 0 else "\u2212")
    two = rotation("XY", [a + sign * b, used])  # Rx(α ± β) Ry(θ)
    assert float(out["maxdiff"]) == pytest.approx(np.abs(e_of(a, used, b) - two).max(), abs=0.5e-4 + 1e-9)
    c = abs(np.cos(np.radians(used)))
    assert float(out["cos"]) == pytest.approx(c, abs=0.5e-4 + 1e-9)
    assert float(out["det"]) == pytest.approx(np.cos(np.radians(used)), abs=0.5e-4 + 1e-9)
    s = abs(np.sin(np.radians(used)))
    assert [float(out[f"sv{k}"]) for k in (1, 2, 3)] == pytest.approx([np.sqrt(1 + s), 1.0, np.sqrt(1 - s)], abs=0.5e-4 + 1e-7)


def test_the_defaults_are_the_lock_at_30_and_20_degrees():
    out = api.call("gimbal-lock-lab", {})
    assert (out["text"]["theta-used"], out["text"]["sum"], out["text"]["diff"]) == ("90°", "50°", "10°")
    assert (out["text"]["rank"], out["text"]["cos"], out["text"]["sv2"]) == ("2", "0.0000", "1.0000")
    assert out["say"] == {"snap": "snap-off", "agree": "agree-exact", "nudge": "nudge-sum",
                          "rings": "rings-locked", "dof": "dof-locked", "trace": "trace-locked"}
    # Rx(50°) Ry(90°) = [[0, 0, 1], [sin 50°, cos 50°, 0], [−cos 50°, sin 50°, 0]].
    assert out["matrices"]["E"] == ["0.0000", "0.0000", "1.0000", "0.7660", "0.6428", "0.0000",
                                    "-0.6428", "0.7660", "0.0000"]
    assert api.call("gimbal-lock-lab", {"gamma": 1})["error"]["code"] == "unknown-param"


def test_the_trace_figure_is_the_unit_sphere_in_its_world_axes():
    # The unit sphere of axis tips in a plain figure: centred, of radius SIZE / 2 / EXTENT; each world
    # axis drawn from −1.2 to +1.2 with its label at 1.32.
    svg = lab(30.0, 90.0, 20.0)["svg"]
    assert svg["trace-sphere"] == {"cx": f"{SIZE / 2:.2f}", "cy": f"{SIZE / 2:.2f}", "r": f"{SIZE / 2 / EXTENT:.2f}"}
    for i, axis in enumerate("xyz"):
        unit = np.eye(3)[i]
        assert ends(svg[f"trace-world-{axis}"]) == pytest.approx(segment_of(-1.2 * unit, 1.2 * unit, 35.0, 20.0), abs=PX)
        label = svg[f"trace-world-{axis}-label"]
        assert (float(label["x"]), float(label["y"])) == pytest.approx(xy(1.32 * unit, 35.0, 20.0), abs=PX)


def test_the_trace_of_body_x_is_a_dot_at_its_tip_for_every_combination():
    # Every (α, β) of the 15° grid at θ = 30°: body x's tip, in front (depth ≥ 0) or behind.
    out = lab(50.0, 30.0, 20.0)
    angles = np.arange(-180.0, 180.0, 15.0)
    a, b = np.meshgrid(angles, angles, indexing="ij")
    grid = Rotation.from_euler("XYZ", np.column_stack([a.reshape(-1), np.full(a.size, 30.0), b.reshape(-1)]),
                               degrees=True).as_matrix()
    tips = to_svg(grid[:, :, 0], 35.0, 20.0)
    for key, side in (("trace-x-front", tips[:, 2] >= 0), ("trace-x-back", tips[:, 2] < 0)):
        drawn = path_points(out["svg"][key]["d"])
        assert drawn.shape == (side.sum(), 2) and np.allclose(drawn, tips[side, :2], rtol=0, atol=PX), key
        # Each dot is a zero-length segment with round caps, one after another, a space apart.
        assert re.fullmatch(r"M-?[\d.]+,-?[\d.]+h0( M-?[\d.]+,-?[\d.]+h0)*", out["svg"][key]["d"]), key
    x, y = xy(e_of(50.0, 30.0, 20.0)[:, 0], 35.0, 20.0)
    assert out["svg"]["trace-x-tip"] == {"cx": f"{x:.2f}", "cy": f"{y:.2f}"}


def test_a_dot_on_the_rim_of_the_trace_sphere_is_drawn_in_front():
    # Seen from +x (az = el = 0) at θ = 0, every body z tip is (0, −sin α, cos α): depth exactly 0.
    out = lab(0.0, 0.0, 0.0, az=0.0, el=0.0)
    assert out["svg"]["trace-z-back"]["d"] == "" and out["svg"]["trace-z-front"]["d"].count("h0") == 24


def test_distinct_rows_are_those_at_least_the_square_root_of_tol_apart():
    # Unit rows a, b: a·b > 1 − tol/2 exactly when |a − b|² < tol. Here tol = 1e-6.
    def at(d2):  # a unit vector whose squared distance from x is d2
        c = 1 - d2 / 2
        return [c, np.sqrt(1 - c * c), 0.0]
    assert distinct(np.array([[1.0, 0.0, 0.0], at(0.8e-6)])).tolist() == [0]
    assert distinct(np.array([[1.0, 0.0, 0.0], at(1.2e-6)])).tolist() == [0, 1]
