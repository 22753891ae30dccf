"""The rotated body of every 3D figure (widgets.scene), checked against the box and the camera as
the tests build them: each face a true quad of the box, painted back to front, each axis where
the rotation sends it."""
import itertools

import numpy as np
import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st

from tests.oracles import BOX_HALF, PX, ends, polygon_points, rotation, segment_of, to_svg
from widgets.scene import body_axes, figure

deg = st.floats(-180, 180, allow_nan=False)
SIGNS = np.array(list(itertools.product((-1, 1), repeat=3)))


def drawn_faces(e, az, el):
    """Each painted face, back first: (its class's axis, the signs of its corners in order)."""
    svg = figure(e, az, el)
    corners = to_svg((SIGNS * BOX_HALF) @ e.T, az, el)
    faces = []
    for slot in range(6):
        face = svg[f"face-{slot}"]
        pts = polygon_points(face["points"])
        nearest = [int(np.argmin(np.hypot(*(corners[:, :2] - p).T))) for p in pts]
        assert all(np.hypot(*(corners[i, :2] - p)) <= PX * 1.5 for i, p in zip(nearest, pts))
        assert face["class"].startswith("face face-")
        faces.append((face["class"][-1], SIGNS[nearest], corners[nearest, 2].mean()))
    return faces


@settings(max_examples=80, deadline=None)
@given(a=st.tuples(deg, deg, deg), az=deg, el=st.floats(-90, 90))
def test_each_face_is_a_quad_of_the_box_and_they_are_painted_back_to_front(a, az, el):
    e = rotation("XYZ", a)
    corners = to_svg((SIGNS * BOX_HALF) @ e.T, az, el)[:, :2]
    gaps = np.hypot(*(corners[:, None] - corners[None]).transpose(2, 0, 1))
    assume(gaps[np.triu_indices(8, 1)].min() > 0.05)  # every corner tells apart on screen
    faces = drawn_faces(e, az, el)
    sides = set()
    for axis, signs, _ in faces:
        i = "xyz".index(axis)
        assert len({tuple(s) for s in signs}) == 4 and len(set(signs[:, i])) == 1  # one side of the box
        sides.add((axis, signs[0, i]))
        for s, t in zip(signs, np.roll(signs, -1, axis=0)):
            assert np.count_nonzero(s != t) == 1  # neighbours share an edge: no bow-tie
    assert len(sides) == 6
    depths = [depth for *_, depth in faces]
    assert all(later >= earlier - 1e-9 for earlier, later in zip(depths, depths[1:]))  # ties in either order


def test_seen_from_plus_x_the_last_face_painted_is_the_front_rectangle():
    svg = figure(np.eye(3), 0.0, 0.0)
    front = svg["face-5"]
    assert front["class"] == "face face-x"
    # Half-sizes 0.38 (y) and 0.14 (z) at 110.34 px per unit: 41.93 px and 15.45 px.
    pts = polygon_points(front["points"])
    assert {tuple(p) for p in pts} == {(118.07, 144.55), (201.93, 144.55), (201.93, 175.45), (118.07, 175.45)}
    assert np.allclose(pts[0] + pts[2], pts[1] + pts[3])  # the diagonals cross at their middles


@settings(deadline=None)
@given(a=st.tuples(deg, deg, deg), az=deg, el=st.floats(-90, 90))
def test_body_axes_run_from_the_origin_to_the_columns_of_e_dashed_when_they_point_away(a, az, el):
    e = rotation("ZXZ", a)
    svg = figure(e, az, el, prefix="p-")
    for i, axis in enumerate("xyz"):
        line = svg[f"p-body-{axis}"]
        assert ends(line) == pytest.approx(segment_of(np.zeros(3), e[:, i], az, el), abs=PX)
        depth = to_svg([e[:, i]], az, el)[0, 2]
        if abs(depth) > 1e-9:
            assert line["stroke-dasharray"] == ("5 4" if depth < 0 else "none")
        label = svg[f"p-body-{axis}-label"]
        x, y, _ = to_svg([1.13 * e[:, i]], az, el)[0]
        assert (float(label["x"]), float(label["y"])) == pytest.approx((x, y), abs=PX)


@given(a=st.tuples(deg, deg, deg))
def test_body_axes_describe_the_columns_of_e_to_2_decimals(a):
    e = rotation("xyz", a)
    said = body_axes(e, "q-")
    for i, axis in enumerate("xyz"):
        values = [float(v) for v in said[f"q-dir-{axis}"].strip("()").split(", ")]
        assert values == pytest.approx(list(e[:, i]), abs=0.0051)
        assert "-0.00" not in said[f"q-dir-{axis}"]  # no negative zero


def test_the_world_axes_are_where_the_camera_puts_them():
    svg = figure(np.eye(3), 35.0, 20.0)
    for i, axis in enumerate("xyz"):
        unit = np.eye(3)[i]
        assert ends(svg[f"world-{axis}"]) == pytest.approx(segment_of(-1.25 * unit, 1.25 * unit, 35.0, 20.0), abs=PX)


GAP = 26.0  # the least distance between a world axis's label and a body axis's, in SVG units


@settings(deadline=None)
@given(a=st.tuples(deg, deg, deg), az=deg, el=st.floats(-90, 90))
def test_a_world_label_lies_past_its_axis_end_on_the_drawn_axis_and_clear_of_every_body_label(a, az, el):
    e = rotation("XYZ", a)
    svg = figure(e, az, el)
    centre = to_svg([np.zeros(3)], az, el)[0, :2]
    body = to_svg(1.13 * e.T, az, el)[:, :2]
    for i, axis in enumerate("xyz"):
        end = to_svg([1.36 * np.eye(3)[i]], az, el)[0, :2]
        label = np.array([float(svg[f"world-{axis}-label"]["x"]), float(svg[f"world-{axis}-label"]["y"])])
        gaps = np.hypot(*(body - label).T)
        assert gaps.min() >= GAP - PX
        if np.hypot(*(body - end).T).min() >= GAP:  # clear already: where the camera puts it
            assert label == pytest.approx(end, abs=PX)
            continue
        ray, out = end - centre, label - centre
        assume(np.hypot(*ray) > 1.0)  # an axis seen end on has no direction to move along
        assert abs(ray[0] * out[1] - ray[1] * out[0]) / np.hypot(*ray) <= 2 * PX  # on the axis as drawn (each coordinate rounded)
        assert out @ ray / np.hypot(*ray) >= np.hypot(*ray) - PX  # past its end, never inward
        assert np.isclose(gaps, GAP, atol=2 * PX).any()  # moved no further than it had to


def test_at_the_lock_the_world_x_label_moves_off_the_body_z_label_that_lies_on_it():
    # Intrinsic x-y-z at a2 = 90° puts the body z axis on world +x: E's third column is (1, 0, 0).
    e = rotation("XYZ", (30.0, 90.0, 20.0))
    assert e[:, 2] == pytest.approx([1.0, 0.0, 0.0], abs=1e-12)
    svg = figure(e, 35.0, 20.0)
    body_z = to_svg([1.13 * e[:, 2]], 35.0, 20.0)[0, :2]
    world_x = np.array([float(svg["world-x-label"]["x"]), float(svg["world-x-label"]["y"])])
    assert np.hypot(*(to_svg([[1.36, 0, 0]], 35.0, 20.0)[0, :2] - body_z)) < GAP  # would have touched
    assert np.hypot(*(world_x - body_z)) == pytest.approx(GAP, abs=PX)


def test_a_body_axis_on_the_rim_is_drawn_solid():
    # Seen from +x (az = el = 0) the unrotated y and z axes lie in the picture plane: depth exactly 0.
    svg = figure(np.eye(3), 0.0, 0.0)
    assert [svg[f"body-{axis}"]["stroke-dasharray"] for axis in "xyz"] == ["none", "none", "none"]
