"""interpolation's data against scipy: the angles interpolated linearly ('XYZ'), Slerp between
the same keyframes, the geodesic angle, and the Euler path never turning less than it."""
import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.spatial.transform import Rotation, Slerp

from tests.oracles import EXTENT, PX, SIZE, path_points, to_svg
from widgets import api
from widgets.interpolation import PRESETS

NAME = "interpolation"
deg = st.floats(-180, 180, allow_nan=False)
triple = st.tuples(deg, deg, deg)


def call(start, end, t, **more):
    params = {**{f"s{n + 1}": start[n] for n in range(3)}, **{f"e{n + 1}": end[n] for n in range(3)}}
    return api.call(NAME, {**params, "t": t, **more})


def cells(out, name):
    return np.array([float(c) for c in out["matrices"][name]]).reshape(3, 3)


def degrees(text):
    assert text.endswith("°")
    return float(text[:-1])


@settings(max_examples=60)
@given(start=triple, end=triple, t=st.floats(0, 1))
def test_both_matrices_are_scipys(start, end, t):
    out = call(start, end, t)
    linear = Rotation.from_euler("XYZ", np.add(start, t * np.subtract(end, start)), degrees=True)
    assert np.allclose(cells(out, "euler"), linear.as_matrix(), atol=5e-5 + 1e-12)
    keys = Rotation.from_euler("XYZ", [start, end], degrees=True)
    assert np.allclose(cells(out, "slerp"), Slerp([0, 1], keys)([t]).as_matrix()[0], atol=5e-5 + 1e-9)


@settings(max_examples=40)
@given(start=triple, end=triple)
def test_slerp_turns_the_geodesic_angle_and_the_euler_path_no_less(start, end):
    out = call(start, end, 0.5)
    keys = Rotation.from_euler("XYZ", [start, end], degrees=True)
    geodesic = math.degrees((keys[0].inv() * keys[1]).magnitude())
    assert math.isclose(degrees(out["text"]["geodesic"]), geodesic, abs_tol=0.005 + 1e-9)
    assert math.isclose(degrees(out["text"]["turn-slerp"]), geodesic, abs_tol=0.01)
    assert degrees(out["text"]["turn-lin"]) >= geodesic - 0.01


@pytest.mark.parametrize("preset", ["near-lock", "across-lock"])
def test_presets_near_the_lock_swing_wide(preset):
    start, end = PRESETS[preset]
    assert all(70 <= a[1] < 90 for a in (start, end))  # the middle angle close to 90°
    out = call(start, end, 0.5)
    assert degrees(out["text"]["turn-lin"]) > 5 * degrees(out["text"]["geodesic"])


def test_the_plain_preset_is_close_to_the_short_way():
    out = call(*PRESETS["plain"], 0.5)
    assert degrees(out["text"]["turn-lin"]) < 1.05 * degrees(out["text"]["geodesic"])


def tip_path(prefix: str, start, end, samples: int = 65) -> np.ndarray:
    """The body's matrices along a path at evenly spaced t: the angles linearly, or Slerp."""
    ts = np.linspace(0.0, 1.0, samples)
    if prefix == "lin-":
        return Rotation.from_euler("XYZ", np.add(start, ts[:, None] * np.subtract(end, start)), degrees=True).as_matrix()
    return Slerp([0.0, 1.0], Rotation.from_euler("XYZ", [start, end], degrees=True))(ts).as_matrix()


def runs(points: np.ndarray, keep) -> np.ndarray:
    """The points of the segments where `keep` holds, each run of them from its first point on."""
    out = []
    for k, on in enumerate(keep):
        if on:
            out.extend([points[k]] if k == 0 or not keep[k - 1] else [])
            out.append(points[k + 1])
    return np.array(out).reshape(-1, 2)


@pytest.mark.parametrize("prefix", ["lin-", "slerp-"])
def test_each_drawn_path_is_the_tip_at_64_even_steps_solid_in_front_dashed_behind(prefix):
    start, end = (-70.0, 87.0, -80.0), (90.0, 87.0, 90.0)
    out = call(start, end, 0.25)
    matrices = tip_path(prefix, start, end)
    for i, axis in enumerate("xyz"):
        tips = to_svg(matrices[:, :, i], 35.0, 20.0)
        front = tips[:-1, 2] + tips[1:, 2] >= 0  # a segment faces the viewer when its middle does
        for key, keep in ((f"{prefix}path-{axis}", front), (f"{prefix}path-{axis}-back", ~front)):
            drawn, want = path_points(out["svg"][key]["d"]), runs(tips[:, :2], keep)
            assert drawn.shape == want.shape and np.allclose(drawn, want, rtol=0, atol=PX), key


def test_a_path_on_the_rim_of_the_sphere_is_drawn_solid():
    # Seen from +x (az = el = 0), a turn about x keeps the y and z tips at depth 0: on the rim, not behind it.
    out = call((0.0, 0.0, 0.0), (90.0, 0.0, 0.0), 0.5, az=0.0, el=0.0)
    for prefix in ("lin-", "slerp-"):
        for axis in "yz":
            assert out["svg"][f"{prefix}path-{axis}"]["d"].count("L") == 64
            assert out["svg"][f"{prefix}path-{axis}-back"]["d"] == ""


def test_each_sphere_is_the_unit_sphere_drawn_at_the_figures_scale():
    out = call((0.0, 0.0, 0.0), (0.0, 0.0, 90.0), 0.5)
    for prefix in ("lin-", "slerp-"):
        assert out["svg"][f"{prefix}sphere"] == {"cx": f"{SIZE / 2:.2f}", "cy": f"{SIZE / 2:.2f}",
                                                 "r": f"{SIZE / 2 / EXTENT:.2f}"}


def test_a_turn_about_one_axis_reads_the_same_on_both_paths():
    # 0 → 90° about z, half way: both paths are that one turn, 45° along it.
    text = call((0.0, 0.0, 0.0), (0.0, 0.0, 90.0), 0.5)["text"]
    assert (text["t"], text["now-a1"], text["now-a2"], text["now-a3"]) == ("0.50", "0.00°", "0.00°", "45.00°")
    assert text["geodesic"] == text["turn-lin"] == text["turn-slerp"] == "90.00°"


@pytest.mark.parametrize("start, end", [((-180.0, 0.0, -180.0), (180.0, 0.0, 180.0)),
                                        ((0.0, -90.0, 0.0), (180.0, 90.0, 180.0))])
def test_the_euler_paths_turn_is_its_length_to_the_hundredth_of_a_degree(start, end):
    # The length of the path of orientations, summed over 100,000 steps by scipy.
    rotations = Rotation.from_matrix(tip_path("lin-", start, end, 100_001))
    length = math.degrees((rotations[:-1].inv() * rotations[1:]).magnitude().sum())
    assert abs(degrees(call(start, end, 0.5)["text"]["turn-lin"]) - length) <= 0.005 + 1e-9


def test_t_out_of_range_and_non_numbers_are_refused():
    assert api.call(NAME, {"t": 1.5})["error"]["code"] == "out-of-range"
    assert api.call(NAME, {"s2": "x"})["error"]["code"] == "not-a-number"
