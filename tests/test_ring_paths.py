"""A ring's path data (widgets/gimbals.py circle_points, circle_paths) and the lab's agreement
readout, against hand computations and tests/oracles.py's own camera."""
import re

import numpy as np

from tests.oracles import to_svg
from widgets.gimbals import RANK_TOL, RING_SEGMENTS, agreement, circle_paths, circle_points
from widgets.projection import View

E = np.eye(3)
CENTRE = np.array([0.5, 0.0, 0.0])  # half a unit toward the viewer of View(0, 0), which looks down −x
NUMBER = r"-?\d+\.\d\d"
PATH = re.compile(rf"^M{NUMBER},{NUMBER}( L{NUMBER},{NUMBER})+( M{NUMBER},{NUMBER}( L{NUMBER},{NUMBER})+)*$")


def test_the_circle_starts_at_centre_plus_r_u_passes_centre_plus_r_v_a_quarter_round_and_closes():
    points = circle_points(View(0.0, 0.0), CENTRE, E[0], E[1], 0.3)
    assert len(points) == RING_SEGMENTS + 1
    want = to_svg(np.array([CENTRE + 0.3 * E[0], CENTRE + 0.3 * E[1]]), 0.0, 0.0)
    np.testing.assert_allclose(points[0, :2], want[0, :2], atol=1e-9)
    np.testing.assert_allclose(points[RING_SEGMENTS // 4, :2], want[1, :2], atol=1e-9)
    np.testing.assert_allclose(points[-1], points[0], atol=1e-9)
    np.testing.assert_allclose(points[:, 2], 0.5 + 0.3 * np.cos(np.linspace(0, 2 * np.pi, RING_SEGMENTS + 1)), atol=1e-12)


def test_a_ring_is_split_into_the_half_before_its_centre_and_the_half_behind_it():
    # Depth from the viewer is world x here; the ring's centre is off the origin, at depth 0.5.
    # Segment k is in front when cos t_k + cos t_k+1 >= 0: half of the 64 (hand count).
    front, back = circle_paths(View(0.0, 0.0), CENTRE, E[0], E[1], 0.3)
    assert front.count("L") == RING_SEGMENTS // 2 == back.count("L")
    assert front != back
    for d in (front, back):
        assert PATH.match(d), d  # two decimals, one space between commands


def test_the_agreement_readout_follows_its_rule():
    assert agreement(0.0) == agreement(RANK_TOL) == "agree-exact"  # equal up to rounding
    assert agreement(3e-5) == "agree-shown"  # equal to the 4 decimals shown
    assert agreement(0.2) == agreement(1.0) == "agree-no"


def test_a_ring_facing_the_viewer_head_on_is_drawn_whole_in_front():
    # In the y-z plane, seen down −x: every point is at its centre's depth, so no half is behind.
    front, back = circle_paths(View(0.0, 0.0), CENTRE, E[1], E[2], 0.3)
    assert front.count("L") == RING_SEGMENTS and back == ""
