"""The gimbal rings' axle labels (gimbal-lock-lab, fourth-gimbal) are never hidden: over all
poses no label box overlaps another label, an axle or a pin, and at the article's locked poses
no ring crosses a label either. Checked from the SVG data alone, by sampling every line; and
place_labels' and rings' choice of place in hand-made scenarios, worked out by hand."""
import re
import warnings

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from tests.oracles import PX, segment_of, xy
from widgets import api
from widgets.gimbals import boxes_meet_segments, place_labels, rings
from widgets.projection import View

SIZE = 320.0
HALF = np.array([9.0, 8.0])  # two bold 15 px glyphs, e.g. z″, seen as a box around the label's centre
PIN_R = 4.5  # the markup's circle radius
NEAR_END = 70.0  # px: a label stays by the end of its own axle
WIDGETS = {"gimbal-lock-lab": 3, "fourth-gimbal": 4}
LOCKED = {"gimbal-lock-lab": {"alpha": 30, "theta": 90, "beta": 20},
          "fourth-gimbal": {"alpha": 30, "theta": 90, "beta": 20, "gamma": 40}}
angle = st.floats(-180, 180, allow_nan=False)
# For place_labels' hand-made scenarios in a 200 px figure: an axle, a ring and a pin in a far corner.
FAR_AXLE = np.array([[[190.0, 190.0], [195.0, 190.0]]])
FAR_RING = [np.array([[190.0, 195.0], [195.0, 195.0], [190.0, 195.0]])]
FAR_PIN = np.array([[10.0, 190.0]])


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
    far_axle = np.array([[[190.0, 190.0], [195.0, 190.0]]])
    far_ring = [np.array([[190.0, 195.0], [195.0, 195.0], [190.0, 195.0]])]
    anchors = [np.array([[x, 100.0]])]
    if other is not None:  # placed first, at its own free place
        anchors.insert(0, np.array([[other, 100.0]]))
    outward = [np.array([0.0, -1.0])] * len(anchors)
    placed = place_labels(anchors, outward, far_axle, np.array([[10.0, 190.0]]), far_ring, 200.0)
    np.testing.assert_array_equal(placed[-1], [x, 100.0])


def test_a_pin_beside_the_plain_place_pushes_the_label_to_the_nearest_place_clear_of_it():
    # A pin 10 px below the place (100, 100): a box of 12 x 10.5 half-sizes meets a pin of radius 4.5 when
    # its centre is within 16.5 px across and 15 px up or down. Of the 8 places 16 px off, from 0° (along
    # the axle, +x) in 45° steps turning downward (SVG y grows down), 0° to 180° all stay within reach of
    # the pin (at 0° and 180°, 16 < 16.5 across); 225°, up and back, is the first free one: 16 cos 45° =
    # 11.3 px across, 11.3 + 10 = 21.3 px above the pin.
    placed = place_labels([np.array([[100.0, 100.0]])], [np.array([1.0, 0.0])], FAR_AXLE,
                          np.array([[100.0, 110.0]]), FAR_RING, 200.0)
    step = 16.0 / np.sqrt(2.0)
    np.testing.assert_allclose(placed[0], [100.0 - step, 100.0 - step], atol=1e-12)


@pytest.mark.parametrize("pin", [(116.5, 100.0), (83.5, 100.0), (100.0, 115.0), (100.0, 85.0)])
def test_a_pin_just_touching_the_label_box_leaves_it_in_place(pin):
    # 12 + 4.5 = 16.5 px across, 10.5 + 4.5 = 15 px up or down: the pin's circle touches the box, no more.
    placed = place_labels([np.array([[100.0, 100.0]])], [np.array([0.0, -1.0])], FAR_AXLE, np.array([pin]),
                          FAR_RING, 200.0)
    np.testing.assert_array_equal(placed[0], [100.0, 100.0])


@pytest.mark.parametrize("segment", [
    [[95.0, 95.0], [105.0, 105.0]],   # a short ring segment inside the box, through its centre
    [[80.0, 100.0], [88.0, 100.0]],   # one that ends on the box's left side (100 - 12): touching is crossing
    [[112.0, 95.0], [112.0, 105.0]],  # one that runs along its right side (100 + 12)
])
def test_a_ring_crossing_the_plain_place_moves_the_label_on_along_its_axle(segment):
    # The axle points up the figure (SVG y grows downward): 16 px further along it the box spans
    # y 73.5 to 94.5, clear of each segment (all at y >= 95), and nothing else is near.
    placed = place_labels([np.array([[100.0, 100.0]])], [np.array([0.0, -1.0])], FAR_AXLE, FAR_PIN,
                          [np.array(segment)], 200.0)
    np.testing.assert_array_equal(placed[0], [100.0, 84.0])


def test_a_label_with_nothing_in_its_way_stands_just_past_its_axle_end():
    # One ring of radius 0.8 about x, seen side-on from +y (az = 90°, el = 0): its axle runs across the
    # figure, +x to the left, out to 0.8 + 0.22 (the outermost axle passes its rim); the label's plain
    # place is 0.12 further, about 34.2 px from the left edge, where its box (24 px wide) ends 1.2 px
    # short of the axle's end. The ring is edge-on, a vertical line through the centre, and its pin
    # (at 0.8 y) points at the viewer: the place is free.
    label = rings(View(90.0, 0.0), "x", [0.0], [0.8], [False])["ring1-label"]
    assert (float(label["x"]), float(label["y"])) == pytest.approx(xy([0.8 + 0.22 + 0.12, 0.0, 0.0], 90.0, 0.0),
                                                                   abs=PX)


def test_a_label_off_an_axle_seen_almost_head_on_moves_the_way_the_axle_points():
    # One ring of radius 1 about x, seen from az = 0.1°: its axle (out to 1.22) is under a pixel long on
    # screen, so every place along it lies on it. The first free place is 16 px further the way the axle
    # points, to the left: the ring, seen face-on, is 110 px round the centre, and the pin, at y, on its right.
    (x1, y1), (x2, y2) = segment_of([-1.22, 0.0, 0.0], [1.22, 0.0, 0.0], 0.1, 0.0)
    length = np.hypot(x2 - x1, y2 - y1)
    assert 0.1 < length < 1.0
    tip = np.array(xy([1.0 + 0.22 + 0.12, 0.0, 0.0], 0.1, 0.0))
    want = tip + 16.0 * np.array([x2 - x1, y2 - y1]) / length
    assert want[0] < tip[0]  # to the left
    label = rings(View(0.1, 0.0), "x", [0.0], [1.0], [False])["ring1-label"]
    assert (float(label["x"]), float(label["y"])) == pytest.approx(tuple(want), abs=PX)
