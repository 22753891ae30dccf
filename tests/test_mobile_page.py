"""On a 375 px wide phone every widget fits: no horizontal page scroll, controls reachable and
large enough to touch, a stepper's buttons on one row."""
import pytest

from tests.conftest import ROOT
from tests.pages import ARTICLE, each_widget_page, show_every_block

pytestmark = pytest.mark.page
WIDTH = 375
TARGET = 24  # px, WCAG 2.5.8's minimum touch target


@pytest.fixture
def browser_context_args(browser_context_args):
    return {**browser_context_args, "viewport": {"width": WIDTH, "height": 812}, "device_scale_factor": 1}


@pytest.mark.parametrize("lang", ARTICLE)
def test_every_widget_fits_a_375px_screen(site, page, lang):
    for where in each_widget_page(site, lang):
        show_every_block(page)  # an overflowing block would otherwise be clipped, not measured
        assert page.evaluate("() => document.documentElement.scrollWidth") <= WIDTH, where
        widgets = page.locator("[data-widget]")
        for i in range(widgets.count()):
            widget = widgets.nth(i)
            widget.scroll_into_view_if_needed()
            box = widget.bounding_box()
            assert box["x"] >= 0 and box["x"] + box["width"] <= WIDTH + 0.5, widget.get_attribute("data-widget")
            for control in widget.locator("input, select, button:visible").all():
                if control.is_visible():
                    c = control.bounding_box()
                    assert c["x"] >= 0 and c["x"] + c["width"] <= WIDTH + 0.5
        shot = ROOT / "test-results" / f"mobile-{where}-{lang}.png"
        shot.parent.mkdir(exist_ok=True)
        png = page.screenshot(path=str(shot), full_page=True)
        assert png[:8] == b"\x89PNG\r\n\x1a\n" and len(png) > 50_000


@pytest.mark.parametrize("lang", ARTICLE)
def test_every_widget_control_is_large_enough_to_touch(site, page, lang):
    small = []
    for where in each_widget_page(site, lang):
        show_every_block(page)
        for control in page.locator(".gl-widget input, .gl-widget select, .gl-widget button").all():
            if control.is_visible():
                box = control.bounding_box()
                if box["height"] < TARGET or box["width"] < TARGET:
                    small.append((where, control.evaluate("el => el.outerHTML.slice(0, 70)"), box["width"], box["height"]))
    assert small == [], small[:5]


@pytest.mark.parametrize("lang", ARTICLE)
def test_stepper_buttons_share_one_row(site, page, lang):
    site.open(ARTICLE[lang])
    show_every_block(page)
    rows = page.locator(".gl-widget:has(button[data-nudge*='step'])")
    assert rows.count() >= 8
    for widget in rows.all():
        prev, nxt = (b.bounding_box() for b in widget.locator("button[data-nudge*='step']").all())
        assert abs(prev["y"] - nxt["y"]) < 1 and nxt["x"] > prev["x"] + prev["width"], (prev, nxt)
