"""The orthographic camera every 3D figure uses, against a camera built with scipy and against
coordinates worked out by hand."""
import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from tests.oracles import camera, ends
from widgets.frame_explorer import render
from widgets.projection import camera_basis

azimuth, elevation = st.floats(-180, 180), st.floats(-90, 90)
# 1.25 world units (an axis' half-length) at 320 px for 2 × 1.45 units: 137.93 px from the centre.
REACH = 160.0 + 1.25 * 320.0 / 2.9
NEAR = 320.0 - REACH


@given(az=azimuth, el=elevation)
def test_the_camera_basis_is_orthonormal_and_right_handed(az, el):
    basis = camera_basis(az, el)
    assert np.allclose(basis @ basis.T, np.eye(3), atol=1e-12)
    assert np.allclose(np.cross(basis[0], basis[1]), basis[2], atol=1e-12)  # right × up = toward viewer


@given(az=azimuth, el=elevation)
def test_the_camera_looks_from_its_azimuth_and_elevation(az, el):
    basis = camera_basis(az, el)
    assert np.allclose(basis, camera(az, el), atol=1e-12)
    a, e = np.radians([az, el])
    assert np.allclose(basis[2], [np.cos(e) * np.cos(a), np.cos(e) * np.sin(a), np.sin(e)], atol=1e-12)
    assert abs(basis[0][2]) < 1e-12  # screen right stays horizontal: no roll


def world_axes(az, el) -> dict:
    svg = render("xyz", "intrinsic", 0.0, 0.0, 0.0, az, el)["svg"]
    return {axis: ends(svg[f"world-{axis}"]) for axis in "xyz"}


@pytest.mark.parametrize("az, el, expected", [
    # From +x, level: +y to the right edge, +z to the top, x straight at the viewer.
    (0.0, 0.0, {"x": (160, 160), "y": (REACH, 160), "z": (160, NEAR)}),
    # From +y: +x to the left, +z to the top.
    (90.0, 0.0, {"x": (NEAR, 160), "y": (160, 160), "z": (160, NEAR)}),
    # From behind (−x): +y to the left.
    (180.0, 0.0, {"x": (160, 160), "y": (NEAR, 160), "z": (160, NEAR)}),
    # From straight above: +y to the right, +x toward the bottom of the figure.
    (0.0, 90.0, {"x": (160, REACH), "y": (REACH, 160), "z": (160, 160)}),
    # From straight below: +x toward the top.
    (0.0, -90.0, {"x": (160, NEAR), "y": (REACH, 160), "z": (160, 160)}),
])
def test_world_axes_land_where_a_hand_computation_puts_them(az, el, expected):
    drawn = world_axes(az, el)
    for axis, tip in expected.items():
        assert drawn[axis][1] == pytest.approx(tip, abs=0.006)
        assert drawn[axis][0] == pytest.approx((320 - tip[0], 320 - tip[1]), abs=0.006)  # −axis opposite


def test_at_the_default_camera_z_is_drawn_up_and_y_to_the_right():
    drawn = world_axes(35.0, 20.0)
    assert drawn["z"][1][1] < drawn["z"][0][1]  # SVG y grows downward
    assert drawn["y"][1][0] > drawn["y"][0][0]
    # cos 20° of the z axis' length shows: 137.93 px · 0.9397 above the centre.
    assert 160 - drawn["z"][1][1] == pytest.approx((REACH - 160) * np.cos(np.radians(20)), abs=0.006)


def test_a_label_point_is_written_to_the_hundredth_of_a_pixel():
    # At az = el = 0 the camera looks down −x: world +y goes right, +z up. A 320 px view of ±1.45
    # puts the origin at 160 and a unit at 320 / 2.9 px (hand computation).
    from widgets.projection import View

    unit = 320.0 / 2.9
    assert View(0.0, 0.0).point((0.0, 1.0, 0.0)) == {"x": f"{160.0 + unit:.2f}", "y": "160.00"} == {"x": "270.34", "y": "160.00"}
    assert View(0.0, 0.0).point((0.0, 0.0, 1.0)) == {"x": "160.00", "y": f"{160.0 - unit:.2f}"} == {"x": "160.00", "y": "49.66"}


def test_a_line_is_written_to_the_hundredth_of_a_pixel():
    # The same hand-computed view: from world +y (270.34, 160) to world +z (160, 49.66).
    from widgets.projection import View

    assert View(0.0, 0.0).segment((0.0, 1.0, 0.0), (0.0, 0.0, 1.0)) == {"x1": "270.34", "y1": "160.00",
                                                                          "x2": "160.00", "y2": "49.66"}
