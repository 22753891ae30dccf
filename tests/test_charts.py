"""The charts' geometry (widgets.charts) by hand: the plot box spans x 50 … 344 and y 10 … 164 of
a 360 × 200 viewBox."""
import math

import pytest

from widgets import charts
from widgets.charts import Scale


def test_a_scale_places_values_between_its_ends():
    assert float(Scale(0.0, 10.0).unit(2.5)) == 0.25
    assert float(Scale(-180.0, 180.0).unit(90.0)) == 0.75
    assert float(Scale(1e-9, 1e-1, log=True).unit(1e-5)) == pytest.approx(0.5)
    assert float(Scale(1e-9, 1e-1, log=True).unit(1e-9)) == pytest.approx(0.0, abs=1e-15)
    s = Scale(0.0, 10.0)
    assert (float(charts.x_px(s, 0.0)), float(charts.x_px(s, 10.0))) == (50.0, 344.0)
    assert (float(charts.y_px(s, 0.0)), float(charts.y_px(s, 10.0))) == (164.0, 10.0)


def test_a_polyline_lifts_at_a_gap_and_at_a_jump():
    nan = float("nan")
    assert charts.polyline([0, 1, 2, 3], [0, 1, nan, 3]) == "M0.0 0.0 L1.0 1.0 M3.0 3.0"
    assert charts.polyline([0, 1, 2, 3], [0, 1, 2, 3], [False, False, True, False]) == "M0.0 0.0 L1.0 1.0 M2.0 2.0 L3.0 3.0"
    assert charts.polyline([0.04, 1.26], [5.55, -2]) == "M0.0 5.5 L1.3 -2.0"
    assert charts.polyline([0, 1], [nan, nan]) == ""


def test_nice_ceilings_and_printed_numbers():
    assert [charts.nice_ceiling(v) for v in (2062.67, 20.78, 1.0, 10.0, 11.0, 0.3, 2.0, 5.01)] == \
        [5000.0, 50.0, 1.0, 10.0, 20.0, 0.5, 2.0, 10.0]
    assert [charts.power_label(e) for e in (-9, 0, 16)] == ["10⁻⁹", "10⁰", "10¹⁶"]
    assert [charts.sci(v) for v in (0.0226, 1.77, 150.0, 1234.0, 4.47e-4, 9.13e-8, 0.0)] == \
        ["0.023", "1.8", "150", "1.2\u00a0×\u00a010³", "4.5\u00a0×\u00a010⁻⁴", "9.1\u00a0×\u00a010⁻⁸", "0"]  # no-break spaces
    assert charts.sci(math.pi, 3) == "3.14"


def test_ticks_cross_the_box_with_their_labels_beside_it():
    svg, text = charts.ticks("p", "x", Scale(0.0, 10.0), [0.0, 5.0, 10.0], ["0", "5", "10"])
    assert svg["p-xtick-1"] == {"x1": "197.0", "x2": "197.0", "y1": "10", "y2": "164"}
    assert svg["p-xtick-1-label"] == {"x": "197.0", "y": "178"}
    assert text == {"p-xtick-0": "0", "p-xtick-1": "5", "p-xtick-2": "10"}
    svg, text = charts.ticks("p", "y", Scale(-1.0, 1.0), [0.5], ["0.5"])
    assert svg["p-ytick-0"] == {"x1": "50", "x2": "344", "y1": "48.5", "y2": "48.5"}
    assert svg["p-ytick-0-label"] == {"x": "45", "y": "48.5"} and text == {"p-ytick-0": "0.5"}


def test_a_marker_is_drawn_at_its_value_or_hidden_off_the_scale():
    on = charts.marker("m", Scale(0.0, 10.0), 5.0)["m"]
    assert on == {"x1": "197.0", "x2": "197.0", "y1": "10", "y2": "164", "visibility": "visible"}
    log = Scale(1e-9, 1e-1, log=True)
    for off in (0.5, 1e-10, 0.0, float("nan")):
        assert charts.marker("m", log, off)["m"]["visibility"] == "hidden", off
        assert charts.marker("m", log, off)["m"]["x1"] == "50", off
    assert charts.marker("m", Scale(0.0, 10.0), -0.1)["m"]["visibility"] == "hidden"
    assert charts.marker("m", Scale(0.0, 10.0), 10.0)["m"]["visibility"] == "visible"


def test_a_marker_at_either_end_of_a_linear_scale_is_drawn():
    for v, x in ((0.0, "50.0"), (10.0, "344.0")):
        assert charts.marker("m", Scale(0.0, 10.0), v)["m"] == {"x1": x, "x2": x, "y1": "10", "y2": "164", "visibility": "visible"}
    assert charts.marker("m", Scale(1e-9, 1e-1, log=True), 1e-9)["m"]["visibility"] == "visible"
