"""interpolation in a real Chromium, both languages: prerendered equals live equals CPython,
the matrices are scipy's (linear 'XYZ' angles and Slerp), through its sliders, fields, the time t
and the presets; a bad t gets its translated message."""
import numpy as np
import pytest
from playwright.sync_api import expect
from scipy.spatial.transform import Rotation, Slerp

from tests.site_map import page_of
from tests.pages import assert_matches, fill, matrices, messages, open_live, params_of, press, settle
from widgets import api
from widgets.interpolation import PRESETS

pytestmark = pytest.mark.page
NAME = "interpolation"
START = {"s1": -70.0, "s2": 87.0, "s3": -80.0, "e1": 90.0, "e2": 87.0, "e3": 90.0, "t": 0.5}


def assert_scipys(widget, params: dict, label: str):
    start = [params[f"s{n}"] for n in (1, 2, 3)]
    end = [params[f"e{n}"] for n in (1, 2, 3)]
    t = params["t"]
    shown = {k: np.array([float(c) for c in v]).reshape(3, 3) for k, v in matrices(widget).items()}
    linear = Rotation.from_euler("XYZ", np.add(start, t * np.subtract(end, start)), degrees=True)
    assert np.allclose(shown["euler"], linear.as_matrix(), atol=5e-5 + 1e-12), label
    slerp = Slerp([0, 1], Rotation.from_euler("XYZ", [start, end], degrees=True))([t])
    assert np.allclose(shown["slerp"], slerp.as_matrix()[0], atol=5e-5 + 1e-9), label


@pytest.mark.parametrize("lang", ("zh", "en"))
def test_interpolation_follows_its_controls_and_equals_cpython_and_scipy(browser, site, lang):
    page, widget, live = open_live(browser, site, lang, NAME, START)
    assert_scipys(widget, START, "start")

    for value in ("0", "0.25", "1"):
        fill(page, widget, "t", value)
        params = params_of(widget)
        assert params["t"] == float(value)
        assert_matches(widget, NAME, params, f"t={value}")
        assert_scipys(widget, params, f"t={value}")
    press(page, widget, "t", "ArrowLeft", 3)
    params = params_of(widget)
    assert params["t"] == 0.97
    assert_matches(widget, NAME, params, "t by keys")

    press(page, widget, "s2", "ArrowRight", 2)
    fill(page, widget, "e3", "-45.5")
    params = params_of(widget)
    assert (params["s2"], params["e3"]) == (89.0, -45.5)
    assert_matches(widget, NAME, params, "keyframes edited")
    assert_scipys(widget, params, "keyframes edited")

    for key, (start, end) in PRESETS.items():
        widget.locator(f"button[data-set]", has_text=messages(NAME, lang)[f"preset-{key}"]).click()
        settle(page)
        params = params_of(widget)
        assert [params[f"s{n}"] for n in (1, 2, 3)] == list(start), key
        assert [params[f"e{n}"] for n in (1, 2, 3)] == list(end), key
        assert_matches(widget, NAME, params, key)
        assert_scipys(widget, params, key)

    # One camera for both figures: an arrow key on either orbits both (5°), the math stays.
    before = matrices(widget)
    widget.locator('svg[data-role="orbit"]').nth(1).press("ArrowLeft")
    settle(page)
    orbited = assert_matches(widget, NAME, {**params_of(widget), "az": 40.0}, "orbited")
    assert orbited["matrices"] == before


@pytest.mark.parametrize("lang", ("zh", "en"))
def test_a_bad_time_gets_its_translated_message(site, lang):
    page = site.open(page_of(NAME, lang))
    widget = page.locator(f'[data-widget="{NAME}"]').first
    t = messages(NAME, lang)
    before = matrices(widget)
    message = widget.locator('[data-role="message"]')
    for text, key in (("1.5", "input-t-range"), ("", "input-t-empty"), ("-0.1", "input-t-range")):
        widget.locator('input[type="number"][name="t"]').fill(text)
        settle(page)
        assert message.text_content() == t[key].replace("{lo}", "0").replace("{hi}", "1"), text
        assert matrices(widget) == before and "NaN" not in widget.text_content()
    fill(page, widget, "t", "0.5")
    assert message.is_hidden()
    assert matrices(widget) == before
    slider = widget.locator('input[type="range"][name="t"]')
    assert slider.get_attribute("aria-valuetext") == t["t-valuetext"].format(value="0.5")


@pytest.mark.parametrize("lang", ("zh", "en"))
def test_both_figures_are_described_live_with_the_angle_their_path_turns(site, lang):
    page = site.open(page_of(NAME, lang))
    widget = page.locator(f'[data-widget="{NAME}"]').first
    t = messages(NAME, lang)

    def check():
        text = api.call(NAME, params_of(widget))["text"]
        for n, prefix in enumerate(("lin-", "slerp-")):
            words = t["axes-desc"].format(**{a: text[f"{prefix}dir-{a}"] for a in "xyz"})
            turn = t[f"{prefix}turn"].format(turn=text[f"turn-{prefix[:-1]}"])
            # Its live sentences, then the hint that says how to turn the view.
            expect(widget.locator("svg.gl-figure").nth(n)).to_have_accessible_description(
                f"{words} {turn} {t['figure-hint']}")

    check()
    fill(page, widget, "t", "0.1")
    check()
    widget.locator("button[data-set]").first.click()
    settle(page)
    check()
