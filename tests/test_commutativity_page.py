"""commutativity in a real Chromium: prerendered = live, and settings driven through the real
controls, each equal to CPython, in both languages."""
import pytest

from tests.pages import ARTICLE, assert_shows, geometry, messages, prerendered, read, wait_and_check

pytestmark = pytest.mark.page
NAME = "commutativity"
START = {"theta": 90.0, "phi": 90.0}


@pytest.fixture(params=("zh", "en"))
def lang(request):
    return request.param


def test_prerendered_equals_live_and_every_setting_matches_cpython(browser, site, lang):
    before = prerendered(browser, site.url + ARTICLE[lang], NAME)
    assert_shows(before, NAME, START, lang, "prerendered")
    assert before["text"]["maxdiff"] == ["1.0000"]
    page = site.open(ARTICLE[lang])
    widget = page.locator(f'[data-widget="{NAME}"]').first
    assert read(widget) == before
    t = messages(NAME, lang)
    params = dict(START)
    slider = lambda name: widget.locator(f'input[type="range"][name="{name}"]')
    number = lambda name: widget.locator(f'input[type="number"][name="{name}"]')
    verdict = lambda: widget.locator('[data-say="verdict"]').text_content()
    assert verdict() == t["differ"]

    number("theta").fill("0")
    params["theta"] = 0.0
    state = wait_and_check(page, widget, NAME, params, lang, "theta 0")
    assert state["text"]["maxdiff"] == ["0"] and verdict() == t["commute"]
    assert geometry(state, "xz-body-x") == geometry(state, "zx-body-x")  # one pose, drawn twice

    for _ in range(3):
        slider("phi").press("ArrowLeft")
    number("theta").fill("30")
    params.update(phi=87.0, theta=30.0)
    moved = wait_and_check(page, widget, NAME, params, lang, "theta 30, arrows on phi")
    assert number("phi").input_value() == "87" and verdict() == t["differ"]
    assert geometry(moved, "xz-body-x") != geometry(state, "xz-body-x")
    assert geometry(moved, "xz-body-x") != geometry(moved, "zx-body-x")

    slider("theta").press("End")
    slider("phi").press("Home")
    params.update(theta=180.0, phi=-180.0)
    state = wait_and_check(page, widget, NAME, params, lang, "two half turns")
    assert state["text"]["maxdiff"] == ["0"] and verdict() == t["commute"]

    number("phi").fill("-45.5")
    params["phi"] = -45.5
    state = wait_and_check(page, widget, NAME, params, lang, "fractional phi")
    assert verdict() == t["differ"]
