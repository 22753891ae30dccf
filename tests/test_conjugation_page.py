"""conjugation in a real Chromium: prerendered = live, and settings driven through the real
controls, each equal to CPython, in both languages."""
import pytest

from tests.oracles import page_number
from tests.pages import ARTICLE, assert_shows, geometry, prerendered, read, wait_and_check

pytestmark = pytest.mark.page
NAME = "conjugation"
START = {"alpha": 30.0, "beta": 45.0}


@pytest.fixture(params=("zh", "en"))
def lang(request):
    return request.param


def test_prerendered_equals_live_and_every_setting_matches_cpython(browser, site, lang):
    before = prerendered(browser, site.url + ARTICLE[lang], NAME)
    assert_shows(before, NAME, START, lang, "prerendered")
    page = site.open(ARTICLE[lang])
    widget = page.locator(f'[data-widget="{NAME}"]').first
    assert read(widget) == before
    params = dict(START)
    slider = lambda name: widget.locator(f'input[type="range"][name="{name}"]')
    number = lambda name: widget.locator(f'input[type="number"][name="{name}"]')

    number("alpha").fill("-60")
    params["alpha"] = -60.0
    state = wait_and_check(page, widget, NAME, params, lang, "typed alpha")
    assert state["text"]["axis"] == ["(0.0000, 0.5000, -0.8660)"]
    assert geometry(state, "yp-axis") != geometry(before, "yp-axis")

    for _ in range(10):
        slider("beta").press("ArrowRight")
    params["beta"] = 55.0
    moved = wait_and_check(page, widget, NAME, params, lang, "arrows on beta")
    assert geometry(moved, "yp-axis") == geometry(state, "yp-axis")  # β turns about y′, never moves it
    assert geometry(moved, "body-x") != geometry(state, "body-x")

    number("alpha").fill("0")
    slider("beta").press("End")
    params.update(alpha=0.0, beta=180.0)
    state = wait_and_check(page, widget, NAME, params, lang, "alpha 0, End on beta")
    assert state["text"]["axis"] == ["(0.0000, 1.0000, 0.0000)"]

    number("alpha").fill("123.25")
    params["alpha"] = 123.25
    state = wait_and_check(page, widget, NAME, params, lang, "fractional alpha")
    assert page_number(state["text"]["maxdiff"][0]) < 1e-12 and page_number(state["text"]["maxdiff-product"][0]) < 1e-12
