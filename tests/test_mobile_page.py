"""On a 375 px wide phone every widget fits: no horizontal page scroll, controls reachable."""
import pytest

from tests.conftest import ROOT
from tests.pages import ARTICLE, show_every_block

pytestmark = pytest.mark.page
WIDTH = 375


@pytest.fixture
def browser_context_args(browser_context_args):
    return {**browser_context_args, "viewport": {"width": WIDTH, "height": 812}, "device_scale_factor": 1}


@pytest.mark.parametrize("lang", ARTICLE)
def test_every_widget_fits_a_375px_screen(site, page, lang):
    site.open(ARTICLE[lang])
    show_every_block(page)  # an overflowing block would otherwise be clipped, not measured
    assert page.evaluate("() => document.documentElement.scrollWidth") <= WIDTH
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
    shot = ROOT / "test-results" / f"mobile-article-{lang}.png"
    shot.parent.mkdir(exist_ok=True)
    png = page.screenshot(path=str(shot), full_page=True)
    assert png[:8] == b"\x89PNG\r\n\x1a\n" and len(png) > 50_000
