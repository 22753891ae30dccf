"""The gimbal rings' axle labels (gimbal-lock-lab, fourth-gimbal) are never hidden: over all
poses no label box overlaps another label, an axle or a pin, and at the article's locked poses
no ring crosses a label either. Checked from the SVG data alone, by sampling every line."""
import re
import warnings

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from widgets import api
from widgets.gimbals import boxes_meet_segments

SIZE = 320.0
HALF = np.array([9.0, 8.0])  # two bold 15 px glyphs, e.g. z″, seen as a box around the label's centre
PIN_R = 4.5  # the markup's circle radius
NEAR_END = 70.0  # px: a label stays by the end of its own axle
WIDGETS = {"gimbal-lock-lab": 3, "fourth-gimbal": 4}
LOCKED = {"gimbal-lock-lab": {"alpha": 30, "theta": 90, "beta": 20},
          "fourth-gimbal": {"alpha": 30, "theta": 90, "beta": 20, "gamma": 40}}
angle = st.floats(-180, 180, allow_nan=False)


def samples(a, b, n: int = 200) -> np.ndarray:
    t = np.linspace(0.0, 1.0, n)[:, None]
    return a + t * (b - a)


def polyline(d: str) -> list:
    """The segments of a path made of M and L commands."""
    segments, last = [], None
    for cmd, x, y in re.findall(r"([ML])(-?[\d.]+),(-?[\d.]+)", d):
        point = np.array([float(x), float(y)])
        if cmd == "L":
            segments.append((last, point))
        last = point
    return segments


def inside(points, centre) -> bool:
    return bool(np.any(np.all(np.abs(points - centre) < HALF, axis=1)))


def check(name: str, params: dict, rings_too: bool):
    svg = api.call(name, params)["svg"]
    n = WIDGETS[name]
    labels = [np.array([float(svg[f"ring{k}-label"]["x"]), float(svg[f"ring{k}-label"]["y"])]) for k in range(1, n + 1)]
    axles = [(np.array([float(a["x1"]), float(a["y1"])]), np.array([float(a["x2"]), float(a["y2"])]))
             for a in (svg[f"ring{k}-axis"] for k in range(1, n + 1))]
    pins = [np.array([float(svg[f"ring{k}-pin"]["cx"]), float(svg[f"ring{k}-pin"]["cy"])]) for k in range(1, n + 1)]
    for k, c in enumerate(labels):
        where = f"{name} {params} ring{k + 1}-label"
        assert np.all(c - HALF >= 0) and np.all(c + HALF <= SIZE), where
        assert np.hypot(*(c - axles[k][1])) <= NEAR_END, where
        for j, other in enumerate(labels[:k]):
            assert np.any(np.abs(c - other) >= 2 * HALF), f"{where} on ring{j + 1}-label"
        for j, (a, b) in enumerate(axles):
            assert not inside(samples(a, b), c), f"{where} on ring{j + 1}-axis"
        for j, pin in enumerate(pins):
            nearest = np.clip(pin, c - HALF, c + HALF)
            assert np.hypot(*(pin - nearest)) > PIN_R, f"{where} on ring{j + 1}-pin"
        if rings_too:
            for j in range(1, n + 1):
                for part in ("front", "back"):
                    for a, b in polyline(svg[f"ring{j}-{part}"]["d"]):
                        assert not inside(samples(a, b, 20), c), f"{where} on ring{j}-{part}"


@pytest.mark.parametrize("name", WIDGETS)
@pytest.mark.parametrize("az, el", [(35, 20), (-60, 10), (120, -30), (0, 0)])
def test_locked_figures_keep_every_label_clear_of_rings_axles_and_pins(name, az, el):
    check(name, {**LOCKED[name], "az": az, "el": el}, rings_too=(az, el) == (35, 20))


@given(alpha=angle, theta=st.one_of(st.sampled_from([90.0, -90.0]), angle), beta=angle, gamma=angle,
       az=angle, el=st.floats(-90, 90, allow_nan=False))
def test_no_label_ever_hides_under_a_label_axle_or_pin(alpha, theta, beta, gamma, az, el):
    pose = {"alpha": alpha, "theta": theta, "beta": beta, "az": az, "el": el}
    check("gimbal-lock-lab", pose, rings_too=False)
    check("fourth-gimbal", {**pose, "gamma": gamma}, rings_too=False)


def test_a_segment_along_a_box_side_or_parallel_inside_it_meets_the_box():
    # A box [0, 10] × [0, 4]; vertical segments (no x extent): on its left side, 0.5 inside it, and
    # 0.5 outside it. Liang–Barsky's 0/0 on the side must neither warn nor count as outside.
    centres, half = np.array([[5.0, 2.0]]), np.array([5.0, 2.0])
    # The last one is horizontal and ends on the left side: touching is meeting.
    a = np.array([[0.0, 1.0], [0.5, 1.0], [-0.5, 1.0], [-2.0, 2.0]])
    b = np.array([[0.0, 3.0], [0.5, 3.0], [-0.5, 3.0], [0.0, 2.0]])
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        assert boxes_meet_segments(centres, half, a, b).tolist() == [[True, True, False, True]]


def test_a_label_boxed_in_on_its_axle_moves_diagonally_to_the_nearest_free_place():
    # Hand-made: two axles cross at the label's place, so every place along them or straight
    # off them is taken. The label box is 24 x 21 px (LABEL_HALF 12, 10.5), so the first free
    # shift is 28 px (at 16 px, 45° leaves the box on the vertical axle: 16 cos 45° = 11.3 < 12),
    # and of the 8 directions at 45° steps the first that is free is 45° itself.
    from widgets.gimbals import place_labels

    axles = np.array([[[50.0, 0.0], [50.0, 100.0]], [[0.0, 50.0], [100.0, 50.0]]])
    far_ring = [np.array([[190.0, 190.0], [195.0, 190.0], [190.0, 190.0]])]
    placed = place_labels([np.array([[50.0, 50.0]])], [np.array([1.0, 0.0])], axles,
                          np.array([[180.0, 10.0]]), far_ring, 200.0)
    step = 28.0 / np.sqrt(2.0)
    np.testing.assert_allclose(placed[0], [50.0 + step, 50.0 + step], atol=1e-12)


@pytest.mark.parametrize("x, other", [
    (12.0, None),     # its box touches the figure's left edge: still inside
    (12.5, None),     # half a pixel inside the left edge
    (188.0, None),    # its box touches the right edge of a 200 px figure
    (100.0, 76.0),    # its box touches an earlier label's (24 px apart: two half-widths of 12)
    (100.0, 70.0),    # 30 px from an earlier label: clear of it by 6 px
])
def test_a_label_whose_plain_place_is_free_stays_there(x, other):
    from widgets.gimbals import place_labels

    far_axle = np.array([[[190.0, 190.0], [195.0, 190.0]]])
    far_ring = [np.array([[190.0, 195.0], [195.0, 195.0], [190.0, 195.0]])]
    anchors = [np.array([[x, 100.0]])]
    if other is not None:  # placed first, at its own free place
        anchors.insert(0, np.array([[other, 100.0]]))
    outward = [np.array([0.0, -1.0])] * len(anchors)
    placed = place_labels(anchors, outward, far_axle, np.array([[10.0, 190.0]]), far_ring, 200.0)
    np.testing.assert_array_equal(placed[-1], [x, 100.0])
