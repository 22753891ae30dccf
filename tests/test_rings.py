"""The nested gimbal rings of gimbal-lock-lab and fourth-gimbal (widgets.gimbals.rings), against
the chain of axes scipy gives: each ring a circle of its radius at right angles to its axis,
each axle reaching the ring around it, each pin where the next axle is fixed."""
import re

import numpy as np
import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st

from tests.oracles import PX, chain, circle_conditioning, circle_residue, ends, path_points, segment_of, xy
from widgets import fourth_gimbal, gimbal_lock_lab

deg = st.floats(-180, 180, allow_nan=False)
# Each widget: its module, its axes from outermost in, and the names of their angles.
CHAINS = {
    "gimbal-lock-lab": (gimbal_lock_lab, "xyz", ("alpha", "theta", "beta")),
    "fourth-gimbal": (fourth_gimbal, "xyzx", ("alpha", "theta", "beta", "gamma")),
}
UNIT = dict(zip("xyz", np.eye(3)))


def axis_of_ring(axes: str, angles, k: int) -> np.ndarray:
    """Ring k (0 outermost) turns about its own axis as the rings outside it have carried it."""
    return chain(axes[:k], angles[:k]) @ UNIT[axes[k]]


def unsnapped(angles) -> bool:
    """Away from the 1.5° snap to ±90° of the middle angles, the angles are used as given."""
    return all(abs(abs(a) - 90.0) >= 1.5 for a in angles[1:3])


def drawn(name, angles, az, el):
    module, axes, names = CHAINS[name]
    return module.render(**dict(zip(names, angles)), az=az, el=el)["svg"], module.RADII, module.RING_EXTENT


@pytest.mark.parametrize("name", CHAINS)
@settings(max_examples=30, deadline=None)
@given(data=st.data(), az=deg, el=st.floats(-90, 90))
def test_each_ring_is_a_circle_of_its_radius_at_right_angles_to_its_axis(name, data, az, el):
    axes = CHAINS[name][1]
    angles = data.draw(st.tuples(*[deg] * len(axes)))
    assume(unsnapped(angles))
    svg, radii, extent = drawn(name, angles, az, el)
    for k in range(len(axes)):
        axis = axis_of_ring(axes, angles, k)
        assume(circle_conditioning(axis, az, el) > 0.2)  # seen too near edge-on, a pixel is a large angle
        points = np.vstack([path_points(svg[f"ring{k + 1}-{half}"]["d"]) for half in ("front", "back")])
        assert len(points) >= 64
        assert circle_residue(points, np.zeros(3), axis, radii[k], az, el, extent) < 0.02


@pytest.mark.parametrize("name", CHAINS)
@settings(max_examples=30, deadline=None)
@given(data=st.data(), az=deg, el=st.floats(-90, 90))
def test_each_axle_spans_the_ring_around_it_and_the_pins_hold_the_next_axle(name, data, az, el):
    axes = CHAINS[name][1]
    angles = data.draw(st.tuples(*[deg] * len(axes)))
    assume(unsnapped(angles))
    svg, radii, extent = drawn(name, angles, az, el)
    for k in range(len(axes)):
        axis = axis_of_ring(axes, angles, k)
        # The outermost axle is held by the frame, a little past its own rim.
        reach = radii[k - 1] if k else radii[0] + 0.22
        assert ends(svg[f"ring{k + 1}-axis"]) == pytest.approx(segment_of(-reach * axis, reach * axis, az, el, extent),
                                                               abs=PX)
        # The label stands by the axle's end, moved off whatever would hide it (tests/test_ring_labels.py).
        label = svg[f"ring{k + 1}-label"]
        tip = np.array(xy(reach * axis, az, el, extent))
        assert np.hypot(float(label["x"]) - tip[0], float(label["y"]) - tip[1]) <= 70.0
        # The pin: where the next ring's axle meets this ring; the innermost carries the body's next axis.
        inner = chain(axes[:k + 1], angles[:k + 1])
        nxt = axes[k + 1] if k + 1 < len(axes) else "xyz".replace(axes[k], "")[0]
        pin = svg[f"ring{k + 1}-pin"]
        assert (float(pin["cx"]), float(pin["cy"])) == pytest.approx(xy(radii[k] * inner @ UNIT[nxt], az, el, extent),
                                                                     abs=PX)


@pytest.mark.parametrize("name", CHAINS)
def test_the_axles_seen_side_on_have_the_lengths_of_the_rings_around_them(name):
    # At zero angles, seen from +y: x runs across the figure, z up it; the rings lie in the page or edge-on.
    module, axes, _ = CHAINS[name]
    svg, radii, extent = drawn(name, [0.0] * len(axes), 90.0, 0.0)
    px = 160.0 / extent
    for k, axis in enumerate(axes):
        if axis == "y":
            continue  # it points at the viewer
        (x1, y1), (x2, y2) = ends(svg[f"ring{k + 1}-axis"])
        half = (abs(x2 - x1) if axis == "x" else abs(y2 - y1)) / 2 / px
        assert half == pytest.approx(radii[k - 1] if k else radii[0] + 0.22, abs=0.0001)
    assert sorted(radii, reverse=True) == list(radii)  # nested: the outermost is the largest


@pytest.mark.parametrize("name, theta, locked", [
    ("gimbal-lock-lab", 90.0, (True, False, True)), ("gimbal-lock-lab", 45.0, (False, False, False)),
    ("fourth-gimbal", 90.0, (True, False, True, False)), ("fourth-gimbal", 45.0, (False,) * 4),
])
def test_each_part_of_a_ring_is_classed_by_its_axis_and_marked_only_when_locked(name, theta, locked):
    module, axes, names = CHAINS[name]
    svg = drawn(name, [30.0, theta, 20.0, 40.0][:len(axes)], 35.0, 20.0)[0]
    parts = {"front": ["gl-ring"], "back": ["gl-ring", "gl-ring-back"], "axis": ["gl-ring-axis"],
             "label": ["gl-ring-label"], "pin": ["gl-pin"]}
    for k, axis in enumerate(axes):
        for part, classes in parts.items():
            expected = [*classes, f"gl-{axis}", *(["gl-locked"] if locked[k] else [])]
            assert svg[f"ring{k + 1}-{part}"]["class"].split() == expected


@pytest.mark.parametrize("name", CHAINS)
def test_the_pins_and_labels_are_written_with_two_decimals(name):
    axes = CHAINS[name][1]
    svg = drawn(name, [30.0, 45.0, 20.0, 40.0][:len(axes)], 35.0, 20.0)[0]
    for k in range(1, len(axes) + 1):
        for part, keys in (("pin", ("cx", "cy")), ("label", ("x", "y"))):
            for key in keys:
                assert re.fullmatch(r"-?\d+\.\d\d", svg[f"ring{k}-{part}"][key]), (k, part, key)
